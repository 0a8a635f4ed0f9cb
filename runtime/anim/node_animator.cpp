#include "anim/node_animator.h"

#include "anim/curve_op.h"
#include "animation.h"

#include <glm/gtc/type_ptr.hpp>

namespace orrery {
namespace {

glm::mat4 to_glm(const fb::Mat4& m) {
    return glm::make_mat4(m.m()->data());
}

glm::vec3 to_glm(const fb::Vec3& v) {
    return {v.x(), v.y(), v.z()};
}

} // namespace

NodeAnimator::NodeAnimator(const fb::Scene& scene)
    : scene_(scene), course_frames_(course_frames_by_op(scene)) {
    const auto& nodes = *scene.nodes();
    worlds_.resize(nodes.size());
    first_animated_ = nodes.size();
    for (uint32_t i = 0; i < nodes.size(); ++i) {
        worlds_[i] = to_glm(nodes.Get(i)->world());
        if (nodes.Get(i)->op_count() > 0 && first_animated_ == nodes.size()) first_animated_ = i;
    }
}

glm::mat4 NodeAnimator::prefix(uint32_t node_index, uint32_t op_count, double time) const {
    const fb::Node& node = *scene_.nodes()->Get(node_index);
    glm::mat4 m = node.parent() >= 0 ? worlds_[node.parent()] : glm::mat4(1.0f);
    for (uint32_t k = 0; k < op_count; ++k) {
        const uint32_t index = node.first_op() + k;
        const fb::AnimOp& op = *scene_.anim_ops()->Get(index);
        switch (op.kind()) {
        case fb::AnimOpKind::Matrix:
            m = m * to_glm(*scene_.matrices()->Get(op.index()));
            break;
        case fb::AnimOpKind::Spin:
            m = m * anim::spin_matrix(to_glm(op.axis()), op.period(), time);
            break;
        case fb::AnimOpKind::Curve:
            m = m * curve_op_matrix(scene_, op, course_frames_[index], time);
            break;
        }
    }
    return m;
}

void NodeAnimator::evaluate(double time) {
    const auto& nodes = *scene_.nodes();
    for (uint32_t i = first_animated_; i < nodes.size(); ++i)
        worlds_[i] = prefix(i, nodes.Get(i)->op_count(), time);
}

} // namespace orrery
