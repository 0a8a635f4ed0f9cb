// Frame cost of a blob (`orrery bench`): N headless frames from the scene's camera, each timed
// on the CPU in its three parts (animate, upload, submit, from the renderer's FrameStats) and
// on the GPU with GL_TIME_ELAPSED queries, with the triangles the GPU was given counted by a
// GL_PRIMITIVES_GENERATED query. Needs a current context (a HeadlessContext).
#pragma once

#include "gl/renderer.h"
#include "orrery_generated.h"
#include "result.h"

#include <cstdint>
#include <string>

namespace orrery {

struct BenchRequest {
    int frames = 100;
    int width = 0; // 0: the blob's window size
    int height = 0;
    double start_time = 0.0;        // scene time of the warm-up frame
    double frame_step = 1.0 / 60.0; // scene seconds between frames
    bool cull = false;              // GPU frustum culling (FrameParams::cull)
};

// Per-frame numbers are means over the N timed frames; the warm-up frame before them (the
// first a process draws: shader variants compiled, driver memory first touched) is reported
// on its own.
struct BenchResult {
    int frames = 0;
    int width = 0, height = 0;
    uint32_t nodes = 0, animated_nodes = 0, models = 0, batches = 0;
    uint32_t draw_calls = 0;      // per frame
    uint64_t triangles = 0;       // in the blob's draw commands
    uint64_t triangles_drawn = 0; // per frame, as the GPU counted them (after GPU culling)
    double upload_ms = 0.0;       // Renderer::create, finished
    double first_frame_ms = 0.0;  // the warm-up frame, CPU and GPU, finished
    double animate_ms = 0.0, upload_frame_ms = 0.0, submit_ms = 0.0; // CPU per frame
    double cpu_ms = 0.0;                                             // their sum
    double gpu_ms = 0.0;                                             // GL_TIME_ELAPSED per frame
    double frame_ms = 0.0;  // wall time per frame, from the first call to glFinish
    bool gpu_timer = false; // false: the context has no timer queries (gpu_ms is 0)
};

// Uploads `scene` (verified), draws a warm-up frame and then `request.frames` timed frames
// into an offscreen framebuffer. Fails when the renderer or the framebuffer cannot be made.
Result<BenchResult> bench_frames(const BlobView& blob, const BenchRequest& request);

// `result` as one JSON object, and as the text `orrery bench` prints.
std::string bench_json(const BenchResult& result);
std::string bench_text(const BenchResult& result);

} // namespace orrery
