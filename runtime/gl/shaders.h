// Internal to gl/: the GLSL sources and the program builder.
#pragma once

#include <cstdint>
#include <string>

namespace orrery {

// Programs the renderer builds. Lit comes in two shadings: per vertex (Gouraud, as the
// course's fixed-function references were made) and per fragment. Sky draws the skybox.
enum class ShaderProgram { Wireframe, LitVertex, LitFragment, Axes, Normals, Path, Sky };

// Compiles and links one program; returns 0 with `error` set on failure.
uint32_t build_program(ShaderProgram program, std::string& error);

} // namespace orrery
