// Internal to tessellate/: the square grid that plane and box faces are made of.
#pragma once

#include "tessellate/grid_strips.h"
#include "tessellate/grid_target.h"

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

// A face has (divisions + 1)² vertices and 2·divisions² triangles, as a strip grid (grid_strips.h):
// i along u across, j along v down.
inline StripGrid face_strip_grid(int divisions) {
    return strip_grid(static_cast<uint32_t>(divisions), static_cast<uint32_t>(divisions) + 1);
}

// Hands the face's vertices to `put` (grid_target.h) in index order. Coordinates are computed as
// (2i − divisions)·step so that faces sharing an edge produce bit-identical positions there.
template <typename Put>
void face_grid_vertices(const FaceGrid& face, float length, int divisions, Put& put) {
    const float step = length / (2.0f * static_cast<float>(divisions));
    const float half = static_cast<float>(divisions) * step;
    glm::vec3 normal(0.0f);
    normal[face.normal_axis] = face.normal_sign;
    for_each_strip_vertex(face_strip_grid(divisions), [&](uint32_t i, uint32_t j) {
        const int ii = static_cast<int>(i), jj = static_cast<int>(j);
        Vertex v;
        v.position[face.normal_axis] = face.normal_sign * face.offset * half;
        // + 0.0f turns −0 into +0: faces meeting at an edge must agree bit for bit.
        v.position[face.u_axis] =
            face.u_sign * static_cast<float>(2 * ii - divisions) * step + 0.0f;
        v.position[face.v_axis] =
            face.v_sign * static_cast<float>(2 * jj - divisions) * step + 0.0f;
        v.normal = normal;
        v.uv = {static_cast<float>(ii) / static_cast<float>(divisions),
                static_cast<float>(jj) / static_cast<float>(divisions)};
        put(v);
    });
}

// Writes the face's triangles, its vertices numbered from `base`; returns the end.
uint32_t* face_grid_indices(const FaceGrid& face, int divisions, uint32_t base, uint32_t* out);

} // namespace orrery
