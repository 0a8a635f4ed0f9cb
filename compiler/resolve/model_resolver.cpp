#include "resolve/model_resolver.h"

#include "geometry/model_file.h"

#include <algorithm>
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

bool is_patch_primitive(const std::string& name) {
    return name == "patch" || name == "bezier";
}

// The .patch files in `dir`, sorted so that the choice does not depend on the file system.
std::vector<fs::path> patch_files_in(const fs::path& dir) {
    std::vector<fs::path> found;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(dir.empty() ? "." : dir, ec))
        if (entry.is_regular_file(ec) && entry.path().extension() == ".patch")
            found.push_back(entry.path());
    std::sort(found.begin(), found.end());
    return found;
}

// What a model asks for: a primitive name and its parameters as the generator takes them.
struct Request {
    std::string primitive;
    std::vector<std::string> args;
    std::string describe() const {
        std::string out = primitive;
        for (const std::string& a : args)
            out += " " + a;
        return out;
    }
};

} // namespace

bool parse_course_model_name(const std::string& file_name, const std::string& scene_dir,
                             PrimitiveSpec& spec, std::string& error) {
    error.clear();
    const fs::path path(file_name);
    if (path.extension() != ".3d") return false;
    std::vector<std::string> parts = split(path.stem().string(), '_');
    if (parts.size() < 2) return false;
    Request request{parts[0], std::vector<std::string>(parts.begin() + 1, parts.end())};

    const fs::path dir = (fs::path(scene_dir) / path).parent_path();
    if (is_patch_primitive(request.primitive) && request.args.size() == 1) {
        // bezier_10.3d names no patch file: use the one beside the scene, or failing that the
        // one in the folder above (the course keeps teapot.patch above its test folders).
        for (const fs::path& where : {dir, dir.parent_path()}) {
            std::vector<fs::path> patches = patch_files_in(where);
            if (patches.size() > 1) {
                error = "several .patch files are in " + where.string() +
                        "; name one with <model primitive=\"patch\" file=\"...\" "
                        "tessellation=\"N\"/>";
                return false;
            }
            if (patches.size() == 1) {
                request.args.insert(request.args.begin(), patches[0].string());
                break;
            }
        }
        if (request.args.size() == 1) {
            error = "no .patch file is beside the scene for the Bezier model";
            return false;
        }
    } else if (request.args.size() == 1 && primitive_parameters(request.primitive).empty()) {
        // teapot_10.3d: a patch file's name and a tessellation.
        const fs::path patch = dir / (request.primitive + ".patch");
        std::error_code ec;
        if (!fs::is_regular_file(patch, ec)) return false;
        request = {"patch", {patch.string(), request.args[0]}};
    }
    if (primitive_parameters(request.primitive).empty()) return false;
    std::optional<PrimitiveSpec> parsed = parse_primitive(request.primitive, request.args, error);
    if (!parsed) return false;
    spec = std::move(*parsed);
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
    // A spec becomes a mesh once, and only within the size limit.
    auto mesh_for_spec = [&](const Model& model, const PrimitiveSpec& spec) {
        const std::string key = primitive_key(spec);
        if (auto found = by_key.find(key); found != by_key.end()) return found->second;
        const uint64_t triangles = primitive_triangle_count(spec);
        if (triangles > kMaxTrianglesPerMesh) {
            diagnostics.error(scene.path, model.line,
                              "<model> '" + key + "' would have " + std::to_string(triangles) +
                                  " triangles, more than the limit of " +
                                  std::to_string(kMaxTrianglesPerMesh));
            return -1;
        }
        if (spec.kind == PrimitiveKind::Patch) out.inputs.push_back(spec.file);
        return add_mesh(key, tessellate(spec));
    };

    for (const Model& model : scene.models) {
        int mesh = -1;
        std::string error;
        if (!model.primitive.empty()) {
            // The extension: parameters by name, in the generator's order.
            Request request{model.primitive, {}};
            for (const std::string& name : primitive_parameters(model.primitive)) {
                auto it = std::find_if(model.params.begin(), model.params.end(),
                                       [&](const auto& p) { return p.first == name; });
                if (it == model.params.end()) {
                    error = "<model primitive=\"" + model.primitive + "\"> needs '" + name + "'";
                    break;
                }
                request.args.push_back(name == "file" ? (scene_dir / it->second).string()
                                                      : it->second);
            }
            std::optional<PrimitiveSpec> spec;
            if (error.empty()) spec = parse_primitive(request.primitive, request.args, error);
            if (spec) mesh = mesh_for_spec(model, *spec);
            if (!error.empty()) diagnostics.error(scene.path, model.line, error);
            out.model_mesh.push_back(mesh);
            continue;
        }

        const fs::path path = scene_dir / model.file;
        std::error_code ec;
        if (fs::is_regular_file(path, ec)) {
            const std::string key = "file " + fs::weakly_canonical(path, ec).string();
            if (auto found = by_key.find(key); found != by_key.end()) {
                mesh = found->second;
            } else {
                std::string text;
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
            out.model_mesh.push_back(mesh);
            continue;
        }

        // A file of this name, created later, would take the place of the course name.
        out.missing.push_back(path.string());
        PrimitiveSpec spec;
        if (parse_course_model_name(model.file, scene_dir.string(), spec, error))
            mesh = mesh_for_spec(model, spec);
        else if (!error.empty())
            diagnostics.error(scene.path, model.line,
                              "model '" + model.file +
                                  "' is not a file, and as a course name it is wrong: " + error);
        else
            diagnostics.error(scene.path, model.line,
                              "cannot find '" + model.file + "' (looked for " + path.string() +
                                  "; a course name such as sphere_1_10_10.3d or box_2_3.3d is "
                                  "made automatically)");
        out.model_mesh.push_back(mesh);
    }
    return out;
}

} // namespace orrery
