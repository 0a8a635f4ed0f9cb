// The debug drawing a scene asks for in its XML: <window axis="true">, <model axis="SIZE"> and
// <translate time segments="N">: each kept in the blob (and absent when not asked for, so that
// other blobs keep their bytes), checked by the verifier and drawn headless.
#include "blob/blob.h"
#include "render_helpers.h"

#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <string>
#include <vector>

namespace orrery {
namespace {

using test::HeadlessTest;

constexpr int kWidth = 160;
constexpr int kHeight = 120;
constexpr float kFov = 60.0f;
const glm::vec3 kEye(4, 3, 5);

using test::colour_near;
using test::Rgb;
const Rgb kWhite = {255, 255, 255};
const Rgb kAxisColours[] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}};

std::string vec_xml(const char* tag, glm::vec3 v) {
    return std::string("<") + tag + " x=\"" + std::to_string(v.x) + "\" y=\"" +
           std::to_string(v.y) + "\" z=\"" + std::to_string(v.z) + "\" />";
}

// A scene seen from kEye towards the origin, 160x120, fov 60; `window` adds attributes.
std::string scene_xml(const std::string& window, const std::string& transforms,
                      const std::string& model) {
    return "<world>\n<window width=\"160\" height=\"120\" " + window + "/>\n<camera>" +
           vec_xml("position", kEye) + vec_xml("lookAt", {0, 0, 0}) + vec_xml("up", {0, 1, 0}) +
           "<projection fov=\"60\" near=\"0.1\" far=\"1000\" /></camera>\n<group>\n<transform>" +
           transforms + "</transform>\n<models>" + model + "</models>\n</group>\n</world>\n";
}

const std::string kBox = "<model file=\"box_0.5_1.3d\" />";

// Where world point `p` lands in the image of the scene's camera.
glm::vec2 project(glm::vec3 p) {
    const glm::mat4 vp =
        test::view_projection_of(kEye, {0, 0, 0}, {0, 1, 0}, kFov, kWidth, kHeight, 0.1f);
    return test::image_point(vp, p, kWidth, kHeight);
}

// Compiles `xml`, written to one file whatever the scene, as orreryc does: its blob's bytes, and
// whether it compiled without errors.
std::pair<std::vector<uint8_t>, bool> blob_bytes(const std::string& xml) {
    const std::string path = test::tmp_path("debug_drawing_bytes.xml");
    test::write_text(path, xml);
    Diagnostics diagnostics;
    CompileResult compiled = compile_scene(path, diagnostics, {});
    return {std::vector<uint8_t>(compiled.blob.begin(), compiled.blob.end()),
            !diagnostics.has_errors() && !compiled.blob.empty()};
}

class DebugDrawingTest : public HeadlessTest {
  protected:
    DebugDrawingTest() : HeadlessTest("debug_drawing_") {}
};

TEST_F(DebugDrawingTest, BlobsWithoutTheAttributesHaveNoneOfTheFields) {
    std::optional<Blob> blob = compile("plain", scene_xml("", "", kBox));
    ASSERT_TRUE(blob);
    // No slot at all, not a false one: the bytes of a writer that never knew the field.
    const auto* table = reinterpret_cast<const flatbuffers::Table*>(blob->scene);
    EXPECT_FALSE(table->CheckField(fb::Scene::VT_SHOW_AXES));
    EXPECT_EQ(blob->scene->path_segments(), nullptr);
    EXPECT_EQ(blob->scene->draw_axes(), nullptr);
    const auto [without, compiled] = blob_bytes(scene_xml("", "", kBox));
    const auto [off, off_compiled] = blob_bytes(scene_xml("axis=\"false\"", "", kBox));
    ASSERT_TRUE(compiled && off_compiled);
    EXPECT_EQ(off, without) << "axis=\"false\" writes the bytes of a window without it";
}

TEST_F(DebugDrawingTest, WindowAxisDrawsAsAxesDoes) {
    std::optional<Blob> with = compile("window_axis", scene_xml("axis=\"true\"", "", kBox));
    std::optional<Blob> without = compile("window_plain", scene_xml("", "", kBox));
    ASSERT_TRUE(with && without);
    EXPECT_TRUE(with->scene->show_axes());
    std::optional<Image> asked = render("window_axis", with->view);
    RenderRequest axes;
    axes.axes = true;
    std::optional<Image> flag = render("window_plain_axes", without->view, axes);
    std::optional<Image> plain = render("window_plain", without->view);
    ASSERT_TRUE(asked && flag && plain);
    EXPECT_EQ(asked->rgba, flag->rgba);
    EXPECT_NE(plain->rgba, flag->rgba);
}

TEST_F(DebugDrawingTest, ModelAxisDrawsItsLocalAxesUnderItsWorld) {
    // Translated and scaled by 2: the axes start at (1, 0, 0) and are 2 · 0.6 long.
    const std::string moved =
        "<translate x=\"1\" y=\"0\" z=\"0\" /><scale x=\"2\" y=\"2\" z=\"2\" />";
    std::optional<Blob> blob =
        compile("model_axis", scene_xml("", moved, "<model file=\"box_0.5_1.3d\" axis=\"0.6\" />"));
    std::optional<Blob> plain = compile("model_plain", scene_xml("", moved, kBox));
    ASSERT_TRUE(blob && plain);
    ASSERT_NE(blob->scene->draw_axes(), nullptr);
    ASSERT_EQ(blob->scene->draw_axes()->size(), 1u);
    EXPECT_EQ(blob->scene->draw_axes()->Get(0), 0.6f);
    std::optional<Image> image = render("model_axis", blob->view);
    std::optional<Image> without = render("model_plain", plain->view);
    ASSERT_TRUE(image && without);
    for (int axis = 0; axis < 3; ++axis) {
        glm::vec3 end(1, 0, 0);
        end[axis] += 2 * 0.6f * 0.9f; // near the tip, beyond the box's edges
        EXPECT_TRUE(colour_near(*image, project(end), 1, kAxisColours[axis])) << "axis " << axis;
        EXPECT_FALSE(colour_near(*without, project(end), 1, kAxisColours[axis]));
    }
}

// A square loop through (±2, 0, 0), (0, 0, ±2): with 4 segments its path is the square itself.
std::string loop_xml(const std::string& attributes) {
    std::string curve = "<translate time=\"8\" " + attributes + ">";
    for (glm::vec3 p :
         {glm::vec3(2, 0, 0), glm::vec3(0, 0, -2), glm::vec3(-2, 0, 0), glm::vec3(0, 0, 2)})
        curve += vec_xml("point", p);
    return curve + "</translate>";
}

TEST_F(DebugDrawingTest, TranslateSegmentsDrawsThatCurveAlways) {
    std::optional<Blob> blob = compile("segments", scene_xml("", loop_xml("segments=\"4\""), kBox));
    std::optional<Blob> plain = compile("segments_plain", scene_xml("", loop_xml(""), kBox));
    ASSERT_TRUE(blob && plain);
    ASSERT_NE(blob->scene->path_segments(), nullptr);
    ASSERT_EQ(blob->scene->path_segments()->size(), blob->scene->anim_ops()->size());
    EXPECT_EQ(blob->scene->path_segments()->Get(0), 4u);
    EXPECT_EQ(plain->scene->path_segments(), nullptr);
    std::optional<Image> image = render("segments", blob->view);
    std::optional<Image> without = render("segments_plain", plain->view);
    ASSERT_TRUE(image && without);
    // The midpoints of the square's far edges (the box sits at (2, 0, 0) at time 0).
    for (glm::vec3 mid : {glm::vec3(-1, 0, -1), glm::vec3(-1, 0, 1)}) {
        EXPECT_TRUE(colour_near(*image, project(mid), 1, kWhite)) << mid.x << "," << mid.z;
        EXPECT_FALSE(colour_near(*without, project(mid), 3, kWhite));
    }
}

TEST_F(DebugDrawingTest, TheVerifierChecksTheNewTables) {
    std::optional<Blob> curve =
        compile("verify_segments", scene_xml("", loop_xml("segments=\"4\""), kBox));
    std::optional<Blob> axis =
        compile("verify_axis", scene_xml("", "", "<model file=\"box_0.5_1.3d\" axis=\"1\" />"));
    ASSERT_TRUE(curve && axis);
    test::AlignedBytes segments(curve->file.data(), curve->file.size());
    const size_t at = reinterpret_cast<const uint8_t*>(curve->scene->path_segments()->data()) -
                      curve->file.data();
    const uint32_t too_many = 100001;
    std::memcpy(segments.data() + at, &too_many, sizeof too_many);
    Result<void> rejected = verify_blob(segments.data(), segments.size());
    ASSERT_FALSE(rejected);
    EXPECT_NE(rejected.error().what.find("path segment"), std::string::npos)
        << rejected.error().what;
    test::AlignedBytes lengths(axis->file.data(), axis->file.size());
    const size_t axis_at =
        reinterpret_cast<const uint8_t*>(axis->scene->draw_axes()->data()) - axis->file.data();
    const float negative = -1.0f;
    std::memcpy(lengths.data() + axis_at, &negative, sizeof negative);
    rejected = verify_blob(lengths.data(), lengths.size());
    ASSERT_FALSE(rejected);
    EXPECT_NE(rejected.error().what.find("draw axes"), std::string::npos) << rejected.error().what;
}

TEST_F(DebugDrawingTest, BadValuesAreErrors) {
    for (const std::string& xml : {scene_xml("", loop_xml("segments=\"0\""), kBox),
                                   scene_xml("", loop_xml("segments=\"2.5\""), kBox),
                                   scene_xml("", "", "<model file=\"box_0.5_1.3d\" axis=\"-1\" />"),
                                   scene_xml("axis=\"maybe\"", "", kBox)}) {
        EXPECT_FALSE(blob_bytes(xml).second) << xml;
    }
}

} // namespace
} // namespace orrery
