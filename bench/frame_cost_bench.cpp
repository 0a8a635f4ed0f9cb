// Frame cost: the renderer's CPU per frame against the number of static models and of animated
// nodes, animation evaluations per second on one core, and GPU frustum culling on a scene whose
// models are mostly off-screen; and the 1024 x 1024 sphere's map + verify. docs/BENCHMARKS.md
// has the results and what they mean.
//
//   build/bin/orrery_frame_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// CPU per frame is what draw_frame reports for its three parts (animate, upload, submit) on the
// calling thread, used as the benchmark's manual time. llvmpipe does the GPU's vertex work on
// the thread that calls a draw, inside the call, so by default the context runs Mesa's glthread
// (mesa_glthread=true), which moves the driver to a thread of its own as a GPU would be: then
// submit is what the application pays. Mesa's own mesa_glthread=false, set before the run,
// measures without it (submit then holds llvmpipe's geometry work). Each frame is finished
// (glFinish) outside the timing.
#include "anim/node_animator.h"
#include "blob/blob.h"
#include "compile.h"
#include "gl/renderer.h"
#include "headless/frame_bench.h"
#include "headless/headless.h"
#include "view/camera.h"

#include <epoxy/gl.h>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace {

// N groups on a square grid, each one box. `animated`: each group spins about its own axis
// (translate, timed rotate, translate: a Matrix, a Spin and a Matrix op), and every third
// runs along a four-point Catmull-Rom loop, aligned (a Curve op), as the demo's bodies do.
std::string grid_xml(int count, bool animated) {
    std::ostringstream xml;
    xml << "<world><window width=\"256\" height=\"256\" /><camera><position x=\"0\" y=\"600\" "
           "z=\"600\" /><lookAt x=\"0\" y=\"0\" z=\"0\" /></camera><group>\n";
    int columns = 1;
    while (columns * columns < count)
        ++columns;
    for (int i = 0; i < count; ++i) {
        const int x = (i % columns) * 3 - columns * 3 / 2, z = (i / columns) * 3 - columns * 3 / 2;
        xml << "<group><transform><translate x=\"" << x << "\" y=\"0\" z=\"" << z << "\" />";
        if (animated && i % 3 == 2)
            xml << "<translate time=\"" << 4 + i % 5
                << "\" align=\"true\"><point x=\"1\" y=\"0\" z=\"0\" /><point x=\"0\" y=\"0.5\" "
                   "z=\"1\" /><point x=\"-1\" y=\"0\" z=\"0\" /><point x=\"0\" y=\"-0.5\" "
                   "z=\"-1\" /></translate>";
        else if (animated)
            xml << "<rotate time=\"" << 2 + i % 7
                << "\" x=\"0\" y=\"1\" z=\"0\" /><translate x=\"0.6\" y=\"0\" z=\"0\" />";
        xml << "</transform><models><model file=\"box_1_1.3d\" /></models></group>\n";
    }
    xml << "</group></world>\n";
    return xml.str();
}

// Compiles `xml` once per name and keeps the loaded blob for the whole run.
const orrery::Blob* blob_for(const std::string& name, const std::string& xml) {
    static std::map<std::string, std::unique_ptr<orrery::Blob>> blobs;
    auto found = blobs.find(name);
    if (found != blobs.end()) return found->second.get();
    const std::string path = std::string(ORRERY_BENCH_TMP_DIR) + "/" + name;
    std::ofstream(path + ".xml") << xml;
    orrery::Diagnostics diagnostics;
    const orrery::CompileResult r = orrery::compile_scene(path + ".xml", diagnostics);
    std::ofstream(path + ".orb", std::ios::binary)
        .write(reinterpret_cast<const char*>(r.blob.data()),
               static_cast<std::streamsize>(r.blob.size()));
    orrery::Result<orrery::Blob> blob = orrery::load_blob(path + ".orb");
    if (!blob) return nullptr;
    return (blobs[name] = std::make_unique<orrery::Blob>(std::move(*blob))).get();
}

// One headless context for the whole run, with Mesa's glthread unless the environment already
// says whether to use it (mesa_glthread, Mesa's own variable).
orrery::HeadlessContext* context() {
    static std::unique_ptr<orrery::HeadlessContext> context = [] {
        setenv("mesa_glthread", "true", 0);
        auto made = orrery::HeadlessContext::create();
        return made ? std::move(*made) : nullptr;
    }();
    return context.get();
}

// Frames of `blob` with CPU per frame as the manual time; the split and the wall time per
// frame (finished) as counters.
void time_frames(benchmark::State& state, const orrery::Blob* blob, int items_per_frame) {
    if (!context() || !blob) {
        state.SkipWithError("no headless context or the scene did not compile");
        return;
    }
    orrery::Result<std::unique_ptr<orrery::Renderer>> made = orrery::Renderer::create(blob->view);
    if (!made) {
        state.SkipWithError(made.error().what.c_str());
        return;
    }
    std::unique_ptr<orrery::Renderer> renderer = std::move(*made);
    const orrery::OffscreenTarget target(256, 256);
    target.bind();
    orrery::FrameParams params;
    params.view = orrery::view_matrix(orrery::scene_camera_pose(*blob->scene->camera()));
    params.projection = orrery::projection_matrix(*blob->scene->camera(), 256, 256);
    params.width = params.height = 256;
    renderer->draw_frame(params); // the first frame (shader variants, driver memory)
    glFinish();
    double animate = 0, upload = 0, submit = 0;
    std::vector<double> cpu;
    for (auto _ : state) {
        params.time += 1.0 / 60.0;
        const orrery::FrameStats stats = renderer->draw_frame(params);
        const double ms = stats.animate_ms + stats.upload_ms + stats.submit_ms;
        state.SetIterationTime(ms / 1000.0);
        cpu.push_back(ms);
        animate += stats.animate_ms;
        upload += stats.upload_ms;
        submit += stats.submit_ms;
        glFinish();
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    const double n = static_cast<double>(state.iterations());
    state.counters["animate_ms"] = animate / n;
    state.counters["upload_ms"] = upload / n;
    state.counters["submit_ms"] = submit / n;
    // The mean (the Time column) takes in the odd frame where the thread was preempted by
    // llvmpipe's threads finishing the last one (on a machine with few cores); the median
    // does not.
    std::sort(cpu.begin(), cpu.end());
    state.counters["cpu_median_ms"] = cpu.empty() ? 0.0 : cpu[cpu.size() / 2];
    state.counters["nodes"] = blob->scene->nodes()->size();
    state.SetItemsProcessed(state.iterations() * items_per_frame);
}

// CPU per frame against the number of static models: nothing is evaluated or uploaded for
// them, and they are one multi-draw.
void BM_StaticModelsCpuPerFrame(benchmark::State& state) {
    const int n = static_cast<int>(state.range(0));
    time_frames(state, blob_for("static_" + std::to_string(n), grid_xml(n, false)), n);
}
// A fixed number of frames: the manual time (CPU) is a small part of each frame's wall time,
// so letting the library pick the count from it would draw thousands of frames.
constexpr int kFrames = 40;

BENCHMARK(BM_StaticModelsCpuPerFrame)
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->UseManualTime()
    ->Iterations(kFrames)
    ->Unit(benchmark::kMillisecond);

// CPU per frame against the number of animated nodes: evaluated, then uploaded in one call.
void BM_AnimatedNodesCpuPerFrame(benchmark::State& state) {
    const int n = static_cast<int>(state.range(0));
    time_frames(state, blob_for("animated_" + std::to_string(n), grid_xml(n, true)), n);
}
BENCHMARK(BM_AnimatedNodesCpuPerFrame)
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->UseManualTime()
    ->Iterations(kFrames)
    ->Unit(benchmark::kMillisecond);

// The evaluation alone, no GL: animated nodes per second on one core (items per second).
void BM_EvaluateAnimatedNodes(benchmark::State& state) {
    const int n = static_cast<int>(state.range(0));
    const orrery::Blob* blob = blob_for("animated_" + std::to_string(n), grid_xml(n, true));
    if (!blob) {
        state.SkipWithError("the scene did not compile");
        return;
    }
    orrery::NodeAnimator animator(*blob->scene);
    double time = 0.0;
    for (auto _ : state) {
        animator.evaluate(time += 1.0 / 60.0);
        benchmark::DoNotOptimize(animator.worlds().data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * n);
}
BENCHMARK(BM_EvaluateAnimatedNodes)->Arg(1000)->Arg(100000)->Unit(benchmark::kMillisecond);

// A 200 x 200 grid of spheres seen from close by at one corner: 144 of the 40,000 on screen.
std::string off_screen_xml() {
    std::ostringstream xml;
    xml << "<world><window width=\"512\" height=\"512\" /><camera><position x=\"-10\" y=\"8\" "
           "z=\"-10\" /><lookAt x=\"0\" y=\"0\" z=\"0\" /><projection fov=\"40\" near=\"1\" "
           "far=\"1000\" /></camera><group>\n";
    for (int i = 0; i < 40000; ++i)
        xml << "<group><transform><translate x=\"" << (i % 200) * 3 - 300 << "\" y=\"0\" z=\""
            << (i / 200) * 3 - 300
            << "\" /></transform><models><model file=\"sphere_1_8_6.3d\" /></models></group>\n";
    xml << "</group></world>\n";
    return xml.str();
}

// Frames of the mostly off-screen grid without (0) and with (1) GPU culling: wall time per
// frame, finished; GPU time from GL_TIME_ELAPSED and the triangles drawn as counters.
void BM_OffScreenGridFrame(benchmark::State& state) {
    const orrery::Blob* blob = blob_for("off_screen", off_screen_xml());
    if (!context() || !blob) {
        state.SkipWithError("no headless context or the scene did not compile");
        return;
    }
    orrery::BenchRequest request;
    request.cull = state.range(0) != 0;
    request.frames = 3;
    request.width = request.height = 512;
    double gpu = 0, drawn = 0, total = 0;
    for (auto _ : state) {
        orrery::Result<orrery::BenchResult> r = orrery::bench_frames(blob->view, request);
        if (!r) {
            state.SkipWithError(r.error().what.c_str());
            return;
        }
        state.SetIterationTime(r->frame_ms / 1000.0);
        gpu += r->gpu_ms;
        drawn = double(r->triangles_drawn);
        total = double(r->triangles);
    }
    state.counters["gpu_ms"] = gpu / double(state.iterations());
    state.counters["triangles_drawn"] = drawn;
    state.counters["triangles"] = total;
}
BENCHMARK(BM_OffScreenGridFrame)
    ->Arg(0)
    ->Arg(1)
    ->UseManualTime()
    ->Iterations(5)
    ->Unit(benchmark::kMillisecond);

// Loading: the 1024 x 1024 sphere (2.1 million triangles, 58.8 MB) read and
// verified as `orrery render` does, and verified alone from memory; bytes per second are the
// index array's (the part verified element by element).
const orrery::Blob* sphere_1024() {
    return blob_for("sphere_1024", "<world><group><models><model file=\"sphere_1_1024_1024.3d\" "
                                   "/></models></group></world>");
}

void BM_MapAndVerifySphere1024(benchmark::State& state) {
    const orrery::Blob* blob = sphere_1024();
    if (!blob) {
        state.SkipWithError("the scene did not compile");
        return;
    }
    const std::string path = std::string(ORRERY_BENCH_TMP_DIR) + "/sphere_1024.orb";
    for (auto _ : state)
        benchmark::DoNotOptimize(orrery::load_blob(path));
    state.SetBytesProcessed(state.iterations() * int64_t(blob->view.indices.bytes()));
}
BENCHMARK(BM_MapAndVerifySphere1024)->Unit(benchmark::kMillisecond);

void BM_VerifySphere1024(benchmark::State& state) {
    const orrery::Blob* blob = sphere_1024();
    if (!blob) {
        state.SkipWithError("the scene did not compile");
        return;
    }
    for (auto _ : state)
        benchmark::DoNotOptimize(orrery::verify_blob(blob->file.data(), blob->file.size()).ok());
    state.SetBytesProcessed(state.iterations() * int64_t(blob->view.indices.bytes()));
}
BENCHMARK(BM_VerifySphere1024)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
