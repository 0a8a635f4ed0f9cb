#include "pack/compiled_scene.h"

namespace orrery {

PackedGeometry pack_geometry(std::vector<PreparedMesh> meshes) {
    PackedGeometry out;
    out.meshes.reserve(meshes.size());
    out.chunks.reserve(meshes.size());
    for (const PreparedMesh& m : meshes) {
        MeshRange range;
        range.first_index = static_cast<uint32_t>(out.index_count);
        range.base_vertex = static_cast<uint32_t>(out.vertex_count);
        range.index_count = static_cast<uint32_t>(m.index_count);
        range.vertex_count = static_cast<uint32_t>(m.vertex_count);
        range.bounds = m.bounds;
        out.vertex_count += m.vertex_count;
        out.index_count += m.index_count;
        // A Float32 mesh is drawn whole: 32-bit indices reach all its vertices.
        range.first_chunk = static_cast<uint32_t>(out.chunks.size());
        range.chunk_count = 1;
        out.chunks.push_back(
            {range.first_index, range.index_count, range.base_vertex, range.vertex_count});
        out.meshes.push_back(range);
    }
    out.float_meshes = std::move(meshes);
    return out;
}

} // namespace orrery
