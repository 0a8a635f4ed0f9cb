// orrery_conformance: compiles every test XML under a folder, renders it headless and scores
// the frame against the course's reference screenshot. Exit status 0 when every test compiled
// and rendered (the scores are reported, not judged), 1 otherwise, 2 on bad usage.
#include "conformance.h"

#include "blob/blob.h"
#include "compile.h"
#include "headless/headless.h"
#include "pack/compiled_scene.h"

#include "atomic_file.h"
#include "cli.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <set>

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
    if (const auto* batches = scene.batches())
        for (const orrery::fb::Batch* b : *batches)
            if (b->pipeline() != orrery::fb::Pipeline::Wireframe) return TestKind::Lit;
    return TestKind::Wireframe;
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
        r.error = "compile failed";
        for (const orrery::Diagnostic& d : diagnostics.items)
            if (d.severity == orrery::Severity::Error) {
                r.error = orrery::format_diagnostic(d);
                break;
            }
        return r;
    }
    r.compiled = true;

    std::string error;
    const std::string blob_path = (out_dir / (name + ".orb")).string();
    if (orrery::Result<void> written =
            orrery::write_file_atomically(blob_path, compiled.blob.data(), compiled.blob.size());
        !written) {
        r.error = blob_path + ": " + written.error().what;
        std::cerr << r.error << "\n";
        return r;
    }
    orrery::Result<orrery::Blob> blob = orrery::load_blob(blob_path);
    if (!blob) {
        r.error = blob_path + ": " + blob.error().what;
        std::cerr << r.error << "\n";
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
    orrery::Result<orrery::RenderResult> frame = orrery::render_image(blob->view, request);
    if (!frame) {
        r.error = xml + ": render failed: " + frame.error().what;
        std::cerr << r.error << "\n";
        return r;
    }
    r.rendered = true;

    orrery::Image reference;
    if (!r.reference.empty()) {
        std::optional<orrery::Image> capture = read_image(r.reference, error);
        if (capture) {
            r.client = find_client_area(*capture);
            reference = crop(*capture, r.client);
            score(r, reference, frame->image);
        } else {
            std::cerr << r.reference << ": warning: " << error << "\n";
            r.reference.clear();
        }
    }
    side = side_by_side(reference, frame->image);
    r.image = name + ".png";
    if (orrery::Result<void> written = write_png((out_dir / r.image).string(), side); !written) {
        std::cerr << (out_dir / r.image).string() << ": warning: " << written.error().what << "\n";
        r.image.clear();
    }
    return r;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"orrery_conformance: compiles and renders every test scene under a folder and "
                 "scores each frame against the reference screenshot beside it"};
    app.set_version_flag("--version", "orrery_conformance " ORRERY_VERSION);
    std::string dir, output = "build/conformance";
    app.add_option("dir", dir, "folder searched recursively for test XMLs")->required();
    app.add_option("-o,--output", output, "folder for the blobs, images and reports")
        ->capture_default_str();
    orrery::CompileOptions options;
    app.add_flag("--quantize", options.quantize, "compile as orreryc --quantize does");
    app.add_flag("--compress", options.compress_textures,
                 "compile as orreryc --compress does (S3TC textures)");
    std::string quality = "range";
    app.add_option("--compress-quality", quality,
                   "with --compress: range (the default) or cluster, as orreryc")
        ->check(CLI::IsMember({"range", "cluster"}))
        ->type_name("range|cluster");
    if (int status = orrery::parse_command_line(app, argc, argv); status >= 0) return status;
    if (quality == "cluster") options.texture_quality = orrery::CompressionQuality::Cluster;

    std::error_code ec;
    if (!fs::is_directory(dir, ec)) {
        std::cerr << "orrery_conformance: error: " << dir << ": no such folder\n";
        return orrery::kExitBadInput;
    }
    const std::vector<std::string> xmls = find_test_xmls(dir);
    if (xmls.empty()) {
        std::cerr << "orrery_conformance: error: " << dir << ": no .xml files\n";
        return orrery::kExitBadInput;
    }
    fs::create_directories(output, ec);
    if (ec) {
        std::cerr << "orrery_conformance: error: " << output << ": " << ec.message() << "\n";
        return orrery::kExitBadInput;
    }

    std::string context_error;
    std::unique_ptr<orrery::HeadlessContext> context;
    if (auto made = orrery::HeadlessContext::create())
        context = std::move(*made);
    else {
        context_error = "no headless GL context: " + made.error().what;
        std::cerr << "orrery_conformance: error: " << context_error << "\n";
    }

    std::vector<TestResult> results;
    std::vector<orrery::Image> thumbnails;
    std::set<std::string> used;
    for (const std::string& xml : xmls) {
        orrery::Image side;
        results.push_back(run_test(xml, output_name(dir, xml, used), output, context.get(),
                                   context_error, options, side));
        if (side.width > 0) thumbnails.push_back(downscale(side, 3));
    }

    std::string error;
    const fs::path out_dir(output);
    std::string summary_png = "summary.png";
    if (thumbnails.empty()) summary_png.clear();
    if (!thumbnails.empty())
        if (orrery::Result<void> written =
                write_png((out_dir / summary_png).string(), contact_sheet(thumbnails, 2));
            !written) {
            std::cerr << (out_dir / summary_png).string() << ": warning: " << written.error().what
                      << "\n";
            summary_png.clear();
        }
    bool ok = true;
    auto write_text = [&](const std::string& name, const std::string& text) {
        orrery::Result<void> written = orrery::write_file_atomically(
            (out_dir / name).string(), reinterpret_cast<const uint8_t*>(text.data()), text.size());
        if (!written) error = written.error().what;
        return written.ok();
    };
    if (!write_text("summary.json", summary_json(results)) ||
        !write_text("index.html", index_html(results, summary_png))) {
        std::cerr << output << ": error: " << error << "\n";
        ok = false;
    }

    std::cout << score_table(results);
    for (const TestResult& r : results)
        ok = ok && r.compiled && r.rendered;
    return ok ? orrery::kExitOk : orrery::kExitBadInput;
}
