// Pipeline benchmarks: tessellation, a whole compile, and the runtime's load + verify.
//
//   build/bin/orrery_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include "blob/blob.h"
#include "compile.h"
#include "gl/renderer.h"
#include "headless/headless.h"
#include "tessellate/primitives.h"
#include "view/camera.h"

#include <epoxy/gl.h>

#include <benchmark/benchmark.h>

#include <fstream>
#include <string>

namespace {

// A scene of `count` groups in a grid, each drawing one of three spheres.
std::string write_grid_scene(int count) {
    const std::string path =
        std::string(ORRERY_BENCH_TMP_DIR) + "/grid_" + std::to_string(count) + ".xml";
    std::ofstream out(path);
    out << "<world><camera><position x='0' y='50' z='50'/><lookAt x='0' y='0' z='0'/></camera>"
           "<group>\n";
    for (int i = 0; i < count; ++i)
        out << "<group><transform><translate x='" << (i % 100) * 3 << "' y='0' z='" << (i / 100) * 3
            << "'/></transform><models><model file='sphere_1_" << 16 + (i % 3) * 8
            << "_16.3d'/></models></group>\n";
    out << "</group></world>\n";
    return path;
}

void BM_TessellateSphere(benchmark::State& state) {
    const int n = static_cast<int>(state.range(0));
    for (auto _ : state)
        benchmark::DoNotOptimize(orrery::make_sphere(1.0f, n, n));
    state.SetItemsProcessed(state.iterations() * 2 * n * (n - 1));
}
BENCHMARK(BM_TessellateSphere)->Arg(32)->Arg(256)->Unit(benchmark::kMicrosecond);

void BM_CompileGrid(benchmark::State& state) {
    const std::string path = write_grid_scene(static_cast<int>(state.range(0)));
    for (auto _ : state) {
        orrery::Diagnostics diagnostics;
        benchmark::DoNotOptimize(orrery::compile_scene(path, diagnostics));
    }
}
BENCHMARK(BM_CompileGrid)->Arg(100)->Arg(2000)->Unit(benchmark::kMillisecond);

void BM_LoadAndVerify(benchmark::State& state) {
    const std::string scene = write_grid_scene(static_cast<int>(state.range(0)));
    orrery::Diagnostics diagnostics;
    const orrery::CompileResult result = orrery::compile_scene(scene, diagnostics);
    const std::string blob = scene + ".orb";
    std::ofstream(blob, std::ios::binary)
        .write(reinterpret_cast<const char*>(result.blob.data()),
               static_cast<std::streamsize>(result.blob.size()));
    for (auto _ : state)
        benchmark::DoNotOptimize(orrery::load_blob(blob));
    state.SetBytesProcessed(state.iterations() * static_cast<int64_t>(result.blob.size()));
}
BENCHMARK(BM_LoadAndVerify)->Arg(100)->Arg(2000)->Unit(benchmark::kMicrosecond);

// The demo: compiled once, then what the runtime does with it.
const std::string& solar_system_blob() {
    static const std::string path = [] {
        const std::string out = std::string(ORRERY_BENCH_TMP_DIR) + "/solar_system.orb";
        orrery::Diagnostics diagnostics;
        const orrery::CompileResult r =
            orrery::compile_scene(ORRERY_SOURCE_DIR "/scenes/solar_system.xml", diagnostics);
        std::ofstream(out, std::ios::binary)
            .write(reinterpret_cast<const char*>(r.blob.data()),
                   static_cast<std::streamsize>(r.blob.size()));
        return out;
    }();
    return path;
}

void BM_CompileSolarSystem(benchmark::State& state) {
    for (auto _ : state) {
        orrery::Diagnostics diagnostics;
        benchmark::DoNotOptimize(
            orrery::compile_scene(ORRERY_SOURCE_DIR "/scenes/solar_system.xml", diagnostics));
    }
}
BENCHMARK(BM_CompileSolarSystem)->Unit(benchmark::kMillisecond);

// mmap + full verification of the 5.8 MB demo blob.
void BM_LoadSolarSystem(benchmark::State& state) {
    for (auto _ : state)
        benchmark::DoNotOptimize(orrery::load_blob(solar_system_blob()));
}
BENCHMARK(BM_LoadSolarSystem)->Unit(benchmark::kMicrosecond);

// Load, verify and upload everything to GL (buffers, 13 textures with their mips, programs).
void BM_LoadAndUploadSolarSystem(benchmark::State& state) {
    auto context = orrery::HeadlessContext::create();
    if (!context) {
        state.SkipWithError(context.error().what.c_str());
        return;
    }
    for (auto _ : state) {
        orrery::Result<orrery::Blob> blob = orrery::load_blob(solar_system_blob());
        orrery::Result<std::unique_ptr<orrery::Renderer>> renderer =
            orrery::Renderer::create(blob->view);
        glFinish();
    }
}
BENCHMARK(BM_LoadAndUploadSolarSystem)->Unit(benchmark::kMillisecond);

// One frame of the demo at 1280×720 on llvmpipe: 2,033 animated nodes evaluated and uploaded,
// 13 multi-draw batches, 89k triangles.
void BM_FrameSolarSystem(benchmark::State& state) {
    std::string error = "no headless context or the blob does not load";
    auto context = orrery::HeadlessContext::create();
    orrery::Result<orrery::Blob> blob = orrery::load_blob(solar_system_blob());
    std::unique_ptr<orrery::Renderer> renderer;
    if (context && blob) {
        orrery::Result<std::unique_ptr<orrery::Renderer>> made =
            orrery::Renderer::create(blob->view);
        if (made)
            renderer = std::move(made).value();
        else
            error = made.error().what;
    }
    if (!renderer) {
        state.SkipWithError(error.c_str());
        return;
    }
    const orrery::OffscreenTarget target(1280, 720);
    target.bind();
    orrery::FrameParams params;
    params.view = orrery::view_matrix(orrery::scene_camera_pose(*blob->scene->camera()));
    params.projection = orrery::projection_matrix(*blob->scene->camera(), 1280, 720);
    params.width = 1280;
    params.height = 720;
    double time = 0.0;
    for (auto _ : state) {
        params.time = time += 1.0 / 60.0;
        benchmark::DoNotOptimize(renderer->draw_frame(params));
        glFinish();
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}
BENCHMARK(BM_FrameSolarSystem)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
