// Cooking: the appearance of every model made ready for the GPU. Each distinct image is
// decoded once (PNG through libpng, JPEG through libjpeg-turbo, BMP and TGA through
// stb_image), flipped to GL's bottom-up rows and
// given its full mip chain; each distinct material (colours, shininess, texture, and the unlit
// colour a model or its groups set) becomes one entry of the material table; the skybox
// becomes a cube map of six square faces with their mip chains. Reads image files; knows
// nothing of GL or the blob.
#pragma once

#include "ir/diagnostics.h"
#include "ir/limits.h"
#include "ir/scene.h"
#include "resolve/file_search.h"
#include "result.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace orrery {

struct Material {
    glm::vec4 diffuse{200 / 255.0f, 200 / 255.0f, 200 / 255.0f, 1.0f};
    glm::vec4 ambient{50 / 255.0f, 50 / 255.0f, 50 / 255.0f, 1.0f};
    glm::vec4 specular{0.0f, 0.0f, 0.0f, 1.0f};
    glm::vec4 emissive{0.0f, 0.0f, 0.0f, 1.0f};
    // What glColor would draw: the colour of the Wireframe pipeline's lines. The lit colours
    // above are not clamped; this one is 0..1.
    glm::vec4 color{1.0f, 1.0f, 1.0f, 1.0f};
    float shininess = 0.0f;
    int texture = -1;
    bool operator==(const Material& o) const;
};

struct MipLevel {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<uint8_t> rgba; // rows bottom-up; in the texture's format (RGBA8 unless cooked)
};

// How a cooked texture's levels hold their texels (schema/orrery.fbs TextureFormat): RGBA8 as
// cooked, or S3TC 4×4 blocks in the rows' order once compressed (cook/texture_compression.h).
enum class TextureFormat : uint8_t { RGBA8 = 0, BC1 = 1, BC3 = 2 };

struct CookedTexture {
    std::vector<MipLevel> levels; // full chain, largest first, down to 1×1
    int line = 0;                 // the first <texture> that named it
    TextureFormat format = TextureFormat::RGBA8;
};

enum class SkyboxLayout { Faces, Equirectangular, HorizontalCross, VerticalCross };

// The sky as a cube map: six square faces of one size in GL's order (+X, -X, +Y, -Y, +Z, -Z),
// each a full mip chain. Unlike a texture's, a face's rows run top first: GL's cube map
// convention puts t = 0 at a face's top, and faces made for it (learnopengl.com's) are
// uploaded as their files store them.
struct CookedSkybox {
    std::array<std::vector<MipLevel>, 6> faces;
    SkyboxLayout layout = SkyboxLayout::Faces;
    std::vector<std::string> sources; // the files as written: six faces or one
    int line = 0;
    TextureFormat format = TextureFormat::RGBA8;
    uint32_t face_size() const { return faces[0].empty() ? 0 : faces[0][0].width; }
};

struct CookedAppearance {
    std::vector<Material> materials;
    std::vector<CookedTexture> textures;
    std::vector<std::string> texture_sources; // per texture, the image file as written
    std::vector<int> model_material;          // per Scene::models entry
    std::optional<CookedSkybox> skybox;       // the scene's <skybox>, when it has one
    std::vector<std::string> inputs;          // image files read
    std::vector<std::string> missing;         // image files looked for and not found
};

// Every pixel an image may have (kMaxImageSize a side).
inline constexpr uint64_t kMaxImagePixels = uint64_t(kMaxImageSize) * kMaxImageSize;

// An image file's bytes (PNG, JPEG, BMP or TGA, told apart by their first bytes) decoded to
// RGBA8, rows top first as the file stores them. The size its header states is checked before
// a pixel is allocated: an Error for an image with no pixel, more than kMaxImageSize a side
// (ir/limits.h) or more than `max_pixels` (a bound of the caller's own, such as a fuzzer's).
Result<MipLevel> decode_image(const uint8_t* bytes, size_t size,
                              uint64_t max_pixels = kMaxImagePixels);

// Reads an image file and decodes it as decode_image does; a file larger than
// kMaxImageFileBytes is refused before it is read.
Result<MipLevel> decode_image_file(const std::string& path);

// Reads an image file, bounded as decode_image_file does, and cooks it as
// cook_texture_from_memory does.
Result<CookedTexture> cook_texture(const std::string& path);

// decode_image, the rows turned bottom-up for GL, and the full mip chain.
Result<CookedTexture> cook_texture_from_memory(const uint8_t* bytes, size_t size,
                                               uint64_t max_pixels = kMaxImagePixels);

// Builds the next level down of a mip chain: a 2×2 box filter (odd edges fold into the last
// texel), as glGenerateMipmap would.
MipLevel downsample(const MipLevel& level);

// The colour each group passes down: its own, else its nearest coloured ancestor's (one pass,
// parents first, so deep chains of implicit groups cost no more than flat ones).
std::vector<std::optional<glm::vec3>> group_colors(const Scene& scene);

// The colour a model is drawn in: its own, else its group's from group_colors, else none
// (white).
std::optional<glm::vec3> drawn_color(const Model& model,
                                     const std::vector<std::optional<glm::vec3>>& group_colors);

// Which single-image skybox a width×height image is: an equirectangular panorama (about 2:1),
// a horizontal cross (4:3, faces width/4) or a vertical cross (3:4, faces width/3). False
// when it is none of them.
bool skybox_layout_of(uint32_t width, uint32_t height, SkyboxLayout& layout);

// The unit direction GL's cube map lookup sends to face `face` (0..5, GL's order) at face
// coordinates sc, tc in [-1, 1] (sc along the face's rows, tc down its columns).
glm::vec3 cube_face_direction(int face, float sc, float tc);

// Where direction `d` lands in an equirectangular panorama, in [0, 1]²: u = 0.5 looks along
// -Z, u grows towards +X (to the right of the default camera's view), v = 0 is straight up.
glm::vec2 equirect_coordinates(const glm::vec3& d);

// Six faces of `face_size`² resampled (bilinear, wrapping around) from `image`, whose rows run
// top first; the faces' rows run top first too.
std::array<MipLevel, 6> equirect_to_faces(const MipLevel& image, uint32_t face_size);

// The six faces cut from a cube cross (rows top first) laid out as `layout` (HorizontalCross
// or VerticalCross): +Y above +Z, -Y below it, -X left of it, +X right, and -Z right of +X
// (horizontal) or below -Y turned upside down (vertical).
std::array<MipLevel, 6> cut_cross(const MipLevel& image, SkyboxLayout layout);

// Finds (find_file, relative to the file that wrote the <skybox>), decodes and cooks the
// scene's skybox; adds the files read to `inputs` and those looked for and not found to
// `missing`. Returns nothing, with errors in `diagnostics`, when it cannot.
std::optional<CookedSkybox> cook_skybox(const Scene& scene, const SearchPaths& search,
                                        Diagnostics& diagnostics, std::vector<std::string>& inputs,
                                        std::vector<std::string>& missing);

// Colours resolved (drawn_color), materials deduplicated, textures and the skybox cooked.
CookedAppearance cook_appearance(const Scene& scene, const SearchPaths& search,
                                 Diagnostics& diagnostics);

} // namespace orrery
