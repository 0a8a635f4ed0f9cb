#include "blob/texture_verifier.h"

#include "gpu_contract.h"

#include <algorithm>
#include <string>

namespace orrery {
namespace {

using gpu::kMaxTextureSize;

std::string texture_name(uint32_t i) {
    return "texture " + std::to_string(i);
}

// The bytes a level of `width` x `height` takes in `format`, or 0 for an unknown format.
uint64_t level_bytes(fb::TextureFormat format, uint32_t width, uint32_t height) {
    const uint64_t blocks = uint64_t((width + 3) / 4) * ((height + 3) / 4);
    switch (format) {
    case fb::TextureFormat::RGBA8:
        return uint64_t(width) * height * 4;
    case fb::TextureFormat::BC1:
        return blocks * 8;
    case fb::TextureFormat::BC3:
        return blocks * 16;
    }
    return 0;
}

bool known(fb::TextureFormat format) {
    return format == fb::TextureFormat::RGBA8 || format == fb::TextureFormat::BC1 ||
           format == fb::TextureFormat::BC3;
}

// The number of levels of a full chain from `size` down to 1.
uint32_t full_chain(uint32_t size) {
    uint32_t levels = 1;
    for (; size > 1; size /= 2)
        ++levels;
    return levels;
}

// Whether one level is sound: its size in `format`, its place in the texel section.
Result<void> verify_level(const fb::TextureLevel& l, fb::TextureFormat format,
                          uint64_t texel_total) {
    if (l.size() != level_bytes(format, l.width(), l.height()))
        return Error{" has a mip level whose byte size does not match its size and format"};
    if (l.offset() > texel_total || l.size() > texel_total - l.offset())
        return Error{" has texels outside the texel section"};
    return {};
}

} // namespace

// Each texture must be a complete mip chain (what glTextureStorage2D allocates) whose every
// level lies inside the texel section.
Result<void> verify_textures(const BlobView& v) {
    const fb::Scene& s = *v.scene;
    const auto& textures = *s.textures();
    const auto& levels = *s.texture_levels();
    for (uint32_t i = 0; i < textures.size(); ++i) {
        const fb::Texture& t = *textures.Get(i);
        if (!known(t.format()))
            return Error{texture_name(i) + " has a format this runtime does not know"};
        if (t.level_count() < 1 || t.level_count() > 15 ||
            uint64_t(t.first_level()) + t.level_count() > levels.size())
            return Error{texture_name(i) + " has a level range outside the level table"};
        const fb::TextureLevel& base = *levels.Get(t.first_level());
        if (base.width() < 1 || base.height() < 1 || base.width() > kMaxTextureSize ||
            base.height() > kMaxTextureSize)
            return Error{texture_name(i) + " has an invalid size"};
        if (t.level_count() != full_chain(std::max(base.width(), base.height())))
            return Error{texture_name(i) + " does not have a complete mip chain"};
        for (uint32_t k = 0; k < t.level_count(); ++k) {
            const fb::TextureLevel& l = *levels.Get(t.first_level() + k);
            if (l.width() != std::max(1u, base.width() >> k) ||
                l.height() != std::max(1u, base.height() >> k))
                return Error{texture_name(i) + " has a mip level of the wrong size"};
            const Result<void> level = verify_level(l, t.format(), v.texels.size);
            if (!level) return Error{texture_name(i) + level.error().what};
        }
    }
    return {};
}

// The sky, when there is one: six square faces of one size, each a complete mip chain, every
// level inside the texel section. Counts are multiplied in 64 bits so that no product wraps.
Result<void> verify_skybox(const BlobView& v) {
    const fb::Skybox* sky = v.scene->skybox();
    if (!sky) return {};
    if (!sky->levels()) return Error{"the skybox has no level table"};
    if (!known(sky->format())) return Error{"the skybox has a format this runtime does not know"};
    const uint32_t size = sky->face_size();
    if (size < 1 || size > kMaxTextureSize) return Error{"the skybox has an invalid face size"};
    if (sky->level_count() != full_chain(size))
        return Error{"the skybox does not have a complete mip chain"};
    if (uint64_t(sky->levels()->size()) != 6 * uint64_t(sky->level_count()))
        return Error{"the skybox does not have six faces of " + std::to_string(sky->level_count()) +
                     " levels"};
    for (uint32_t f = 0; f < 6; ++f) {
        for (uint32_t k = 0; k < sky->level_count(); ++k) {
            const fb::TextureLevel& l = *sky->levels()->Get(f * sky->level_count() + k);
            const uint32_t expected = std::max(1u, size >> k);
            if (l.width() != expected || l.height() != expected)
                return Error{"skybox face " + std::to_string(f) +
                             " has a mip level of the wrong size"};
            const Result<void> level = verify_level(l, sky->format(), v.texels.size);
            if (!level) return Error{"skybox face " + std::to_string(f) + level.error().what};
        }
    }
    if (sky->layout() != fb::SkyboxLayout::Faces &&
        sky->layout() != fb::SkyboxLayout::Equirectangular &&
        sky->layout() != fb::SkyboxLayout::HorizontalCross &&
        sky->layout() != fb::SkyboxLayout::VerticalCross)
        return Error{"the skybox has an unknown layout"};
    return {};
}

} // namespace orrery
