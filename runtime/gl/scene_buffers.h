// Internal to gl/: the blob on the GPU, and the per-frame state beside it.
//
// The blob's arrays and tables go to GL buffers exactly as they lie in the mapping, once; per
// frame only the animated world matrices, the camera and the lights are written. Every pass
// binds the same buffers at the contract's binding points (schema/gpu_contract.h) and draws
// from the same command buffer. Must not read files or keep pointers into the blob beyond the
// Scene the renderer holds.
#pragma once

#include "anim/node_animator.h"
#include "blob/blob.h"
#include "gl/frame.h"
#include "gl/gl_handles.h"

#include <glm/mat4x4.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace orrery {

// One batch of the blob: how its commands are drawn.
struct BatchRange {
    fb::Pipeline pipeline;
    fb::VertexFormat format;
    int texture; // -1: none
    uint32_t first_command;
    uint32_t command_count;
};

struct SceneBuffers {
    static constexpr size_t kFormats = 2; // fb::VertexFormat's values
    // Per vertex format: its vertices, indices and vertex array (layout and both buffers).
    std::array<gl::Buffer, kFormats> vertices, indices;
    std::array<gl::VertexArray, kFormats> vertex_arrays;
    gl::Buffer draw_ids; // 0..n−1: the instanced draw index, offset by base_instance
    gl::Buffer commands, draws, materials, meshes;
    gl::Buffer worlds, frame, lights; // written per frame
    std::vector<gl::Texture> textures;
    std::vector<BatchRange> batches;
    std::vector<uint32_t> command_batch; // per command: its batch
    uint64_t triangles = 0;              // in every command
};

// Uploads the blob and the animator's current world matrices.
SceneBuffers upload_scene(const BlobView& blob, const std::vector<glm::mat4>& worlds);

// The animated world matrices (the animator evaluated for this frame) and the camera: what
// every pass's vertex shader reads.
void upload_worlds_and_camera(const SceneBuffers& buffers, const NodeAnimator& animator,
                              const FrameParams& params);
// The scene's lights under the camera, those `params` leaves on.
void upload_lights(const SceneBuffers& buffers, const fb::Scene& scene,
                   const std::vector<glm::mat4>& worlds, const FrameParams& params);
// Binds the uniform blocks and storage buffers every scene program reads.
void bind_scene_buffers(const SceneBuffers& buffers);
// Binds `format`'s vertex array and tells the bound program how its vertices are stored.
void bind_vertex_format(const SceneBuffers& buffers, fb::VertexFormat format);
// GL's index type for `format`'s indices.
uint32_t index_type(fb::VertexFormat format);
// Draws `count` commands from `first` on, from the bound indirect buffer.
void draw_commands(uint32_t first, uint32_t count, fb::VertexFormat format);

} // namespace orrery
