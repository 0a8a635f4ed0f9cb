// The compiler: scene XML in, .orb blob bytes out, through the stages in the folders beside
// this file (xml → resolve → flatten → pack). Each stage is a plain function; this one only
// runs them in order and stops at the first stage that reports errors.
#pragma once

#include "cook/texture_compression.h"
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
    // Textures and the skybox's faces written as S3TC blocks (BC1 opaque, BC3 with alpha),
    // about 1/8 (BC1) or 1/4 (BC3) of their RGBA8 bytes (cook/texture_compression.h).
    bool compress_textures = false;
    // How hard each block is fitted when compressing: range fit by default (on test_4_6, 0.2 s
    // against cluster fit's 6.9 s, for a conformance block score of 0.878 against 0.892; 0.895
    // uncompressed).
    CompressionQuality texture_quality = CompressionQuality::Range;
};

CompileResult compile_scene(const std::string& scene_path, Diagnostics& diagnostics,
                            const CompileOptions& options = {});

} // namespace orrery
