#include "gl/picking_pass.h"

#include "gpu_contract.h"

#include <epoxy/gl.h>

#include <algorithm>

namespace orrery {
namespace {

// Binds the caller's draw framebuffer back when it goes out of scope.
class KeepFramebuffer {
  public:
    KeepFramebuffer() { glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target_); }
    ~KeepFramebuffer() { glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(target_)); }
    KeepFramebuffer(const KeepFramebuffer&) = delete;
    KeepFramebuffer& operator=(const KeepFramebuffer&) = delete;

  private:
    GLint target_ = 0;
};

} // namespace

bool PickingPass::bind_target(int width, int height) {
    if (framebuffer_ && (width != width_ || height != height_)) {
        framebuffer_.reset();
        ids_.reset();
        depth_.reset();
    }
    if (!framebuffer_) {
        ids_ = gl::make_texture(GL_TEXTURE_2D);
        glTextureStorage2D(ids_.get(), 1, GL_R32UI, width, height);
        // An integer texture filtered linearly is incomplete: the outline's texelFetch would
        // read zeros.
        glTextureParameteri(ids_.get(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTextureParameteri(ids_.get(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        depth_ = gl::make_renderbuffer();
        glNamedRenderbufferStorage(depth_.get(), GL_DEPTH_COMPONENT24, width, height);
        framebuffer_ = gl::make_framebuffer();
        glNamedFramebufferTexture(framebuffer_.get(), GL_COLOR_ATTACHMENT0, ids_.get(), 0);
        glNamedFramebufferRenderbuffer(framebuffer_.get(), GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                                       depth_.get());
        width_ = width;
        height_ = height;
    }
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.get());
    return glCheckNamedFramebufferStatus(framebuffer_.get(), GL_FRAMEBUFFER) ==
           GL_FRAMEBUFFER_COMPLETE;
}

void PickingPass::draw_ids(const SceneBuffers& buffers, ProgramCache& programs,
                           const FrameParams& params, bool selection_only) const {
    const GLuint zero[4] = {0, 0, 0, 0};
    glClearBufferuiv(GL_COLOR, 0, zero);
    const GLfloat far_depth = 1.0f;
    glClearBufferfv(GL_DEPTH, 0, &far_depth);
    glDepthMask(GL_TRUE);
    glViewport(0, 0, params.width, params.height);
    glUseProgram(programs.get(ShaderProgram::Id));
    glBindBuffer(GL_DRAW_INDIRECT_BUFFER, buffers.commands.get());
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    // The mask of the selection shows all of it, hidden parts too; picking sees the nearest.
    if (selection_only)
        glDisable(GL_DEPTH_TEST);
    else
        glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    if (selection_only || params.isolate) {
        for (uint32_t command : params.selection) {
            if (command >= buffers.command_batch.size()) continue;
            const fb::VertexFormat format = buffers.batches[buffers.command_batch[command]].format;
            bind_vertex_format(buffers, format);
            draw_commands(command, 1, format);
        }
    } else {
        for (const BatchRange& b : buffers.batches) {
            bind_vertex_format(buffers, b.format);
            draw_commands(b.first_command, b.command_count, b.format);
        }
    }
    glEnable(GL_DEPTH_TEST);
}

std::vector<uint32_t> PickingPass::ids(const SceneBuffers& buffers, ProgramCache& programs,
                                       const FrameParams& params) {
    std::vector<uint32_t> ids;
    if (!programs.get(ShaderProgram::Id) || params.width <= 0 || params.height <= 0) return ids;
    const KeepFramebuffer keep;
    if (!bind_target(params.width, params.height)) return ids;
    draw_ids(buffers, programs, params, false);
    ids.resize(size_t(params.width) * size_t(params.height));
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, params.width, params.height, GL_RED_INTEGER, GL_UNSIGNED_INT, ids.data());
    // GL's rows run bottom-up.
    for (int y = 0; y < params.height / 2; ++y)
        std::swap_ranges(ids.begin() + ptrdiff_t(y) * params.width,
                         ids.begin() + ptrdiff_t(y + 1) * params.width,
                         ids.begin() + ptrdiff_t(params.height - 1 - y) * params.width);
    return ids;
}

uint32_t PickingPass::id_at(const SceneBuffers& buffers, ProgramCache& programs,
                            const FrameParams& params, int x, int y) {
    if (!programs.get(ShaderProgram::Id)) return 0;
    const KeepFramebuffer keep;
    GLuint id = 0;
    if (bind_target(params.width, params.height)) {
        draw_ids(buffers, programs, params, false);
        glReadPixels(x, params.height - 1 - y, 1, 1, GL_RED_INTEGER, GL_UNSIGNED_INT, &id);
    }
    return id;
}

uint32_t PickingPass::draw_outline(const SceneBuffers& buffers, ProgramCache& programs,
                                   const FrameParams& params) {
    if (params.selection.size == 0 || !programs.get(ShaderProgram::Id) ||
        !programs.get(ShaderProgram::Outline))
        return 0;
    {
        const KeepFramebuffer keep;
        if (bind_target(params.width, params.height)) draw_ids(buffers, programs, params, true);
    }
    glViewport(0, 0, params.width, params.height);
    glDisable(GL_DEPTH_TEST);
    glUseProgram(programs.get(ShaderProgram::Outline));
    glBindTextureUnit(gpu::kMaskTextureUnit, ids_.get());
    if (!empty_) empty_ = gl::make_vertex_array();
    glBindVertexArray(empty_.get());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glEnable(GL_DEPTH_TEST);
    return static_cast<uint32_t>(params.selection.size) + 1;
}

} // namespace orrery
