#include "anim/curve_op.h"

#include "animation.h"
#include "course_align.h"

namespace orrery {

std::vector<int32_t> course_frames_by_op(const fb::Scene& scene) {
    std::vector<int32_t> out(scene.anim_ops()->size(), -1);
    if (!scene.course_frames()) return out;
    for (uint32_t i = 0; i < scene.course_frames()->size(); ++i)
        out[scene.course_frames()->Get(i)->op()] = static_cast<int32_t>(i);
    return out;
}

int32_t course_frames_of(const fb::Scene& scene, uint32_t op) {
    if (!scene.course_frames()) return -1;
    for (uint32_t i = 0; i < scene.course_frames()->size(); ++i)
        if (scene.course_frames()->Get(i)->op() == op) return static_cast<int32_t>(i);
    return -1;
}

glm::mat4 curve_op_matrix(const fb::Scene& scene, const fb::AnimOp& op, int32_t frames,
                          double time) {
    // Vec3 structs are three floats, laid out exactly as glm::vec3.
    static_assert(sizeof(fb::Vec3) == sizeof(glm::vec3));
    const glm::vec3* points =
        reinterpret_cast<const glm::vec3*>(scene.curve_points()->data()) + op.index();
    if (frames < 0) return anim::curve_matrix(points, op.count(), op.period(), op.align(), time);
    const fb::CourseFrames& f = *scene.course_frames()->Get(static_cast<uint32_t>(frames));
    const glm::vec3* ups =
        reinterpret_cast<const glm::vec3*>(scene.course_up()->data()) + f.first();
    return anim::course_curve_matrix(points, op.count(), op.period(), ups, f.count(), time);
}

} // namespace orrery
