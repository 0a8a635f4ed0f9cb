#include "cook/cook.h"
#include "cook/stb_image_guard.h"
#include "resolve/file_search.h"

#include <stb_image.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <limits>

namespace orrery {

bool check_image_bounds(const std::string& path, std::string& error) {
    std::error_code ec;
    const uint64_t bytes = std::filesystem::file_size(path, ec);
    if (!ec && bytes > kMaxImageFileBytes) {
        error = "the image file is " + std::to_string(bytes) + " bytes, more than the " +
                byte_size_text(kMaxImageFileBytes) + " orreryc allows";
        return false;
    }
    // From the header alone, before a pixel is decoded or allocated.
    int width = 0, height = 0, channels = 0;
    if (stbi_info(path.c_str(), &width, &height, &channels) &&
        (width > kMaxImageSize || height > kMaxImageSize)) {
        error = "the image is " + std::to_string(width) + "x" + std::to_string(height) +
                ", more than the " + std::to_string(kMaxImageSize) +
                " pixels a side orreryc allows";
        return false;
    }
    return true;
}

MipLevel downsample(const MipLevel& level) {
    MipLevel out;
    out.width = std::max(1u, level.width / 2);
    out.height = std::max(1u, level.height / 2);
    out.rgba.resize(size_t(out.width) * out.height * 4);
    for (uint32_t y = 0; y < out.height; ++y) {
        for (uint32_t x = 0; x < out.width; ++x) {
            const uint32_t x0 = std::min(2 * x, level.width - 1),
                           x1 = std::min(2 * x + 1, level.width - 1);
            const uint32_t y0 = std::min(2 * y, level.height - 1),
                           y1 = std::min(2 * y + 1, level.height - 1);
            for (int c = 0; c < 4; ++c) {
                auto at = [&](uint32_t px, uint32_t py) {
                    return uint32_t(level.rgba[(size_t(py) * level.width + px) * 4 + c]);
                };
                out.rgba[(size_t(y) * out.width + x) * 4 + c] = static_cast<uint8_t>(
                    (at(x0, y0) + at(x1, y0) + at(x0, y1) + at(x1, y1) + 2) / 4);
            }
        }
    }
    return out;
}

namespace {

// What cook_texture and cook_texture_from_memory share once stb_image has decoded (or failed
// to decode) an image: the size check and the mip chain. Frees `pixels`.
CookedTexture cook_decoded(stbi_uc* pixels, int width, int height, std::string& error) {
    CookedTexture texture;
    if (!pixels) {
        error = std::string("cannot decode the image: ") + stbi_failure_reason();
        return texture;
    }
    // stb_image returns pixels for a BMP that says it is 0 pixels wide (image_fuzzer:
    // the mip chain then read texels of an empty level); such an image has no texel.
    if (width < 1 || height < 1) {
        stbi_image_free(pixels);
        error = "the image is " + std::to_string(width) + "x" + std::to_string(height) +
                ": it has no pixels";
        return texture;
    }
    if (width > kMaxImageSize || height > kMaxImageSize) { // a header stbi_info could not read
        stbi_image_free(pixels);
        error = "the image is " + std::to_string(width) + "x" + std::to_string(height) +
                ", more than the " + std::to_string(kMaxImageSize) +
                " pixels a side orreryc allows";
        return texture;
    }
    MipLevel base;
    base.width = static_cast<uint32_t>(width);
    base.height = static_cast<uint32_t>(height);
    base.rgba.assign(pixels, pixels + size_t(width) * height * 4);
    stbi_image_free(pixels);
    texture.levels.push_back(std::move(base));
    while (texture.levels.back().width > 1 || texture.levels.back().height > 1)
        texture.levels.push_back(downsample(texture.levels.back()));
    return texture;
}

} // namespace

CookedTexture cook_texture(const std::string& path, std::string& error) {
    if (!check_image_bounds(path, error)) return {};
    // Read whole, so that the bytes can be checked (stb_image_guard.h) before stb_image sees
    // them.
    std::string bytes;
    if (!read_whole_file(path, bytes)) {
        error = "cannot decode the image: can't fopen"; // what stbi_load said
        return {};
    }
    return cook_texture_from_memory(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(),
                                    error);
}

CookedTexture cook_texture_from_memory(const uint8_t* bytes, size_t size, std::string& error) {
    if (size > size_t(std::numeric_limits<int>::max())) {
        error = "cannot decode the image: larger than 2 GiB";
        return {};
    }
    const char* reason = nullptr;
    if (!stb_image_can_read(bytes, size, reason)) {
        error = std::string("cannot decode the image: ") + reason;
        return {};
    }
    int width = 0, height = 0, channels = 0;
    // From the header alone, before a pixel is decoded or allocated (check_image_bounds for
    // bytes that came from no file).
    if (stbi_info_from_memory(bytes, static_cast<int>(size), &width, &height, &channels) &&
        (width > kMaxImageSize || height > kMaxImageSize)) {
        error = "the image is " + std::to_string(width) + "x" + std::to_string(height) +
                ", more than the " + std::to_string(kMaxImageSize) +
                " pixels a side orreryc allows";
        return {};
    }
    // GL puts row 0 at the bottom: decode flipped so that v = 0 is the image's bottom edge.
    stbi_set_flip_vertically_on_load_thread(1);
    stbi_uc* pixels =
        stbi_load_from_memory(bytes, static_cast<int>(size), &width, &height, &channels, 4);
    return cook_decoded(pixels, width, height, error);
}

} // namespace orrery
