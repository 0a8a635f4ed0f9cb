#include "tessellate/vertex_cache.h"

#include <meshoptimizer.h>

namespace orrery {

void optimize_vertex_order(Mesh& mesh) {
    std::vector<uint32_t> indices(mesh.indices.size());
    meshopt_optimizeVertexCache(indices.data(), mesh.indices.data(), mesh.indices.size(),
                                mesh.vertices.size());
    std::vector<Vertex> vertices(mesh.vertices.size());
    meshopt_optimizeVertexFetch(vertices.data(), indices.data(), indices.size(),
                                mesh.vertices.data(), mesh.vertices.size(), sizeof(Vertex));
    mesh.indices = std::move(indices);
    mesh.vertices = std::move(vertices);
}

float vertex_cache_acmr(const Mesh& mesh) {
    return meshopt_analyzeVertexCache(mesh.indices.data(), mesh.indices.size(),
                                      mesh.vertices.size(), 16, 0, 0)
        .acmr;
}

float vertex_fetch_overfetch(const Mesh& mesh) {
    return meshopt_analyzeVertexFetch(mesh.indices.data(), mesh.indices.size(),
                                      mesh.vertices.size(), sizeof(Vertex))
        .overfetch;
}

} // namespace orrery
