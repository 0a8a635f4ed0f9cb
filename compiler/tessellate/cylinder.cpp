#include "tessellate/grid_primitives.h"
#include "tessellate/grid_strips.h"
#include "tessellate/primitives.h"
#include "tessellate/ring_angle.h"

#include <vector>

namespace orrery {

// A cylinder around the Y axis centred on the origin, from −height/2 to height/2.
// Vertices: two caps of 1 + slices, and the side's (slices + 1)·(stacks + 1) (seam duplicated):
// 2 + 2·slices + (slices + 1)·(stacks + 1). Triangles: 2·slices·(stacks + 1). Side normals
// are horizontal; cap normals ±Y. UV: the side as the sphere's (u around from +Z towards +X,
// v up), each cap a disc in the centre of the image, upright seen from outside.
Mesh make_cylinder(float radius, float height, int slices, int stacks) {
    return make_grid_mesh(CylinderGrid{radius, height, slices, stacks});
}

uint64_t CylinderGrid::vertex_count() const {
    return 2 + 2 * uint64_t(slices) + uint64_t(slices + 1) * uint64_t(stacks + 1);
}

uint64_t CylinderGrid::triangle_count() const {
    return 2 * uint64_t(slices) * uint64_t(stacks + 1);
}

// Vertex order: the top cap (centre, rim), the bottom cap, the side as a strip grid (slices
// across, rings from the bottom up). Triangle order: each cap as a fan, then the side's strips.
void CylinderGrid::tessellate(const GridTarget& target) const {
    const float half = 0.5f * height;
    const StripGrid grid =
        strip_grid(static_cast<uint32_t>(slices), static_cast<uint32_t>(stacks) + 1);
    std::vector<glm::vec2> around(slices + 1);
    for (int i = 0; i <= slices; ++i)
        around[i] = ring_direction(i, slices);

    const uint32_t n = static_cast<uint32_t>(slices), side = 2 * (1 + n);
    fill_grid(
        target,
        [&](auto& put) {
            // A cap at height y facing `facing` (+1 up, −1 down): a centre and `slices` rim
            // vertices, the disc mapped onto the centre of the image.
            for (const float facing : {1.0f, -1.0f}) {
                const float y = facing * half;
                put({{0.0f, y, 0.0f}, {0.0f, facing, 0.0f}, {0.5f, 0.5f}});
                for (int i = 0; i < slices; ++i)
                    put({{radius * around[i].x, y, radius * around[i].y},
                         {0.0f, facing, 0.0f},
                         {0.5f + 0.5f * around[i].x, 0.5f - 0.5f * facing * around[i].y}});
            }
            for_each_strip_vertex(grid, [&](uint32_t i, uint32_t j) {
                const float t = static_cast<float>(j) / static_cast<float>(stacks);
                const float y = j == static_cast<uint32_t>(stacks) ? half : -half + height * t;
                put({{radius * around[i].x, y, radius * around[i].y},
                     {around[i].x, 0.0f, around[i].y},
                     {static_cast<float>(i) / slices, t}});
            });
        },
        [&](uint32_t* out) {
            for (const uint32_t centre : {0u, 1 + n}) {
                const bool up = centre == 0;
                for (uint32_t i = 0; i < n; ++i) {
                    const uint32_t here = centre + 1 + i, next = centre + 1 + (i + 1) % n;
                    out = up ? put_indices(out, {centre, here, next})
                             : put_indices(out, {centre, next, here});
                }
            }
            for_each_strip_cell(
                grid, [&](uint32_t, uint32_t, uint32_t a, uint32_t b, uint32_t c, uint32_t d) {
                    a += side, b += side, c += side, d += side;
                    out = put_indices(out, {a, b, d, b, c, d});
                });
        });
}

} // namespace orrery
