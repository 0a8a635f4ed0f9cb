// Flattening: the scene's group tree becomes a flat node table, each model a draw of
// (node, mesh, material) and each light a light on a node.
//
// A static node (no animated transform on it or above it) gets its full world matrix here.
// An animated node keeps a short list of ops: runs of static transforms multiplied into one
// matrix, and the timed rotations and curves between them; its world matrix is its parent's
// times those ops, evaluated at a time. Static nodes come first, then animated ones, each
// part parent-first, so the runtime updates one contiguous tail. Pure functions of the IR: no
// files, no GL, no blob.
#pragma once

#include "ir/mesh.h"
#include "ir/scene.h"

#include <glm/mat4x4.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace orrery {

enum class AnimKind { Matrix, Spin, Curve };

struct AnimOp {
    AnimKind kind = AnimKind::Matrix;
    glm::mat4 matrix{1.0f};           // Matrix
    glm::vec3 axis{0.0f, 1.0f, 0.0f}; // Spin
    float period = 0.0f;              // Spin and Curve, seconds
    bool align = false;               // Curve
    uint32_t path_segments = 0;       // Curve: drawn always with this many segments; 0: not
    std::vector<glm::vec3> course_up; // Curve with the course's align: bake_course_up's table
    std::vector<glm::vec3> points;    // Curve
};

struct FlatNode {
    int parent = -1;
    glm::mat4 world{1.0f};   // final for a static node; at t = 0 for an animated one
    std::vector<AnimOp> ops; // empty: static
    int line = 0;
    int source_file = 0;    // index into Scene::files: where its <group> is
    std::string transforms; // the group's transforms as written, one per line (the inspector)
    std::string name{};     // the group's name=, empty: none
};

struct FlatScene {
    std::vector<FlatNode> nodes;
    std::vector<int> group_node; // Scene::groups index → nodes index
    uint32_t first_animated = 0; // nodes[first_animated..] are animated
};

struct FlatDraw {
    uint32_t node = 0;
    uint32_t mesh = 0;
    uint32_t material = 0;
    int line = 0;
    bool lines = false;  // the model asked to be drawn as lines (lines="true")
    int source_file = 0; // index into Scene::files: where its <model> is
    std::string name{};  // the model's name=, empty: none
    float axis = 0.0f;   // the model's axis=: its local axes' length; 0: none
};

struct FlatLight {
    LightType type = LightType::Point;
    int node = -1; // -1: position and direction are in world space
    glm::vec3 position{0.0f};
    glm::vec3 direction{0.0f, 0.0f, -1.0f};
    float cutoff_degrees = 180.0f;
    int line = 0;
    // As the IR has them: GL_LIGHT0's defaults unless the scene set them.
    glm::vec3 diffuse{1.0f};
    glm::vec3 specular{1.0f};
    glm::vec3 ambient{0.0f};
    float constant_attenuation = 1.0f;
    float linear_attenuation = 0.0f;
    float quadratic_attenuation = 0.0f;
    float spot_exponent = 0.0f;        // as the IR's Light
    float outer_cutoff_degrees = 0.0f; // 0: none
};

// A group's transforms as the scene wrote them, one per line ("translate 2 0 0",
// "rotate time=4 axis 0 1 0", "translate time=10 align 6 points"), for the inspector.
std::string describe_transforms(const std::vector<TransformOp>& transforms);

// The matrix of a run of static transforms, in document order.
glm::mat4 local_matrix(const std::vector<TransformOp>& transforms);

FlatScene flatten_groups(const std::vector<Group>& groups);

// A node's world matrix at `time`, given the world matrices of the nodes before it.
glm::mat4 evaluate_node(const FlatNode& node, const std::vector<glm::mat4>& worlds, double time);

// One draw per model whose mesh resolved (model_mesh[i] >= 0) and material model_material[i],
// keeping the model's lines flag.
std::vector<FlatDraw> make_draws(const std::vector<Model>& models, const FlatScene& flat,
                                 const std::vector<int>& model_mesh,
                                 const std::vector<int>& model_material);

// Lights on static nodes are moved into world space; lights on animated nodes keep the node.
// Colours and attenuation are carried as they are.
std::vector<FlatLight> flatten_lights(const std::vector<Light>& lights, const FlatScene& flat);

// World-space bounds of every draw, animated ones sampled along their motion; `valid` is
// false when nothing is drawn.
struct SceneBounds {
    Bounds bounds;
    bool valid = false;
};
SceneBounds scene_bounds(const FlatScene& flat, const std::vector<FlatDraw>& draws,
                         const std::vector<Bounds>& mesh_bounds);

} // namespace orrery
