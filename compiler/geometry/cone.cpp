#include "geometry/primitives.h"
#include "geometry/ring_angle.h"

#include <glm/geometric.hpp>

namespace orrery {

// Vertices: the base's centre and `slices` rim vertices (normal −Y), then the side's `stacks`
// rings of slices + 1 (seam duplicated for its UVs) and one apex vertex per slice:
// 1 + slices + (slices + 1)·stacks + slices. Triangles: slices on the base, slices·(2·stacks − 1)
// on the side, 2·slices·stacks in all.
// Side normals are perpendicular to the slanted surface, (h·sin θ, r, h·cos θ) normalised; an
// apex vertex takes the normal of its slice's centre. UV: the base maps the disc onto the
// centre of the image seen from below; the side has u = slice / slices from +Z towards +X and
// v = height fraction, like the sphere.
Mesh make_cone(float radius, float height, int slices, int stacks) {
    Mesh mesh;
    auto side_normal = [&](glm::vec2 around) {
        return glm::normalize(glm::vec3(height * around.x, radius, height * around.y));
    };

    mesh.vertices.push_back({{0.0f, 0.0f, 0.0f}, {0.0f, -1.0f, 0.0f}, {0.5f, 0.5f}});
    for (int i = 0; i < slices; ++i) {
        const glm::vec2 around = ring_direction(i, slices);
        mesh.vertices.push_back({{radius * around.x, 0.0f, radius * around.y},
                                 {0.0f, -1.0f, 0.0f},
                                 {0.5f + 0.5f * around.x, 0.5f + 0.5f * around.y}});
    }
    const uint32_t side = static_cast<uint32_t>(mesh.vertices.size());
    for (int j = 0; j < stacks; ++j) {
        const float t = static_cast<float>(j) / static_cast<float>(stacks);
        for (int i = 0; i <= slices; ++i) {
            const glm::vec2 around = ring_direction(i, slices);
            const float r = radius * (1.0f - t);
            mesh.vertices.push_back({{r * around.x, height * t, r * around.y},
                                     side_normal(around),
                                     {static_cast<float>(i) / slices, t}});
        }
    }
    const uint32_t apex = static_cast<uint32_t>(mesh.vertices.size());
    for (int i = 0; i < slices; ++i)
        mesh.vertices.push_back({{0.0f, height, 0.0f},
                                 side_normal(ring_mid_direction(i, slices)),
                                 {(static_cast<float>(i) + 0.5f) / slices, 1.0f}});

    const uint32_t n = static_cast<uint32_t>(slices);
    const uint32_t row = n + 1;
    for (uint32_t i = 0; i < n; ++i) {
        // Base, counter-clockwise seen from below: centre, next rim vertex, this one.
        mesh.indices.insert(mesh.indices.end(), {0, 1 + (i + 1) % n, 1 + i});
        for (uint32_t j = 0; j + 1 < static_cast<uint32_t>(stacks); ++j) {
            uint32_t a = side + j * row + i, b = a + 1, d = a + row, c = d + 1;
            mesh.indices.insert(mesh.indices.end(), {a, b, d, b, c, d});
        }
        uint32_t a = side + (static_cast<uint32_t>(stacks) - 1) * row + i;
        mesh.indices.insert(mesh.indices.end(), {a, a + 1, apex + i});
    }
    return mesh;
}

} // namespace orrery
