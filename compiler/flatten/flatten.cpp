#include "flatten/flatten.h"

#include <glm/common.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace orrery {

glm::mat4 local_matrix(const std::vector<TransformOp>& transforms) {
    glm::mat4 m(1.0f);
    for (const TransformOp& op : transforms) {
        switch (op.kind) {
        case TransformKind::Translate:
            m = glm::translate(m, op.vector);
            break;
        case TransformKind::Rotate:
            m = glm::rotate(m, glm::radians(op.angle_degrees), glm::normalize(op.vector));
            break;
        case TransformKind::Scale:
            m = glm::scale(m, op.vector);
            break;
        }
    }
    return m;
}

std::vector<FlatNode> flatten_groups(const std::vector<Group>& groups) {
    std::vector<FlatNode> nodes;
    nodes.reserve(groups.size());
    for (const Group& g : groups) {
        const glm::mat4 local = local_matrix(g.transforms);
        const glm::mat4 parent = g.parent >= 0 ? nodes[g.parent].world : glm::mat4(1.0f);
        nodes.push_back({g.parent, parent * local, g.line});
    }
    return nodes;
}

std::vector<FlatDraw> make_draws(const std::vector<Model>& models,
                                 const std::vector<int>& model_mesh) {
    std::vector<FlatDraw> draws;
    for (size_t i = 0; i < models.size(); ++i) {
        if (model_mesh[i] < 0) continue;
        draws.push_back({static_cast<uint32_t>(models[i].group),
                         static_cast<uint32_t>(model_mesh[i]), 0, models[i].line});
    }
    return draws;
}

SceneBounds scene_bounds(const std::vector<FlatNode>& nodes, const std::vector<FlatDraw>& draws,
                         const std::vector<Bounds>& mesh_bounds) {
    SceneBounds out;
    for (const FlatDraw& d : draws) {
        const Bounds& b = mesh_bounds[d.mesh];
        for (int corner = 0; corner < 8; ++corner) {
            const glm::vec3 local(corner & 1 ? b.max.x : b.min.x, corner & 2 ? b.max.y : b.min.y,
                                  corner & 4 ? b.max.z : b.min.z);
            const glm::vec3 p = glm::vec3(nodes[d.node].world * glm::vec4(local, 1.0f));
            out.bounds.min = out.valid ? glm::min(out.bounds.min, p) : p;
            out.bounds.max = out.valid ? glm::max(out.bounds.max, p) : p;
            out.valid = true;
        }
    }
    return out;
}

} // namespace orrery
