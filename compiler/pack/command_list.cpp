#include "pack/compiled_scene.h"

#include <algorithm>
#include <tuple>

namespace orrery {
namespace {

// Everything that forces a state change between two draws.
struct RenderState {
    Pipeline pipeline = Pipeline::Wireframe;
    VertexFormat format = VertexFormat::Float32; // the vertex layout and the index type
    int texture = -1;
    bool operator==(const RenderState& o) const {
        return pipeline == o.pipeline && format == o.format && texture == o.texture;
    }
};

RenderState state_of(const FlatDraw& d, const std::vector<MeshRange>& meshes,
                     const std::vector<Material>& materials, Pipeline scene_pipeline) {
    const VertexFormat format = meshes[d.mesh].format;
    // Wireframe draws no texture and takes its colour from the material buffer: every
    // wireframe draw of a vertex format shares one state.
    if (scene_pipeline == Pipeline::Wireframe) return {Pipeline::Wireframe, format, -1};
    return {d.lines ? Pipeline::LitLines : Pipeline::Lit, format, materials[d.material].texture};
}

} // namespace

CommandList build_command_list(std::vector<FlatDraw> draws, const std::vector<MeshRange>& meshes,
                               const std::vector<MeshChunk>& chunks,
                               const std::vector<Material>& materials, Pipeline scene_pipeline) {
    // Sorting by state first makes each state one batch; by mesh next keeps the same index
    // range together for the vertex cache; by node last keeps the order deterministic.
    auto key = [&](const FlatDraw& d) {
        const RenderState s = state_of(d, meshes, materials, scene_pipeline);
        return std::make_tuple(static_cast<int>(s.pipeline), static_cast<int>(s.format), s.texture,
                               d.mesh, d.node, d.line);
    };
    std::stable_sort(draws.begin(), draws.end(),
                     [&](const FlatDraw& a, const FlatDraw& b) { return key(a) < key(b); });

    // One command per chunk of each draw's mesh, each with its own copy of the draw (the
    // shaders find a command's draw at its base_instance).
    CommandList out;
    out.draws.reserve(draws.size());
    out.commands.reserve(draws.size());
    RenderState batch_state;
    for (const FlatDraw& d : draws) {
        const MeshRange& m = meshes[d.mesh];
        const RenderState s = state_of(d, meshes, materials, scene_pipeline);
        if (out.batches.empty() || !(batch_state == s)) {
            out.batches.push_back(
                {s.pipeline, s.format, s.texture, static_cast<uint32_t>(out.commands.size()), 0});
            batch_state = s;
        }
        for (uint32_t k = 0; k < m.chunk_count; ++k) {
            const MeshChunk& c = chunks[m.first_chunk + k];
            const uint32_t i = static_cast<uint32_t>(out.commands.size());
            out.commands.push_back(
                {c.index_count, 1, c.first_index, static_cast<int32_t>(c.base_vertex), i});
            out.draws.push_back(d);
        }
        out.batches.back().command_count += m.chunk_count;
    }
    return out;
}

} // namespace orrery
