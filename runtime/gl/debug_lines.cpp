#include "gl/debug_lines.h"

#include "gpu_contract.h"

#include <epoxy/gl.h>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cstddef>

namespace orrery {

float scene_extent(const fb::Scene& scene) {
    const fb::Bounds* bounds = scene.scene_bounds();
    const glm::vec3 extent(bounds->max().x() - bounds->min().x(),
                           bounds->max().y() - bounds->min().y(),
                           bounds->max().z() - bounds->min().z());
    const float length = glm::length(extent);
    return length > 1e-3f ? length : 1e-3f;
}

DebugLines DebugLines::make() {
    DebugLines lines;
    lines.array_ = gl::make_vertex_array();
    const GLuint vao = lines.array_.get();
    glEnableVertexArrayAttrib(vao, gpu::kPositionAttribute);
    glVertexArrayAttribFormat(vao, gpu::kPositionAttribute, 3, GL_FLOAT, GL_FALSE,
                              offsetof(Vertex, position));
    glVertexArrayAttribBinding(vao, gpu::kPositionAttribute, 0);
    glEnableVertexArrayAttrib(vao, gpu::kLineColorAttribute);
    glVertexArrayAttribFormat(vao, gpu::kLineColorAttribute, 3, GL_FLOAT, GL_FALSE,
                              offsetof(Vertex, color));
    glVertexArrayAttribBinding(vao, gpu::kLineColorAttribute, 0);
    return lines;
}

void DebugLines::add(const glm::vec3& from, const glm::vec3& to, const glm::vec3& color) {
    const glm::vec3 clamped = glm::clamp(color, glm::vec3(0.0f), glm::vec3(1.0f));
    vertices_.push_back({from, clamped});
    vertices_.push_back({to, clamped});
}

uint32_t DebugLines::draw(ProgramCache& programs) {
    if (vertices_.empty()) return 0;
    const GLuint program = programs.get(ShaderProgram::Lines);
    if (!program) return 0;
    if (vertices_.size() > capacity_) {
        // Immutable storage: a larger buffer replaces the old one, with room to grow.
        capacity_ = std::max<size_t>(2 * vertices_.size(), 256);
        buffer_ = gl::make_buffer(nullptr, capacity_ * sizeof(Vertex), GL_DYNAMIC_STORAGE_BIT);
        glVertexArrayVertexBuffer(array_.get(), 0, buffer_.get(), 0, sizeof(Vertex));
    }
    glNamedBufferSubData(buffer_.get(), 0,
                         static_cast<GLsizeiptr>(vertices_.size() * sizeof(Vertex)),
                         vertices_.data());
    glUseProgram(program);
    glBindVertexArray(array_.get());
    glDisable(GL_DEPTH_TEST);
    glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(vertices_.size()));
    glEnable(GL_DEPTH_TEST);
    return 1;
}

} // namespace orrery
