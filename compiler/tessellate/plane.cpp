#include "tessellate/face_grid.h"
#include "tessellate/grid_primitives.h"
#include "tessellate/primitives.h"

namespace orrery {
namespace {

constexpr FaceGrid kPlane = {1, 1.0f, 0, 1.0f, 2, -1.0f, 0.0f};

} // namespace

// (divisions + 1)² vertices, 2·divisions² triangles, normal +Y, facing up. UV: u along +X,
// v along −Z, so an image lies upright seen from above with +Z towards the viewer.
Mesh make_plane(float length, int divisions) {
    return make_grid_mesh(PlaneGrid{length, divisions});
}

uint64_t PlaneGrid::vertex_count() const {
    return uint64_t(divisions + 1) * uint64_t(divisions + 1);
}

uint64_t PlaneGrid::triangle_count() const {
    return 2 * uint64_t(divisions) * uint64_t(divisions);
}

void PlaneGrid::tessellate(const GridTarget& target) const {
    fill_grid(
        target, [&](auto& put) { face_grid_vertices(kPlane, length, divisions, put); },
        [&](uint32_t* out) { face_grid_indices(kPlane, divisions, 0, out); });
}

} // namespace orrery
