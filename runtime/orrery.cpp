// orrery: draws a compiled .orb blob, in a window (`view`) or headless to a PNG (`render`).
#include "blob/blob.h"
#include "export/gltf_export.h"
#include "headless/frame_bench.h"
#include "headless/headless.h"
#include "info/blob_info.h"
#include "memory/huge_pages.h"
#include "stage_clock.h"
#include "view/viewer.h"

#include "cli.h"

#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

namespace {

// "WIDTHxHEIGHT" (or X), each 1 to 5 digits.
bool parse_size(const std::string& text, int& width, int& height) {
    const size_t x = text.find_first_of("xX");
    if (x == std::string::npos) return false;
    const auto number = [](const std::string& digits, int& out) {
        if (digits.empty() || digits.size() > 5 ||
            digits.find_first_not_of("0123456789") != std::string::npos)
            return false;
        out = std::stoi(digits);
        return true;
    };
    return number(text.substr(0, x), width) && number(text.substr(x + 1), height) && width >= 1 &&
           height >= 1 && width <= 16384 && height <= 16384;
}

// `stages` is null unless -v asked for the stage timings.
int render(const orrery::Blob& blob, const std::string& input, const std::string& output,
           const orrery::RenderRequest& request, bool stats, orrery::StageClock* stages) {
    std::string error;
    std::unique_ptr<orrery::HeadlessContext> context = orrery::HeadlessContext::create(error);
    if (!context) {
        std::cerr << "orrery: error: " << error << "\n";
        return orrery::kExitBadInput;
    }
    if (stages) stages->mark("context");
    std::optional<orrery::RenderResult> result =
        orrery::render_image(blob.view, request, error, stages);
    if (!result) {
        std::cerr << input << ": error: " << error << "\n";
        return orrery::kExitBadInput;
    }
    if (!orrery::write_png(output, result->image, error)) {
        std::cerr << output << ": error: " << error << "\n";
        return orrery::kExitBadInput;
    }
    if (stages) {
        stages->mark("encode");
        std::printf("%s: %dx%d, %u draw calls, %llu triangles\n", output.c_str(),
                    result->image.width, result->image.height, result->draw_calls,
                    static_cast<unsigned long long>(result->triangles));
        stages->print(stdout);
        std::fflush(stdout);
    }
    if (stats)
        std::cout << "draw calls: " << result->draw_calls << "\ntriangles: " << result->triangles
                  << "\n";
    return orrery::kExitOk;
}

// Prints `error` about the file at `path`; the status for bad input.
int report(const std::string& path, const orrery::Error& error) {
    std::cerr << orrery::error_message(path, error.line, error.what) << "\n";
    return orrery::kExitBadInput;
}

bool export_path_ok(const std::string& path) {
    const auto ends_with = [&](const std::string& ext) {
        return path.size() > ext.size() &&
               path.compare(path.size() - ext.size(), ext.size(), ext) == 0;
    };
    return ends_with(".glb") || ends_with(".gltf");
}

int export_scene(const orrery::BlobView& blob, const std::string& input, const std::string& output,
                 const orrery::GltfExportOptions& options, bool verbose) {
    const orrery::Result<orrery::GltfContainer> container = orrery::gltf_container_of(output);
    if (!container) return report(output, container.error());
    const orrery::Result<orrery::GltfExport> out =
        orrery::export_gltf(blob, options, *container, orrery::gltf_bin_name(output));
    if (!out) return report(input, out.error());
    if (orrery::Result<void> written = orrery::write_gltf(output, *out); !written)
        return report(output, written.error());
    if (!verbose) return orrery::kExitOk;
    const orrery::GltfExportStats* stats = &out->stats;
    std::printf("%s: %zu nodes, %zu meshes, %zu materials, %zu textures, %zu lights\n",
                output.c_str(), stats->nodes, stats->meshes, stats->materials, stats->textures,
                stats->lights);
    if (stats->channels > 0)
        std::printf("animation: %.6g s, %zu channels, %zu keyframes, %u-%u keys per curve segment "
                    "or spin period, estimated error %.3g (tolerance %.3g)\n",
                    stats->duration, stats->channels, stats->keyframes, stats->min_samples,
                    stats->max_samples, stats->max_error, stats->tolerance);
    for (const std::string& note : stats->notes)
        std::printf("note: %s\n", note.c_str());
    return orrery::kExitOk;
}

} // namespace

int main(int argc, char** argv) {
    // Before anything allocates much: the driver's copies of the arrays and llvmpipe's bins
    // are most of the start-up's memory, and on these VMs their page faults were most of its
    // time (docs/BENCHMARKS.md, loading and frame cost).
    orrery::tune_malloc_for_large_buffers(argv);
    CLI::App app{"orrery: draws a compiled scene (.orb)"};
    app.set_version_flag("--version", "orrery " ORRERY_VERSION);
    app.require_subcommand(1);

    std::string input, output, size;
    bool axes = false, stats = false, verbose = false;
    double time = 0.0;

    CLI::App* view = app.add_subcommand("view", "open the scene in a window");
    view->add_option("scene", input, "compiled scene (.orb)")->required();
    view->add_flag("--axes", axes, "draw the X, Y, Z axes in red, green, blue");
    orrery::ViewerOptions viewer;
    view->add_flag("--watch", viewer.watch, "reload the blob when it changes, keeping the camera");
    view->add_option("--watch-interval", viewer.watch_interval,
                     "seconds between checks of the blob's time stamp (default 0.25)")
        ->check(CLI::Range(0.001, 60.0));
    view->add_option("--time", viewer.start_time, "scene time at the first frame (seconds)");
    view->add_flag("--paused", viewer.paused, "start with the animation clock stopped");
    view->add_option("--screenshot", viewer.screenshot_path, "file for F12 screenshots");
    view->add_option("--screenshot-after", viewer.screenshot_after,
                     "take a screenshot after N frames and quit (for tests)");
    view->add_flag("-v,--verbose", verbose, "print the start-up stages and their timings");
    view->add_flag("--cull", viewer.cull, "frustum-cull on the GPU (a compute pass)");
    view->add_flag("--inspector", viewer.inspector, "open the inspector panel at start (key I)");
    std::vector<std::string> clicks;
    view->add_option("--click", clicks,
                     "X,Y: a scripted left click at that window pixel, one per frame after the "
                     "first (repeatable; for tests and screenshots)")
        ->check([](const std::string& text) {
            int x = 0, y = 0;
            char end = 0;
            return std::sscanf(text.c_str(), "%d,%d%c", &x, &y, &end) == 2 && x >= 0 && y >= 0
                       ? std::string()
                       : "expected X,Y in pixels, e.g. 160,120";
        });

    CLI::App* render_cmd = app.add_subcommand("render", "render one frame headless to a PNG");
    render_cmd->add_option("scene", input, "compiled scene (.orb)")->required();
    render_cmd->add_option("-o,--output", output, "PNG to write")->required();
    render_cmd->add_option("--size", size, "frame size WxH (default: the scene's <window>)");
    render_cmd->add_option("--time", time, "seconds since the animation started (default 0)")
        ->check(CLI::NonNegativeNumber);
    render_cmd->add_flag("--axes", axes, "draw the X, Y, Z axes in red, green, blue");
    render_cmd->add_flag("--stats", stats, "print draw calls and triangles");
    render_cmd->add_flag("-v,--verbose", verbose, "print each stage and its timing");
    bool cull = false;
    render_cmd->add_flag("--cull", cull, "frustum-cull on the GPU (the same picture)");
    bool paths = false, normals = false;
    render_cmd->add_flag("--paths", paths, "draw the Catmull-Rom curves animated models follow");
    render_cmd->add_flag("--normals", normals, "draw the vertex normals");
    std::string shading = "vertex", polygon = "scene";
    render_cmd->add_option("--shading", shading, "lighting per vertex (as the course) or fragment")
        ->check(CLI::IsMember({"vertex", "fragment"}));
    render_cmd->add_option("--polygon", polygon, "fill or line (default: the scene's look)")
        ->check(CLI::IsMember({"scene", "fill", "line"}));

    orrery::BenchRequest bench_request;
    CLI::App* bench = app.add_subcommand("bench", "time N headless frames: CPU and GPU per frame");
    bench->add_option("scene", input, "compiled scene (.orb)")->required();
    bench->add_option("--frames", bench_request.frames, "frames to time (default 100)")
        ->check(CLI::Range(1, 1000000));
    bench->add_option("--size", size, "frame size WxH (default: the scene's <window>)");
    bench->add_option("--time", bench_request.start_time, "scene time of the first frame")
        ->check(CLI::NonNegativeNumber);
    bench->add_flag("--cull", bench_request.cull, "frustum-cull on the GPU (a compute pass)");

    bool json = false;
    bench->add_flag("--json", json, "as JSON");
    CLI::App* info = app.add_subcommand("info", "print what is inside a blob");
    info->add_option("scene", input, "compiled scene (.orb)")->required();
    info->add_flag("--json", json, "as JSON");

    orrery::GltfExportOptions export_options;
    CLI::App* export_cmd =
        app.add_subcommand("export", "write the scene as glTF 2.0 (.glb, or .gltf + .bin)");
    export_cmd->add_option("scene", input, "compiled scene (.orb)")->required();
    export_cmd->add_option("-o,--output", output, "scene.glb, or scene.gltf (scene.bin beside it)")
        ->required();
    export_cmd
        ->add_option("--duration", export_options.duration,
                     "seconds of animation (default: the scene's loop)")
        ->check(CLI::PositiveNumber);
    export_cmd
        ->add_option("--tolerance", export_options.tolerance,
                     "largest animation error, a fraction of the scene's size (default 0.001)")
        ->check(CLI::Range(1e-7, 1.0));
    export_cmd
        ->add_option(
            "--samples", export_options.samples_per_segment,
            "keyframes per curve segment and spin period (default: as the tolerance needs)")
        ->check(CLI::Range(1, 4096));
    export_cmd->add_flag("-v,--verbose", verbose, "print what was written and the sampling");

    if (int status = orrery::parse_command_line(app, argc, argv); status >= 0) return status;
    if (*export_cmd && !export_path_ok(output)) {
        std::cerr << "orrery: error: the output must end in .glb or .gltf, not '" << output
                  << "'\n";
        return orrery::kExitBadUsage;
    }

    orrery::RenderRequest request;
    request.axes = axes;
    request.time = time;
    request.paths = paths;
    request.normals = normals;
    request.cull = cull;
    request.shading = shading == "fragment" ? orrery::Shading::Fragment : orrery::Shading::Vertex;
    request.polygon = polygon == "fill"   ? orrery::PolygonOverride::Fill
                      : polygon == "line" ? orrery::PolygonOverride::Line
                                          : orrery::PolygonOverride::Scene;
    if (!size.empty() && !parse_size(size, request.width, request.height)) {
        std::cerr << "orrery: error: --size must be WIDTHxHEIGHT between 1x1 and 16384x16384, "
                     "not '"
                  << size << "'\n";
        return orrery::kExitBadUsage;
    }

    std::string error;
    // Map and verify are timed apart for -v; together they are load_blob.
    orrery::StageClock clock;
    orrery::StageClock* stages = verbose ? &clock : nullptr;
    // A watched blob may be rewritten in place: the viewer then keeps a copy, not a mapping.
    const bool watching = *view && viewer.watch;
    std::optional<orrery::MappedFile> file = watching ? orrery::MappedFile::read_copy(input, error)
                                                      : orrery::MappedFile::open(input, error);
    if (!file) {
        std::cerr << input << ": error: " << error << "\n";
        return orrery::kExitBadInput;
    }
    clock.mark("map");
    std::optional<orrery::Blob> blob = orrery::verify_file(std::move(*file), error);
    clock.mark("verify");
    if (!blob) {
        std::cerr << input << ": error: " << error << "\n";
        return orrery::kExitBadInput;
    }
    if (*info) {
        std::cout << (json ? orrery::describe_blob_json(*blob->scene, blob->file.size())
                           : orrery::describe_blob_text(*blob->scene, blob->file.size()));
        return orrery::kExitOk;
    }
    if (*export_cmd) return export_scene(blob->view, input, output, export_options, verbose);
    if (*bench) {
        bench_request.width = request.width;
        bench_request.height = request.height;
        std::unique_ptr<orrery::HeadlessContext> context = orrery::HeadlessContext::create(error);
        if (!context) {
            std::cerr << "orrery: error: " << error << "\n";
            return orrery::kExitBadInput;
        }
        std::optional<orrery::BenchResult> result =
            orrery::bench_frames(blob->view, bench_request, error);
        if (!result) {
            std::cerr << input << ": error: " << error << "\n";
            return orrery::kExitBadInput;
        }
        std::cout << (json ? orrery::bench_json(*result) : orrery::bench_text(*result));
        return orrery::kExitOk;
    }
    if (*view) {
        viewer.axes = axes;
        for (const std::string& text : clicks) {
            int x = 0, y = 0;
            std::sscanf(text.c_str(), "%d,%d", &x, &y);
            viewer.clicks.emplace_back(x, y);
        }
        return orrery::run_viewer(input, std::move(*blob), viewer, stages);
    }
    return render(*blob, input, output, request, stats, stages);
}
