#include "course_align.h"

#include "animation.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace orrery::anim {
namespace {

// The unit tangent at loop fraction `s`, or zero where the curve stands still.
glm::vec3 unit_tangent(const glm::vec3* points, size_t count, double s) {
    const glm::vec3 t = catmull_rom_loop(points, count, s).tangent;
    const float length = glm::length(t);
    return length > 1e-12f ? t / length : glm::vec3(0.0f);
}

// The signed angle that turns `from` onto `to` about `axis` (all unit, both perpendicular to
// the axis).
float turn_about(const glm::vec3& axis, const glm::vec3& from, const glm::vec3& to) {
    return std::atan2(glm::dot(axis, glm::cross(from, to)), glm::dot(from, to));
}

// The loops completed at `time` (negative before t = 0), consistent with loop_fraction where
// a time just below a loop's start rounds onto it.
double whole_loops(double time, double period) {
    const double q = time / period;
    const double loops = std::floor(q);
    return loop_fraction(time, period) == 0.0 && q - loops > 0.5 ? loops + 1.0 : loops;
}

} // namespace

uint32_t course_align_steps(double period) {
    const double steps = std::round(period * kCourseAlignStepsPerSecond);
    return static_cast<uint32_t>(std::max(1.0, steps));
}

glm::vec3 course_up_step(const glm::vec3& x, const glm::vec3& previous_up) {
    const glm::vec3 z = glm::cross(x, previous_up);
    const float length = glm::length(z);
    // The course's formula would divide by zero here: the frame is undefined, keep the last.
    if (!(length > 1e-6f)) return previous_up;
    return glm::normalize(glm::cross(z / length, x));
}

std::vector<glm::vec3> bake_course_up(const glm::vec3* points, size_t count, double period) {
    const uint32_t steps = course_align_steps(period);
    std::vector<glm::vec3> ups(steps + 1);
    glm::vec3 up(0.0f, 1.0f, 0.0f);
    for (uint32_t k = 0; k <= steps; ++k) {
        // Step k at time k · period / steps; the fraction of step `steps` is 1, loop fraction 0.
        const double s = k == steps ? 0.0 : static_cast<double>(k) / steps;
        up = course_up_step(unit_tangent(points, count, s), up);
        ups[k] = up;
    }
    return ups;
}

glm::mat4 course_curve_matrix(const glm::vec3* points, size_t count, double period,
                              const glm::vec3* ups, size_t up_count, double time) {
    const double s = loop_fraction(time, period);
    const CurveSample sample = catmull_rom_loop(points, count, s);
    glm::mat4 m = glm::translate(glm::mat4(1.0f), sample.position);
    const float length = glm::length(sample.tangent);
    if (!(length > 1e-12f)) return m; // the curve stands still here: keep the object as it is
    const size_t steps = up_count - 1;
    const size_t step = std::min(static_cast<size_t>(std::floor(s * steps)), steps - 1);
    const glm::vec3 x = sample.tangent / length;
    glm::vec3 y = course_up_step(x, ups[step]);
    // Each whole loop before this one turns the frame once more about the tangent.
    const double loops = whole_loops(time, period);
    if (loops != 0.0) {
        const glm::vec3 x0 = unit_tangent(points, count, 0.0);
        const float turn = turn_about(x0, ups[0], ups[steps]);
        const glm::mat4 r = glm::rotate(glm::mat4(1.0f), static_cast<float>(loops) * turn, x);
        y = glm::vec3(r * glm::vec4(y, 0.0f));
    }
    const glm::vec3 z = glm::normalize(glm::cross(x, y));
    if (!(glm::length(z) > 0.5f)) return curve_matrix(points, count, period, true, time);
    m[0] = glm::vec4(x, 0.0f);
    m[1] = glm::vec4(glm::normalize(glm::cross(z, x)), 0.0f);
    m[2] = glm::vec4(z, 0.0f);
    return m;
}

} // namespace orrery::anim
