// The web page export (`orrery export BLOB -o scene.html`, export/html_page.h): the page holds
// one glb that decodes back to export_gltf's bytes, the sky's faces laid out for three.js,
// nothing that points outside the file; a scene over the size limit and a blob that does not
// verify are refused (the latter as `orrery view` refuses it), leaving the previous file; the
// same blob gives the same page.
#include "blob/blob.h"
#include "compile.h"
#include "cook/image_decoders.h"
#include "export/html_page.h"
#include "export/page_encoding.h"
#include "export/web_bundle.h"
#include "gltf_test_scenes.h"
#include "test_util.h"

#include <gtest/gtest.h>
#include <stb_image_write.h>
#include <zlib.h>

#include <cstring>
#include <filesystem>
#include <optional>
#include <regex>
#include <string>
#include <vector>

namespace orrery {
namespace {

using test::tmp_path;

const char* const kCamera =
    "<camera><position x=\"10\" y=\"8\" z=\"12\"/><lookAt x=\"0\" y=\"0\" z=\"0\"/>"
    "<up x=\"0\" y=\"1\" z=\"0\"/><projection fov=\"60\" near=\"1\" far=\"100\"/></camera>";

const std::string kLit = std::string("<world><window width=\"320\" height=\"200\"/>") + kCamera +
                         R"(
<lights><light type="point" posX="0" posY="5" posZ="5"/></lights>
<group>
  <transform><rotate time="4" x="0" y="1" z="0"/></transform>
  <models><model file="sphere_1_10_8.3d"><color><diffuse R="200" G="100" B="50"/></color></model></models>
  <group><transform><translate x="3" y="0" z="0"/></transform><models><model file="box_1_2.3d"/></models></group>
</group>
</world>)";

// A test bundle: the page's own code is not what these tests check (tests/web/ runs it).
const WebBundle kBundle{"console.log('page');", "body { margin: 0; }"};

// The text of <script id="ID" ...>TEXT</script>, and its opening tag.
struct Script {
    std::string tag, text;
};

std::vector<Script> scripts_with_id(const std::string& page, const std::string& id) {
    std::vector<Script> out;
    const std::string open = "<script id=\"" + id + "\"";
    for (size_t at = page.find(open); at != std::string::npos; at = page.find(open, at + 1)) {
        const size_t body = page.find('>', at) + 1;
        const size_t end = page.find("</script>", body);
        out.push_back({page.substr(at, body - at), page.substr(body, end - body)});
    }
    return out;
}

std::vector<uint8_t> unbase64(const std::string& text) {
    std::vector<uint8_t> out;
    uint32_t bits = 0;
    int count = 0;
    for (const char c : text) {
        const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
        const char* at = c ? std::strchr(digits, c) : nullptr;
        if (!at) continue; // '=' padding
        bits = bits << 6 | uint32_t(at - digits);
        count += 6;
        if (count >= 8) {
            count -= 8;
            out.push_back(uint8_t(bits >> count));
        }
    }
    return out;
}

std::vector<uint8_t> gunzip(const std::vector<uint8_t>& bytes) {
    z_stream z{};
    EXPECT_EQ(inflateInit2(&z, 15 + 16), Z_OK);
    std::vector<uint8_t> out(64 << 20);
    z.next_in = const_cast<Bytef*>(bytes.data());
    z.avail_in = uInt(bytes.size());
    z.next_out = out.data();
    z.avail_out = uInt(out.size());
    EXPECT_EQ(inflate(&z, Z_FINISH), Z_STREAM_END);
    out.resize(z.total_out);
    inflateEnd(&z);
    return out;
}

std::string page_text(const HtmlPage& page) {
    return std::string(page.html.begin(), page.html.end());
}

std::vector<uint8_t> reference_glb(const Blob& blob) {
    GltfExportOptions options;
    options.compress_mesh = true;
    Result<GltfExport> out = export_gltf(blob.view, options, GltfContainer::Binary, "");
    EXPECT_TRUE(out) << out.error().what;
    return out ? out->json_or_glb : std::vector<uint8_t>();
}

TEST(HtmlPage, HoldsOneGlbThatDecodesToExportGltfsBytes) {
    std::optional<Blob> blob = test::compile_blob("html_lit", kLit);
    ASSERT_TRUE(blob);
    const std::vector<uint8_t> glb = reference_glb(*blob);
    ASSERT_GT(glb.size(), 100u);
    for (const bool zipped : {true, false}) {
        SCOPED_TRACE(zipped ? "gzip+base64" : "base64");
        HtmlPageOptions options;
        options.gzip = zipped;
        Result<HtmlPage> page = make_html_page(blob->view, options, kBundle);
        ASSERT_TRUE(page) << page.error().what;
        const std::vector<Script> glbs = scripts_with_id(page_text(*page), "orrery-glb");
        ASSERT_EQ(glbs.size(), 1u);
        const std::string encoding = zipped ? "gzip+base64" : "base64";
        EXPECT_TRUE(test::contains(glbs[0].tag, "type=\"application/octet-stream\""));
        EXPECT_TRUE(test::contains(glbs[0].tag, "data-encoding=\"" + encoding + "\""));
        const std::vector<uint8_t> bytes = unbase64(glbs[0].text);
        EXPECT_EQ(zipped ? gunzip(bytes) : bytes, glb);
        EXPECT_EQ(page->glb_bytes, glb.size());
        EXPECT_EQ(page->html.size(), page->embedded_bytes + page->code_bytes);
    }
}

TEST(HtmlPage, CarriesTheWindowTheCanvasAndTheBundleInline) {
    std::optional<Blob> blob = test::compile_blob("html_lit", kLit);
    ASSERT_TRUE(blob);
    HtmlPageOptions options;
    options.title = "a <scene> & more";
    Result<HtmlPage> page = make_html_page(blob->view, options, kBundle);
    ASSERT_TRUE(page) << page.error().what;
    const std::string html = page_text(*page);
    EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
    EXPECT_TRUE(test::contains(html, "<meta charset=\"utf-8\">"));
    EXPECT_TRUE(test::contains(html, "<link rel=\"icon\" href=\"data:,\">"))
        << "no favicon request";
    EXPECT_TRUE(test::contains(html, "<title>a &lt;scene&gt; &amp; more</title>"));
    EXPECT_TRUE(test::contains(html, "<canvas id=\"orrery-canvas\">"));
    EXPECT_TRUE(test::contains(html, "<div id=\"orrery-ui\">"));
    EXPECT_TRUE(test::contains(html, "<script>\nconsole.log('page');</script>"));
    EXPECT_TRUE(test::contains(html, "<style>\nbody { margin: 0; }</style>"));
    const std::vector<Script> scene = scripts_with_id(html, "orrery-scene");
    ASSERT_EQ(scene.size(), 1u);
    EXPECT_EQ(scene[0].text, "{\"width\":320,\"height\":200}");
    const std::vector<Script> sky = scripts_with_id(html, "orrery-sky");
    ASSERT_EQ(sky.size(), 1u);
    EXPECT_EQ(sky[0].text, "null") << "no <skybox>";
}

// Six 16x16 faces, each its own colour with a white marker in its four left columns.
std::string write_sky_faces() {
    const char* names[6] = {"right", "left", "top", "bottom", "front", "back"};
    for (int f = 0; f < 6; ++f) {
        std::vector<uint8_t> rgba(16 * 16 * 4);
        for (int i = 0; i < 16 * 16; ++i) {
            const bool marker = i % 16 < 4;
            rgba[i * 4 + 0] = marker ? 255 : uint8_t(40 * f);
            rgba[i * 4 + 1] = marker ? 255 : uint8_t(100 + f);
            rgba[i * 4 + 2] = marker ? 255 : uint8_t(i / 16 * 10); // rows differ
            rgba[i * 4 + 3] = 255;
        }
        stbi_write_png(tmp_path(std::string("html_sky_") + names[f] + ".png").c_str(), 16, 16, 4,
                       rgba.data(), 16 * 4);
    }
    return R"(<skybox right="html_sky_right.png" left="html_sky_left.png" top="html_sky_top.png" )"
           R"(bottom="html_sky_bottom.png" front="html_sky_front.png" back="html_sky_back.png"/>)";
}

TEST(HtmlPage, SkyFacesAreMirroredForThreesCubeTexture) {
    std::optional<Blob> blob = test::compile_blob("html_sky", std::string("<world>") + kCamera +
                                                                  write_sky_faces() + "</world>");
    ASSERT_TRUE(blob);
    ASSERT_TRUE(blob->scene->skybox());
    Result<HtmlPage> page = make_html_page(blob->view, {}, kBundle);
    ASSERT_TRUE(page) << page.error().what;
    const std::vector<Script> sky = scripts_with_id(page_text(*page), "orrery-sky");
    ASSERT_EQ(sky.size(), 1u);
    const std::string prefix = "{\"faces\":[";
    ASSERT_EQ(sky[0].text.rfind(prefix, 0), 0u);
    const std::string list = sky[0].text.substr(prefix.size());
    const std::regex face("\"([A-Za-z0-9+/=]+)\"");
    std::vector<std::vector<uint8_t>> faces;
    for (auto it = std::sregex_iterator(list.begin(), list.end(), face);
         it != std::sregex_iterator(); ++it)
        faces.push_back(unbase64((*it)[1].str()));
    ASSERT_EQ(faces.size(), 6u);
    // three's face k shows the blob's face kFrom[k] (the x faces swap), mirrored left to right.
    const int from[6] = {1, 0, 2, 3, 4, 5};
    const fb::Skybox& skybox = *blob->scene->skybox();
    for (int k = 0; k < 6; ++k) {
        SCOPED_TRACE("three's face " + std::to_string(k));
        Result<MipLevel> image = decode_png(faces[k].data(), faces[k].size(), 1 << 20);
        ASSERT_TRUE(image) << image.error().what;
        ASSERT_EQ(image->width, 16u);
        ASSERT_EQ(image->height, 16u);
        const auto png = [&](int x, int y, int c) { return image->rgba[(y * 16 + x) * 4 + c]; };
        const fb::TextureLevel& level = *skybox.levels()->Get(from[k] * skybox.level_count());
        const uint8_t* texels = blob->view.texels.data + level.offset();
        for (int y = 0; y < 16; ++y)
            for (int x = 0; x < 16; ++x)
                for (int c = 0; c < 4; ++c)
                    ASSERT_EQ(png(x, y, c), texels[(y * 16 + 15 - x) * 4 + c])
                        << "texel " << x << ", " << y;
        EXPECT_EQ(png(15, 0, 0), 255) << "the marker is on the right";
        EXPECT_EQ(png(8, 0, 1), 100 + from[k]);
    }
    EXPECT_GT(page->sky_bytes, 0u);
}

TEST(HtmlPage, RefusesAScenePastTheLimitNamingBothSizes) {
    std::optional<Blob> blob = test::compile_blob("html_lit", kLit);
    ASSERT_TRUE(blob);
    const size_t glb = reference_glb(*blob).size();
    HtmlPageOptions options;
    options.max_data_bytes = glb - 1;
    Result<HtmlPage> refused = make_html_page(blob->view, options, kBundle);
    ASSERT_FALSE(refused);
    EXPECT_TRUE(test::contains(refused.error().what, "(" + std::to_string(glb) + " bytes)"))
        << refused.error().what;
    EXPECT_TRUE(test::contains(refused.error().what, "(" + std::to_string(glb - 1) + " bytes)"))
        << refused.error().what;
    EXPECT_TRUE(test::contains(refused.error().what, "a web page may hold"));
    options.max_data_bytes = glb;
    EXPECT_TRUE(make_html_page(blob->view, options, kBundle)) << "at the limit is allowed";
    EXPECT_EQ(HtmlPageOptions().max_data_bytes, uint64_t(256) << 20);
    options.max_data_bytes = kMaxPageDataBytes;
    EXPECT_TRUE(make_html_page(blob->view, options, kBundle));
    options.max_data_bytes = 0;
    refused = make_html_page(blob->view, options, kBundle);
    ASSERT_FALSE(refused);
    EXPECT_TRUE(test::contains(refused.error().what, "more than the 0.0 MiB (0 bytes)"));
}

TEST(HtmlPage, TheSameBlobGivesTheSamePage) {
    std::optional<Blob> blob = test::compile_blob("html_lit", kLit);
    ASSERT_TRUE(blob);
    Result<HtmlPage> first = make_html_page(blob->view, {}, kBundle);
    Result<HtmlPage> second = make_html_page(blob->view, {}, kBundle);
    ASSERT_TRUE(first && second);
    EXPECT_EQ(first->html, second->html);
}

TEST(HtmlPage, HtmlEndingsAskForAPage) {
    EXPECT_TRUE(is_html_path("a/scene.html"));
    EXPECT_TRUE(is_html_path("scene.htm"));
    EXPECT_FALSE(is_html_path("scene.glb"));
    EXPECT_FALSE(is_html_path("html"));
    EXPECT_FALSE(is_html_path("scene.html.bak"));
}

TEST(HtmlPage, Base64AsRfc4648) {
    const std::string text = "Many hands make light work.";
    EXPECT_EQ(base64(reinterpret_cast<const uint8_t*>(text.data()), text.size()),
              "TWFueSBoYW5kcyBtYWtlIGxpZ2h0IHdvcmsu");
    const uint8_t bytes[] = {0xFF, 0xEE, 0x01};
    EXPECT_EQ(base64(bytes, 1), "/w==");
    EXPECT_EQ(base64(bytes, 2), "/+4=");
    EXPECT_EQ(base64(bytes, 3), "/+4B");
    EXPECT_EQ(base64(bytes, 0), "");
}

// The orrery program's page, from the command line, with the bundle it was built with.
class HtmlPageCli : public ::testing::Test {
  protected:
    void SetUp() override { ASSERT_TRUE(test::compile_blob("html_lit", kLit)); }
    const std::string orrery = test::bin_path("orrery");
    const std::string blob_path = tmp_path("gltf_html_lit.orb");
};

TEST_F(HtmlPageCli, WritesThePageWithTheBuiltInBundle) {
    if (!built_in_web_bundle()) GTEST_SKIP() << "built with -DORRERY_WEB=OFF";
    const std::string out = tmp_path("html_cli.html");
    std::filesystem::remove(out);
    const test::CommandResult r = test::run(orrery + " export " + blob_path + " -o " + out);
    ASSERT_EQ(r.status, 0) << r.output;
    const std::string html = test::read_text(out);
    const std::optional<WebBundle> bundle = built_in_web_bundle();
    EXPECT_TRUE(test::contains(html, "<script>\n" + std::string(bundle->script) + "</script>"));
    EXPECT_EQ(scripts_with_id(html, "orrery-glb").size(), 1u);
    EXPECT_TRUE(test::contains(html, "<title>gltf_html_lit.orb</title>"));
    const test::CommandResult again = test::run(orrery + " export " + blob_path + " -o " + out);
    ASSERT_EQ(again.status, 0) << again.output;
    EXPECT_EQ(test::read_text(out), html) << "the same blob, the same page";
}

TEST_F(HtmlPageCli, ThePagesOwnCodeStaysUnderOneMegabyte) {
    const std::optional<WebBundle> bundle = built_in_web_bundle();
    if (!bundle) GTEST_SKIP() << "built with -DORRERY_WEB=OFF";
    std::optional<Blob> blob = test::compile_blob("html_lit", kLit);
    ASSERT_TRUE(blob);
    Result<HtmlPage> page = make_html_page(blob->view, {}, *bundle);
    ASSERT_TRUE(page) << page.error().what;
    // Everything but the scene's data: markup, style, three.js and the viewer.
    EXPECT_LT(page->code_bytes, 1000000u);
    EXPECT_GT(page->code_bytes, bundle->script.size());
}

TEST_F(HtmlPageCli, NothingInThePagePointsOutsideIt) {
    if (!built_in_web_bundle()) GTEST_SKIP() << "built with -DORRERY_WEB=OFF";
    const std::string out = tmp_path("html_cli_urls.html");
    ASSERT_EQ(test::run(orrery + " export " + blob_path + " -o " + out).status, 0);
    const std::string html = test::read_text(out);
    // three.js names the XHTML namespace (createElementNS); a namespace is a name, not a fetch.
    const std::regex url("\\b(https?|ftp|wss?)://[^\"'`\\s)]*", std::regex::icase);
    for (auto it = std::sregex_iterator(html.begin(), html.end(), url);
         it != std::sregex_iterator(); ++it)
        EXPECT_EQ(it->str(), "http://www.w3.org/1999/xhtml") << "a URL in the page";
    // Markup or CSS that would load a file: src=, href= (but to a data: URL), url(, @import; a
    // protocol-relative address ("//host.tld/...") anywhere.
    const std::regex loads(
        "(\\bsrc\\s*=|\\bhref\\s*=\\s*\"(?!data:)|url\\(|@import|[\"'`(=]\\s*//[a-z0-9-]+\\.[a-z])",
        std::regex::icase);
    const std::string markup = html.substr(0, html.find("<script>\n"));
    EXPECT_FALSE(std::regex_search(markup, loads)) << "the markup and style load nothing";
    const std::regex host("[\"'`]//[a-z0-9-]+(\\.[a-z0-9-]+)+/", std::regex::icase);
    EXPECT_FALSE(std::regex_search(html, host)) << "no protocol-relative address";
}

TEST_F(HtmlPageCli, ABadBlobGetsViewsMessageAndLeavesThePreviousPage) {
    const std::string junk = tmp_path("html_junk.orb");
    test::write_text(junk, "not a blob at all, not a blob at all");
    const std::string out = tmp_path("html_junk.html");
    test::write_text(out, "the previous page");
    const test::CommandResult page = test::run(orrery + " export " + junk + " -o " + out);
    const test::CommandResult view = test::run(orrery + " view " + junk);
    EXPECT_EQ(page.status, 1) << page.output;
    EXPECT_EQ(view.status, 1) << view.output;
    EXPECT_TRUE(test::contains(page.output, junk + ": error: ")) << page.output;
    EXPECT_EQ(page.output, view.output);
    EXPECT_EQ(test::read_text(out), "the previous page");
}

TEST_F(HtmlPageCli, AnUnwritablePageIsAnErrorNamingIt) {
    const std::string out = tmp_path("html_no_such_dir/scene.html");
    const test::CommandResult r = test::run(orrery + " export " + blob_path + " -o " + out);
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_TRUE(test::contains(r.output, out + ": error: ")) << r.output;
    EXPECT_FALSE(test::file_exists(out));
}

TEST_F(HtmlPageCli, OtherEndingsAreStillBadUsage) {
    const test::CommandResult r =
        test::run(orrery + " export " + blob_path + " -o " + tmp_path("html_x.png"));
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_TRUE(test::contains(r.output, "must end in .glb or .gltf (glTF) or .html (a web page)"))
        << r.output;
}

// An orrery built with -DORRERY_WEB=OFF refuses a page and writes nothing.
TEST(HtmlPageWithoutWeb, SaysThePageIsNotBuiltIn) {
    if (built_in_web_bundle()) GTEST_SKIP() << "built with the web page (ORRERY_WEB=ON)";
    ASSERT_TRUE(test::compile_blob("html_lit", kLit));
    const std::string out = tmp_path("html_off.html");
    std::filesystem::remove(out);
    const test::CommandResult r = test::run(test::bin_path("orrery") + " export " +
                                            tmp_path("gltf_html_lit.orb") + " -o " + out);
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_TRUE(test::contains(r.output, out + ": error: this orrery was built without the web "
                                               "page (-DORRERY_WEB=OFF)"))
        << r.output;
    EXPECT_FALSE(test::file_exists(out));
}

} // namespace
} // namespace orrery
