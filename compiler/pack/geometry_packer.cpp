#include "pack/compiled_scene.h"

#include <meshoptimizer.h>

namespace orrery {

PackedGeometry pack_geometry(const std::vector<Mesh>& meshes) {
    PackedGeometry out;
    size_t vertex_total = 0, index_total = 0;
    for (const Mesh& m : meshes) {
        vertex_total += m.vertices.size();
        index_total += m.indices.size();
    }
    out.vertices.reserve(vertex_total);
    out.indices.reserve(index_total);

    std::vector<uint32_t> indices;
    for (const Mesh& m : meshes) {
        MeshRange range;
        range.first_index = static_cast<uint32_t>(out.indices.size());
        range.index_count = static_cast<uint32_t>(m.indices.size());
        range.base_vertex = static_cast<uint32_t>(out.vertices.size());
        range.vertex_count = static_cast<uint32_t>(m.vertices.size());
        range.bounds = mesh_bounds(m);

        // Reordering triangles keeps each one's corners and winding, so what is drawn (and
        // which diagonal splits each quad) does not change; only the order it is drawn in.
        indices.resize(m.indices.size());
        meshopt_optimizeVertexCache(indices.data(), m.indices.data(), m.indices.size(),
                                    m.vertices.size());
        const size_t base = out.vertices.size();
        out.vertices.resize(base + m.vertices.size());
        meshopt_optimizeVertexFetch(out.vertices.data() + base, indices.data(), indices.size(),
                                    m.vertices.data(), m.vertices.size(), sizeof(Vertex));
        out.indices.insert(out.indices.end(), indices.begin(), indices.end());
        out.meshes.push_back(range);
    }
    return out;
}

} // namespace orrery
