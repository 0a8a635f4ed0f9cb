#include "cook/cook.h"

#include <stb_image.h>

#include <algorithm>
#include <filesystem>
#include <cstring>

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

CookedTexture cook_texture(const std::string& path, std::string& error) {
    CookedTexture texture;
    int width = 0, height = 0, channels = 0;
    // GL puts row 0 at the bottom: decode flipped so that v = 0 is the image's bottom edge.
    if (!check_image_bounds(path, error)) return texture;
    stbi_set_flip_vertically_on_load_thread(1);
    stbi_uc* pixels = stbi_load(path.c_str(), &width, &height, &channels, 4);
    if (!pixels) {
        error = std::string("cannot decode the image: ") + stbi_failure_reason();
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

} // namespace orrery
