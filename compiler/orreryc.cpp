// orreryc: compiles a scene XML into an .orb blob.
#include "compile.h"

#include "cli_main.h"

#include <cstdio>
#include <filesystem>
#include <iostream>

namespace {

void print_diagnostics(const orrery::Diagnostics& diagnostics) {
    for (const orrery::Diagnostic& d : diagnostics.items)
        std::cerr << orrery::format_diagnostic(d) << "\n";
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"orreryc: compiles a scene in the course's XML format into an .orb blob"};
    app.set_version_flag("--version", "orreryc " ORRERY_VERSION);
    std::string input, output;
    bool verbose = false, werror = false;
    app.add_option("scene", input, "scene file (.xml)")->required();
    app.add_option("-o,--output", output, "blob to write (default: the scene's name with .orb)");
    app.add_flag("-v,--verbose", verbose, "print what went into the blob");
    app.add_flag("--werror", werror, "treat warnings as errors");
    if (int status = orrery::parse_command_line(app, argc, argv); status >= 0) return status;

    if (output.empty()) output = std::filesystem::path(input).replace_extension(".orb").string();

    orrery::Diagnostics diagnostics;
    orrery::CompileResult result = orrery::compile_scene(input, diagnostics);
    if (werror)
        for (orrery::Diagnostic& d : diagnostics.items)
            d.severity = orrery::Severity::Error;
    print_diagnostics(diagnostics);

    std::string error;
    if (diagnostics.has_errors() || !orrery::write_file_atomically(output, result.blob, error)) {
        if (!error.empty()) std::cerr << output << ": error: " << error << "\n";
        // A failed compile leaves no stale blob that a build or a viewer could mistake for
        // this scene's.
        std::remove(output.c_str());
        return orrery::kExitBadInput;
    }
    if (verbose) {
        const orrery::CompiledScene& s = result.scene;
        std::cout << output << ": " << result.blob.size() << " bytes, " << s.flat.nodes.size()
                  << " nodes, " << s.geometry.meshes.size() << " meshes, "
                  << s.geometry.vertices.size() << " vertices, " << s.geometry.indices.size() / 3
                  << " triangles, " << s.commands.draws.size() << " draws in "
                  << s.commands.batches.size() << " batches\n";
    }
    return orrery::kExitOk;
}
