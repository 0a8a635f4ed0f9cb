#include "cook/cook.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace orrery {
namespace fs = std::filesystem;

bool Material::operator==(const Material& o) const {
    return diffuse == o.diffuse && ambient == o.ambient && specular == o.specular &&
           emissive == o.emissive && color == o.color && shininess == o.shininess &&
           texture == o.texture;
}

std::vector<std::optional<glm::vec3>> group_colors(const Scene& scene) {
    std::vector<std::optional<glm::vec3>> out(scene.groups.size());
    for (size_t g = 0; g < scene.groups.size(); ++g) {
        const int parent = scene.groups[g].parent;
        out[g] = scene.groups[g].color;
        // Parents come before their children: the parent's entry is already final.
        if (!out[g] && parent >= 0 && size_t(parent) < g) out[g] = out[parent];
    }
    return out;
}

std::optional<glm::vec3> drawn_color(const Model& model,
                                     const std::vector<std::optional<glm::vec3>>& group_colors) {
    if (model.color) return model.color;
    if (model.group >= 0 && size_t(model.group) < group_colors.size())
        return group_colors[model.group];
    return std::nullopt;
}

namespace {

// A material's bytes: equal materials have equal keys (the colours are compared bit for bit,
// as operator== compares them for all but -0 and NaN, which no reader produces).
std::string material_key(const Material& m) {
    std::string key;
    auto add = [&](const void* data, size_t size) {
        key.append(static_cast<const char*>(data), size);
    };
    add(&m.diffuse, sizeof m.diffuse);
    add(&m.ambient, sizeof m.ambient);
    add(&m.specular, sizeof m.specular);
    add(&m.emissive, sizeof m.emissive);
    add(&m.color, sizeof m.color);
    add(&m.shininess, sizeof m.shininess);
    add(&m.texture, sizeof m.texture);
    return key;
}

// A model's material, its texture aside.
Material model_material(const Model& model,
                        const std::vector<std::optional<glm::vec3>>& group_colors) {
    Material m;
    m.diffuse = glm::vec4(model.material.diffuse, 1.0f);
    m.ambient = glm::vec4(model.material.ambient, 1.0f);
    m.specular = glm::vec4(model.material.specular, 1.0f);
    m.emissive = glm::vec4(model.material.emissive, 1.0f);
    m.shininess = model.material.shininess;
    if (const std::optional<glm::vec3> color = drawn_color(model, group_colors)) {
        m.color = glm::vec4(*color, 1.0f);
        // Lit, a colour without a material of its own stands for the statement's default
        // material in that colour: diffuse the colour, ambient a quarter of it (200:50).
        if (!model.has_material) {
            m.diffuse = glm::vec4(*color, 1.0f);
            m.ambient = glm::vec4(*color * 0.25f, 1.0f);
        }
    }
    return m;
}

} // namespace

CookedAppearance cook_appearance(const Scene& scene, const SearchPaths& search,
                                 Diagnostics& diagnostics) {
    CookedAppearance out;
    std::map<std::string, int> texture_by_path;    // canonical path → texture
    std::map<std::string, int> texture_by_content; // file bytes → texture

    // A texture named in `written_in`, found, read and decoded; -1 after reporting why not.
    auto find_texture = [&](const Model& model, const std::string& written_in) {
        const FoundFile where = find_file(model.texture, written_in, search);
        if (!where.found()) {
            out.missing.insert(out.missing.end(), where.tried.begin(), where.tried.end());
            diagnostics.error(written_in, model.texture_line,
                              "cannot find the texture '" + model.texture + "' (looked for " +
                                  list_tried(where) + ")");
            return -1;
        }
        std::error_code ec;
        const std::string canonical = fs::weakly_canonical(where.path, ec).string();
        if (auto found = texture_by_path.find(canonical); found != texture_by_path.end())
            return found->second;
        report_found(diagnostics, written_in, model.texture_line, "texture", model.texture, where);
        std::string bytes;
        uint64_t size = 0;
        const FileRead read = read_file_within(where.path, kMaxImageFileBytes, bytes, size);
        if (read != FileRead::Ok) {
            diagnostics.error(written_in, model.texture_line,
                              read == FileRead::TooLarge
                                  ? "texture '" + model.texture + "': " +
                                        too_large_text("the image file", size, kMaxImageFileBytes)
                                  : "cannot read the texture " + where.path);
            return -1;
        }
        out.inputs.push_back(where.path);
        int index = -1;
        if (auto same = texture_by_content.find(bytes); same != texture_by_content.end()) {
            index = same->second;
        } else {
            Result<CookedTexture> cooked = cook_texture_from_memory(
                reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
            if (!cooked) {
                diagnostics.error(written_in, model.texture_line,
                                  "texture '" + model.texture + "': " + cooked.error().what);
                return -1;
            }
            CookedTexture& texture = *cooked;
            texture.line = model.texture_line;
            index = static_cast<int>(out.textures.size());
            out.textures.push_back(std::move(texture));
            out.texture_sources.push_back(model.texture);
            texture_by_content[bytes] = index;
        }
        texture_by_path[canonical] = index;
        return index;
    };
    // Each name is looked up once per file that writes it: one error for a missing file,
    // however many models use it, and no search for the models that follow.
    std::map<std::string, int> by_request; // "file\nname" → texture, or -1
    auto texture_for = [&](const Model& model) {
        const std::string& written_in = scene.file_of(model.source_file);
        const std::string request = written_in + "\n" + model.texture;
        if (auto known = by_request.find(request); known != by_request.end()) return known->second;
        const int index = find_texture(model, written_in);
        by_request[request] = index;
        return index;
    };

    const std::vector<std::optional<glm::vec3>> colors = group_colors(scene);
    std::map<std::string, int> material_index; // material_key → index into out.materials
    for (const Model& model : scene.models) {
        Material m = model_material(model, colors);
        if (!model.texture.empty() && !model.force_material) m.texture = texture_for(model);
        // The table stays in first-use order, which keeps blobs byte-identical across runs.
        const auto [entry, fresh] =
            material_index.try_emplace(material_key(m), static_cast<int>(out.materials.size()));
        if (fresh) out.materials.push_back(m);
        out.model_material.push_back(entry->second);
    }
    if (scene.skybox) out.skybox = cook_skybox(scene, search, diagnostics, out.inputs, out.missing);
    return out;
}

} // namespace orrery
