#include "gl/cull_pass.h"

#include "gpu_contract.h"

#include <epoxy/gl.h>

#include <cassert>

namespace orrery {

bool CullPass::available(const fb::Scene& scene, ProgramCache& programs) {
    if (state_ != State::Untried) return state_ == State::Ready;
    state_ = State::Absent;
    if (!epoxy_has_gl_extension("GL_ARB_indirect_parameters") || !programs.get(ShaderProgram::Cull))
        return false;
    // Batch is four 32-bit words (pipeline and format two bytes and padding) for the shader.
    static_assert(sizeof(fb::Batch) == 16 && sizeof(fb::DrawCommand) == 20);
    batches_ =
        gl::make_buffer(scene.batches()->Data(), scene.batches()->size() * sizeof(fb::Batch));
    visible_ = gl::make_buffer(nullptr, scene.commands()->size() * sizeof(fb::DrawCommand));
    counts_ = gl::make_buffer(nullptr, scene.batches()->size() * sizeof(uint32_t));
    state_ = State::Ready;
    return true;
}

void CullPass::run(const SceneBuffers& buffers, ProgramCache& programs) const {
    assert(state_ == State::Ready);
    glUseProgram(programs.get(ShaderProgram::Cull));
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kCullCommandStorage, buffers.commands.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kCullVisibleStorage, visible_.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kCullCountStorage, counts_.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kCullBatchStorage, batches_.get());
    // One workgroup per batch.
    glDispatchCompute(static_cast<GLuint>(buffers.batches.size()), 1, 1);
    // The draws read what the pass wrote as commands and counts.
    glMemoryBarrier(GL_COMMAND_BARRIER_BIT);
    glBindBuffer(GL_DRAW_INDIRECT_BUFFER, visible_.get());
    glBindBuffer(GL_PARAMETER_BUFFER_ARB, counts_.get());
}

void CullPass::draw_batch(const BatchRange& batch, size_t index) {
    // The pass wrote the visible commands to the front of the batch's own range.
    const uintptr_t offset = uintptr_t(batch.first_command) * sizeof(fb::DrawCommand);
    glMultiDrawElementsIndirectCountARB(GL_TRIANGLES, index_type(batch.format),
                                        reinterpret_cast<const void*>(offset),
                                        static_cast<GLintptr>(index * sizeof(uint32_t)),
                                        static_cast<GLsizei>(batch.command_count), 0);
}

} // namespace orrery
