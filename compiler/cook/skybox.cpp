// The skybox cooked into a cube map: six faces found and decoded as they are, or one image
// resampled (an equirectangular panorama) or cut (a cube cross) into six, then a mip chain for
// each face.
#include "cook/cook.h"
#include "resolve/file_search.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace orrery {
namespace {

const char* const kFaceNames[6] = {"right", "left", "top", "bottom", "front", "back"};

std::string size_text(uint32_t width, uint32_t height) {
    return std::to_string(width) + "x" + std::to_string(height);
}

// Bilinear sample at continuous pixel coordinates (texel centres at +0.5), wrapping around
// horizontally (the panorama's left and right edges meet) and clamped vertically (the poles).
glm::vec4 sample_panorama(const MipLevel& image, float x, float y) {
    const float fx = x - 0.5f, fy = y - 0.5f;
    const float x0f = std::floor(fx), y0f = std::floor(fy);
    const float ax = fx - x0f, ay = fy - y0f;
    const int w = static_cast<int>(image.width), h = static_cast<int>(image.height);
    auto wrap = [w](int v) { return ((v % w) + w) % w; };
    const int x0 = wrap(static_cast<int>(x0f)), x1 = wrap(static_cast<int>(x0f) + 1);
    const int y0 = std::clamp(static_cast<int>(y0f), 0, h - 1);
    const int y1 = std::clamp(static_cast<int>(y0f) + 1, 0, h - 1);
    auto at = [&](int px, int py) {
        const uint8_t* p = &image.rgba[(size_t(py) * image.width + px) * 4];
        return glm::vec4(p[0], p[1], p[2], p[3]);
    };
    return glm::mix(glm::mix(at(x0, y0), at(x1, y0), ax), glm::mix(at(x0, y1), at(x1, y1), ax), ay);
}

// The size×size square whose top-left corner is tile (column, row) of `image`, turned half
// way round when `half_turn`.
MipLevel tile(const MipLevel& image, uint32_t column, uint32_t row, uint32_t size, bool half_turn) {
    MipLevel out;
    out.width = out.height = size;
    out.rgba.resize(size_t(size) * size * 4);
    for (uint32_t y = 0; y < size; ++y) {
        for (uint32_t x = 0; x < size; ++x) {
            const uint32_t sx = half_turn ? size - 1 - x : x, sy = half_turn ? size - 1 - y : y;
            const uint8_t* from =
                &image.rgba[(size_t(row * size + sy) * image.width + column * size + sx) * 4];
            std::copy(from, from + 4, &out.rgba[(size_t(y) * size + x) * 4]);
        }
    }
    return out;
}

std::vector<MipLevel> mip_chain(MipLevel base) {
    std::vector<MipLevel> levels;
    levels.push_back(std::move(base));
    while (levels.back().width > 1)
        levels.push_back(downsample(levels.back()));
    return levels;
}

} // namespace

bool skybox_layout_of(uint32_t width, uint32_t height, SkyboxLayout& layout) {
    if (width == 0 || height == 0) return false;
    if (uint64_t(width) * 3 == uint64_t(height) * 4 && width % 4 == 0) {
        layout = SkyboxLayout::HorizontalCross;
        return true;
    }
    if (uint64_t(width) * 4 == uint64_t(height) * 3 && width % 3 == 0) {
        layout = SkyboxLayout::VerticalCross;
        return true;
    }
    // Panoramas are 2:1 give or take a few pixels of rounding by whatever made them.
    const double ratio = double(width) / double(height);
    if (width >= 4 && ratio >= 1.9 && ratio <= 2.1) {
        layout = SkyboxLayout::Equirectangular;
        return true;
    }
    return false;
}

// The inverse of GL's cube map face selection (OpenGL 4.5, table 8.19): which direction has
// major axis `face` and lands at sc, tc.
glm::vec3 cube_face_direction(int face, float sc, float tc) {
    switch (face) {
    case 0: // +X: sc = -rz, tc = -ry
        return glm::normalize(glm::vec3(1.0f, -tc, -sc));
    case 1: // -X: sc = +rz, tc = -ry
        return glm::normalize(glm::vec3(-1.0f, -tc, sc));
    case 2: // +Y: sc = +rx, tc = +rz
        return glm::normalize(glm::vec3(sc, 1.0f, tc));
    case 3: // -Y: sc = +rx, tc = -rz
        return glm::normalize(glm::vec3(sc, -1.0f, -tc));
    case 4: // +Z: sc = +rx, tc = -ry
        return glm::normalize(glm::vec3(sc, -tc, 1.0f));
    default: // -Z: sc = -rx, tc = -ry
        return glm::normalize(glm::vec3(-sc, -tc, -1.0f));
    }
}

glm::vec2 equirect_coordinates(const glm::vec3& d) {
    const float longitude = std::atan2(d.x, -d.z);                // 0 along -Z, +π/2 at +X
    const float latitude = std::atan2(d.y, std::hypot(d.x, d.z)); // +π/2 straight up
    return {0.5f + longitude / (2.0f * float(M_PI)), 0.5f - latitude / float(M_PI)};
}

std::array<MipLevel, 6> equirect_to_faces(const MipLevel& image, uint32_t face_size) {
    std::array<MipLevel, 6> faces;
    for (int f = 0; f < 6; ++f) {
        MipLevel& face = faces[f];
        face.width = face.height = face_size;
        face.rgba.resize(size_t(face_size) * face_size * 4);
        for (uint32_t y = 0; y < face_size; ++y) {
            const float tc = 2.0f * (y + 0.5f) / face_size - 1.0f;
            for (uint32_t x = 0; x < face_size; ++x) {
                const float sc = 2.0f * (x + 0.5f) / face_size - 1.0f;
                const glm::vec2 uv = equirect_coordinates(cube_face_direction(f, sc, tc));
                const glm::vec4 c =
                    sample_panorama(image, uv.x * float(image.width), uv.y * float(image.height));
                uint8_t* out = &face.rgba[(size_t(y) * face_size + x) * 4];
                for (int k = 0; k < 4; ++k)
                    out[k] = static_cast<uint8_t>(std::clamp(c[k] + 0.5f, 0.0f, 255.0f));
            }
        }
    }
    return faces;
}

std::array<MipLevel, 6> cut_cross(const MipLevel& image, SkyboxLayout layout) {
    const bool vertical = layout == SkyboxLayout::VerticalCross;
    const uint32_t size = image.width / (vertical ? 3 : 4);
    // (column, row) of each face in GL's order. The net folds into the cube seen from inside:
    // +Z in the middle, its right edge against +X's left edge, and so on round the cube.
    struct Place {
        uint32_t column, row;
    };
    const Place horizontal[6] = {{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {3, 1}};
    const Place upright[6] = {{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {1, 3}};
    std::array<MipLevel, 6> faces;
    for (int f = 0; f < 6; ++f) {
        const Place p = vertical ? upright[f] : horizontal[f];
        // Below -Y, -Z's top edge must meet -Y's far edge: it lies upside down in the net.
        faces[f] = tile(image, p.column, p.row, size, vertical && f == 5);
    }
    return faces;
}

namespace {

// Finds and decodes the skybox's images, each name once: one error for a missing file, however
// many faces name it. Errors go to `diagnostics` at the <skybox>'s line.
struct SkyImages {
    const Skybox& sky;
    const std::string& written_in;
    const SearchPaths& search;
    Diagnostics& diagnostics;
    std::vector<std::string>& inputs;
    std::vector<std::string>& missing;
    std::map<std::string, std::optional<MipLevel>> images;

    // The decoded image, or null after reporting why not.
    const MipLevel* load(const std::string& name) {
        auto [entry, fresh] = images.try_emplace(name);
        if (!fresh) return entry->second ? &*entry->second : nullptr;
        const FoundFile where = find_file(name, written_in, search);
        if (!where.found()) {
            missing.insert(missing.end(), where.tried.begin(), where.tried.end());
            error("cannot find the skybox image '" + name + "' (looked for " + list_tried(where) +
                  ")");
            return nullptr;
        }
        report_found(diagnostics, written_in, sky.line, "skybox image", name, where);
        inputs.push_back(where.path);
        // Rows top first, as the file stores them: a cube face's t = 0 row is its top, so
        // faces are not flipped the way textures are.
        Result<MipLevel> image = decode_image_file(where.path);
        if (!image) {
            error("skybox image '" + name + "': " + image.error().what);
            return nullptr;
        }
        entry->second = std::move(*image);
        return &*entry->second;
    }
    void error(const std::string& message) { diagnostics.error(written_in, sky.line, message); }
};

// The six faces of a one-image skybox (a panorama or a cube cross); sets out.layout.
std::optional<std::array<MipLevel, 6>> faces_of_one_image(SkyImages& images, CookedSkybox& out) {
    const std::string& file = images.sky.file;
    out.sources = {file};
    const MipLevel* image = images.load(file);
    if (!image) return std::nullopt;
    if (!skybox_layout_of(image->width, image->height, out.layout)) {
        images.error("the skybox image '" + file + "' is " +
                     size_text(image->width, image->height) +
                     ": one image must be an equirectangular panorama of about 2:1 (such as "
                     "2048x1024), a horizontal cube cross of 4:3 (such as 2048x1536) or a "
                     "vertical cube cross of 3:4 (such as 1536x2048)");
        return std::nullopt;
    }
    return out.layout == SkyboxLayout::Equirectangular
               ? equirect_to_faces(*image, std::max(1u, image->width / 4))
               : cut_cross(*image, out.layout);
}

// The six faces named one by one, each decoded as it is: all present, square and of one size.
std::optional<std::array<MipLevel, 6>> six_faces(SkyImages& images, CookedSkybox& out) {
    const Skybox& sky = images.sky;
    out.layout = SkyboxLayout::Faces;
    std::array<MipLevel, 6> faces;
    bool complete = true;
    for (int f = 0; f < 6; ++f) {
        out.sources.push_back(sky.faces[f]);
        if (sky.faces[f].empty()) {
            images.error(std::string("the skybox names no image for its ") + kFaceNames[f] +
                         " face (it needs all six, or one file=\"...\")");
            complete = false;
            continue;
        }
        const MipLevel* image = images.load(sky.faces[f]);
        if (image) faces[f] = *image;
        complete = complete && image;
    }
    if (!complete) return std::nullopt;
    bool same = true;
    for (const MipLevel& face : faces)
        same = same && face.width == face.height && face.width == faces[0].width;
    if (same) return faces;
    std::string sizes;
    for (int f = 0; f < 6; ++f)
        sizes += std::string(f ? ", " : "") + kFaceNames[f] + " " + sky.faces[f] + " " +
                 size_text(faces[f].width, faces[f].height);
    images.error("the six skybox faces must be squares of one size, but they are " + sizes);
    return std::nullopt;
}

} // namespace

std::optional<CookedSkybox> cook_skybox(const Scene& scene, const SearchPaths& search,
                                        Diagnostics& diagnostics, std::vector<std::string>& inputs,
                                        std::vector<std::string>& missing) {
    const Skybox& sky = *scene.skybox;
    SkyImages images{sky, scene.file_of(sky.source_file), search, diagnostics, inputs, missing, {}};
    CookedSkybox out;
    out.line = sky.line;
    std::optional<std::array<MipLevel, 6>> faces =
        sky.file.empty() ? six_faces(images, out) : faces_of_one_image(images, out);
    if (!faces) return std::nullopt;
    for (int f = 0; f < 6; ++f)
        out.faces[f] = mip_chain(std::move((*faces)[f]));
    return out;
}

} // namespace orrery
