// Scene IR: the plain-data picture of a scene that every XML dialect reader produces and every
// later stage consumes.
//
// Flat and owned by value: groups in parent-first order, each pointing at its parent by index;
// models point at their group by index. Every item keeps the source line it came from so later
// stages can report problems in the user's terms. Must not depend on tinyxml2, GL or the blob.
#pragma once

#include <glm/vec3.hpp>

#include <string>
#include <vector>

namespace orrery {

// The course's defaults: what a scene gets for every part it leaves out.
inline constexpr int kDefaultWindowSize = 800;
inline constexpr glm::vec3 kDefaultCameraUp{0.0f, 1.0f, 0.0f};
inline constexpr float kDefaultFovDegrees = 60.0f;
inline constexpr float kDefaultNear = 1.0f;
inline constexpr float kDefaultFar = 1000.0f;

struct Window {
    int width = kDefaultWindowSize;
    int height = kDefaultWindowSize;
};

struct Camera {
    glm::vec3 position{0.0f, 0.0f, 0.0f};
    glm::vec3 look_at{0.0f, 0.0f, 0.0f};
    glm::vec3 up = kDefaultCameraUp;
    float fov_degrees = kDefaultFovDegrees;
    float near = kDefaultNear;
    float far = kDefaultFar;
    // A scene that gives no position or lookAt is framed from its bounds by the compiler.
    bool has_position = false;
    bool has_look_at = false;
};

enum class TransformKind { Translate, Rotate, Scale };

// One static transform, applied in document order as glTranslate/glRotate/glScale would be.
struct TransformOp {
    TransformKind kind = TransformKind::Translate;
    glm::vec3 vector{0.0f}; // translation, rotation axis or scale factors
    float angle_degrees = 0.0f;
    int line = 0;
};

struct Group {
    int parent = -1; // index into Scene::groups, always smaller than this group's; -1: root
    std::vector<TransformOp> transforms;
    int line = 0;
};

struct Model {
    int group = 0;    // index into Scene::groups
    std::string file; // as written in the scene
    int line = 0;
};

struct Scene {
    std::string path; // the scene file, for diagnostics and resolving relative names
    Window window;
    Camera camera;
    std::vector<Group> groups;
    std::vector<Model> models;
};

} // namespace orrery
