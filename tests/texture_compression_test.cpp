// Compile-time texture compression (compiler/cook/texture_compression.h): level sizes for odd
// sizes, BC1 for opaque chains and BC3 for any alpha below 255, block rows in the rows' stored
// order, repeatable bytes, and decoded PSNR bounds on a gradient and on the course's textures.
#include "cook/cook.h"
#include "cook/texture_compression.h"

#include <gtest/gtest.h>
#include <squish.h>

#include <filesystem>
#include <string>

namespace orrery {
namespace {

const std::string kPhase4 = std::string(ORRERY_SHARED_DIR) + "/uminho/2022-23/test_files_phase_4";

// Bounds a little below what was measured with libsquish 1.15. Gradient 256×128: base level
// 43.4 dB (BC1, range fit) to 45.8 (BC3, cluster fit), 30.5-34.1 at 32×16. Course textures,
// range fit (the default): earth 37.5, relva 26.7 (grass: noise at the texel scale), teapot
// 29.7, box 40.7, cone 37.2.
constexpr double kGradientBasePsnr = 40.0;
constexpr double kGradientPsnr = 30.0;
constexpr double kCoursePsnr = 25.0;

// A smooth colour gradient over width×height with the given alpha, and its full mip chain.
std::vector<MipLevel> gradient_chain(uint32_t width, uint32_t height, uint8_t alpha = 255) {
    MipLevel base;
    base.width = width;
    base.height = height;
    base.rgba.resize(size_t(width) * height * 4);
    for (uint32_t y = 0; y < height; ++y)
        for (uint32_t x = 0; x < width; ++x) {
            uint8_t* p = &base.rgba[(size_t(y) * width + x) * 4];
            p[0] = static_cast<uint8_t>(x * 255 / std::max(1u, width - 1));
            p[1] = static_cast<uint8_t>(y * 255 / std::max(1u, height - 1));
            p[2] = static_cast<uint8_t>(255 - (x + y) * 127 / std::max(1u, width + height - 2));
            p[3] = alpha;
        }
    std::vector<MipLevel> levels{base};
    while (levels.back().width > 1 || levels.back().height > 1)
        levels.push_back(downsample(levels.back()));
    return levels;
}

TEST(TextureCompression, LevelSizesRoundUpToWholeBlocks) {
    EXPECT_EQ(level_byte_size(TextureFormat::BC1, 1, 1), 8u);
    EXPECT_EQ(level_byte_size(TextureFormat::BC3, 1, 1), 16u);
    EXPECT_EQ(level_byte_size(TextureFormat::BC1, 2, 2), 8u);
    EXPECT_EQ(level_byte_size(TextureFormat::BC3, 2, 1), 16u);
    EXPECT_EQ(level_byte_size(TextureFormat::BC1, 4, 4), 8u);
    EXPECT_EQ(level_byte_size(TextureFormat::BC1, 5, 4), 16u);
    EXPECT_EQ(level_byte_size(TextureFormat::BC1, 3, 5), 16u);
    EXPECT_EQ(level_byte_size(TextureFormat::BC3, 3, 5), 32u);
    EXPECT_EQ(level_byte_size(TextureFormat::BC1, 1000, 600), 250u * 150 * 8);
    EXPECT_EQ(level_byte_size(TextureFormat::BC3, 1000, 600), 250u * 150 * 16);
    EXPECT_EQ(level_byte_size(TextureFormat::BC1, 1001, 601), 251u * 151 * 8);
    EXPECT_EQ(level_byte_size(TextureFormat::RGBA8, 3, 5), 60u);
}

TEST(TextureCompression, EveryLevelOfAnOddChainHasItsSize) {
    for (auto [w, h] : {std::pair{1u, 1u}, {3u, 5u}, {1000u, 600u}, {7u, 1u}, {225u, 225u}}) {
        const std::vector<MipLevel> levels = gradient_chain(w, h);
        const CompressedChain chain = compress_chain(levels);
        ASSERT_EQ(chain.levels.size(), levels.size()) << w << "x" << h;
        for (size_t i = 0; i < levels.size(); ++i) {
            EXPECT_EQ(chain.levels[i].width, levels[i].width);
            EXPECT_EQ(chain.levels[i].height, levels[i].height);
            EXPECT_EQ(chain.levels[i].bytes.size(),
                      ((levels[i].width + 3) / 4) * ((levels[i].height + 3) / 4) * 8u)
                << w << "x" << h << " level " << i;
        }
        EXPECT_EQ(chain.levels.back().bytes.size(), 8u); // 1×1: one block
    }
}

TEST(TextureCompression, OpaqueIsBc1AndAnyAlphaIsBc3) {
    std::vector<MipLevel> levels = gradient_chain(64, 32);
    EXPECT_EQ(compressed_format_for(levels), TextureFormat::BC1);
    EXPECT_EQ(compress_chain(levels).format, TextureFormat::BC1);

    levels[0].rgba[4 * 100 + 3] = 254; // one texel of the base, barely translucent
    EXPECT_EQ(compressed_format_for(levels), TextureFormat::BC3);
    const CompressedChain chain = compress_chain(levels);
    EXPECT_EQ(chain.format, TextureFormat::BC3);
    EXPECT_EQ(chain.levels[0].bytes.size(), 16u * 8 * 16);

    std::vector<MipLevel> small = gradient_chain(8, 8);
    small.back().rgba[3] = 0; // only the 1×1 level
    EXPECT_EQ(compressed_format_for(small), TextureFormat::BC3);
    EXPECT_EQ(compressed_format_for(gradient_chain(8, 8, 128)), TextureFormat::BC3);
}

TEST(TextureCompression, OutputIsRepeatable) {
    const std::vector<MipLevel> opaque = gradient_chain(333, 217);
    const std::vector<MipLevel> translucent = gradient_chain(333, 217, 100);
    for (CompressionQuality q : {CompressionQuality::Range, CompressionQuality::Cluster}) {
        for (const auto* levels : {&opaque, &translucent}) {
            const CompressedChain a = compress_chain(*levels, q), b = compress_chain(*levels, q);
            ASSERT_EQ(a.levels.size(), b.levels.size());
            for (size_t i = 0; i < a.levels.size(); ++i)
                EXPECT_EQ(a.levels[i].bytes, b.levels[i].bytes) << "level " << i;
        }
    }
}

// The first block row holds the first four rows as stored (a texture's bottom rows, GL's
// t = 0): red there, blue above.
TEST(TextureCompression, BlockRowsFollowTheStoredRowOrder) {
    MipLevel level;
    level.width = 8;
    level.height = 8;
    level.rgba.resize(8 * 8 * 4);
    for (uint32_t y = 0; y < 8; ++y)
        for (uint32_t x = 0; x < 8; ++x) {
            uint8_t* p = &level.rgba[(y * 8 + x) * 4];
            p[0] = y < 4 ? 255 : 0;
            p[2] = y < 4 ? 0 : 255;
            p[3] = 255;
        }
    std::vector<uint8_t> blocks(level_byte_size(TextureFormat::BC1, 8, 8));
    compress_level(level, TextureFormat::BC1, CompressionQuality::Range, blocks.data());
    uint8_t texels[16 * 4];
    squish::Decompress(texels, blocks.data(), squish::kDxt1); // block (0, 0)
    EXPECT_GT(texels[0], 240);
    EXPECT_LT(texels[2], 16);
    squish::Decompress(texels, blocks.data() + 2 * 8, squish::kDxt1); // block (0, 1)
    EXPECT_LT(texels[0], 16);
    EXPECT_GT(texels[2], 240);
}

TEST(TextureCompression, GradientDecodesClose) {
    for (uint8_t alpha : {uint8_t(255), uint8_t(90)}) {
        const std::vector<MipLevel> levels = gradient_chain(256, 128, alpha);
        for (CompressionQuality q : {CompressionQuality::Range, CompressionQuality::Cluster}) {
            const CompressedChain chain = compress_chain(levels, q);
            EXPECT_GT(compressed_psnr(levels[0], chain.format, chain.levels[0].bytes.data()),
                      kGradientBasePsnr);
            // Down to 16 texels a side: below that one block spans a large part of the
            // gradient, which no two end-point colours follow (a 4×2 level: 17-19 dB).
            for (size_t i = 0; i < levels.size() && levels[i].height >= 16; ++i)
                EXPECT_GT(compressed_psnr(levels[i], chain.format, chain.levels[i].bytes.data()),
                          kGradientPsnr)
                    << texture_format_name(chain.format) << " level " << i;
        }
    }
}

TEST(TextureCompression, CookedTextureAndSkyboxCompressInPlace) {
    CookedTexture texture;
    texture.levels = gradient_chain(40, 24);
    compress_texture(texture);
    EXPECT_EQ(texture.format, TextureFormat::BC1);
    for (const MipLevel& level : texture.levels)
        EXPECT_EQ(level.rgba.size(),
                  level_byte_size(TextureFormat::BC1, level.width, level.height));
    const std::vector<uint8_t> once = texture.levels[0].rgba;
    compress_texture(texture); // already compressed: unchanged
    EXPECT_EQ(texture.levels[0].rgba, once);

    CookedSkybox sky;
    for (auto& face : sky.faces)
        face = gradient_chain(16, 16);
    CookedSkybox translucent = sky;
    compress_skybox(sky);
    EXPECT_EQ(sky.format, TextureFormat::BC1);
    EXPECT_EQ(sky.face_size(), 16u);
    translucent.faces[5][0].rgba[3] = 7; // one texel of one face: all six BC3
    compress_skybox(translucent);
    EXPECT_EQ(translucent.format, TextureFormat::BC3);
    for (const auto& face : translucent.faces) {
        ASSERT_EQ(face.size(), 5u);
        EXPECT_EQ(face[0].rgba.size(), 16u * 16);
        EXPECT_EQ(face[4].rgba.size(), 16u);
    }
}

TEST(TextureCompression, CourseTexturesDecodeClose) {
    if (!std::filesystem::exists(kPhase4))
        GTEST_SKIP() << "the course material is not here (" << kPhase4 << ")";
    for (const char* name : {"earth.jpg", "relva.jpg", "teapot.jpg", "box.jpg", "cone.jpg"}) {
        const Result<CookedTexture> cooked = cook_texture(kPhase4 + "/" + name);
        ASSERT_TRUE(cooked) << name << ": " << cooked.error().what;
        const CookedTexture& texture = *cooked;
        const CompressedChain chain = compress_chain(texture.levels);
        EXPECT_EQ(chain.format, TextureFormat::BC1) << name;
        EXPECT_GT(compressed_psnr(texture.levels[0], chain.format, chain.levels[0].bytes.data()),
                  kCoursePsnr)
            << name;
    }
}

} // namespace
} // namespace orrery
