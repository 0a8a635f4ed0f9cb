// The debug views (lights, faces, uv, frames, point mode), rendered headless: each changes the
// pixels it should and no others. Every scene here is small and written for the view it tests.
#include "gl/debug_lines.h"
#include "gl/frames_view.h"
#include "gl/lights_view.h"
#include "render_helpers.h"
#include "view/camera.h"
#include "view/viewer_controls.h"

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace orrery {
namespace {

using test::HeadlessTest;

constexpr int kWidth = 160;
constexpr int kHeight = 120;
constexpr float kFov = 60.0f;

using test::colour_near;
using test::Rgb;
using test::rgb_at;
constexpr Rgb kBlack = {0, 0, 0};
constexpr Rgb kFront = {0, 0, 255};
constexpr Rgb kBack = {255, 0, 0};

int count_of(const Image& image, const Rgb& colour) {
    int n = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            n += rgb_at(image, x, y) == colour;
    return n;
}

std::string vec_xml(const char* tag, glm::vec3 v) {
    return std::string("<") + tag + " x=\"" + std::to_string(v.x) + "\" y=\"" +
           std::to_string(v.y) + "\" z=\"" + std::to_string(v.z) + "\" />";
}

// A scene seen from `eye` towards `target`, 160x120, fov 60, near 0.1.
std::string scene_xml(glm::vec3 eye, glm::vec3 target, const std::string& body) {
    return "<world>\n<window width=\"160\" height=\"120\" />\n<camera>" + vec_xml("position", eye) +
           vec_xml("lookAt", target) + vec_xml("up", {0, 1, 0}) +
           "<projection fov=\"60\" near=\"0.1\" far=\"1000\" /></camera>\n" + body + "</world>\n";
}

std::string group_xml(const std::string& transforms, const std::string& models) {
    return "<group>\n<transform>" + transforms + "</transform>\n<models>" + models +
           "</models>\n</group>\n";
}

// Where world point `p` lands in the kWidth × kHeight image.
glm::vec2 project(const glm::mat4& view_projection, glm::vec3 p) {
    return test::image_point(view_projection, p, kWidth, kHeight);
}

class DebugViewsTest : public HeadlessTest {
  protected:
    DebugViewsTest() : HeadlessTest("debug_views_") {}
};

// Every pixel is `colour` or the black background; returns how many are `colour`.
int only_colour(const Image& image, const Rgb& colour) {
    int n = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const Rgb c = rgb_at(image, x, y);
            EXPECT_TRUE(c == colour || c == kBlack)
                << "pixel " << x << "," << y << " is " << c[0] << " " << c[1] << " " << c[2];
            if (c != colour && c != kBlack) return -1;
            n += c == colour;
        }
    return n;
}

const char* const kLight =
    "<lights><light type=\"point\" posx=\"5\" posy=\"8\" posz=\"6\" /></lights>\n";

TEST_F(DebugViewsTest, FacesOfABoxSeenFromOutsideAreAllFront) {
    const std::string box = "<model file=\"box_2_1.3d\" />";
    std::optional<Blob> blob =
        compile("outside", scene_xml({4, 3, 5}, {0, 0, 0}, kLight + group_xml("", box)));
    ASSERT_TRUE(blob);
    RenderRequest faces;
    faces.faces = true;
    std::optional<Image> image = render("outside", blob->view, faces);
    ASSERT_TRUE(image);
    const int front = only_colour(*image, kFront);
    EXPECT_GT(front, kWidth * kHeight / 20) << "the box covers part of the frame";
    // The view replaces the lit look: without it no pixel is pure blue.
    std::optional<Image> plain = render("outside_plain", blob->view);
    ASSERT_TRUE(plain);
    EXPECT_EQ(count_of(*plain, kFront), 0);
    EXPECT_EQ(count_of(*plain, kBlack), kWidth * kHeight - front) << "the same pixels covered";
}

TEST_F(DebugViewsTest, FacesOfABoxSeenFromInsideAreAllBack) {
    const std::string box = "<model file=\"box_20_1.3d\" />";
    std::optional<Blob> blob =
        compile("inside", scene_xml({1, 2, 3}, {0, 0, -10}, kLight + group_xml("", box)));
    ASSERT_TRUE(blob);
    RenderRequest faces;
    faces.faces = true;
    std::optional<Image> image = render("inside", blob->view, faces);
    ASSERT_TRUE(image);
    EXPECT_EQ(count_of(*image, kBack), kWidth * kHeight) << "the walls all round, seen from inside";
    // Plain, culling hides them all.
    std::optional<Image> plain = render("inside_plain", blob->view);
    ASSERT_TRUE(plain);
    EXPECT_EQ(count_of(*plain, kBlack), kWidth * kHeight);
}

TEST_F(DebugViewsTest, AMirroredModelShowsItsBackFaces) {
    const std::string box = "<model file=\"box_2_1.3d\" />";
    std::optional<Blob> blob = compile(
        "mirrored", scene_xml({4, 3, 5}, {0, 0, 0},
                              kLight + group_xml("<scale x=\"-1\" y=\"1\" z=\"1\" />", box)));
    ASSERT_TRUE(blob);
    RenderRequest faces;
    faces.faces = true;
    std::optional<Image> image = render("mirrored", blob->view, faces);
    ASSERT_TRUE(image);
    EXPECT_GT(only_colour(*image, kBack), kWidth * kHeight / 20);
}

TEST_F(DebugViewsTest, LightsDrawInTheirColourAtTheirPositionAndNowhereElse) {
    const glm::vec3 eye(0, 2, 12), spot(3, 2, 0), point(-3, 2, 0);
    const std::string lights =
        "<lights><light type=\"spot\" posx=\"3\" posy=\"2\" posz=\"0\" dirx=\"0\" diry=\"-1\" "
        "dirz=\"0\" cutoff=\"30\" r=\"1\" g=\"0\" b=\"1\" />"
        "<light type=\"point\" posx=\"-3\" posy=\"2\" posz=\"0\" r=\"0\" g=\"1\" b=\"1\" />"
        "</lights>\n";
    std::optional<Blob> blob =
        compile("lights", scene_xml(eye, {0, 0, 0},
                                    lights + group_xml("<translate x=\"0\" y=\"-2\" z=\"0\" />",
                                                       "<model file=\"box_2_1.3d\" />")));
    ASSERT_TRUE(blob);
    std::optional<Image> plain = render("lights_plain", blob->view);
    RenderRequest request;
    request.lights = true;
    std::optional<Image> shown = render("lights", blob->view, request);
    ASSERT_TRUE(plain && shown);

    const glm::mat4 vp =
        test::view_projection_of(eye, {0, 0, 0}, {0, 1, 0}, kFov, kWidth, kHeight, 0.1f);
    EXPECT_TRUE(colour_near(*shown, project(vp, spot), 1, {255, 0, 255}));
    EXPECT_TRUE(colour_near(*shown, project(vp, point), 1, {0, 255, 255}));
    // Each light's lines stay within its arrow's reach of it.
    const float reach = kLightArrowFraction * scene_extent(*blob->scene);
    std::vector<std::array<int, 4>> regions; // x0, y0, x1, y1
    for (const glm::vec3& light : {spot, point}) {
        glm::vec2 low(1e9f), high(-1e9f);
        for (int k = 0; k < 8; ++k) {
            const glm::vec3 corner =
                light + reach * glm::vec3(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1);
            low = glm::min(low, project(vp, corner));
            high = glm::max(high, project(vp, corner));
        }
        regions.push_back({test::pixel_of(low.x) - 2, test::pixel_of(low.y) - 2,
                           test::pixel_of(high.x) + 2, test::pixel_of(high.y) + 2});
    }
    int changed_inside = 0;
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            const bool inside = std::any_of(regions.begin(), regions.end(), [&](const auto& r) {
                return x >= r[0] && y >= r[1] && x <= r[2] && y <= r[3];
            });
            const bool changed = rgb_at(*plain, x, y) != rgb_at(*shown, x, y);
            if (inside)
                changed_inside += changed;
            else
                EXPECT_FALSE(changed) << "pixel " << x << "," << y << " outside the lights' reach";
        }
    EXPECT_GT(changed_inside, 30) << "the marker, arrow and cone";
}

// A quad over x, y in [-1, 1] at z = 0, its UVs (x + 1) / 2 and (y + 1) / 2, or V flipped.
std::string quad_obj(bool flip_v) {
    const char* v =
        flip_v ? "vt 0 1\nvt 1 1\nvt 1 0\nvt 0 0\n" : "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n";
    return std::string("v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n") + v +
           "vn 0 0 1\nf 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n";
}

TEST_F(DebugViewsTest, UvShowsTheCheckerAndItsRampsAndAFlippedV) {
    const glm::vec3 eye(0, 0, 2.2f);
    for (const bool flip : {false, true}) {
        SCOPED_TRACE(flip ? "V flipped" : "V as written");
        const std::string stem = flip ? "uv_flipped" : "uv";
        test::write_text(test::tmp_path("debug_views_" + stem + ".obj"), quad_obj(flip));
        Image texture;
        texture.width = texture.height = 2;
        texture.rgba.assign(16, 90);
        ASSERT_TRUE(write_png(test::tmp_path("debug_views_uv.png"), texture));
        const std::string model = "<model file=\"debug_views_" + stem +
                                  ".obj\"><texture file=\"debug_views_uv.png\" /></model>";
        std::optional<Blob> blob =
            compile(stem, scene_xml(eye, {0, 0, 0}, kLight + group_xml("", model)));
        ASSERT_TRUE(blob);
        RenderRequest request;
        request.uv = true;
        std::optional<Image> image = render(stem, blob->view, request);
        ASSERT_TRUE(image);
        const glm::mat4 vp =
            test::view_projection_of(eye, {0, 0, 0}, {0, 1, 0}, kFov, kWidth, kHeight, 0.1f);
        for (int i = 0; i < 8; ++i)
            for (int j = 0; j < 8; ++j) {
                // Cell (i, j)'s centre, in UV and on the quad.
                const float u = (i + 0.5f) / 8.0f, v = (j + 0.5f) / 8.0f;
                const float vv = flip ? 1.0f - v : v;
                const glm::vec2 at = project(vp, {2.0f * u - 1.0f, 2.0f * v - 1.0f, 0.0f});
                const Rgb got = rgb_at(*image, test::pixel_of(at.x), test::pixel_of(at.y));
                const int cell_j = flip ? 7 - j : j;
                const float checker = (i + cell_j) % 2 == 0 ? 1.0f : 0.5f;
                const Rgb want = {int(std::lround(255 * checker * u)),
                                  int(std::lround(255 * checker * vv)),
                                  int(std::lround(255 * checker))};
                for (int c = 0; c < 3; ++c)
                    EXPECT_NEAR(got[c], want[c], 6) << "cell " << i << "," << j << " channel " << c;
            }
    }
}

// A group spinning at (2, 0, 0) and one on an aligned loop through (0, 0, 3), (3, 0, 0), ...
const glm::vec3 kFramesEye(4, 5, 8), kSpun(2, 0, 0);
const glm::vec3 kLoop[] = {{0, 0, 3}, {3, 0, 0}, {0, 0, -3}, {-3, 0, 0}};

std::string frames_scene() {
    std::string curve = "<translate time=\"8\" align=\"true\">";
    for (const glm::vec3& p : kLoop)
        curve += vec_xml("point", p);
    curve += "</translate>";
    const std::string sphere = "<model file=\"sphere_0.2_8_8.3d\" />";
    return scene_xml(kFramesEye, {0, 0, 0},
                     kLight +
                         group_xml("<translate x=\"2\" y=\"0\" z=\"0\" /><rotate time=\"10\" "
                                   "x=\"0\" y=\"1\" z=\"0\" />",
                                   sphere) +
                         group_xml(curve, sphere));
}

const Rgb kAxisColours[] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}};

// Whether the spinning group's axes are drawn (at time 0 they are the world's).
bool spun_axes_drawn(const Image& image, const glm::mat4& vp, float length) {
    for (int axis = 0; axis < 3; ++axis) {
        glm::vec3 along(0.0f);
        along[axis] = 0.5f * length;
        if (!colour_near(image, project(vp, kSpun + along), 1, kAxisColours[axis])) return false;
    }
    return true;
}

// Whether red, green and blue are all drawn within an axis's length of loop point `p`.
bool loop_frame_drawn(const Image& image, const glm::mat4& vp, float length, glm::vec3 p) {
    const float radius =
        glm::length(project(vp, p + glm::vec3(length, 0, 0)) - project(vp, p)) + 2.0f;
    for (const Rgb& colour : kAxisColours)
        if (!colour_near(image, project(vp, p), int(radius), colour)) return false;
    return true;
}

TEST_F(DebugViewsTest, FramesWithASelectionAreTheSelectedGroupsAlone) {
    std::optional<Blob> blob = compile("frames_selected", frames_scene());
    ASSERT_TRUE(blob);
    const fb::Scene& scene = *blob->scene;
    // The draw under the spinning group: its node's ops hold the spin.
    uint32_t spun_draw = scene.draws()->size();
    for (uint32_t d = 0; d < scene.draws()->size(); ++d) {
        const fb::Node& node = *scene.nodes()->Get(scene.draws()->Get(d)->node());
        for (uint32_t k = 0; k < node.op_count(); ++k)
            if (scene.anim_ops()->Get(node.first_op() + k)->kind() == fb::AnimOpKind::Spin)
                spun_draw = d;
    }
    ASSERT_LT(spun_draw, scene.draws()->size());
    Result<std::unique_ptr<Renderer>> renderer = Renderer::create(blob->view);
    ASSERT_TRUE(renderer) << renderer.error().what;
    OffscreenTarget target(kWidth, kHeight);
    ASSERT_TRUE(target.complete());
    target.bind();
    FrameParams params;
    params.view = view_matrix(scene_camera_pose(*scene.camera()));
    params.projection = projection_matrix(*scene.camera(), kWidth, kHeight);
    params.width = kWidth;
    params.height = kHeight;
    params.frames = true;
    params.selection = {&spun_draw, 1};
    (*renderer)->draw_frame(params);
    const Image image = read_pixels(kWidth, kHeight);
    keep("frames_selected", image);
    const glm::mat4 vp = params.projection * params.view;
    const float length = kFrameAxisFraction * scene_extent(scene);
    EXPECT_TRUE(spun_axes_drawn(image, vp, length));
    for (const glm::vec3& p : kLoop)
        EXPECT_FALSE(loop_frame_drawn(image, vp, length, p)) << "the unselected curve's frames";
}

TEST_F(DebugViewsTest, FramesDrawEachAnimatedGroupsAxesAndTheCurvesAlignFrames) {
    const glm::vec3 eye = kFramesEye;
    std::optional<Blob> blob = compile("frames", frames_scene());
    ASSERT_TRUE(blob);
    std::optional<Image> plain = render("frames_plain", blob->view);
    RenderRequest request;
    request.frames = true;
    std::optional<Image> image = render("frames", blob->view, request);
    ASSERT_TRUE(plain && image);
    const glm::mat4 vp =
        test::view_projection_of(eye, {0, 0, 0}, {0, 1, 0}, kFov, kWidth, kHeight, 0.1f);
    const float length = kFrameAxisFraction * scene_extent(*blob->scene);
    EXPECT_TRUE(spun_axes_drawn(*image, vp, length)) << "the spinning group's axes";
    EXPECT_FALSE(spun_axes_drawn(*plain, vp, length));
    // At each control point (loop fractions 0, 1/4, ...: frames 0, 4, ...) the align frame's
    // axes are drawn, whatever their directions.
    for (const glm::vec3& p : kLoop) {
        EXPECT_TRUE(loop_frame_drawn(*image, vp, length, p)) << "a frame at " << p.x << "," << p.z;
        EXPECT_FALSE(loop_frame_drawn(*plain, vp, length, p));
    }
}

// A loop that climbs at its last point, so that the course's carried up vector turns away from
// the one align="true" computes at each time (course_align_test checks the frames themselves).
std::string climbing_loop_scene(const char* align) {
    return scene_xml(kFramesEye, {0, 0, 0},
                     kLight + group_xml(std::string("<translate time=\"8\" align=\"") + align +
                                            "\"><point x=\"0\" y=\"0\" z=\"3\"/><point "
                                            "x=\"3\" y=\"0\" z=\"0\"/><point x=\"0\" y=\"0\" "
                                            "z=\"-3\"/><point x=\"-3\" y=\"4\" z=\"0\"/>"
                                            "</translate>",
                                        "<model file=\"sphere_0.2_8_8.3d\" />"));
}

TEST_F(DebugViewsTest, FramesOfACourseAlignedCurveAreTheCarriedOnes) {
    std::optional<Blob> course = compile("course", climbing_loop_scene("course"));
    std::optional<Blob> per_time = compile("per_time", climbing_loop_scene("true"));
    ASSERT_TRUE(course && per_time);
    ASSERT_TRUE(course->scene->course_frames());
    // At t = 0 the two frames agree, so the models are drawn alike ...
    std::optional<Image> course_plain = render("course_plain", course->view);
    std::optional<Image> per_time_plain = render("per_time_plain", per_time->view);
    RenderRequest request;
    request.frames = true;
    std::optional<Image> course_frames = render("course_frames", course->view, request);
    std::optional<Image> per_time_frames = render("per_time_frames", per_time->view, request);
    ASSERT_TRUE(course_plain && per_time_plain && course_frames && per_time_frames);
    EXPECT_EQ(course_plain->rgba, per_time_plain->rgba);
    // ... but along the loop the carried frames turn away from the per-time ones.
    size_t differing = 0;
    for (size_t i = 0; i < course_frames->rgba.size(); ++i)
        differing += course_frames->rgba[i] != per_time_frames->rgba[i];
    EXPECT_GT(differing, 100u) << "the frames view drew align=\"true\"'s frames";
}

TEST_F(DebugViewsTest, PointModeDrawsOnlyTheVertices) {
    const glm::vec3 eye(4, 3, 5);
    std::optional<Blob> blob =
        compile("points",
                scene_xml(eye, {0, 0, 0}, kLight + group_xml("", "<model file=\"box_2_1.3d\" />")));
    ASSERT_TRUE(blob);
    RenderRequest request;
    request.polygon = PolygonOverride::Point;
    std::optional<Image> image = render("points", blob->view, request);
    ASSERT_TRUE(image);
    const glm::mat4 vp =
        test::view_projection_of(eye, {0, 0, 0}, {0, 1, 0}, kFov, kWidth, kHeight, 0.1f);
    std::vector<glm::vec2> corners;
    for (int k = 0; k < 8; ++k)
        corners.push_back(project(vp, {k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1}));
    int drawn = 0;
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            if (rgb_at(*image, x, y) == kBlack) continue;
            ++drawn;
            const glm::vec2 centre(x + 0.5f, y + 0.5f);
            const bool at_vertex = std::any_of(corners.begin(), corners.end(), [&](glm::vec2 c) {
                return std::abs(c.x - centre.x) <= 2.0f && std::abs(c.y - centre.y) <= 2.0f;
            });
            EXPECT_TRUE(at_vertex) << "pixel " << x << "," << y << " is not at a vertex";
        }
    EXPECT_GT(drawn, 0);
    EXPECT_LE(drawn, 8 * 9) << "at most 3x3 pixels per corner";
}

TEST(DebugViewKeys, EachViewHasAKeyInTheHelpThatFlipsIt) {
    struct Case {
        Key key;
        bool ViewToggles::*toggle;
        const char* help;
    };
    const Case cases[] = {{Key::J, &ViewToggles::lights, "lights"},
                          {Key::F, &ViewToggles::faces, "faces"},
                          {Key::U, &ViewToggles::uv, "UV checker"},
                          {Key::Y, &ViewToggles::frames, "frames"},
                          {Key::M, &ViewToggles::points, "points"}};
    for (const Case& c : cases) {
        ViewToggles toggles;
        TimeControl time;
        EXPECT_TRUE(apply_action(binding_for_key(c.key), toggles, time));
        EXPECT_TRUE(toggles.*c.toggle) << c.help;
        EXPECT_TRUE(apply_action(binding_for_key(c.key), toggles, time));
        EXPECT_FALSE(toggles.*c.toggle) << c.help;
        EXPECT_NE(controls_help().find(c.help), std::string::npos) << c.help;
    }
}

} // namespace
} // namespace orrery
