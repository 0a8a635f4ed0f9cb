#include "pack/compiled_scene.h"

#include "geometry/vertex_cache.h"

#include <algorithm>

namespace orrery {

PackedGeometry pack_geometry(std::vector<MeshSource> meshes) {
    PackedGeometry out;
    for (MeshSource& m : meshes) {
        MeshRange range;
        // Past 2^32 the counts wrap; write_blob refuses such a scene from the 64-bit totals.
        range.first_index = static_cast<uint32_t>(out.index_count);
        range.base_vertex = static_cast<uint32_t>(out.vertex_count);
        if (m.primitive) {
            // Counted and bounded from the positions it will write, so that the camera can be
            // framed before the blob (and its vertex array) exists.
            const TessellationPlan plan = plan_tessellation(*m.primitive);
            range.index_count = static_cast<uint32_t>(3 * plan.triangles);
            range.vertex_count = static_cast<uint32_t>(plan.vertices);
            range.bounds = plan.bounds;
        } else {
            // A model file's triangles come in whatever order its writer chose. (Its bounds
            // are of every vertex it has, as read: the reordering drops unused ones.)
            range.bounds = mesh_bounds(m.mesh);
            optimize_vertex_order(m.mesh);
            range.index_count = static_cast<uint32_t>(m.mesh.indices.size());
            range.vertex_count = static_cast<uint32_t>(m.mesh.vertices.size());
        }
        out.vertex_count += range.vertex_count;
        out.index_count += range.index_count;
        // A Float32 mesh is drawn whole: 32-bit indices reach all its vertices.
        range.first_chunk = static_cast<uint32_t>(out.chunks.size());
        range.chunk_count = 1;
        out.chunks.push_back(
            {range.first_index, range.index_count, range.base_vertex, range.vertex_count});
        out.meshes.push_back(range);
    }
    out.pending = std::move(meshes);
    return out;
}

void write_geometry(PackedGeometry& geometry, Vertex* vertices, uint32_t* indices) {
    for (size_t i = 0; i < geometry.pending.size(); ++i) {
        const MeshRange& range = geometry.meshes[i];
        if (range.format != VertexFormat::Float32) continue; // quantize_geometry wrote it
        MeshSource& m = geometry.pending[i];
        if (m.primitive) {
            tessellate_into(*m.primitive, vertices + range.base_vertex,
                            indices + range.first_index);
        } else {
            std::copy(m.mesh.vertices.begin(), m.mesh.vertices.end(), vertices + range.base_vertex);
            std::copy(m.mesh.indices.begin(), m.mesh.indices.end(), indices + range.first_index);
        }
        m = {}; // its memory goes back as soon as it is in the blob
    }
    geometry.pending.clear();
}

} // namespace orrery
