#include "geometry/primitives.h"
#include "geometry/ring_angle.h"

namespace orrery {
namespace {

void append_ring_face(Mesh& mesh, float inner, float outer, int slices, float facing) {
    const uint32_t base = static_cast<uint32_t>(mesh.vertices.size());
    for (int i = 0; i <= slices; ++i) {
        const glm::vec2 around = ring_direction(i, slices);
        const float v = static_cast<float>(i) / slices;
        mesh.vertices.push_back(
            {{inner * around.x, 0.0f, inner * around.y}, {0.0f, facing, 0.0f}, {0.0f, v}});
        mesh.vertices.push_back(
            {{outer * around.x, 0.0f, outer * around.y}, {0.0f, facing, 0.0f}, {1.0f, v}});
    }
    for (uint32_t i = 0; i < static_cast<uint32_t>(slices); ++i) {
        // in/out of this slice and the next; seen from above, going round is clockwise.
        const uint32_t in0 = base + 2 * i, out0 = in0 + 1, in1 = in0 + 2, out1 = in0 + 3;
        if (facing > 0) {
            mesh.indices.insert(mesh.indices.end(), {in0, out0, out1});
            if (inner > 0) mesh.indices.insert(mesh.indices.end(), {in0, out1, in1});
        } else {
            mesh.indices.insert(mesh.indices.end(), {in0, out1, out0});
            if (inner > 0) mesh.indices.insert(mesh.indices.end(), {in0, in1, out1});
        }
    }
}

} // namespace

// A flat ring in the XZ plane between `inner` and `outer` radius (inner 0 makes a disc),
// visible from both sides: an upper face (normal +Y) and a lower one (−Y) with their own
// vertices. 4·(slices + 1) vertices; 4·slices triangles, 2·slices for a disc. UV: u runs
// across the ring from the inner edge (0) to the outer (1), so a one-row image of bands maps
// onto planetary rings; v goes round from +Z towards +X.
Mesh make_ring(float inner, float outer, int slices) {
    Mesh mesh;
    append_ring_face(mesh, inner, outer, slices, 1.0f);
    append_ring_face(mesh, inner, outer, slices, -1.0f);
    return mesh;
}

} // namespace orrery
