// Fidelity: what the pixels say against numbers worked out by hand from the scene, on the same
// path as `orrery render` (compile_scene → blob → load_blob → render_image on a surfaceless EGL
// context). Texture orientation on plane, box and sphere; the lighting equation's diffuse,
// ambient, emissive, specular and spot terms; normals under a non-uniform scale; animation
// positions and repeatability; batching; the polygon-mode override.
//
// Expected positions come from glm::lookAt and glm::perspective on the scene's numbers, expected
// colours from the fixed-function equation written out here, never from the runtime's code.
#include "blob/blob.h"
#include "compile.h"
#include "gl/renderer.h"
#include "headless/headless.h"
#include "render_helpers.h"
#include "test_util.h"
#include "view/camera.h"

#include <stb/stb_image_write.h>

#include <epoxy/gl.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat4x4.hpp>
#include <glm/trigonometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <functional>
#include <iomanip>
#include <iostream>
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
    int r, g, b;
};
constexpr Rgb kRed{255, 0, 0};
constexpr Rgb kGreen{0, 255, 0};
constexpr Rgb kBlue{0, 0, 255};
constexpr Rgb kYellow{255, 255, 0};

std::string name_of(Rgb c) {
    if (c.r == 255 && c.g == 0 && c.b == 0) return "red";
    if (c.r == 0 && c.g == 255 && c.b == 0) return "green";
    if (c.r == 0 && c.g == 0 && c.b == 255) return "blue";
    if (c.r == 255 && c.g == 255 && c.b == 0) return "yellow";
    std::ostringstream out;
    out << "(" << c.r << "," << c.g << "," << c.b << ")";
    return out.str();
}

Rgb at(const Image& image, int x, int y) {
    if (!inside(image, x, y)) return {-1, -1, -1};
    const uint8_t* p = image.pixel(x, y);
    return {p[0], p[1], p[2]};
}

std::string describe(const Image& image, int x, int y) {
    std::ostringstream out;
    out << "pixel " << x << "," << y << " is ";
    if (!inside(image, x, y)) return out.str() + "outside the image";
    out << name_of(at(image, x, y));
    return out.str();
}

// Every channel within `tolerance` of `c`.
bool near_colour(const Image& image, int x, int y, Rgb c, int tolerance = 3) {
    const Rgb p = at(image, x, y);
    return p.r >= 0 && std::abs(p.r - c.r) <= tolerance && std::abs(p.g - c.g) <= tolerance &&
           std::abs(p.b - c.b) <= tolerance;
}

bool is_black(const Image& image, int x, int y) {
    const Rgb p = at(image, x, y);
    return p.r == 0 && p.g == 0 && p.b == 0;
}

int count_if(const Image& image, const std::function<bool(Rgb)>& predicate) {
    int n = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            n += predicate(at(image, x, y));
    return n;
}

int count_exact(const Image& image, Rgb c) {
    return count_if(image, [&](Rgb p) { return p.r == c.r && p.g == c.g && p.b == c.b; });
}

int count_lit(const Image& image) {
    return count_if(image, [](Rgb p) { return p.r > 0 || p.g > 0 || p.b > 0; });
}

// The mean position of the pixel centres that satisfy `predicate`, and how many there are.
struct Centroid {
    glm::dvec2 position{0.0};
    int pixels = 0;
};

Centroid centroid_if(const Image& image, const std::function<bool(Rgb)>& predicate) {
    Centroid c;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            if (predicate(at(image, x, y))) {
                c.position += glm::dvec2(x + 0.5, y + 0.5);
                ++c.pixels;
            }
    if (c.pixels) c.position /= double(c.pixels);
    return c;
}

// ---------------------------------------------------------------------------------------------
// The expected projection, computed here from the scene's numbers (not through the runtime).

struct View {
    glm::mat4 view_projection{1.0f};
    int width = 0, height = 0;

    // Image coordinates: x right, y down, (0, 0) the top-left corner of the top-left pixel.
    glm::vec2 project(const glm::vec3& p) const {
        return test::image_point(view_projection, p, width, height);
    }
};

View make_view(glm::vec3 position, glm::vec3 target, glm::vec3 up, float fov_degrees, int width,
               int height) {
    View v;
    v.width = width;
    v.height = height;
    v.view_projection = test::view_projection_of(position, target, up, fov_degrees, width, height);
    return v;
}

// ---------------------------------------------------------------------------------------------
// Scene text.

struct CameraSpec {
    glm::vec3 position{0.0f, 0.0f, 5.0f};
    glm::vec3 target{0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float fov = 60.0f;
};

struct MaterialSpec {
    glm::vec3 diffuse{0.0f}, ambient{0.0f}, specular{0.0f}, emissive{0.0f};
    float shininess = 0.0f;
};

// Shows a texture unmodified: emissive 1 saturates the lit colour, which the texture scales.
MaterialSpec emissive_white() {
    MaterialSpec m;
    m.emissive = glm::vec3(255.0f);
    return m;
}

std::string number(double v) {
    std::ostringstream out;
    out << std::setprecision(9) << v;
    return out.str();
}

std::string xyz(const char* tag, glm::vec3 v) {
    return std::string("<") + tag + " x=\"" + number(v.x) + "\" y=\"" + number(v.y) + "\" z=\"" +
           number(v.z) + "\" />";
}

std::string rgb(const char* tag, glm::vec3 c) {
    return std::string("<") + tag + " R=\"" + number(c.x) + "\" G=\"" + number(c.y) + "\" B=\"" +
           number(c.z) + "\" />";
}

std::string directional(glm::vec3 towards_light) {
    return "<light type=\"directional\" dirx=\"" + number(towards_light.x) + "\" diry=\"" +
           number(towards_light.y) + "\" dirz=\"" + number(towards_light.z) + "\" />";
}

std::string spot(glm::vec3 position, glm::vec3 direction, double cutoff) {
    return "<light type=\"spot\" posx=\"" + number(position.x) + "\" posy=\"" + number(position.y) +
           "\" posz=\"" + number(position.z) + "\" dirx=\"" + number(direction.x) + "\" diry=\"" +
           number(direction.y) + "\" dirz=\"" + number(direction.z) + "\" cutoff=\"" +
           number(cutoff) + "\" />";
}

std::string model_xml(const std::string& file, const MaterialSpec& m,
                      const std::string& texture = "") {
    std::string out = "<model file=\"" + file + "\">";
    if (!texture.empty()) out += "<texture file=\"" + texture + "\" />";
    out += "<color>" + rgb("diffuse", m.diffuse) + rgb("ambient", m.ambient) +
           rgb("specular", m.specular) + rgb("emissive", m.emissive) + "<shininess value=\"" +
           number(m.shininess) + "\" /></color></model>";
    return out;
}

std::string group_xml(const std::string& models, const std::string& transforms = "") {
    std::string out = "  <group>\n";
    if (!transforms.empty()) out += "    <transform>" + transforms + "</transform>\n";
    out += "    <models>" + models + "</models>\n  </group>\n";
    return out;
}

std::string world_xml(int width, int height, const CameraSpec& camera, const std::string& lights,
                      const std::string& groups) {
    std::ostringstream out;
    out << "<world>\n"
        << "  <window width=\"" << width << "\" height=\"" << height << "\" />\n"
        << "  <camera>\n"
        << "    " << xyz("position", camera.position) << "\n"
        << "    " << xyz("lookAt", camera.target) << "\n"
        << "    " << xyz("up", camera.up) << "\n"
        << "    <projection fov=\"" << number(camera.fov) << "\" near=\"1\" far=\"1000\" />\n"
        << "  </camera>\n";
    if (!lights.empty()) out << "  <lights>" << lights << "</lights>\n";
    out << groups << "</world>\n";
    return out.str();
}

View view_of(const CameraSpec& c, int width, int height) {
    return make_view(c.position, c.target, c.up, c.fov, width, height);
}

// ---------------------------------------------------------------------------------------------
// The test texture: 64×64, quadrants as stored in the file (row 0 the top): top-left red,
// top-right green, bottom-left blue, bottom-right yellow.

constexpr int kTextureSize = 64;

Rgb quadrant_colour(int column, int row) {
    const bool right = column >= kTextureSize / 2, bottom = row >= kTextureSize / 2;
    return bottom ? (right ? kYellow : kBlue) : (right ? kGreen : kRed);
}

// What texture coordinate (u, v) shows, by the documented convention: u = 0 the image's left
// edge, v = 0 its bottom edge (GL's), v = 1 its top row.
Rgb texture_colour(double u, double v) {
    u -= std::floor(u);
    const int column = std::clamp(int(u * kTextureSize), 0, kTextureSize - 1);
    const int row = std::clamp(int((1.0 - v) * kTextureSize), 0, kTextureSize - 1);
    return quadrant_colour(column, row);
}

bool write_png_file(const std::string& path, int width, int height,
                    const std::function<Rgb(int, int)>& colour) {
    std::vector<uint8_t> pixels(size_t(width) * height * 3);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const Rgb c = colour(x, y);
            uint8_t* p = &pixels[(size_t(y) * width + x) * 3];
            p[0] = uint8_t(c.r);
            p[1] = uint8_t(c.g);
            p[2] = uint8_t(c.b);
        }
    return stbi_write_png(path.c_str(), width, height, 3, pixels.data(), width * 3) != 0;
}

// ---------------------------------------------------------------------------------------------
// Drawing with one Renderer many times: an offscreen target of our own, read back top row first
// as render_image does.

Image draw_with(Renderer& renderer, const fb::Scene& scene, const OffscreenTarget& target,
                int width, int height, double time) {
    target.bind();
    FrameParams params;
    params.view = view_matrix(scene_camera_pose(*scene.camera()));
    params.projection = projection_matrix(*scene.camera(), width, height);
    params.width = width;
    params.height = height;
    params.time = time;
    renderer.draw_frame(params);
    Image image = read_pixels(width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return image;
}

// ---------------------------------------------------------------------------------------------
// The fixture: one headless context for the whole suite.

class FidelityTest : public test::HeadlessTest {
  protected:
    FidelityTest() : HeadlessTest("fidelity_") {}

    static void SetUpTestSuite() {
        HeadlessTest::SetUpTestSuite();
        texture_written_ = write_png_file(tmp_path(kQuadrants), kTextureSize, kTextureSize,
                                          [](int x, int y) { return quadrant_colour(x, y); });
    }

    void SetUp() override {
        HeadlessTest::SetUp();
        if (HasFatalFailure()) return;
        ASSERT_TRUE(texture_written_) << "cannot write " << tmp_path(kQuadrants);
    }

    std::optional<RenderResult> render(const std::string& name, const BlobView& scene,
                                       RenderRequest request) {
        return render_and_keep(name, scene, request);
    }

    std::optional<RenderResult> render(const std::string& name, const BlobView& scene,
                                       Shading shading = Shading::Fragment, double time = 0.0,
                                       PolygonOverride polygon = PolygonOverride::Scene) {
        RenderRequest request;
        request.shading = shading;
        request.time = time;
        request.polygon = polygon;
        return render(name, scene, request);
    }

    static constexpr const char* kQuadrants = "fidelity_quadrants.png";
    inline static bool texture_written_ = false;
};

const char* shading_name(Shading s) {
    return s == Shading::Vertex ? "vertex" : "fragment";
}

// =============================================================================================
// 1. Texture orientation.

// A textured face seen square-on: the four points half-way to its corners show the image's
// four quadrants in the same places on screen as in the file.
struct FaceCase {
    const char* name;
    const char* model;
    CameraSpec camera;
    glm::vec3 centre; // the face's centre, in world space
};

void expect_upright(const Image& image, const View& view, const CameraSpec& camera,
                    glm::vec3 centre, float half) {
    const glm::vec3 forward = glm::normalize(camera.target - camera.position);
    const glm::vec3 right = glm::normalize(glm::cross(forward, camera.up));
    const glm::vec3 up = glm::cross(right, forward);
    const struct {
        float sx, sy; // screen right, screen up
        Rgb colour;
        const char* where;
    } corners[] = {{-1, 1, kRed, "top-left"},
                   {1, 1, kGreen, "top-right"},
                   {-1, -1, kBlue, "bottom-left"},
                   {1, -1, kYellow, "bottom-right"}};
    const glm::vec2 middle = view.project(centre);
    for (const auto& c : corners) {
        const glm::vec3 p = centre + half * (c.sx * right + c.sy * up);
        const glm::vec2 q = view.project(p);
        // The test's own geometry: the point is in that quadrant of the screen.
        ASSERT_EQ(q.x > middle.x, c.sx > 0) << c.where;
        ASSERT_EQ(q.y<middle.y, c.sy> 0) << c.where;
        const int x = pixel_of(q.x), y = pixel_of(q.y);
        EXPECT_TRUE(near_colour(image, x, y, c.colour))
            << "the " << c.where << " quadrant should be " << name_of(c.colour) << ": "
            << describe(image, x, y);
    }
}

TEST_F(FidelityTest, PlaneAndBoxFacesShowTheTextureUpright) {
    constexpr int kSize = 256;
    const FaceCase cases[] = {
        // The plane from above: +X right, −Z up on screen.
        {"plane_top", "plane_2_1.3d", {{0, 5, 0.001f}, {0, 0, 0}, {0, 0, -1}}, {0, 0, 0}},
        // Every box face from outside along its normal; the side faces with +Y up, the top
        // with −Z up and the bottom with +Z up (box.cpp).
        {"box_pz", "box_2_1.3d", {{0, 0, 5}, {0, 0, 0}, {0, 1, 0}}, {0, 0, 1}},
        {"box_nz", "box_2_1.3d", {{0, 0, -5}, {0, 0, 0}, {0, 1, 0}}, {0, 0, -1}},
        {"box_px", "box_2_1.3d", {{5, 0, 0}, {0, 0, 0}, {0, 1, 0}}, {1, 0, 0}},
        {"box_nx", "box_2_1.3d", {{-5, 0, 0}, {0, 0, 0}, {0, 1, 0}}, {-1, 0, 0}},
        {"box_py", "box_2_1.3d", {{0, 5, 0.001f}, {0, 0, 0}, {0, 0, -1}}, {0, 1, 0}},
        {"box_ny", "box_2_1.3d", {{0, -5, 0.001f}, {0, 0, 0}, {0, 0, 1}}, {0, -1, 0}},
    };
    for (const FaceCase& c : cases) {
        SCOPED_TRACE(c.name);
        std::optional<Blob> blob =
            compile(c.name, world_xml(kSize, kSize, c.camera, directional({0, 1, 0}),
                                      group_xml(model_xml(c.model, emissive_white(), kQuadrants))));
        ASSERT_TRUE(blob);
        ASSERT_EQ(blob->scene->textures()->size(), 1u);
        const View view = view_of(c.camera, kSize, kSize);
        for (Shading shading : {Shading::Vertex, Shading::Fragment}) {
            SCOPED_TRACE(shading_name(shading));
            std::optional<RenderResult> result =
                render(std::string(c.name) + "_" + shading_name(shading), blob->view, shading);
            ASSERT_TRUE(result);
            expect_upright(result->image, view, c.camera, c.centre, 0.5f);
        }
    }
}

// The sphere (sphere.cpp): u = slice / slices with slice 0 at +Z going towards +X, v from the
// south pole (0) to the north (1). Seen from +Z the seam u = 0 = 1 runs down the middle of the
// visible face: right of it u is just above 0 (the image's left edge: red above the equator,
// blue below), left of it u is just under 1 (the image's right edge: green above, yellow
// below). Seen from −Z the face's centre is u = 0.5, so the image appears whole and upright:
// red top-left, green top-right, blue bottom-left, yellow bottom-right. Seen from +X the visible
// face is u in (0, 0.5): the image's left half, red above and blue below.
TEST_F(FidelityTest, SphereWrapsTheTextureFromTheSeamAtPlusZTowardsPlusX) {
    constexpr int kSize = 256;
    const glm::vec3 origin(0.0f);
    struct Sample {
        double theta, phi; // degrees: around from +Z towards +X, latitude
        Rgb colour;        // as worked out above, by hand
    };
    const struct {
        const char* name;
        CameraSpec camera;
        std::vector<Sample> samples;
    } cases[] = {
        {"from_pz",
         {{0, 0, 5}, origin, {0, 1, 0}},
         {{40, 30, kRed},
          {40, -30, kBlue},
          {-40, 30, kGreen},
          {-40, -30, kYellow},
          {8, 20, kRed},
          {-8, 20, kGreen},
          {8, -20, kBlue},
          {-8, -20, kYellow}}},
        {"from_nz",
         {{0, 0, -5}, origin, {0, 1, 0}},
         {{140, 30, kRed}, {220, 30, kGreen}, {140, -30, kBlue}, {220, -30, kYellow}}},
        {"from_px",
         {{5, 0, 0}, origin, {0, 1, 0}},
         {{50, 30, kRed}, {130, 30, kRed}, {50, -30, kBlue}, {130, -30, kBlue}}},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.name);
        std::optional<Blob> seen = compile(
            std::string("sphere_") + c.name,
            world_xml(kSize, kSize, c.camera, directional({0, 0, 1}),
                      group_xml(model_xml("sphere_1_32_16.3d", emissive_white(), kQuadrants))));
        ASSERT_TRUE(seen);
        const View view = view_of(c.camera, kSize, kSize);
        const glm::vec3 forward = glm::normalize(c.camera.target - c.camera.position);
        const glm::vec3 right = glm::normalize(glm::cross(forward, c.camera.up));
        const glm::vec2 middle = view.project(origin);
        for (Shading shading : {Shading::Vertex, Shading::Fragment}) {
            SCOPED_TRACE(shading_name(shading));
            std::optional<RenderResult> result = render(
                std::string("sphere_") + c.name + "_" + shading_name(shading), seen->view, shading);
            ASSERT_TRUE(result);
            for (const Sample& s : c.samples) {
                const double theta = glm::radians(s.theta), phi = glm::radians(s.phi);
                const glm::vec3 p(float(std::cos(phi) * std::sin(theta)), float(std::sin(phi)),
                                  float(std::cos(phi) * std::cos(theta)));
                // The hand-worked colour agrees with the documented UV convention.
                const double u = s.theta / 360.0, v = 0.5 + s.phi / 180.0;
                ASSERT_EQ(name_of(texture_colour(u, v)), name_of(s.colour))
                    << "theta " << s.theta << " phi " << s.phi;
                const glm::vec2 q = view.project(p);
                const int x = pixel_of(q.x), y = pixel_of(q.y);
                EXPECT_TRUE(near_colour(result->image, x, y, s.colour))
                    << "theta " << s.theta << " phi " << s.phi << " (u " << u << ", v " << v << ", "
                    << (glm::dot(p, right) > 0 ? "right" : "left") << " of centre, "
                    << (q.y < middle.y ? "above" : "below") << ") should be " << name_of(s.colour)
                    << ": " << describe(result->image, x, y);
            }
        }
    }
}

// =============================================================================================
// 2. Lighting against hand-computed values.

constexpr int kLightSize = 256;
const CameraSpec kAbove{{0, 5, 0.001f}, {0, 0, 0}, {0, 0, -1}};

struct PlaneLighting {
    const char* name;
    MaterialSpec material;
    double light_degrees; // from straight above, towards +X
    int expected;         // red = green = blue, by hand
};

TEST_F(FidelityTest, PlaneLightingMatchesTheHandComputedEquation) {
    auto material = [](float diffuse, float ambient, float emissive) {
        MaterialSpec m;
        m.diffuse = glm::vec3(diffuse);
        m.ambient = glm::vec3(ambient);
        m.emissive = glm::vec3(emissive);
        return m;
    };
    const PlaneLighting cases[] = {
        {"diffuse_0", material(200, 0, 0), 0, 200},
        {"diffuse_30", material(200, 0, 0), 30, int(std::lround(200 * std::cos(M_PI / 6)))},
        {"diffuse_60", material(200, 0, 0), 60, 100},
        {"diffuse_from_below", material(200, 0, 0), 120, 0},
        {"ambient_only", material(0, 50, 0), 0, 50},
        {"diffuse_60_plus_ambient", material(200, 50, 0), 60, 150},
        {"saturates", material(200, 100, 0), 0, 255},
    };
    for (const PlaneLighting& c : cases) {
        SCOPED_TRACE(c.name);
        const double a = glm::radians(c.light_degrees);
        const glm::vec3 towards(float(std::sin(a)), float(std::cos(a)), 0.0f);
        std::optional<Blob> blob =
            compile(c.name, world_xml(kLightSize, kLightSize, kAbove, directional(towards),
                                      group_xml(model_xml("plane_4_1.3d", c.material))));
        ASSERT_TRUE(blob);
        for (Shading shading : {Shading::Fragment, Shading::Vertex}) {
            SCOPED_TRACE(shading_name(shading));
            std::optional<RenderResult> result =
                render(std::string(c.name) + "_" + shading_name(shading), blob->view, shading);
            ASSERT_TRUE(result);
            const Image& image = result->image;
            std::cout << "  " << c.name << " (" << shading_name(shading) << "): centre "
                      << describe(image, kLightSize / 2, kLightSize / 2) << ", expected "
                      << c.expected << "\n";
            // A flat plane under a directional light: the same colour everywhere on it.
            for (auto [dx, dy] : {std::pair{0, 0}, {-60, -60}, {60, -60}, {-60, 60}, {60, 60}}) {
                const int x = kLightSize / 2 + dx, y = kLightSize / 2 + dy;
                EXPECT_TRUE(near_colour(image, x, y, {c.expected, c.expected, c.expected}, 2))
                    << describe(image, x, y) << ", expected " << c.expected;
            }
        }
    }
}

TEST_F(FidelityTest, EmissiveOnlyRendersTheEmissiveColourExactly) {
    MaterialSpec m;
    m.emissive = {30, 120, 220};
    m.specular = {0, 0, 0};
    std::optional<Blob> blob =
        compile("emissive", world_xml(kLightSize, kLightSize, kAbove, directional({1, 1, 0}),
                                      group_xml(model_xml("plane_4_1.3d", m))));
    ASSERT_TRUE(blob);
    for (Shading shading : {Shading::Fragment, Shading::Vertex}) {
        SCOPED_TRACE(shading_name(shading));
        std::optional<RenderResult> result =
            render(std::string("emissive_") + shading_name(shading), blob->view, shading);
        ASSERT_TRUE(result);
        const Rgb centre = at(result->image, kLightSize / 2, kLightSize / 2);
        EXPECT_EQ(centre.r, 30);
        EXPECT_EQ(centre.g, 120);
        EXPECT_EQ(centre.b, 220);
        // The whole plane (at least the middle half of the frame): exactly that colour.
        EXPECT_GE(count_exact(result->image, {30, 120, 220}), kLightSize * kLightSize / 4);
        EXPECT_EQ(count_exact(result->image, {30, 120, 220}) +
                      count_exact(result->image, {0, 0, 0}),
                  kLightSize * kLightSize)
            << "only the emissive colour and the background";
    }
}

// The Blinn highlight with an infinite viewer: N·H with H = normalize(L + (0, 0, 1)) in eye
// space. With the camera on +Z looking at the origin, eye space is world space moved back 5.
struct Highlight {
    glm::dvec2 brightest{0.0}; // the centroid of the pixels within 1 of the maximum
    int maximum = 0;
    int above_half = 0; // pixels over 128
};

Highlight highlight_of(const Image& image) {
    Highlight h;
    h.maximum = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            h.maximum = std::max(h.maximum, at(image, x, y).r);
    const int top = h.maximum;
    h.brightest = centroid_if(image, [top](Rgb p) { return p.r >= top - 1; }).position;
    h.above_half = count_if(image, [](Rgb p) { return p.r > 128; });
    return h;
}

TEST_F(FidelityTest, SpecularHighlightSitsWhereTheHalfVectorSays) {
    constexpr int kSize = 256;
    const CameraSpec camera{{0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 40.0f};
    const View view = view_of(camera, kSize, kSize);
    auto scene_with = [&](const std::string& name, double light_degrees, float shininess) {
        MaterialSpec m;
        m.specular = glm::vec3(255.0f);
        m.shininess = shininess;
        const double a = glm::radians(light_degrees);
        const glm::vec3 towards(float(std::sin(a)), 0.0f, float(std::cos(a)));
        return compile(name, world_xml(kSize, kSize, camera, directional(towards),
                                       group_xml(model_xml("sphere_1_64_32.3d", m))));
    };

    // Light along the view direction: H = (0, 0, 1), the highlight at the sphere's point
    // (0, 0, 1), which projects to the image centre.
    std::optional<Blob> head_on = scene_with("specular_0", 0, 64);
    // Light 30° towards +X: H = normalize((sin 30°, 0, cos 30°) + (0, 0, 1)), 15° off the
    // view axis, so the highlight is at the sphere's point (sin 15°, 0, cos 15°).
    std::optional<Blob> off = scene_with("specular_30", 30, 64);
    ASSERT_TRUE(head_on && off);
    std::optional<RenderResult> a = render("specular_0", head_on->view);
    std::optional<RenderResult> b = render("specular_30", off->view);
    ASSERT_TRUE(a && b);
    const Highlight ha = highlight_of(a->image), hb = highlight_of(b->image);
    const glm::vec2 expected_a = view.project({0, 0, 1});
    const double s15 = std::sin(glm::radians(15.0)), c15 = std::cos(glm::radians(15.0));
    const glm::vec2 expected_b = view.project({float(s15), 0, float(c15)});
    std::cout << "  head-on: brightest " << ha.maximum << " at (" << ha.brightest.x << ", "
              << ha.brightest.y << "), expected 255 at (" << expected_a.x << ", " << expected_a.y
              << ")\n  30° off: brightest " << hb.maximum << " at (" << hb.brightest.x << ", "
              << hb.brightest.y << "), expected 255 at (" << expected_b.x << ", " << expected_b.y
              << ")\n";
    EXPECT_GE(ha.maximum, 253);
    EXPECT_GE(hb.maximum, 253);
    EXPECT_NEAR(ha.brightest.x, expected_a.x, 1.5);
    EXPECT_NEAR(ha.brightest.y, expected_a.y, 1.5);
    EXPECT_NEAR(hb.brightest.x, expected_b.x, 1.5);
    EXPECT_NEAR(hb.brightest.y, expected_b.y, 1.5);
    EXPECT_GT(hb.brightest.x - ha.brightest.x, 10.0) << "towards the light, on +X (screen right)";

    // Higher shininess, smaller highlight: pixels over 128 where (N·H)^s > 128.5/255, i.e.
    // within the angle α = acos((128.5/255)^(1/s)) of (0, 0, 1); on screen nearly a disc of
    // the radius the point (sin α, 0, cos α) projects to.
    int previous = 1 << 30;
    for (float shininess : {8.0f, 16.0f, 64.0f, 128.0f}) {
        SCOPED_TRACE(shininess);
        const std::string name = "shininess_" + std::to_string(int(shininess));
        std::optional<Blob> blob = scene_with(name, 0, shininess);
        ASSERT_TRUE(blob);
        std::optional<RenderResult> result = render(name, blob->view);
        ASSERT_TRUE(result);
        const Highlight h = highlight_of(result->image);
        const double alpha = std::acos(std::pow(128.5 / 255.0, 1.0 / shininess));
        const glm::vec2 rim = view.project({float(std::sin(alpha)), 0, float(std::cos(alpha))});
        const double radius = rim.x - expected_a.x;
        const double expected = M_PI * radius * radius;
        std::cout << "  shininess " << shininess << ": " << h.above_half
                  << " pixels over 128, expected about " << expected << "\n";
        EXPECT_NEAR(h.above_half, expected, 0.15 * expected + 10);
        EXPECT_LT(h.above_half, previous);
        EXPECT_NEAR(h.brightest.x, expected_a.x, 1.5);
        EXPECT_NEAR(h.brightest.y, expected_a.y, 1.5);
        previous = h.above_half;
    }
}

// A spot light at height h straight above a plane, pointing down, lights a disc of radius
// h·tan(cutoff) with a hard edge; inside, the diffuse term is 200·cos(angle from the light).
TEST_F(FidelityTest, SpotLightLightsADiscOfRadiusHeightTimesTanCutoff) {
    constexpr int kSize = 256;
    const CameraSpec camera{{0, 4, 0.001f}, {0, 0, 0}, {0, 0, -1}};
    const View view = view_of(camera, kSize, kSize);
    const float height = 2.0f;
    MaterialSpec m;
    m.diffuse = glm::vec3(200.0f);
    for (double cutoff : {20.0, 30.0, 45.0}) {
        SCOPED_TRACE(cutoff);
        const std::string name = "spot_" + std::to_string(int(cutoff));
        std::optional<Blob> blob =
            compile(name, world_xml(kSize, kSize, camera, spot({0, height, 0}, {0, -1, 0}, cutoff),
                                    group_xml(model_xml("plane_8_1.3d", m))));
        ASSERT_TRUE(blob);
        std::optional<RenderResult> result = render(name, blob->view);
        ASSERT_TRUE(result);
        const Image& image = result->image;
        const double radius = height * std::tan(glm::radians(cutoff));
        const glm::vec2 centre = view.project({0, 0, 0});
        const double radius_px = view.project({float(radius), 0, 0}).x - centre.x;
        const int lit = count_lit(image);
        std::cout << "  cutoff " << cutoff << ": " << lit << " lit pixels, expected "
                  << M_PI * radius_px * radius_px << " (radius " << radius << " = " << radius_px
                  << " px); centre " << describe(image, kSize / 2, kSize / 2) << "\n";
        EXPECT_NEAR(lit, M_PI * radius_px * radius_px, 0.03 * M_PI * radius_px * radius_px);
        // Directly below the light the diffuse term is the full 200.
        EXPECT_NEAR(at(image, pixel_of(centre.x), pixel_of(centre.y)).r, 200, 2);
        for (int k = 0; k < 8; ++k) {
            const double angle = k * M_PI / 4;
            const glm::vec3 dir(float(std::cos(angle)), 0.0f, float(std::sin(angle)));
            const glm::vec2 in = view.project(float(0.92 * radius) * dir);
            const glm::vec2 out = view.project(float(1.08 * radius) * dir);
            // Inside, just short of the edge: 200·cos of the angle from the light's axis.
            const double r_in = 0.92 * radius;
            const int expected_in = int(std::lround(200.0 * height / std::hypot(height, r_in)));
            EXPECT_NEAR(at(image, pixel_of(in.x), pixel_of(in.y)).r, expected_in, 3)
                << "inside at " << k * 45
                << "°: " << describe(image, pixel_of(in.x), pixel_of(in.y));
            EXPECT_TRUE(is_black(image, pixel_of(out.x), pixel_of(out.y)))
                << "outside at " << k * 45
                << "°: " << describe(image, pixel_of(out.x), pixel_of(out.y));
        }
    }
}

// A sphere scaled (1, 0.2, 1): the normals must follow the inverse transpose, (x, 5y, z) for the
// unit sphere's point (x, y, z), so the flattened top stays bright far from the pole. Lit from
// straight above: colour = ambient 20 + 200·N_y. Transforming normals by the model matrix itself
// would give (x, 0.2y, z): N_y of 0.05 instead of 0.80 at 75° from the pole.
TEST_F(FidelityTest, NonUniformScaleKeepsNormalsRight) {
    constexpr int kSize = 256;
    const CameraSpec camera{{0, 2.5f, 2.5f}, {0, 0, 0}, {0, 1, 0}};
    const View view = view_of(camera, kSize, kSize);
    MaterialSpec m;
    m.diffuse = glm::vec3(200.0f);
    m.ambient = glm::vec3(20.0f);
    std::optional<Blob> blob =
        compile("flattened", world_xml(kSize, kSize, camera, directional({0, 1, 0}),
                                       group_xml(model_xml("sphere_1_64_32.3d", m),
                                                 R"(<scale x="1" y="0.2" z="1" />)")));
    ASSERT_TRUE(blob);
    for (Shading shading : {Shading::Fragment, Shading::Vertex}) {
        SCOPED_TRACE(shading_name(shading));
        std::optional<RenderResult> result =
            render(std::string("flattened_") + shading_name(shading), blob->view, shading);
        ASSERT_TRUE(result);
        const Image& image = result->image;

        // The top pole is the brightest pixel: 20 + 200.
        int maximum = 0;
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x)
                maximum = std::max(maximum, at(image, x, y).r);
        const glm::vec2 pole = view.project({0, 0.2f, 0});
        const int at_pole = at(image, pixel_of(pole.x), pixel_of(pole.y)).r;
        EXPECT_NEAR(at_pole, 220, 2);
        EXPECT_GE(at_pole, maximum - 1) << "the top is the brightest";

        // Along the meridians towards and across from the camera, and to the side.
        const int tolerance = shading == Shading::Fragment ? 4 : 8;
        for (double degrees : {20.0, 40.0, 60.0, 75.0}) {
            const double t = glm::radians(degrees);
            const double n_y = 5 * std::cos(t) /
                               std::sqrt(std::pow(std::sin(t), 2) + 25 * std::pow(std::cos(t), 2));
            const int expected = int(std::lround(20 + 200 * n_y));
            const float sy = float(0.2 * std::cos(t)), sh = float(std::sin(t));
            // The side and the far meridian turn away from the camera sooner: past 60° their
            // points are at or beyond the silhouette.
            std::vector<glm::vec3> points{glm::vec3(0, sy, sh)};
            if (degrees <= 60.0) points.insert(points.end(), {{sh, sy, 0}, {0, sy, -sh}});
            for (glm::vec3 p : points) {
                const glm::vec2 q = view.project(p);
                const int got = at(image, pixel_of(q.x), pixel_of(q.y)).r;
                std::cout << "  " << shading_name(shading) << " " << degrees << "° at (" << p.x
                          << ", " << p.y << ", " << p.z << "): " << got << ", expected " << expected
                          << "\n";
                EXPECT_NEAR(got, expected, tolerance)
                    << degrees << "° from the pole at (" << p.x << ", " << p.y << ", " << p.z
                    << "): " << describe(image, pixel_of(q.x), pixel_of(q.y));
            }
        }

        // No speckles: the ellipsoid's silhouette is convex, so along every row every pixel
        // between its first and last non-black ones is the object, at least the ambient 20.
        int speckles = 0, object = 0;
        for (int y = 0; y < kSize; ++y) {
            int first = -1, last = -1;
            for (int x = 0; x < kSize; ++x)
                if (!is_black(image, x, y)) {
                    if (first < 0) first = x;
                    last = x;
                }
            for (int x = first; first >= 0 && x <= last; ++x) {
                ++object;
                speckles += at(image, x, y).r < 19;
            }
        }
        EXPECT_GT(object, 3000);
        EXPECT_EQ(speckles, 0) << "dark (NaN?) pixels inside the silhouette";
    }
}

// =============================================================================================
// 3. Animation.

constexpr int kAnimSize = 512;
const CameraSpec kHigh{{0, 20, 0.001f}, {0, 0, 0}, {0, 0, -1}, 30.0f};

const char* const kLoop = R"(<translate time="10" align="false">)"
                          R"(<point x="0" y="0" z="4" /><point x="4" y="0" z="0" />)"
                          R"(<point x="0" y="0" z="-4" /><point x="-4" y="0" z="0" />)"
                          R"(</translate>)";

TEST_F(FidelityTest, CatmullRomLoopPassesThroughItsPointsOnTime) {
    std::optional<Blob> blob =
        compile("loop", world_xml(kAnimSize, kAnimSize, kHigh, directional({0, 1, 0}),
                                  group_xml(model_xml("box_0.2_1.3d", emissive_white()), kLoop)));
    ASSERT_TRUE(blob);
    const View view = view_of(kHigh, kAnimSize, kAnimSize);
    // The closed Catmull-Rom loop (tension 0.5) through P0..P3 passes through Pi at t = i·T/4;
    // half-way along segment 0 it is (−P3 + 9·P0 + 9·P1 − P2) / 16 = (2.5, 0, 2.5).
    const std::pair<double, glm::vec3> stops[] = {
        {0.0, {0, 0, 4}},  {2.5, {4, 0, 0}},      {5.0, {0, 0, -4}}, {7.5, {-4, 0, 0}},
        {10.0, {0, 0, 4}}, {1.25, {2.5, 0, 2.5}}, {-2.5, {-4, 0, 0}}};
    for (const auto& [time, point] : stops) {
        SCOPED_TRACE("t = " + std::to_string(time));
        std::optional<RenderResult> result =
            render("loop_" + std::to_string(time), blob->view, Shading::Fragment, time);
        ASSERT_TRUE(result);
        const Centroid c = centroid_if(result->image, [](Rgb p) { return p.r > 0; });
        const glm::vec2 expected = view.project(point);
        std::cout << "  t = " << time << ": centroid (" << c.position.x << ", " << c.position.y
                  << ") of " << c.pixels << " pixels, expected (" << expected.x << ", "
                  << expected.y << ")\n";
        ASSERT_GT(c.pixels, 20);
        EXPECT_NEAR(c.position.x, expected.x, 1.0);
        EXPECT_NEAR(c.position.y, expected.y, 1.0);
    }
}

TEST_F(FidelityTest, TimedRotationTurnsOnceAPeriod) {
    const std::string transforms =
        R"(<rotate time="4" x="0" y="1" z="0" /><translate x="3" y="0" z="0" />)";
    std::optional<Blob> blob = compile(
        "spin", world_xml(kAnimSize, kAnimSize, kHigh, directional({0, 1, 0}),
                          group_xml(model_xml("box_0.5_1.3d", emissive_white()), transforms)));
    ASSERT_TRUE(blob);
    const View view = view_of(kHigh, kAnimSize, kAnimSize);
    // glRotate(360°·t/4, Y) after the translation: (3, 0, 0) turns counter-clockwise seen from
    // above, to (0, 0, −3) at t = 1 and (−3, 0, 0) at t = 2.
    const std::pair<double, glm::vec3> stops[] = {
        {0.0, {3, 0, 0}}, {1.0, {0, 0, -3}}, {2.0, {-3, 0, 0}}, {3.0, {0, 0, 3}}, {4.0, {3, 0, 0}}};
    std::vector<Image> images;
    for (const auto& [time, point] : stops) {
        SCOPED_TRACE("t = " + std::to_string(time));
        std::optional<RenderResult> result =
            render("spin_" + std::to_string(time), blob->view, Shading::Fragment, time);
        ASSERT_TRUE(result);
        images.push_back(result->image);
        const Centroid c = centroid_if(result->image, [](Rgb p) { return p.r > 0; });
        const glm::vec2 expected = view.project(point);
        std::cout << "  t = " << time << ": centroid (" << c.position.x << ", " << c.position.y
                  << "), expected (" << expected.x << ", " << expected.y << ")\n";
        ASSERT_GT(c.pixels, 100);
        EXPECT_NEAR(c.position.x, expected.x, 1.0);
        EXPECT_NEAR(c.position.y, expected.y, 1.0);
    }
    EXPECT_TRUE(images.front().rgba == images.back().rgba) << "back at its start after a period";
    EXPECT_FALSE(images[0].rgba == images[1].rgba);
}

// Any frame depends on its time alone: the same Renderer drawing t = 3, 7, 3 gives the first
// frame again, byte for byte, and so do fresh renderers.
TEST_F(FidelityTest, SameTimeRendersByteIdenticalWhateverCameBefore) {
    MaterialSpec m;
    m.diffuse = glm::vec3(200.0f);
    m.ambient = glm::vec3(30.0f);
    m.specular = glm::vec3(120.0f);
    m.shininess = 20.0f;
    const std::string groups =
        group_xml(model_xml("sphere_0.5_16_8.3d", m), kLoop) +
        group_xml(model_xml("box_0.5_2.3d", m),
                  R"(<rotate time="4" x="0" y="1" z="0" /><translate x="2" y="0" z="0" />)"
                  R"(<rotate time="3" x="1" y="0" z="0" />)") +
        group_xml(model_xml("cone_0.5_1_8_2.3d", m),
                  R"(<translate time="6" align="true"><point x="-2" y="0" z="-2" />)"
                  R"(<point x="2" y="1" z="-2" /><point x="2" y="0" z="2" />)"
                  R"(<point x="-2" y="-1" z="2" /></translate>)");
    const CameraSpec camera{{3, 4, 5}, {0, 0, 0}, {0, 1, 0}};
    constexpr int kW = 200, kH = 160;
    std::optional<Blob> blob =
        compile("repeat", world_xml(kW, kH, camera,
                                    directional({1, 2, 3}) + directional({-1, 0, 1}), groups));
    ASSERT_TRUE(blob);
    const fb::Scene& scene = *blob->scene;

    std::string error;
    Result<std::unique_ptr<Renderer>> made = Renderer::create(blob->view);
    ASSERT_TRUE(made) << made.error().what;
    std::unique_ptr<Renderer> renderer = std::move(*made);
    Image frames[3];
    {
        OffscreenTarget target(kW, kH);
        ASSERT_TRUE(target.complete());
        frames[0] = draw_with(*renderer, scene, target, kW, kH, 3.0);
        frames[1] = draw_with(*renderer, scene, target, kW, kH, 7.0);
        frames[2] = draw_with(*renderer, scene, target, kW, kH, 3.0);
    }
    renderer.reset();
    keep("same_renderer_3", frames[0]);
    keep("same_renderer_7", frames[1]);
    keep("same_renderer_3_again", frames[2]);
    EXPECT_GT(count_lit(frames[0]), 500);
    EXPECT_TRUE(frames[0].rgba == frames[2].rgba) << "t = 3 after t = 7, same renderer";
    EXPECT_FALSE(frames[0].rgba == frames[1].rgba) << "t = 3 and t = 7 differ";

    // Fresh renderers (render_image makes one each time), in another order.
    RenderRequest request;
    request.width = kW;
    request.height = kH;
    request.shading = Shading::Vertex; // what draw_with used: FrameParams' default
    request.time = 7.0;
    std::optional<RenderResult> fresh7 = render("fresh_7", blob->view, request);
    request.time = 3.0;
    std::optional<RenderResult> fresh3 = render("fresh_3", blob->view, request);
    request.time = 11.5;
    std::optional<RenderResult> other = render("fresh_11.5", blob->view, request);
    request.time = 3.0;
    std::optional<RenderResult> fresh3_again = render("fresh_3_again", blob->view, request);
    ASSERT_TRUE(fresh7 && fresh3 && other && fresh3_again);
    EXPECT_TRUE(fresh3->image.rgba == fresh3_again->image.rgba);
    EXPECT_TRUE(fresh3->image.rgba == frames[0].rgba) << "a fresh renderer and a used one";
    EXPECT_TRUE(fresh7->image.rgba == frames[1].rgba);
}

TEST_F(FidelityTest, CliRenderAtATimeIsByteIdenticalTwice) {
    const std::string orrery = test::bin_path("orrery");
    if (!test::file_exists(orrery)) GTEST_SKIP() << orrery << " is not built";
    std::optional<Blob> blob =
        compile("cli", world_xml(128, 128, kHigh, directional({0, 1, 0}),
                                 group_xml(model_xml("box_0.5_1.3d", emissive_white()), kLoop)));
    ASSERT_TRUE(blob);
    const std::string orb = tmp_path("fidelity_cli.orb");
    const std::string a = tmp_path("fidelity_cli_a.png"), b = tmp_path("fidelity_cli_b.png"),
                      zero = tmp_path("fidelity_cli_0.png");
    for (const std::string& out : {a, b, zero})
        std::remove(out.c_str());
    const test::CommandResult first =
        test::run("'" + orrery + "' render '" + orb + "' -o '" + a + "' --time 2.5");
    const test::CommandResult second =
        test::run("'" + orrery + "' render '" + orb + "' -o '" + b + "' --time 2.5");
    const test::CommandResult at_zero =
        test::run("'" + orrery + "' render '" + orb + "' -o '" + zero + "' --time 0");
    ASSERT_EQ(first.status, 0) << first.output;
    ASSERT_EQ(second.status, 0) << second.output;
    ASSERT_EQ(at_zero.status, 0) << at_zero.output;
    const std::string bytes_a = test::read_text(a), bytes_b = test::read_text(b);
    EXPECT_GT(bytes_a.size(), 8u);
    EXPECT_EQ(bytes_a.substr(0, 4), "\x89PNG");
    EXPECT_TRUE(bytes_a == bytes_b) << "two renders at --time 2.5";
    EXPECT_FALSE(bytes_a == test::read_text(zero)) << "--time moves the box";
}

// =============================================================================================
// 4. Batching.

TEST_F(FidelityTest, FiftyModelsTwoTexturesOneColourAreThreeBatches) {
    const std::string texture_a = "fidelity_magenta.png", texture_b = "fidelity_cyan.png";
    ASSERT_TRUE(write_png_file(tmp_path(texture_a), 8, 8, [](int, int) {
        return Rgb{255, 0, 255};
    }));
    ASSERT_TRUE(write_png_file(tmp_path(texture_b), 8, 8, [](int, int) {
        return Rgb{0, 255, 255};
    }));
    // box 1 1: 12 triangles; sphere 0.3 8 8: 2·8·7 = 112; plane 1 1: 2.
    const struct {
        const char* file;
        uint64_t triangles;
    } meshes[] = {{"box_0.6_1.3d", 12}, {"sphere_0.3_8_8.3d", 112}, {"plane_0.6_1.3d", 2}};
    const std::string textures[] = {texture_a, texture_b, ""};
    std::string groups;
    uint64_t expected_triangles = 0;
    for (int i = 0; i < 50; ++i) {
        const int mesh = i % 3, texture = (i / 3) % 3;
        expected_triangles += meshes[mesh].triangles;
        const std::string position = "<translate x=\"" + std::to_string(i % 10 - 4.5) +
                                     "\" y=\"0\" z=\"" + std::to_string(i / 10 - 2) + "\" />";
        groups +=
            group_xml(model_xml(meshes[mesh].file, emissive_white(), textures[texture]), position);
    }
    const CameraSpec camera{{0, 12, 0.001f}, {0, 0, 0}, {0, 0, -1}};
    for (bool lights : {true, false}) {
        SCOPED_TRACE(lights ? "with lights" : "without lights");
        const std::string name = lights ? "batches_lit" : "batches_unlit";
        std::optional<Blob> blob = compile(
            name, world_xml(320, 200, camera, lights ? directional({0, 1, 0}) : "", groups));
        ASSERT_TRUE(blob);
        EXPECT_EQ(blob->scene->draws()->size(), 50u);
        EXPECT_EQ(blob->scene->textures()->size(), 2u);
        std::optional<RenderResult> result = render(name, blob->view);
        ASSERT_TRUE(result);
        std::cout << "  " << name << ": " << result->draw_calls << " draw calls, "
                  << result->triangles << " triangles (expected " << (lights ? 3 : 1) << ", "
                  << expected_triangles << ")\n";
        EXPECT_EQ(result->draw_calls, lights ? 3u : 1u);
        EXPECT_EQ(blob->scene->batches()->size(), lights ? 3u : 1u);
        EXPECT_EQ(result->triangles, expected_triangles);
        const int magenta = count_exact(result->image, {255, 0, 255});
        const int cyan = count_exact(result->image, {0, 255, 255});
        const int white = count_exact(result->image, {255, 255, 255});
        if (lights) {
            // Each batch binds its own texture: both textures and the plain colour show.
            EXPECT_GT(magenta, 200);
            EXPECT_GT(cyan, 200);
            EXPECT_GT(white, 200);
        } else {
            EXPECT_EQ(magenta + cyan, 0) << "the wireframe draws no texture";
            EXPECT_GT(white, 200);
        }
    }
}

// =============================================================================================
// 5. The polygon override.

// The scene both polygon-override tests draw, a box of diffuse 200 seen square-on, and where its
// +Z face falls on screen.
struct BoxFace {
    static constexpr int kSize = 256;
    const CameraSpec camera{{0, 0, 5}, {0, 0, 0}, {0, 1, 0}};
    glm::vec2 lo, hi;             // the face's top-left and bottom-right corners, on screen
    int left, top, right, bottom; // the pixels those corners fall in
    double area;                  // in pixels

    BoxFace() {
        const View view = view_of(camera, kSize, kSize);
        // The box's +Z face: corners (±1, ±1, 1), 4 units away.
        lo = view.project({-1, 1, 1});
        hi = view.project({1, -1, 1});
        left = pixel_of(lo.x);
        top = pixel_of(lo.y);
        right = pixel_of(hi.x);
        bottom = pixel_of(hi.y);
        area = double(hi.x - lo.x) * double(hi.y - lo.y);
    }

    // The world with `lights` (none leaves the box unlit, which draws it as a wireframe).
    std::string xml(const std::string& lights) const {
        MaterialSpec m;
        m.diffuse = glm::vec3(200.0f);
        return world_xml(kSize, kSize, camera, lights, group_xml(model_xml("box_2_1.3d", m)));
    }

    // Well inside the face and away from its diagonal (bottom-left to top-right).
    bool interior(int x, int y) const {
        const double u = (x + 0.5 - lo.x) / (hi.x - lo.x), v = (y + 0.5 - lo.y) / (hi.y - lo.y);
        return u > 0.1 && u < 0.9 && v > 0.1 && v < 0.9 && std::abs(u + v - 1.0) > 0.08;
    }

    // How many interior pixels satisfy `predicate`, and how many interior pixels there are.
    std::pair<int, int> interior_count(const Image& image,
                                       const std::function<bool(Rgb)>& predicate) const {
        int n = 0, all = 0;
        for (int y = top; y <= bottom; ++y)
            for (int x = left; x <= right; ++x)
                if (interior(x, y)) {
                    ++all;
                    n += predicate(at(image, x, y));
                }
        return {n, all};
    }
};

bool is_exactly(Rgb p, Rgb c) {
    return p.r == c.r && p.g == c.g && p.b == c.b;
}

// Lit: filled by default; Line draws the edges alone, black inside; Fill changes nothing.
TEST_F(FidelityTest, PolygonOverrideLineOutlinesALitBox) {
    const BoxFace face;
    std::optional<Blob> lit = compile("polygon_lit", face.xml(directional({0, 0, 1})));
    ASSERT_TRUE(lit);
    std::optional<RenderResult> lit_scene = render("lit_scene", lit->view);
    std::optional<RenderResult> lit_line =
        render("lit_line", lit->view, Shading::Fragment, 0.0, PolygonOverride::Line);
    std::optional<RenderResult> lit_fill =
        render("lit_fill", lit->view, Shading::Fragment, 0.0, PolygonOverride::Fill);
    ASSERT_TRUE(lit_scene && lit_line && lit_fill);
    const double area = face.area;
    const int filled = count_lit(lit_scene->image), lined = count_lit(lit_line->image);
    std::cout << "  lit: " << filled << " lit pixels filled, " << lined << " as lines; the face is "
              << area << " pixels\n";
    EXPECT_NEAR(filled, area, 0.05 * area);
    EXPECT_GT(lined, 4 * (face.right - face.left));
    EXPECT_LT(lined, area / 5);
    const auto [black_inside, inside_all] = face.interior_count(lit_line->image, [](Rgb p) {
        return is_exactly(p, {0, 0, 0});
    });
    EXPECT_EQ(black_inside, inside_all) << "Line: the face's inside is black";
    const auto [lit_inside, lit_all] = face.interior_count(lit_scene->image, [](Rgb p) {
        return std::abs(p.r - 200) <= 2 && p.r == p.g && p.g == p.b;
    });
    EXPECT_EQ(lit_inside, lit_all) << "Scene: the lit face is filled with 200";
    // The lines are lit like the faces they edge.
    const int middle = (face.left + face.right) / 2;
    EXPECT_TRUE(near_colour(lit_line->image, middle, face.top, {200, 200, 200}, 2) ||
                near_colour(lit_line->image, middle, face.top + 1, {200, 200, 200}, 2))
        << describe(lit_line->image, middle, face.top);
    EXPECT_TRUE(lit_fill->image.rgba == lit_scene->image.rgba) << "Fill is the lit scene's look";
}

// Unlit: white edges by default; Fill makes the inside solid white; Line changes nothing.
TEST_F(FidelityTest, PolygonOverrideFillFillsAnUnlitBox) {
    const BoxFace face;
    std::optional<Blob> unlit = compile("polygon_unlit", face.xml(""));
    ASSERT_TRUE(unlit);
    std::optional<RenderResult> unlit_scene = render("unlit_scene", unlit->view);
    std::optional<RenderResult> unlit_fill =
        render("unlit_fill", unlit->view, Shading::Fragment, 0.0, PolygonOverride::Fill);
    std::optional<RenderResult> unlit_line =
        render("unlit_line", unlit->view, Shading::Fragment, 0.0, PolygonOverride::Line);
    ASSERT_TRUE(unlit_scene && unlit_fill && unlit_line);
    const double area = face.area;
    const int white_scene = count_exact(unlit_scene->image, {255, 255, 255});
    const int white_fill = count_exact(unlit_fill->image, {255, 255, 255});
    std::cout << "  unlit: " << white_scene << " white pixels as lines, " << white_fill
              << " filled; the face is " << area << " pixels\n";
    EXPECT_LT(white_scene, area / 5);
    EXPECT_NEAR(white_fill, area, 0.05 * area);
    EXPECT_EQ(white_fill, count_lit(unlit_fill->image)) << "filled white, nothing else";
    const auto [white_inside, white_all] = face.interior_count(unlit_fill->image, [](Rgb p) {
        return is_exactly(p, {255, 255, 255});
    });
    EXPECT_EQ(white_inside, white_all) << "Fill: the inside is solid white";
    const auto [dark_inside, dark_all] = face.interior_count(unlit_scene->image, [](Rgb p) {
        return is_exactly(p, {0, 0, 0});
    });
    EXPECT_EQ(dark_inside, dark_all) << "Scene: the wireframe's inside is black";
    EXPECT_TRUE(unlit_line->image.rgba == unlit_scene->image.rgba)
        << "Line is the unlit scene's look";
}

} // namespace
} // namespace orrery
