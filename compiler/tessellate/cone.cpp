#include "tessellate/grid_primitives.h"
#include "tessellate/grid_strips.h"
#include "tessellate/primitives.h"
#include "tessellate/ring_angle.h"

#include <glm/geometric.hpp>

#include <vector>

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
    return make_grid_mesh(ConeGrid{radius, height, slices, stacks});
}

uint64_t ConeGrid::vertex_count() const {
    return 1 + 2 * uint64_t(slices) + uint64_t(slices + 1) * uint64_t(stacks);
}

uint64_t ConeGrid::triangle_count() const {
    return 2 * uint64_t(slices) * uint64_t(stacks);
}

// Vertex order: the base (centre, rim), the side's rings as a strip grid (slices across, rings
// from the base up), the apex vertices. Triangle order: the base as a fan, then the side's
// strips, with the triangles at the apex as the grid's north ones.
void ConeGrid::tessellate(const GridTarget& target) const {
    const StripGrid grid = strip_grid(static_cast<uint32_t>(slices), static_cast<uint32_t>(stacks));
    auto side_normal = [&](glm::vec2 around) {
        return glm::normalize(glm::vec3(height * around.x, radius, height * around.y));
    };
    std::vector<glm::vec2> around(slices + 1);
    std::vector<glm::vec3> normal(slices + 1);
    for (int i = 0; i <= slices; ++i) {
        around[i] = ring_direction(i, slices);
        normal[i] = side_normal(around[i]);
    }

    const uint32_t n = static_cast<uint32_t>(slices);
    const uint32_t side = 1 + n, apex = side + grid.vertex_count();
    fill_grid(
        target,
        [&](auto& put) {
            put({{0.0f, 0.0f, 0.0f}, {0.0f, -1.0f, 0.0f}, {0.5f, 0.5f}});
            for (int i = 0; i < slices; ++i)
                put({{radius * around[i].x, 0.0f, radius * around[i].y},
                     {0.0f, -1.0f, 0.0f},
                     {0.5f + 0.5f * around[i].x, 0.5f + 0.5f * around[i].y}});
            for_each_strip_vertex(grid, [&](uint32_t i, uint32_t j) {
                const float t = static_cast<float>(j) / static_cast<float>(stacks);
                const float r = radius * (1.0f - t);
                put({{r * around[i].x, height * t, r * around[i].y},
                     normal[i],
                     {static_cast<float>(i) / slices, t}});
            });
            for (int i = 0; i < slices; ++i)
                put({{0.0f, height, 0.0f},
                     side_normal(ring_mid_direction(i, slices)),
                     {(static_cast<float>(i) + 0.5f) / slices, 1.0f}});
        },
        [&](uint32_t* out) {
            // Base, counter-clockwise seen from below: centre, next rim vertex, this one.
            for (uint32_t i = 0; i < n; ++i)
                out = put_indices(out, {0, 1 + (i + 1) % n, 1 + i});
            for_each_strip_cell(
                grid,
                [&](uint32_t, uint32_t, uint32_t a, uint32_t b, uint32_t c, uint32_t d) {
                    out = put_indices(out,
                                      {side + a, side + b, side + d, side + b, side + c, side + d});
                },
                [](uint32_t, uint32_t, uint32_t) {}, // the base is its own fan
                // The last ring's left and right corners, then the apex.
                [&](uint32_t i, uint32_t d, uint32_t c) {
                    out = put_indices(out, {side + d, side + c, apex + i});
                });
        });
}

} // namespace orrery
