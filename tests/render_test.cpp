// Headless pixel tests: the same path as `orrery render` (compile_scene → blob → load_blob →
// render_image on a surfaceless EGL context), with every expectation computed independently
// from the scene's numbers through glm::lookAt and glm::perspective.
#include "blob/blob.h"
#include "compile.h"
#include "gl/gl_handles.h"
#include "gl/shaders.h"
#include "headless/frame_bench.h"
#include "headless/headless.h"
#include "render_helpers.h"
#include "test_util.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace orrery {
namespace {

using test::inside;
using test::pixel_of;
using test::tmp_path;

// ---------------------------------------------------------------------------------------------
// Colours and pixel queries.

struct Rgb {
    uint8_t r, g, b;
};
constexpr Rgb kBlack{0, 0, 0};
constexpr Rgb kWhite{255, 255, 255};
constexpr Rgb kRed{255, 0, 0};
constexpr Rgb kGreen{0, 255, 0};
constexpr Rgb kBlue{0, 0, 255};

// Exactly that colour, fully opaque.
bool is(const Image& image, int x, int y, Rgb c) {
    if (!inside(image, x, y)) return false;
    const uint8_t* p = image.pixel(x, y);
    return p[0] == c.r && p[1] == c.g && p[2] == c.b && p[3] == 255;
}

// Some pixel within `radius` (Chebyshev) of (x, y) is exactly `c`.
bool has_near(const Image& image, int x, int y, Rgb c, int radius = 1) {
    for (int dy = -radius; dy <= radius; ++dy)
        for (int dx = -radius; dx <= radius; ++dx)
            if (is(image, x + dx, y + dy, c)) return true;
    return false;
}

int count(const Image& image, Rgb c) {
    int n = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            n += is(image, x, y, c);
    return n;
}

std::string describe(const Image& image, int x, int y) {
    if (!inside(image, x, y)) return "(outside)";
    const uint8_t* p = image.pixel(x, y);
    std::ostringstream out;
    out << "(" << int(p[0]) << "," << int(p[1]) << "," << int(p[2]) << "," << int(p[3]) << ")";
    return out.str();
}

// The bounding box of every pixel of colour `c`, inclusive; empty when there is none.
struct PixelBox {
    int min_x = 1 << 30, min_y = 1 << 30, max_x = -1, max_y = -1;
    bool empty() const { return max_x < 0; }
    double centre_x() const { return 0.5 * (min_x + max_x + 1); }
    double centre_y() const { return 0.5 * (min_y + max_y + 1); }
};

PixelBox bounding_box(const Image& image, Rgb c) {
    PixelBox box;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            if (is(image, x, y, c)) {
                box.min_x = std::min(box.min_x, x);
                box.min_y = std::min(box.min_y, y);
                box.max_x = std::max(box.max_x, x);
                box.max_y = std::max(box.max_y, y);
            }
    return box;
}

// ---------------------------------------------------------------------------------------------
// The expected projection, computed here from the scene's numbers (not through the runtime).

struct View {
    glm::mat4 view_projection{1.0f};
    int width = 0, height = 0;

    // Image coordinates, continuous: x to the right, y down, (0, 0) the top-left corner of the
    // top-left pixel; pixel (i, j) covers [i, i+1) × [j, j+1).
    glm::vec2 project(const glm::vec3& p) const {
        return test::image_point(view_projection, p, width, height);
    }
    bool in_front(const glm::vec3& p) const {
        return (view_projection * glm::vec4(p, 1.0f)).w > 0.0f;
    }
};

View make_view(glm::vec3 position, glm::vec3 target, glm::vec3 up, float fov_degrees, int width,
               int height, float near_plane = 1.0f, float far_plane = 1000.0f) {
    View v;
    v.width = width;
    v.height = height;
    v.view_projection = test::view_projection_of(position, target, up, fov_degrees, width, height,
                                                 near_plane, far_plane);
    return v;
}

// Distance from the centre of pixel (x, y) to the infinite line through a and b.
double distance_to_line(int x, int y, glm::vec2 a, glm::vec2 b) {
    const glm::dvec2 p(x + 0.5, y + 0.5), d(b - a);
    const glm::dvec2 ap = p - glm::dvec2(a);
    return std::abs(d.x * ap.y - d.y * ap.x) / std::sqrt(d.x * d.x + d.y * d.y);
}

// ---------------------------------------------------------------------------------------------
// Scene text.

std::string vec_xml(const char* tag, glm::vec3 v) {
    std::ostringstream out;
    out << "<" << tag << " x=\"" << v.x << "\" y=\"" << v.y << "\" z=\"" << v.z << "\" />";
    return out.str();
}

std::string world_xml(int width, int height, glm::vec3 position, glm::vec3 target, glm::vec3 up,
                      const std::string& groups, float fov = 60.0f) {
    std::ostringstream out;
    out << "<world>\n"
        << "  <window width=\"" << width << "\" height=\"" << height << "\" />\n"
        << "  <camera>\n"
        << "    " << vec_xml("position", position) << "\n"
        << "    " << vec_xml("lookAt", target) << "\n"
        << "    " << vec_xml("up", up) << "\n"
        << "    <projection fov=\"" << fov << "\" near=\"1\" far=\"1000\" />\n"
        << "  </camera>\n"
        << groups << "</world>\n";
    return out.str();
}

std::string model_group(const std::string& model, const std::string& transforms = "") {
    std::string out = "  <group>\n";
    if (!transforms.empty()) out += "    <transform>" + transforms + "</transform>\n";
    out += "    <models><model file=\"" + model + "\" /></models>\n  </group>\n";
    return out;
}

// ---------------------------------------------------------------------------------------------
// The fixture: one headless context for the whole suite, as `orrery render` has one.

class RenderTest : public test::HeadlessTest {
  protected:
    RenderTest() : HeadlessTest("render_") {}

    std::optional<RenderResult> render(const std::string& name, const BlobView& scene, int width,
                                       int height, bool axes = false) {
        RenderRequest request;
        request.width = width;
        request.height = height;
        request.axes = axes;
        return render_and_keep(name, scene, request);
    }
};

// Every pixel is exactly black or exactly white and opaque; returns how many are neither.
int count_other_colours(const Image& image) {
    return image.width * image.height - count(image, kBlack) - count(image, kWhite);
}

// ---------------------------------------------------------------------------------------------

// llvmpipe's vertex fetch reaches 2 GiB from a buffer's start and no further (issue 9, goal 6:
// the 4 x 4096² spheres' 2,146,434,432 bytes of vertices render, 2,148,532,096 crashed it).
TEST(VertexFetchLimit, TwoGiBOnSoftwareRasterisers) {
    const std::string llvmpipe = "llvmpipe (LLVM 15.0.6, 256 bits)";
    EXPECT_TRUE(vertex_array_drawable(llvmpipe, 67076076, 32));
    EXPECT_FALSE(vertex_array_drawable(llvmpipe, 67141628, 32));
    EXPECT_TRUE(vertex_array_drawable(llvmpipe, uint64_t(1) << 26, 32)); // exactly 2 GiB
    EXPECT_FALSE(vertex_array_drawable(llvmpipe, (uint64_t(1) << 26) + 1, 32));
    EXPECT_TRUE(vertex_array_drawable(llvmpipe, uint64_t(1) << 27, 16)); // quantised
    EXPECT_FALSE(vertex_array_drawable("softpipe", uint64_t(1) << 40, 16));
    EXPECT_TRUE(vertex_array_drawable("NVIDIA GeForce", uint64_t(1) << 40, 32));
    EXPECT_TRUE(vertex_array_drawable(llvmpipe, 0, 32));
}

TEST_F(RenderTest, ContextIsOpenGL45WithARendererName) {
    EXPECT_FALSE(context_->renderer_name().empty());
    std::cout << "GL_RENDERER: " << context_->renderer_name() << "\n";
}

// A box of side 2 seen straight down −Z: only its +Z face faces the camera, an outline square
// with one diagonal, exactly where the projection puts it.
TEST_F(RenderTest, BoxFrontFaceOutlineFallsOnProjectedEdges) {
    constexpr int kSize = 256;
    const glm::vec3 eye(0, 0, 5), target(0), up(0, 1, 0);
    std::optional<Blob> blob =
        compile("box_front", world_xml(kSize, kSize, eye, target, up, model_group("box_2_1.3d")));
    ASSERT_TRUE(blob);
    std::optional<RenderResult> result = render("box_front", blob->view, kSize, kSize);
    ASSERT_TRUE(result);
    const Image& image = result->image;
    ASSERT_EQ(image.width, kSize);
    ASSERT_EQ(image.height, kSize);
    ASSERT_EQ(image.rgba.size(), size_t(kSize) * kSize * 4);

    // The face at z = 1 is 4 units away; its half-side 1 lands at NDC 1 / (4 tan 30°).
    const double ndc = 1.0 / (4.0 * std::tan(glm::radians(30.0)));
    const double left = (0.5 - 0.5 * ndc) * kSize, right = (0.5 + 0.5 * ndc) * kSize;
    const double top = left, bottom = right; // square viewport, centred
    const View view = make_view(eye, target, up, 60.0f, kSize, kSize);
    const glm::vec2 top_left = view.project({-1, 1, 1}), bottom_right = view.project({1, -1, 1});
    ASSERT_NEAR(top_left.x, left, 1e-3);
    ASSERT_NEAR(top_left.y, top, 1e-3);
    ASSERT_NEAR(bottom_right.x, right, 1e-3);
    ASSERT_NEAR(bottom_right.y, bottom, 1e-3);
    const int l = pixel_of(float(left)), r = pixel_of(float(right));
    const int t = pixel_of(float(top)), b = pixel_of(float(bottom));

    EXPECT_EQ(count_other_colours(image), 0) << "only black and white, nothing blended";
    EXPECT_GT(count(image, kWhite), 4 * (r - l)) << "the outline is drawn";

    // The four edges, all along their length.
    for (int y = t + 3; y <= b - 3; ++y) {
        EXPECT_TRUE(has_near(image, l, y, kWhite)) << "left edge, row " << y << ", column " << l;
        EXPECT_TRUE(has_near(image, r, y, kWhite)) << "right edge, row " << y << ", column " << r;
    }
    for (int x = l + 3; x <= r - 3; ++x) {
        EXPECT_TRUE(has_near(image, x, t, kWhite)) << "top edge, column " << x << ", row " << t;
        EXPECT_TRUE(has_near(image, x, b, kWhite)) << "bottom edge, column " << x << ", row " << b;
    }

    // The face is split along the diagonal joining its lowest corner (−1, −1) to its highest
    // (1, 1): bottom-left to top-right on screen. The other diagonal is not drawn.
    const glm::vec2 low = view.project({-1, -1, 1}), high = view.project({1, 1, 1});
    for (float s = 0.1f; s < 0.95f; s += 0.05f) {
        const glm::vec2 p = low + s * (high - low);
        EXPECT_TRUE(has_near(image, pixel_of(p.x), pixel_of(p.y), kWhite))
            << "diagonal at " << s << ": " << describe(image, pixel_of(p.x), pixel_of(p.y));
    }
    const glm::vec2 other_a = view.project({-1, 1, 1}), other_b = view.project({1, -1, 1});
    for (float s : {0.2f, 0.3f, 0.7f, 0.8f}) {
        const glm::vec2 p = other_a + s * (other_b - other_a);
        EXPECT_FALSE(has_near(image, pixel_of(p.x), pixel_of(p.y), kWhite, 2))
            << "the other diagonal at " << s << " is not drawn";
    }

    // Inside the face, away from the edges and the diagonal, and all around it: black.
    int wrong_inside = 0, wrong_outside = 0;
    for (int y = 0; y < kSize; ++y) {
        for (int x = 0; x < kSize; ++x) {
            const bool inner = x > l + 2 && x < r - 2 && y > t + 2 && y < b - 2;
            const bool outer = x < l - 2 || x > r + 2 || y < t - 2 || y > b + 2;
            if (inner && distance_to_line(x, y, low, high) > 2.0)
                wrong_inside += !is(image, x, y, kBlack);
            if (outer) wrong_outside += !is(image, x, y, kBlack);
        }
    }
    EXPECT_EQ(wrong_inside, 0) << "non-black pixels inside the face, off its diagonal";
    EXPECT_EQ(wrong_outside, 0) << "non-black pixels outside the box's outline";

    // The box is 12 triangles; without lights it is one batch.
    EXPECT_EQ(result->triangles, 12u);
    EXPECT_EQ(result->draw_calls, blob->scene->batches()->size());
}

TEST_F(RenderTest, BackgroundIsExactlyOpaqueBlack) {
    std::optional<Blob> blob =
        compile("background",
                world_xml(64, 64, {0, 0, 5}, {0, 0, 0}, {0, 1, 0}, model_group("box_2_1.3d")));
    ASSERT_TRUE(blob);
    std::optional<RenderResult> result = render("background", blob->view, 64, 64);
    ASSERT_TRUE(result);
    for (auto [x, y] : {std::pair{0, 0}, {63, 0}, {0, 63}, {63, 63}, {32, 5}, {5, 32}})
        EXPECT_TRUE(is(result->image, x, y, kBlack))
            << "pixel " << x << "," << y << " is " << describe(result->image, x, y);
    EXPECT_GT(count(result->image, kBlack), 64 * 64 / 2);
    EXPECT_GT(count(result->image, kWhite), 0);
    EXPECT_EQ(count_other_colours(result->image), 0);
}

// The axes from −100 to 100: X red, Y green, Z blue, each on the 2D line its projection gives.
TEST_F(RenderTest, AxesAreRedGreenBlueAlongTheirProjections) {
    constexpr int kSize = 256;
    const glm::vec3 eye(5, 5, 5), target(0), up(0, 1, 0);
    // One box, behind the camera where it is clipped away: the frame shows the axes alone.
    // (A scene with no model at all would do, but see EmptySceneRendersBlack.)
    std::optional<Blob> blob = compile(
        "axes", world_xml(kSize, kSize, eye, target, up,
                          model_group("box_1_1.3d", R"(<translate x="20" y="20" z="20" />)")));
    ASSERT_TRUE(blob);
    std::optional<RenderResult> with = render("axes_on", blob->view, kSize, kSize, true);
    std::optional<RenderResult> without = render("axes_off", blob->view, kSize, kSize, false);
    ASSERT_TRUE(with && without);
    const Image& image = with->image;
    EXPECT_EQ(with->draw_calls, blob->scene->batches()->size() + 1) << "the axes: one more call";
    EXPECT_EQ(without->draw_calls, blob->scene->batches()->size());
    EXPECT_EQ(count(without->image, kBlack), kSize * kSize) << "no axes unless asked";

    const View view = make_view(eye, target, up, 60.0f, kSize, kSize);
    const glm::vec2 origin = view.project(glm::vec3(0));
    const struct {
        glm::vec3 direction;
        Rgb colour;
        const char* name;
    } axes[] = {{{1, 0, 0}, kRed, "X"}, {{0, 1, 0}, kGreen, "Y"}, {{0, 0, 1}, kBlue, "Z"}};
    int other = kSize * kSize - count(image, kBlack);
    for (const auto& axis : axes) {
        SCOPED_TRACE(axis.name);
        const int pixels = count(image, axis.colour);
        other -= pixels;
        EXPECT_GT(pixels, kSize / 2) << "the axis is drawn across the frame";

        // Along the positive half: the axis colour at the projection of t·direction.
        int checked = 0;
        for (float s : {0.5f, 1.0f, 2.0f, 3.0f, 5.0f, 8.0f, 50.0f}) {
            const glm::vec3 p = s * axis.direction;
            if (!view.in_front(p)) continue;
            const glm::vec2 q = view.project(p);
            const int x = pixel_of(q.x), y = pixel_of(q.y);
            if (x < 2 || y < 2 || x >= kSize - 2 || y >= kSize - 2) continue;
            if (glm::length(q - origin) < 4.0f) continue; // where the three axes cross
            ++checked;
            EXPECT_TRUE(has_near(image, x, y, axis.colour))
                << "at " << s << " along the axis, pixel " << x << "," << y << " is "
                << describe(image, x, y);
        }
        EXPECT_GE(checked, 3) << "the test must see the positive half of the axis";

        // Every pixel of the axis colour lies on the axis's projected line.
        const glm::vec2 unit = view.project(axis.direction);
        int off_line = 0;
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x)
                if (is(image, x, y, axis.colour) && distance_to_line(x, y, origin, unit) > 1.5)
                    ++off_line;
        EXPECT_EQ(off_line, 0) << "pixels of the axis colour away from its projected line";
    }
    EXPECT_EQ(other, 0) << "pixels neither black nor an axis colour";
}

// A plane faces +Y: from above it draws its outline, from below it is culled entirely.
TEST_F(RenderTest, BackFacesAreCulled) {
    constexpr int kSize = 128;
    const std::string plane = model_group("plane_2_1.3d");
    std::optional<Blob> above =
        compile("plane_above", world_xml(kSize, kSize, {0, 5, 0}, {0, 0, 0}, {0, 0, -1}, plane));
    std::optional<Blob> below =
        compile("plane_below", world_xml(kSize, kSize, {0, -5, 0}, {0, 0, 0}, {0, 0, 1}, plane));
    ASSERT_TRUE(above && below);
    std::optional<RenderResult> from_above = render("above", above->view, kSize, kSize);
    std::optional<RenderResult> from_below = render("below", below->view, kSize, kSize);
    ASSERT_TRUE(from_above && from_below);

    EXPECT_EQ(count(from_below->image, kBlack), kSize * kSize)
        << "the plane's back face is seen from below and must be culled";
    EXPECT_EQ(from_below->triangles, 2u) << "culled by GL, still submitted";
    EXPECT_EQ(from_below->draw_calls, from_above->draw_calls);

    // From above: the square's corners at (±1, 0, ±1), 5 units away.
    const View view = make_view({0, 5, 0}, glm::vec3(0), {0, 0, -1}, 60.0f, kSize, kSize);
    const glm::vec2 a = view.project({-1, 0, -1}), c = view.project({1, 0, 1});
    const double expected_ndc = 1.0 / (5.0 * std::tan(glm::radians(30.0)));
    EXPECT_NEAR(c.x - a.x, expected_ndc * kSize, 1e-3);
    EXPECT_NEAR(c.y - a.y, expected_ndc * kSize, 1e-3) << "−Z is up on screen";
    const PixelBox box = bounding_box(from_above->image, kWhite);
    ASSERT_FALSE(box.empty()) << "the plane seen from above draws lines";
    EXPECT_NEAR(box.min_x, pixel_of(a.x), 1);
    EXPECT_NEAR(box.max_x, pixel_of(c.x), 1);
    EXPECT_NEAR(box.min_y, pixel_of(a.y), 1);
    EXPECT_NEAR(box.max_y, pixel_of(c.y), 1);
    EXPECT_EQ(count_other_colours(from_above->image), 0);
}

// One order of transforms: its XML, the matrix it should make and where that puts the plane.
struct TransformCase {
    const char* name;
    std::string transforms;
    glm::mat4 model;
    glm::vec3 centre;
};

// The plane's footprint on screen, its corners through `model`: the smallest and largest x, y.
struct Footprint {
    glm::vec2 lo{1e9f}, hi{-1e9f};
};

Footprint projected_plane(const View& view, const glm::mat4& model) {
    Footprint f;
    for (glm::vec3 corner :
         {glm::vec3(-1, 0, -1), glm::vec3(1, 0, -1), glm::vec3(1, 0, 1), glm::vec3(-1, 0, 1)}) {
        const glm::vec2 p = view.project(glm::vec3(model * glm::vec4(corner, 1.0f)));
        f.lo = glm::min(f.lo, p);
        f.hi = glm::max(f.hi, p);
    }
    return f;
}

// The white pixels' box matches the expected footprint, whose middle is the case's centre.
void expect_plane_where_the_matrix_says(const View& view, const TransformCase& c,
                                        const PixelBox& box) {
    const auto [lo, hi] = projected_plane(view, c.model);
    const glm::vec2 centre = view.project(c.centre);
    EXPECT_NEAR(0.5f * (lo.x + hi.x), centre.x, 1e-3);
    EXPECT_NEAR(0.5f * (lo.y + hi.y), centre.y, 1e-3);

    ASSERT_FALSE(box.empty());
    EXPECT_NEAR(box.min_x, pixel_of(lo.x), 1);
    EXPECT_NEAR(box.max_x, pixel_of(hi.x), 1);
    EXPECT_NEAR(box.min_y, pixel_of(lo.y), 1);
    EXPECT_NEAR(box.max_y, pixel_of(hi.y), 1);
    EXPECT_NEAR(box.centre_x(), centre.x, 1.0);
    EXPECT_NEAR(box.centre_y(), centre.y, 1.0);
}

// How many of four points along the mesh's diagonal from `from` to `to` (in its own frame,
// carried by `model`) have white pixels near them.
int diagonal_drawn(const View& view, const Image& image, const glm::mat4& model, glm::vec3 from,
                   glm::vec3 to) {
    int hits = 0;
    for (float s : {0.25f, 0.35f, 0.65f, 0.75f}) {
        const glm::vec3 local = from + s * (to - from);
        const glm::vec2 p = view.project(glm::vec3(model * glm::vec4(local, 1.0f)));
        hits += has_near(image, pixel_of(p.x), pixel_of(p.y), kWhite);
    }
    return hits;
}

// glTranslate then glRotate differs from glRotate then glTranslate: with a translation of 3
// along X and a quarter turn about Y, the first leaves the plane at (3, 0, 0), the second
// carries it to (0, 0, −3). Seen from above (−Z up on screen): right of centre, and above it.
TEST_F(RenderTest, TransformOrderPutsTheObjectWhereTheMatricesSay) {
    constexpr int kSize = 256;
    const glm::vec3 eye(0, 10, 0), target(0), up(0, 0, -1);
    const std::string translate_xml = R"(<translate x="3" y="0" z="0" />)";
    const std::string rotate_xml = R"(<rotate angle="90" x="0" y="1" z="0" />)";
    const glm::mat4 T = glm::translate(glm::mat4(1.0f), glm::vec3(3, 0, 0));
    const glm::mat4 R = glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), glm::vec3(0, 1, 0));
    const TransformCase cases[] = {
        {"translate_then_rotate", translate_xml + rotate_xml, T * R, {3, 0, 0}},
        {"rotate_then_translate", rotate_xml + translate_xml, R * T, {0, 0, -3}},
        {"translate_only", translate_xml, T, {3, 0, 0}},
    };
    const View view = make_view(eye, target, up, 60.0f, kSize, kSize);
    PixelBox boxes[3];
    Image images[3];
    for (int i = 0; i < 3; ++i) {
        const TransformCase& c = cases[i];
        SCOPED_TRACE(c.name);
        std::optional<Blob> blob =
            compile(c.name, world_xml(kSize, kSize, eye, target, up,
                                      model_group("plane_2_1.3d", c.transforms)));
        ASSERT_TRUE(blob);
        std::optional<RenderResult> result = render(c.name, blob->view, kSize, kSize);
        ASSERT_TRUE(result);
        images[i] = result->image;
        boxes[i] = bounding_box(result->image, kWhite);
        ASSERT_NO_FATAL_FAILURE(expect_plane_where_the_matrix_says(view, c, boxes[i]));
    }
    // Right of centre versus above it: far apart.
    EXPECT_GT(boxes[0].centre_x() - kSize / 2.0, 40.0);
    EXPECT_NEAR(boxes[0].centre_y(), kSize / 2.0, 1.0);
    EXPECT_NEAR(boxes[1].centre_x(), kSize / 2.0, 1.0);
    EXPECT_LT(boxes[1].centre_y() - kSize / 2.0, -40.0);

    // The quarter turn shows in the diagonal too: unrotated, the plane's diagonal joins its
    // corners (−1, −1) and (1, 1) in x, z; turned, it joins the other two. In each mesh's own
    // frame the drawn diagonal is the same one: (−1, −1) to (1, 1).
    for (int i = 0; i < 3; ++i) {
        SCOPED_TRACE(cases[i].name);
        EXPECT_EQ(diagonal_drawn(view, images[i], cases[i].model, {-1, 0, -1}, {1, 0, 1}), 4);
        EXPECT_EQ(diagonal_drawn(view, images[i], cases[i].model, {1, 0, -1}, {-1, 0, 1}), 0);
    }
    // So on screen the rotated plane's diagonal is the unrotated one's mirror image.
    EXPECT_EQ(diagonal_drawn(view, images[0], T, {1, 0, -1}, {-1, 0, 1}), 4);
    EXPECT_EQ(diagonal_drawn(view, images[2], T, {1, 0, -1}, {-1, 0, 1}), 0);
}

// A parent's transform applies to its children: a child group inherits the translation.
TEST_F(RenderTest, ChildGroupsInheritTheirParentsTransform) {
    constexpr int kSize = 256;
    const glm::vec3 eye(0, 10, 0), target(0), up(0, 0, -1);
    const std::string groups = R"(  <group>
    <transform><translate x="-2" y="0" z="0" /></transform>
    <group>
      <transform><translate x="0" y="0" z="2" /><scale x="0.5" y="1" z="0.5" /></transform>
      <models><model file="plane_2_1.3d" /></models>
    </group>
  </group>
)";
    std::optional<Blob> blob = compile("nested", world_xml(kSize, kSize, eye, target, up, groups));
    ASSERT_TRUE(blob);
    std::optional<RenderResult> result = render("nested", blob->view, kSize, kSize);
    ASSERT_TRUE(result);
    const View view = make_view(eye, target, up, 60.0f, kSize, kSize);
    // Corners (±1, 0, ±1) scaled by 0.5 in x, z and moved to (−2, 0, 2).
    const glm::vec2 lo = view.project({-2.5f, 0, 1.5f}), hi = view.project({-1.5f, 0, 2.5f});
    const PixelBox box = bounding_box(result->image, kWhite);
    ASSERT_FALSE(box.empty());
    EXPECT_NEAR(box.min_x, pixel_of(lo.x), 1);
    EXPECT_NEAR(box.max_x, pixel_of(hi.x), 1);
    EXPECT_NEAR(box.min_y, pixel_of(lo.y), 1);
    EXPECT_NEAR(box.max_y, pixel_of(hi.y), 1);
}

// The requested size is the image's size; the vertical field of view stays fixed, so a
// square stays square in pixels whatever the aspect.
TEST_F(RenderTest, RequestedSizeSetsTheImageAndKeepsTheAspect) {
    const glm::vec3 eye(0, 0, 5), target(0), up(0, 1, 0);
    std::optional<Blob> blob =
        compile("sizes", world_xml(200, 100, eye, target, up, model_group("box_2_1.3d")));
    ASSERT_TRUE(blob);
    const double ndc = 1.0 / (4.0 * std::tan(glm::radians(30.0)));
    for (auto [width, height] :
         {std::pair{0, 0}, {256, 256}, {320, 160}, {160, 320}, {97, 61}, {400, 300}}) {
        SCOPED_TRACE(std::to_string(width) + "x" + std::to_string(height));
        std::optional<RenderResult> result =
            render("size_" + std::to_string(width) + "x" + std::to_string(height), blob->view,
                   width, height);
        ASSERT_TRUE(result);
        const int w = width ? width : 200, h = height ? height : 100; // 0: the scene's window
        ASSERT_EQ(result->image.width, w);
        ASSERT_EQ(result->image.height, h);
        ASSERT_EQ(result->image.rgba.size(), size_t(w) * h * 4);

        const View view = make_view(eye, target, up, 60.0f, w, h);
        const glm::vec2 a = view.project({-1, 1, 1}), c = view.project({1, -1, 1});
        // The front face is ndc·height pixels tall and, with the aspect in the projection,
        // just as wide.
        EXPECT_NEAR(c.y - a.y, ndc * h, 1e-3);
        EXPECT_NEAR(c.x - a.x, ndc * h, 1e-3);
        const PixelBox box = bounding_box(result->image, kWhite);
        ASSERT_FALSE(box.empty());
        EXPECT_NEAR(box.min_x, pixel_of(a.x), 1);
        EXPECT_NEAR(box.max_x, pixel_of(c.x), 1);
        EXPECT_NEAR(box.min_y, pixel_of(a.y), 1);
        EXPECT_NEAR(box.max_y, pixel_of(c.y), 1);
        EXPECT_NEAR(box.max_x - box.min_x, box.max_y - box.min_y, 2) << "square, not stretched";
    }
}

TEST_F(RenderTest, TwoRendersOfOneSceneAreByteIdentical) {
    const std::string groups = model_group("sphere_1_8_8.3d") +
                               model_group("box_2_3.3d", R"(<translate x="2" y="0" z="0" />)");
    std::optional<Blob> blob =
        compile("repeat", world_xml(160, 120, {4, 3, 5}, {0, 0, 0}, {0, 1, 0}, groups));
    std::optional<Blob> other =
        compile("repeat_other",
                world_xml(160, 120, {0, 5, 0}, {0, 0, 0}, {0, 0, -1}, model_group("plane_2_2.3d")));
    ASSERT_TRUE(blob && other);
    std::optional<RenderResult> first = render("first", blob->view, 0, 0, true);
    std::optional<RenderResult> between = render("between", other->view, 0, 0, false);
    std::optional<RenderResult> second = render("second", blob->view, 0, 0, true);
    ASSERT_TRUE(first && between && second);
    EXPECT_GT(count(first->image, kWhite), 100);
    EXPECT_EQ(first->image.width, second->image.width);
    EXPECT_EQ(first->image.height, second->image.height);
    EXPECT_TRUE(first->image.rgba == second->image.rgba) << "the same scene rendered twice";
    EXPECT_FALSE(first->image.rgba == between->image.rgba);
}

// The compiled bytes verified in memory and the same bytes mapped from a file draw alike.
TEST_F(RenderTest, BlobInMemoryAndFromFileRenderAlike) {
    const std::string xml =
        world_xml(128, 128, {3, 4, 5}, {0, 0, 0}, {0, 1, 0}, model_group("cone_1_2_4_3.3d"));
    std::optional<Blob> blob = compile("memory", xml);
    ASSERT_TRUE(blob);
    Diagnostics diagnostics;
    CompileResult compiled = compile_scene(tmp_path("render_memory.xml"), diagnostics);
    ASSERT_FALSE(diagnostics.has_errors()) << diagnostics.to_string();
    // verify_blob wants 16-byte alignment: copy into storage aligned for it.
    std::vector<glm::vec4> storage((compiled.blob.size() + 15) / 16);
    std::memcpy(storage.data(), compiled.blob.data(), compiled.blob.size());
    const uint8_t* bytes = reinterpret_cast<const uint8_t*>(storage.data());
    ASSERT_TRUE(verify_blob(bytes, compiled.blob.size()));
    Result<BlobView> scene = view_blob(bytes, compiled.blob.size());
    ASSERT_TRUE(scene) << scene.error().what;
    std::optional<RenderResult> from_memory = render("memory", *scene, 0, 0, true);
    std::optional<RenderResult> from_file = render("file", blob->view, 0, 0, true);
    ASSERT_TRUE(from_memory && from_file);
    EXPECT_GT(count(from_file->image, kWhite), 50);
    EXPECT_TRUE(from_memory->image.rgba == from_file->image.rgba);
}

// draw_calls: one per batch plus one for the axes; triangles: every draw's, repeats included.
TEST_F(RenderTest, StatsCountBatchesAndTriangles) {
    const std::string groups =
        model_group("box_2_3.3d") +
        model_group("sphere_1_8_8.3d", R"(<translate x="3" y="0" z="0" />)") +
        model_group("cone_1_2_4_3.3d", R"(<translate x="-3" y="0" z="0" />)") +
        model_group("box_2_3.3d", R"(<translate x="0" y="3" z="0" />)") +
        model_group("plane_2_2.3d", R"(<translate x="0" y="-2" z="0" />)");
    std::optional<Blob> blob =
        compile("stats", world_xml(200, 200, {8, 6, 10}, {0, 0, 0}, {0, 1, 0}, groups));
    ASSERT_TRUE(blob);
    const fb::Scene& scene = *blob->scene;
    // box 2 3: 6 faces of 3×3 cells of 2; sphere 1 8 8: 8 slices × (2 caps + 6 bands of 2)
    // triangles; cone 1 2 4 3: 4 slices × (1 base + 3 stacks, the first 1 and the rest 2);
    // plane 2 2: 2×2 cells of 2.
    const uint64_t expected = 2 * 108 + 8 * (2 + 2 * 6) + 4 * 6 + 8;
    uint64_t in_blob = 0;
    for (const fb::DrawCommand* c : *scene.commands())
        in_blob += c->count() / 3;
    EXPECT_EQ(in_blob, expected) << "the blob's commands";
    EXPECT_EQ(scene.draws()->size(), 5u);

    std::optional<RenderResult> plain = render("stats", blob->view, 0, 0, false);
    std::optional<RenderResult> axes = render("stats_axes", blob->view, 0, 0, true);
    ASSERT_TRUE(plain && axes);
    ASSERT_GE(scene.batches()->size(), 1u);
    EXPECT_LE(scene.batches()->size(), scene.draws()->size());
    EXPECT_EQ(plain->draw_calls, scene.batches()->size());
    EXPECT_EQ(axes->draw_calls, scene.batches()->size() + 1);
    EXPECT_EQ(plain->triangles, expected);
    EXPECT_EQ(axes->triangles, expected);
    EXPECT_GT(count(plain->image, kWhite), 500);
    EXPECT_GT(count(axes->image, kRed), 0);
}

// A scene with nothing to draw renders black, with no draw calls, and without error.
//
// Fails at the time of writing: orreryc compiles such a scene (exit 0) but the runtime refuses
// the blob with "a GPU buffer is not 16-byte aligned". The blob writer aligns the vertex,
// index and command vectors with FlatBuffers' ForceVectorAlignment, which does nothing for a
// vector of length 0 (FlatBuffers 2.0.8), while verify_blob demands 16-byte alignment of those
// vectors even when they are empty.
TEST_F(RenderTest, EmptySceneRendersBlack) {
    for (auto [name, xml] : {
             std::pair<std::string, std::string>{
                 "empty_camera", world_xml(64, 48, {0, 0, 5}, {0, 0, 0}, {0, 1, 0}, "")},
             {"empty_group", world_xml(64, 48, {1, 2, 3}, {0, 0, 0}, {0, 1, 0},
                                       "  <group><transform><translate x=\"1\" y=\"0\" "
                                       "z=\"0\" /></transform></group>\n")},
             {"empty_world", "<world><window width=\"64\" height=\"48\" /></world>\n"},
         }) {
        SCOPED_TRACE(name);
        std::optional<Blob> blob = compile(name, xml);
        if (!blob) continue; // compile() has reported why; try the other cases
        EXPECT_EQ(blob->scene->commands()->size(), 0u);
        std::optional<RenderResult> result = render(name, blob->view, 0, 0, false);
        ASSERT_TRUE(result);
        EXPECT_EQ(result->image.width, 64);
        EXPECT_EQ(result->image.height, 48);
        EXPECT_EQ(count(result->image, kBlack), 64 * 48);
        EXPECT_EQ(result->draw_calls, 0u);
        EXPECT_EQ(result->triangles, 0u);
        std::optional<RenderResult> with_axes = render(name + "_axes", blob->view, 0, 0, true);
        ASSERT_TRUE(with_axes);
        EXPECT_EQ(with_axes->draw_calls, 1u);
        EXPECT_EQ(with_axes->triangles, 0u);
    }
}

// ---------------------------------------------------------------------------------------------
// Frustum culling on the GPU (FrameParams::cull): the same pixels, fewer triangles drawn.

// A rows x columns grid of groups spaced `spacing` apart on the XZ plane, alternating a sphere
// and a box (two meshes), every `lit_every`-th drawn as lines in a lit scene (another batch),
// every `spin_every`-th spinning about Y; `lights` adds a point light (the Lit pipelines).
std::string grid_scene(int rows, int columns, float spacing, const std::string& camera, bool lights,
                       int spin_every = 0) {
    std::ostringstream xml;
    xml << "<world>\n<window width=\"200\" height=\"150\" />\n" << camera << "\n";
    if (lights)
        xml << "<lights><light type=\"point\" posX=\"5\" posY=\"20\" posZ=\"5\" /></lights>\n";
    xml << "<group>\n";
    for (int i = 0; i < rows * columns; ++i) {
        const float x = (i % columns) * spacing - columns * spacing / 2;
        const float z = (i / columns) * spacing - rows * spacing / 2;
        xml << "<group><transform><translate x=\"" << x << "\" y=\"0\" z=\"" << z << "\" />";
        if (spin_every && i % spin_every == 0)
            xml << "<rotate time=\"" << 2 + i % 5 << "\" x=\"0\" y=\"1\" z=\"0\" />"
                << "<translate x=\"0.7\" y=\"0\" z=\"0\" />";
        xml << "</transform><models><model file=\"" << (i % 2 ? "box_1_2.3d" : "sphere_1_10_8.3d")
            << "\"" << (lights && i % 7 == 0 ? " lines=\"true\"" : "") << " /></models></group>\n";
    }
    xml << "</group>\n</world>\n";
    return xml.str();
}

// Looks at one corner of the grid from close by: most of it is behind or beside the camera.
const char* const kCornerCamera =
    "<camera><position x=\"-2\" y=\"3\" z=\"-2\" /><lookAt x=\"6\" y=\"0\" z=\"6\" />"
    "<projection fov=\"50\" near=\"0.5\" far=\"200\" /></camera>";

class CullTest : public test::HeadlessTest {
  protected:
    CullTest() : HeadlessTest("cull_") {}

    // Renders `scene` at `time` with and without culling and expects the same bytes.
    void expect_same_picture(const std::string& name, const BlobView& scene, double time) {
        RenderRequest request;
        request.time = time;
        std::optional<RenderResult> all = render_and_keep(name + "_all", scene, request);
        request.cull = true;
        std::optional<RenderResult> culled = render_and_keep(name + "_culled", scene, request);
        ASSERT_TRUE(all && culled);
        EXPECT_EQ(all->image.width, culled->image.width);
        EXPECT_TRUE(all->image.rgba == culled->image.rgba)
            << name << " at t = " << time << ": culling changed the picture";
        lit_pixels_ = 0;
        for (size_t i = 0; i < all->image.rgba.size(); i += 4)
            lit_pixels_ += all->image.rgba[i] | all->image.rgba[i + 1] | all->image.rgba[i + 2];
    }
    size_t lit_pixels_ = 0; // pixels not black in the last expect_same_picture
    // Triangles the GPU was given per frame (orrery bench's count), with or without culling.
    uint64_t triangles_drawn(const BlobView& scene, bool cull, double time = 0.0) {
        BenchRequest request;
        request.frames = 2;
        request.cull = cull;
        request.start_time = time;
        Result<BenchResult> r = bench_frames(scene, request);
        EXPECT_TRUE(r) << r.error().what;
        return r ? r->triangles_drawn : 0;
    }
    uint64_t triangles_in(const fb::Scene& scene) {
        uint64_t n = 0;
        for (const fb::DrawCommand* c : *scene.commands())
            n += c->count() / 3;
        return n;
    }
};

TEST_F(CullTest, MostlyOffScreenGridKeepsItsPictureAndDrawsFewerTriangles) {
    std::optional<Blob> blob = compile("grid", grid_scene(40, 40, 3.0f, kCornerCamera, false));
    ASSERT_TRUE(blob);
    expect_same_picture("grid", blob->view, 0.0);
    EXPECT_GT(lit_pixels_, 1000u);
    const uint64_t total = triangles_in(*blob->scene);
    EXPECT_EQ(triangles_drawn(blob->view, false), total);
    const uint64_t drawn = triangles_drawn(blob->view, true);
    EXPECT_GT(drawn, 0u);
    EXPECT_LT(drawn, total / 4) << drawn << " of " << total;
}

TEST_F(CullTest, LitBatchesAndAnimatedNodesKeepTheirPictures) {
    std::optional<Blob> blob =
        compile("lit_grid", grid_scene(24, 24, 3.0f, kCornerCamera, true, 3));
    ASSERT_TRUE(blob);
    ASSERT_GT(blob->scene->batches()->size(), 1u) << "lit and lit-lines batches";
    for (double t : {0.0, 0.7, 1.9, 3.3}) {
        expect_same_picture("lit_grid", blob->view, t);
        EXPECT_GT(lit_pixels_, 1000u);
    }
    EXPECT_LT(triangles_drawn(blob->view, true, 1.9), triangles_in(*blob->scene));
}

// Models all round the camera, one enclosing it, some crossing the near plane: nothing on
// screen is lost, including what the camera stands inside.
TEST_F(CullTest, ModelsAroundAndAcrossTheNearPlaneStay) {
    const std::string camera =
        "<camera><position x=\"0.3\" y=\"0.2\" z=\"0.1\" /><lookAt x=\"5\" y=\"0\" z=\"1\" />"
        "<projection fov=\"70\" near=\"0.4\" far=\"60\" /></camera>";
    std::string xml = grid_scene(8, 8, 1.5f, camera, false);
    // A big box round the camera, drawn as its inside faces would be: its front faces are
    // the ones behind the camera, so only the far walls show.
    xml.insert(xml.find("<group>\n") + 8,
               "<group><transform><scale x=\"-30\" y=\"30\" z=\"30\" /></transform>"
               "<models><model file=\"box_1_4.3d\" /></models></group>\n");
    std::optional<Blob> blob = compile("around", xml);
    ASSERT_TRUE(blob);
    expect_same_picture("around", blob->view, 0.0);
    EXPECT_GT(lit_pixels_, 1000u);
}

TEST_F(CullTest, NothingOnScreenDrawsNothing) {
    const std::string away =
        "<camera><position x=\"0\" y=\"50\" z=\"0\" /><lookAt x=\"0\" y=\"100\" z=\"1\" />"
        "</camera>";
    std::optional<Blob> blob = compile("away", grid_scene(10, 10, 3.0f, away, false));
    ASSERT_TRUE(blob);
    expect_same_picture("away", blob->view, 0.0);
    EXPECT_EQ(lit_pixels_, 0u);
    EXPECT_EQ(triangles_drawn(blob->view, true), 0u);
    EXPECT_EQ(triangles_drawn(blob->view, false), triangles_in(*blob->scene));
}

// More draws in a batch than one workgroup's 256, kept ones between culled ones: the prefix
// sum carries across rounds and the kept draws stay in their order. The kept boxes lie exactly
// on one another, each in its own colour, so the first drawn wins the depth test (GL_LESS)
// everywhere: a kept draw out of order would show another colour.
TEST_F(CullTest, BatchesLongerThanAWorkgroupCompactInOrder) {
    std::ostringstream xml;
    xml << "<world>\n<window width=\"120\" height=\"90\" />\n"
           "<camera><position x=\"3\" y=\"2\" z=\"4\" /><lookAt x=\"0\" y=\"0\" z=\"0\" />"
           "</camera>\n<group>\n";
    for (int i = 0; i < 700; ++i) {
        // Every third draw on screen, the others far to the side.
        const int x = i % 3 == 1 ? 0 : 500 + i;
        xml << "<group><transform><translate x=\"" << x << "\" y=\"0\" z=\"0\" /></transform>"
            << "<models><model file=\"box_2_2.3d\" r=\"" << (i * 37) % 256 << "\" g=\""
            << (i * 91) % 256 << "\" b=\"" << 40 + i % 200 << "\" /></models></group>\n";
    }
    xml << "</group>\n</world>\n";
    std::optional<Blob> blob = compile("long", xml.str());
    ASSERT_TRUE(blob);
    ASSERT_EQ(blob->scene->batches()->size(), 1u);
    ASSERT_EQ(blob->scene->commands()->size(), 700u);
    expect_same_picture("long", blob->view, 0.0);
    EXPECT_GT(lit_pixels_, 100u);
    EXPECT_EQ(triangles_drawn(blob->view, true), triangles_in(*blob->scene) / 700 * 233)
        << "233 of 700 boxes on screen";
}

// Every program, the debug views' and the culling pass's included, compiles and links: each
// GLSL name of the contract (gpu_contract.h) reaches it through the #define prelude.
TEST_F(RenderTest, EveryProgramBuildsWithTheContractPrelude) {
    for (int p = 0; p < int(ShaderProgram::Count); ++p) {
        Result<gl::Program> program = build_program(ShaderProgram(p));
        ASSERT_TRUE(program) << "program " << p << ": " << program.error().what;
        EXPECT_TRUE(glIsProgram(program->get())) << "program " << p;
    }
}

// A handle deletes its GL name when it goes, once: a moved-from handle holds nothing and a
// move into a handle deletes what that one held.
TEST_F(RenderTest, GlHandlesDeleteTheirNamesAndMoveSafely) {
    gl::Buffer a = gl::make_buffer(nullptr, 16);
    const uint32_t name = a.get();
    ASSERT_TRUE(glIsBuffer(name));
    gl::Buffer b = std::move(a);
    EXPECT_EQ(a.get(), 0u);
    EXPECT_EQ(b.get(), name);
    gl::Buffer c = gl::make_buffer(nullptr, 16);
    const uint32_t other = c.get();
    c = std::move(b);
    EXPECT_FALSE(glIsBuffer(other)) << "the name c held is deleted when another moves in";
    EXPECT_TRUE(glIsBuffer(name));
    c.reset();
    EXPECT_FALSE(glIsBuffer(name));
    uint32_t texture_name = 0;
    {
        const gl::Texture texture = gl::make_texture(GL_TEXTURE_2D);
        texture_name = texture.get();
        ASSERT_TRUE(glIsTexture(texture_name));
    }
    EXPECT_FALSE(glIsTexture(texture_name)) << "deleted at the end of its scope";
}

} // namespace
} // namespace orrery
