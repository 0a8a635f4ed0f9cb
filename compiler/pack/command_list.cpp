#include "pack/compiled_scene.h"

#include <algorithm>
#include <tuple>

namespace orrery {
namespace {

// Everything that forces a state change between two draws.
struct RenderState {
    Pipeline pipeline = Pipeline::Wireframe;
    int texture = -1;
    bool operator==(const RenderState& o) const {
        return pipeline == o.pipeline && texture == o.texture;
    }
};

RenderState state_of(const FlatDraw& d, const std::vector<Material>& materials,
                     Pipeline scene_pipeline) {
    // Wireframe draws no texture and takes its colour from the material buffer: every
    // wireframe draw shares one state.
    if (scene_pipeline == Pipeline::Wireframe) return {Pipeline::Wireframe, -1};
    return {d.lines ? Pipeline::LitLines : Pipeline::Lit, materials[d.material].texture};
}

} // namespace

CommandList build_command_list(std::vector<FlatDraw> draws, const std::vector<MeshRange>& meshes,
                               const std::vector<Material>& materials, Pipeline scene_pipeline) {
    // Sorting by state first makes each state one batch; by mesh next keeps the same index
    // range together for the vertex cache; by node last keeps the order deterministic.
    auto key = [&](const FlatDraw& d) {
        const RenderState s = state_of(d, materials, scene_pipeline);
        return std::make_tuple(static_cast<int>(s.pipeline), s.texture, d.mesh, d.node, d.line);
    };
    std::stable_sort(draws.begin(), draws.end(),
                     [&](const FlatDraw& a, const FlatDraw& b) { return key(a) < key(b); });

    CommandList out;
    out.draws = std::move(draws);
    for (uint32_t i = 0; i < out.draws.size(); ++i) {
        const FlatDraw& d = out.draws[i];
        const MeshRange& m = meshes[d.mesh];
        out.commands.push_back(
            {m.index_count, 1, m.first_index, static_cast<int32_t>(m.base_vertex), i});
        const RenderState s = state_of(d, materials, scene_pipeline);
        if (out.batches.empty() || !(state_of(out.draws[out.batches.back().first_command],
                                              materials, scene_pipeline) == s))
            out.batches.push_back({s.pipeline, s.texture, i, 0});
        ++out.batches.back().command_count;
    }
    return out;
}

} // namespace orrery
