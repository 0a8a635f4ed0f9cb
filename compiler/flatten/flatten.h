// Flattening: the scene's group tree becomes a flat node table with world matrices multiplied
// out, and each model becomes a draw of (node, mesh, material).
//
// Pure functions of the IR: no file access, no GL, no blob. The node table keeps the IR's
// parent-first order, so any consumer can compute a node after its parent in one pass.
#pragma once

#include "geometry/mesh.h"
#include "ir/scene.h"

#include <glm/mat4x4.hpp>

#include <cstdint>
#include <vector>

namespace orrery {

struct FlatNode {
    int parent = -1;
    glm::mat4 world{1.0f};
    int line = 0;
};

struct FlatDraw {
    uint32_t node = 0;
    uint32_t mesh = 0;
    uint32_t material = 0;
    int line = 0;
};

// The matrix of a group's own transforms, in document order.
glm::mat4 local_matrix(const std::vector<TransformOp>& transforms);

// One node per group, in the same order.
std::vector<FlatNode> flatten_groups(const std::vector<Group>& groups);

// One draw per model whose mesh resolved (model_mesh[i] >= 0), in document order.
std::vector<FlatDraw> make_draws(const std::vector<Model>& models,
                                 const std::vector<int>& model_mesh);

// World-space bounds of every draw's mesh; `valid` is false when nothing is drawn.
struct SceneBounds {
    Bounds bounds;
    bool valid = false;
};
SceneBounds scene_bounds(const std::vector<FlatNode>& nodes, const std::vector<FlatDraw>& draws,
                         const std::vector<Bounds>& mesh_bounds);

} // namespace orrery
