#include "ir/mesh.h"

#include <meshoptimizer.h>

#include <glm/common.hpp>

namespace orrery {

Bounds mesh_bounds(const Mesh& mesh) {
    if (mesh.vertices.empty()) return {};
    Bounds b{mesh.vertices[0].position, mesh.vertices[0].position};
    for (const Vertex& v : mesh.vertices) {
        b.min = glm::min(b.min, v.position);
        b.max = glm::max(b.max, v.position);
    }
    return b;
}

void weld_identical_vertices(Mesh& mesh) {
    if (mesh.vertices.empty()) return;
    std::vector<uint32_t> remap(mesh.vertices.size());
    const size_t unique =
        meshopt_generateVertexRemap(remap.data(), mesh.indices.data(), mesh.indices.size(),
                                    mesh.vertices.data(), mesh.vertices.size(), sizeof(Vertex));
    std::vector<Vertex> vertices;
    vertices.resize(unique);
    meshopt_remapVertexBuffer(vertices.data(), mesh.vertices.data(), mesh.vertices.size(),
                              sizeof(Vertex), remap.data());
    meshopt_remapIndexBuffer(mesh.indices.data(), mesh.indices.data(), mesh.indices.size(),
                             remap.data());
    mesh.vertices = std::move(vertices);
}

} // namespace orrery
