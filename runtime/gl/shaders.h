// Internal to gl/: the GLSL sources, the program builder and the table of built programs.
// Every shader gets the contract's numbers (schema/gpu_contract.h) as #defines before its
// source, so C++ and GLSL cannot disagree on a binding point, a location or a size.
#pragma once

#include "gl/gl_handles.h"
#include "result.h"

#include <array>
#include <cstdint>
#include <string>

namespace orrery {

// Programs the renderer builds. Lit comes in two shadings: per vertex (Gouraud, as the
// course's fixed-function references were made) and per fragment. Sky draws the skybox. Cull
// is a compute program: the frustum test of every draw and the visible commands it writes.
// Id writes each fragment's draw index + 1 (picking, the selection's mask); Outline draws the
// selection's outline from that mask, over the frame. Faces and Uv replace a batch's look in
// the debug views of those names; Lines draws coloured world-space lines (lights, frames).
// Overlay lays a reference screenshot over the frame (the viewer's --reference).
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
    Cull,
    Faces,
    Uv,
    Lines,
    Overlay,
    Count
};

// Compiles and links one program; the error is the compiler's or linker's log.
Result<gl::Program> build_program(ShaderProgram program);

// The programs a renderer uses, each built the first time it is asked for (the debug views'
// may never be) and not tried again when it failed.
class ProgramCache {
  public:
    // The program's name; 0 when it does not build (error() says why).
    uint32_t get(ShaderProgram which);
    // Builds `which` now, for a program that must build.
    Result<void> build(ShaderProgram which);
    // Why the last program that failed did ("" when none did).
    const std::string& error() const { return error_; }

  private:
    static constexpr size_t kCount = size_t(ShaderProgram::Count);
    std::array<gl::Program, kCount> programs_;
    std::array<bool, kCount> failed_{};
    std::string error_;
};

} // namespace orrery
