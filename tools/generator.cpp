// generator: the course's model tool. `generator sphere 1 10 10 sphere.3d` writes a .3d file.
#include "geometry/model_file.h"
#include "geometry/primitives.h"
#include "pack/compiled_scene.h"

#include "cli_main.h"

#include <iostream>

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
    std::string error;
    std::optional<orrery::PrimitiveSpec> spec = orrery::parse_primitive(primitive, rest, error);
    if (!spec) {
        std::cerr << "generator: error: " << error << "\n";
        return orrery::kExitBadUsage;
    }
    const orrery::Mesh mesh = orrery::tessellate(*spec);
    const std::string text = orrery::format_3d(mesh, "generator " + orrery::primitive_key(*spec));
    if (!orrery::write_file_atomically(output, std::vector<uint8_t>(text.begin(), text.end()),
                                       error)) {
        std::cerr << output << ": error: " << error << "\n";
        return orrery::kExitBadInput;
    }
    return orrery::kExitOk;
}
