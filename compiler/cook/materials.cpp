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
           emissive == o.emissive && shininess == o.shininess && texture == o.texture;
}

CookedAppearance cook_appearance(const Scene& scene, Diagnostics& diagnostics) {
    CookedAppearance out;
    const fs::path scene_dir = fs::path(scene.path).parent_path();
    std::map<std::string, int> texture_by_path;    // canonical path → texture
    std::map<std::string, int> texture_by_content; // file bytes → texture

    auto texture_for = [&](const Model& model) {
        const fs::path path = scene_dir / model.texture;
        std::error_code ec;
        const std::string canonical = fs::weakly_canonical(path, ec).string();
        if (auto found = texture_by_path.find(canonical); found != texture_by_path.end())
            return found->second;
        std::ifstream in(path, std::ios::binary);
        if (!in || !fs::is_regular_file(path, ec)) {
            out.missing.push_back(path.string());
            diagnostics.error(scene.path, model.texture_line,
                              "cannot find the texture '" + model.texture + "' (looked for " +
                                  path.string() + ")");
            return -1;
        }
        std::ostringstream bytes;
        bytes << in.rdbuf();
        out.inputs.push_back(path.string());
        int index = -1;
        if (auto same = texture_by_content.find(bytes.str()); same != texture_by_content.end()) {
            index = same->second;
        } else {
            std::string error;
            CookedTexture texture = cook_texture(path.string(), error);
            if (texture.levels.empty()) {
                diagnostics.error(scene.path, model.texture_line,
                                  "texture '" + model.texture + "': " + error);
                return -1;
            }
            texture.line = model.texture_line;
            index = static_cast<int>(out.textures.size());
            out.textures.push_back(std::move(texture));
            out.texture_sources.push_back(model.texture);
            texture_by_content[bytes.str()] = index;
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
        if (!model.texture.empty()) m.texture = texture_for(model);
        // A handful of materials at most in course scenes: a linear search keeps the table in
        // first-use order, which keeps blobs byte-identical across runs.
        auto found = std::find(out.materials.begin(), out.materials.end(), m);
        out.model_material.push_back(static_cast<int>(found - out.materials.begin()));
        if (found == out.materials.end()) out.materials.push_back(m);
    }
    return out;
}

} // namespace orrery
