// The soft spot extension: exponent= (GL's GL_SPOT_EXPONENT) and an outer cutoff (outercutoff=,
// or outtercutoff= as student engines spell it) on a spot <light>. Read with their warnings,
// kept in the blob's light_spots table only when some light has them (other scenes keep their
// bytes), checked by the verifier, shown by `orrery info`, drawn by the lights view and shaded
// per vertex and per fragment.
//
// The pixels expected come from the lighting equation written out here: a spot at height kHeight
// above a floor seen straight from above, the statement's default material (diffuse 200,
// ambient 50 under GL's global ambient 1), so that a floor point at angle θ off the spot's axis
// is 50 + 200 · cos θ (N·L) · cos^E θ · edge(cos θ), and 50 (the ambient only) outside the cone.
#include "blob/blob.h"
#include "gl/debug_lines.h"
#include "gl/lights_view.h"
#include "info/blob_info.h"
#include "render_helpers.h"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

namespace orrery {
namespace {

using test::HeadlessTest;

constexpr int kSize = 256;
constexpr float kEye = 6.0f;    // the camera's height, looking straight down, fov 60
constexpr float kHeight = 4.0f; // the spots' height above the floor
const float kHalfView = kEye * std::tan(glm::radians(30.0f)); // half the floor seen

// A floor 12 wide in 192 × 192 quads (fine enough for per-vertex shading to follow the
// falloff) under the camera, lit by `lights`.
std::string floor_scene(const std::string& lights) {
    return "<world>\n<window width=\"256\" height=\"256\" />\n<camera><position x=\"0\" y=\"6\" "
           "z=\"0\" /><lookAt x=\"0\" y=\"0\" z=\"0\" /><up x=\"0\" y=\"0\" z=\"-1\" />"
           "<projection fov=\"60\" near=\"0.1\" far=\"100\" /></camera>\n<lights>\n" +
           lights +
           "</lights>\n<group><models><model file=\"plane_12_192.3d\" /></models></group>\n"
           "</world>\n";
}

// A spot at (x, kHeight, 0) shining straight down, with `extra` attributes.
std::string spot_at(float x, const std::string& extra) {
    return "<light type=\"spot\" posX=\"" + std::to_string(x) +
           "\" posY=\"4\" posZ=\"0\" dirX=\"0\" dirY=\"-1\" dirZ=\"0\" " + extra + " />\n";
}

struct Pixel {
    int x = 0, y = 0;
};

// The pixel that floor point (x, 0, z) falls in (image rows from the top, which is -Z).
Pixel pixel_at(float x, float z) {
    return {test::pixel_of((x / kHalfView + 1.0f) * 0.5f * kSize),
            test::pixel_of((z / kHalfView + 1.0f) * 0.5f * kSize)};
}

// The floor point seen at a pixel's centre.
glm::vec3 floor_at(Pixel p) {
    return {((p.x + 0.5f) / kSize * 2.0f - 1.0f) * kHalfView, 0.0f,
            ((p.y + 0.5f) / kSize * 2.0f - 1.0f) * kHalfView};
}

// The cosine of the angle off the axis of a spot at (x, kHeight, 0) pointing down, at `point`.
float cos_off_axis(float spot_x, glm::vec3 point) {
    return kHeight / glm::length(glm::vec3(spot_x, kHeight, 0.0f) - point);
}

// The grey the lighting equation gives with spot factor `factor` at cosine `c` (N·L = c).
int expected_grey(float c, float factor) {
    return static_cast<int>(std::lround(std::min(255.0f, 50.0f + 200.0f * c * factor)));
}

int grey_at(const Image& image, Pixel p) {
    return image.pixel(p.x, p.y)[0];
}

// The floor point at angle `degrees` off a spot at (spot_x, kHeight, 0), along the diagonal.
glm::vec3 at_angle(float spot_x, float degrees) {
    const float r = kHeight * std::tan(glm::radians(degrees));
    return {spot_x + r * std::sqrt(0.5f), 0.0f, r * std::sqrt(0.5f)};
}

class SoftSpotTest : public HeadlessTest {
  protected:
    SoftSpotTest() : HeadlessTest("soft_spot_") {}

    // Compiles `xml`; its diagnostics text, and whether it compiled without errors.
    static std::pair<std::string, bool> diagnose(const std::string& xml,
                                                 const CompileOptions& options = {}) {
        const std::string path = test::tmp_path("soft_spot_diagnostics.xml");
        test::write_text(path, xml);
        Diagnostics diagnostics;
        const CompileResult compiled = compile_scene(path, diagnostics, options);
        return {diagnostics.to_string(), !diagnostics.has_errors() && !compiled.blob.empty()};
    }

    static std::vector<uint8_t> bytes_of(const std::string& xml) {
        const std::string path = test::tmp_path("soft_spot_bytes.xml");
        test::write_text(path, xml);
        Diagnostics diagnostics;
        const CompileResult compiled = compile_scene(path, diagnostics, {});
        EXPECT_FALSE(diagnostics.has_errors()) << diagnostics.to_string();
        return {compiled.blob.begin(), compiled.blob.end()};
    }

    std::optional<Image> render_with(const std::string& name, const BlobView& view,
                                     Shading shading) {
        RenderRequest request;
        request.shading = shading;
        return render(name, view, request);
    }
};

const char* shading_name(Shading shading) {
    return shading == Shading::Vertex ? "per vertex" : "per fragment";
}

TEST_F(SoftSpotTest, ExponentDarkensOffAxisPixelsByCosToTheExponent) {
    std::optional<Blob> blob =
        compile("exponent", floor_scene(spot_at(0, "cutoff=\"38\" exponent=\"10\"")));
    ASSERT_TRUE(blob);
    for (Shading shading : {Shading::Fragment, Shading::Vertex}) {
        std::optional<Image> image = render_with("exponent", blob->view, shading);
        ASSERT_TRUE(image);
        const int tolerance = shading == Shading::Fragment ? 2 : 3;
        for (float degrees : {0.0f, 10.0f, 20.0f, 30.0f, 35.0f}) {
            const glm::vec3 p = at_angle(0, degrees);
            const Pixel px = pixel_at(p.x, p.z);
            const float c = cos_off_axis(0, floor_at(px));
            const int want = expected_grey(c, std::pow(c, 10.0f));
            EXPECT_NEAR(grey_at(*image, px), want, tolerance)
                << degrees << " degrees off the axis, " << shading_name(shading);
        }
        // At 30 degrees cos^10 is 0.24: far below the hard spot's 50 + 200 cos 30 = 223.
        EXPECT_LT(grey_at(*image, pixel_at(at_angle(0, 30).x, at_angle(0, 30).z)), 110);
        // Beyond the cutoff: the ambient only.
        const glm::vec3 out = at_angle(0, 42);
        EXPECT_EQ(grey_at(*image, pixel_at(out.x, out.z)), 50) << shading_name(shading);
    }
}

TEST_F(SoftSpotTest, OuterCutoffGivesAGradientRingBetweenTheCones) {
    std::optional<Blob> blob =
        compile("outer", floor_scene(spot_at(0, "cutoff=\"15\" outtercutoff=\"30\"")));
    ASSERT_TRUE(blob);
    const float cos_inner = std::cos(glm::radians(15.0f)),
                cos_outer = std::cos(glm::radians(30.0f));
    for (Shading shading : {Shading::Fragment, Shading::Vertex}) {
        std::optional<Image> image = render_with("outer", blob->view, shading);
        ASSERT_TRUE(image);
        const int tolerance = shading == Shading::Fragment ? 2 : 3;
        int previous = 256;
        for (float degrees : {5.0f, 12.0f, 18.0f, 22.5f, 27.0f}) {
            const Pixel px = pixel_at(at_angle(0, degrees).x, at_angle(0, degrees).z);
            const float c = cos_off_axis(0, floor_at(px));
            const float edge = std::clamp((c - cos_outer) / (cos_inner - cos_outer), 0.0f, 1.0f);
            const int got = grey_at(*image, px);
            EXPECT_NEAR(got, expected_grey(c, edge), tolerance)
                << degrees << " degrees off the axis, " << shading_name(shading);
            EXPECT_LT(got, previous) << "darker outwards, at " << degrees << " degrees";
            previous = got;
        }
        // Inside the inner cone: the full light; in the ring: between it and the ambient.
        const Pixel centre = pixel_at(0, 0);
        EXPECT_NEAR(grey_at(*image, centre), 250, 1);
        const Pixel ring = pixel_at(at_angle(0, 22.5f).x, at_angle(0, 22.5f).z);
        EXPECT_GT(grey_at(*image, ring), 100);
        EXPECT_LT(grey_at(*image, ring), 200);
        for (float degrees : {32.0f, 38.0f}) {
            const Pixel px = pixel_at(at_angle(0, degrees).x, at_angle(0, degrees).z);
            EXPECT_EQ(grey_at(*image, px), 50) << "beyond the outer cone, " << degrees;
        }
    }
}

TEST_F(SoftSpotTest, AHardSpotDrawsAsItDidBesideASoftOne) {
    // The hard spot at x = 2 reaches 0.7 from its axis; the soft one at x = -2 stops at 1.46
    // from its own: around the hard one only it shines, in both scenes, so the pixels there are
    // the same whether or not the blob has a light_spots table.
    const std::string hard = spot_at(2, "cutoff=\"10\"");
    std::optional<Blob> both =
        compile("both", floor_scene(spot_at(-2, "cutoff=\"10\" outercutoff=\"20\"") + hard));
    std::optional<Blob> alone = compile("alone", floor_scene(hard));
    ASSERT_TRUE(both && alone);
    ASSERT_NE(both->scene->light_spots(), nullptr);
    EXPECT_EQ(alone->scene->light_spots(), nullptr);
    for (Shading shading : {Shading::Fragment, Shading::Vertex}) {
        std::optional<Image> with = render_with("both", both->view, shading);
        std::optional<Image> without = render_with("alone", alone->view, shading);
        ASSERT_TRUE(with && without);
        const Pixel from = pixel_at(1.1f, -0.9f), to = pixel_at(2.9f, 0.9f);
        int lit = 0;
        for (int y = from.y; y <= to.y; ++y)
            for (int x = from.x; x <= to.x; ++x) {
                ASSERT_EQ(std::memcmp(with->pixel(x, y), without->pixel(x, y), 4), 0)
                    << "pixel " << x << ", " << y << " " << shading_name(shading);
                lit += grey_at(*without, {x, y}) > 50;
            }
        EXPECT_GT(lit, 100) << "the hard spot's disc is in the region compared";
        // Its centre, straight under it: 50 + 200.
        EXPECT_NEAR(grey_at(*without, pixel_at(2, 0)), 250, 1);
    }
}

// glLightf takes a cutoff of 0, and so does the compiler: the blob must load, and a soft edge
// from it lights the floor under the spot.
TEST_F(SoftSpotTest, ACutoffOfZeroLoadsAndItsSoftEdgeShines) {
    std::optional<Blob> hard = compile("zero_hard", floor_scene(spot_at(0, "cutoff=\"0\"")));
    std::optional<Blob> soft =
        compile("zero_soft", floor_scene(spot_at(0, "cutoff=\"0\" outercutoff=\"20\"")));
    ASSERT_TRUE(hard && soft);
    std::optional<Image> image = render_with("zero_soft", soft->view, Shading::Fragment);
    ASSERT_TRUE(image);
    EXPECT_GT(grey_at(*image, pixel_at(0.3f, 0)), 100) << "inside the outer cone";
    EXPECT_EQ(grey_at(*image, pixel_at(2.5f, 0)), 50) << "beyond it: the ambient alone";
}

TEST_F(SoftSpotTest, BothSpellingsInAnyCaseAndBothDialects) {
    for (const char* attribute : {"outercutoff", "outtercutoff", "OuterCutOff", "outterCutoff"}) {
        std::optional<Blob> blob = compile(
            "spelling", floor_scene(spot_at(0, std::string("cutoff=\"20\" exponent=\"3\" ") +
                                                   attribute + "=\"32.5\"")));
        ASSERT_TRUE(blob) << attribute;
        ASSERT_NE(blob->scene->light_spots(), nullptr) << attribute;
        ASSERT_EQ(blob->scene->light_spots()->size(), 1u);
        EXPECT_EQ(blob->scene->light_spots()->Get(0)->exponent(), 3.0f);
        EXPECT_EQ(blob->scene->light_spots()->Get(0)->outer_cutoff_degrees(), 32.5f) << attribute;
    }
    const std::string scene2017 =
        "<scene><lights><light type=\"SPOT\" posX=\"0\" posY=\"4\" posZ=\"0\" dirX=\"0\" "
        "dirY=\"-1\" dirZ=\"0\" angle=\"25\" outtercutoff=\"40\" exponent=\"2\" /></lights>"
        "<group><model file=\"plane_2_1.3d\" /></group></scene>";
    std::optional<Blob> blob = compile("dialect2017", scene2017);
    ASSERT_TRUE(blob);
    ASSERT_NE(blob->scene->light_spots(), nullptr);
    EXPECT_EQ(blob->scene->lights()->Get(0)->cutoff_degrees(), 25.0f);
    EXPECT_EQ(blob->scene->light_spots()->Get(0)->outer_cutoff_degrees(), 40.0f);
    EXPECT_EQ(blob->scene->light_spots()->Get(0)->exponent(), 2.0f);
}

TEST_F(SoftSpotTest, EveryLightHasAnEntryAndOthersHaveNone) {
    std::optional<Blob> blob = compile(
        "entries",
        floor_scene("<light type=\"point\" posX=\"0\" posY=\"3\" posZ=\"0\" />\n" +
                    spot_at(0, "cutoff=\"20\"") + spot_at(1, "cutoff=\"25\" exponent=\"4\"")));
    ASSERT_TRUE(blob);
    const auto* spots = blob->scene->light_spots();
    ASSERT_NE(spots, nullptr);
    ASSERT_EQ(spots->size(), 3u);
    EXPECT_EQ(spots->Get(0)->exponent(), 0.0f);
    EXPECT_EQ(spots->Get(0)->outer_cutoff_degrees(), 180.0f) << "a point light's cutoff";
    EXPECT_EQ(spots->Get(1)->outer_cutoff_degrees(), 20.0f) << "a hard edge";
    EXPECT_EQ(spots->Get(2)->exponent(), 4.0f);
    EXPECT_EQ(spots->Get(2)->outer_cutoff_degrees(), 25.0f);
}

TEST_F(SoftSpotTest, BadValuesAreReportedOnTheirLine) {
    struct Case {
        std::string light;
        std::string message;
        bool error;
    };
    const std::vector<Case> cases = {
        {spot_at(0, "cutoff=\"20\" exponent=\"200\""),
         "warning: <light> spot exponent must be between 0 and 128; 200.000000 is read as 0",
         false},
        {spot_at(0, "cutoff=\"20\" exponent=\"-1\""), "warning: <light> spot exponent", false},
        {spot_at(0, "cutoff=\"20\" outercutoff=\"10\""),
         "warning: <light> spot outercutoff must be between the cutoff (20.000000) and 90 "
         "degrees; 10.000000 is read as a hard edge at the cutoff",
         false},
        {spot_at(0, "cutoff=\"20\" outtercutoff=\"95\""), "warning: <light> spot outtercutoff",
         false},
        {spot_at(0, "cutoff=\"20\" exponent=\"soft\""),
         "error: <light> attribute 'exponent' must be a number, not 'soft'", true},
        {spot_at(0, "cutoff=\"20\" outercutoff=\"30\" outtercutoff=\"35\""),
         "warning: <light> has both outercutoff and outtercutoff; outtercutoff is ignored", false},
        {"<light type=\"point\" posX=\"0\" posY=\"3\" posZ=\"0\" exponent=\"2\" />\n",
         "warning: <light> attribute 'exponent' applies to spot lights only; it is ignored on a "
         "point light",
         false},
        {"<light type=\"directional\" dirX=\"0\" dirY=\"1\" dirZ=\"0\" outtercutoff=\"30\" />\n",
         "warning: <light> attribute 'outtercutoff' applies to spot lights only; it is ignored "
         "on a directional light",
         false},
    };
    for (const Case& c : cases) {
        const auto [text, compiled] = diagnose(floor_scene(c.light));
        // The light is on line 5 of floor_scene's text.
        EXPECT_NE(text.find("soft_spot_diagnostics.xml:5: " + c.message), std::string::npos)
            << c.light << text;
        EXPECT_EQ(compiled, !c.error) << c.light << text;
    }
    // A value GL refuses is dropped, as glLightf drops it: the blob is that of a hard spot.
    EXPECT_EQ(bytes_of(floor_scene(spot_at(0, "cutoff=\"20\" exponent=\"200\" outercutoff=\"5\""))),
              bytes_of(floor_scene(spot_at(0, "cutoff=\"20\""))));
    // Under --strict the leniencies are errors.
    CompileOptions strict;
    strict.strict = true;
    EXPECT_FALSE(
        diagnose(floor_scene(spot_at(0, "cutoff=\"20\" exponent=\"200\"")), strict).second);
    EXPECT_FALSE(
        diagnose(floor_scene(spot_at(0, "cutoff=\"20\" outercutoff=\"10\"")), strict).second);
    // A cutoff that makes the spot a point light has said so; its falloff is not warned about
    // again.
    const auto [text, compiled] =
        diagnose(floor_scene(spot_at(0, "cutoff=\"100\" exponent=\"2\"")));
    EXPECT_TRUE(compiled);
    EXPECT_EQ(text.find("applies to spot lights only"), std::string::npos) << text;
}

TEST_F(SoftSpotTest, ScenesWithoutThemKeepTheirBytes) {
    const std::string plain = floor_scene(spot_at(0, "cutoff=\"20\""));
    std::optional<Blob> blob = compile("plain", plain);
    ASSERT_TRUE(blob);
    // No slot at all: the bytes of a writer that never knew the table.
    const auto* table = reinterpret_cast<const flatbuffers::Table*>(blob->scene);
    EXPECT_FALSE(table->CheckField(fb::Scene::VT_LIGHT_SPOTS));
    // Their defaults written out are the same bytes.
    EXPECT_EQ(bytes_of(floor_scene(spot_at(0, "cutoff=\"20\" exponent=\"0\" outercutoff=\"20\""))),
              bytes_of(plain));
    // The course's lit scenes have none.
    const std::string course =
        std::string(ORRERY_SHARED_DIR) + "/uminho/2022-23/test_files_phase_4";
    if (!std::filesystem::is_directory(course)) GTEST_SKIP() << "no " << course;
    for (int i = 1; i <= 6; ++i) {
        const std::string xml = course + "/test_4_" + std::to_string(i) + ".xml";
        Diagnostics diagnostics;
        const CompileResult compiled = compile_scene(xml, diagnostics, {});
        ASSERT_FALSE(compiled.blob.empty()) << xml << diagnostics.to_string();
        Result<BlobView> view = view_blob(compiled.blob.data(), compiled.blob.size());
        ASSERT_TRUE(view) << view.error().what;
        EXPECT_EQ(view->scene->light_spots(), nullptr) << xml;
    }
}

TEST_F(SoftSpotTest, TheVerifierChecksTheTable) {
    std::optional<Blob> blob = compile(
        "verify", floor_scene("<light type=\"point\" posX=\"0\" posY=\"3\" posZ=\"0\" />\n" +
                              spot_at(0, "cutoff=\"20\" outercutoff=\"30\" exponent=\"4\"")));
    ASSERT_TRUE(blob);
    const auto* spots = blob->scene->light_spots();
    ASSERT_NE(spots, nullptr);
    const size_t at = reinterpret_cast<const uint8_t*>(spots->data()) - blob->file.data();
    const size_t size = blob->file.size();
    // The checks view_blob runs on the bytes, with one change made at `offset`.
    const auto refused = [&](size_t offset, const void* value, size_t bytes) -> std::string {
        test::AlignedBytes copy(blob->file.data(), size);
        std::memcpy(copy.data() + offset, value, bytes);
        Result<void> checked = verify_blob(copy.data(), size);
        return checked ? "" : checked.error().what;
    };
    EXPECT_EQ(refused(at, spots->Get(0), sizeof(fb::LightSpot)), "") << "unchanged";
    const uint32_t one = 1; // the vector's length, before its first entry
    EXPECT_EQ(refused(at - 4, &one, 4),
              "the blob's light spot table does not have one entry per light");
    const std::string bad = "light spot entry 1 has an exponent or outer cutoff out of range for "
                            "its light";
    for (fb::LightSpot spot : {fb::LightSpot(129, 30), fb::LightSpot(-1, 30),
                               fb::LightSpot(NAN, 30), fb::LightSpot(4, 19), fb::LightSpot(4, 91)})
        EXPECT_EQ(refused(at + sizeof(fb::LightSpot), &spot, sizeof spot), bad)
            << spot.exponent() << " " << spot.outer_cutoff_degrees();
    // On a point light: nothing but no falloff at its cutoff, 180.
    const fb::LightSpot on_point(2, 180);
    EXPECT_EQ(refused(at, &on_point, sizeof on_point),
              "light spot entry 0 has an exponent or outer cutoff out of range for its light");
}

TEST_F(SoftSpotTest, InfoListsThem) {
    std::optional<Blob> blob =
        compile("info", floor_scene(spot_at(0, "cutoff=\"20\" outtercutoff=\"30\" exponent=\"4\"") +
                                    spot_at(1, "cutoff=\"12\"")));
    ASSERT_TRUE(blob);
    const std::string text = describe_blob_text(*blob->scene, blob->file.size());
    EXPECT_NE(text.find("direction (0, -1, 0), cutoff 20, exponent 4, outer cutoff 30, diffuse"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("direction (0, -1, 0), cutoff 12, diffuse"), std::string::npos) << text;
    const nlohmann::json json =
        nlohmann::json::parse(describe_blob_json(*blob->scene, blob->file.size()));
    const nlohmann::json& soft = json.at("lights").at(0);
    EXPECT_EQ(soft.at("cutoff"), 20.0);
    EXPECT_EQ(soft.at("exponent"), 4.0);
    EXPECT_EQ(soft.at("outer_cutoff"), 30.0);
    const nlohmann::json& hard = json.at("lights").at(1);
    EXPECT_EQ(hard.at("exponent"), 0.0);
    EXPECT_EQ(hard.at("outer_cutoff"), 12.0) << "a hard edge: the cutoff";
}

TEST_F(SoftSpotTest, TheLightsViewDrawsTheOuterCone) {
    std::optional<Blob> soft =
        compile("view_soft", floor_scene(spot_at(0, "cutoff=\"20\" outtercutoff=\"30\"")));
    std::optional<Blob> hard = compile("view_hard", floor_scene(spot_at(0, "cutoff=\"20\"")));
    ASSERT_TRUE(soft && hard);
    DebugLines soft_lines = DebugLines::make(), hard_lines = DebugLines::make();
    LightsView(*soft->scene).add_lines(*soft->scene, {}, 1u, soft_lines);
    LightsView(*hard->scene).add_lines(*hard->scene, {}, 1u, hard_lines);
    // One more cone: its 32 rim segments and 8 edges.
    EXPECT_EQ(soft_lines.count(), hard_lines.count() + 40);
}

} // namespace
} // namespace orrery
