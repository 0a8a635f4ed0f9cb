#include "tessellate/tessellate.h"

#include "tessellate/vertex_cache.h"

namespace orrery {

std::vector<PreparedMesh> tessellate_meshes(std::vector<MeshSource> sources) {
    std::vector<PreparedMesh> out;
    out.reserve(sources.size());
    for (MeshSource& source : sources) {
        PreparedMesh m;
        if (source.primitive) {
            const TessellationPlan plan = plan_tessellation(*source.primitive);
            m.vertex_count = plan.vertices;
            m.index_count = 3 * plan.triangles;
            m.bounds = plan.bounds;
            m.primitive = std::move(source.primitive);
        } else {
            // A model file's triangles come in whatever order its writer chose.
            m.bounds = mesh_bounds(source.mesh);
            m.mesh = std::move(source.mesh);
            optimize_vertex_order(m.mesh);
            m.vertex_count = m.mesh.vertices.size();
            m.index_count = m.mesh.indices.size();
        }
        out.push_back(std::move(m));
    }
    return out;
}

Mesh drawn_mesh(const PreparedMesh& mesh) {
    return mesh.primitive ? tessellate(*mesh.primitive) : mesh.mesh;
}

} // namespace orrery
