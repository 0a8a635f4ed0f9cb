// Internal to gl/: the GLSL sources and the program builder.
#pragma once

#include <cstdint>
#include <string>

namespace orrery {

extern const char* const kSceneVertexShader;
extern const char* const kWireframeFragmentShader;
extern const char* const kAxesVertexShader;
extern const char* const kAxesFragmentShader;

// Compiles and links; returns 0 with `error` set on failure.
uint32_t build_program(const char* vertex, const char* fragment, std::string& error);

} // namespace orrery
