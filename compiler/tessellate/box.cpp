#include "tessellate/face_grid.h"
#include "tessellate/grid_primitives.h"
#include "tessellate/primitives.h"

namespace orrery {
namespace {

constexpr FaceGrid kFaces[] = {
    {0, 1.0f, 2, -1.0f, 1, 1.0f, 1.0f},  // +X
    {0, -1.0f, 2, 1.0f, 1, 1.0f, 1.0f},  // −X
    {1, 1.0f, 0, 1.0f, 2, -1.0f, 1.0f},  // +Y
    {1, -1.0f, 0, 1.0f, 2, 1.0f, 1.0f},  // −Y
    {2, 1.0f, 0, 1.0f, 1, 1.0f, 1.0f},   // +Z
    {2, -1.0f, 0, -1.0f, 1, 1.0f, 1.0f}, // −Z
};

} // namespace

// Six faces of (divisions + 1)² vertices each (a face's own normal needs its own vertices),
// 12·divisions² triangles. Each face's UVs span [0,1]², upright seen from outside; the top and
// bottom faces read with −Z and +Z as their "up".
Mesh make_box(float length, int divisions) {
    return make_grid_mesh(BoxGrid{length, divisions});
}

uint64_t BoxGrid::vertex_count() const {
    return 6 * uint64_t(divisions + 1) * uint64_t(divisions + 1);
}

uint64_t BoxGrid::triangle_count() const {
    return 12 * uint64_t(divisions) * uint64_t(divisions);
}

// The faces one after another, each a strip grid.
void BoxGrid::tessellate(const GridTarget& target) const {
    fill_grid(
        target,
        [&](auto& put) {
            for (const FaceGrid& face : kFaces)
                face_grid_vertices(face, length, divisions, put);
        },
        [&](uint32_t* out) {
            const uint32_t per_face =
                static_cast<uint32_t>(face_strip_grid(divisions).vertex_count());
            for (uint32_t f = 0; f < 6; ++f)
                out = face_grid_indices(kFaces[f], divisions, f * per_face, out);
        });
}

} // namespace orrery
