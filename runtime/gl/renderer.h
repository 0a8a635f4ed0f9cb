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
#include "blob/blob.h"
#include "gl/shaders.h"
#include "orrery_generated.h"

#include <glm/mat4x4.hpp>

#include <cstdint>
#include <memory>
#include <optional>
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
    bool cull = false;          // GPU frustum culling: a compute pass keeps visible draws only
    // The inspector's selection: draw (command) indices, outlined on top of the frame. The
    // caller keeps the indices alive for the call; an index past the draws is ignored.
    BlobSpan<uint32_t> selection;
    bool isolate = false; // draw only the selection
};

struct FrameStats {
    uint32_t draw_calls = 0; // GL draw calls issued, axes included
    uint64_t triangles = 0;  // in the scene's draw commands (what the blob holds)
    // CPU time of the frame's three parts on the calling thread, in milliseconds: evaluating
    // the animated nodes; uploading what changed (their matrices, lights, camera); issuing the
    // state changes and draw calls. A driver that draws in software (llvmpipe) does its
    // geometry work inside the draw calls, so there submit holds the GPU's vertex work too.
    double animate_ms = 0.0;
    double upload_ms = 0.0;
    double submit_ms = 0.0;
};

// Mesa's software rasterisers (llvmpipe, softpipe: gallium's draw module, Mesa 22.3) fetch a
// vertex at a signed 32-bit byte offset from its buffer's start: past 2 GiB they read outside
// the buffer and crash (seen with a 2,148,532,096-byte vertex array; docs/BENCHMARKS.md, "No
// 2 GiB ceiling"). The blob holds any size; the renderer refuses a larger array on them.
constexpr uint64_t kSoftwareVertexFetchBytes = uint64_t(1) << 31;
// Whether `count` vertices of `stride` bytes in one buffer can be drawn by the GL_RENDERER
// named `gl_renderer`.
bool vertex_array_drawable(const std::string& gl_renderer, uint64_t count, uint64_t stride);

class Renderer {
  public:
    // Uploads `blob` (which must come from view_blob or load_blob and outlive the renderer: the
    // renderer keeps its Scene) and builds
    // the programs its batches and sky need; the debug views' programs (axes, normals, paths,
    // per-fragment shading) and the culling pass are built the first time a frame asks for
    // them. Returns null with `error` set when the context lacks what the renderer needs or a
    // shader fails.
    static std::unique_ptr<Renderer> create(const BlobView& blob, std::string& error);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    FrameStats draw_frame(const FrameParams& params);

    // Picking: draws every draw's index + 1 into an offscreen R32UI target (0: nothing) under
    // `params` (its matrices, size and isolation; filled, depth-tested and back faces culled,
    // so a wireframe model is picked by its triangles too) and reads the pixel at (x, y),
    // counted in pixels from the top-left. Returns the draw there, or nothing. Exact for any
    // mesh; costs one frame's draws, so call it on a click, not per frame. Leaves the caller's
    // framebuffer bound.
    std::optional<uint32_t> pick(const FrameParams& params, int x, int y);
    // The whole ID image of `params` (row 0 at the top): per pixel 0 for none, else draw + 1.
    std::vector<uint32_t> draw_ids(const FrameParams& params);

    // Whether FrameParams::cull can take effect: the context has ARB_indirect_parameters
    // (glMultiDrawElementsIndirectCount) and the culling program built. Without it a frame
    // asking for culling draws everything, which gives the same picture.
    bool can_cull();
    // Why a program built on first use failed ("" when none did); that view is then skipped.
    const std::string& error() const { return error_; }

  private:
    explicit Renderer(const fb::Scene& scene) : scene_(scene), animator_(scene) {}
    void upload_lights(const FrameParams& params);
    // The program, built on first use; 0 (and error_ set) when it does not build.
    uint32_t program(ShaderProgram which);
    // The culling pass: writes the visible commands and their count per batch.
    void cull();

    struct BatchRange {
        fb::Pipeline pipeline;
        fb::VertexFormat format;
        int texture;
        uint32_t first_command;
        uint32_t command_count;
    };
    void draw_paths(double time);
    // Binds `format`'s vertex array and tells the bound program how its vertices are stored.
    void bind_vertex_format(fb::VertexFormat format);
    // Binds batch `b`'s program and state; returns false when its program did not build.
    bool bind_batch(const BatchRange& b, const FrameParams& params);
    void draw_selection_only(const FrameParams& params);
    void bind_common_buffers();
    // Evaluates the animation at params.time and uploads the worlds and the camera matrices.
    void upload_scene_state(const FrameParams& params);
    // The ID target at width x height, (re)made when the size changes; false if incomplete.
    bool bind_id_target(int width, int height);
    // Draws `params`'s draws (or only its selection) with the ID program into the bound target.
    void draw_ids_pass(const FrameParams& params, bool selection_only);
    void draw_outline(const FrameParams& params);

    // A curve to draw: node `node`'s op `op` samples, at path_buffer_[first .. first + count).
    struct Path {
        uint32_t node, op, first, count;
    };
    const fb::Scene& scene_;
    NodeAnimator animator_;
    std::vector<Path> paths_;
    float normal_length_ = 0.1f;
    std::vector<BatchRange> batches_;
    std::vector<uint32_t> command_batch_; // per command: its batch
    // Picking and outlining: an R32UI colour texture and a depth buffer.
    uint32_t id_fbo_ = 0, id_texture_ = 0, id_depth_ = 0;
    int id_width_ = 0, id_height_ = 0;
    std::vector<uint32_t> textures_;
    uint64_t triangles_ = 0;
    // Per vertex format (fb::VertexFormat): its vertex array (layout, vertex and index buffers).
    uint32_t vaos_[2] = {}, empty_vao_ = 0;
    uint32_t vertex_buffers_[2] = {}, index_buffers_[2] = {}, draw_id_buffer_ = 0,
             command_buffer_ = 0;
    uint32_t world_buffer_ = 0, draw_buffer_ = 0, material_buffer_ = 0, frame_buffer_ = 0,
             light_buffer_ = 0, path_buffer_ = 0, path_vao_ = 0;
    static constexpr size_t kPrograms = size_t(ShaderProgram::Cull) + 1;
    uint32_t programs_[kPrograms] = {};
    bool program_failed_[kPrograms] = {};
    std::string error_;
    uint32_t sky_texture_ = 0; // 0: the blob has no skybox
    // The blob's meshes, as a storage buffer: their bounds place quantised vertices and bound
    // draws for culling.
    uint32_t mesh_buffer_ = 0;
    // Culling, made on first use: the blob's batches as a storage buffer, the visible commands
    // and one count per batch. cull_state_: 0 not tried, 1 ready, -1 absent.
    int cull_state_ = 0;
    uint32_t batch_buffer_ = 0, visible_buffer_ = 0, count_buffer_ = 0;
};

} // namespace orrery
