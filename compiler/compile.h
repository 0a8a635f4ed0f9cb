// The compiler: scene XML in, .orb blob bytes out, through the stages in the folders beside
// this file (xml → resolve → flatten → pack). Each stage is a plain function; this one only
// runs them in order and stops at the first stage that reports errors.
#pragma once

#include "ir/diagnostics.h"
#include "pack/compiled_scene.h"

#include <cstdint>
#include <string>
#include <vector>

namespace orrery {

struct StageTime {
    const char* stage;
    double milliseconds;
};

struct CompileResult {
    std::vector<StageTime> stages;    // how long each stage took, in order
    std::vector<uint8_t> blob;        // empty when the compile failed
    std::vector<std::string> inputs;  // every file read: the scene, then models and images
    std::vector<std::string> missing; // files looked for and not there (watched, not deps)
    CompiledScene scene;              // what went into the blob, for reporting
};

CompileResult compile_scene(const std::string& scene_path, Diagnostics& diagnostics);

} // namespace orrery
