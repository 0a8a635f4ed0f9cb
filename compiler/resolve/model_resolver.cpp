#include "resolve/model_resolver.h"

#include "geometry/model_file.h"
#include "geometry/primitives.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace orrery {
namespace fs = std::filesystem;
namespace {

// Meshes past this many triangles are refused: the blob format and a sane memory budget end
// well before, and a typo in a course name (sphere_1_100000_100000) must not exhaust memory.
constexpr uint64_t kMaxTrianglesPerMesh = 50'000'000;

std::vector<std::string> split(const std::string& text, char separator) {
    std::vector<std::string> parts;
    std::string part;
    std::istringstream in(text);
    while (std::getline(in, part, separator))
        parts.push_back(part);
    return parts;
}

bool read_text_file(const fs::path& path, std::string& text) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    std::ostringstream buffer;
    buffer << in.rdbuf();
    text = buffer.str();
    return true;
}

} // namespace

bool parse_course_model_name(const std::string& file_name, PrimitiveSpec& spec,
                             std::string& error) {
    error.clear();
    fs::path path(file_name);
    if (path.extension() != ".3d") return false;
    std::vector<std::string> parts = split(path.stem().string(), '_');
    if (parts.size() < 2) return false;
    std::vector<std::string> args(parts.begin() + 1, parts.end());
    std::string parse_error;
    std::optional<PrimitiveSpec> parsed = parse_primitive(parts[0], args, parse_error);
    if (!parsed) {
        // Only a known primitive name makes this a course name with bad parameters.
        if (parse_error.rfind("unknown primitive", 0) != 0) error = parse_error;
        return false;
    }
    spec = *parsed;
    return true;
}

ResolvedModels resolve_models(const Scene& scene, Diagnostics& diagnostics) {
    ResolvedModels out;
    std::map<std::string, int> by_key;
    const fs::path scene_dir = fs::path(scene.path).parent_path();

    auto add_mesh = [&](const std::string& key, Mesh mesh) {
        int index = static_cast<int>(out.meshes.size());
        out.meshes.push_back(std::move(mesh));
        out.keys.push_back(key);
        by_key[key] = index;
        return index;
    };

    for (const Model& model : scene.models) {
        const fs::path path = scene_dir / model.file;
        std::error_code ec;
        int mesh = -1;
        if (fs::is_regular_file(path, ec)) {
            const std::string key = "file " + fs::weakly_canonical(path, ec).string();
            auto found = by_key.find(key);
            if (found != by_key.end()) {
                mesh = found->second;
            } else {
                std::string text, error;
                int error_line = 0;
                std::optional<Mesh> parsed;
                if (!read_text_file(path, text))
                    error = "cannot read the file";
                else
                    parsed = parse_3d(text, error_line, error);
                out.inputs.push_back(path.string());
                if (parsed) {
                    mesh = add_mesh(key, std::move(*parsed));
                } else {
                    diagnostics.error(path.string(), error_line, error);
                    diagnostics.error(scene.path, model.line,
                                      "model '" + model.file + "' could not be read");
                }
            }
        } else {
            PrimitiveSpec spec;
            std::string error;
            if (parse_course_model_name(model.file, spec, error)) {
                const std::string key = primitive_key(spec);
                auto found = by_key.find(key);
                if (found != by_key.end())
                    mesh = found->second;
                else if (primitive_triangle_count(spec) > kMaxTrianglesPerMesh)
                    diagnostics.error(scene.path, model.line,
                                      "model '" + model.file + "' would have " +
                                          std::to_string(primitive_triangle_count(spec)) +
                                          " triangles, more than the limit of " +
                                          std::to_string(kMaxTrianglesPerMesh));
                else
                    mesh = add_mesh(key, tessellate(spec));
            } else if (!error.empty()) {
                diagnostics.error(scene.path, model.line,
                                  "model '" + model.file +
                                      "' is not a file, and as a course "
                                      "name it is wrong: " +
                                      error);
            } else {
                diagnostics.error(scene.path, model.line,
                                  "cannot find '" + model.file + "' (looked for " + path.string() +
                                      "; a course name such as "
                                      "sphere_1_10_10.3d or box_2_3.3d is made automatically)");
            }
        }
        out.model_mesh.push_back(mesh);
    }
    return out;
}

} // namespace orrery
