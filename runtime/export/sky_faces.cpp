#include "export/sky_faces.h"

#include <squish.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cstring>
#include <string>

namespace orrery {
namespace {

void append_bytes(void* context, void* data, int size) {
    auto* out = static_cast<std::vector<uint8_t>*>(context);
    const uint8_t* p = static_cast<const uint8_t*>(data);
    out->insert(out->end(), p, p + size);
}

// One face's level 0 as RGBA8, rows as stored (GL's t order).
Result<std::vector<uint8_t>> decode_face(const BlobView& blob, const fb::Skybox& sky,
                                         const fb::TextureLevel& level) {
    const size_t w = level.width(), h = level.height();
    std::vector<uint8_t> rgba(w * h * 4);
    const uint8_t* texels = blob.texels.data + level.offset();
    if (sky.format() == fb::TextureFormat::RGBA8) {
        std::memcpy(rgba.data(), texels, rgba.size());
        return rgba;
    }
    if (sky.format() != fb::TextureFormat::BC1 && sky.format() != fb::TextureFormat::BC3)
        return Error{"the skybox has a texture format the page cannot decode"};
    const int flags = sky.format() == fb::TextureFormat::BC1 ? squish::kDxt1 : squish::kDxt5;
    squish::DecompressImage(rgba.data(), int(w), int(h), texels, flags);
    return rgba;
}

void mirror_rows(std::vector<uint8_t>& rgba, size_t width) {
    uint32_t* texels = reinterpret_cast<uint32_t*>(rgba.data());
    const size_t rows = rgba.size() / 4 / width;
    for (size_t row = 0; row < rows; ++row)
        std::reverse(texels + row * width, texels + (row + 1) * width);
}

} // namespace

Result<std::vector<std::vector<uint8_t>>> sky_faces_for_three(const BlobView& blob) {
    const fb::Skybox* sky = blob.scene->skybox();
    std::vector<std::vector<uint8_t>> faces;
    if (!sky) return faces;
    // three's face k comes from the blob's face kFrom[k]: the x faces swap.
    static constexpr uint32_t kFrom[6] = {1, 0, 2, 3, 4, 5};
    for (uint32_t from : kFrom) {
        const fb::TextureLevel& level = *sky->levels()->Get(from * sky->level_count());
        Result<std::vector<uint8_t>> rgba = decode_face(blob, *sky, level);
        if (!rgba) return rgba.error();
        const int w = int(level.width()), h = int(level.height());
        mirror_rows(*rgba, size_t(w));
        std::vector<uint8_t> png;
        if (!stbi_write_png_to_func(append_bytes, &png, w, h, 4, rgba->data(), w * 4))
            return Error{"skybox face " + std::to_string(from) + " cannot be encoded as PNG"};
        faces.push_back(std::move(png));
    }
    return faces;
}

} // namespace orrery
