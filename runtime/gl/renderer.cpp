#include "gl/renderer.h"

#include "gl/shaders.h"

#include <epoxy/gl.h>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <numeric>

namespace orrery {
namespace {

// Binding points, matching gl/shaders.cpp.
constexpr GLuint kFrameUniforms = 0;
constexpr GLuint kWorldStorage = 0;
constexpr GLuint kDrawStorage = 1;
constexpr GLuint kVertexBinding = 0;
constexpr GLuint kDrawIdBinding = 1;

// GL refuses zero-sized buffer storage; an empty scene still gets valid (unused) buffers.
GLuint make_buffer(const void* data, size_t size) {
    static const uint8_t zeros[16] = {};
    GLuint buffer = 0;
    glCreateBuffers(1, &buffer);
    glNamedBufferStorage(buffer, static_cast<GLsizeiptr>(std::max<size_t>(size, 16)),
                         size ? data : zeros, 0);
    return buffer;
}

} // namespace

std::unique_ptr<Renderer> Renderer::create(const fb::Scene& scene, std::string& error) {
    if (epoxy_gl_version() < 45) {
        error = "OpenGL 4.5 is required, the context offers " +
                std::to_string(epoxy_gl_version() / 10) + "." +
                std::to_string(epoxy_gl_version() % 10);
        return nullptr;
    }
    std::unique_ptr<Renderer> r(new Renderer());
    r->wireframe_program_ = build_program(kSceneVertexShader, kWireframeFragmentShader, error);
    if (!r->wireframe_program_) return nullptr;
    r->axes_program_ = build_program(kAxesVertexShader, kAxesFragmentShader, error);
    if (!r->axes_program_) return nullptr;

    // The big arrays go to GL exactly as they lie in the mapping.
    r->vertex_buffer_ =
        make_buffer(scene.vertices()->Data(), scene.vertices()->size() * sizeof(fb::Vertex));
    r->index_buffer_ = make_buffer(scene.indices()->Data(), scene.indices()->size() * 4);
    r->command_buffer_ =
        make_buffer(scene.commands()->Data(), scene.commands()->size() * sizeof(fb::DrawCommand));
    r->draw_buffer_ = make_buffer(scene.draws()->Data(), scene.draws()->size() * sizeof(fb::Draw));

    // World matrices: the node table interleaves them with parents and lines, so they are
    // gathered once here into the tightly packed array the shaders index.
    std::vector<glm::mat4> worlds(scene.nodes()->size());
    for (uint32_t i = 0; i < worlds.size(); ++i)
        worlds[i] = glm::make_mat4(scene.nodes()->Get(i)->world().m()->data());
    r->world_buffer_ = make_buffer(worlds.data(), worlds.size() * sizeof(glm::mat4));

    // draw ids 0..n−1: an instanced attribute offset by each command's base_instance.
    std::vector<uint32_t> ids(scene.draws()->size());
    std::iota(ids.begin(), ids.end(), 0u);
    r->draw_id_buffer_ = make_buffer(ids.data(), ids.size() * sizeof(uint32_t));
    glCreateBuffers(1, &r->frame_buffer_);
    glNamedBufferStorage(r->frame_buffer_, 2 * sizeof(glm::mat4), nullptr, GL_DYNAMIC_STORAGE_BIT);

    GLuint vao = 0;
    glCreateVertexArrays(1, &vao);
    r->vao_ = vao;
    glVertexArrayVertexBuffer(vao, kVertexBinding, r->vertex_buffer_, 0, sizeof(fb::Vertex));
    const GLuint offsets[3] = {0, 12, 24}, sizes[3] = {3, 3, 2};
    for (GLuint a = 0; a < 3; ++a) {
        glEnableVertexArrayAttrib(vao, a);
        glVertexArrayAttribFormat(vao, a, static_cast<GLint>(sizes[a]), GL_FLOAT, GL_FALSE,
                                  offsets[a]);
        glVertexArrayAttribBinding(vao, a, kVertexBinding);
    }
    glVertexArrayVertexBuffer(vao, kDrawIdBinding, r->draw_id_buffer_, 0, sizeof(uint32_t));
    glVertexArrayBindingDivisor(vao, kDrawIdBinding, 1);
    glEnableVertexArrayAttrib(vao, 3);
    glVertexArrayAttribIFormat(vao, 3, 1, GL_UNSIGNED_INT, 0);
    glVertexArrayAttribBinding(vao, 3, kDrawIdBinding);
    glVertexArrayElementBuffer(vao, r->index_buffer_);
    glCreateVertexArrays(1, &r->empty_vao_);

    for (const fb::Batch* b : *scene.batches())
        r->batches_.push_back({b->first_command(), b->command_count()});
    for (const fb::DrawCommand* c : *scene.commands())
        r->triangles_ += c->count() / 3;
    return r;
}

Renderer::~Renderer() {
    const GLuint buffers[] = {vertex_buffer_, index_buffer_, draw_id_buffer_, command_buffer_,
                              world_buffer_,  draw_buffer_,  frame_buffer_};
    glDeleteBuffers(7, buffers);
    const GLuint arrays[] = {vao_, empty_vao_};
    glDeleteVertexArrays(2, arrays);
    glDeleteProgram(wireframe_program_);
    glDeleteProgram(axes_program_);
}

FrameStats Renderer::draw_frame(const FrameParams& params) {
    FrameStats stats;
    glViewport(0, 0, params.width, params.height);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClearDepth(1.0);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    const glm::mat4 frame[2] = {params.view, params.projection};
    glNamedBufferSubData(frame_buffer_, 0, sizeof frame, frame);
    glBindBufferBase(GL_UNIFORM_BUFFER, kFrameUniforms, frame_buffer_);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kWorldStorage, world_buffer_);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kDrawStorage, draw_buffer_);

    if (params.axes) {
        glUseProgram(axes_program_);
        glBindVertexArray(empty_vao_);
        glDrawArrays(GL_LINES, 0, 6);
        ++stats.draw_calls;
    }

    // The course's look without lights: white edges of front-facing triangles only.
    glUseProgram(wireframe_program_);
    glBindVertexArray(vao_);
    glBindBuffer(GL_DRAW_INDIRECT_BUFFER, command_buffer_);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    for (const BatchRange& b : batches_) {
        const uintptr_t offset = uintptr_t(b.first_command) * sizeof(fb::DrawCommand);
        glMultiDrawElementsIndirect(GL_TRIANGLES, GL_UNSIGNED_INT,
                                    reinterpret_cast<const void*>(offset),
                                    static_cast<GLsizei>(b.command_count), 0);
        ++stats.draw_calls;
    }
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glBindVertexArray(0);
    stats.triangles = triangles_;
    return stats;
}

} // namespace orrery
