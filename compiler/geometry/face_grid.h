// Internal to geometry: the square grid that plane and box faces are made of.
#pragma once

#include "geometry/mesh.h"

namespace orrery {

// One face of an axis-aligned square of side `length`, facing `normal_sign` along axis
// `normal_axis` and lying at `offset`·length/2 along it (1 for a box face, 0 for a plane). The grid
// runs along `u_axis` (u_sign) and `v_axis` (v_sign), which must satisfy u × v = normal so that
// triangles are counter-clockwise seen from outside.
struct FaceGrid {
    int normal_axis;
    float normal_sign;
    int u_axis;
    float u_sign;
    int v_axis;
    float v_sign;
    float offset;
};

// Appends (divisions + 1)² vertices and 2·divisions² triangles. Coordinates are computed as
// (2i − divisions)·step so that faces sharing an edge produce bit-identical positions there.
void append_face_grid(Mesh& mesh, const FaceGrid& face, float length, int divisions);

} // namespace orrery
