#include "animation.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace orrery::anim {

double loop_fraction(double time, double period) {
    double f = std::fmod(time / period, 1.0);
    if (f < 0) f += 1.0;
    // For a tiny negative time f + 1 rounds to exactly 1: that is the start of the loop.
    return f >= 1.0 ? 0.0 : f;
}

CurveSample catmull_rom_loop(const glm::vec3* points, size_t count, double s) {
    const double scaled = s * static_cast<double>(count);
    size_t segment = static_cast<size_t>(std::floor(scaled)) % count;
    const float t = static_cast<float>(scaled - std::floor(scaled));
    const glm::vec3& p0 = points[(segment + count - 1) % count];
    const glm::vec3& p1 = points[segment];
    const glm::vec3& p2 = points[(segment + 1) % count];
    const glm::vec3& p3 = points[(segment + 2) % count];
    // The Catmull-Rom basis with tension 0.5, as the course's notes write it.
    const glm::vec3 a = -0.5f * p0 + 1.5f * p1 - 1.5f * p2 + 0.5f * p3;
    const glm::vec3 b = p0 - 2.5f * p1 + 2.0f * p2 - 0.5f * p3;
    const glm::vec3 c = -0.5f * p0 + 0.5f * p2;
    const glm::vec3 d = p1;
    return {((a * t + b) * t + c) * t + d, (3.0f * a * t + 2.0f * b) * t + c};
}

glm::mat4 spin_matrix(const glm::vec3& axis, double period, double time) {
    const double angle = 2.0 * M_PI * loop_fraction(time, period);
    return glm::rotate(glm::mat4(1.0f), static_cast<float>(angle), glm::normalize(axis));
}

glm::mat4 curve_matrix(const glm::vec3* points, size_t count, double period, bool align,
                       double time) {
    const CurveSample sample = catmull_rom_loop(points, count, loop_fraction(time, period));
    glm::mat4 m = glm::translate(glm::mat4(1.0f), sample.position);
    if (!align) return m;
    const float length = glm::length(sample.tangent);
    if (!(length > 1e-12f)) return m; // the curve stands still here: keep the object as it is
    const glm::vec3 x = sample.tangent / length;
    const glm::vec3 up = std::abs(x.y) < 0.999f ? glm::vec3(0, 1, 0) : glm::vec3(0, 0, 1);
    const glm::vec3 z = glm::normalize(glm::cross(x, up));
    const glm::vec3 y = glm::cross(z, x);
    m[0] = glm::vec4(x, 0.0f);
    m[1] = glm::vec4(y, 0.0f);
    m[2] = glm::vec4(z, 0.0f);
    return m;
}

} // namespace orrery::anim
