#include "gl/debug_views.h"

#include "animation.h"
#include "gpu_contract.h"

#include <epoxy/gl.h>
#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>

namespace orrery {
namespace {

// Points a curve's loop is drawn through.
constexpr uint32_t kPathSamples = 128;

} // namespace

AxesView AxesView::make() {
    AxesView view;
    view.empty_ = gl::make_vertex_array();
    return view;
}

uint32_t AxesView::draw(ProgramCache& programs) const {
    const GLuint program = programs.get(ShaderProgram::Axes);
    if (!program) return 0;
    glUseProgram(program);
    glBindVertexArray(empty_.get());
    glDrawArrays(GL_LINES, 0, 6);
    return 1;
}

NormalsView::NormalsView(const fb::Scene& scene) {
    const fb::Bounds* bounds = scene.scene_bounds();
    const glm::vec3 extent(bounds->max().x() - bounds->min().x(),
                           bounds->max().y() - bounds->min().y(),
                           bounds->max().z() - bounds->min().z());
    length_ = std::max(0.02f * glm::length(extent), 1e-3f);
}

uint32_t NormalsView::draw(const SceneBuffers& buffers, ProgramCache& programs) const {
    const GLuint program = programs.get(ShaderProgram::Normals);
    if (!program) return 0;
    glUseProgram(program);
    glUniform1f(gpu::kNormalLengthUniform, length_);
    for (const BatchRange& b : buffers.batches) {
        bind_vertex_format(buffers, b.format);
        draw_commands(b.first_command, b.command_count, b.format);
    }
    return static_cast<uint32_t>(buffers.batches.size());
}

PathsView PathsView::upload(const fb::Scene& scene) {
    PathsView view;
    std::vector<glm::vec3> samples;
    static_assert(sizeof(fb::Vec3) == sizeof(glm::vec3));
    const glm::vec3* points = reinterpret_cast<const glm::vec3*>(scene.curve_points()->data());
    for (uint32_t n = 0; n < scene.nodes()->size(); ++n) {
        const fb::Node& node = *scene.nodes()->Get(n);
        for (uint32_t k = 0; k < node.op_count(); ++k) {
            const fb::AnimOp& op = *scene.anim_ops()->Get(node.first_op() + k);
            if (op.kind() != fb::AnimOpKind::Curve) continue;
            // A curve the scene asks to see (segments="N") is drawn always, with its N lines.
            const uint32_t asked =
                scene.path_segments() ? scene.path_segments()->Get(node.first_op() + k) : 0;
            const uint32_t count = asked ? asked : kPathSamples;
            view.paths_.push_back({n, k, static_cast<uint32_t>(samples.size()), count, asked != 0});
            for (uint32_t i = 0; i < count; ++i)
                samples.push_back(
                    anim::catmull_rom_loop(points + op.index(), op.count(), double(i) / count)
                        .position);
        }
    }
    view.samples_ = gl::make_buffer(samples.data(), samples.size() * sizeof(glm::vec3));
    view.array_ = gl::make_vertex_array();
    const GLuint vao = view.array_.get();
    glVertexArrayVertexBuffer(vao, 0, view.samples_.get(), 0, sizeof(glm::vec3));
    glEnableVertexArrayAttrib(vao, gpu::kPositionAttribute);
    glVertexArrayAttribFormat(vao, gpu::kPositionAttribute, 3, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribBinding(vao, gpu::kPositionAttribute, 0);
    return view;
}

uint32_t PathsView::draw(ProgramCache& programs, const NodeAnimator& animator, double time,
                         bool all) const {
    const auto shown = [all](const Path& p) { return all || p.always; };
    if (std::none_of(paths_.begin(), paths_.end(), shown)) return 0;
    const GLuint program = programs.get(ShaderProgram::Path);
    if (!program) return 0;
    glUseProgram(program);
    glBindVertexArray(array_.get());
    uint32_t calls = 0;
    for (const Path& p : paths_) {
        if (!shown(p)) continue;
        ++calls;
        const glm::mat4 model = animator.prefix(p.node, p.op, time);
        glUniformMatrix4fv(gpu::kModelUniform, 1, GL_FALSE, glm::value_ptr(model));
        glDrawArrays(GL_LINE_LOOP, static_cast<GLint>(p.first), static_cast<GLsizei>(p.count));
    }
    return calls;
}

} // namespace orrery
