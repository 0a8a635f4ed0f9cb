// Scene IR: the plain-data picture of a scene that every XML dialect reader produces and every
// later stage consumes.
//
// Flat and owned by value: groups in parent-first order, each pointing at its parent by index;
// models point at their group by index. Every item keeps the source line it came from so later
// stages can report problems in the user's terms. Must not depend on tinyxml2, GL or the blob.
#pragma once

#include "ir/limits.h"

#include <glm/vec3.hpp>

#include <optional>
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
    bool axes = false; // our extension axis="true": the axes drawn by default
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
    bool course_align = false;     // with align: the course's carried frame (course_align.h)
    std::vector<glm::vec3> points; // Curve: at least 4
    int path_segments = 0; // Curve, our extension segments="N": its loop always drawn, N lines
    int line = 0;

    bool animated() const { return kind == TransformKind::Spin || kind == TransformKind::Curve; }
};

struct Group {
    int parent = -1; // index into Scene::groups, always smaller than this group's; -1: root
    std::vector<TransformOp> transforms;
    // Our extension <color R= G= B=/> directly in a group: colours its models and those of its
    // descendants that set no colour of their own. 0..1.
    std::optional<glm::vec3> color;
    int source_file = 0; // index into Scene::files
    int line = 0;
    std::string name; // name="..." as written; empty: none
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
    bool has_material = false; // a <color> block (or the 2017 colour attributes) was given
    // Our extension: r g b on <model>, or <color R= G= B=/> with attributes: the colour it is
    // drawn in (glColor), 0..1. Unset: the nearest enclosing group colour, else white.
    std::optional<glm::vec3> color;
    bool lines = false;  // our extension lines="true": drawn as lines
    std::string texture; // image file as written; empty: colour only
    // Our extension <color force="true">: the material replaces the texture, which is not read.
    bool force_material = false;
    int texture_line = 0;
    int source_file =
        0; // index into Scene::files: the file it was written in (names are relative to it)
    int line = 0;
    std::string name;  // name="..." as written; empty: none
    float axis = 0.0f; // our extension axis="SIZE": its local axes drawn this long; 0: none
};

enum class LightType { Point, Directional, Spot };

struct Light {
    LightType type = LightType::Point;
    glm::vec3 position{0.0f};               // point and spot
    glm::vec3 direction{0.0f, 0.0f, -1.0f}; // directional: towards the light; spot: its axis
    float cutoff_degrees = 180.0f;          // spot: half-angle of the cone
    // Our extension, spot only: GL_SPOT_EXPONENT, and the outer half-angle (above
    // cutoff_degrees, at most 90) of a soft edge from the cutoff; 0: none, GL's hard edge.
    float spot_exponent = 0.0f;
    float outer_cutoff_degrees = 0.0f;
    // Our extension, 0..1: GL's defaults for GL_LIGHT0 (white diffuse and specular, no ambient).
    glm::vec3 diffuse{1.0f};
    glm::vec3 specular{1.0f};
    glm::vec3 ambient{0.0f};
    // Our extension: GL's attenuation 1 / (constant + linear d + quadratic d^2); none by default.
    float constant_attenuation = 1.0f;
    float linear_attenuation = 0.0f;
    float quadratic_attenuation = 0.0f;
    int group = -1; // the group it is declared in (our extension); -1: the world
    int source_file = 0;
    int line = 0;
};

// Our extension <skybox> in <world>: drawn behind everything, centred on the camera. Either six
// faces or one image (equirectangular 2:1, or a cube cross 4:3 / 3:4), file names as written.
struct Skybox {
    // Cube faces as GL orders them: +X right, -X left, +Y top, -Y bottom, +Z front, -Z back.
    std::string faces[6];
    std::string file;    // one image instead of six faces
    int source_file = 0; // index into Scene::files: names are relative to it
    int line = 0;
};

struct Scene {
    std::string path; // the scene file, for diagnostics and resolving relative names
    // Every scene file read: path first, then files included with <group file="...">. Items
    // point into it, so a name is looked up relative to the file that wrote it.
    std::vector<std::string> files;
    std::vector<std::string> missing_files; // included files looked for and not found
    Window window;
    Camera camera;
    std::vector<Group> groups;
    std::vector<Model> models;
    std::vector<Light> lights;
    std::optional<Skybox> skybox;

    const std::string& file_of(int index) const {
        return index >= 0 && index < static_cast<int>(files.size()) ? files[index] : path;
    }
};

} // namespace orrery
