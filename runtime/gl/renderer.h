// Renderer: uploads a verified blob into GL buffers once and replays its command list.
//
// Needs a current OpenGL 4.5 core context (window or headless: the renderer does not care).
// Per frame it evaluates the animated nodes, uploads their matrices and the lights in one call
// each, draws the skybox (one triangle) when the blob has one, and issues one
// glMultiDrawElementsIndirect per batch straight from the uploaded command buffer: no tree
// walk, no per-object dispatch, no allocation. The passes beside the batch loop (sky, cull,
// ID and outline, the debug views) each own their GL objects; the Renderer is its members and
// must be destroyed while its context is current. Must not read files or decode anything: the
// blob is all it knows.
#pragma once

#include "anim/node_animator.h"
#include "blob/blob.h"
#include "gl/cull_pass.h"
#include "gl/debug_lines.h"
#include "gl/debug_views.h"
#include "gl/frame.h"
#include "gl/frames_view.h"
#include "gl/lights_view.h"
#include "gl/picking_pass.h"
#include "gl/scene_buffers.h"
#include "gl/shaders.h"
#include "gl/sky_pass.h"
#include "orrery_generated.h"
#include "result.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace orrery {

// Mesa's software rasterisers (llvmpipe, softpipe: gallium's draw module) fetch a vertex at a
// signed 32-bit byte offset from its buffer's start: past 2 GiB they read outside the buffer
// and crash (docs/BENCHMARKS.md, "No 2 GiB ceiling"). The blob holds any size; the renderer
// refuses a larger array on them.
constexpr uint64_t kSoftwareVertexFetchBytes = uint64_t(1) << 31;
// Whether `count` vertices of `stride` bytes in one buffer can be drawn by the GL_RENDERER
// named `gl_renderer`.
bool vertex_array_drawable(const std::string& gl_renderer, uint64_t count, uint64_t stride);

class Renderer {
  public:
    // Uploads `blob` (which must come from view_blob or load_blob and outlive the renderer: the
    // renderer keeps its Scene) and builds the programs its batches and sky need; the debug
    // views' programs (axes, normals, paths, lines, faces, uv, per-fragment shading) and the
    // culling pass are built the first time a frame asks for them. The error says what the context
    // lacks or why a shader failed.
    static Result<std::unique_ptr<Renderer>> create(const BlobView& blob);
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
    const std::string& error() const { return programs_.error(); }

  private:
    explicit Renderer(const BlobView& blob);
    // Evaluates the animation at params.time and uploads the worlds and the camera, as every
    // pass's vertex shader reads them, and binds the scene's buffers.
    void prepare_scene(const FrameParams& params);
    // Binds batch `b`'s program and state; returns false when its program did not build.
    bool bind_batch(const BatchRange& b, const FrameParams& params);
    // The batch loop: every batch (culled or not), or the selection alone; returns the draw
    // calls.
    uint32_t draw_batches(const FrameParams& params);
    uint32_t draw_selection_only(const FrameParams& params);
    // The lights and frames views' lines, over everything; returns the draw calls.
    uint32_t draw_lines(const FrameParams& params);

    const fb::Scene& scene_;
    NodeAnimator animator_;
    ProgramCache programs_;
    SceneBuffers buffers_;
    SkyPass sky_;
    CullPass cull_;
    PickingPass picking_;
    AxesView axes_;
    NormalsView normals_;
    PathsView paths_;
    LightsView lights_;
    FramesView frames_;
    DebugLines lines_; // what the lights and frames views draw this frame
};

} // namespace orrery
