// Scene IR: the plain-data picture of a scene that every XML dialect reader produces and every
// later stage consumes.
//
// Flat and owned by value: groups in parent-first order, each pointing at its parent by index;
// models point at their group by index. Every item keeps the source line it came from so later
// stages can report problems in the user's terms. Must not depend on tinyxml2, GL or the blob.
#pragma once

#include <glm/vec3.hpp>

#include <string>
#include <utility>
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

enum class TransformKind {
    Translate, // static
    Rotate,    // static: angle_degrees about vector
    Scale,     // static
    Spin,      // <rotate time=T>: 360° about vector every `period` seconds
    Curve      // <translate time=T>: a closed Catmull-Rom loop through `points` every `period`
};

// One transform, applied in document order as glTranslate/glRotate/glScale would be.
struct TransformOp {
    TransformKind kind = TransformKind::Translate;
    glm::vec3 vector{0.0f}; // translation, rotation axis or scale factors
    float angle_degrees = 0.0f;
    float period = 0.0f;           // seconds, for Spin and Curve
    bool align = false;            // Curve: the object's X axis follows the tangent
    std::vector<glm::vec3> points; // Curve: at least 4
    int line = 0;

    bool animated() const { return kind == TransformKind::Spin || kind == TransformKind::Curve; }
};

struct Group {
    int parent = -1; // index into Scene::groups, always smaller than this group's; -1: root
    std::vector<TransformOp> transforms;
    int line = 0;
};

// Fixed-function material, colours in 0..1. The defaults are the statement's: diffuse 200,
// ambient 50, specular 0, emissive 0 (of 255), shininess 0.
struct MaterialDesc {
    glm::vec3 diffuse{200.0f / 255.0f};
    glm::vec3 ambient{50.0f / 255.0f};
    glm::vec3 specular{0.0f};
    glm::vec3 emissive{0.0f};
    float shininess = 0.0f; // 0..128
};

struct Model {
    int group = 0;    // index into Scene::groups
    std::string file; // as written in the scene; empty for a primitive="..." model
    // Our extension: <model primitive="sphere" radius="1" slices="32" stacks="16"/>.
    std::string primitive;
    std::vector<std::pair<std::string, std::string>> params; // attribute name, value
    MaterialDesc material;
    std::string texture; // image file as written; empty: colour only
    int texture_line = 0;
    int line = 0;
};

enum class LightType { Point, Directional, Spot };

struct Light {
    LightType type = LightType::Point;
    glm::vec3 position{0.0f};               // point and spot
    glm::vec3 direction{0.0f, 0.0f, -1.0f}; // directional: towards the light; spot: its axis
    float cutoff_degrees = 180.0f;          // spot: half-angle of the cone
    int group = -1; // the group it is declared in (our extension); -1: the world
    int line = 0;
};

inline constexpr int kMaxLights = 8;

struct Scene {
    std::string path; // the scene file, for diagnostics and resolving relative names
    Window window;
    Camera camera;
    std::vector<Group> groups;
    std::vector<Model> models;
    std::vector<Light> lights;
};

} // namespace orrery
