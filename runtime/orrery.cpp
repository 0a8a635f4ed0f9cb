// orrery: draws a compiled .orb blob, in a window (`view`) or headless to a PNG (`render`).
#include "blob/blob.h"
#include "export/gltf_export.h"
#include "export/html_page.h"
#include "export/web_bundle.h"
#include "headless/frame_bench.h"
#include "headless/headless.h"
#include "info/blob_info.h"
#include "reference/reference_overlay.h"
#include "stage_clock.h"
#include "view/camera_xml.h"
#include "view/viewer.h"

#include "cli.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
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

// Everything the command line can say, for whichever subcommand it names.
struct Args {
    std::string input, output, size;
    bool axes = false, stats = false, verbose = false, json = false;
    double time = 0.0;
    bool cull = false, paths = false, normals = false, debug_gl = false;
    std::string shading = "vertex", polygon = "scene";
    std::string camera;            // --camera: a <camera> element, or a file that holds one
    std::vector<std::string> show; // --show's debug views
    std::string reference;         // --reference: a screenshot to lay over the frame
    std::string overlay = "blend"; // --overlay: blend, difference or flicker
    double overlay_opacity = 0.5;  // --overlay-opacity: the blend's weight of the reference
    orrery::ViewerOptions viewer;
    std::vector<std::string> clicks; // "X,Y"
    std::vector<std::string> keys;   // key names, as the help shows them
    orrery::BenchRequest bench;
    orrery::GltfExportOptions export_options;
};

// The subcommands, once parsed: the one named is true.
struct Commands {
    CLI::App *view = nullptr, *render = nullptr, *bench = nullptr, *info = nullptr,
             *export_cmd = nullptr;
};

// Prints `error` about `path` in the one form of message and returns the bad-input status.
int fail(const std::string& path, const orrery::Error& error) {
    std::cerr << orrery::error_message(path, error.line, error.what) << "\n";
    return orrery::kExitBadInput;
}

// Lays --reference over `frame` as --overlay asks and prints the conformance tool's score of
// the frame (before the overlay) against it.
int overlay_reference(const Args& a, const orrery::fb::Scene& scene, orrery::Image& frame) {
    const orrery::Result<orrery::Image> reference =
        orrery::read_reference(a.reference, frame.width, frame.height);
    if (!reference) return fail(a.reference, reference.error());
    const bool wireframe = orrery::is_wireframe_scene(scene);
    std::printf("%s: %s %.4f\n", a.reference.c_str(), wireframe ? "line F1" : "block score",
                orrery::reference_score(frame, *reference, wireframe));
    std::fflush(stdout);
    frame = orrery::overlay_image(frame, *reference, *orrery::overlay_mode(a.overlay),
                                  a.overlay_opacity);
    return orrery::kExitOk;
}

// `stages` is null unless -v asked for the stage timings.
int render(const orrery::Blob& blob, const Args& a, const orrery::RenderRequest& request,
           orrery::StageClock* stages) {
    orrery::HeadlessOptions context_options;
    context_options.debug = a.debug_gl;
    context_options.debug_echo = &std::cerr;
    const auto context = orrery::HeadlessContext::create(context_options);
    if (!context) return fail("orrery", context.error());
    if (stages) stages->mark("context");
    orrery::Result<orrery::RenderResult> result = orrery::render_image(blob.view, request, stages);
    if (!result) return fail(a.input, result.error());
    if (!a.reference.empty())
        if (int status = overlay_reference(a, *blob.scene, result->image)) return status;
    if (const orrery::Result<void> written = orrery::write_png(a.output, result->image); !written)
        return fail(a.output, written.error());
    if (stages) {
        stages->mark("encode");
        std::printf("%s: %dx%d, %u draw calls, %llu triangles\n", a.output.c_str(),
                    result->image.width, result->image.height, result->draw_calls,
                    static_cast<unsigned long long>(result->triangles));
        stages->print(stdout);
        std::fflush(stdout);
    }
    if (a.stats)
        std::cout << "draw calls: " << result->draw_calls << "\ntriangles: " << result->triangles
                  << "\n";
    return orrery::kExitOk;
}

// Prints `error` about the file at `path`; the status for bad input.
int report(const std::string& path, const orrery::Error& error) {
    std::cerr << orrery::error_message(path, error.line, error.what) << "\n";
    return orrery::kExitBadInput;
}

void print_export_stats(const std::string& output, const orrery::GltfExportStats& s) {
    std::printf("%s: %zu nodes, %zu meshes, %zu materials, %zu textures, %zu lights\n",
                output.c_str(), s.nodes, s.meshes, s.materials, s.textures, s.lights);
    if (s.channels > 0)
        std::printf("animation: %.6g s, %zu channels, %zu keyframes, %u-%u keys per curve segment "
                    "or spin period, estimated error %.3g (tolerance %.3g)\n",
                    s.duration, s.channels, s.keyframes, s.min_samples, s.max_samples, s.max_error,
                    s.tolerance);
    for (const std::string& note : s.notes)
        std::printf("note: %s\n", note.c_str());
}

// The file name without its folder, as the page's title.
std::string file_name(const std::string& path) {
    return path.substr(path.rfind('/') + 1);
}

int export_page(const orrery::BlobView& blob, const Args& a) {
    const std::optional<orrery::WebBundle> bundle = orrery::built_in_web_bundle();
    if (!bundle)
        return report(a.output, orrery::Error{"this orrery was built without the web page "
                                              "(-DORRERY_WEB=OFF): it writes .glb and .gltf only"});
    orrery::HtmlPageOptions options;
    options.gltf = a.export_options;
    options.title = file_name(a.input);
    const orrery::Result<orrery::HtmlPage> page = orrery::make_html_page(blob, options, *bundle);
    if (!page) return report(a.input, page.error());
    if (orrery::Result<void> written = orrery::write_html_page(a.output, *page); !written)
        return report(a.output, written.error());
    if (!a.verbose) return orrery::kExitOk;
    print_export_stats(a.output, page->stats);
    std::printf("page: %zu bytes: scene data %zu (glb %zu, sky %zu before encoding), code %zu\n",
                page->html.size(), page->embedded_bytes, page->glb_bytes, page->sky_bytes,
                page->code_bytes);
    return orrery::kExitOk;
}

int export_scene(const orrery::BlobView& blob, const Args& a) {
    if (orrery::is_html_path(a.output)) return export_page(blob, a);
    const orrery::Result<orrery::GltfContainer> container = orrery::gltf_container_of(a.output);
    if (!container) return report(a.output, container.error());
    const orrery::Result<orrery::GltfExport> out =
        orrery::export_gltf(blob, a.export_options, *container, orrery::gltf_bin_name(a.output));
    if (!out) return report(a.input, out.error());
    if (orrery::Result<void> written = orrery::write_gltf(a.output, *out); !written)
        return report(a.output, written.error());
    if (a.verbose) print_export_stats(a.output, out->stats);
    return orrery::kExitOk;
}

int bench(const orrery::Blob& blob, const Args& a, const orrery::RenderRequest& request) {
    orrery::BenchRequest bench_request = a.bench;
    bench_request.width = request.width;
    bench_request.height = request.height;
    const auto context = orrery::HeadlessContext::create();
    if (!context) return fail("orrery", context.error());
    const orrery::Result<orrery::BenchResult> result =
        orrery::bench_frames(blob.view, bench_request);
    if (!result) return fail(a.input, result.error());
    std::cout << (a.json ? orrery::bench_json(*result) : orrery::bench_text(*result));
    return orrery::kExitOk;
}

int view(orrery::Blob blob, Args& a, orrery::StageClock* stages) {
    a.viewer.axes = a.axes;
    if (!a.reference.empty()) {
        // Before the window opens: a reference that cannot be used is said at once.
        const orrery::fb::Window& window = *blob.scene->window();
        orrery::Result<orrery::Image> reference =
            orrery::read_reference(a.reference, int(window.width()), int(window.height()));
        if (!reference) return fail(a.reference, reference.error());
        a.viewer.reference_path = a.reference;
        a.viewer.reference = std::move(*reference);
        a.viewer.overlay = orrery::overlay_mode(a.overlay);
        a.viewer.overlay_opacity = float(a.overlay_opacity);
    }
    for (const std::string& text : a.clicks) {
        int x = 0, y = 0;
        std::sscanf(text.c_str(), "%d,%d", &x, &y);
        a.viewer.clicks.emplace_back(x, y);
    }
    for (const std::string& name : a.keys)
        a.viewer.keys.push_back(orrery::key_from_name(name));
    return orrery::run_viewer(a.input, std::move(blob), a.viewer, stages);
}

// --reference, --overlay and --overlay-opacity, which view and render share.
void add_reference_options(CLI::App& command, Args& a, const std::string& over) {
    CLI::Option* reference = command.add_option(
        "--reference", a.reference,
        "a screenshot (PNG; a course window capture is cropped to its client area) to lay over " +
            over + "; prints the conformance score");
    command
        .add_option("--overlay", a.overlay,
                    "with --reference: blend (the default), difference or flicker")
        ->check(CLI::IsMember({"blend", "difference", "flicker"}))
        ->needs(reference);
    command
        .add_option("--overlay-opacity", a.overlay_opacity,
                    "with --reference: the blend's weight of the reference, 0 to 1 (default 0.5)")
        ->check(CLI::Range(0.0, 1.0))
        ->needs(reference);
}

void add_view(CLI::App& app, Commands& c, Args& a) {
    CLI::App* view = c.view = app.add_subcommand("view", "open the scene in a window");
    orrery::ViewerOptions& viewer = a.viewer;
    view->add_option("scene", a.input, "compiled scene (.orb)")->required();
    view->add_flag("--axes", a.axes, "draw the X, Y, Z axes in red, green, blue");
    view->add_flag("--watch", viewer.watch, "reload the blob when it changes, keeping the camera");
    view->add_option("--watch-interval", viewer.watch_interval,
                     "seconds between checks of the blob's time stamp (default 0.25)")
        ->check(CLI::Range(0.001, 60.0));
    view->add_option("--time", viewer.start_time, "scene time at the first frame (seconds)");
    view->add_flag("--paused", viewer.paused, "start with the animation clock stopped");
    view->add_option("--screenshot", viewer.screenshot_path, "file for F12 screenshots");
    view->add_option("--screenshot-after", viewer.screenshot_after,
                     "take a screenshot after N frames and quit (for tests)");
    view->add_flag("-v,--verbose", a.verbose, "print the start-up stages and their timings");
    view->add_flag("--cull", viewer.cull, "frustum-cull on the GPU (a compute pass)");
    view->add_flag("--inspector", viewer.inspector, "open the inspector panel at start (key I)");
    view->add_flag("--debug-gl", viewer.debug_gl,
                   "a GL debug context: print each GL debug message (errors, warnings) to stderr");
    view->add_option("--click", a.clicks,
                     "X,Y: a scripted left click at that window pixel, one per frame after the "
                     "first (repeatable; for tests and screenshots)")
        ->check([](const std::string& text) {
            int x = 0, y = 0;
            char end = 0;
            return std::sscanf(text.c_str(), "%d,%d%c", &x, &y, &end) == 2 && x >= 0 && y >= 0
                       ? std::string()
                       : "expected X,Y in pixels, e.g. 160,120";
        });
    add_reference_options(*view, a, "the live view");
    view->add_option("--key", a.keys,
                     "KEY: a scripted key press (as the help names it: F2, R, +), one per "
                     "frame after the first (repeatable; for tests)")
        ->check([](const std::string& name) {
            return orrery::key_from_name(name) != orrery::Key::Unknown
                       ? std::string()
                       : "expected a key as the help names it, e.g. F2, R, +";
        });
}

void add_render(CLI::App& app, Commands& c, Args& a) {
    CLI::App* render = c.render =
        app.add_subcommand("render", "render one frame headless to a PNG");
    render->add_option("scene", a.input, "compiled scene (.orb)")->required();
    render->add_option("-o,--output", a.output, "PNG to write")->required();
    render->add_option("--size", a.size, "frame size WxH (default: the scene's <window>)");
    render->add_option("--time", a.time, "seconds since the animation started (default 0)")
        ->check(CLI::NonNegativeNumber);
    render->add_flag("--axes", a.axes, "draw the X, Y, Z axes in red, green, blue");
    render->add_flag("--stats", a.stats, "print draw calls and triangles");
    render->add_flag("-v,--verbose", a.verbose, "print each stage and its timing");
    render->add_flag("--cull", a.cull, "frustum-cull on the GPU (the same picture)");
    render->add_flag("--paths", a.paths, "draw the Catmull-Rom curves animated models follow");
    render->add_flag("--normals", a.normals, "draw the vertex normals");
    render->add_flag("--debug-gl", a.debug_gl,
                     "a GL debug context: print each GL debug message to stderr");
    render->add_option("--shading", a.shading, "lighting per vertex (as the course) or fragment")
        ->check(CLI::IsMember({"vertex", "fragment"}));
    render->add_option("--polygon", a.polygon, "fill, line or point (default: the scene's look)")
        ->check(CLI::IsMember({"scene", "fill", "line", "point"}));
    render
        ->add_option("--show", a.show,
                     "debug views, comma-separated: lights, faces, uv, frames, points (as "
                     "--polygon point), wireframe (--polygon line), normals, axes, paths")
        ->delimiter(',')
        ->check(CLI::IsMember({"lights", "faces", "uv", "frames", "points", "wireframe", "normals",
                               "axes", "paths"}));
    render
        ->add_option("--camera", a.camera,
                     "draw through this <camera> element (as orrery view's F2 prints it), or "
                     "the one in this file (the element alone or a whole scene)")
        ->check([](const std::string& text) {
            return text.empty() ? "expected a <camera> element or a file's name" : "";
        });
    add_reference_options(*render, a, "the frame");
}

void add_bench_and_info(CLI::App& app, Commands& c, Args& a) {
    CLI::App* bench = c.bench =
        app.add_subcommand("bench", "time N headless frames: CPU and GPU per frame");
    bench->add_option("scene", a.input, "compiled scene (.orb)")->required();
    bench->add_option("--frames", a.bench.frames, "frames to time (default 100)")
        ->check(CLI::Range(1, 1000000));
    bench->add_option("--size", a.size, "frame size WxH (default: the scene's <window>)");
    bench->add_option("--time", a.bench.start_time, "scene time of the first frame")
        ->check(CLI::NonNegativeNumber);
    bench->add_flag("--cull", a.bench.cull, "frustum-cull on the GPU (a compute pass)");
    bench->add_flag("--json", a.json, "as JSON");

    CLI::App* info = c.info = app.add_subcommand("info", "print what is inside a blob");
    info->add_option("scene", a.input, "compiled scene (.orb)")->required();
    info->add_flag("--json", a.json, "as JSON");
}

void add_export(CLI::App& app, Commands& c, Args& a) {
    CLI::App* export_cmd = c.export_cmd =
        app.add_subcommand("export", "write the scene as glTF 2.0 (.glb, or .gltf + .bin) or as "
                                     "a web page (.html)");
    orrery::GltfExportOptions& options = a.export_options;
    export_cmd->add_option("scene", a.input, "compiled scene (.orb)")->required();
    export_cmd
        ->add_option("-o,--output", a.output,
                     "scene.glb, scene.gltf (scene.bin beside it) or scene.html (one page)")
        ->required();
    export_cmd
        ->add_option("--duration", options.duration,
                     "seconds of animation (default: the scene's loop)")
        ->check(CLI::PositiveNumber);
    export_cmd
        ->add_option("--tolerance", options.tolerance,
                     "largest animation error, a fraction of the scene's size (default 0.001)")
        ->check(CLI::Range(1e-7, 1.0));
    export_cmd
        ->add_option(
            "--samples", options.samples_per_segment,
            "keyframes per curve segment and spin period (default: as the tolerance needs)")
        ->check(CLI::Range(1, 4096));
    export_cmd->add_flag(
        "--compress-mesh", options.compress_mesh,
        "quantise and meshopt-encode meshes and keyframes (EXT_meshopt_compression)");
    export_cmd->add_flag("-v,--verbose", a.verbose, "print what was written and the sampling");
}

// --show's views into `request`; a view that is also a flag (--axes) or a --polygon mode
// sets the same thing.
void apply_show(const std::vector<std::string>& show, orrery::RenderRequest& request) {
    for (const std::string& name : show) {
        if (name == "lights") request.lights = true;
        if (name == "faces") request.faces = true;
        if (name == "uv") request.uv = true;
        if (name == "frames") request.frames = true;
        if (name == "normals") request.normals = true;
        if (name == "axes") request.axes = true;
        if (name == "paths") request.paths = true;
        if (name == "points") request.polygon = orrery::PolygonOverride::Point;
        if (name == "wireframe") request.polygon = orrery::PolygonOverride::Line;
    }
}

// The render settings the command line gives, or a usage error (printed) for a bad --size.
std::optional<orrery::RenderRequest> render_request(const Args& a) {
    orrery::RenderRequest request;
    request.axes = a.axes;
    request.time = a.time;
    request.paths = a.paths;
    request.normals = a.normals;
    request.cull = a.cull;
    request.shading = a.shading == "fragment" ? orrery::Shading::Fragment : orrery::Shading::Vertex;
    request.polygon = a.polygon == "fill"    ? orrery::PolygonOverride::Fill
                      : a.polygon == "line"  ? orrery::PolygonOverride::Line
                      : a.polygon == "point" ? orrery::PolygonOverride::Point
                                             : orrery::PolygonOverride::Scene;
    apply_show(a.show, request);
    if (!a.size.empty() && !parse_size(a.size, request.width, request.height)) {
        std::cerr << orrery::error_message("orrery", "--size must be WIDTHxHEIGHT between 1x1 and "
                                                     "16384x16384, not '" +
                                                         a.size + "'")
                  << "\n";
        return std::nullopt;
    }
    return request;
}

// The camera `option` gives (the element's text, or the name of a file that holds it), read
// over the blob's camera into `out`; the bad-input status, reported, when it cannot be read.
int read_camera_option(const std::string& option, const orrery::fb::Camera& blob_camera,
                       std::optional<orrery::fb::Camera>& out) {
    const size_t first = option.find_first_not_of(" \t\r\n");
    const bool inline_text = first != std::string::npos && option[first] == '<';
    std::string text = option;
    const std::string path = inline_text ? "--camera" : option;
    if (!inline_text) {
        std::ifstream file(option, std::ios::binary);
        std::ostringstream contents;
        if (file) contents << file.rdbuf();
        if (!file || file.bad())
            return fail(
                path, orrery::Error{std::string("cannot read the file: ") + std::strerror(errno)});
        text = contents.str();
    }
    const orrery::Result<orrery::fb::Camera> camera = orrery::read_camera_xml(text, blob_camera);
    if (!camera) return fail(path, camera.error());
    out = *camera;
    return orrery::kExitOk;
}

// Maps (or, for a watched blob, copies) and verifies the input, marking "map" and "verify".
orrery::Result<orrery::Blob> load(const std::string& input, bool copy, orrery::StageClock& clock) {
    // A watched blob may be rewritten in place: the viewer then keeps a copy, not a mapping.
    orrery::Result<orrery::MappedFile> file =
        copy ? orrery::MappedFile::read_copy(input) : orrery::MappedFile::open(input);
    if (!file) return file.error();
    clock.mark("map");
    orrery::Result<orrery::Blob> blob = orrery::verify_file(std::move(*file));
    clock.mark("verify");
    return blob;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"orrery: draws a compiled scene (.orb)"};
    app.set_version_flag("--version", "orrery " ORRERY_VERSION);
    app.require_subcommand(1);
    Args a;
    Commands c;
    add_view(app, c, a);
    add_render(app, c, a);
    add_bench_and_info(app, c, a);
    add_export(app, c, a);
    if (int status = orrery::parse_command_line(app, argc, argv); status >= 0) return status;
    if (*c.export_cmd && !orrery::gltf_container_of(a.output) && !orrery::is_html_path(a.output)) {
        std::cerr << orrery::error_message("orrery", "the output must end in .glb or .gltf "
                                                     "(glTF) or .html (a web page), not '" +
                                                         a.output + "'")
                  << "\n";
        return orrery::kExitBadUsage;
    }
    const std::optional<orrery::RenderRequest> request = render_request(a);
    if (!request) return orrery::kExitBadUsage;

    // Map and verify are timed apart for -v; together they are load_blob.
    orrery::StageClock clock;
    orrery::StageClock* stages = a.verbose ? &clock : nullptr;
    orrery::Result<orrery::Blob> blob = load(a.input, *c.view && a.viewer.watch, clock);
    if (!blob) return fail(a.input, blob.error());
    if (*c.info) {
        std::cout << (a.json ? orrery::describe_blob_json(*blob->scene, blob->file.size())
                             : orrery::describe_blob_text(*blob->scene, blob->file.size()));
        return orrery::kExitOk;
    }
    if (*c.export_cmd) return export_scene(blob->view, a);
    if (*c.bench) return bench(*blob, a, *request);
    if (*c.view) return view(std::move(*blob), a, stages);
    orrery::RenderRequest through = *request;
    if (!a.camera.empty())
        if (int status = read_camera_option(a.camera, *blob->scene->camera(), through.camera))
            return status;
    return render(*blob, a, through, stages);
}
