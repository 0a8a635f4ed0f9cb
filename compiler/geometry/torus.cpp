#include "geometry/primitives.h"
#include "geometry/ring_angle.h"

namespace orrery {

// A torus around the Y axis: the tube's centre circle has `radius`, the tube `tube_radius`.
// (slices + 1)·(stacks + 1) vertices (both seams duplicated for their UVs), 2·slices·stacks
// triangles. `slices` go around Y from +Z towards +X, `stacks` around the tube starting on
// the outer equator and rising. Normals point from the tube's centre circle. UV: u = slice /
// slices, v = stack / stacks.
Mesh make_torus(float radius, float tube_radius, int slices, int stacks) {
    Mesh mesh;
    const uint32_t row = static_cast<uint32_t>(slices) + 1;
    for (int j = 0; j <= stacks; ++j) {
        const glm::vec2 tube = ring_direction(j, stacks); // (sin φ, cos φ)
        for (int i = 0; i <= slices; ++i) {
            const glm::vec2 around = ring_direction(i, slices);
            const glm::vec3 normal(tube.y * around.x, tube.x, tube.y * around.y);
            const glm::vec3 centre(radius * around.x, 0.0f, radius * around.y);
            mesh.vertices.push_back(
                {centre + tube_radius * normal,
                 normal,
                 {static_cast<float>(i) / slices, static_cast<float>(j) / stacks}});
        }
    }
    for (uint32_t j = 0; j < static_cast<uint32_t>(stacks); ++j)
        for (uint32_t i = 0; i < static_cast<uint32_t>(slices); ++i) {
            uint32_t a = j * row + i, b = a + 1, d = a + row, c = d + 1;
            mesh.indices.insert(mesh.indices.end(), {a, b, d, b, c, d});
        }
    return mesh;
}

} // namespace orrery
