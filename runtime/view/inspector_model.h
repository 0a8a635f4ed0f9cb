// The inspector's data model: what `orrery view`'s panel shows, as plain data built from a
// verified blob (the node tree with source lines and transforms, each model's mesh, material
// and texture, the lights, the camera) and a rolling window of frame timings.
//
// Everything comes from the blob, nothing from the scene's XML. No ImGui and no GL here, so it
// is unit-tested alone; inspector_panel.cpp only draws it. Built once per (re)load, never per
// frame.
#pragma once

#include "blob/blob.h"

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace orrery {

// A flattened <group>.
struct InspectorNode {
    int parent = -1; // index into InspectorScene::nodes; -1: a root
    std::vector<uint32_t> children;
    std::vector<uint32_t> models; // indices into InspectorScene::models
    std::string file;             // the scene file its <group> is in
    uint32_t line = 0;            // of the <group>; 0: none
    std::string name;             // its name=; empty: none
    bool animated = false;        // its world matrix changes with time (its own ops or a parent's)
    std::vector<std::string> transforms; // as the scene wrote them (empty on an older blob)
    std::vector<std::string> ops;        // what the runtime evaluates per frame (animated only)
    glm::vec3 world_position{0.0f};      // its origin in world space at t = 0
};

// One <model>: every draw (a chunk of its mesh each) with the same node, mesh, material and
// source place.
struct InspectorModel {
    uint32_t node = 0;
    uint32_t mesh = 0;
    uint32_t material = 0;
    std::string file; // the scene file its <model> is in
    uint32_t line = 0;
    std::string name;            // its name=; empty: none
    std::vector<uint32_t> draws; // indices into the blob's draws (and commands)
    // The mesh
    std::string mesh_source; // how it was made: "sphere 1 10 10", "file x.3d", ...
    uint32_t vertices = 0;
    uint64_t triangles = 0;
    bool quantized = false;
    // The material (0..1, as the shaders read it)
    glm::vec4 diffuse{0.0f}, ambient{0.0f}, specular{0.0f}, emissive{0.0f}, color{1.0f};
    float shininess = 0.0f;
    int texture = -1;           // -1: none
    std::string texture_source; // the image file
    uint32_t texture_width = 0, texture_height = 0;
    std::string texture_format; // "RGBA8", "BC1", "BC3"

    // "file:line", as diagnostics name places.
    std::string location() const;
};

struct InspectorLight {
    std::string type; // "point", "directional", "spot"
    int node = -1;    // -1: already in world space
    glm::vec3 position{0.0f}, direction{0.0f};
    float cutoff_degrees = 0.0f;
    uint32_t line = 0;
    glm::vec3 diffuse{0.0f}, specular{0.0f}, ambient{0.0f};
    glm::vec3 attenuation{1.0f, 0.0f, 0.0f}; // constant, linear, quadratic
};

struct InspectorCamera {
    glm::vec3 position{0.0f}, look_at{0.0f}, up{0.0f, 1.0f, 0.0f};
    float fov_y_degrees = 60.0f, near_plane = 1.0f, far_plane = 1000.0f;
};

struct InspectorScene {
    std::string source; // the scene file given to orreryc
    std::vector<InspectorNode> nodes;
    std::vector<uint32_t> roots;
    std::vector<InspectorModel> models; // in the order of their first draw
    std::vector<uint32_t> draw_model;   // per blob draw: its model
    std::vector<InspectorLight> lights;
    InspectorCamera camera;
    uint32_t window_width = 0, window_height = 0;
    uint64_t triangles = 0; // in every draw command

    // The model a draw (a pick's result) belongs to.
    std::optional<uint32_t> model_of_draw(uint32_t draw) const;
    // The nodes from a root down to `node`, root first: what the tree opens to show it.
    std::vector<uint32_t> path_to(uint32_t node) const;
    // What a pick prints of a model: `FILE:LINE (model N "NAME" in "GROUP", MESH)`, the names
    // where the model and the nearest group above it that has one have them.
    std::string picked_text(uint32_t model) const;
};

// Reads everything the panel shows out of a verified blob.
InspectorScene build_inspector_scene(const BlobView& blob);

// The last frames' timings: averages over a fixed window, updated once a frame in O(1).
// GPU times arrive late (timer queries are read frames after they were issued) and may not
// arrive at all (no timer queries), so they are counted apart.
class FrameHistory {
  public:
    explicit FrameHistory(size_t window = 60);
    void add_cpu(double cpu_ms, uint32_t draw_calls, uint64_t triangles);
    void add_gpu(double gpu_ms);
    double cpu_ms() const;                // mean over the window; 0 before the first frame
    std::optional<double> gpu_ms() const; // mean over the window; none before the first result
    uint32_t draw_calls() const { return draw_calls_; } // the last frame's
    uint64_t triangles() const { return triangles_; }
    size_t frames() const { return frames_; } // added in total
    // The CPU times in the window, oldest (0) first, for a plot without a copy per frame.
    size_t cpu_count() const { return cpu_.count; }
    double cpu_at(size_t k) const;

  private:
    struct Ring {
        std::vector<double> values;
        size_t next = 0, count = 0;
        double sum = 0.0;
        void add(double v);
        double mean() const { return count ? sum / double(count) : 0.0; }
    };
    Ring cpu_, gpu_;
    uint32_t draw_calls_ = 0;
    uint64_t triangles_ = 0;
    size_t frames_ = 0;
};

} // namespace orrery
