#include "geometry/face_grid.h"

namespace orrery {

void append_face_grid(Mesh& mesh, const FaceGrid& face, float length, int divisions) {
    const float step = length / (2.0f * static_cast<float>(divisions));
    const float half = static_cast<float>(divisions) * step;
    const uint32_t base = static_cast<uint32_t>(mesh.vertices.size());
    const uint32_t row = static_cast<uint32_t>(divisions) + 1;

    glm::vec3 normal(0.0f);
    normal[face.normal_axis] = face.normal_sign;
    for (int j = 0; j <= divisions; ++j) {
        for (int i = 0; i <= divisions; ++i) {
            Vertex v;
            v.position[face.normal_axis] = face.normal_sign * face.offset * half;
            // + 0.0f turns −0 into +0: faces meeting at an edge must agree bit for bit.
            v.position[face.u_axis] =
                face.u_sign * static_cast<float>(2 * i - divisions) * step + 0.0f;
            v.position[face.v_axis] =
                face.v_sign * static_cast<float>(2 * j - divisions) * step + 0.0f;
            v.normal = normal;
            v.uv = {static_cast<float>(i) / static_cast<float>(divisions),
                    static_cast<float>(j) / static_cast<float>(divisions)};
            mesh.vertices.push_back(v);
        }
    }
    // Cell corners a (i, j), b (i+1, j), c (i+1, j+1), d (i, j+1), counter-clockwise from
    // outside. The course's reference images split every cell along the diagonal that joins
    // its lowest corner to its highest in world coordinates: a–c when u and v run the same
    // way along their axes, b–d otherwise.
    const bool split_ac = face.u_sign == face.v_sign;
    for (uint32_t j = 0; j < static_cast<uint32_t>(divisions); ++j) {
        for (uint32_t i = 0; i < static_cast<uint32_t>(divisions); ++i) {
            uint32_t a = base + j * row + i, b = a + 1, d = a + row, c = d + 1;
            if (split_ac)
                mesh.indices.insert(mesh.indices.end(), {a, b, c, a, c, d});
            else
                mesh.indices.insert(mesh.indices.end(), {a, b, d, b, c, d});
        }
    }
}

} // namespace orrery
