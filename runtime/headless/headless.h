// Headless rendering: an OpenGL 4.5 core context with no window, no display and no GPU
// (EGL's surfaceless Mesa platform, llvmpipe), and frames read back as images.
//
// This is `orrery render` and every pixel test. It owns no global state: a HeadlessContext is
// an object, current on the thread that made it while it lives.
#pragma once

#include "gl/gl_debug.h"
#include "gl/renderer.h"
#include "orrery_generated.h"
#include "result.h"
#include "stage_clock.h"

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace orrery {

struct HeadlessOptions {
    // A debug context with GL debug output on (gl/gl_debug.h): the tests' and --debug-gl's.
    bool debug = false;
    std::ostream* debug_echo = nullptr; // where each message is written; null: kept in the log
};

class HeadlessContext {
  public:
    // A context current on this thread, or why none can be had.
    static Result<std::unique_ptr<HeadlessContext>> create(const HeadlessOptions& options = {});
    ~HeadlessContext();
    HeadlessContext(const HeadlessContext&) = delete;
    HeadlessContext& operator=(const HeadlessContext&) = delete;
    std::string renderer_name() const; // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
    // The debug messages of a context made with `debug`; null otherwise.
    GlDebugLog* debug_log() const { return debug_.get(); }

  private:
    HeadlessContext() = default;
    void* display_ = nullptr;
    void* context_ = nullptr;
    std::unique_ptr<GlDebugLog> debug_;
};

// RGBA8, top row first (as image files store it).
struct Image {
    int width = 0;
    int height = 0;
    std::vector<uint8_t> rgba;
    const uint8_t* pixel(int x, int y) const { return &rgba[(size_t(y) * width + x) * 4]; }
};

// An offscreen colour + depth framebuffer for the current context, deleted with the object.
class OffscreenTarget {
  public:
    OffscreenTarget(int width, int height);
    ~OffscreenTarget();
    OffscreenTarget(const OffscreenTarget&) = delete;
    OffscreenTarget& operator=(const OffscreenTarget&) = delete;
    bool complete() const;
    void bind() const; // as the draw and read framebuffer

  private:
    uint32_t fbo_ = 0, color_ = 0, depth_ = 0;
};

// Reads the current read framebuffer's width×height pixels, flipped to top row first.
Image read_pixels(int width, int height);

struct RenderRequest {
    int width = 0; // 0: the blob's window size
    int height = 0;
    double time = 0.0; // seconds since the animation started
    bool axes = false;
    Shading shading = Shading::Vertex;
    PolygonOverride polygon = PolygonOverride::Scene;
    bool paths = false;   // draw the Catmull-Rom curves
    bool normals = false; // draw the vertex normals
    bool lights = false;  // the debug views of those names (FrameParams)
    bool faces = false;
    bool uv = false;
    bool frames = false;
    bool cull = false; // frustum-cull on the GPU (the same picture, fewer triangles drawn)
    std::optional<fb::Camera> camera; // drawn through instead of the blob's (--camera)
};

struct RenderResult {
    Image image;
    uint32_t draw_calls = 0;
    uint64_t triangles = 0;
};

// Renders one frame of `scene` (already verified) from its own camera into an offscreen
// framebuffer and reads it back. Needs a current context (a HeadlessContext or a window's).
// With `stages`, marks "upload", "first frame" and "readback" on it, waiting for GL to finish
// each so that the time lands on the stage that caused it. Fails when the renderer or the
// framebuffer cannot be made.
Result<RenderResult> render_image(const BlobView& blob, const RenderRequest& request,
                                  StageClock* stages = nullptr);

// Writes `image` as a PNG, whole or not at all (a temporary file renamed over `path`).
Result<void> write_png(const std::string& path, const Image& image);

} // namespace orrery
