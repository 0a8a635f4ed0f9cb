#include "geometry/face_grid.h"
#include "geometry/primitives.h"

namespace orrery {

// (divisions + 1)² vertices, 2·divisions² triangles, normal +Y, facing up. UV: u along +X,
// v along −Z, so an image lies upright seen from above with +Z towards the viewer.
Mesh make_plane(float length, int divisions) {
    Mesh mesh;
    append_face_grid(mesh, {1, 1.0f, 0, 1.0f, 2, -1.0f, 0.0f}, length, divisions);
    return mesh;
}

} // namespace orrery
