// Renderer: uploads a verified blob into GL buffers once and replays its command list.
//
// Needs a current OpenGL 4.5 core context (window or headless: the renderer does not care).
// Per frame it evaluates the animated nodes, uploads their matrices and the lights in one call
// each, draws the skybox (one triangle) when the blob has one, and issues one
// glMultiDrawElementsIndirect per batch straight from the uploaded command buffer: no tree
// walk, no per-object dispatch, no allocation. Must not read files or decode anything: the
// blob is all it knows.
#pragma once

#include "anim/node_animator.h"
#include "orrery_generated.h"

#include <glm/mat4x4.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace orrery {

enum class Shading { Vertex, Fragment };
enum class PolygonOverride { Scene, Fill, Line };

struct FrameParams {
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
    int width = 1; // viewport, in pixels
    int height = 1;
    double time = 0.0; // seconds since the animation started
    bool axes = false; // X, Y, Z from −100 to 100 in red, green, blue
    Shading shading = Shading::Vertex;
    PolygonOverride polygon = PolygonOverride::Scene;
    bool lighting = true;       // false: materials' own colours, no lights
    uint32_t light_mask = 0xFF; // bit i: light i on
    bool normals = false;       // a short line along every vertex normal
    bool paths = false;         // the Catmull-Rom curves animated nodes run along
};

struct FrameStats {
    uint32_t draw_calls = 0; // GL draw calls issued, axes included
    uint64_t triangles = 0;
};

class Renderer {
  public:
    // Uploads `scene` (which must have passed verify_blob and outlive the renderer). Returns
    // null with `error` set when the context lacks what the renderer needs or a shader fails.
    static std::unique_ptr<Renderer> create(const fb::Scene& scene, std::string& error);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    FrameStats draw_frame(const FrameParams& params);

  private:
    explicit Renderer(const fb::Scene& scene) : scene_(scene), animator_(scene) {}
    void upload_lights(const FrameParams& params);

    struct BatchRange {
        fb::Pipeline pipeline;
        int texture;
        uint32_t first_command;
        uint32_t command_count;
    };
    void draw_paths(double time);

    // A curve to draw: node `node`'s op `op` samples, at path_buffer_[first .. first + count).
    struct Path {
        uint32_t node, op, first, count;
    };
    const fb::Scene& scene_;
    NodeAnimator animator_;
    std::vector<Path> paths_;
    float normal_length_ = 0.1f;
    std::vector<BatchRange> batches_;
    std::vector<uint32_t> textures_;
    uint64_t triangles_ = 0;
    uint32_t vao_ = 0, empty_vao_ = 0;
    uint32_t vertex_buffer_ = 0, index_buffer_ = 0, draw_id_buffer_ = 0, command_buffer_ = 0;
    uint32_t world_buffer_ = 0, draw_buffer_ = 0, material_buffer_ = 0, frame_buffer_ = 0,
             light_buffer_ = 0, path_buffer_ = 0, path_vao_ = 0;
    uint32_t wireframe_program_ = 0, lit_vertex_program_ = 0, lit_fragment_program_ = 0,
             axes_program_ = 0, normals_program_ = 0, path_program_ = 0;
    uint32_t sky_program_ = 0, sky_texture_ = 0; // 0: the blob has no skybox
};

} // namespace orrery
