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

std::optional<glm::vec3> drawn_color(const Scene& scene, const Model& model) {
    if (model.color) return model.color;
    const int groups = static_cast<int>(scene.groups.size());
    // Parents come before their children, so the walk up always ends.
    for (int g = model.group; g >= 0 && g < groups;) {
        if (scene.groups[g].color) return scene.groups[g].color;
        const int parent = scene.groups[g].parent;
        g = parent < g ? parent : -1;
    }
    return std::nullopt;
}

CookedAppearance cook_appearance(const Scene& scene, const SearchPaths& search,
                                 Diagnostics& diagnostics) {
    CookedAppearance out;
    std::map<std::string, int> texture_by_path;    // canonical path → texture
    std::map<std::string, int> texture_by_content; // file bytes → texture

    std::map<std::string, int> failed; // "file\nname" already reported → -1
    auto texture_for = [&](const Model& model) {
        const std::string& written_in = scene.file_of(model.source_file);
        const std::string request = written_in + "\n" + model.texture;
        if (failed.count(request)) return -1;
        const FoundFile where = find_file(model.texture, written_in, search);
        if (!where.found()) {
            // One error per missing file, not one per model that uses it.
            failed[request] = -1;
            out.missing.insert(out.missing.end(), where.tried.begin(), where.tried.end());
            diagnostics.error(written_in, model.texture_line,
                              "cannot find the texture '" + model.texture + "' (looked for " +
                                  list_tried(where) + ")");
            return -1;
        }
        const fs::path path = where.path;
        std::error_code ec;
        const std::string canonical = fs::weakly_canonical(path, ec).string();
        if (auto found = texture_by_path.find(canonical); found != texture_by_path.end())
            return found->second;
        if (const std::string note = found_elsewhere_note(model.texture, written_in, where);
            !note.empty())
            diagnostics.note(written_in, model.texture_line, "texture " + note);
        std::string bytes;
        if (!read_whole_file(path.string(), bytes)) {
            failed[request] = -1;
            diagnostics.error(written_in, model.texture_line,
                              "cannot read the texture " + path.string());
            return -1;
        }
        out.inputs.push_back(path.string());
        int index = -1;
        if (auto same = texture_by_content.find(bytes); same != texture_by_content.end()) {
            index = same->second;
        } else {
            std::string error;
            CookedTexture texture = cook_texture(path.string(), error);
            if (texture.levels.empty()) {
                failed[request] = -1;
                diagnostics.error(written_in, model.texture_line,
                                  "texture '" + model.texture + "': " + error);
                return -1;
            }
            texture.line = model.texture_line;
            index = static_cast<int>(out.textures.size());
            out.textures.push_back(std::move(texture));
            out.texture_sources.push_back(model.texture);
            texture_by_content[bytes] = index;
        }
        texture_by_path[canonical] = index;
        return index;
    };

    for (const Model& model : scene.models) {
        Material m;
        m.diffuse = glm::vec4(model.material.diffuse, 1.0f);
        m.ambient = glm::vec4(model.material.ambient, 1.0f);
        m.specular = glm::vec4(model.material.specular, 1.0f);
        m.emissive = glm::vec4(model.material.emissive, 1.0f);
        m.shininess = model.material.shininess;
        if (const std::optional<glm::vec3> color = drawn_color(scene, model)) {
            m.color = glm::vec4(*color, 1.0f);
            // Lit, a colour without a material of its own stands for the statement's default
            // material in that colour: diffuse the colour, ambient a quarter of it (200:50).
            if (!model.has_material) {
                m.diffuse = glm::vec4(*color, 1.0f);
                m.ambient = glm::vec4(*color * 0.25f, 1.0f);
            }
        }
        if (!model.texture.empty()) m.texture = texture_for(model);
        // A handful of materials at most in course scenes: a linear search keeps the table in
        // first-use order, which keeps blobs byte-identical across runs.
        auto found = std::find(out.materials.begin(), out.materials.end(), m);
        out.model_material.push_back(static_cast<int>(found - out.materials.begin()));
        if (found == out.materials.end()) out.materials.push_back(m);
    }
    if (scene.skybox) out.skybox = cook_skybox(scene, search, diagnostics, out.inputs, out.missing);
    return out;
}

} // namespace orrery
