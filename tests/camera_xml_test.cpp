// The camera as XML: the <camera> element the viewer prints (view/camera_xml.h), read back by
// `orrery render --camera`, and the round trips that make it worth printing: the scene's own
// camera printed and rendered through gives the blob's picture byte for byte, and a moved
// orbit camera's element renders the same through --camera as compiled into the scene.
#include "render_helpers.h"
#include "test_util.h"
#include "view/camera.h"
#include "view/camera_xml.h"
#include "view/xml_elements.h"

#include <gtest/gtest.h>

#include <cstring>
#include <string>

namespace orrery {
namespace {

using test::contains;
using test::run;
using test::sh_quote;

fb::Camera make_camera(glm::vec3 p, glm::vec3 t, glm::vec3 u, float fov, float n, float f) {
    return fb::Camera({p.x, p.y, p.z}, {t.x, t.y, t.z}, {u.x, u.y, u.z}, fov, n, f);
}

bool same_bits(const fb::Camera& a, const fb::Camera& b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

const fb::Camera kFallback = make_camera({1, 2, 3}, {0, 0, 0}, {0, 1, 0}, 60, 1, 1000);

TEST(CameraXml, PrintsTheWorldDialectsElement) {
    const CameraPose pose{{3.0f, 2.5f, -1.0f}, {0.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}};
    EXPECT_EQ(camera_xml(pose, make_camera({}, {}, {0, 1, 0}, 45, 0.5f, 200)),
              "<camera>\n"
              "    <position x=\"3\" y=\"2.5\" z=\"-1\" />\n"
              "    <lookAt x=\"0\" y=\"0\" z=\"0\" />\n"
              "    <up x=\"0\" y=\"1\" z=\"0\" />\n"
              "    <projection fov=\"45\" near=\"0.5\" far=\"200\" />\n"
              "</camera>\n");
}

TEST(CameraXml, EveryFloatReadsBackToItsBits) {
    const float awkward[] = {0.1f, 1.0f / 3.0f, 1e-7f, 12345.678f, -0.0f, 3.4e38f, 7.00000048f};
    for (float v : awkward) {
        const glm::vec3 p(v, -v, v * 0.7f), t(v * 0.3f, 2.0f, -v), u(0.1f, v + 1.0f, 0.2f);
        const fb::Camera c = make_camera(p, t, u, 47.3f, 0.123456789f, 987.654321f);
        const Result<fb::Camera> back = read_camera_xml(camera_xml({p, t, u}, c), kFallback);
        ASSERT_TRUE(back) << v << ": " << back.error().what;
        EXPECT_TRUE(same_bits(*back, c)) << v << ":\n" << camera_xml({p, t, u}, c);
    }
}

TEST(CameraXml, ReadsTheCameraOfAWholeSceneWithoutRegardToCase) {
    const char* scene = R"(<?xml version="1.0"?>
<!-- a scene, as students write them -->
<world>
    <window width="512" height="512" />
    <CAMERA>
        <Position X="5" y='-2' Z="10" />
        <lookat x="1" y="2" z="3"/>
    </CAMERA>
    <group><models><model file="sphere_1_8_8.3d" /></models></group>
</world>
)";
    const Result<fb::Camera> c = read_camera_xml(scene, kFallback);
    ASSERT_TRUE(c) << c.error().line << ": " << c.error().what;
    // What the element leaves out (<up>, <projection>) stays the blob's.
    EXPECT_TRUE(same_bits(*c, make_camera({5, -2, 10}, {1, 2, 3}, {0, 1, 0}, 60, 1, 1000)));
}

TEST(CameraXml, AMissingAttributeKeepsTheBlobsValue) {
    const Result<fb::Camera> c =
        read_camera_xml(R"(<camera><position z="9"/><projection fov="30"/></camera>)", kFallback);
    ASSERT_TRUE(c) << c.error().what;
    EXPECT_TRUE(same_bits(*c, make_camera({1, 2, 9}, {0, 0, 0}, {0, 1, 0}, 30, 1, 1000)));
}

// Each bad input: the line and the message it gets.
TEST(CameraXml, BadInputNamesItsLine) {
    const struct {
        const char* text;
        int line;
        const char* what;
    } cases[] = {
        {"<camera>\n<position x=\"1\" y=\"abc\"/>\n</camera>", 2,
         "<position> attribute 'y' must be a number, not 'abc'"},
        {"<camera>\n\n<target x=\"1\"/></camera>", 3,
         "<camera> has no element <target> (it has position, lookAt, up and projection)"},
        {"<camera><up x=\"0\" y=\"0\" z=\"0\"/></camera>", 1, "<up> must not be the zero vector"},
        {"<camera>\n<projection fov=\"180\"/></camera>", 2,
         "<projection> fov must be between 0 and 180 degrees"},
        {"<camera><projection near=\"10\" far=\"5\"/></camera>", 1,
         "<projection> needs 0 < near < far"},
        {"<camera><position w=\"1\"/></camera>", 1,
         "<position> has no attribute 'w' (it has x, y, z)"},
        {"<world>\n  <camera>\n  <position x=\"1\">\n</camera>", 4,
         "</camera> closes <position> of line 3"},
        {"<camera>\n<position x=\"1\"/>", 1, "<camera> is not closed"},
        {"<world><group/></world>", 1,
         "no <camera> element, neither alone nor in the scene's root <world>"},
        {"scene.xml", 1, "no XML element"},
        {"<camera><position x=\"1\" x=\"2\"/></camera>", 1, "<position> has attribute 'x' twice"},
        {"<camera><position x=1/></camera>", 1, "<position> attribute 'x' needs a quoted value"},
        {"<camera a=\"1\"/>", 1, "<camera> has no attributes ('a')"},
        {"<camera/>\n<camera/>", 2, "<camera> is a second root element"},
        {"<!-- open", 1, "a comment is not closed"},
    };
    for (const auto& c : cases) {
        const Result<fb::Camera> read = read_camera_xml(c.text, kFallback);
        ASSERT_FALSE(read) << c.text;
        EXPECT_EQ(read.error().line, c.line) << c.text;
        EXPECT_EQ(read.error().what, c.what) << c.text;
    }
}

TEST(XmlElements, KeepsNestingAttributesAndLines) {
    const Result<std::vector<XmlElement>> e =
        scan_xml_elements("<a k='1'>\n <![CDATA[<b>]]><b x=\"2\" y = '3'/>\n <c></c>\n</a>");
    ASSERT_TRUE(e) << e.error().what;
    ASSERT_EQ(e->size(), 3u);
    EXPECT_EQ((*e)[0].name, "a");
    EXPECT_EQ((*e)[0].parent, -1);
    EXPECT_EQ((*e)[1].name, "b");
    EXPECT_EQ((*e)[1].line, 2);
    EXPECT_EQ((*e)[1].parent, 0);
    ASSERT_EQ((*e)[1].attributes.size(), 2u);
    EXPECT_EQ((*e)[1].attributes[1].first, "y");
    EXPECT_EQ((*e)[1].attributes[1].second, "3");
    EXPECT_EQ((*e)[2].line, 3);
}

// A lit scene whose camera has numbers that no short decimal holds.
const std::string kCamera = R"(<camera>
        <position x="3.7" y="2.1" z="-4.3" />
        <lookAt x="0.1" y="0.2" z="0.3" />
        <up x="0.1" y="1" z="0" />
        <projection fov="53.3" near="0.7" far="77.7" />
    </camera>)";

std::string scene_with(const std::string& camera) {
    return R"(<world>
    <window width="96" height="80" />
    )" + camera +
           R"(
    <lights><light type="point" posx="3" posy="5" posz="2" /></lights>
    <group>
        <models><model file="sphere_1_16_16.3d" /></models>
        <group>
            <translate x="1.5" y="0" z="0" />
            <models><model file="box_1_2.3d" /></models>
        </group>
    </group>
</world>
)";
}

bool same_pixels(const Image& a, const Image& b) {
    return a.width == b.width && a.height == b.height && a.rgba == b.rgba;
}

class CameraRender : public test::HeadlessTest {
  protected:
    CameraRender() : HeadlessTest("camera_") {}
};

TEST_F(CameraRender, TheScenesOwnCameraPrintedRendersTheSamePicture) {
    // Framed by orreryc: a position and lookAt with every bit of the float in use.
    const std::optional<Blob> blob =
        compile("own", scene_with(R"(<camera><projection fov="53.3" near="0.7" far="77.7" />
        </camera>)"));
    ASSERT_TRUE(blob);
    const fb::Camera& own = *blob->scene->camera();
    const std::optional<RenderResult> direct = render_and_keep("direct", blob->view, {});
    ASSERT_TRUE(direct);

    const std::string printed = camera_xml(scene_camera_pose(own), own);
    // Through a different fallback, so that every number must come from the text.
    const Result<fb::Camera> read = read_camera_xml(printed, kFallback);
    ASSERT_TRUE(read) << read.error().what;
    EXPECT_TRUE(same_bits(*read, own)) << printed;
    RenderRequest request;
    request.camera = *read;
    const std::optional<RenderResult> through = render_and_keep("through", blob->view, request);
    ASSERT_TRUE(through);
    EXPECT_TRUE(same_pixels(direct->image, through->image));
}

TEST_F(CameraRender, AMovedOrbitCameraRendersAsTheSceneCompiledWithIt) {
    const std::optional<Blob> blob = compile("moved_base", scene_with(kCamera));
    ASSERT_TRUE(blob);
    const fb::Camera& own = *blob->scene->camera();
    OrbitCamera orbit = OrbitCamera::from_pose(scene_camera_pose(own));
    orbit.orbit(0.7f, 0.3f);
    orbit.zoom(1.5f);
    const std::string printed = camera_xml(orbit.pose(), own);

    const std::optional<Blob> compiled = compile("moved_compiled", scene_with(printed));
    ASSERT_TRUE(compiled);
    const std::optional<RenderResult> expected = render_and_keep("compiled", compiled->view, {});
    const Result<fb::Camera> read = read_camera_xml(printed, own);
    ASSERT_TRUE(read) << read.error().what;
    RenderRequest request;
    request.camera = *read;
    const std::optional<RenderResult> through = render_and_keep("through", blob->view, request);
    const std::optional<RenderResult> before = render_and_keep("before", blob->view, {});
    ASSERT_TRUE(expected && through && before);
    EXPECT_TRUE(same_pixels(expected->image, through->image));
    // The camera did move: the test would see a --camera that changed nothing.
    EXPECT_FALSE(same_pixels(before->image, through->image));
}

// `orrery render --camera`, the program itself: the element's text, a file holding it, and a
// whole scene file, each byte for byte the PNG of the blob's own camera; bad input by line.
class CameraOption : public ::testing::Test {
  protected:
    static std::string path(const std::string& name) {
        return test::tmp_path("camera_cli_" + name);
    }
    static test::CommandResult render(const std::string& blob, const std::string& png,
                                      const std::string& options) {
        return run(sh_quote(test::bin_path("orrery")) + " render " + sh_quote(blob) + " -o " +
                   sh_quote(png) + " " + options);
    }
    static std::optional<Blob> blob(const std::string& name, const std::string& xml) {
        return test::compile_to_blob("camera_cli_" + name, name, xml);
    }
};

TEST_F(CameraOption, TextFileAndSceneRenderTheBlobsPictureByteForByte) {
    const std::optional<Blob> b = blob("own", scene_with(kCamera));
    ASSERT_TRUE(b);
    const std::string orb = path("own.orb");
    const fb::Camera& own = *b->scene->camera();
    const std::string printed = camera_xml(scene_camera_pose(own), own);
    test::write_text(path("printed.xml"), printed);
    test::CommandResult r = render(orb, path("direct.png"), "");
    ASSERT_EQ(r.status, 0) << r.output;
    const std::string direct = test::read_text(path("direct.png"));
    const std::pair<std::string, std::string> ways[] = {
        {"text", "--camera " + sh_quote(printed)},
        {"file", "--camera " + sh_quote(path("printed.xml"))},
        {"scene", "--camera " + sh_quote(path("own.xml"))},
    };
    for (const auto& [name, option] : ways) {
        r = render(orb, path(name + ".png"), option);
        ASSERT_EQ(r.status, 0) << name << ": " << r.output;
        EXPECT_EQ(test::read_text(path(name + ".png")), direct) << name;
    }
}

TEST_F(CameraOption, AMovedCameraRendersAsTheSceneCompiledWithIt) {
    const std::optional<Blob> b = blob("base", scene_with(kCamera));
    ASSERT_TRUE(b);
    const fb::Camera& own = *b->scene->camera();
    FpsCamera fps = FpsCamera::from_pose(scene_camera_pose(own));
    fps.turn(0.2f, -0.1f);
    fps.move(1.0f, 0.5f, 0.25f);
    const std::string printed = camera_xml(fps.pose(), own);
    ASSERT_TRUE(blob("moved", scene_with(printed)));
    test::CommandResult r = render(path("moved.orb"), path("moved.png"), "");
    ASSERT_EQ(r.status, 0) << r.output;
    r = render(path("base.orb"), path("base_through.png"), "--camera " + sh_quote(printed));
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(test::read_text(path("base_through.png")), test::read_text(path("moved.png")));
    r = render(path("base.orb"), path("base.png"), "");
    EXPECT_NE(test::read_text(path("base.png")), test::read_text(path("moved.png")));
}

TEST_F(CameraOption, BadCameraIsBadInputWithItsLine) {
    ASSERT_TRUE(blob("bad", scene_with(kCamera)));
    const std::string orb = path("bad.orb");
    test::CommandResult r = render(
        orb, path("bad.png"), "--camera " + sh_quote("<camera>\n<up x=\"0\" y=\"0\"/></camera>"));
    EXPECT_EQ(r.status, 1);
    EXPECT_TRUE(contains(r.output, "--camera:2: error: <up> must not be the zero vector"))
        << r.output;
    test::write_text(path("bad_camera.xml"),
                     "<world>\n<camera>\n<projection fov=\"x\"/>\n</camera>\n</world>\n");
    r = render(orb, path("bad.png"), "--camera " + sh_quote(path("bad_camera.xml")));
    EXPECT_EQ(r.status, 1);
    EXPECT_TRUE(contains(r.output, path("bad_camera.xml") +
                                       ":3: error: <projection> attribute 'fov' must be a "
                                       "number, not 'x'"))
        << r.output;
    r = render(orb, path("bad.png"), "--camera " + sh_quote(path("nowhere.xml")));
    EXPECT_EQ(r.status, 1);
    EXPECT_TRUE(contains(r.output, path("nowhere.xml") + ": error: cannot read the file"))
        << r.output;
    EXPECT_FALSE(test::file_exists(path("bad.png")));
    r = render(orb, path("bad.png"), "--camera");
    EXPECT_EQ(r.status, 2) << r.output;
    r = render(orb, path("bad.png"), "--camera ''");
    EXPECT_EQ(r.status, 2) << r.output;
}

} // namespace
} // namespace orrery
