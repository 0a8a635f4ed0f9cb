// Internal to gl/: the GLSL sources and the program builder.
#pragma once

#include <cstdint>
#include <string>

namespace orrery {

// Programs the renderer builds. Lit comes in two shadings: per vertex (Gouraud, as the
// course's fixed-function references were made) and per fragment. Sky draws the skybox. Cull
// is a compute program: the frustum test of every draw and the visible commands it writes.
// Id writes each fragment's draw index + 1 (picking, the selection's mask); Outline draws the
// selection's outline from that mask, over the frame.
enum class ShaderProgram {
    Wireframe,
    LitVertex,
    LitFragment,
    Axes,
    Normals,
    Path,
    Sky,
    Id,
    Outline,
    Cull
};

// Binding points of the Cull program's buffers beyond the common ones (kCommon in shaders.cpp:
// frame uniforms 0, worlds 0, draws 1, materials 2, meshes 3).
constexpr uint32_t kCullCommandStorage = 4;
constexpr uint32_t kCullVisibleStorage = 5;
constexpr uint32_t kCullCountStorage = 6;
constexpr uint32_t kCullBatchStorage = 7;
constexpr uint32_t kCullGroupSize = 256;

// Compiles and links one program; returns 0 with `error` set on failure.
uint32_t build_program(ShaderProgram program, std::string& error);

} // namespace orrery
