#include "tessellate/grid_primitives.h"
#include "tessellate/grid_strips.h"
#include "tessellate/primitives.h"
#include "tessellate/ring_angle.h"

#include <vector>

namespace orrery {

// Vertices: (slices + 1)·(stacks − 1) on the inner rings (the seam column duplicated for its
// UVs) plus one vertex per slice at each pole (each with the u of its slice's centre), so
// 2·slices + (slices + 1)·(stacks − 1). Triangles: 2·slices·(stacks − 1), none degenerate.
// Normals are the exact unit directions from the centre. UV: u = slice / slices around from +Z
// towards +X, v = stack / stacks from the south pole (0) to the north pole (1): an
// equirectangular image wraps the right way round.
Mesh make_sphere(float radius, int slices, int stacks) {
    return make_grid_mesh(SphereGrid{radius, slices, stacks});
}

uint64_t SphereGrid::vertex_count() const {
    return 2 * uint64_t(slices) + uint64_t(slices + 1) * uint64_t(stacks - 1);
}

uint64_t SphereGrid::triangle_count() const {
    return 2 * uint64_t(slices) * uint64_t(stacks - 1);
}

// Vertex order: the south pole's vertices, the rings as a strip grid (slices across, the rings
// from south to north down), the north pole's. Triangle order: the grid's strips, with the caps
// as its south and north triangles.
void SphereGrid::tessellate(const GridTarget& target) const {
    const uint32_t inner = static_cast<uint32_t>(stacks) - 1; // rings between the poles
    const StripGrid grid = strip_grid(static_cast<uint32_t>(slices), inner);
    // Directions around and up, computed once per slice and per ring (the same arithmetic per
    // vertex as computing them there, so the same bits).
    std::vector<glm::vec2> around(slices + 1);
    std::vector<float> u(slices + 1);
    for (int i = 0; i <= slices; ++i) {
        around[i] = ring_direction(i, slices);
        u[i] = static_cast<float>(i) / slices;
    }
    std::vector<glm::vec3> up(stacks); // (cos φ, sin φ, v) of ring j
    for (int j = 1; j < stacks; ++j) {
        const double phi = -M_PI / 2.0 + M_PI * static_cast<double>(j) / stacks;
        up[j] = {static_cast<float>(std::cos(phi)), static_cast<float>(std::sin(phi)),
                 static_cast<float>(j) / stacks};
    }

    const uint32_t south = 0, rings = static_cast<uint32_t>(slices),
                   north = rings + grid.vertex_count();
    fill_grid(
        target,
        [&](auto& put) {
            auto pole = [&](int i, float y) {
                Vertex v;
                v.normal = {0.0f, y, 0.0f};
                v.position = {0.0f, y * radius, 0.0f};
                v.uv = {(static_cast<float>(i) + 0.5f) / slices, y > 0 ? 1.0f : 0.0f};
                put(v);
            };
            for (int i = 0; i < slices; ++i)
                pole(i, -1.0f);
            for_each_strip_vertex(grid, [&](uint32_t i, uint32_t r) {
                const glm::vec3 ring = up[r + 1];
                Vertex v;
                v.normal = glm::vec3(ring.x * around[i].x, ring.y, ring.x * around[i].y);
                v.position = radius * v.normal;
                v.uv = {u[i], ring.z};
                put(v);
            });
            for (int i = 0; i < slices; ++i)
                pole(i, 1.0f);
        },
        [&](uint32_t* out) {
            // Bands between rings r and r + 1: corners a b c d counter-clockwise from outside.
            for_each_strip_cell(
                grid,
                [&](uint32_t, uint32_t, uint32_t a, uint32_t b, uint32_t c, uint32_t d) {
                    out = put_indices(
                        out, {rings + a, rings + b, rings + d, rings + b, rings + c, rings + d});
                },
                // South cap: pole, then the first ring's right and left corners.
                [&](uint32_t i, uint32_t a, uint32_t b) {
                    out = put_indices(out, {south + i, rings + b, rings + a});
                },
                // North cap: the last ring's left and right corners, then the pole.
                [&](uint32_t i, uint32_t d, uint32_t c) {
                    out = put_indices(out, {rings + d, rings + c, north + i});
                });
        });
}

} // namespace orrery
