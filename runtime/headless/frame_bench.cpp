#include "headless/frame_bench.h"

#include "headless/headless.h"
#include "view/camera.h"

#include <epoxy/gl.h>

#include <chrono>
#include <cstdio>
#include <memory>

namespace orrery {
namespace {

using Clock = std::chrono::steady_clock;

double milliseconds_since(Clock::time_point from) {
    return std::chrono::duration<double, std::milli>(Clock::now() - from).count();
}

// One frame's GPU queries: elapsed time and primitives, begun before the frame and read after
// glFinish (so reading them never waits).
class FrameQueries {
  public:
    explicit FrameQueries(bool timer) : timer_(timer) { glGenQueries(2, ids_); }
    ~FrameQueries() { glDeleteQueries(2, ids_); }
    FrameQueries(const FrameQueries&) = delete;
    FrameQueries& operator=(const FrameQueries&) = delete;

    void begin() {
        if (timer_) glBeginQuery(GL_TIME_ELAPSED, ids_[0]);
        glBeginQuery(GL_PRIMITIVES_GENERATED, ids_[1]);
    }
    void end() {
        glEndQuery(GL_PRIMITIVES_GENERATED);
        if (timer_) glEndQuery(GL_TIME_ELAPSED);
    }
    double gpu_ms() const {
        if (!timer_) return 0.0;
        GLuint64 ns = 0;
        glGetQueryObjectui64v(ids_[0], GL_QUERY_RESULT, &ns);
        return double(ns) / 1e6;
    }
    uint64_t primitives() const {
        GLuint64 n = 0;
        glGetQueryObjectui64v(ids_[1], GL_QUERY_RESULT, &n);
        return n;
    }

  private:
    bool timer_;
    GLuint ids_[2] = {0, 0};
};

} // namespace

Result<BenchResult> bench_frames(const BlobView& blob, const BenchRequest& request) {
    const fb::Scene& scene = *blob.scene;
    BenchResult r;
    r.width = request.width > 0 ? request.width : static_cast<int>(scene.window()->width());
    r.height = request.height > 0 ? request.height : static_cast<int>(scene.window()->height());
    r.nodes = scene.nodes()->size();
    for (const fb::Node* n : *scene.nodes())
        r.animated_nodes += n->op_count() > 0;
    r.models = scene.draws()->size();
    r.batches = scene.batches()->size();

    const Clock::time_point upload_start = Clock::now();
    Result<std::unique_ptr<Renderer>> made = Renderer::create(blob);
    if (!made) return made.error();
    std::unique_ptr<Renderer> renderer = std::move(made).value();
    glFinish();
    r.upload_ms = milliseconds_since(upload_start);

    OffscreenTarget target(r.width, r.height);
    if (!target.complete())
        return Error{"cannot create a " + std::to_string(r.width) + "x" + std::to_string(r.height) +
                     " offscreen framebuffer"};
    target.bind();

    FrameParams params;
    params.view = view_matrix(scene_camera_pose(*scene.camera()));
    params.projection = projection_matrix(*scene.camera(), r.width, r.height);
    params.width = r.width;
    params.height = r.height;
    params.cull = request.cull;

    // GL 4.5 core has timer queries (ARB_timer_query is core since 3.3), but a context may
    // report zero bits of counter: then there is no GPU time to give.
    GLint timer_bits = 0;
    glGetQueryiv(GL_TIME_ELAPSED, GL_QUERY_COUNTER_BITS, &timer_bits);
    r.gpu_timer = timer_bits > 0;
    FrameQueries queries(r.gpu_timer);

    params.time = request.start_time;
    const Clock::time_point first_start = Clock::now();
    renderer->draw_frame(params);
    glFinish();
    r.first_frame_ms = milliseconds_since(first_start);

    r.frames = request.frames;
    for (int i = 0; i < request.frames; ++i) {
        params.time = request.start_time + (i + 1) * request.frame_step;
        const Clock::time_point frame_start = Clock::now();
        queries.begin();
        const FrameStats stats = renderer->draw_frame(params);
        queries.end();
        glFinish();
        r.frame_ms += milliseconds_since(frame_start);
        r.animate_ms += stats.animate_ms;
        r.upload_frame_ms += stats.upload_ms;
        r.submit_ms += stats.submit_ms;
        r.gpu_ms += queries.gpu_ms();
        r.draw_calls = stats.draw_calls;
        r.triangles = stats.triangles;
        r.triangles_drawn = queries.primitives();
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (r.frames > 0) {
        const double n = r.frames;
        r.frame_ms /= n;
        r.animate_ms /= n;
        r.upload_frame_ms /= n;
        r.submit_ms /= n;
        r.gpu_ms /= n;
    }
    r.cpu_ms = r.animate_ms + r.upload_frame_ms + r.submit_ms;
    return r;
}

std::string bench_json(const BenchResult& r) {
    char text[1024];
    std::snprintf(text, sizeof text,
                  "{\"frames\": %d, \"width\": %d, \"height\": %d, \"nodes\": %u, "
                  "\"animated_nodes\": %u, \"models\": %u, \"batches\": %u, "
                  "\"draw_calls\": %u, \"triangles\": %llu, \"triangles_drawn\": %llu, "
                  "\"upload_ms\": %.4f, \"first_frame_ms\": %.4f, \"cpu_ms\": {\"animate\": "
                  "%.6f, \"upload\": %.6f, \"submit\": %.6f, \"total\": %.6f}, "
                  "\"gpu_ms\": %.6f, \"gpu_timer\": %s, \"frame_ms\": %.6f}\n",
                  r.frames, r.width, r.height, r.nodes, r.animated_nodes, r.models, r.batches,
                  r.draw_calls, static_cast<unsigned long long>(r.triangles),
                  static_cast<unsigned long long>(r.triangles_drawn), r.upload_ms, r.first_frame_ms,
                  r.animate_ms, r.upload_frame_ms, r.submit_ms, r.cpu_ms, r.gpu_ms,
                  r.gpu_timer ? "true" : "false", r.frame_ms);
    return text;
}

std::string bench_text(const BenchResult& r) {
    char text[1024];
    std::snprintf(text, sizeof text,
                  "%d frames at %dx%d: %u nodes (%u animated), %u models in %u batches\n"
                  "  draw calls per frame   %u\n"
                  "  triangles              %llu in the blob, %llu drawn per frame\n"
                  "  upload                 %.2f ms\n"
                  "  first frame            %.2f ms\n"
                  "  CPU per frame          %.4f ms (animate %.4f, upload %.4f, submit %.4f)\n"
                  "  GPU per frame          %.4f ms%s\n"
                  "  wall per frame         %.4f ms\n",
                  r.frames, r.width, r.height, r.nodes, r.animated_nodes, r.models, r.batches,
                  r.draw_calls, static_cast<unsigned long long>(r.triangles),
                  static_cast<unsigned long long>(r.triangles_drawn), r.upload_ms, r.first_frame_ms,
                  r.cpu_ms, r.animate_ms, r.upload_frame_ms, r.submit_ms, r.gpu_ms,
                  r.gpu_timer ? " (GL_TIME_ELAPSED)" : " (no timer queries)", r.frame_ms);
    return text;
}

} // namespace orrery
