// The compiler: scene XML in, .orb blob bytes out, through the stages in the folders beside
// this file (xml → resolve → flatten → pack). Each stage is a plain function; this one only
// runs them in order and stops at the first stage that reports errors.
#pragma once

#include "ir/diagnostics.h"
#include "pack/compiled_scene.h"
#include "resolve/file_search.h"

#include <cstdint>
#include <string>
#include <vector>

namespace orrery {

struct StageTime {
    const char* stage;
    double milliseconds;
};

struct CompileResult {
    std::vector<StageTime> stages;         // how long each stage took, in order
    std::vector<uint8_t> blob;             // empty when the compile failed
    std::vector<std::string> inputs;       // every file read: the scene, then models and images
    std::vector<std::string> missing;      // files looked for and not there (watched, not deps)
    CompiledScene scene;                   // what went into the blob, for reporting
    std::vector<std::string> mesh_formats; // per mesh: how it was made ("Orrery .3d", ...)
};

struct CompileOptions {
    SearchPaths search; // where names in the scene are looked for besides its own folder
    // The course statements' rules, not the student engines' leniency: what is otherwise read
    // with a warning (several transforms of a kind in a 2017 group, an all-zero axis, ...) is
    // an error.
    bool strict = false;
    // Meshes in 16-bit positions, octahedral normals and 16-bit UVs where the error stays
    // below a quarter of a pixel at the scene's camera (quantize_geometry), float otherwise.
    bool quantize = false;
};

CompileResult compile_scene(const std::string& scene_path, Diagnostics& diagnostics,
                            const CompileOptions& options = {});

} // namespace orrery
