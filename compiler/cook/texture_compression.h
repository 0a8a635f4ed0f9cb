// Texture compression at compile time: a cooked mip chain (RGBA8, rows as stored) becomes S3TC
// blocks that GL uploads as they are (glCompressedTextureSubImage2D): BC1 (DXT1, 8 bytes per
// 4×4 block, no alpha) when every texel of every level is opaque, BC3 (DXT5, 16 bytes per
// block, interpolated alpha) otherwise. Blocks follow the rows' order in memory: the first
// block row is the first four rows stored (for a texture, its bottom four, as GL expects).
// libsquish does the fitting; the output is a pure function of the texels. Knows nothing of GL
// or the blob.
#pragma once

#include "cook/cook.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace orrery {

// How hard libsquish fits each block's two end-point colours. Range is the default: on the
// course's phase-4 textures (21.6 MB of RGBA8 mip chains) it takes 0.2-0.3 s on one thread
// against cluster fit's 7-11 s, for 2-3 dB less PSNR (26.7-40.7 dB against 29.1-42.5);
// test_4_6's conformance block score is 0.878 with it, 0.892 with cluster fit, 0.895
// uncompressed (docs/BENCHMARKS.md, "Compact blobs: textures").
enum class CompressionQuality : uint8_t {
    Range,   // squish::kColourRangeFit: the colours' bounding line, one pass
    Cluster, // squish::kColourClusterFit: the best ordering of the block's texels
};

// "BC1", "BC3", "RGBA8".
const char* texture_format_name(TextureFormat format);

// Bytes in one level of `format` at width×height: ceil(w/4)·ceil(h/4) blocks of 8 (BC1) or
// 16 (BC3) bytes, so 1×1 and 2×2 are one block; w·h·4 for RGBA8.
size_t level_byte_size(TextureFormat format, uint32_t width, uint32_t height);

// True when every texel of every level has alpha 255.
bool is_opaque(const std::vector<MipLevel>& levels);

// BC1 for an opaque chain, BC3 otherwise.
TextureFormat compressed_format_for(const std::vector<MipLevel>& levels);

// Compresses one level into `out`, which holds level_byte_size(format, width, height) bytes.
// `format` is BC1 or BC3. On the calling thread, block by block.
void compress_level(const MipLevel& level, TextureFormat format, CompressionQuality quality,
                    uint8_t* out);

struct CompressedLevel {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<uint8_t> bytes;
};

struct CompressedChain {
    TextureFormat format = TextureFormat::BC1;
    std::vector<CompressedLevel> levels; // as the input's, largest first
};

// How close `blocks` (one level of `format`, BC1 or BC3) decode to `level`: the PSNR in dB of
// the channels the format carries (RGB for BC1, RGBA for BC3) over 255; infinity when exact.
double compressed_psnr(const MipLevel& level, TextureFormat format, const uint8_t* blocks);

// The whole chain in the format compressed_format_for picks.
CompressedChain compress_chain(const std::vector<MipLevel>& levels,
                               CompressionQuality quality = CompressionQuality::Range);

// A cooked texture's chain compressed in place (its levels' bytes become blocks, its format BC1
// or BC3); a compressed one is left as it is.
void compress_texture(CookedTexture& texture,
                      CompressionQuality quality = CompressionQuality::Range);

// The six faces compressed in place, in one format: BC1 when all six are opaque, else BC3.
void compress_skybox(CookedSkybox& skybox, CompressionQuality quality = CompressionQuality::Range);

} // namespace orrery
