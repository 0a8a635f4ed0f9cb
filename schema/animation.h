// What the blob's animation ops mean: the one implementation of timed rotations and
// Catmull-Rom curves, shared by the compiler (bounds, matrices at t = 0) and the runtime (every
// frame). Pure functions of their arguments and the time, so any frame can be computed alone.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <cstddef>

namespace orrery::anim {

struct CurveSample {
    glm::vec3 position;
    glm::vec3 tangent; // derivative within the segment (d/dt, t ∈ [0,1)); not normalised
};

// The closed Catmull-Rom loop (tension 0.5) through `count` >= 4 points at loop fraction
// `s` in [0, 1): segment i runs from point i to point i + 1, the whole loop once per unit.
CurveSample catmull_rom_loop(const glm::vec3* points, size_t count, double s);

// The fraction of a period elapsed at `time`, in [0, 1), for any time including negative.
double loop_fraction(double time, double period);

// glRotate(360° · time / period, axis).
glm::mat4 spin_matrix(const glm::vec3& axis, double period, double time);

// A translation to the curve's point at `time`; with `align`, also a rotation that turns the
// object's X axis along the tangent, its Y axis as close to world +Y as the tangent allows
// (Z = X × Y). Where the tangent is (nearly) vertical, the frame turns towards world +Z
// instead, so the matrix is never NaN; the result depends only on the time.
glm::mat4 curve_matrix(const glm::vec3* points, size_t count, double period, bool align,
                       double time);

} // namespace orrery::anim
