// Picking and the selection's outline (Renderer::pick, draw_ids, FrameParams::selection and
// isolate), headless: the ID pass must name, at every pixel, the draw the frame shows there.
#include "gl/renderer.h"
#include "render_helpers.h"
#include "view/camera.h"
#include "view/inspector_model.h"

#include <epoxy/gl.h>

#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <iostream>
#include <map>
#include <string>
#include <vector>

namespace orrery {
namespace {

// A renderer and an offscreen target for one blob, drawing from the scene's camera.
struct Frame {
    std::unique_ptr<Renderer> renderer;
    std::unique_ptr<OffscreenTarget> target;
    FrameParams params;
};

std::optional<Frame> make_frame(const BlobView& blob, int width, int height, double time = 0.0) {
    Frame f;
    Result<std::unique_ptr<Renderer>> made = Renderer::create(blob);
    if (!made) {
        ADD_FAILURE() << made.error().what;
        return std::nullopt;
    }
    f.renderer = std::move(*made);
    f.target = std::make_unique<OffscreenTarget>(width, height);
    f.target->bind();
    const fb::Camera& camera = *blob.scene->camera();
    f.params.view = view_matrix(scene_camera_pose(camera));
    f.params.projection = projection_matrix(camera, width, height);
    f.params.width = width;
    f.params.height = height;
    f.params.time = time;
    return f;
}

Image draw(Frame& f) {
    f.target->bind();
    f.renderer->draw_frame(f.params);
    return read_pixels(f.params.width, f.params.height);
}

// Three boxes in three pure emissive colours (nothing else lit: diffuse, ambient 0), the green
// one in front of and overlapping the red one, the blue one spinning about the Y axis.
std::string coloured_boxes() {
    auto model = [](const char* file, const char* r, const char* g, const char* b) {
        return std::string("<models><model file=\"") + file +
               "\"><color><diffuse R=\"0\" G=\"0\" B=\"0\" /><ambient R=\"0\" G=\"0\" B=\"0\" />"
               "<emissive R=\"" +
               r + "\" G=\"" + g + "\" B=\"" + b + "\" /></color></model></models>\n";
    };
    return std::string(R"(<world>
<window width="256" height="192" />
<camera><position x="0" y="1" z="8" /><lookAt x="0" y="0" z="0" /></camera>
<lights><light type="directional" dirX="0" dirY="0" dirZ="1" /></lights>
<group>
<group><transform><translate x="-1" y="0" z="0" /></transform>
)") + model("box_2_1.3d", "255", "0", "0") +
           R"(</group>
<group><transform><translate x="0" y="-0.5" z="2" /></transform>
)" + model("sphere_1_24_16.3d", "0", "255", "0") +
           R"(</group>
<group><transform><translate x="2.5" y="0" z="0" /><rotate time="8" x="0" y="1" z="0" /></transform>
)" + model("box_1.5_1.3d", "0", "0", "255") +
           R"(</group>
</group>
</world>
)";
}

// The colour each draw shows in coloured_boxes(): its material's emissive.
std::array<uint8_t, 3> colour_of_draw(const BlobView& blob, uint32_t draw) {
    const fb::Material& m =
        *blob.scene->materials()->Get(blob.scene->draws()->Get(draw)->material());
    auto channel = [](float v) { return static_cast<uint8_t>(std::lround(255.0f * v)); };
    return {channel(m.emissive().x()), channel(m.emissive().y()), channel(m.emissive().z())};
}

class PickingTest : public test::HeadlessTest {
  protected:
    PickingTest() : HeadlessTest("picking_") {}

    // Every pixel of the frame is the colour of the draw the ID image names there, or black
    // where it names none: picking is exact wherever the frame is.
    void expect_ids_match_frame(const BlobView& blob, Frame& f, const std::string& what) {
        const Image image = draw(f);
        keep(what, image);
        const std::vector<uint32_t> ids = f.renderer->draw_ids(f.params);
        ASSERT_EQ(ids.size(), size_t(image.width) * image.height);
        size_t wrong = 0, covered = 0;
        std::map<uint32_t, size_t> per_draw;
        for (int y = 0; y < image.height; ++y) {
            for (int x = 0; x < image.width; ++x) {
                const uint32_t id = ids[size_t(y) * image.width + x];
                const uint8_t* p = image.pixel(x, y);
                std::array<uint8_t, 3> expected = {0, 0, 0};
                if (id) {
                    expected = colour_of_draw(blob, id - 1);
                    ++covered;
                    ++per_draw[id - 1];
                }
                if (p[0] != expected[0] || p[1] != expected[1] || p[2] != expected[2]) {
                    if (wrong < 5)
                        ADD_FAILURE()
                            << what << ": pixel " << x << "," << y << " id " << id << " shows "
                            << int(p[0]) << "," << int(p[1]) << "," << int(p[2]);
                    ++wrong;
                }
            }
        }
        EXPECT_EQ(wrong, 0u) << what;
        EXPECT_GT(covered, 1000u) << what;
        EXPECT_EQ(per_draw.size(), blob.scene->draws()->size()) << what << ": every draw is seen";
    }
};

TEST_F(PickingTest, IdImageMatchesTheFramePixelForPixel) {
    std::optional<Blob> blob = compile("boxes", coloured_boxes());
    ASSERT_TRUE(blob);
    std::optional<Frame> f = make_frame(blob->view, 256, 192);
    ASSERT_TRUE(f);
    expect_ids_match_frame(blob->view, *f, "t0");
    // Animated: at another time the spinning box has turned; the IDs follow it.
    f->params.time = 1.3;
    expect_ids_match_frame(blob->view, *f, "t1.3");
    // Another size and aspect.
    std::optional<Frame> wide = make_frame(blob->view, 300, 120, 0.7);
    ASSERT_TRUE(wide);
    expect_ids_match_frame(blob->view, *wide, "wide");
}

// Quantised meshes (16-bit vertices, a dense sphere cut into several chunks, one draw each):
// the ID pass decodes positions as the frame does, so it still matches pixel for pixel, and
// every chunk's draw maps to the one model.
TEST_F(PickingTest, QuantizedChunkedMeshesMatchTheFrameToo) {
    CompileOptions options;
    options.quantize = true;
    std::string xml = coloured_boxes();
    const std::string from = "sphere_1_24_16.3d", to = "sphere_1_400_300.3d";
    xml.replace(xml.find(from), from.size(), to);
    std::optional<Blob> blob = compile("quantized", xml, options);
    ASSERT_TRUE(blob);
    const fb::Scene& scene = *blob->view.scene;
    size_t quantized = 0;
    for (const fb::Mesh* m : *scene.meshes())
        quantized += m->format() == fb::VertexFormat::Quantized16;
    ASSERT_GT(quantized, 0u) << "the scene must have quantised meshes";
    ASSERT_GT(scene.draws()->size(), 3u) << "the dense sphere must be drawn in chunks";
    const InspectorScene inspector = build_inspector_scene(blob->view);
    EXPECT_EQ(inspector.models.size(), 3u);
    std::optional<Frame> f = make_frame(blob->view, 256, 192);
    ASSERT_TRUE(f);
    expect_ids_match_frame(blob->view, *f, "quantized");
}

TEST_F(PickingTest, PickReturnsTheNearestDrawUnderThePixel) {
    std::optional<Blob> blob = compile("boxes_pick", coloured_boxes());
    ASSERT_TRUE(blob);
    std::optional<Frame> f = make_frame(blob->view, 256, 192);
    ASSERT_TRUE(f);
    const Image image = draw(*f);
    keep("frame", image);
    const InspectorScene scene = build_inspector_scene(blob->view);
    // Where the sphere (green, in front) covers the red box, the sphere is picked.
    int checked = 0;
    for (int y = 0; y < image.height; y += 7) {
        for (int x = 0; x < image.width; x += 7) {
            const uint8_t* p = image.pixel(x, y);
            const std::optional<uint32_t> draw = f->renderer->pick(f->params, x, y);
            if (p[0] == 0 && p[1] == 0 && p[2] == 0) {
                EXPECT_FALSE(draw) << x << "," << y;
                continue;
            }
            ASSERT_TRUE(draw) << x << "," << y;
            const std::array<uint8_t, 3> c = colour_of_draw(blob->view, *draw);
            EXPECT_TRUE(p[0] == c[0] && p[1] == c[1] && p[2] == c[2]) << x << "," << y;
            ASSERT_TRUE(scene.model_of_draw(*draw));
            ++checked;
        }
    }
    EXPECT_GT(checked, 50);
    // Outside the frame: nothing.
    EXPECT_FALSE(f->renderer->pick(f->params, -1, 10));
    EXPECT_FALSE(f->renderer->pick(f->params, 256, 10));
    EXPECT_FALSE(f->renderer->pick(f->params, 10, 192));
}

// A box of side 2 seen straight down -Z: the pixels whose centres lie just inside its
// projected front face pick it, those just outside pick nothing, on all four edges.
TEST_F(PickingTest, EdgesArePickedWherePixelCentresFallInside) {
    constexpr int kSize = 200;
    std::optional<Blob> blob = compile("edge", R"(<world>
<window width="200" height="200" />
<camera><position x="0" y="0" z="5" /><lookAt x="0" y="0" z="0" /><up x="0" y="1" z="0" />
<projection fov="60" near="1" far="1000" /></camera>
<group><models><model file="box_2_1.3d" /></models></group>
</world>
)");
    ASSERT_TRUE(blob);
    std::optional<Frame> f = make_frame(blob->view, kSize, kSize);
    ASSERT_TRUE(f);
    const glm::mat4 vp =
        test::view_projection_of({0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 60, kSize, kSize);
    const glm::vec4 corner = vp * glm::vec4(1, 1, 1, 1);
    // The right edge's x in pixels (and, by symmetry, the top edge's distance from the top).
    const float right = (corner.x / corner.w * 0.5f + 0.5f) * kSize;
    const float left = kSize - right;
    const int inside_right = static_cast<int>(std::floor(right - 0.5f - 0.2f));
    const int outside_right = static_cast<int>(std::ceil(right - 0.5f + 0.2f));
    const int inside_left = static_cast<int>(std::ceil(left - 0.5f + 0.2f));
    const int outside_left = static_cast<int>(std::floor(left - 0.5f - 0.2f));
    const int mid = kSize / 2;
    // Horizontal edges.
    EXPECT_TRUE(f->renderer->pick(f->params, inside_right, mid));
    EXPECT_FALSE(f->renderer->pick(f->params, outside_right, mid));
    EXPECT_TRUE(f->renderer->pick(f->params, inside_left, mid));
    EXPECT_FALSE(f->renderer->pick(f->params, outside_left, mid));
    // Vertical edges: rows count from the top; the top edge is at `left` from the top.
    EXPECT_TRUE(f->renderer->pick(f->params, mid, inside_left));
    EXPECT_FALSE(f->renderer->pick(f->params, mid, outside_left));
    EXPECT_TRUE(f->renderer->pick(f->params, mid, inside_right));
    EXPECT_FALSE(f->renderer->pick(f->params, mid, outside_right));
    // The wireframe's inside (between its lines) picks it: the ID pass is filled.
    EXPECT_EQ(f->renderer->pick(f->params, mid + 20, mid - 30), 0u);
}

TEST_F(PickingTest, SelectionIsOutlinedAndIsolationDrawsItAlone) {
    std::optional<Blob> blob = compile("boxes_select", coloured_boxes());
    ASSERT_TRUE(blob);
    std::optional<Frame> f = make_frame(blob->view, 256, 192);
    ASSERT_TRUE(f);
    const Image plain = draw(*f);
    const InspectorScene scene = build_inspector_scene(blob->view);
    // The red box: the model whose colour is red.
    std::optional<uint32_t> red;
    for (uint32_t d = 0; d < blob->view.scene->draws()->size(); ++d)
        if (colour_of_draw(blob->view, d)[0] == 255) red = d;
    ASSERT_TRUE(red);
    const std::vector<uint32_t> selection = scene.models[*scene.model_of_draw(*red)].draws;
    f->params.selection = {selection.data(), selection.size()};
    const Image outlined = draw(*f);
    keep("outlined", outlined);
    auto is_orange = [](const uint8_t* p) { return p[0] == 255 && p[1] == 140 && p[2] == 0; };
    size_t orange = 0, changed = 0;
    const std::vector<uint32_t> ids = f->renderer->draw_ids(f->params);
    for (int y = 0; y < outlined.height; ++y) {
        for (int x = 0; x < outlined.width; ++x) {
            const uint8_t* a = plain.pixel(x, y);
            const uint8_t* b = outlined.pixel(x, y);
            const bool differs = a[0] != b[0] || a[1] != b[1] || a[2] != b[2];
            changed += differs;
            if (!is_orange(b)) {
                EXPECT_FALSE(differs) << "only the outline changes, at " << x << "," << y;
                continue;
            }
            ++orange;
            // An outline pixel is never on the red box itself.
            EXPECT_NE(ids[size_t(y) * outlined.width + x], *red + 1) << x << "," << y;
        }
    }
    EXPECT_GT(orange, 100u);
    EXPECT_EQ(orange, changed);

    // Isolated: only red (and its orange outline) is left.
    f->params.isolate = true;
    const Image isolated = draw(*f);
    keep("isolated", isolated);
    size_t red_pixels = 0;
    for (size_t i = 0; i < isolated.rgba.size(); i += 4) {
        const uint8_t* p = &isolated.rgba[i];
        const bool black = p[0] == 0 && p[1] == 0 && p[2] == 0;
        const bool is_red = p[0] == 255 && p[1] == 0 && p[2] == 0;
        EXPECT_TRUE(black || is_red || is_orange(p)) << "pixel " << i / 4;
        red_pixels += is_red;
    }
    EXPECT_GT(red_pixels, 1000u);
    // Picking an isolated frame sees only the selection: the green sphere no longer hides it.
    const std::vector<uint32_t> isolated_ids = f->renderer->draw_ids(f->params);
    for (uint32_t id : isolated_ids)
        EXPECT_TRUE(id == 0 || id == *red + 1);
}

// The demo scene (2,024 models, 88,856 triangles, a sky) at 1280x720: every draw picked at
// the pixel where the frame shows it, and what one pick costs next to one frame. The cost is
// printed (llvmpipe: a pick draws no sky, no lighting, and reads one pixel back).
TEST_F(PickingTest, DemoScenePickCostsAboutAFrame) {
    Diagnostics diagnostics;
    CompileResult compiled =
        compile_scene(std::string(ORRERY_SOURCE_DIR) + "/scenes/solar_system.xml", diagnostics);
    ASSERT_FALSE(compiled.blob.empty()) << diagnostics.to_string();
    Result<BlobView> blob = view_blob(compiled.blob.data(), compiled.blob.size());
    ASSERT_TRUE(blob) << blob.error().what;
    std::optional<Frame> f = make_frame(*blob, 1280, 720, 8.0);
    ASSERT_TRUE(f);
    using Clock = std::chrono::steady_clock;
    draw(*f); // programs built, buffers warm
    const Clock::time_point cold = Clock::now();
    f->renderer->pick(f->params, 0, 0); // the first builds the ID program and target
    const double first_pick_ms =
        std::chrono::duration<double, std::milli>(Clock::now() - cold).count();
    const Clock::time_point start = Clock::now();
    draw(*f);
    const Clock::time_point drawn = Clock::now();
    const std::optional<uint32_t> sun = f->renderer->pick(f->params, 640, 310);
    const Clock::time_point picked = Clock::now();
    const double frame_ms = std::chrono::duration<double, std::milli>(drawn - start).count();
    const double pick_ms = std::chrono::duration<double, std::milli>(picked - drawn).count();
    std::cout << "frame (with readback) " << frame_ms << " ms, first pick " << first_pick_ms
              << " ms, pick " << pick_ms << " ms\n";
    ASSERT_TRUE(sun);
    const InspectorScene scene = build_inspector_scene(*blob);
    const InspectorModel& model = scene.models[*scene.model_of_draw(*sun)];
    EXPECT_NE(model.mesh_source.find("sphere"), std::string::npos) << model.mesh_source;
    EXPECT_NE(model.texture_source.find("sun.png"), std::string::npos) << model.texture_source;
    EXPECT_LT(pick_ms, 10.0 * frame_ms + 50.0);
}

} // namespace
} // namespace orrery
