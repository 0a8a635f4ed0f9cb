// The drawing extensions, from the cook stage to the pixels: colours on models and groups
// (wireframe lines in that colour; lit, the statement's default material in that colour),
// lines="true" models in lit scenes, light colours and attenuation, material colours past 1,
// and the skybox (six faces, an equirectangular panorama, a cube cross) seen along each axis
// from the origin and from elsewhere.
//
// Expected colours come from the fixed-function equation and GL's cube map convention written
// out here, never from the runtime's code. Images are written with stb_image_write.
#include <stb/stb_image_write.h>

#include "blob/blob.h"
#include "compile.h"
#include "cook/cook.h"
#include "flatten/flatten.h"
#include "gl/renderer.h"
#include "headless/headless.h"
#include "info/blob_info.h"
#include "pack/compiled_scene.h"
#include "render_helpers.h"
#include "test_util.h"

#include <epoxy/gl.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace orrery {
namespace {

namespace fs = std::filesystem;
using test::contains;
using test::tmp_path;
using test::write_text;

// ---- colours and images ---------------------------------------------------------------------

struct Rgb {
    int r = 0, g = 0, b = 0;
    bool operator==(const Rgb& o) const { return r == o.r && g == o.g && b == o.b; }
};

std::string str(Rgb c) {
    std::ostringstream out;
    out << "(" << c.r << ", " << c.g << ", " << c.b << ")";
    return out.str();
}

Rgb at(const Image& image, int x, int y) {
    const uint8_t* p = image.pixel(x, y);
    return {p[0], p[1], p[2]};
}

// The pixel at normalised device coordinates (x right, y up, each in -1..1).
Rgb at_ndc(const Image& image, float x, float y) {
    const int px =
        std::clamp(static_cast<int>((x + 1.0f) * 0.5f * image.width), 0, image.width - 1);
    const int py =
        std::clamp(static_cast<int>((1.0f - y) * 0.5f * image.height), 0, image.height - 1);
    return at(image, px, py);
}

::testing::AssertionResult near(Rgb got, Rgb want, int tolerance) {
    if (std::abs(got.r - want.r) <= tolerance && std::abs(got.g - want.g) <= tolerance &&
        std::abs(got.b - want.b) <= tolerance)
        return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure()
           << str(got) << " is not " << str(want) << " within " << tolerance;
}

// Pixels of exactly `c` in columns [x0, x1).
int count_in_columns(const Image& image, Rgb c, int x0, int x1) {
    int n = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = std::max(0, x0); x < std::min(image.width, x1); ++x)
            n += at(image, x, y) == c;
    return n;
}

int count_lit_in_columns(const Image& image, int x0, int x1) {
    int n = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = std::max(0, x0); x < std::min(image.width, x1); ++x) {
            const Rgb p = at(image, x, y);
            n += p.r > 0 || p.g > 0 || p.b > 0;
        }
    return n;
}

// Writes a PNG whose pixel (x, y), top row first, is `colour(x, y)`.
void save_png(const std::string& path, int width, int height,
              const std::function<Rgb(int, int)>& colour) {
    std::vector<uint8_t> rgb;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const Rgb c = colour(x, y);
            rgb.insert(rgb.end(), {static_cast<uint8_t>(c.r), static_cast<uint8_t>(c.g),
                                   static_cast<uint8_t>(c.b)});
        }
    ASSERT_TRUE(stbi_write_png(path.c_str(), width, height, 3, rgb.data(), width * 3)) << path;
}

std::string fresh_dir(const std::string& name) {
    const std::string dir = tmp_path("ext_" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

std::string camera_xml(glm::vec3 position, glm::vec3 look_at, glm::vec3 up, float fov = 60.0f) {
    std::ostringstream out;
    out << "<camera>\n<position x=\"" << position.x << "\" y=\"" << position.y << "\" z=\""
        << position.z << "\" />\n<lookAt x=\"" << look_at.x << "\" y=\"" << look_at.y << "\" z=\""
        << look_at.z << "\" />\n<up x=\"" << up.x << "\" y=\"" << up.y << "\" z=\"" << up.z
        << "\" />\n<projection fov=\"" << fov << "\" near=\"1\" far=\"1000\" />\n</camera>\n";
    return out.str();
}

// ---- the cook stage, on the IR --------------------------------------------------------------

Model model_in(int group) {
    Model m;
    m.group = group;
    m.file = "sphere_1_8_8.3d";
    return m;
}

TEST(ExtColour, NearestEnclosingGroupWinsAndAModelsOwnWinsOverAll) {
    Scene scene;
    scene.path = "scene.xml";
    const glm::vec3 orange(1.0f, 0.6f, 0.0f), green(0.0f, 1.0f, 0.0f), blue(0.0f, 0.0f, 1.0f);
    scene.groups.resize(5);
    scene.groups[0].color = orange; // root
    scene.groups[1].parent = 0;     // no colour: the root's
    scene.groups[2].parent = 1;     // no colour: still the root's, two levels up
    scene.groups[3].parent = 0;
    scene.groups[3].color = green; // nearer than the root
    scene.groups[4].parent = -1;   // another root, no colour anywhere
    scene.models = {model_in(0), model_in(2), model_in(3), model_in(3), model_in(4), model_in(2)};
    scene.models[3].color = blue; // its own colour wins over its group's
    scene.models[5].has_material = true;
    scene.models[5].material.diffuse = glm::vec3(0.1f, 0.2f, 0.3f);
    scene.models[5].material.ambient = glm::vec3(0.0f);

    Diagnostics diagnostics;
    const CookedAppearance cooked = cook_appearance(scene, {}, diagnostics);
    ASSERT_FALSE(diagnostics.has_errors()) << diagnostics.to_string();
    auto material = [&](size_t model) { return cooked.materials[cooked.model_material[model]]; };
    EXPECT_EQ(material(0).color, glm::vec4(orange, 1.0f));
    EXPECT_EQ(material(1).color, glm::vec4(orange, 1.0f)) << "two groups up";
    EXPECT_EQ(material(2).color, glm::vec4(green, 1.0f)) << "the nearest group";
    EXPECT_EQ(material(3).color, glm::vec4(blue, 1.0f)) << "the model's own";
    EXPECT_EQ(material(4).color, glm::vec4(1.0f)) << "no colour: white";
    // Lit: a colour without a material of its own is diffuse, a quarter of it ambient.
    EXPECT_EQ(material(0).diffuse, glm::vec4(orange, 1.0f));
    EXPECT_EQ(material(0).ambient, glm::vec4(0.25f, 0.15f, 0.0f, 1.0f));
    EXPECT_EQ(material(3).diffuse, glm::vec4(blue, 1.0f));
    EXPECT_EQ(material(3).ambient, glm::vec4(0.0f, 0.0f, 0.25f, 1.0f));
    // Without a colour: the statement's default material.
    EXPECT_EQ(material(4).diffuse, glm::vec4(glm::vec3(200 / 255.0f), 1.0f));
    EXPECT_EQ(material(4).ambient, glm::vec4(glm::vec3(50 / 255.0f), 1.0f));
    // A material of its own is kept; the colour still colours its lines.
    EXPECT_EQ(material(5).diffuse, glm::vec4(0.1f, 0.2f, 0.3f, 1.0f));
    EXPECT_EQ(material(5).ambient, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    EXPECT_EQ(material(5).color, glm::vec4(orange, 1.0f));
    EXPECT_EQ(cooked.model_material[0], cooked.model_material[1]) << "equal materials shared";
    EXPECT_EQ(cooked.materials.size(), 5u);
}

TEST(ExtColour, MaterialColoursPastOneAreNotClamped) {
    Scene scene;
    scene.path = "scene.xml";
    scene.groups.resize(1);
    scene.models = {model_in(0)};
    scene.models[0].has_material = true;
    scene.models[0].material.emissive = glm::vec3(762 / 255.0f, 0.0f, 0.0f);
    scene.models[0].material.diffuse = glm::vec3(2.0f, 1.5f, 0.0f);
    Diagnostics diagnostics;
    const CookedAppearance cooked = cook_appearance(scene, {}, diagnostics);
    ASSERT_EQ(cooked.materials.size(), 1u);
    EXPECT_FLOAT_EQ(cooked.materials[0].emissive.x, 762 / 255.0f);
    EXPECT_FLOAT_EQ(cooked.materials[0].diffuse.x, 2.0f);
    EXPECT_FLOAT_EQ(cooked.materials[0].diffuse.y, 1.5f);
}

// ---- lines and lights through flatten and the command list ----------------------------------

TEST(ExtLines, ALinesModelIsItsOwnLitLinesBatchOnlyInALitScene) {
    Scene scene;
    scene.groups.resize(1);
    scene.models = {model_in(0), model_in(0), model_in(0)};
    scene.models[1].lines = true;
    const FlatScene flat = flatten_groups(scene.groups);
    const std::vector<FlatDraw> draws = make_draws(scene.models, flat, {0, 0, 0}, {0, 0, 0});
    ASSERT_EQ(draws.size(), 3u);
    EXPECT_FALSE(draws[0].lines);
    EXPECT_TRUE(draws[1].lines);
    const std::vector<MeshRange> meshes = {MeshRange{0, 6, 0, 4, {}, VertexFormat::Float32, 0, 1}};
    const std::vector<MeshChunk> chunks = {MeshChunk{0, 6, 0, 4}};
    const std::vector<Material> materials(1);

    const CommandList lit = build_command_list(draws, meshes, chunks, materials, Pipeline::Lit);
    ASSERT_EQ(lit.batches.size(), 2u);
    EXPECT_EQ(lit.batches[0].pipeline, Pipeline::Lit);
    EXPECT_EQ(lit.batches[0].command_count, 2u);
    EXPECT_EQ(lit.batches[1].pipeline, Pipeline::LitLines);
    EXPECT_EQ(lit.batches[1].command_count, 1u);
    EXPECT_EQ(lit.draws[2].line, scene.models[1].line);
    EXPECT_TRUE(lit.draws[2].lines);

    // Without lights everything is lines already: one wireframe batch.
    const CommandList unlit =
        build_command_list(draws, meshes, chunks, materials, Pipeline::Wireframe);
    ASSERT_EQ(unlit.batches.size(), 1u);
    EXPECT_EQ(unlit.batches[0].pipeline, Pipeline::Wireframe);
    EXPECT_EQ(unlit.batches[0].command_count, 3u);
}

TEST(ExtLights, ColoursAndAttenuationCarriedToTheBlob) {
    const std::string dir = fresh_dir("light_fields");
    write_text(dir + "/scene.xml", R"(<world>
<lights>
    <light type="point" posX="0" posY="4" posZ="0" constant="0.5" linear="0.25" quadratic="0.125">
        <diffuse R="255" G="0" B="0" /> <specular R="0" G="255" B="0" /> <ambient R="0" G="0" B="51" />
    </light>
    <light type="directional" dirX="0" dirY="1" dirZ="0" />
</lights>
<group><models><model file="sphere_1_8_8.3d" /></models></group>
</world>
)");
    Diagnostics diagnostics;
    const CompileResult compiled = compile_scene(dir + "/scene.xml", diagnostics);
    ASSERT_FALSE(compiled.blob.empty()) << diagnostics.to_string();
    const fb::Scene& s = *fb::GetSizePrefixedScene(compiled.blob.data());
    ASSERT_EQ(s.lights()->size(), 2u);
    const fb::Light& a = *s.lights()->Get(0);
    EXPECT_EQ(glm::vec3(a.diffuse().x(), a.diffuse().y(), a.diffuse().z()), glm::vec3(1, 0, 0));
    EXPECT_EQ(glm::vec3(a.specular().x(), a.specular().y(), a.specular().z()), glm::vec3(0, 1, 0));
    EXPECT_FLOAT_EQ(a.ambient().z(), 0.2f);
    EXPECT_FLOAT_EQ(a.constant_attenuation(), 0.5f);
    EXPECT_FLOAT_EQ(a.linear_attenuation(), 0.25f);
    EXPECT_FLOAT_EQ(a.quadratic_attenuation(), 0.125f);
    // GL_LIGHT0's defaults when nothing is said.
    const fb::Light& b = *s.lights()->Get(1);
    EXPECT_EQ(glm::vec3(b.diffuse().x(), b.diffuse().y(), b.diffuse().z()), glm::vec3(1.0f));
    EXPECT_EQ(glm::vec3(b.specular().x(), b.specular().y(), b.specular().z()), glm::vec3(1.0f));
    EXPECT_EQ(glm::vec3(b.ambient().x(), b.ambient().y(), b.ambient().z()), glm::vec3(0.0f));
    EXPECT_EQ(b.constant_attenuation(), 1.0f);
    EXPECT_EQ(b.linear_attenuation(), 0.0f);
    EXPECT_EQ(b.quadratic_attenuation(), 0.0f);
    EXPECT_TRUE(
        contains(describe_blob_text(s, compiled.blob.size()),
                 "diffuse 1 0 0, specular 0 1 0, ambient 0 0 0.2, attenuation 0.5 0.25 0.125"))
        << describe_blob_text(s, compiled.blob.size());
}

// ---- the skybox's geometry, on its own ------------------------------------------------------

// GL's cube map face selection (OpenGL 4.5 table 8.19), written out: the face and (s, t) a
// direction samples.
struct FaceHit {
    int face;
    float s, t;
};
FaceHit gl_cube_lookup(glm::vec3 r) {
    const glm::vec3 a = glm::abs(r);
    float sc, tc, ma;
    int face;
    if (a.x >= a.y && a.x >= a.z) {
        face = r.x > 0 ? 0 : 1;
        sc = r.x > 0 ? -r.z : r.z;
        tc = -r.y;
        ma = a.x;
    } else if (a.y >= a.z) {
        face = r.y > 0 ? 2 : 3;
        sc = r.x;
        tc = r.y > 0 ? r.z : -r.z;
        ma = a.y;
    } else {
        face = r.z > 0 ? 4 : 5;
        sc = r.z > 0 ? r.x : -r.x;
        tc = -r.y;
        ma = a.z;
    }
    return {face, 0.5f * (sc / ma + 1.0f), 0.5f * (tc / ma + 1.0f)};
}

TEST(ExtSkyboxCook, FaceDirectionsAreWhereGlLooksThemUp) {
    for (int face = 0; face < 6; ++face) {
        for (float sc : {-0.9f, -0.3f, 0.0f, 0.5f, 0.8f}) {
            for (float tc : {-0.7f, 0.0f, 0.25f, 0.95f}) {
                const FaceHit hit = gl_cube_lookup(cube_face_direction(face, sc, tc));
                EXPECT_EQ(hit.face, face) << sc << ", " << tc;
                EXPECT_NEAR(hit.s, 0.5f * (sc + 1), 1e-5f) << "face " << face;
                EXPECT_NEAR(hit.t, 0.5f * (tc + 1), 1e-5f) << "face " << face;
            }
        }
    }
}

TEST(ExtSkyboxCook, ShapesOfOneImage) {
    SkyboxLayout layout{};
    EXPECT_TRUE(skybox_layout_of(2048, 1024, layout));
    EXPECT_EQ(layout, SkyboxLayout::Equirectangular);
    EXPECT_TRUE(skybox_layout_of(2000, 1001, layout)) << "about 2:1";
    EXPECT_EQ(layout, SkyboxLayout::Equirectangular);
    EXPECT_TRUE(skybox_layout_of(2048, 1536, layout));
    EXPECT_EQ(layout, SkyboxLayout::HorizontalCross);
    EXPECT_TRUE(skybox_layout_of(1536, 2048, layout));
    EXPECT_EQ(layout, SkyboxLayout::VerticalCross);
    EXPECT_FALSE(skybox_layout_of(1000, 700, layout));
    EXPECT_FALSE(skybox_layout_of(512, 512, layout));
    EXPECT_FALSE(skybox_layout_of(1026, 769, layout)) << "4:3 but not whole faces";
    EXPECT_FALSE(skybox_layout_of(0, 0, layout));
}

TEST(ExtSkyboxCook, EquirectCoordinates) {
    auto uv = [](glm::vec3 d) { return equirect_coordinates(glm::normalize(d)); };
    EXPECT_NEAR(uv({0, 0, -1}).x, 0.5f, 1e-6f) << "the centre looks along -Z";
    EXPECT_NEAR(uv({1, 0, 0}).x, 0.75f, 1e-6f) << "+X a quarter to the right";
    EXPECT_NEAR(uv({-1, 0, 0}).x, 0.25f, 1e-6f);
    EXPECT_NEAR(std::fmod(uv({0, 0, 1}).x, 1.0f), 0.0f, 1e-6f) << "+Z at the seam";
    EXPECT_NEAR(uv({0, 1, 0}).y, 0.0f, 1e-6f) << "up is the top row";
    EXPECT_NEAR(uv({0, -1, 0}).y, 1.0f, 1e-6f);
    EXPECT_NEAR(uv({1, 0, 0}).y, 0.5f, 1e-6f);
}

// ---- the skybox's diagnostics ---------------------------------------------------------------

struct SkyCook {
    Diagnostics diagnostics;
    std::optional<CookedSkybox> sky;
    std::vector<std::string> inputs, missing;
};

std::unique_ptr<SkyCook> cook_sky(const std::string& dir, const Skybox& skybox) {
    Scene scene;
    scene.path = dir + "/scene.xml";
    scene.files = {scene.path};
    scene.skybox = skybox;
    auto out = std::make_unique<SkyCook>();
    out->sky = cook_skybox(scene, {}, out->diagnostics, out->inputs, out->missing);
    return out;
}

Skybox six(const char* a, const char* b, const char* c, const char* d, const char* e,
           const char* f) {
    Skybox s;
    const char* names[6] = {a, b, c, d, e, f};
    for (int i = 0; i < 6; ++i)
        s.faces[i] = names[i];
    s.line = 3;
    return s;
}

int error_count(const Diagnostics& d) {
    return static_cast<int>(std::count_if(d.items.begin(), d.items.end(), [](const Diagnostic& i) {
        return i.severity == Severity::Error;
    }));
}

TEST(ExtSkyboxCook, SixFacesMustBeSquaresOfOneSizeNamingEach) {
    const std::string dir = fresh_dir("sky_sizes");
    auto grey = [](int, int) { return Rgb{90, 90, 90}; };
    save_png(dir + "/a.png", 8, 8, grey);
    save_png(dir + "/b.png", 8, 4, grey);
    save_png(dir + "/c.png", 16, 16, grey);
    std::unique_ptr<SkyCook> c =
        cook_sky(dir, six("a.png", "b.png", "a.png", "a.png", "c.png", "a.png"));
    EXPECT_FALSE(c->sky);
    ASSERT_EQ(error_count(c->diagnostics), 1) << c->diagnostics.to_string();
    const std::string message = c->diagnostics.to_string();
    EXPECT_TRUE(
        contains(message, "scene.xml:3: error: the six skybox faces must be squares of one size"))
        << message;
    EXPECT_TRUE(contains(message, "right a.png 8x8, left b.png 8x4, top a.png 8x8, bottom a.png "
                                  "8x8, front c.png 16x16, back a.png 8x8"))
        << message;

    std::unique_ptr<SkyCook> good =
        cook_sky(dir, six("a.png", "a.png", "a.png", "a.png", "a.png", "a.png"));
    ASSERT_TRUE(good->sky) << good->diagnostics.to_string();
    EXPECT_EQ(good->sky->face_size(), 8u);
    for (const std::vector<MipLevel>& face : good->sky->faces) {
        ASSERT_EQ(face.size(), 4u) << "8, 4, 2, 1";
        EXPECT_EQ(face.back().width, 1u);
        EXPECT_EQ(face.back().height, 1u);
    }
    EXPECT_EQ(good->sky->layout, SkyboxLayout::Faces);
    EXPECT_EQ(good->sky->sources.size(), 6u);
}

TEST(ExtSkyboxCook, OneErrorPerMissingFileWithWhereItLooked) {
    const std::string dir = fresh_dir("sky_missing");
    save_png(dir + "/a.png", 4, 4, [](int, int) { return Rgb{1, 2, 3}; });
    std::unique_ptr<SkyCook> c =
        cook_sky(dir, six("a.png", "gone.png", "a.png", "gone.png", "also_gone.png", "a.png"));
    EXPECT_FALSE(c->sky);
    EXPECT_EQ(error_count(c->diagnostics), 2) << c->diagnostics.to_string();
    const std::string message = c->diagnostics.to_string();
    EXPECT_TRUE(contains(message, "cannot find the skybox image 'gone.png' (looked for " + dir +
                                      "/gone.png"))
        << message;
    EXPECT_TRUE(contains(message, "cannot find the skybox image 'also_gone.png'")) << message;
    EXPECT_TRUE(std::count(c->missing.begin(), c->missing.end(), dir + "/gone.png") == 1)
        << "the missing list names each place once";
    EXPECT_EQ(std::count(c->inputs.begin(), c->inputs.end(), dir + "/a.png"), 1);
}

TEST(ExtSkyboxCook, OneImageOfNoKnownShapeNamesTheShapesAccepted) {
    const std::string dir = fresh_dir("sky_shape");
    save_png(dir + "/odd.png", 30, 20, [](int, int) { return Rgb{1, 2, 3}; });
    Skybox sky;
    sky.file = "odd.png";
    sky.line = 7;
    std::unique_ptr<SkyCook> c = cook_sky(dir, sky);
    EXPECT_FALSE(c->sky);
    const std::string message = c->diagnostics.to_string();
    EXPECT_TRUE(contains(message, "scene.xml:7: error: the skybox image 'odd.png' is 30x20"))
        << message;
    EXPECT_TRUE(contains(message, "about 2:1") && contains(message, "4:3") &&
                contains(message, "3:4"))
        << message;
}

TEST(ExtSkyboxCook, FoundOutsideTheScenesFolderIsANote) {
    const std::string dir = fresh_dir("sky_elsewhere");
    const std::string other = fresh_dir("sky_elsewhere_images");
    save_png(other + "/a.png", 4, 2, [](int, int) { return Rgb{1, 2, 3}; });
    Scene scene;
    scene.path = dir + "/scene.xml";
    scene.files = {scene.path};
    scene.skybox = Skybox{};
    scene.skybox->file = "a.png";
    SearchPaths search;
    search.include_dirs = {other};
    Diagnostics diagnostics;
    std::vector<std::string> inputs, missing;
    const std::optional<CookedSkybox> sky =
        cook_skybox(scene, search, diagnostics, inputs, missing);
    ASSERT_TRUE(sky) << diagnostics.to_string();
    EXPECT_FALSE(diagnostics.has_errors());
    EXPECT_TRUE(contains(diagnostics.to_string(), "note: skybox image 'a.png' found as"))
        << diagnostics.to_string();
    EXPECT_EQ(sky->layout, SkyboxLayout::Equirectangular);
    EXPECT_EQ(sky->face_size(), 1u) << "width / 4";
}

// ---- headless renders -----------------------------------------------------------------------

class ExtRender : public test::HeadlessTest {
  protected:
    ExtRender() : HeadlessTest("ext_") {}

    // Compiles `xml` as dir/scene.xml (so that images beside it are found) and maps the blob.
    std::optional<Blob> compile_in(const std::string& dir, const std::string& xml) {
        const std::string scene = dir + "/scene.xml";
        write_text(scene, xml);
        Diagnostics diagnostics;
        CompileResult compiled = compile_scene(scene, diagnostics);
        if (diagnostics.has_errors() || compiled.blob.empty()) {
            ADD_FAILURE() << "does not compile:\n" << diagnostics.to_string() << "\n" << xml;
            return std::nullopt;
        }
        write_text(dir + "/scene.orb", std::string(compiled.blob.begin(), compiled.blob.end()));
        Result<Blob> blob = load_blob(dir + "/scene.orb");
        if (!blob) {
            ADD_FAILURE() << "the blob does not load: " << blob.error().what;
            return std::nullopt;
        }
        return std::move(*blob);
    }

    // From the scene's camera.
    std::optional<Image> render(const std::string& name, const BlobView& scene, int size,
                                Shading shading = Shading::Fragment) {
        RenderRequest request;
        request.width = request.height = size;
        request.shading = shading;
        std::optional<RenderResult> r = render_and_keep(name, scene, request);
        if (!r) return std::nullopt;
        return r->image;
    }
};

// A camera of our own, drawn with one renderer: looking from `eye` along `forward`.
struct View {
    glm::vec3 eye, forward, up;
};

class SkyRender : public ExtRender {
  protected:
    // Draws `scene` from each view with one renderer, `size`² pixels, vertical fov `fov`.
    std::vector<Image> draw_views(const BlobView& scene, const std::vector<View>& views, int size,
                                  float fov, bool axes = false) {
        std::vector<Image> images;
        Result<std::unique_ptr<Renderer>> made = Renderer::create(scene);
        if (!made) {
            ADD_FAILURE() << made.error().what;
            return images;
        }
        std::unique_ptr<Renderer> renderer = std::move(*made);
        OffscreenTarget target(size, size);
        EXPECT_TRUE(target.complete());
        for (const View& v : views) {
            target.bind();
            FrameParams params;
            params.view = glm::lookAt(v.eye, v.eye + v.forward, v.up);
            params.projection = glm::perspective(glm::radians(fov), 1.0f, 0.5f, 1000.0f);
            params.width = params.height = size;
            params.axes = axes;
            renderer->draw_frame(params);
            images.push_back(read_pixels(size, size));
            glBindFramebuffer(GL_FRAMEBUFFER, 0);
            keep("view_" + std::to_string(images.size() - 1), images.back());
        }
        return images;
    }
};

// ---- colours --------------------------------------------------------------------------------

TEST_F(ExtRender, WireframeLinesInTheirColourNearestGroupWinsOwnWinsWhiteOtherwise) {
    const std::string dir = fresh_dir("wire_colours");
    const std::string xml = "<world>\n" + camera_xml({0, 0, 20}, {0, 0, 0}, {0, 1, 0}) + R"(
<group>
    <color R="255" G="153" B="0" />
    <group>
        <transform><translate x="-6" y="0" z="0" /></transform>
        <models><model file="box_2_1.3d" /></models>
    </group>
    <group>
        <transform><translate x="-2" y="0" z="0" /></transform>
        <color R="0" G="255" B="0" />
        <group><models><model file="sphere_1_8_8.3d" /></models></group>
    </group>
    <group>
        <transform><translate x="2" y="0" z="0" /></transform>
        <models><model file="sphere_1_8_8.3d" r="0" g="0" b="1" /></models>
    </group>
</group>
<group>
    <transform><translate x="6" y="0" z="0" /></transform>
    <models><model file="box_2_1.3d" /></models>
</group>
</world>
)";
    std::optional<Blob> blob = compile_in(dir, xml);
    ASSERT_TRUE(blob);
    ASSERT_EQ(blob->scene->batches()->size(), 1u) << "colours need no state change";
    std::optional<Image> image = render("wire_colours", blob->view, 256);
    ASSERT_TRUE(image);
    // x = -6, -2, 2, 6 at distance 20 with a 60° fov: columns 61, 106, 150, 194 of 256.
    const Rgb orange{255, 153, 0}, green{0, 255, 0}, blue{0, 0, 255}, white{255, 255, 255};
    const struct {
        int centre;
        Rgb colour;
        const char* what;
    } objects[] = {{61, orange, "the box under the orange group"},
                   {106, green, "the sphere whose nearest coloured group is green"},
                   {150, blue, "the sphere with its own colour"},
                   {194, white, "the box with no colour anywhere"}};
    for (const auto& o : objects) {
        const int total = count_lit_in_columns(*image, o.centre - 20, o.centre + 20);
        const int coloured = count_in_columns(*image, o.colour, o.centre - 20, o.centre + 20);
        EXPECT_GT(coloured, 40) << o.what;
        EXPECT_EQ(coloured, total) << o.what << ": every line pixel is " << str(o.colour);
    }
}

TEST_F(ExtRender, LitColourWithoutMaterialIsDiffuseAndAQuarterAmbient) {
    for (Shading shading : {Shading::Vertex, Shading::Fragment}) {
        const std::string dir = fresh_dir("lit_colour");
        const std::string xml = "<world>\n" + camera_xml({0, 10, 0}, {0, 0, 0}, {0, 0, -1}) + R"(
<lights><light type="directional" dirX="0" dirY="1" dirZ="0" /></lights>
<group>
    <color R="0.4" G="0.2" B="0" />
    <group>
        <transform><translate x="-2" y="0" z="0" /></transform>
        <models><model file="plane_2_1.3d" /></models>
    </group>
    <group>
        <transform><translate x="2" y="0" z="0" /></transform>
        <models><model file="plane_2_1.3d"><color><diffuse R="0" G="0" B="255" /><ambient R="0" G="0" B="0" /></color></model></models>
    </group>
</group>
</world>
)";
        std::optional<Blob> blob = compile_in(dir, xml);
        ASSERT_TRUE(blob);
        std::optional<Image> image = render("lit_colour", blob->view, 128, shading);
        ASSERT_TRUE(image);
        // N·L = 1: diffuse (0.4, 0.2, 0) + global ambient × (0.1, 0.05, 0) = (0.5, 0.25, 0).
        // At height 10 with a 60° fov the planes' centres are at ±2 / 5.77 of the half-width.
        const float x = 2.0f / (10.0f * std::tan(glm::radians(30.0f)));
        EXPECT_TRUE(near(at_ndc(*image, -x, 0), {128, 64, 0}, 1)) << "the group's colour";
        EXPECT_TRUE(near(at_ndc(*image, x, 0), {0, 0, 255}, 1)) << "its own material wins";
    }
}

TEST_F(ExtRender, MaterialColoursPastOneAreClampedOnlyInTheSum) {
    const std::string dir = fresh_dir("past_one");
    const double s = std::sin(glm::radians(60.0)), c = std::cos(glm::radians(60.0));
    std::ostringstream light;
    light.precision(9);
    light << "<lights><light type=\"directional\" dirX=\"" << s << "\" dirY=\"" << c
          << "\" dirZ=\"0\" /></lights>\n";
    const std::string xml =
        "<world>\n" + camera_xml({0, 10, 0}, {0, 0, 0}, {0, 0, -1}) + light.str() + R"(
<group><models><model file="plane_4_1.3d">
    <color><diffuse R="510" G="300" B="0" /><ambient R="0" G="0" B="0" /></color>
</model></models></group>
</world>
)";
    std::optional<Blob> blob = compile_in(dir, xml);
    ASSERT_TRUE(blob);
    EXPECT_FLOAT_EQ(blob->scene->materials()->Get(0)->diffuse().x(), 2.0f);
    for (Shading shading : {Shading::Vertex, Shading::Fragment}) {
        std::optional<Image> image = render("past_one", blob->view, 64, shading);
        ASSERT_TRUE(image);
        // N·L = 0.5: red 2 × 0.5 = 1, green 300/255 × 0.5 = 0.588 (a pre-clamped 1 would give
        // 0.5).
        EXPECT_TRUE(near(at_ndc(*image, 0, 0), {255, 150, 0}, 1));
    }
}

// ---- lines in a lit scene -------------------------------------------------------------------

TEST_F(ExtRender, LinesModelIsLitAndDrawnAsLines) {
    const std::string dir = fresh_dir("lit_lines");
    const std::string xml = "<world>\n" + camera_xml({0, 0, 10}, {0, 0, 0}, {0, 1, 0}) + R"(
<lights><light type="directional" dirX="0" dirY="0" dirZ="1" /></lights>
<group>
    <transform><translate x="-2" y="0" z="0" /></transform>
    <models><model file="sphere_1.5_16_16.3d" /></models>
</group>
<group>
    <transform><translate x="2" y="0" z="0" /></transform>
    <models><model file="sphere_1.5_16_16.3d" lines="true" /></models>
</group>
</world>
)";
    std::optional<Blob> blob = compile_in(dir, xml);
    ASSERT_TRUE(blob);
    const auto& batches = *blob->scene->batches();
    ASSERT_EQ(batches.size(), 2u);
    EXPECT_EQ(batches.Get(0)->pipeline(), fb::Pipeline::Lit);
    EXPECT_EQ(batches.Get(1)->pipeline(), fb::Pipeline::LitLines);
    std::optional<Image> image = render("lit_lines", blob->view, 256);
    ASSERT_TRUE(image);
    // The spheres' centres: x = ±2 at distance 10 with a 60° fov, columns 128 ∓ 44.
    const int filled = count_lit_in_columns(*image, 40, 128);
    const int lines = count_lit_in_columns(*image, 128, 216);
    EXPECT_GT(filled, 2500) << "a filled disc of radius ~33 pixels";
    EXPECT_GT(lines, 300) << "edges";
    EXPECT_LT(lines, filled / 2) << "only edges, not the disc";
    // The filled sphere's middle pixel: ambient 50 + diffuse 200 × N·L, its normal turned
    // atan(2 / 10) from the light.
    const int middle = static_cast<int>(std::lround(50 + 200 * std::cos(std::atan(0.2))));
    EXPECT_TRUE(near(at(*image, 84, 128), {middle, middle, middle}, 2));
    // The lines are lit the same way, not drawn white: greys from the ambient 50 up to 250.
    int white = 0, grey = 0;
    for (int y = 0; y < image->height; ++y)
        for (int x = 128; x < 216; ++x) {
            const Rgb p = at(*image, x, y);
            white += p.r > 250;
            grey += p.r == p.g && p.g == p.b && p.r >= 49 && p.r <= 250;
        }
    EXPECT_EQ(white, 0) << "lit lines are never brighter than the lit colour";
    EXPECT_EQ(grey, lines) << "every line pixel lit grey";
}

// ---- light colours and attenuation ----------------------------------------------------------

TEST_F(ExtRender, LightColoursMultiplyTheMaterialsTerms) {
    const std::string dir = fresh_dir("light_colours");
    const std::string xml = "<world>\n" + camera_xml({0, 10, 0}, {0, 0, 0}, {0, 0, -1}) + R"(
<lights>
    <light type="directional" dirX="0" dirY="1" dirZ="0">
        <diffuse R="255" G="0" B="0" /> <specular R="0" G="255" B="0" /> <ambient R="0" G="0" B="255" />
    </light>
</lights>
<group><models><model file="plane_4_1.3d">
    <color><diffuse R="200" G="200" B="200" /><ambient R="100" G="100" B="100" />
           <specular R="50" G="50" B="50" /><shininess value="0" /></color>
</model></models></group>
</world>
)";
    std::optional<Blob> blob = compile_in(dir, xml);
    ASSERT_TRUE(blob);
    for (Shading shading : {Shading::Vertex, Shading::Fragment}) {
        std::optional<Image> image = render("light_colours", blob->view, 64, shading);
        ASSERT_TRUE(image);
        // Global ambient 100 everywhere; red: + diffuse 200 (clamped at 255); green: + specular
        // 50 (shininess 0: a highlight of 1 wherever N·L > 0); blue: + the light's ambient 100.
        EXPECT_TRUE(near(at_ndc(*image, 0, 0), {255, 150, 200}, 1));
    }
}

TEST_F(ExtRender, PointLightsAreAttenuatedDirectionalOnesNever) {
    const std::string dir = fresh_dir("attenuation");
    auto scene_with = [](const std::string& light) {
        return "<world>\n" + camera_xml({0, 10, 0}, {0, 0, 0}, {0, 0, -1}) + "<lights>" + light +
               "</lights>\n" + R"(<group><models><model file="plane_4_1.3d">
    <color><diffuse R="200" G="200" B="200" /><ambient R="0" G="0" B="0" /></color>
</model></models></group>
</world>
)";
    };
    struct Case {
        std::string light;
        int expected;
        const char* what;
    };
    const Case cases[] = {
        {R"(<light type="point" posX="0" posY="5" posZ="0" linear="0.2" />)", 100,
         "1 / (1 + 0.2 × 5) = 0.5"},
        {R"(<light type="point" posX="0" posY="5" posZ="0" constant="0.5" quadratic="0.06" />)",
         100, "1 / (0.5 + 0.06 × 25) = 0.5"},
        {R"(<light type="point" posX="0" posY="5" posZ="0" constant="2" />)", 100, "1 / 2"},
        {R"(<light type="point" posX="0" posY="5" posZ="0" />)", 200, "GL's default: none"},
        {R"(<light type="directional" dirX="0" dirY="1" dirZ="0" linear="0.2" quadratic="1" />)",
         200, "a directional light is never attenuated"},
    };
    for (const Case& c : cases) {
        std::optional<Blob> blob = compile_in(dir, scene_with(c.light));
        ASSERT_TRUE(blob) << c.what;
        // Straight under the light: N·L = 1, d = 5. Per vertex, a point light is seen from the
        // plane's corners (further, at a slant) and interpolated: only per fragment is exact.
        const bool directional = c.light.find("directional") != std::string::npos;
        for (Shading shading : {Shading::Vertex, Shading::Fragment}) {
            if (shading == Shading::Vertex && !directional) continue;
            std::optional<Image> image = render("attenuation", blob->view, 64, shading);
            ASSERT_TRUE(image);
            EXPECT_TRUE(near(at_ndc(*image, 0, 0), {c.expected, c.expected, c.expected}, 1))
                << c.what;
        }
    }
}

TEST_F(ExtRender, AttenuationScalesTheLightsAmbientToo) {
    const std::string dir = fresh_dir("attenuated_ambient");
    const std::string xml = "<world>\n" + camera_xml({0, 10, 0}, {0, 0, 0}, {0, 0, -1}) + R"(
<lights>
    <light type="point" posX="0" posY="5" posZ="0" constant="2">
        <diffuse R="0" G="0" B="0" /> <specular R="0" G="0" B="0" /> <ambient R="255" G="255" B="255" />
    </light>
</lights>
<group><models><model file="plane_4_1.3d">
    <color><diffuse R="0" G="0" B="0" /><ambient R="100" G="60" B="20" /></color>
</model></models></group>
</world>
)";
    std::optional<Blob> blob = compile_in(dir, xml);
    ASSERT_TRUE(blob);
    std::optional<Image> image = render("attenuated_ambient", blob->view, 64);
    ASSERT_TRUE(image);
    // Global ambient × ambient + ½ × the light's ambient × ambient = 1.5 × (100, 60, 20).
    EXPECT_TRUE(near(at_ndc(*image, 0, 0), {150, 90, 30}, 1));
}

// ---- the skybox -----------------------------------------------------------------------------

// Six faces in GL's order, each its own colour, with a band along its top rows in another so
// that a face upside down shows.
const Rgb kFace[6] = {{200, 40, 40},  {40, 200, 40},  {40, 40, 200},
                      {200, 200, 40}, {40, 200, 200}, {200, 40, 200}};
const Rgb kTopBand{128, 128, 128};
const char* const kFaceFile[6] = {"right.png",  "left.png",  "top.png",
                                  "bottom.png", "front.png", "back.png"};

// Looking along each axis with the up vector that puts each face's top rows at the top of the
// screen in GL's cube map convention (as learnopengl.com's skyboxes are made for it).
std::vector<View> axis_views(glm::vec3 eye) {
    return {{eye, {1, 0, 0}, {0, 1, 0}},  {eye, {-1, 0, 0}, {0, 1, 0}},
            {eye, {0, 1, 0}, {0, 0, -1}}, {eye, {0, -1, 0}, {0, 0, 1}},
            {eye, {0, 0, 1}, {0, 1, 0}},  {eye, {0, 0, -1}, {0, 1, 0}}};
}

std::string six_face_skybox(const std::string& dir) {
    for (int f = 0; f < 6; ++f)
        save_png(dir + "/" + kFaceFile[f], 16, 16,
                 [f](int, int y) { return y < 4 ? kTopBand : kFace[f]; });
    return R"(<skybox right="right.png" left="left.png" top="top.png" bottom="bottom.png" )"
           R"(front="front.png" back="back.png" />)";
}

TEST_F(SkyRender, SixFacesSeenAlongEachAxisFromTheOriginAndFromElsewhere) {
    const std::string dir = fresh_dir("sky_six");
    const std::string xml = "<world>\n" + camera_xml({0, 0, 5}, {0, 0, 0}, {0, 1, 0}) +
                            six_face_skybox(dir) + "\n</world>\n";
    std::optional<Blob> blob = compile_in(dir, xml);
    ASSERT_TRUE(blob);
    ASSERT_TRUE(blob->scene->skybox());
    EXPECT_EQ(blob->scene->skybox()->face_size(), 16u);
    EXPECT_EQ(blob->scene->skybox()->layout(), fb::SkyboxLayout::Faces);
    const char* names[6] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};
    for (const glm::vec3 eye : {glm::vec3(0), glm::vec3(50, -20, 300)}) {
        const std::vector<Image> images = draw_views(blob->view, axis_views(eye), 64, 90.0f);
        ASSERT_EQ(images.size(), 6u);
        for (int f = 0; f < 6; ++f) {
            SCOPED_TRACE(std::string("looking along ") + names[f] + " from (" +
                         std::to_string(eye.x) + ", " + std::to_string(eye.y) + ", " +
                         std::to_string(eye.z) + ")");
            EXPECT_TRUE(near(at_ndc(images[f], 0, 0), kFace[f], 0)) << "the face's middle";
            EXPECT_TRUE(near(at_ndc(images[f], 0.3f, -0.8f), kFace[f], 0)) << "its bottom";
            // With a 90° fov the screen's top edge is the face's: its top band (rows 0..3 of
            // 16) fills the top eighth.
            EXPECT_TRUE(near(at_ndc(images[f], -0.3f, 0.9f), kTopBand, 0)) << "its top rows";
        }
    }
}

TEST_F(SkyRender, FacesFollowGlsCubeMapConventionAcross) {
    // Within a face, GL's convention (and learnopengl.com's images) puts the front face's left
    // column (s = 0, x = -1) on the right of the screen when looking along +Z with +Y up, and
    // the right face's left column (z = +1) on the right when looking along +X: a right-handed
    // world sees the cube from inside its left-handed axes.
    const std::string dir = fresh_dir("sky_across");
    const Rgb marker{250, 250, 250};
    for (int f = 0; f < 6; ++f)
        save_png(dir + "/" + kFaceFile[f], 16, 16,
                 [f, marker](int x, int) { return x < 4 ? marker : kFace[f]; });
    const std::string xml =
        "<world>\n" + camera_xml({0, 0, 5}, {0, 0, 0}, {0, 1, 0}) +
        R"(<skybox right="right.png" left="left.png" top="top.png" bottom="bottom.png" )"
        R"(front="front.png" back="back.png" />)" +
        "\n</world>\n";
    std::optional<Blob> blob = compile_in(dir, xml);
    ASSERT_TRUE(blob);
    const std::vector<Image> images = draw_views(
        blob->view, {{glm::vec3(0), {0, 0, 1}, {0, 1, 0}}, {glm::vec3(0), {1, 0, 0}, {0, 1, 0}}},
        64, 90.0f);
    ASSERT_EQ(images.size(), 2u);
    EXPECT_TRUE(near(at_ndc(images[0], 0.9f, 0), marker, 0)) << "front: its left column, right";
    EXPECT_TRUE(near(at_ndc(images[0], -0.9f, 0), kFace[4], 0));
    EXPECT_TRUE(near(at_ndc(images[1], 0.9f, 0), marker, 0)) << "right: its left column, right";
    EXPECT_TRUE(near(at_ndc(images[1], -0.9f, 0), kFace[0], 0));
}

TEST_F(SkyRender, BehindModelsUnlitAndUnderTheAxes) {
    const std::string dir = fresh_dir("sky_behind");
    const std::string xml =
        "<world>\n" + camera_xml({0, 0, 10}, {0, 0, 0}, {0, 1, 0}) + six_face_skybox(dir) + R"(
<lights><light type="point" posX="0" posY="0" posZ="10"><ambient R="255" G="255" B="255" /></light></lights>
<group><models><model file="sphere_1_16_16.3d">
    <color><diffuse R="0" G="0" B="0" /><ambient R="0" G="0" B="0" /><emissive R="255" G="0" B="0" /></color>
</model></models></group>
</world>
)";
    std::optional<Blob> blob = compile_in(dir, xml);
    ASSERT_TRUE(blob);
    const std::vector<Image> images =
        draw_views(blob->view, {{{0, 0, 10}, {0, 0, -1}, {0, 1, 0}}}, 128, 60.0f, true);
    ASSERT_EQ(images.size(), 1u);
    const Image& image = images[0];
    EXPECT_TRUE(near(at_ndc(image, 0, 0), {255, 0, 0}, 0)) << "the sphere in front of the sky";
    EXPECT_TRUE(near(at_ndc(image, 0.7f, 0.3f), kFace[5], 0))
        << "the sky around it, unlit by the light's ambient";
    // The X axis (red) and the Y axis (green) cross the screen through the middle.
    EXPECT_TRUE(near(at_ndc(image, 0.8f, 0), {255, 0, 0}, 0) ||
                near(at(image, 115, 63), {255, 0, 0}, 0) ||
                near(at(image, 115, 64), {255, 0, 0}, 0))
        << "the X axis over the sky";
    int green_axis = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 60; x < 68; ++x)
            green_axis += at(image, x, y) == Rgb{0, 255, 0};
    EXPECT_GT(green_axis, 40) << "the Y axis over the sky";
}

TEST_F(SkyRender, EquirectangularPanorama) {
    // Rows: the top quarter blue (up), the bottom quarter yellow (down); between them four
    // stripes centred on +Z (the seam), -X, -Z (the middle) and +X.
    const std::string dir = fresh_dir("sky_equirect");
    const Rgb up{20, 20, 230}, down{230, 230, 20};
    const Rgb stripe[4] = {{230, 20, 20}, {20, 230, 20}, {230, 230, 230}, {230, 20, 230}};
    save_png(dir + "/pano.png", 64, 32, [&](int x, int y) {
        if (y < 8) return up;
        if (y >= 24) return down;
        return stripe[((x + 8) / 16) % 4];
    });
    const std::string xml = "<world>\n" + camera_xml({0, 0, 5}, {0, 0, 0}, {0, 1, 0}) +
                            R"(<skybox file="pano.png" />)" + "\n</world>\n";
    std::optional<Blob> blob = compile_in(dir, xml);
    ASSERT_TRUE(blob);
    ASSERT_TRUE(blob->scene->skybox());
    EXPECT_EQ(blob->scene->skybox()->layout(), fb::SkyboxLayout::Equirectangular);
    EXPECT_EQ(blob->scene->skybox()->face_size(), 16u) << "width / 4";
    for (const glm::vec3 eye : {glm::vec3(0), glm::vec3(-40, 7, 12)}) {
        const std::vector<Image> images = draw_views(blob->view, axis_views(eye), 64, 90.0f);
        ASSERT_EQ(images.size(), 6u);
        EXPECT_TRUE(near(at_ndc(images[0], 0, 0), stripe[3], 2)) << "+X";
        EXPECT_TRUE(near(at_ndc(images[1], 0, 0), stripe[1], 2)) << "-X";
        EXPECT_TRUE(near(at_ndc(images[2], 0, 0), up, 2)) << "+Y";
        EXPECT_TRUE(near(at_ndc(images[3], 0, 0), down, 2)) << "-Y";
        EXPECT_TRUE(near(at_ndc(images[4], 0, 0), stripe[0], 2)) << "+Z";
        EXPECT_TRUE(near(at_ndc(images[5], 0, 0), stripe[2], 2)) << "-Z";
    }
    // Not mirrored: looking along -Z with a wide view, +X (u > 0.5) is on the right.
    const std::vector<Image> wide =
        draw_views(blob->view, {{glm::vec3(0), {0, 0, -1}, {0, 1, 0}}}, 64, 120.0f);
    ASSERT_EQ(wide.size(), 1u);
    EXPECT_TRUE(near(at_ndc(wide[0], 0.9f, 0), stripe[3], 2)) << "+X on the right";
    EXPECT_TRUE(near(at_ndc(wide[0], -0.9f, 0), stripe[1], 2)) << "-X on the left";
}

TEST_F(SkyRender, HorizontalAndVerticalCubeCrosses) {
    const std::string dir = fresh_dir("sky_cross");
    // Tiles of 16 pixels. Each face's tile is its colour; the vertical cross's -Z tile is split
    // into a top half (next to -Y in the net) and a bottom half.
    const Rgb split_top{90, 90, 90}, split_bottom{250, 120, 0};
    struct Tile {
        int column, row;
    };
    const Tile horizontal[6] = {{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {3, 1}};
    const Tile vertical[6] = {{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {1, 3}};
    auto painter = [&](const Tile* tiles, bool split) {
        return [=](int x, int y) {
            for (int f = 0; f < 6; ++f) {
                if (x / 16 != tiles[f].column || y / 16 != tiles[f].row) continue;
                if (split && f == 5) return y % 16 < 8 ? split_top : split_bottom;
                return kFace[f];
            }
            return Rgb{0, 0, 0};
        };
    };
    save_png(dir + "/h.png", 64, 48, painter(horizontal, false));
    save_png(dir + "/v.png", 48, 64, painter(vertical, true));
    for (const char* file : {"h.png", "v.png"}) {
        SCOPED_TRACE(file);
        const bool is_vertical = std::string(file) == "v.png";
        const std::string xml = "<world>\n" + camera_xml({0, 0, 5}, {0, 0, 0}, {0, 1, 0}) +
                                "<skybox file=\"" + file + "\" />\n</world>\n";
        std::optional<Blob> blob = compile_in(dir, xml);
        ASSERT_TRUE(blob);
        ASSERT_TRUE(blob->scene->skybox());
        EXPECT_EQ(blob->scene->skybox()->layout(), is_vertical ? fb::SkyboxLayout::VerticalCross
                                                               : fb::SkyboxLayout::HorizontalCross);
        EXPECT_EQ(blob->scene->skybox()->face_size(), 16u);
        const std::vector<Image> images =
            draw_views(blob->view, axis_views(glm::vec3(3, 1, -2)), 64, 90.0f);
        ASSERT_EQ(images.size(), 6u);
        for (int f = 0; f < 5; ++f)
            EXPECT_TRUE(near(at_ndc(images[f], 0, 0), kFace[f], 0)) << "face " << f;
        if (!is_vertical) {
            EXPECT_TRUE(near(at_ndc(images[5], 0, 0), kFace[5], 0)) << "-Z";
        } else {
            // Folded, the -Z tile's half away from -Y is the top of the back wall.
            EXPECT_TRUE(near(at_ndc(images[5], 0, 0.5f), split_bottom, 0)) << "-Z, top";
            EXPECT_TRUE(near(at_ndc(images[5], 0, -0.5f), split_top, 0)) << "-Z, bottom";
        }
    }
}

TEST_F(SkyRender, InfoAndDeterminism) {
    const std::string dir = fresh_dir("sky_info");
    const std::string xml = "<world>\n" + camera_xml({0, 0, 5}, {0, 0, 0}, {0, 1, 0}) +
                            six_face_skybox(dir) + "\n</world>\n";
    write_text(dir + "/scene.xml", xml);
    Diagnostics d1, d2;
    const CompileResult a = compile_scene(dir + "/scene.xml", d1);
    const CompileResult b = compile_scene(dir + "/scene.xml", d2);
    ASSERT_FALSE(a.blob.empty()) << d1.to_string();
    EXPECT_TRUE(a.blob == b.blob) << "two compiles, the same bytes";
    for (const char* face : kFaceFile)
        EXPECT_EQ(std::count(a.inputs.begin(), a.inputs.end(), dir + "/" + face), 1)
            << face << " is an input (for --deps and --watch)";
    const fb::Scene& s = *fb::GetSizePrefixedScene(a.blob.data());
    const std::string text = describe_blob_text(s, a.blob.size());
    EXPECT_TRUE(contains(text, "skybox: faces right.png, left.png, top.png, bottom.png, front.png, "
                               "back.png, 6 faces of 16x16, 5 levels (line 8), RGBA8, "
                               "8184 B"))
        << text;
    const nlohmann::json json = nlohmann::json::parse(describe_blob_json(s, a.blob.size()));
    EXPECT_EQ(json["skybox"], nlohmann::json::parse(R"({"layout": "faces", "face_size": 16,
        "levels": 5, "sources": ["right.png", "left.png", "top.png", "bottom.png", "front.png",
        "back.png"], "line": 8, "format": "RGBA8", "bytes": 8184})"))
        << json;
    // 6 faces × (16² + 8² + 4² + 2² + 1) texels × 4 bytes, after no texture.
    EXPECT_EQ(s.texels()->size(), 6u * (256 + 64 + 16 + 4 + 1) * 4);
}

} // namespace
} // namespace orrery
