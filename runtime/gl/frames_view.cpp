#include "gl/frames_view.h"

#include "anim/curve_op.h"
#include "animation.h"

#include <glm/geometric.hpp>

namespace orrery {
namespace {

// The axes of `frame` from its origin, each `length` long whatever the frame's scale.
void add_axes(const glm::mat4& frame, float length, DebugLines& lines) {
    const glm::vec3 origin(frame[3]);
    for (int axis = 0; axis < 3; ++axis) {
        const glm::vec3 direction(frame[axis]);
        const float scale = glm::length(direction);
        if (!(scale > 1e-20f)) continue; // scaled to nothing: no direction to show
        glm::vec3 color(0.0f);
        color[axis] = 1.0f;
        lines.add(origin, origin + (length / scale) * direction, color);
    }
}

// The nearest group at or above draw `draw`'s node that has time-dependent ops; -1 for none
// (or a draw past the table).
int32_t animated_group_of(const fb::Scene& scene, uint32_t draw) {
    if (draw >= scene.draws()->size()) return -1;
    int32_t n = static_cast<int32_t>(scene.draws()->Get(draw)->node());
    while (n >= 0 && scene.nodes()->Get(uint32_t(n))->op_count() == 0)
        n = scene.nodes()->Get(uint32_t(n))->parent();
    return n;
}

} // namespace

FramesView::FramesView(const fb::Scene& scene)
    : length_(kFrameAxisFraction * scene_extent(scene)),
      course_frames_(course_frames_by_op(scene)) {}

void FramesView::add_lines(const fb::Scene& scene, const NodeAnimator& animator, double time,
                           BlobSpan<uint32_t> selection, DebugLines& lines) const {
    const auto& nodes = *scene.nodes();
    if (selection.size == 0) {
        for (uint32_t n = animator.first_animated(); n < nodes.size(); ++n)
            if (nodes.Get(n)->op_count() > 0) add_node(scene, animator, time, n, lines);
        return;
    }
    for (size_t i = 0; i < selection.size; ++i) {
        const int32_t group = animated_group_of(scene, selection[i]);
        if (group < 0) continue;
        // Two selected models of one group draw its frames once.
        bool seen = false;
        for (size_t j = 0; j < i && !seen; ++j)
            seen = animated_group_of(scene, selection[j]) == group;
        if (!seen) add_node(scene, animator, time, uint32_t(group), lines);
    }
}

void FramesView::add_node(const fb::Scene& scene, const NodeAnimator& animator, double time,
                          uint32_t n, DebugLines& lines) const {
    static_assert(sizeof(fb::Vec3) == sizeof(glm::vec3));
    const glm::vec3* points = reinterpret_cast<const glm::vec3*>(scene.curve_points()->data());
    const fb::Node& node = *scene.nodes()->Get(n);
    add_axes(animator.worlds()[n], length_, lines);
    for (uint32_t k = 0; k < node.op_count(); ++k) {
        const uint32_t op_index = node.first_op() + k;
        const fb::AnimOp& op = *scene.anim_ops()->Get(op_index);
        if (op.kind() != fb::AnimOpKind::Curve) continue;
        const glm::mat4 placement = animator.prefix(n, k, time);
        // A course-aligned op's frame depends on the path taken so far, so its frames are the
        // ones the model has at those points during the first loop; any other curve shows the
        // per-time frame align="true" gives, aligned or not, so that a wrong tangent shows.
        const int32_t course = course_frames_[op_index];
        for (int i = 0; i < kCurveFrames; ++i) {
            // (For the per-time frame, a period of 1 makes the time the loop fraction.)
            const glm::mat4 frame =
                course >= 0 ? curve_op_matrix(scene, op, course, op.period() * i / kCurveFrames)
                            : anim::curve_matrix(points + op.index(), op.count(), 1.0, true,
                                                 double(i) / kCurveFrames);
            add_axes(placement * frame, length_, lines);
        }
    }
}

} // namespace orrery
