// generator: the course's model tool. `generator sphere 1 10 10 sphere.3d` writes a .3d file.
#include "model_files/model_file.h"
#include "tessellate/primitives.h"

#include "atomic_file.h"
#include "cli.h"

#include <iostream>
#include <optional>
#include <string>
#include <vector>

namespace {

// parse_primitive checks every parameter first and reads a patch's file last, so an error that
// names the file is about its contents (or that it cannot be opened): bad input, not bad usage.
// Returns that error as error_message prints it (about the patch file, with its line), or
// nothing when the command line is at fault.
std::optional<std::string> patch_file_problem(const std::string& primitive,
                                              const std::vector<std::string>& args,
                                              const std::string& error) {
    const std::vector<std::string> names = orrery::primitive_parameters(primitive);
    if (names.empty() || names[0] != "file" || args.size() != names.size()) return std::nullopt;
    const std::string& file = args[0];
    if (error == "cannot open the patch file '" + file + "'")
        return orrery::error_message(file, "cannot open the patch file");
    // "FILE:LINE: what"
    const std::string prefix = file + ":";
    if (error.compare(0, prefix.size(), prefix) != 0) return std::nullopt;
    const size_t colon = error.find(": ", prefix.size());
    if (colon == std::string::npos) return std::nullopt;
    const std::string line = error.substr(prefix.size(), colon - prefix.size());
    if (line.empty() || line.size() > 9 ||
        line.find_first_not_of("0123456789") != std::string::npos)
        return std::nullopt;
    return orrery::error_message(file, std::stoi(line), error.substr(colon + 2));
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"generator: writes a course primitive as a .3d model file\n\nprimitives:\n" +
                 orrery::primitive_usage_all() + "\nexample: generator sphere 1 10 10 sphere.3d"};
    app.set_version_flag("--version", "generator " ORRERY_VERSION);
    std::string primitive;
    std::vector<std::string> rest;
    app.add_option("primitive", primitive, "one of the primitives listed above")->required();
    app.add_option("parameters", rest, "the primitive's parameters, then the output file")
        ->required();
    if (int status = orrery::parse_command_line(app, argc, argv); status >= 0) return status;

    const std::string output = rest.back();
    rest.pop_back();
    const orrery::Result<orrery::PrimitiveSpec> spec = orrery::parse_primitive(primitive, rest);
    if (!spec) {
        const std::string& what = spec.error().what;
        if (std::optional<std::string> message = patch_file_problem(primitive, rest, what)) {
            std::cerr << *message << "\n";
            return orrery::kExitBadInput;
        }
        std::cerr << orrery::error_message("generator", what) << "\n";
        return orrery::kExitBadUsage;
    }
    const orrery::Mesh mesh = orrery::tessellate(*spec);
    const std::string text = orrery::format_3d(mesh, "generator " + orrery::primitive_key(*spec));
    if (orrery::Result<void> written = orrery::write_file_atomically(
            output, reinterpret_cast<const uint8_t*>(text.data()), text.size());
        !written) {
        std::cerr << orrery::error_message(output, written.error().what) << "\n";
        return orrery::kExitBadInput;
    }
    return orrery::kExitOk;
}
