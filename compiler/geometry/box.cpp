#include "geometry/face_grid.h"
#include "geometry/primitives.h"

namespace orrery {

// Six faces of (divisions + 1)² vertices each (a face's own normal needs its own vertices),
// 12·divisions² triangles. Each face's UVs span [0,1]², upright seen from outside; the top and
// bottom faces read with −Z and +Z as their "up".
Mesh make_box(float length, int divisions) {
    static constexpr FaceGrid kFaces[] = {
        {0, 1.0f, 2, -1.0f, 1, 1.0f, 1.0f},  // +X
        {0, -1.0f, 2, 1.0f, 1, 1.0f, 1.0f},  // −X
        {1, 1.0f, 0, 1.0f, 2, -1.0f, 1.0f},  // +Y
        {1, -1.0f, 0, 1.0f, 2, 1.0f, 1.0f},  // −Y
        {2, 1.0f, 0, 1.0f, 1, 1.0f, 1.0f},   // +Z
        {2, -1.0f, 0, -1.0f, 1, 1.0f, 1.0f}, // −Z
    };
    Mesh mesh;
    for (const FaceGrid& face : kFaces)
        append_face_grid(mesh, face, length, divisions);
    return mesh;
}

} // namespace orrery
