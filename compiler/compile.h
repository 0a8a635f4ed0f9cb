// The compiler: scene XML in, .orb blob bytes out, through the stages in the folders beside
// this file: xml (the scene IR) → resolve (each model's source, read by model_files/) →
// tessellate (every source a drawable mesh) → cook (textures and materials) → flatten (nodes,
// draws, lights, bounds and the framed camera) → pack (arrays, command list, blob). Each stage
// is a plain function from its input to its output; this one only runs them in order and stops
// at the first stage that reports errors.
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

// Move-only: it owns the blob and everything that went into it, and a compile's result has one
// owner.
struct CompileResult {
    CompileResult() = default;
    CompileResult(CompileResult&&) = default;
    CompileResult& operator=(CompileResult&&) = default;
    CompileResult(const CompileResult&) = delete;
    CompileResult& operator=(const CompileResult&) = delete;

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
    // How hard each block is fitted when compressing: range fit by default, much faster than
    // cluster fit for a conformance score close to it (docs/BENCHMARKS.md has the figures).
    CompressionQuality texture_quality = CompressionQuality::Range;
    // Every align="true" curve aligned as the course's engines do (align="course"): the frame
    // carried from step to step at schema/course_align.h's rate, baked into the blob.
    bool course_align = false;
};

CompileResult compile_scene(const std::string& scene_path, Diagnostics& diagnostics,
                            const CompileOptions& options = {});

} // namespace orrery
