#include "cook/cook.h"
#include "cook/image_decoders.h"
#include "resolve/file_search.h"

#include <algorithm>
#include <cstring>

namespace orrery {

Result<void> check_image_size(uint64_t width, uint64_t height, uint64_t max_pixels) {
    const std::string size = std::to_string(width) + "x" + std::to_string(height);
    if (width < 1 || height < 1) return Error{"the image is " + size + ": it has no pixels"};
    if (width > uint64_t(kMaxImageSize) || height > uint64_t(kMaxImageSize))
        return Error{"the image is " + size + ", more than the " + std::to_string(kMaxImageSize) +
                     " pixels a side orreryc allows"};
    if (width * height > max_pixels)
        return Error{"the image is " + size + ", more than the " + std::to_string(max_pixels) +
                     " pixels asked for"};
    return {};
}

Error decode_error(const std::string& reason) {
    return Error{"cannot decode the image: " + reason};
}

Result<MipLevel> decode_image(const uint8_t* bytes, size_t size, uint64_t max_pixels) {
    static const uint8_t kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    if (size >= 8 && std::memcmp(bytes, kPng, 8) == 0) return decode_png(bytes, size, max_pixels);
    // Every JPEG starts with the SOI marker, FF D8; anything else beginning with FF goes to
    // libjpeg too, whose refusal says what it starts with.
    if (size >= 2 && bytes[0] == 0xFF) return decode_jpeg(bytes, size, max_pixels);
    return decode_bmp_tga(bytes, size, max_pixels); // BMP's "BM", or TGA, which has no signature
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

// The bytes of an image file, refused before they are read when there are too many.
Result<std::string> read_image_file(const std::string& path) {
    std::string bytes;
    uint64_t size = 0;
    const FileRead read = read_file_within(path, kMaxImageFileBytes, bytes, size);
    if (read == FileRead::TooLarge)
        return Error{too_large_text("the image file", size, kMaxImageFileBytes)};
    if (read != FileRead::Ok) return Error{"cannot read the image file"};
    return bytes;
}

} // namespace

Result<MipLevel> decode_image_file(const std::string& path) {
    const Result<std::string> bytes = read_image_file(path);
    if (!bytes) return bytes.error();
    return decode_image(reinterpret_cast<const uint8_t*>(bytes->data()), bytes->size());
}

Result<CookedTexture> cook_texture(const std::string& path) {
    const Result<std::string> bytes = read_image_file(path);
    if (!bytes) return bytes.error();
    return cook_texture_from_memory(reinterpret_cast<const uint8_t*>(bytes->data()), bytes->size());
}

Result<CookedTexture> cook_texture_from_memory(const uint8_t* bytes, size_t size,
                                               uint64_t max_pixels) {
    Result<MipLevel> decoded = decode_image(bytes, size, max_pixels);
    if (!decoded) return decoded.error();
    MipLevel& base = *decoded;
    // GL puts row 0 at the bottom: the rows are turned over so that v = 0 is the image's
    // bottom edge.
    const size_t row = size_t(base.width) * 4;
    for (size_t top = 0, bottom = base.height - 1; top < bottom; ++top, --bottom)
        std::swap_ranges(base.rgba.begin() + top * row, base.rgba.begin() + (top + 1) * row,
                         base.rgba.begin() + bottom * row);
    CookedTexture texture;
    texture.levels.push_back(std::move(base));
    while (texture.levels.back().width > 1 || texture.levels.back().height > 1)
        texture.levels.push_back(downsample(texture.levels.back()));
    return texture;
}

} // namespace orrery
