// Pipeline benchmarks: tessellation, a whole compile, and the runtime's load + verify.
//
//   build/bin/orrery_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include "blob/blob.h"
#include "compile.h"
#include "geometry/primitives.h"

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
    std::string error;
    for (auto _ : state)
        benchmark::DoNotOptimize(orrery::load_blob(blob, error));
    state.SetBytesProcessed(state.iterations() * static_cast<int64_t>(result.blob.size()));
}
BENCHMARK(BM_LoadAndVerify)->Arg(100)->Arg(2000)->Unit(benchmark::kMicrosecond);

} // namespace

BENCHMARK_MAIN();
