#include "geometry/primitives.h"
#include "geometry/ring_angle.h"

#include <glm/geometric.hpp>

namespace orrery {

// Vertices: (slices + 1)·(stacks − 1) on the inner rings (the seam column duplicated for its
// UVs) plus one vertex per slice at each pole (each with the u of its slice's centre), so
// 2·slices + (slices + 1)·(stacks − 1). Triangles: 2·slices·(stacks − 1), none degenerate.
// Normals are the exact unit directions from the centre. UV: u = slice / slices around from +Z
// towards +X, v = stack / stacks from the south pole (0) to the north pole (1): an
// equirectangular image wraps the right way round.
Mesh make_sphere(float radius, int slices, int stacks) {
    Mesh mesh;
    const uint32_t row = static_cast<uint32_t>(slices) + 1;

    auto ring_vertex = [&](int i, int j) {
        const double phi = -M_PI / 2.0 + M_PI * static_cast<double>(j) / stacks;
        const glm::vec2 around = ring_direction(i, slices);
        const float c = static_cast<float>(std::cos(phi)), s = static_cast<float>(std::sin(phi));
        Vertex v;
        v.normal = glm::vec3(c * around.x, s, c * around.y);
        v.position = radius * v.normal;
        v.uv = {static_cast<float>(i) / slices, static_cast<float>(j) / stacks};
        return v;
    };
    auto pole_vertex = [&](int i, float y) {
        Vertex v;
        v.normal = {0.0f, y, 0.0f};
        v.position = {0.0f, y * radius, 0.0f};
        v.uv = {(static_cast<float>(i) + 0.5f) / slices, y > 0 ? 1.0f : 0.0f};
        return v;
    };

    const uint32_t south = 0;
    for (int i = 0; i < slices; ++i)
        mesh.vertices.push_back(pole_vertex(i, -1.0f));
    const uint32_t rings = static_cast<uint32_t>(mesh.vertices.size());
    for (int j = 1; j < stacks; ++j)
        for (int i = 0; i <= slices; ++i)
            mesh.vertices.push_back(ring_vertex(i, j));
    const uint32_t north = static_cast<uint32_t>(mesh.vertices.size());
    for (int i = 0; i < slices; ++i)
        mesh.vertices.push_back(pole_vertex(i, 1.0f));

    const uint32_t inner = static_cast<uint32_t>(stacks) - 1; // rings between the poles
    for (uint32_t i = 0; i < static_cast<uint32_t>(slices); ++i) {
        // South cap: pole, then the first ring's right and left corners.
        mesh.indices.insert(mesh.indices.end(), {south + i, rings + i + 1, rings + i});
        // Bands between rings r and r + 1: corners a b c d counter-clockwise from outside.
        for (uint32_t r = 0; r + 1 < inner; ++r) {
            uint32_t a = rings + r * row + i, b = a + 1, d = a + row, c = d + 1;
            mesh.indices.insert(mesh.indices.end(), {a, b, d, b, c, d});
        }
        // North cap: the last ring's left and right corners, then the pole.
        uint32_t a = rings + (inner - 1) * row + i;
        mesh.indices.insert(mesh.indices.end(), {a, a + 1, north + i});
    }
    return mesh;
}

} // namespace orrery
