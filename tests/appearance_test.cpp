// Appearance: textures (decoding, sharing, mip chains, row order), materials and lights as the
// compiler stores them in the blob, and what the runtime's lighting makes of them in headless
// renders. Every image is written here (stb_image_write; libpng and libjpeg for the formats'
// variants); expectations come from the
// course's fixed-function lighting formulas, not from the renderer.
#include <stb/stb_image_write.h>

#include "blob/blob.h"
#include "compile.h"
#include "cook/cook.h"
#include "headless/headless.h"
#include "render_helpers.h"
#include "test_util.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <gtest/gtest.h>
#include <png.h>

#include <cstdio> // jpeglib.h needs FILE declared first
#include <jpeglib.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace orrery {
namespace {

namespace fs = std::filesystem;
using test::tmp_path;
using test::write_text;

// ---- images ---------------------------------------------------------------------------------

struct Rgba {
    uint8_t r, g, b, a;
};

// An image as files store it: top row first.
struct Picture {
    int width = 0, height = 0;
    std::vector<uint8_t> rgba;
    Rgba at(int x, int y) const {
        const uint8_t* p = &rgba[(size_t(y) * width + x) * 4];
        return {p[0], p[1], p[2], p[3]};
    }
};

Picture picture(int width, int height, const std::vector<Rgba>& pixels) {
    Picture p;
    p.width = width;
    p.height = height;
    for (const Rgba& c : pixels)
        p.rgba.insert(p.rgba.end(), {c.r, c.g, c.b, c.a});
    return p;
}

// A picture whose every pixel is distinct, opaque.
Picture gradient(int width, int height) {
    std::vector<Rgba> pixels;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            pixels.push_back({static_cast<uint8_t>(17 * x + 3), static_cast<uint8_t>(29 * y + 7),
                              static_cast<uint8_t>((11 * x + 23 * y) % 256), 255});
    return picture(width, height, pixels);
}

void save_png(const std::string& path, const Picture& p) {
    ASSERT_TRUE(stbi_write_png(path.c_str(), p.width, p.height, 4, p.rgba.data(), p.width * 4))
        << path;
}

void save_tga(const std::string& path, const Picture& p) {
    ASSERT_TRUE(stbi_write_tga(path.c_str(), p.width, p.height, 4, p.rgba.data())) << path;
}

void save_bmp(const std::string& path, const Picture& p) {
    std::vector<uint8_t> rgb;
    for (size_t i = 0; i < p.rgba.size(); i += 4)
        rgb.insert(rgb.end(), {p.rgba[i], p.rgba[i + 1], p.rgba[i + 2]});
    ASSERT_TRUE(stbi_write_bmp(path.c_str(), p.width, p.height, 3, rgb.data())) << path;
}

// ---- compiling ------------------------------------------------------------------------------

// A fresh folder for one test's scene and images.
std::string scene_dir(const std::string& name) {
    const std::string dir = tmp_path("appear_" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

struct Compiled {
    Diagnostics diagnostics;
    CompileResult result;
    std::optional<Blob> blob;
    const fb::Scene& scene() const { return *blob->scene; }
    const BlobView& view() const { return blob->view; }
};

// Compiles `xml` as dir/scene.xml and, when that succeeds, maps the blob back.
std::unique_ptr<Compiled> compile_in(const std::string& dir, const std::string& xml) {
    auto c = std::make_unique<Compiled>();
    const std::string scene_path = dir + "/scene.xml";
    write_text(scene_path, xml);
    c->result = compile_scene(scene_path, c->diagnostics);
    if (c->diagnostics.has_errors() || c->result.blob.empty()) return c;
    const std::string blob_path = dir + "/scene.orb";
    write_text(blob_path, std::string(c->result.blob.begin(), c->result.blob.end()));
    Result<Blob> blob = load_blob(blob_path);
    EXPECT_TRUE(blob) << blob.error().what;
    if (blob) c->blob = std::move(*blob);
    return c;
}

#define ASSERT_COMPILED(c)                                                                         \
    ASSERT_FALSE((c)->diagnostics.has_errors()) << (c)->diagnostics.to_string();                   \
    ASSERT_TRUE((c)->blob)

std::string model_xml(const std::string& file, const std::string& inside) {
    return "<model file=\"" + file + "\">" + inside + "</model>\n";
}

std::string texture_xml(const std::string& file) {
    return "<texture file=\"" + file + "\" />";
}

std::string world(const std::string& models, const std::string& lights = "") {
    return "<world>\n" + lights + "<group>\n<models>\n" + models +
           "</models>\n</group>\n</world>\n";
}

const char* const kOneLight = "<lights><light type=\"point\" posX=\"0\" posY=\"10\" posZ=\"0\" "
                              "/></lights>\n";

// A texture level's texels, bottom row first, as stored in the blob.
struct Level {
    uint32_t width = 0, height = 0;
    const uint8_t* texels = nullptr;
    Rgba at(uint32_t x, uint32_t y) const {
        const uint8_t* p = texels + (size_t(y) * width + x) * 4;
        return {p[0], p[1], p[2], p[3]};
    }
};

Level level_of(const BlobView& blob, uint32_t texture, uint32_t level) {
    const fb::Texture* t = blob.scene->textures()->Get(texture);
    const fb::TextureLevel* l = blob.scene->texture_levels()->Get(t->first_level() + level);
    return {l->width(), l->height(), blob.texels.data + l->offset()};
}

bool same(Rgba a, Rgba b) {
    return a.r == b.r && a.g == b.g && a.b == b.b && a.a == b.a;
}

std::string str(Rgba c) {
    std::ostringstream out;
    out << "(" << int(c.r) << ", " << int(c.g) << ", " << int(c.b) << ", " << int(c.a) << ")";
    return out.str();
}

// ---- textures in the blob -------------------------------------------------------------------

TEST(AppearTextures, OnePerDistinctImage) {
    const std::string dir = scene_dir("distinct");
    const Picture a = gradient(4, 4), other = gradient(8, 2);
    save_png(dir + "/a.png", a);
    save_png(dir + "/other.png", other);
    fs::copy_file(dir + "/a.png", dir + "/copy_of_a.png");
    fs::create_directories(dir + "/sub");
    save_png(dir + "/sub/a.png", a); // the same bytes again, in another folder
    std::unique_ptr<Compiled> c =
        compile_in(dir, world(model_xml("sphere_1_8_8.3d", texture_xml("a.png")) +
                                  model_xml("box_1_1.3d", texture_xml("a.png")) +
                                  model_xml("cone_1_1_8_1.3d", texture_xml("./a.png")) +
                                  model_xml("plane_1_1.3d", texture_xml("copy_of_a.png")) +
                                  model_xml("plane_2_1.3d", texture_xml("sub/a.png")),
                              kOneLight));
    ASSERT_COMPILED(c);
    EXPECT_EQ(c->scene().textures()->size(), 1u) << "one image under three names";
    for (const fb::Material* m : *c->scene().materials())
        EXPECT_EQ(m->texture(), 0);

    std::unique_ptr<Compiled> two =
        compile_in(dir, world(model_xml("sphere_1_8_8.3d", texture_xml("a.png")) +
                                  model_xml("box_1_1.3d", texture_xml("other.png")) +
                                  model_xml("plane_1_1.3d", texture_xml("copy_of_a.png")),
                              kOneLight));
    ASSERT_COMPILED(two);
    ASSERT_EQ(two->scene().textures()->size(), 2u);
    EXPECT_EQ(level_of(two->view(), 1, 0).width, 8u);
    // The texture records the first <texture> that named it (line 5 and 6: one model a line).
    EXPECT_EQ(two->scene().textures()->Get(0)->source_line(), 5u);
    EXPECT_EQ(two->scene().textures()->Get(1)->source_line(), 6u);
}

TEST(AppearTextures, FullMipChain) {
    struct Size {
        int w, h;
    };
    for (const Size s : {Size{8, 4}, Size{5, 3}, Size{1, 1}, Size{16, 16}, Size{3, 12}}) {
        SCOPED_TRACE(std::to_string(s.w) + "x" + std::to_string(s.h));
        const std::string dir = scene_dir("mips");
        save_png(dir + "/t.png", gradient(s.w, s.h));
        std::unique_ptr<Compiled> c =
            compile_in(dir, world(model_xml("plane_1_1.3d", texture_xml("t.png")), kOneLight));
        ASSERT_COMPILED(c);
        const fb::Scene& scene = c->scene();
        ASSERT_EQ(scene.textures()->size(), 1u);
        const uint32_t count = scene.textures()->Get(0)->level_count();
        EXPECT_EQ(count, uint32_t(std::floor(std::log2(std::max(s.w, s.h)))) + 1);
        uint32_t w = s.w, h = s.h, offset = 0;
        for (uint32_t k = 0; k < count; ++k) {
            const fb::TextureLevel* l =
                scene.texture_levels()->Get(scene.textures()->Get(0)->first_level() + k);
            EXPECT_EQ(l->width(), w) << "level " << k;
            EXPECT_EQ(l->height(), h) << "level " << k;
            EXPECT_EQ(l->offset(), offset) << "level " << k << " follows the one before";
            offset += w * h * 4;
            w = std::max(1u, w / 2);
            h = std::max(1u, h / 2);
        }
        const fb::TextureLevel* last =
            scene.texture_levels()->Get(scene.textures()->Get(0)->first_level() + count - 1);
        EXPECT_EQ(last->width(), 1u);
        EXPECT_EQ(last->height(), 1u);
        EXPECT_EQ(c->view().texels.size, offset);
    }
}

TEST(AppearTextures, TexelsBottomUp) {
    const std::string dir = scene_dir("rows");
    const Picture p = gradient(3, 5);
    save_png(dir + "/t.png", p);
    std::unique_ptr<Compiled> c =
        compile_in(dir, world(model_xml("plane_1_1.3d", texture_xml("t.png")), kOneLight));
    ASSERT_COMPILED(c);
    const Level base = level_of(c->view(), 0, 0);
    ASSERT_EQ(base.width, 3u);
    ASSERT_EQ(base.height, 5u);
    // The source's top-left pixel is the first texel of the last row.
    EXPECT_TRUE(same(base.at(0, 4), p.at(0, 0))) << str(base.at(0, 4)) << " vs " << str(p.at(0, 0));
    EXPECT_TRUE(same(base.at(0, 0), p.at(0, 4))) << "the bottom-left pixel is the first texel";
    for (uint32_t y = 0; y < 5; ++y)
        for (uint32_t x = 0; x < 3; ++x)
            EXPECT_TRUE(same(base.at(x, y), p.at(x, 4 - y))) << x << ", " << y;
}

// Level 1 computed here: a 2×2 box filter with rounding over the bottom-up rows.
std::vector<Rgba> box_filter(const Picture& p) {
    std::vector<Rgba> out;
    const int w = std::max(1, p.width / 2), h = std::max(1, p.height / 2);
    for (int y = 0; y < h; ++y) // bottom-up
        for (int x = 0; x < w; ++x) {
            int sum[4] = {0, 0, 0, 0};
            for (int dy = 0; dy < 2; ++dy)
                for (int dx = 0; dx < 2; ++dx) {
                    const Rgba c = p.at(2 * x + dx, p.height - 1 - (2 * y + dy));
                    sum[0] += c.r;
                    sum[1] += c.g;
                    sum[2] += c.b;
                    sum[3] += c.a;
                }
            out.push_back({uint8_t((sum[0] + 2) / 4), uint8_t((sum[1] + 2) / 4),
                           uint8_t((sum[2] + 2) / 4), uint8_t((sum[3] + 2) / 4)});
        }
    return out;
}

TEST(AppearTextures, BoxFilterOfLevelOne) {
    const std::string dir = scene_dir("box");
    // 2×2: level 1 is the rounded mean of all four.
    const Picture two =
        picture(2, 2, {{10, 0, 255, 255}, {20, 1, 0, 255}, {30, 2, 255, 255}, {41, 4, 0, 251}});
    save_png(dir + "/two.png", two);
    // 4×4 with known values: each level-1 texel is the mean of one 2×2 block.
    std::vector<Rgba> pixels;
    for (int i = 0; i < 16; ++i)
        pixels.push_back({uint8_t(i * 16), uint8_t(255 - i * 10), uint8_t((i % 4) * 60),
                          uint8_t(255 - (i / 4))});
    const Picture four = picture(4, 4, pixels);
    save_png(dir + "/four.png", four);
    std::unique_ptr<Compiled> c =
        compile_in(dir, world(model_xml("plane_1_1.3d", texture_xml("two.png")) +
                                  model_xml("box_1_1.3d", texture_xml("four.png")),
                              kOneLight));
    ASSERT_COMPILED(c);
    ASSERT_EQ(c->scene().textures()->size(), 2u);

    const Level two1 = level_of(c->view(), 0, 1);
    ASSERT_EQ(two1.width, 1u);
    // (10 + 20 + 30 + 41 + 2) / 4 = 25, (0 + 1 + 2 + 4 + 2) / 4 = 2, (510 + 2) / 4 = 128,
    // (255·3 + 251 + 2) / 4 = 254.
    EXPECT_TRUE(same(two1.at(0, 0), {25, 2, 128, 254})) << str(two1.at(0, 0));
    EXPECT_TRUE(same(two1.at(0, 0), box_filter(two)[0]));

    const Level four1 = level_of(c->view(), 1, 1);
    ASSERT_EQ(four1.width, 2u);
    ASSERT_EQ(four1.height, 2u);
    const std::vector<Rgba> expected = box_filter(four);
    for (uint32_t y = 0; y < 2; ++y)
        for (uint32_t x = 0; x < 2; ++x)
            EXPECT_TRUE(same(four1.at(x, y), expected[y * 2 + x]))
                << x << ", " << y << ": " << str(four1.at(x, y)) << " vs "
                << str(expected[y * 2 + x]);
    // The bottom-left texel of level 1 comes from the source's bottom-left block (rows 2, 3).
    // Pixels 8, 9, 12, 13: r = 16·(8 + 9 + 12 + 13) / 4 = 168.
    EXPECT_EQ(four1.at(0, 0).r, 168);
    // Level 2 (1×1) is the box filter of level 1.
    const Level four2 = level_of(c->view(), 1, 2);
    ASSERT_EQ(four2.width, 1u);
    int r = 0;
    for (const Rgba& e : expected)
        r += e.r;
    EXPECT_EQ(four2.at(0, 0).r, (r + 2) / 4);
}

TEST(AppearTextures, PngBmpAndTgaDecodeAlike) {
    const std::string dir = scene_dir("formats");
    const Picture p = gradient(6, 4);
    save_png(dir + "/t.png", p);
    save_bmp(dir + "/t.bmp", p);
    save_tga(dir + "/t.tga", p);
    std::unique_ptr<Compiled> c =
        compile_in(dir, world(model_xml("plane_1_1.3d", texture_xml("t.png")) +
                                  model_xml("box_1_1.3d", texture_xml("t.bmp")) +
                                  model_xml("sphere_1_8_8.3d", texture_xml("t.tga")),
                              kOneLight));
    ASSERT_COMPILED(c);
    ASSERT_EQ(c->scene().textures()->size(), 3u) << "three files with different bytes";
    for (uint32_t t = 0; t < 3; ++t) {
        const Level l = level_of(c->view(), t, 0);
        ASSERT_EQ(l.width, 6u);
        ASSERT_EQ(l.height, 4u);
        for (uint32_t y = 0; y < 4; ++y)
            for (uint32_t x = 0; x < 6; ++x)
                EXPECT_TRUE(same(l.at(x, y), p.at(x, 3 - y)))
                    << "texture " << t << " at " << x << ", " << y << ": " << str(l.at(x, y));
    }
}

TEST(AppearTextures, MissingAndUndecodableAreErrorsAtTheTextureLine) {
    const std::string dir = scene_dir("bad");
    write_text(dir + "/x.png", "this is not an image\n");
    const std::string xml = "<world>\n<group>\n<models>\n<model file=\"plane_1_1.3d\">\n"
                            "<texture file=\"nowhere.png\" />\n</model>\n"
                            "<model file=\"box_1_1.3d\">\n<color/>\n<texture file=\"x.png\" />\n"
                            "</model>\n</models>\n</group>\n</world>\n";
    std::unique_ptr<Compiled> c = compile_in(dir, xml);
    EXPECT_TRUE(c->result.blob.empty());
    std::vector<Diagnostic> errors;
    for (const Diagnostic& d : c->diagnostics.items)
        if (d.severity == Severity::Error) errors.push_back(d);
    ASSERT_EQ(errors.size(), 2u) << c->diagnostics.to_string();
    EXPECT_EQ(errors[0].line, 5);
    EXPECT_NE(errors[0].message.find("nowhere.png"), std::string::npos) << errors[0].message;
    EXPECT_EQ(errors[1].line, 9);
    EXPECT_NE(errors[1].message.find("x.png"), std::string::npos) << errors[1].message;
    EXPECT_NE(errors[1].message.find("decode"), std::string::npos) << errors[1].message;
    EXPECT_EQ(errors[0].file, dir + "/scene.xml");
}

std::string read_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

Result<MipLevel> decode(const std::string& bytes) {
    return decode_image(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
}

const std::string kFuzzData = std::string(ORRERY_SOURCE_DIR) + "/tests/fuzz/";

TEST(AppearTextures, BrokenJpegsAreRefusedWithLibjpegsReason) {
    // tests/fuzz/regressions/image/jpeg_*.jpg: each once read past an array inside stb_image
    // v2.27 (fuzz/image_fuzzer.cpp, UBSan). libjpeg-turbo refuses them, and the message
    // reaches the texture's and the skybox's line.
    const std::pair<const char*, const char*> cases[] = {
        {"jpeg_dht_more_than_256_codes.jpg", "Bogus Huffman table definition"},
        {"jpeg_dht_after_fill_bytes_before_soi.jpg", "Not a JPEG file: starts with 0xff 0xff"},
        {"jpeg_scan_uses_undefined_huffman_table.jpg", "Huffman table 0x02 was not defined"},
    };
    for (const auto& [name, reason] : cases) {
        const std::string jpeg = read_bytes(kFuzzData + "regressions/image/" + name);
        ASSERT_FALSE(jpeg.empty()) << name;
        const Result<MipLevel> image = decode(jpeg);
        ASSERT_FALSE(image) << name;
        EXPECT_EQ(image.error().what, std::string("cannot decode the image: ") + reason);
        const std::string dir = scene_dir("bad_jpeg");
        write_text(dir + "/bad.jpg", jpeg);
        for (const char* element : {"<group><models><model file=\"plane_1_1.3d\">"
                                    "<texture file=\"bad.jpg\"/></model></models></group>",
                                    "<skybox file=\"bad.jpg\"/>"}) {
            std::unique_ptr<Compiled> c =
                compile_in(dir, std::string("<world>\n") + element + "\n</world>\n");
            EXPECT_TRUE(c->result.blob.empty()) << name << " " << element;
            EXPECT_EQ(
                std::count_if(c->diagnostics.items.begin(), c->diagnostics.items.end(),
                              [](const Diagnostic& d) { return d.severity == Severity::Error; }),
                1)
                << c->diagnostics.to_string();
            EXPECT_NE(c->diagnostics.to_string().find(reason), std::string::npos)
                << name << ": " << c->diagnostics.to_string();
        }
    }
    // A good JPEG still decodes, to its full chain.
    const Result<CookedTexture> good = cook_texture(kFuzzData + "corpus/image/rgb8x6.jpg");
    ASSERT_TRUE(good) << good.error().what;
    EXPECT_EQ(good->levels.size(), 4u);
}

TEST(AppearTextures, ProgressiveJpegDecodesToItsBaselinesPixels) {
    // jpegtran -progressive of rgb8x6.jpg: the same coefficients, so the same pixels (no block
    // smoothing), and the same as the baseline file.
    const Result<MipLevel> progressive =
        decode(read_bytes(kFuzzData + "corpus/image/rgb8x6_progressive.jpg"));
    const Result<MipLevel> baseline = decode(read_bytes(kFuzzData + "corpus/image/rgb8x6.jpg"));
    ASSERT_TRUE(progressive) << progressive.error().what;
    ASSERT_TRUE(baseline) << baseline.error().what;
    EXPECT_EQ(progressive->width, 8u);
    EXPECT_EQ(progressive->height, 6u);
    EXPECT_EQ(progressive->rgba, baseline->rgba);
}

TEST(AppearTextures, ImageSizeIsCheckedFromTheHeaderBeforeDecoding) {
    // huge_header.png claims 60000² in 68 bytes: refused from IHDR, nothing allocated for it.
    const Result<MipLevel> huge = decode(read_bytes(kFuzzData + "corpus/image/huge_header.png"));
    ASSERT_FALSE(huge);
    EXPECT_EQ(huge.error().what,
              "the image is 60000x60000, more than the 16384 pixels a side orreryc allows");
    // bmp_zero_width.bmp: stb_image would return pixels for it; it has none.
    const Result<MipLevel> empty =
        decode(read_bytes(kFuzzData + "regressions/image/bmp_zero_width.bmp"));
    ASSERT_FALSE(empty);
    EXPECT_EQ(empty.error().what, "the image is 0x1283: it has no pixels");
    // A caller's own pixel bound (the fuzzer's) is checked the same way.
    const std::string ring = read_bytes(kFuzzData + "corpus/image/ring.png");
    const Result<CookedTexture> bounded =
        cook_texture_from_memory(reinterpret_cast<const uint8_t*>(ring.data()), ring.size(), 1000);
    ASSERT_FALSE(bounded);
    EXPECT_EQ(bounded.error().what, "the image is 256x4, more than the 1000 pixels asked for");
    // A top-down BMP (its header's height negative) is within bounds and decodes.
    const Result<MipLevel> topdown =
        decode(read_bytes(kFuzzData + "corpus/image/rgba5x3_topdown.bmp"));
    ASSERT_TRUE(topdown) << topdown.error().what;
    EXPECT_EQ(topdown->height, 3u);
}

TEST(AppearTextures, FormerlyOpenStbFindingsDecodeOrAreRefused) {
    // Inputs on which stb_image v2.27 shifted by 33 and passed a null pointer to memcpy (UBSan):
    // libjpeg-turbo decodes the corrupt scan as far as it goes, libpng refuses the bad CRC.
    const Result<MipLevel> jpeg =
        decode(read_bytes(kFuzzData + "regressions/image/stb_jpeg_code_bits_shift_33.jpg"));
    ASSERT_TRUE(jpeg) << jpeg.error().what;
    EXPECT_EQ(jpeg->rgba.size(), size_t(jpeg->width) * jpeg->height * 4);
    const Result<MipLevel> png =
        decode(read_bytes(kFuzzData + "regressions/image/stb_png_memcpy_null_zero_length.png"));
    ASSERT_FALSE(png);
    EXPECT_EQ(png.error().what, "cannot decode the image: IHDR: CRC error");
}

// ---- PNG and JPEG variants, written with libpng and libjpeg ---------------------------------

void append_png_bytes(png_structp png, png_bytep data, size_t size) {
    auto* out = static_cast<std::string*>(png_get_io_ptr(png));
    out->append(reinterpret_cast<const char*>(data), size);
}
void flush_png(png_structp) {}

// A PNG of `width`×`height` in colour type `type` and `depth` bits, rows given packed as the
// format stores them; `palette` and `trns` when not empty.
std::string png_of(uint32_t width, uint32_t height, int type, int depth,
                   const std::vector<std::vector<uint8_t>>& rows, bool interlaced = false,
                   const std::vector<png_color>& palette = {},
                   const std::vector<uint8_t>& trns = {}, const png_color_16* key = nullptr) {
    std::string out;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png_create_info_struct(png);
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return "";
    }
    png_set_write_fn(png, &out, append_png_bytes, flush_png);
    png_set_IHDR(png, info, width, height, depth, type,
                 interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    if (!palette.empty()) png_set_PLTE(png, info, palette.data(), int(palette.size()));
    if (!trns.empty() || key)
        png_set_tRNS(png, info, trns.empty() ? nullptr : trns.data(), int(trns.size()), key);
    png_write_info(png, info);
    std::vector<png_bytep> pointers;
    for (const auto& row : rows)
        pointers.push_back(const_cast<png_bytep>(row.data()));
    png_write_image(png, pointers.data());
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    return out;
}

std::vector<uint8_t> pixel_at(const MipLevel& image, uint32_t x, uint32_t y) {
    const uint8_t* p = &image.rgba[(size_t(y) * image.width + x) * 4];
    return {p[0], p[1], p[2], p[3]};
}

TEST(AppearTextures, EveryPngColourTypeDecodesToRgba8) {
    using V = std::vector<uint8_t>;
    // 16-bit RGB keeps each sample's high byte.
    Result<MipLevel> image =
        decode(png_of(1, 1, PNG_COLOR_TYPE_RGB, 16, {{0xAB, 0xCD, 0x12, 0x34, 0xFF, 0x01}}));
    ASSERT_TRUE(image) << image.error().what;
    EXPECT_EQ(pixel_at(*image, 0, 0), (V{0xAB, 0x12, 0xFF, 255}));
    // 16-bit grey + alpha.
    image = decode(png_of(1, 1, PNG_COLOR_TYPE_GRAY_ALPHA, 16, {{0x80, 0x01, 0x40, 0xFF}}));
    ASSERT_TRUE(image) << image.error().what;
    EXPECT_EQ(pixel_at(*image, 0, 0), (V{0x80, 0x80, 0x80, 0x40}));
    // 8-bit grey + alpha.
    image = decode(png_of(2, 1, PNG_COLOR_TYPE_GRAY_ALPHA, 8, {{10, 20, 30, 40}}));
    ASSERT_TRUE(image) << image.error().what;
    EXPECT_EQ(pixel_at(*image, 1, 0), (V{30, 30, 30, 40}));
    // 2-bit grey scales to 0..255: 0, 1, 2, 3 are 0, 0x55, 0xAA, 0xFF.
    image = decode(png_of(4, 1, PNG_COLOR_TYPE_GRAY, 2, {{0x1B}}));
    ASSERT_TRUE(image) << image.error().what;
    EXPECT_EQ(pixel_at(*image, 1, 0), (V{0x55, 0x55, 0x55, 255}));
    EXPECT_EQ(pixel_at(*image, 3, 0), (V{0xFF, 0xFF, 0xFF, 255}));
    // A 4-bit palette with tRNS: the second entry half transparent, the third without alpha.
    image = decode(png_of(3, 1, PNG_COLOR_TYPE_PALETTE, 4, {{0x01, 0x20}}, false,
                          {{1, 2, 3}, {40, 50, 60}, {7, 8, 9}}, {255, 128}));
    ASSERT_TRUE(image) << image.error().what;
    EXPECT_EQ(pixel_at(*image, 0, 0), (V{1, 2, 3, 255}));
    EXPECT_EQ(pixel_at(*image, 1, 0), (V{40, 50, 60, 128}));
    EXPECT_EQ(pixel_at(*image, 2, 0), (V{7, 8, 9, 255}));
    // An RGB colour key: that colour transparent, every other opaque.
    const png_color_16 key{0, 5, 6, 7, 0};
    image = decode(png_of(2, 1, PNG_COLOR_TYPE_RGB, 8, {{5, 6, 7, 5, 6, 8}}, false, {}, {}, &key));
    ASSERT_TRUE(image) << image.error().what;
    EXPECT_EQ(pixel_at(*image, 0, 0), (V{5, 6, 7, 0}));
    EXPECT_EQ(pixel_at(*image, 1, 0), (V{5, 6, 8, 255}));
}

TEST(AppearTextures, InterlacedPngDecodesToTheSamePixels) {
    std::vector<std::vector<uint8_t>> rows(11);
    for (uint32_t y = 0; y < 11; ++y)
        for (uint32_t x = 0; x < 13; ++x)
            rows[y].insert(rows[y].end(),
                           {uint8_t(17 * x), uint8_t(29 * y), uint8_t(x * y), uint8_t(255 - x)});
    const Result<MipLevel> plain = decode(png_of(13, 11, PNG_COLOR_TYPE_RGBA, 8, rows));
    const Result<MipLevel> adam7 = decode(png_of(13, 11, PNG_COLOR_TYPE_RGBA, 8, rows, true));
    ASSERT_TRUE(plain) << plain.error().what;
    ASSERT_TRUE(adam7) << adam7.error().what;
    EXPECT_EQ(plain->rgba, adam7->rgba);
    EXPECT_EQ(pixel_at(*adam7, 12, 10), (std::vector<uint8_t>{204, 34, 120, 243}));
}

// A flat `width`×`height` JPEG of one colour in `space` (JCS_GRAYSCALE: 1 sample, JCS_CMYK: 4),
// at quality 100 so that flat blocks come back exact.
std::string jpeg_of(J_COLOR_SPACE space, int components, const std::vector<uint8_t>& sample,
                    uint32_t width = 16, uint32_t height = 16) {
    jpeg_compress_struct cinfo{};
    jpeg_error_mgr errors{};
    cinfo.err = jpeg_std_error(&errors);
    jpeg_create_compress(&cinfo);
    unsigned char* buffer = nullptr;
    unsigned long size = 0;
    jpeg_mem_dest(&cinfo, &buffer, &size);
    cinfo.image_width = width;
    cinfo.image_height = height;
    cinfo.input_components = components;
    cinfo.in_color_space = space;
    jpeg_set_defaults(&cinfo);
    jpeg_set_quality(&cinfo, 100, TRUE);
    jpeg_start_compress(&cinfo, TRUE);
    std::vector<uint8_t> row;
    for (uint32_t x = 0; x < width; ++x)
        row.insert(row.end(), sample.begin(), sample.end());
    while (cinfo.next_scanline < height) {
        JSAMPROW pointer = row.data();
        jpeg_write_scanlines(&cinfo, &pointer, 1);
    }
    jpeg_finish_compress(&cinfo);
    jpeg_destroy_compress(&cinfo);
    std::string out(reinterpret_cast<const char*>(buffer), size);
    free(buffer);
    return out;
}

TEST(AppearTextures, GreyAndCmykJpegsDecodeToRgba8) {
    Result<MipLevel> image = decode(jpeg_of(JCS_GRAYSCALE, 1, {90}));
    ASSERT_TRUE(image) << image.error().what;
    EXPECT_EQ(pixel_at(*image, 5, 5), (std::vector<uint8_t>{90, 90, 90, 255}));
    // Adobe's CMYK as stored (inverted): each channel times K / 255, as stb_image did.
    image = decode(jpeg_of(JCS_CMYK, 4, {200, 100, 0, 128}));
    ASSERT_TRUE(image) << image.error().what;
    const std::vector<uint8_t> rgba = pixel_at(*image, 5, 5);
    EXPECT_NEAR(rgba[0], 100, 1); // 200 · 128 / 255
    EXPECT_NEAR(rgba[1], 50, 1);
    EXPECT_NEAR(rgba[2], 0, 1);
    EXPECT_EQ(rgba[3], 255);
}

// ---- materials, batches, lights -------------------------------------------------------------

TEST(AppearMaterials, StoredOncePerDistinctValue) {
    const std::string dir = scene_dir("materials");
    save_png(dir + "/t.png", gradient(2, 2));
    const std::string blue = "<color><diffuse R=\"51\" G=\"102\" B=\"153\" /></color>";
    const std::string red_glow = "<color><diffuse R=\"0\" G=\"0\" B=\"0\" />"
                                 "<emissive R=\"255\" G=\"0\" B=\"0\" />"
                                 "<specular R=\"255\" G=\"255\" B=\"255\" />"
                                 "<shininess value=\"64\" /></color>";
    std::unique_ptr<Compiled> c =
        compile_in(dir, world(model_xml("sphere_1_8_8.3d", blue) +         // line 5
                                  model_xml("box_1_1.3d", blue) +          // 6
                                  model_xml("cone_1_1_8_1.3d", red_glow) + // 7
                                  model_xml("plane_1_1.3d", "") +          // 8: the default
                                  model_xml("plane_2_1.3d", "") +          // 9
                                  model_xml("plane_3_1.3d", blue + texture_xml("t.png")), // 10
                              kOneLight));
    ASSERT_COMPILED(c);
    const fb::Scene& scene = c->scene();
    ASSERT_EQ(scene.materials()->size(), 4u);
    std::vector<uint32_t> material_of_line(11, 99);
    for (const fb::Draw* d : *scene.draws())
        material_of_line.at(d->source_line()) = d->material();
    EXPECT_EQ(material_of_line[5], material_of_line[6]);
    EXPECT_EQ(material_of_line[8], material_of_line[9]);
    EXPECT_NE(material_of_line[5], material_of_line[7]);
    EXPECT_NE(material_of_line[5], material_of_line[10]) << "a texture makes it another";

    const fb::Material& b = *scene.materials()->Get(material_of_line[5]);
    EXPECT_FLOAT_EQ(b.diffuse().x(), 0.2f);
    EXPECT_FLOAT_EQ(b.diffuse().y(), 0.4f);
    EXPECT_FLOAT_EQ(b.diffuse().z(), 0.6f);
    EXPECT_FLOAT_EQ(b.diffuse().w(), 1.0f);
    EXPECT_FLOAT_EQ(b.ambient().x(), 50 / 255.0f);
    EXPECT_EQ(b.texture(), -1);
    const fb::Material& g = *scene.materials()->Get(material_of_line[7]);
    EXPECT_FLOAT_EQ(g.emissive().x(), 1.0f);
    EXPECT_FLOAT_EQ(g.emissive().y(), 0.0f);
    EXPECT_FLOAT_EQ(g.specular().z(), 1.0f);
    EXPECT_FLOAT_EQ(g.shininess(), 64.0f);
    EXPECT_FLOAT_EQ(g.diffuse().x(), 0.0f);
    const fb::Material& d = *scene.materials()->Get(material_of_line[8]);
    EXPECT_FLOAT_EQ(d.diffuse().x(), 200 / 255.0f);
    EXPECT_FLOAT_EQ(d.ambient().y(), 50 / 255.0f);
    EXPECT_FLOAT_EQ(d.specular().x(), 0.0f);
    EXPECT_FLOAT_EQ(d.emissive().x(), 0.0f);
    EXPECT_FLOAT_EQ(d.shininess(), 0.0f);
    const fb::Material& t = *scene.materials()->Get(material_of_line[10]);
    EXPECT_EQ(t.texture(), 0);
    EXPECT_FLOAT_EQ(t.diffuse().z(), 0.6f);
}

TEST(AppearBatches, LitWithLightsOneBatchPerTexture) {
    const std::string dir = scene_dir("batches");
    save_png(dir + "/a.png", gradient(2, 2));
    save_png(dir + "/b.png", gradient(4, 4));
    const std::string models = model_xml("sphere_1_8_8.3d", texture_xml("a.png")) +
                               model_xml("box_1_1.3d", texture_xml("b.png")) +
                               model_xml("cone_1_1_8_1.3d", "") +
                               model_xml("plane_1_1.3d", texture_xml("a.png")) +
                               model_xml("plane_2_1.3d", "<color><diffuse R=\"1\" G=\"2\" "
                                                         "B=\"3\"/></color>" +
                                                             texture_xml("a.png"));
    std::unique_ptr<Compiled> lit = compile_in(dir, world(models, kOneLight));
    ASSERT_COMPILED(lit);
    const fb::Scene& scene = lit->scene();
    ASSERT_EQ(scene.textures()->size(), 2u);
    ASSERT_EQ(scene.batches()->size(), 3u) << "untextured, a.png, b.png";
    std::vector<int> textures;
    uint32_t next = 0;
    for (const fb::Batch* b : *scene.batches()) {
        EXPECT_EQ(b->pipeline(), fb::Pipeline::Lit);
        EXPECT_EQ(b->first_command(), next) << "batches cover the commands in order";
        next += b->command_count();
        textures.push_back(b->texture());
        // Every draw of the batch has a material with the batch's texture.
        for (uint32_t k = b->first_command(); k < b->first_command() + b->command_count(); ++k)
            EXPECT_EQ(scene.materials()->Get(scene.draws()->Get(k)->material())->texture(),
                      b->texture());
    }
    EXPECT_EQ(next, 5u);
    std::sort(textures.begin(), textures.end());
    EXPECT_EQ(textures, (std::vector<int>{-1, 0, 1}));

    // Without lights: the course's wireframe, one batch and no texture.
    std::unique_ptr<Compiled> wire = compile_in(dir, world(models));
    ASSERT_COMPILED(wire);
    ASSERT_EQ(wire->scene().batches()->size(), 1u);
    EXPECT_EQ(wire->scene().batches()->Get(0)->pipeline(), fb::Pipeline::Wireframe);
    EXPECT_EQ(wire->scene().batches()->Get(0)->texture(), -1);
    EXPECT_EQ(wire->scene().batches()->Get(0)->command_count(), 5u);
}

TEST(AppearLights, StoredWithTypePositionDirectionCutoffAndNode) {
    const std::string dir = scene_dir("lights");
    const std::string xml = R"(<world>
<lights>
    <light type="point" posX="1" posY="2" posZ="3" />
    <light type="directional" dirX="0" dirY="1" dirZ="0" />
    <light type="spotlight" posX="0" posY="10" posZ="0" dirX="0" dirY="-1" dirZ="0" cutoff="25" />
</lights>
<group>
    <transform><translate x="5" y="0" z="0" /></transform>
    <lights><light type="point" posX="1" posY="0" posZ="0" /></lights>
    <models><model file="sphere_1_8_8.3d" /></models>
</group>
<group> <!-- moving -->
    <transform><rotate time="4" x="0" y="1" z="0" /></transform>
    <lights><light type="spot" posX="2" posY="0" posZ="0" dirX="1" dirY="0" dirZ="0" cutoff="15" /></lights>
    <models><model file="box_1_1.3d" /></models>
</group>
</world>
)";
    std::unique_ptr<Compiled> c = compile_in(dir, xml);
    ASSERT_COMPILED(c);
    const fb::Scene& scene = c->scene();
    ASSERT_EQ(scene.lights()->size(), 5u);
    auto pos = [](const fb::Light* l) {
        return glm::vec3(l->position().x(), l->position().y(), l->position().z());
    };
    auto dir_of = [](const fb::Light* l) {
        return glm::vec3(l->direction().x(), l->direction().y(), l->direction().z());
    };
    const fb::Light* point = scene.lights()->Get(0);
    EXPECT_EQ(point->type(), fb::LightType::Point);
    EXPECT_EQ(pos(point), glm::vec3(1, 2, 3));
    EXPECT_EQ(point->node(), -1);
    EXPECT_EQ(point->source_line(), 3u);
    const fb::Light* directional = scene.lights()->Get(1);
    EXPECT_EQ(directional->type(), fb::LightType::Directional);
    EXPECT_EQ(dir_of(directional), glm::vec3(0, 1, 0));
    const fb::Light* spot = scene.lights()->Get(2);
    EXPECT_EQ(spot->type(), fb::LightType::Spot);
    EXPECT_EQ(pos(spot), glm::vec3(0, 10, 0));
    EXPECT_EQ(dir_of(spot), glm::vec3(0, -1, 0));
    EXPECT_FLOAT_EQ(spot->cutoff_degrees(), 25.0f);
    // On a static group: moved into world space.
    const fb::Light* in_static = scene.lights()->Get(3);
    EXPECT_EQ(in_static->node(), -1);
    EXPECT_EQ(pos(in_static), glm::vec3(6, 0, 0));
    // On an animated group: its node, and the position in the node's space.
    const fb::Light* in_moving = scene.lights()->Get(4);
    ASSERT_GE(in_moving->node(), 0);
    const int moving_line =
        1 + static_cast<int>(std::count(xml.begin(), xml.begin() + xml.find("<!-- moving"), '\n'));
    EXPECT_EQ(scene.nodes()->Get(in_moving->node())->source_line(), uint32_t(moving_line));
    EXPECT_GT(scene.nodes()->Get(in_moving->node())->op_count(), 0u);
    EXPECT_EQ(pos(in_moving), glm::vec3(2, 0, 0));
    EXPECT_EQ(dir_of(in_moving), glm::vec3(1, 0, 0));
    EXPECT_FLOAT_EQ(in_moving->cutoff_degrees(), 15.0f);
    EXPECT_EQ(in_moving->type(), fb::LightType::Spot);
}

// ---- headless renders -----------------------------------------------------------------------

class AppearRender : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        Result<std::unique_ptr<HeadlessContext>> context = test::make_test_context();
        error_ = new std::string(context ? "" : context.error().what);
        if (context) context_ = context->release();
    }
    static void TearDownTestSuite() {
        delete context_;
        context_ = nullptr;
        delete error_;
        error_ = nullptr;
    }
    void SetUp() override {
        ASSERT_NE(context_, nullptr) << "no headless context: " << *error_;
        if (GlDebugLog* log = context_->debug_log()) log->take_errors(); // an earlier test's
    }
    void TearDown() override {
        if (context_) test::expect_no_gl_errors(*context_);
        if (!HasFailure()) return;
        const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
        for (size_t i = 0; i < images_.size(); ++i) {
            const std::string path = tmp_path("appear_" + name + "_" + std::to_string(i) + ".png");
            if (write_png(path, images_[i])) std::cout << "  rendered " << path << "\n";
        }
    }

    // Compiles and renders at `width`×`height` from the scene's camera.
    std::optional<Image> render(const std::string& name, const std::string& xml, int width,
                                int height, Shading shading = Shading::Fragment) {
        compiled_ = compile_in(scene_dir(name), xml);
        if (compiled_->diagnostics.has_errors() || !compiled_->blob) {
            ADD_FAILURE() << name << " does not compile:\n" << compiled_->diagnostics.to_string();
            return std::nullopt;
        }
        RenderRequest request;
        request.width = width;
        request.height = height;
        request.shading = shading;
        Result<RenderResult> result = render_image(compiled_->view(), request);
        if (!result) {
            ADD_FAILURE() << name << ": " << result.error().what;
            return std::nullopt;
        }
        images_.push_back(result->image);
        return result->image;
    }

    // Where world point `p` lands in the image (x right, y down), computed from the blob's
    // camera with glm::project.
    glm::ivec2 pixel_of(glm::vec3 p, int width, int height) const {
        const fb::Camera& c = *compiled_->scene().camera();
        const glm::vec3 eye(c.position().x(), c.position().y(), c.position().z());
        const glm::vec3 target(c.look_at().x(), c.look_at().y(), c.look_at().z());
        const glm::vec3 up(c.up().x(), c.up().y(), c.up().z());
        const glm::mat4 view = glm::lookAt(eye, target, up);
        const glm::mat4 projection = glm::perspective(
            glm::radians(c.fov_y_degrees()), float(width) / float(height), c.near(), c.far());
        const glm::vec3 window = glm::project(p, view, projection, glm::vec4(0, 0, width, height));
        return {static_cast<int>(std::floor(window.x)),
                static_cast<int>(std::floor(float(height) - window.y))};
    }

    static HeadlessContext* context_;
    static std::string* error_;
    std::unique_ptr<Compiled> compiled_;
    std::vector<Image> images_;
};

HeadlessContext* AppearRender::context_ = nullptr;
std::string* AppearRender::error_ = nullptr;

std::string camera_xml(glm::vec3 position, glm::vec3 up, float fov = 60.0f) {
    std::ostringstream out;
    out << "<camera>\n<position x=\"" << position.x << "\" y=\"" << position.y << "\" z=\""
        << position.z << "\" />\n<lookAt x=\"0\" y=\"0\" z=\"0\" />\n<up x=\"" << up.x << "\" y=\""
        << up.y << "\" z=\"" << up.z << "\" />\n<projection fov=\"" << fov
        << "\" near=\"1\" far=\"1000\" />\n</camera>\n";
    return out.str();
}

std::string lit_world(const std::string& camera, const std::string& lights,
                      const std::string& models) {
    return "<world>\n" + camera + "<lights>\n" + lights + "</lights>\n<group>\n<models>\n" +
           models + "</models>\n</group>\n</world>\n";
}

Rgba pixel(const Image& image, glm::ivec2 at) {
    const uint8_t* p = image.pixel(at.x, at.y);
    return {p[0], p[1], p[2], p[3]};
}

::testing::AssertionResult about(Rgba got, int r, int g, int b, int tolerance) {
    if (std::abs(got.r - r) <= tolerance && std::abs(got.g - g) <= tolerance &&
        std::abs(got.b - b) <= tolerance)
        return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure()
           << str(got) << " is not (" << r << ", " << g << ", " << b << ") within " << tolerance;
}

// Looking straight down at the origin with −Z at the top of the image and +X to the right.
const glm::vec3 kAbove(0.0f, 10.0f, 0.0f);
const glm::vec3 kNorthUp(0.0f, 0.0f, -1.0f);

TEST_F(AppearRender, EmissiveOnlyIsPureEmissive) {
    for (Shading shading : {Shading::Vertex, Shading::Fragment}) {
        const std::string xml = lit_world(
            camera_xml({0, 0, 5}, {0, 1, 0}),
            "<light type=\"point\" posX=\"3\" posY=\"3\" posZ=\"3\" />\n"
            "<light type=\"directional\" dirX=\"0\" dirY=\"0\" dirZ=\"1\" />\n",
            model_xml(
                "sphere_1_16_16.3d",
                "<color><diffuse R=\"0\" G=\"0\" B=\"0\" /><ambient R=\"0\" G=\"0\" B=\"0\" />"
                "<emissive R=\"255\" G=\"0\" B=\"0\" /></color>"));
        std::optional<Image> image = render("emissive", xml, 128, 128, shading);
        ASSERT_TRUE(image);
        const glm::ivec2 centre = pixel_of({0, 0, 0}, 128, 128);
        EXPECT_EQ(centre, glm::ivec2(64, 64));
        EXPECT_TRUE(about(pixel(*image, centre), 255, 0, 0, 0)) << "the object's centre";
        EXPECT_TRUE(about(pixel(*image, {2, 2}), 0, 0, 0, 0)) << "the background";
    }
}

const std::string kPlane =
    "<model file=\"plane_20_4.3d\"><color><diffuse R=\"200\" G=\"200\" B=\"200\" />"
    "<ambient R=\"0\" G=\"0\" B=\"0\" /></color></model>\n";

TEST_F(AppearRender, DirectionalLightFromAbove) {
    std::optional<Image> image = render(
        "overhead",
        lit_world(camera_xml(kAbove, kNorthUp),
                  "<light type=\"directional\" dirX=\"0\" dirY=\"1\" dirZ=\"0\" />\n", kPlane),
        128, 128);
    ASSERT_TRUE(image);
    // N·L = 1: diffuse 200.
    EXPECT_TRUE(about(pixel(*image, pixel_of({0, 0, 0}, 128, 128)), 200, 200, 200, 2));
    EXPECT_TRUE(about(pixel(*image, pixel_of({3, 0, -2}, 128, 128)), 200, 200, 200, 2));
}

TEST_F(AppearRender, DirectionalLightAtSixtyDegrees) {
    const double s = std::sin(60.0 * M_PI / 180.0), c = std::cos(60.0 * M_PI / 180.0);
    std::ostringstream light;
    light.precision(9);
    light << "<light type=\"directional\" dirX=\"" << s << "\" dirY=\"" << c
          << "\" dirZ=\"0\" />\n";
    for (Shading shading : {Shading::Vertex, Shading::Fragment}) {
        std::optional<Image> image =
            render("sixty", lit_world(camera_xml(kAbove, kNorthUp), light.str(), kPlane), 128, 128,
                   shading);
        ASSERT_TRUE(image);
        // N·L = cos 60° = 0.5: half of 200.
        EXPECT_TRUE(about(pixel(*image, pixel_of({0, 0, 0}, 128, 128)), 100, 100, 100, 2));
    }
}

TEST_F(AppearRender, SpotLightLightsADiscOfRadiusHTanCutoff) {
    const float h = 5.0f;
    const float radius = h * std::tan(20.0f * float(M_PI) / 180.0f); // 1.82
    std::optional<Image> image = render(
        "spot",
        lit_world(camera_xml(kAbove, kNorthUp),
                  "<light type=\"spot\" posX=\"0\" posY=\"5\" posZ=\"0\" dirX=\"0\" dirY=\"-1\" "
                  "dirZ=\"0\" cutoff=\"20\" />\n",
                  kPlane),
        256, 256);
    ASSERT_TRUE(image);
    for (const glm::vec3 direction : {glm::vec3(1, 0, 0), glm::vec3(-1, 0, 0), glm::vec3(0, 0, 1),
                                      glm::vec3(0, 0, -1), glm::normalize(glm::vec3(1, 0, 1))}) {
        // Inside the disc: lit with N·L = cos of the angle from the vertical.
        const glm::vec3 inside = 0.85f * radius * direction;
        const float cos_inside = h / glm::length(glm::vec3(0, h, 0) - inside);
        const int expected = static_cast<int>(std::lround(200 * cos_inside));
        EXPECT_TRUE(
            about(pixel(*image, pixel_of(inside, 256, 256)), expected, expected, expected, 3))
            << "inside at (" << inside.x << ", " << inside.z << ")";
        // Outside the cone: nothing (no ambient, no emission).
        const glm::vec3 outside = 1.15f * radius * direction;
        EXPECT_TRUE(about(pixel(*image, pixel_of(outside, 256, 256)), 0, 0, 0, 0))
            << "outside at (" << outside.x << ", " << outside.z << ")";
    }
    // The centre, under the light.
    EXPECT_TRUE(about(pixel(*image, pixel_of({0, 0, 0}, 256, 256)), 200, 200, 200, 2));
}

TEST_F(AppearRender, TextureQuadrantsOnThePlane) {
    // The image: red top-left, green top-right, blue bottom-left, yellow bottom-right.
    const Picture quad =
        picture(2, 2, {{255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255}, {255, 255, 0, 255}});
    const std::string name = "quadrants";
    const std::string dir = scene_dir(name);
    // Emissive white, nothing else: the lit colour is (1, 1, 1) and the texture shows as it is.
    const std::string xml = lit_world(
        camera_xml({0, 6, 0}, kNorthUp),
        "<light type=\"directional\" dirX=\"0\" dirY=\"1\" dirZ=\"0\" />\n",
        model_xml("plane_4_1.3d",
                  texture_xml("quad.png") +
                      "<color><diffuse R=\"0\" G=\"0\" B=\"0\" /><ambient R=\"0\" G=\"0\" "
                      "B=\"0\" /><emissive R=\"255\" G=\"255\" B=\"255\" /></color>"));
    save_png(dir + "/quad.png", quad);
    compiled_ = compile_in(dir, xml);
    ASSERT_COMPILED(compiled_);
    RenderRequest request;
    request.width = 200;
    request.height = 200;
    request.shading = Shading::Fragment;
    Result<RenderResult> result = render_image(compiled_->view(), request);
    ASSERT_TRUE(result) << result.error().what;
    images_.push_back(result->image);
    const Image& image = result->image;
    // The plane spans ±2 in X and Z; u runs along +X, v along −Z, so the image lies upright
    // seen from above with −Z at the top.
    struct Quadrant {
        glm::vec3 at;
        Rgba colour;
        const char* name;
    };
    const Quadrant quadrants[] = {
        {{-1, 0, -1}, {255, 0, 0, 255}, "top-left (−X, −Z)"},
        {{1, 0, -1}, {0, 255, 0, 255}, "top-right (+X, −Z)"},
        {{-1, 0, 1}, {0, 0, 255, 255}, "bottom-left (−X, +Z)"},
        {{1, 0, 1}, {255, 255, 0, 255}, "bottom-right (+X, +Z)"},
    };
    for (const Quadrant& q : quadrants) {
        const glm::ivec2 at = pixel_of(q.at, 200, 200);
        EXPECT_EQ(at.x < 100, q.at.x < 0) << q.name << " is on that side of the image";
        EXPECT_EQ(at.y < 100, q.at.z < 0) << q.name;
        // The texel's centre, magnified ~58 times with linear filtering: a pixel off it by a
        // fraction mixes in a few percent of the neighbours.
        EXPECT_TRUE(about(pixel(image, at), q.colour.r, q.colour.g, q.colour.b, 8)) << q.name;
    }
}

TEST_F(AppearRender, ForcedColourReplacesTheTexture) {
    const Picture quad =
        picture(2, 2, {{255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255}, {255, 255, 0, 255}});
    const std::string material = "<diffuse R=\"200\" G=\"120\" B=\"40\" /><ambient R=\"30\" "
                                 "G=\"30\" B=\"30\" /></color>";
    const std::string light = "<light type=\"directional\" dirX=\"0\" dirY=\"1\" dirZ=\"1\" />\n";
    const std::string camera = camera_xml({0, 6, 0}, kNorthUp);
    std::map<std::string, Image> images;
    for (const std::string name : {"plain", "forced", "textured"}) {
        const std::string dir = scene_dir("force_" + name);
        save_png(dir + "/quad.png", quad);
        const std::string inside =
            name == "plain"    ? "<color>" + material
            : name == "forced" ? texture_xml("quad.png") + "<color force=\"true\">" + material
                               : texture_xml("quad.png") + "<color>" + material;
        compiled_ = compile_in(dir, lit_world(camera, light, model_xml("plane_4_1.3d", inside)));
        ASSERT_COMPILED(compiled_);
        EXPECT_EQ(compiled_->diagnostics.to_string().find("warning"), std::string::npos)
            << compiled_->diagnostics.to_string();
        RenderRequest request;
        request.width = 96;
        request.height = 96;
        Result<RenderResult> result = render_image(compiled_->view(), request);
        ASSERT_TRUE(result) << result.error().what;
        images_.push_back(result->image);
        images[name] = result->image;
    }
    EXPECT_TRUE(images["forced"].rgba == images["plain"].rgba)
        << "a forced material draws as the untextured one";
    EXPECT_FALSE(images["textured"].rgba == images["plain"].rgba)
        << "without force the texture shows";
}

} // namespace
} // namespace orrery
