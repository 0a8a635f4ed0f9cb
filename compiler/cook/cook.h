// Cooking: the appearance of every model made ready for the GPU. Each distinct image is
// decoded once (JPEG, PNG, BMP, TGA through stb_image), flipped to GL's bottom-up rows and
// given its full mip chain; each distinct material (colours, shininess, texture) becomes one
// entry of the material table. Reads image files; knows nothing of GL or the blob.
#pragma once

#include "ir/diagnostics.h"
#include "ir/scene.h"

#include <glm/vec4.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace orrery {

struct Material {
    glm::vec4 diffuse{200 / 255.0f, 200 / 255.0f, 200 / 255.0f, 1.0f};
    glm::vec4 ambient{50 / 255.0f, 50 / 255.0f, 50 / 255.0f, 1.0f};
    glm::vec4 specular{0.0f, 0.0f, 0.0f, 1.0f};
    glm::vec4 emissive{0.0f, 0.0f, 0.0f, 1.0f};
    float shininess = 0.0f;
    int texture = -1;
    bool operator==(const Material& o) const;
};

struct MipLevel {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<uint8_t> rgba; // rows bottom-up
};

struct CookedTexture {
    std::vector<MipLevel> levels; // full chain, largest first, down to 1×1
    int line = 0;                 // the first <texture> that named it
};

struct CookedAppearance {
    std::vector<Material> materials;
    std::vector<CookedTexture> textures;
    std::vector<std::string> texture_sources; // per texture, the image file as written
    std::vector<int> model_material;          // per Scene::models entry
    std::vector<std::string> inputs;          // image files read
    std::vector<std::string> missing;         // image files looked for and not found
};

// Decodes an image file and builds its mip chain. On failure returns an empty texture and
// sets `error`.
CookedTexture cook_texture(const std::string& path, std::string& error);

// Builds the next level down of a mip chain: a 2×2 box filter (odd edges fold into the last
// texel), as glGenerateMipmap would.
MipLevel downsample(const MipLevel& level);

CookedAppearance cook_appearance(const Scene& scene, Diagnostics& diagnostics);

} // namespace orrery
