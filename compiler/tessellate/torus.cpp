#include "tessellate/grid_primitives.h"
#include "tessellate/grid_strips.h"
#include "tessellate/primitives.h"
#include "tessellate/ring_angle.h"

#include <vector>

namespace orrery {

// A torus around the Y axis: the tube's centre circle has `radius`, the tube `tube_radius`.
// (slices + 1)·(stacks + 1) vertices (both seams duplicated for their UVs), 2·slices·stacks
// triangles. `slices` go around Y from +Z towards +X, `stacks` around the tube starting on
// the outer equator and rising. Normals point from the tube's centre circle. UV: u = slice /
// slices, v = stack / stacks.
Mesh make_torus(float radius, float tube_radius, int slices, int stacks) {
    return make_grid_mesh(TorusGrid{radius, tube_radius, slices, stacks});
}

uint64_t TorusGrid::vertex_count() const {
    return uint64_t(slices + 1) * uint64_t(stacks + 1);
}

uint64_t TorusGrid::triangle_count() const {
    return 2 * uint64_t(slices) * uint64_t(stacks);
}

// One strip grid: slices across, stacks down.
void TorusGrid::tessellate(const GridTarget& target) const {
    const StripGrid grid =
        strip_grid(static_cast<uint32_t>(slices), static_cast<uint32_t>(stacks) + 1);
    std::vector<glm::vec2> around(slices + 1), tube(stacks + 1); // tube: (sin φ, cos φ)
    for (int i = 0; i <= slices; ++i)
        around[i] = ring_direction(i, slices);
    for (int j = 0; j <= stacks; ++j)
        tube[j] = ring_direction(j, stacks);
    fill_grid(
        target,
        [&](auto& put) {
            for_each_strip_vertex(grid, [&](uint32_t i, uint32_t j) {
                const glm::vec3 normal(tube[j].y * around[i].x, tube[j].x, tube[j].y * around[i].y);
                const glm::vec3 centre(radius * around[i].x, 0.0f, radius * around[i].y);
                put({centre + tube_radius * normal,
                     normal,
                     {static_cast<float>(i) / slices, static_cast<float>(j) / stacks}});
            });
        },
        [&](uint32_t* out) {
            for_each_strip_cell(
                grid, [&](uint32_t, uint32_t, uint32_t a, uint32_t b, uint32_t c, uint32_t d) {
                    out = put_indices(out, {a, b, d, b, c, d});
                });
        });
}

} // namespace orrery
