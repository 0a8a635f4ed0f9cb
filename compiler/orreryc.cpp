// orreryc: compiles a scene XML into an .orb blob, once or whenever its inputs change.
#include "compile.h"

#include "atomic_file.h"
#include "cli.h"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <thread>

namespace {

namespace fs = std::filesystem;

struct Options {
    std::string input, output, deps;
    bool verbose = false, werror = false, watch = false;
    orrery::WriteOptions write; // --fsync
    orrery::CompileOptions compile;
    std::string align = "time"; // --align
};

// A Make rule: "out: in1 in2 ...", spaces in names escaped as Make wants them.
std::string depfile_text(const std::string& output, const std::vector<std::string>& inputs) {
    auto escape = [](const std::string& path) {
        std::string out;
        for (char c : path) {
            if (c == ' ' || c == '#') out += '\\';
            if (c == '$') out += '$';
            out += c;
        }
        return out;
    };
    std::string text = escape(output) + ":";
    for (const std::string& in : inputs)
        text += " \\\n  " + escape(in);
    return text + "\n";
}

void print_report(const Options& o, const orrery::CompileResult& r) {
    const orrery::CompiledScene& s = r.scene;
    std::cout << o.output << ": " << r.blob.size() << " bytes\n";
    for (const orrery::StageTime& t : r.stages)
        std::printf("  %-32s %8.2f ms\n", t.stage, t.milliseconds);
    for (size_t i = 0; i < s.mesh_sources.size(); ++i)
        std::cout << "  mesh " << i << ": " << s.mesh_sources[i]
                  << (i < r.mesh_formats.size() ? " (" + r.mesh_formats[i] + ")" : "") << "\n";
    std::cout << "  nodes " << s.flat.nodes.size() << " ("
              << s.flat.nodes.size() - s.flat.first_animated << " animated), meshes "
              << s.geometry.meshes.size() << ", vertices "
              << s.geometry.vertex_count + s.geometry.quantized_vertices.size() << ", triangles "
              << (s.geometry.index_count + s.geometry.indices16.size()) / 3 << ", draws "
              << s.commands.draws.size() << ", batches " << s.commands.batches.size()
              << ", materials " << s.materials.size() << ", textures " << s.textures.size()
              << ", lights " << s.lights.size() << "\n";
    size_t texels = 0;
    for (const orrery::CookedTexture& t : s.textures)
        for (const orrery::MipLevel& l : t.levels)
            texels += l.rgba.size();
    if (s.skybox)
        for (const std::vector<orrery::MipLevel>& face : s.skybox->faces)
            for (const orrery::MipLevel& l : face)
                texels += l.rgba.size();
    std::cout << "  sections: vertices " << s.geometry.vertex_count * 32 << " B, indices "
              << s.geometry.index_count * 4 << " B, quantized vertices "
              << s.geometry.quantized_vertices.size() * 16 << " B, 16-bit indices "
              << s.geometry.indices16.size() * 2 << " B, commands "
              << s.commands.commands.size() * 20 << " B, texels " << texels << " B\n";
}

// Prints the compile's diagnostics (warnings as errors with --werror) in file and line order,
// as a compiler lists them: child groups are read after their parent's own elements, so the
// reader's order is not the file's. Files keep the order in which they were first mentioned.
// Returns whether any is an error.
bool print_diagnostics(orrery::Diagnostics& diagnostics, bool werror) {
    if (werror)
        for (orrery::Diagnostic& d : diagnostics.items)
            if (d.severity == orrery::Severity::Warning) d.severity = orrery::Severity::Error;
    std::map<std::string, size_t> file_rank;
    for (const orrery::Diagnostic& d : diagnostics.items)
        file_rank.emplace(d.file, file_rank.size());
    std::stable_sort(diagnostics.items.begin(), diagnostics.items.end(),
                     [&](const orrery::Diagnostic& a, const orrery::Diagnostic& b) {
                         const size_t fa = file_rank[a.file], fb = file_rank[b.file];
                         return fa != fb ? fa < fb : a.line < b.line;
                     });
    for (const orrery::Diagnostic& d : diagnostics.items)
        std::cerr << orrery::format_diagnostic(d) << "\n";
    return diagnostics.has_errors();
}

// Writes `size` bytes to `path` whole or not at all; on failure prints why and returns false.
bool write_output(const std::string& path, const uint8_t* data, size_t size,
                  const orrery::WriteOptions& options) {
    const orrery::Result<void> written = orrery::write_file_atomically(path, data, size, options);
    if (!written) std::cerr << orrery::error_message(path, written.error().what) << "\n";
    return written.ok();
}

// One compile. Returns the exit status and fills `watched` with every file it read or looked
// for.
int compile_once(const Options& o, std::vector<std::string>& watched) {
    orrery::Diagnostics diagnostics;
    orrery::CompileResult result = orrery::compile_scene(o.input, diagnostics, o.compile);
    watched = result.inputs;
    watched.insert(watched.end(), result.missing.begin(), result.missing.end());
    const bool failed = print_diagnostics(diagnostics, o.werror);
    if (failed || !write_output(o.output, result.blob.data(), result.blob.size(), o.write)) {
        // A failed compile leaves no stale blob that a build or a viewer could mistake for
        // this scene's.
        std::remove(o.output.c_str());
        return orrery::kExitBadInput;
    }
    if (!o.deps.empty()) {
        const std::string text = depfile_text(o.output, result.inputs);
        if (!write_output(o.deps, reinterpret_cast<const uint8_t*>(text.data()), text.size(),
                          o.write))
            return orrery::kExitBadInput;
    }
    if (o.verbose) print_report(o, result);
    return orrery::kExitOk;
}

fs::file_time_type modified(const std::string& path) {
    std::error_code ec;
    const fs::file_time_type t = fs::last_write_time(path, ec);
    return ec ? fs::file_time_type::min() : t;
}

// Recompiles whenever the scene or any file it used changes. Polling a handful of files
// every 100 ms is cheap and works on every file system, network mounts included.
[[noreturn]] void watch(const Options& o) {
    std::vector<std::string> inputs;
    std::vector<fs::file_time_type> stamps;
    auto snapshot = [&]() {
        stamps.clear();
        for (const std::string& in : inputs)
            stamps.push_back(modified(in));
    };
    // A file saved while a compile runs may have been read before, during or after the save
    // (an editor's save is a truncate and a write, and may set the time after): compile again
    // while any file the compile read is stamped otherwise than just before it began. Comparing
    // stamps for equality, not against the clock, keeps a file stamped in the future by a
    // skewed clock from looping forever; the rounds are bounded all the same.
    constexpr int kMaxRounds = 8;
    auto compile = [&]() {
        for (int round = 0; round < kMaxRounds; ++round) {
            std::map<std::string, fs::file_time_type> before;
            before[o.input] = modified(o.input);
            for (const std::string& in : inputs)
                before[in] = modified(in);
            const auto start = std::chrono::steady_clock::now();
            const int status = compile_once(o, inputs);
            const double ms =
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                    .count();
            std::cerr << (status == 0 ? "compiled " : "failed ") << o.input << " in "
                      << static_cast<int>(ms) << " ms; watching " << inputs.size() << " files\n";
            snapshot();
            bool changed = false;
            for (size_t i = 0; i < inputs.size(); ++i) {
                const auto seen = before.find(inputs[i]);
                changed = changed || (seen != before.end() && seen->second != stamps[i]);
            }
            if (!changed) return;
        }
    };
    compile();
    for (;;) {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        bool changed = false;
        for (size_t i = 0; i < inputs.size(); ++i)
            changed = changed || modified(inputs[i]) != stamps[i];
        if (changed) compile();
    }
}

// The command line, into `o`; --compress-quality's text into `quality`.
void add_options(CLI::App& app, Options& o, std::string& quality) {
    app.set_version_flag("--version", "orreryc " ORRERY_VERSION);
    app.add_option("scene", o.input, "scene file (.xml)")->required();
    app.add_option("-o,--output", o.output, "blob to write (default: the scene's name with .orb)");
    app.add_flag("-v,--verbose", o.verbose, "print stage timings, counts and section sizes");
    app.add_flag("--werror", o.werror, "treat warnings as errors");
    app.add_flag("--strict", o.compile.strict,
                 "the course statements' rules: what student engines accept and orreryc reads "
                 "with a warning (several transforms of a kind in a group, an all-zero axis, "
                 "...) is an error");
    app.add_flag("--quantize", o.compile.quantize,
                 "store meshes in 16 bytes a vertex and 16-bit indices (positions in 1/65535ths "
                 "of the mesh's bounds, octahedral normals, UVs in 0..1) where the error stays "
                 "below a quarter of a pixel at the scene's camera; the others as floats");
    app.add_option("-I,--include-dir", o.compile.search.include_dirs,
                   "also look for models, textures and included scenes in DIR (repeatable, in "
                   "order; after the scene's folder, before the current directory)")
        ->type_name("DIR")
        ->allow_extra_args(false);
    app.add_flag("--compress", o.compile.compress_textures,
                 "write textures and the skybox as S3TC blocks (BC1 opaque, BC3 with alpha): "
                 "about 1/8 of their bytes, uploaded as they are");
    app.add_option("--compress-quality", quality,
                   "with --compress: range (fast, the default) or cluster (about 30x slower, "
                   "2-3 dB closer)")
        ->check(CLI::IsMember({"range", "cluster"}))
        ->type_name("range|cluster");
    app.add_option("--align", o.align,
                   "how align=\"true\" curves turn the object: time (the frame as a function of "
                   "the time alone, the default) or course (the course's engines' frame, carried "
                   "from frame to frame at 60 Hz from t = 0, baked into the blob)")
        ->check(CLI::IsMember({"time", "course"}))
        ->type_name("time|course");
    app.add_option("--deps", o.deps, "write a Make-style depfile of every input used");
    app.add_flag("--watch", o.watch, "compile again whenever the scene or a file it uses changes");
    app.add_flag("--fsync", o.write.fsync,
                 "wait until the blob and the depfile are on the disk before exiting (fsync), "
                 "so that they survive a power cut; off by default, as in other build tools");
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"orreryc: compiles a scene in the course's XML format into an .orb blob"};
    Options o;
    std::string quality = "range";
    add_options(app, o, quality);
    if (int status = orrery::parse_command_line(app, argc, argv); status >= 0) return status;
    if (quality == "cluster") o.compile.texture_quality = orrery::CompressionQuality::Cluster;
    o.compile.course_align = o.align == "course";

    if (o.output.empty()) o.output = fs::path(o.input).replace_extension(".orb").string();
    if (o.watch) watch(o);
    std::vector<std::string> inputs;
    return compile_once(o, inputs);
}
