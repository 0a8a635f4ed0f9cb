// Internal to tessellate/: directions around the Y axis, shared by sphere and cone.
#pragma once

#include <glm/vec2.hpp>

#include <cmath>

namespace orrery {

// (sin θ, cos θ) for θ = 2π·i/slices: slice 0 points along +Z and slices advance towards +X,
// as the course's generators do. The index wraps, so the seam column i = slices is
// bit-identical to column 0 and meshes weld there.
inline glm::vec2 ring_direction(int i, int slices) {
    const double theta = 2.0 * M_PI * static_cast<double>(i % slices) / static_cast<double>(slices);
    return {static_cast<float>(std::sin(theta)), static_cast<float>(std::cos(theta))};
}

// The same direction half a slice further on: where a pole or apex vertex of slice i looks.
inline glm::vec2 ring_mid_direction(int i, int slices) {
    const double theta = 2.0 * M_PI * (static_cast<double>(i) + 0.5) / static_cast<double>(slices);
    return {static_cast<float>(std::sin(theta)), static_cast<float>(std::cos(theta))};
}

} // namespace orrery
