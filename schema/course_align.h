// The course's align: the frame its engines compute by carrying the previous frame's up vector
// forward (Z = normalize(X × Y_prev), Y = normalize(Z × X), X the curve's unit tangent,
// Y_prev = (0, 1, 0) before the first frame), one step per rendered frame at a fixed rate
// from t = 0. The steps of one loop are baked at compile time (bake_course_up); evaluating a
// time from that table is a pure function of the time, so any frame can still be computed
// alone.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace orrery::anim {

// The rate of the course's engines: one step per frame of a 60 Hz display (GLUT redraws
// from its idle callback, synchronised to the display).
constexpr double kCourseAlignStepsPerSecond = 60.0;

// How many steps one loop of `period` seconds takes: the rate rounded to a whole number of
// steps per loop (at least 1), so that every loop starts on a step.
uint32_t course_align_steps(double period);

// One step: the frame at tangent `x` (unit) from the previous up vector. Where `x` is (nearly)
// parallel to `previous_up` or the curve stands still, the previous up is kept unchanged.
glm::vec3 course_up_step(const glm::vec3& x, const glm::vec3& previous_up);

// The up vectors Y_0 .. Y_N of the N = course_align_steps(period) steps of the first loop at
// times k · period / N; Y_N, one loop on, is the first up of the second loop.
std::vector<glm::vec3> bake_course_up(const glm::vec3* points, size_t count, double period);

// curve_matrix with the course's frame: the translation to the curve's point at `time`, and
// the frame carried from the last step at or before `time`, projected onto the tangent at
// `time`. A loop starts turned about the tangent by the angle from Y_0 to Y_N once more for
// each loop before it (before t = 0, less), as carrying the frame on would turn it.
// `ups` holds `up_count` >= 2 entries as bake_course_up writes them.
glm::mat4 course_curve_matrix(const glm::vec3* points, size_t count, double period,
                              const glm::vec3* ups, size_t up_count, double time);

} // namespace orrery::anim
