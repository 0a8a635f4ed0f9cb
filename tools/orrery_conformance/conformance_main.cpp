// orrery_conformance: compiles every test XML under a folder, renders it headless and scores
// the frame against the course's reference screenshot. Exit status 0 when every test compiled
// and rendered (the scores are reported, not judged), 1 otherwise, 2 on bad usage.
//
// `orrery_conformance --compare OURS.png REF.png [--json]` scores one image against another of
// the same size instead (the browser tests' screenshots against `orrery render`): exit status 0
// with the scores printed, 1 when an image cannot be read or the sizes differ.
#include "conformance.h"
#include "reference/reference_overlay.h"

#include "atomic_file.h"
#include "blob/blob.h"
#include "compile.h"
#include "headless/headless.h"

#include "atomic_file.h"
#include "cli.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace fs = std::filesystem;
using namespace orrery::conformance;

namespace {

std::vector<std::string> find_test_xmls(const fs::path& dir) {
    std::vector<std::string> xmls;
    for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir)) {
        if (!e.is_regular_file()) continue;
        std::string ext = e.path().extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(),
                       [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        if (ext == ".xml") xmls.push_back(e.path().string());
    }
    std::sort(xmls.begin(), xmls.end());
    return xmls;
}

// A unique output name: the XML's stem, or its path below `dir` when the stem is taken.
std::string output_name(const fs::path& dir, const std::string& xml, std::set<std::string>& used) {
    std::string name = fs::path(xml).stem().string();
    if (used.count(name)) {
        name = fs::path(xml).lexically_relative(dir).replace_extension().string();
        std::replace(name.begin(), name.end(), '/', '_');
    }
    used.insert(name);
    return name;
}

// Without a blob to ask: a scene with lights is drawn lit.
TestKind kind_from_xml(const std::string& xml) {
    std::ifstream file(xml, std::ios::binary);
    std::string text{std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
    return text.find("<light") != std::string::npos ? TestKind::Lit : TestKind::Wireframe;
}

TestKind kind_from_blob(const orrery::fb::Scene& scene) {
    return orrery::is_wireframe_scene(scene) ? TestKind::Wireframe : TestKind::Lit;
}

void score(TestResult& r, const orrery::Image& reference, const orrery::Image& ours) {
    if (r.kind == TestKind::Wireframe) {
        r.geometry = line_f1(make_mask(ours, PixelClass::Geometry),
                             make_mask(reference, PixelClass::Geometry));
        r.axes = line_f1(make_mask(ours, PixelClass::Axes), make_mask(reference, PixelClass::Axes));
    } else {
        r.block = block_score(ours, reference);
        r.silhouette = line_f1(make_mask(ours, PixelClass::Silhouette),
                               make_mask(reference, PixelClass::Silhouette));
    }
}

// Marks `r` failed: `what` went wrong with the file at `path`, said on stderr and in the report.
void fail(TestResult& r, const std::string& path, const std::string& what) {
    r.error = path + ": " + what;
    std::cerr << orrery::error_message(path, what) << "\n";
}

// The compiler's first error, or a plain "compile failed".
std::string first_error(const orrery::Diagnostics& diagnostics) {
    for (const orrery::Diagnostic& d : diagnostics.items)
        if (d.severity == orrery::Severity::Error) return orrery::format_diagnostic(d);
    return "compile failed";
}

// The client area of the test's reference screenshot; empty (and no reference) when it has
// none or it does not decode.
orrery::Image load_reference(TestResult& r) {
    if (r.reference.empty()) return {};
    const orrery::Result<orrery::Image> capture = read_image(r.reference);
    if (!capture) {
        std::cerr << r.reference << ": warning: " << capture.error().what << "\n";
        r.reference.clear();
        return {};
    }
    r.client = find_client_area(*capture);
    return crop(*capture, r.client);
}

// Compiles, renders and scores one test; `side` gets its side-by-side image.
TestResult run_test(const std::string& xml, const std::string& name, const fs::path& out_dir,
                    orrery::HeadlessContext* context, const std::string& context_error,
                    const orrery::CompileOptions& options, orrery::Image& side) {
    TestResult r;
    r.name = name;
    r.xml = xml;
    r.phase = test_phase(xml);
    r.reference = find_reference(xml);
    r.kind = kind_from_xml(xml);

    orrery::Diagnostics diagnostics;
    orrery::CompileResult compiled = orrery::compile_scene(xml, diagnostics, options);
    if (compiled.blob.empty() || diagnostics.has_errors()) {
        std::cerr << diagnostics.to_string();
        r.error = first_error(diagnostics);
        return r;
    }
    r.compiled = true;

    const std::string blob_path = (out_dir / (name + ".orb")).string();
    if (orrery::Result<void> written =
            orrery::write_file_atomically(blob_path, compiled.blob.data(), compiled.blob.size());
        !written) {
        fail(r, blob_path, written.error().what);
        return r;
    }
    orrery::Result<orrery::Blob> blob = orrery::load_blob(blob_path);
    if (!blob) {
        fail(r, blob_path, blob.error().what);
        return r;
    }
    r.kind = kind_from_blob(*blob->scene);
    if (!context) {
        r.error = context_error;
        return r;
    }
    orrery::RenderRequest request;
    request.axes = true;
    // The course's engines draw the Catmull-Rom curves their models follow (test_3_1 shows it).
    request.paths = true;
    const orrery::Image reference = load_reference(r);
    if (const std::optional<double> time =
            fit_reference_time(r.kind, blob->view, request, reference))
        r.time = request.time = *time;
    orrery::Result<orrery::RenderResult> frame = orrery::render_image(blob->view, request);
    if (!frame) {
        fail(r, xml, "render failed: " + frame.error().what);
        return r;
    }
    r.rendered = true;
    if (reference.width > 0) score(r, reference, frame->image);
    side = side_by_side(reference, frame->image);
    r.image = name + ".png";
    if (orrery::Result<void> written = write_png((out_dir / r.image).string(), side); !written) {
        std::cerr << (out_dir / r.image).string() << ": warning: " << written.error().what << "\n";
        r.image.clear();
    }
    return r;
}

struct Options {
    std::string dir;
    std::string output = "build/conformance";
    orrery::CompileOptions compile;
    std::vector<std::string> compare; // OURS and REF, or empty for a folder run
    bool json = false;
};

// -1 to go on with `options`, else the status to exit with.
int parse_options(int argc, char** argv, Options& options) {
    CLI::App app{"orrery_conformance: compiles and renders every test scene under a folder and "
                 "scores each frame against the reference screenshot beside it"};
    app.set_version_flag("--version", "orrery_conformance " ORRERY_VERSION);
    CLI::Option* dir =
        app.add_option("dir", options.dir, "folder searched recursively for test XMLs");
    app.add_option("--compare", options.compare,
                   "score OURS against REF (two images of one size) instead of a folder run")
        ->expected(2)
        ->type_name("OURS REF")
        ->excludes(dir);
    app.add_flag("--json", options.json, "with --compare: the scores as one JSON object");
    app.add_option("-o,--output", options.output, "folder for the blobs, images and reports")
        ->capture_default_str();
    app.add_flag("--quantize", options.compile.quantize, "compile as orreryc --quantize does");
    std::string align = "course";
    app.add_option("--align", align,
                   "compile align=\"true\" curves as orreryc --align does: course (the "
                   "course's engines' frame, as the references show it; the default) or time")
        ->check(CLI::IsMember({"time", "course"}))
        ->type_name("time|course");
    app.add_flag("--compress", options.compile.compress_textures,
                 "compile as orreryc --compress does (S3TC textures)");
    std::string quality = "range";
    app.add_option("--compress-quality", quality,
                   "with --compress: range (the default) or cluster, as orreryc")
        ->check(CLI::IsMember({"range", "cluster"}))
        ->type_name("range|cluster");
    if (int status = orrery::parse_command_line(app, argc, argv); status >= 0) return status;
    if (options.dir.empty() && options.compare.empty()) {
        std::cerr << orrery::error_message("orrery_conformance",
                                           "a folder or --compare OURS REF is required")
                  << "\n";
        return orrery::kExitBadUsage;
    }
    if (quality == "cluster") options.compile.texture_quality = orrery::CompressionQuality::Cluster;
    options.compile.course_align = align == "course";
    return -1;
}

// The test XMLs under the folder, with the output folder made; otherwise an error about the
// folder `path` names.
orrery::Result<std::vector<std::string>> find_inputs(const Options& options, std::string& path) {
    std::error_code ec;
    path = options.dir;
    if (!fs::is_directory(options.dir, ec)) return orrery::Error{"no such folder"};
    std::vector<std::string> xmls = find_test_xmls(options.dir);
    if (xmls.empty()) return orrery::Error{"no .xml files"};
    path = options.output;
    fs::create_directories(options.output, ec);
    if (ec) return orrery::Error{ec.message()};
    return xmls;
}

// summary.png, summary.json and index.html in the output folder; false when a report (not
// the picture, which is only a warning) could not be written.
bool write_reports(const fs::path& out_dir, const std::vector<TestResult>& results,
                   const std::vector<orrery::Image>& thumbnails) {
    std::string summary_png = thumbnails.empty() ? "" : "summary.png";
    if (!thumbnails.empty())
        if (orrery::Result<void> written =
                write_png((out_dir / summary_png).string(), contact_sheet(thumbnails, 2));
            !written) {
            std::cerr << (out_dir / summary_png).string() << ": warning: " << written.error().what
                      << "\n";
            summary_png.clear();
        }
    for (const auto& [name, text] : {std::pair{"summary.json", summary_json(results)},
                                     std::pair{"index.html", index_html(results, summary_png)}}) {
        const std::string path = (out_dir / name).string();
        if (orrery::Result<void> written = orrery::write_file_atomically(
                path, reinterpret_cast<const uint8_t*>(text.data()), text.size());
            !written) {
            std::cerr << orrery::error_message(path, written.error().what) << "\n";
            return false;
        }
    }
    return true;
}

// --compare: both images read, then scored; the scores on stdout.
int compare_files(const Options& options) {
    const std::string& ours_path = options.compare[0];
    const std::string& reference_path = options.compare[1];
    const orrery::Result<orrery::Image> ours = read_image(ours_path);
    if (!ours) {
        std::cerr << orrery::error_message(ours_path, ours.error().what) << "\n";
        return orrery::kExitBadInput;
    }
    const orrery::Result<orrery::Image> reference = read_image(reference_path);
    if (!reference) {
        std::cerr << orrery::error_message(reference_path, reference.error().what) << "\n";
        return orrery::kExitBadInput;
    }
    const orrery::Result<Comparison> scores = compare_images(*ours, *reference);
    if (!scores) {
        std::cerr << orrery::error_message(ours_path, scores.error().what) << "\n";
        return orrery::kExitBadInput;
    }
    std::cout << (options.json ? comparison_json(*scores) : comparison_text(*scores));
    return orrery::kExitOk;
}

} // namespace

int main(int argc, char** argv) {
    Options options;
    if (int status = parse_options(argc, argv, options); status >= 0) return status;
    if (!options.compare.empty()) return compare_files(options);
    std::string at_fault;
    const orrery::Result<std::vector<std::string>> xmls = find_inputs(options, at_fault);
    if (!xmls) {
        std::cerr << orrery::error_message(at_fault, xmls.error().what) << "\n";
        return orrery::kExitBadInput;
    }

    std::string context_error;
    std::unique_ptr<orrery::HeadlessContext> context;
    if (auto made = orrery::HeadlessContext::create()) {
        context = std::move(*made);
    } else {
        context_error = "no headless GL context: " + made.error().what;
        std::cerr << orrery::error_message("orrery_conformance", context_error) << "\n";
    }

    std::vector<TestResult> results;
    std::vector<orrery::Image> thumbnails;
    std::set<std::string> used;
    for (const std::string& xml : *xmls) {
        orrery::Image side;
        results.push_back(run_test(xml, output_name(options.dir, xml, used), options.output,
                                   context.get(), context_error, options.compile, side));
        if (side.width > 0) thumbnails.push_back(downscale(side, 3));
    }
    bool ok = write_reports(options.output, results, thumbnails);
    std::cout << score_table(results);
    for (const TestResult& r : results)
        ok = ok && r.compiled && r.rendered;
    return ok ? orrery::kExitOk : orrery::kExitBadInput;
}
