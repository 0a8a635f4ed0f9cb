#include "tessellate/tessellate.h"

#include "tessellate/vertex_cache.h"

namespace orrery {

std::vector<TessellatedMesh> tessellate_meshes(std::vector<MeshSource> sources) {
    std::vector<TessellatedMesh> out;
    out.reserve(sources.size());
    for (MeshSource& source : sources) {
        TessellatedMesh t;
        if (source.primitive) {
            t.mesh = tessellate(*source.primitive);
            t.bounds = mesh_bounds(t.mesh);
        } else {
            // A model file's triangles come in whatever order its writer chose.
            t.bounds = mesh_bounds(source.mesh);
            t.mesh = std::move(source.mesh);
            optimize_vertex_order(t.mesh);
        }
        source = {}; // its memory goes back before the next mesh takes more
        out.push_back(std::move(t));
    }
    return out;
}

} // namespace orrery
