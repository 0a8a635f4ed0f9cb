#include "gl/reference_pass.h"

#include "gl/shaders.h"

#include "gpu_contract.h"

#include <epoxy/gl.h>

#include <utility>

namespace orrery {
namespace {

// The shader's u_mode is the mode's number.
static_assert(int(OverlayMode::Blend) == 0 && int(OverlayMode::Difference) == 1 &&
              int(OverlayMode::Flicker) == 2);

// An RGBA8 texture sampled texel for texel (no filtering, no mips).
gl::Texture make_rgba_texture(int width, int height) {
    gl::Texture texture = gl::make_texture(GL_TEXTURE_2D);
    glTextureStorage2D(texture.get(), 1, GL_RGBA8, width, height);
    glTextureParameteri(texture.get(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(texture.get(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    return texture;
}

} // namespace

Result<ReferencePass> ReferencePass::create(const uint8_t* rgba, int width, int height) {
    Result<gl::Program> program = build_program(ShaderProgram::Overlay);
    if (!program) return program.error();
    ReferencePass pass;
    pass.program_ = std::move(*program);
    pass.reference_ = make_rgba_texture(width, height);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(pass.reference_.get(), 0, 0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE,
                        rgba);
    pass.empty_ = gl::make_vertex_array();
    return pass;
}

void ReferencePass::draw(OverlayMode mode, float opacity, int width, int height) {
    if (!frame_ || frame_width_ != width || frame_height_ != height) {
        frame_ = make_rgba_texture(width, height);
        frame_width_ = width;
        frame_height_ = height;
    }
    // The frame as drawn, before anything is laid over it.
    glCopyTextureSubImage2D(frame_.get(), 0, 0, 0, 0, 0, width, height);
    glViewport(0, 0, width, height);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glUseProgram(program_.get());
    glUniform1i(gpu::kOverlayModeUniform, static_cast<int>(mode));
    glUniform1f(gpu::kOverlayOpacityUniform, opacity);
    glBindTextureUnit(gpu::kOverlayFrameTextureUnit, frame_.get());
    glBindTextureUnit(gpu::kOverlayReferenceTextureUnit, reference_.get());
    glBindVertexArray(empty_.get());
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

} // namespace orrery
