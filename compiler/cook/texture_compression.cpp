#include "cook/texture_compression.h"

#include <squish.h>

#include <cmath>
#include <cstring>
#include <limits>

namespace orrery {
namespace {

int squish_flags(TextureFormat format, CompressionQuality quality) {
    const int kind = format == TextureFormat::BC1 ? squish::kDxt1 : squish::kDxt5;
    const int fit =
        quality == CompressionQuality::Range ? squish::kColourRangeFit : squish::kColourClusterFit;
    return kind | fit;
}

} // namespace

const char* texture_format_name(TextureFormat format) {
    switch (format) {
    case TextureFormat::RGBA8:
        return "RGBA8";
    case TextureFormat::BC1:
        return "BC1";
    case TextureFormat::BC3:
        return "BC3";
    }
    return "?";
}

size_t level_byte_size(TextureFormat format, uint32_t width, uint32_t height) {
    if (format == TextureFormat::RGBA8) return size_t(width) * height * 4;
    const size_t blocks = size_t((width + 3) / 4) * ((height + 3) / 4);
    return blocks * (format == TextureFormat::BC1 ? 8 : 16);
}

bool is_opaque(const std::vector<MipLevel>& levels) {
    for (const MipLevel& level : levels)
        for (size_t i = 3; i < level.rgba.size(); i += 4)
            if (level.rgba[i] != 255) return false;
    return true;
}

TextureFormat compressed_format_for(const std::vector<MipLevel>& levels) {
    return is_opaque(levels) ? TextureFormat::BC1 : TextureFormat::BC3;
}

void compress_level(const MipLevel& level, TextureFormat format, CompressionQuality quality,
                    uint8_t* out) {
    // Block by block through squish::CompressMasked, on this thread: squish::CompressImage does
    // the same per block but inside an OpenMP parallel loop, which on the project's 2-core VMs
    // under load took 250-800 ms for what one thread does in 60-80 ms (one scene's textures and
    // sky). Each block is fitted from its texels alone, so the bytes are a pure function of
    // them. A block past the right or top edge of an odd-sized level is masked: its padding
    // texels never count.
    const int flags = squish_flags(format, quality);
    const size_t block_bytes = format == TextureFormat::BC1 ? 8 : 16;
    uint8_t texels[16 * 4];
    for (uint32_t by = 0; by < level.height; by += 4) {
        for (uint32_t bx = 0; bx < level.width; bx += 4) {
            int mask = 0;
            for (uint32_t y = 0; y < 4; ++y) {
                for (uint32_t x = 0; x < 4; ++x) {
                    uint8_t* t = &texels[(y * 4 + x) * 4];
                    if (bx + x < level.width && by + y < level.height) {
                        std::memcpy(t, &level.rgba[(size_t(by + y) * level.width + bx + x) * 4], 4);
                        mask |= 1 << (y * 4 + x);
                    } else {
                        std::memset(t, 0, 4);
                    }
                }
            }
            squish::CompressMasked(texels, mask, out, flags);
            out += block_bytes;
        }
    }
}

double compressed_psnr(const MipLevel& level, TextureFormat format, const uint8_t* blocks) {
    std::vector<uint8_t> decoded(level.rgba.size());
    squish::DecompressImage(decoded.data(), static_cast<int>(level.width),
                            static_cast<int>(level.height), blocks,
                            format == TextureFormat::BC1 ? squish::kDxt1 : squish::kDxt5);
    const int channels = format == TextureFormat::BC1 ? 3 : 4;
    double squared = 0.0;
    for (size_t i = 0; i < decoded.size(); i += 4)
        for (int c = 0; c < channels; ++c) {
            const double d = double(decoded[i + c]) - double(level.rgba[i + c]);
            squared += d * d;
        }
    const double samples = double(decoded.size() / 4) * channels;
    if (squared == 0.0 || samples == 0.0) return std::numeric_limits<double>::infinity();
    return 10.0 * std::log10(255.0 * 255.0 / (squared / samples));
}

CompressedChain compress_chain(const std::vector<MipLevel>& levels, CompressionQuality quality) {
    CompressedChain chain;
    chain.format = compressed_format_for(levels);
    chain.levels.reserve(levels.size());
    for (const MipLevel& level : levels) {
        CompressedLevel& out = chain.levels.emplace_back();
        out.width = level.width;
        out.height = level.height;
        out.bytes.resize(level_byte_size(chain.format, level.width, level.height));
        compress_level(level, chain.format, quality, out.bytes.data());
    }
    return chain;
}

namespace {

void compress_levels_in_place(std::vector<MipLevel>& levels, TextureFormat format,
                              CompressionQuality quality) {
    for (MipLevel& level : levels) {
        std::vector<uint8_t> blocks(level_byte_size(format, level.width, level.height));
        compress_level(level, format, quality, blocks.data());
        level.rgba = std::move(blocks);
    }
}

} // namespace

void compress_texture(CookedTexture& texture, CompressionQuality quality) {
    if (texture.format != TextureFormat::RGBA8) return;
    texture.format = compressed_format_for(texture.levels);
    compress_levels_in_place(texture.levels, texture.format, quality);
}

void compress_skybox(CookedSkybox& skybox, CompressionQuality quality) {
    if (skybox.format != TextureFormat::RGBA8) return;
    bool opaque = true;
    for (const std::vector<MipLevel>& face : skybox.faces)
        opaque = opaque && is_opaque(face);
    skybox.format = opaque ? TextureFormat::BC1 : TextureFormat::BC3;
    for (std::vector<MipLevel>& face : skybox.faces)
        compress_levels_in_place(face, skybox.format, quality);
}

} // namespace orrery
