#include "tessellate/grid_primitives.h"
#include "tessellate/primitives.h"
#include "tessellate/ring_angle.h"

namespace orrery {

// A flat ring in the XZ plane between `inner` and `outer` radius (inner 0 makes a disc),
// visible from both sides: an upper face (normal +Y) and a lower one (−Y) with their own
// vertices. 4·(slices + 1) vertices; 4·slices triangles, 2·slices for a disc. UV: u runs
// across the ring from the inner edge (0) to the outer (1), so a one-row image of bands maps
// onto planetary rings; v goes round from +Z towards +X.
Mesh make_ring(float inner, float outer, int slices) {
    return make_grid_mesh(RingGrid{inner, outer, slices});
}

uint64_t RingGrid::vertex_count() const {
    return 4 * uint64_t(slices + 1);
}

uint64_t RingGrid::triangle_count() const {
    return (inner > 0 ? 4 : 2) * uint64_t(slices);
}

// Each face is one row of cells, written round in order: every vertex is used by consecutive
// triangles, which is already the best order a vertex cache can have for it.
void RingGrid::tessellate(const GridTarget& target) const {
    fill_grid(
        target,
        [&](auto& put) {
            for (const float facing : {1.0f, -1.0f})
                for (int i = 0; i <= slices; ++i) {
                    const glm::vec2 around = ring_direction(i, slices);
                    const float v = static_cast<float>(i) / slices;
                    put({{inner * around.x, 0.0f, inner * around.y},
                         {0.0f, facing, 0.0f},
                         {0.0f, v}});
                    put({{outer * around.x, 0.0f, outer * around.y},
                         {0.0f, facing, 0.0f},
                         {1.0f, v}});
                }
        },
        [&](uint32_t* out) {
            const uint32_t face = 2 * (static_cast<uint32_t>(slices) + 1);
            for (const uint32_t base : {0u, face})
                for (uint32_t i = 0; i < static_cast<uint32_t>(slices); ++i) {
                    // in/out of this slice and the next; seen from above, going round is
                    // clockwise.
                    const uint32_t in0 = base + 2 * i, out0 = in0 + 1, in1 = in0 + 2,
                                   out1 = in0 + 3;
                    if (base == 0) {
                        out = put_indices(out, {in0, out0, out1});
                        if (inner > 0) out = put_indices(out, {in0, out1, in1});
                    } else {
                        out = put_indices(out, {in0, out1, out0});
                        if (inner > 0) out = put_indices(out, {in0, in1, out1});
                    }
                }
        });
}

} // namespace orrery
