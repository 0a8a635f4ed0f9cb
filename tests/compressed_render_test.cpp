// Compressed textures on screen: a lit, textured scene (an opaque sphere, a translucent box,
// a starfield sky) compiled with and without --compress (CompileOptions::compress_textures)
// renders within a small pixel difference, from blobs whose textures are BC1, BC3 and BC1;
// and the course's test_4_6 compiled with --compress fits in 6 MB.
#include "render_helpers.h"

#include "blob/blob.h"
#include "compile.h"
#include "info/blob_info.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>

namespace orrery::test {
namespace {

const std::string kTextures = std::string(ORRERY_SOURCE_DIR) + "/textures";

// A 64×64 RGBA image with alpha running from 0 to 255 across it: BC3 when compressed.
std::string write_translucent_png() {
    Image image;
    image.width = image.height = 64;
    image.rgba.resize(64 * 64 * 4);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            uint8_t* p = &image.rgba[size_t(y * 64 + x) * 4];
            p[0] = uint8_t(x * 4);
            p[1] = uint8_t(255 - y * 4);
            p[2] = uint8_t((x + y) * 2);
            p[3] = uint8_t(x * 255 / 63);
        }
    const std::string path = tmp_path("compressed_translucent.png");
    const Result<void> written = write_png(path, image);
    EXPECT_TRUE(written) << written.error().what;
    return path;
}

std::string textured_scene(const std::string& translucent) {
    return R"(<world>
  <window width="256" height="256" />
  <camera>
    <position x="0" y="2" z="5" /><lookAt x="0" y="0" z="0" /><up x="0" y="1" z="0" />
    <projection fov="60" near="1" far="1000" />
  </camera>
  <skybox file=")" +
           kTextures + R"(/starfield.png" />
  <lights><light type="directional" dirx="1" diry="1" dirz="1" /></lights>
  <group>
    <models>
      <model file="sphere_1_32_32.3d"><texture file=")" +
           kTextures + R"(/earth.png" /></model>
    </models>
    <group>
      <transform><translate x="1.5" y="0" z="1" /></transform>
      <models>
        <model file="box_1_2.3d"><texture file=")" +
           translucent + R"(" /></model>
      </models>
    </group>
  </group>
</world>
)";
}

class CompressedRender : public HeadlessTest {
  protected:
    CompressedRender() : HeadlessTest("compressed_") {}
};

TEST_F(CompressedRender, LooksLikeTheUncompressedScene) {
    CompileOptions compress;
    compress.compress_textures = true;
    const std::string translucent = write_translucent_png();
    std::optional<Blob> plain = compile("plain", textured_scene(translucent));
    std::optional<Blob> packed = compile("packed", textured_scene(translucent), compress);
    ASSERT_TRUE(plain && packed);
    const fb::Scene& a = *plain->scene;
    const fb::Scene& b = *packed->scene;
    ASSERT_EQ(b.textures()->size(), 2u);
    EXPECT_EQ(b.textures()->Get(0)->format(), fb::TextureFormat::BC1) << "earth.png is opaque";
    EXPECT_EQ(b.textures()->Get(1)->format(), fb::TextureFormat::BC3)
        << "the box's texture has alpha";
    ASSERT_NE(b.skybox(), nullptr);
    EXPECT_EQ(b.skybox()->format(), fb::TextureFormat::BC1);
    EXPECT_EQ(a.textures()->Get(0)->format(), fb::TextureFormat::RGBA8);
    // orrery info: each texture's format and bytes (earth.png's 512x256 chain: 87,400 bytes of
    // BC1 against 699,052 of RGBA8).
    const std::string info = describe_blob_text(b, packed->file.size());
    EXPECT_TRUE(contains(info, "512x256, 10 levels (line 11), BC1, 87400 B")) << info;
    EXPECT_TRUE(contains(info, "64x64, 7 levels (line 16), BC3, 5488 B")) << info;
    const nlohmann::json json = nlohmann::json::parse(describe_blob_json(b, packed->file.size()));
    EXPECT_EQ(json["textures"][0]["levels"], 10) << json;
    EXPECT_EQ(json["textures"][0]["format"], "BC1") << json;
    EXPECT_EQ(json["textures"][0]["bytes"], 87400) << json;
    EXPECT_EQ(json["skybox"]["format"], "BC1") << "the sky: " << json;
    EXPECT_EQ(json["skybox"]["bytes"], 1048656) << "the sky: " << json;
    EXPECT_TRUE(contains(describe_blob_text(a, plain->file.size()),
                         "512x256, 10 levels (line 11), RGBA8, 699052 B"));

    RenderRequest request;
    std::optional<RenderResult> ra = render_and_keep("plain", plain->view, request);
    std::optional<RenderResult> rb = render_and_keep("packed", packed->view, request);
    ASSERT_TRUE(ra && rb);
    ASSERT_EQ(ra->image.rgba.size(), rb->image.rgba.size());
    double sum = 0;
    size_t far = 0;
    for (size_t i = 0; i < ra->image.rgba.size(); ++i) {
        const int d = std::abs(int(ra->image.rgba[i]) - int(rb->image.rgba[i]));
        sum += d;
        far += d > 48;
    }
    const double mean = sum / double(ra->image.rgba.size());
    const double far_share = double(far) / double(ra->image.rgba.size());
    std::cout << "  mean absolute difference " << mean << " per channel, " << far_share * 100
              << "% of channels off by more than 48\n";
    // Measured on llvmpipe (Mesa 22.3): 0.35 per channel, 0.003% of channels off by > 48 (a
    // few stars of the sky, whose single bright texels BC1 blurs into their block).
    EXPECT_LT(mean, 1.0) << "mean absolute difference per channel";
    EXPECT_LT(far_share, 0.001) << "channels off by > 48";
    EXPECT_GT(sum, 0.0) << "the compressed blob should not decode to exactly the same texels";
}

TEST(CompressedBlob, CourseTest46FitsInSixMegabytes) {
    const std::string xml =
        std::string(ORRERY_SHARED_DIR) + "/uminho/2022-23/test_files_phase_4/test_4_6.xml";
    if (!std::filesystem::exists(xml)) GTEST_SKIP() << "the course material is not here";
    CompileOptions options;
    options.compress_textures = true;
    Diagnostics diagnostics;
    const CompileResult compiled = compile_scene(xml, diagnostics, options);
    ASSERT_FALSE(diagnostics.has_errors()) << diagnostics.to_string();
    EXPECT_LE(compiled.blob.size(), size_t(6) << 20);
    Diagnostics plain_diagnostics;
    const CompileResult plain = compile_scene(xml, plain_diagnostics);
    EXPECT_LT(compiled.blob.size() * 5, plain.blob.size()) << "BC1 is 1/8 of RGBA8";
}

} // namespace
} // namespace orrery::test
