#include "geometry/primitives.h"
#include "geometry/ring_angle.h"

namespace orrery {
namespace {

// A cap at height y facing `facing` (+1 up, −1 down): a centre and `slices` rim vertices, the
// disc mapped onto the centre of the image.
void append_cap(Mesh& mesh, float radius, float y, float facing, int slices) {
    const uint32_t centre = static_cast<uint32_t>(mesh.vertices.size());
    mesh.vertices.push_back({{0.0f, y, 0.0f}, {0.0f, facing, 0.0f}, {0.5f, 0.5f}});
    for (int i = 0; i < slices; ++i) {
        const glm::vec2 around = ring_direction(i, slices);
        mesh.vertices.push_back({{radius * around.x, y, radius * around.y},
                                 {0.0f, facing, 0.0f},
                                 {0.5f + 0.5f * around.x, 0.5f - 0.5f * facing * around.y}});
    }
    const uint32_t n = static_cast<uint32_t>(slices);
    for (uint32_t i = 0; i < n; ++i) {
        const uint32_t here = centre + 1 + i, next = centre + 1 + (i + 1) % n;
        if (facing > 0)
            mesh.indices.insert(mesh.indices.end(), {centre, here, next});
        else
            mesh.indices.insert(mesh.indices.end(), {centre, next, here});
    }
}

} // namespace

// A cylinder around the Y axis centred on the origin, from −height/2 to height/2.
// Vertices: two caps of 1 + slices, and the side's (slices + 1)·(stacks + 1) (seam duplicated):
// 2 + 2·slices + (slices + 1)·(stacks + 1). Triangles: 2·slices·(stacks + 1). Side normals
// are horizontal; cap normals ±Y. UV: the side as the sphere's (u around from +Z towards +X,
// v up), each cap a disc in the centre of the image, upright seen from outside.
Mesh make_cylinder(float radius, float height, int slices, int stacks) {
    Mesh mesh;
    const float half = 0.5f * height;
    append_cap(mesh, radius, half, 1.0f, slices);
    append_cap(mesh, radius, -half, -1.0f, slices);
    const uint32_t side = static_cast<uint32_t>(mesh.vertices.size());
    const uint32_t row = static_cast<uint32_t>(slices) + 1;
    for (int j = 0; j <= stacks; ++j) {
        const float t = static_cast<float>(j) / static_cast<float>(stacks);
        const float y = j == stacks ? half : -half + height * t;
        for (int i = 0; i <= slices; ++i) {
            const glm::vec2 around = ring_direction(i, slices);
            mesh.vertices.push_back({{radius * around.x, y, radius * around.y},
                                     {around.x, 0.0f, around.y},
                                     {static_cast<float>(i) / slices, t}});
        }
    }
    for (uint32_t j = 0; j < static_cast<uint32_t>(stacks); ++j)
        for (uint32_t i = 0; i < static_cast<uint32_t>(slices); ++i) {
            uint32_t a = side + j * row + i, b = a + 1, d = a + row, c = d + 1;
            mesh.indices.insert(mesh.indices.end(), {a, b, d, b, c, d});
        }
    return mesh;
}

} // namespace orrery
