// The XML front-end, flattening and camera framing, on scenes given as inline text.
#include "flatten/camera_framing.h"
#include "flatten/flatten.h"
#include "scene_helpers.h"
#include "xml/scene_reader.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace orrery {
namespace {

constexpr const char* kPath = "dir/scene.xml";

using test::of_severity;
using test::ReadResult;

ReadResult read(const std::string& text) {
    return test::read_scene(text, kPath);
}

// Reads a scene that must have no diagnostics at all.
Scene read_clean(const std::string& text) {
    return test::read_clean_scene(text, kPath);
}

// The one error a scene must produce, with its line and a piece of its message.
void expect_single_error(const std::string& text, int line, const std::string& message) {
    ReadResult r = read(text);
    const std::vector<Diagnostic> errors = of_severity(r.diagnostics, Severity::Error);
    ASSERT_EQ(errors.size(), 1u) << r.diagnostics.to_string();
    EXPECT_EQ(errors[0].file, kPath);
    EXPECT_EQ(errors[0].line, line) << errors[0].message;
    EXPECT_NE(errors[0].message.find(message), std::string::npos) << errors[0].message;
    EXPECT_EQ(format_diagnostic(errors[0]).rfind(
                  std::string(kPath) + ":" + std::to_string(line) + ": error: ", 0),
              0u)
        << format_diagnostic(errors[0]);
}

glm::vec3 apply(const glm::mat4& m, glm::vec3 p) {
    return glm::vec3(m * glm::vec4(p, 1.0f));
}

void expect_near(glm::vec3 actual, glm::vec3 expected, const std::string& what) {
    for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(actual[i], expected[i], 1e-5f) << what << " [" << i << "]";
}

TransformOp op(TransformKind kind, glm::vec3 v, float angle = 0.0f) {
    TransformOp t;
    t.kind = kind;
    t.vector = v;
    t.angle_degrees = angle;
    return t;
}

// ---- window and camera ----------------------------------------------------------------------

TEST(SceneReader, ReadsWindowAndCamera) {
    const Scene s = read_clean(R"(<world>
    <window width="1024" height="512" />
    <camera>
        <position x="3" y="2" z="1" />
        <lookAt x="0.5" y="-1" z="0" />
        <up x="0" y="0" z="1" />
        <projection fov="45" near="0.5" far="250" />
    </camera>
</world>)");
    EXPECT_EQ(s.path, kPath);
    EXPECT_EQ(s.window.width, 1024);
    EXPECT_EQ(s.window.height, 512);
    EXPECT_EQ(s.camera.position, glm::vec3(3.0f, 2.0f, 1.0f));
    EXPECT_EQ(s.camera.look_at, glm::vec3(0.5f, -1.0f, 0.0f));
    EXPECT_EQ(s.camera.up, glm::vec3(0.0f, 0.0f, 1.0f));
    EXPECT_EQ(s.camera.fov_degrees, 45.0f);
    EXPECT_EQ(s.camera.near, 0.5f);
    EXPECT_EQ(s.camera.far, 250.0f);
    EXPECT_TRUE(s.camera.has_position);
    EXPECT_TRUE(s.camera.has_look_at);
}

TEST(SceneReader, CourseDefaultsForAnEmptyWorld) {
    const Scene s = read_clean("<world></world>");
    EXPECT_EQ(s.window.width, 800);
    EXPECT_EQ(s.window.height, 800);
    EXPECT_EQ(s.camera.up, glm::vec3(0.0f, 1.0f, 0.0f));
    EXPECT_EQ(s.camera.fov_degrees, 60.0f);
    EXPECT_EQ(s.camera.near, 1.0f);
    EXPECT_EQ(s.camera.far, 1000.0f);
    EXPECT_FALSE(s.camera.has_position);
    EXPECT_FALSE(s.camera.has_look_at);
    EXPECT_TRUE(s.groups.empty());
    EXPECT_TRUE(s.models.empty());
}

TEST(SceneReader, CourseDefaultsForMissingParts) {
    const Scene s = read_clean(R"(<world>
    <window width="640" />
    <camera>
        <position x="1" y="2" z="3" />
        <projection fov="30" />
    </camera>
</world>)");
    EXPECT_EQ(s.window.width, 640);
    EXPECT_EQ(s.window.height, 800);
    EXPECT_TRUE(s.camera.has_position);
    EXPECT_FALSE(s.camera.has_look_at);
    EXPECT_EQ(s.camera.look_at, glm::vec3(0.0f));
    EXPECT_EQ(s.camera.up, glm::vec3(0.0f, 1.0f, 0.0f));
    EXPECT_EQ(s.camera.fov_degrees, 30.0f);
    EXPECT_EQ(s.camera.near, 1.0f);
    EXPECT_EQ(s.camera.far, 1000.0f);

    // A partial vector keeps the default for the coordinates it leaves out.
    const Scene p = read_clean(R"(<world><camera><position y="5" /><up x="1" /></camera></world>)");
    EXPECT_EQ(p.camera.position, glm::vec3(0.0f, 5.0f, 0.0f));
    EXPECT_EQ(p.camera.up, glm::vec3(1.0f, 1.0f, 0.0f));
    EXPECT_FALSE(p.camera.has_look_at);
}

// ---- groups, transforms, models -------------------------------------------------------------

const char* kNested = R"(<world>
    <group>
        <group>
            <group />
        </group>
        <models>
            <model file="a.3d" />
            <model file="sub/b.3d" />
        </models>
        <group>
            <models><model file="c.3d" /></models>
        </group>
    </group>
    <group />
</world>)";

TEST(SceneReader, GroupsParentFirst) {
    const Scene s = read_clean(kNested);
    ASSERT_EQ(s.groups.size(), 5u);
    // Document lines 2, 3, 4, 10, 14; each group after its parent.
    const int parents[] = {-1, 0, 1, 0, -1};
    const int lines[] = {2, 3, 4, 10, 14};
    for (size_t i = 0; i < s.groups.size(); ++i) {
        EXPECT_EQ(s.groups[i].parent, parents[i]) << "group " << i;
        EXPECT_EQ(s.groups[i].line, lines[i]) << "group " << i;
        EXPECT_LT(s.groups[i].parent, static_cast<int>(i)) << "group " << i;
    }
}

TEST(SceneReader, ModelsKeepGroupFileAndLine) {
    const Scene s = read_clean(kNested);
    ASSERT_EQ(s.models.size(), 3u);
    EXPECT_EQ(s.models[0].group, 0);
    EXPECT_EQ(s.models[0].file, "a.3d");
    EXPECT_EQ(s.models[0].line, 7);
    EXPECT_EQ(s.models[1].group, 0);
    EXPECT_EQ(s.models[1].file, "sub/b.3d");
    EXPECT_EQ(s.models[1].line, 8);
    EXPECT_EQ(s.models[2].group, 3);
    EXPECT_EQ(s.models[2].file, "c.3d");
    EXPECT_EQ(s.models[2].line, 11);
}

TEST(SceneReader, TransformsInDocumentOrder) {
    const Scene s = read_clean(R"(<world>
    <group>
        <transform>
            <scale x="2" y="3" z="4" />
            <rotate angle="90" x="0" y="1" z="0" />
            <translate x="1" y="-2" z="0.5" />
            <rotate angle="-45.5" z="1" />
        </transform>
        <transform>
            <translate y="7" />
        </transform>
    </group>
</world>)");
    ASSERT_EQ(s.groups.size(), 1u); // two <transform> blocks: one list, in document order
    const std::vector<TransformOp>& t = s.groups[0].transforms;
    ASSERT_EQ(t.size(), 5u);
    EXPECT_EQ(t[0].kind, TransformKind::Scale);
    EXPECT_EQ(t[0].vector, glm::vec3(2.0f, 3.0f, 4.0f));
    EXPECT_EQ(t[0].line, 4);
    EXPECT_EQ(t[1].kind, TransformKind::Rotate);
    EXPECT_EQ(t[1].vector, glm::vec3(0.0f, 1.0f, 0.0f));
    EXPECT_EQ(t[1].angle_degrees, 90.0f);
    EXPECT_EQ(t[1].line, 5);
    EXPECT_EQ(t[2].kind, TransformKind::Translate);
    EXPECT_EQ(t[2].vector, glm::vec3(1.0f, -2.0f, 0.5f));
    EXPECT_EQ(t[2].line, 6);
    EXPECT_EQ(t[3].kind, TransformKind::Rotate);
    EXPECT_EQ(t[3].vector, glm::vec3(0.0f, 0.0f, 1.0f));
    EXPECT_EQ(t[3].angle_degrees, -45.5f);
    EXPECT_EQ(t[4].kind, TransformKind::Translate);
    EXPECT_EQ(t[4].vector, glm::vec3(0.0f, 7.0f, 0.0f));
    EXPECT_EQ(t[4].line, 10);
}

TEST(SceneReader, ScaleDefaultsToOne) {
    const Scene s =
        read_clean(R"(<world><group><transform><scale x="2" /></transform></group></world>)");
    ASSERT_EQ(s.groups[0].transforms.size(), 1u);
    EXPECT_EQ(s.groups[0].transforms[0].vector, glm::vec3(2.0f, 1.0f, 1.0f));
}

// ---- flattening -----------------------------------------------------------------------------

TEST(Flatten, TranslateThenRotateDiffersFromRotateThenTranslate) {
    const TransformOp translate = op(TransformKind::Translate, {1.0f, 0.0f, 0.0f});
    const TransformOp rotate = op(TransformKind::Rotate, {0.0f, 1.0f, 0.0f}, 90.0f);
    const glm::mat4 tr = local_matrix({translate, rotate});
    const glm::mat4 rt = local_matrix({rotate, translate});
    // As glTranslate then glRotate: the model is rotated about its own origin, then moved.
    expect_near(apply(tr, {0, 0, 0}), {1, 0, 0}, "T·R origin");
    expect_near(apply(tr, {1, 0, 0}), {1, 0, -1}, "T·R +X");
    expect_near(apply(tr, {0, 0, 1}), {2, 0, 0}, "T·R +Z");
    // glRotate then glTranslate: the translation itself is rotated.
    expect_near(apply(rt, {0, 0, 0}), {0, 0, -1}, "R·T origin");
    expect_near(apply(rt, {1, 0, 0}), {0, 0, -2}, "R·T +X");
    EXPECT_GT(glm::length(apply(tr, {0, 0, 0}) - apply(rt, {0, 0, 0})), 1.0f);
}

TEST(Flatten, ScaleAndUnnormalisedAxis) {
    const glm::mat4 m = local_matrix({op(TransformKind::Scale, {2.0f, 3.0f, 4.0f}),
                                      op(TransformKind::Rotate, {0.0f, 0.0f, 5.0f}, 90.0f)});
    // The axis is normalised: 90° about +Z takes +X to +Y, then the scale.
    expect_near(apply(m, {1, 0, 0}), {0, 3, 0}, "scaled rotation");
    EXPECT_EQ(local_matrix({}), glm::mat4(1.0f));
}

TEST(Flatten, WorldMatricesFromSceneText) {
    const Scene s = read_clean(R"(<world>
    <group>
        <transform>
            <translate x="1" y="0" z="0" />
            <rotate angle="90" x="0" y="1" z="0" />
        </transform>
        <group>
            <transform>
                <translate x="0" y="0" z="2" />
                <scale x="2" y="2" z="2" />
            </transform>
        </group>
    </group>
    <group>
        <transform>
            <rotate angle="90" x="0" y="1" z="0" />
            <translate x="1" y="0" z="0" />
        </transform>
    </group>
</world>)");
    const FlatScene flat = flatten_groups(s.groups);
    ASSERT_EQ(flat.nodes.size(), 3u);
    ASSERT_EQ(flat.group_node.size(), 3u);
    EXPECT_EQ(flat.first_animated, 3u); // nothing moves
    std::vector<FlatNode> nodes;        // in group order
    for (int node : flat.group_node)
        nodes.push_back(flat.nodes.at(node));
    EXPECT_EQ(nodes[0].parent, -1);
    EXPECT_EQ(nodes[1].parent, flat.group_node[0]);
    EXPECT_EQ(nodes[2].parent, -1);
    EXPECT_EQ(nodes[0].line, 2);
    EXPECT_EQ(nodes[1].line, 7);
    EXPECT_EQ(nodes[2].line, 14);
    for (const FlatNode& n : nodes)
        EXPECT_TRUE(n.ops.empty());
    expect_near(apply(nodes[0].world, {0, 0, 0}), {1, 0, 0}, "translate-then-rotate origin");
    expect_near(apply(nodes[0].world, {1, 0, 0}), {1, 0, -1}, "translate-then-rotate +X");
    // Child: (1, 0, 0) → scale (2, 0, 0) → translate (2, 0, 2) → parent's rotate (2, 0, -2)
    // → parent's translate (3, 0, -2).
    expect_near(apply(nodes[1].world, {1, 0, 0}), {3, 0, -2}, "child +X");
    expect_near(apply(nodes[1].world, {0, 0, 0}), {3, 0, 0}, "child origin");
    expect_near(apply(nodes[2].world, {0, 0, 0}), {0, 0, -1}, "rotate-then-translate origin");
    expect_near(apply(nodes[2].world, {1, 0, 0}), {0, 0, -2}, "rotate-then-translate +X");
}

// ---- errors ---------------------------------------------------------------------------------

TEST(SceneReaderError, MalformedXmlAttribute) {
    const std::string text = "<world>\n    <window width\"800\" />\n</world>\n";
    expect_single_error(text, 2, "malformed XML");
    ReadResult r = read(text);
    ASSERT_FALSE(r.diagnostics.items.empty());
    const std::string& message = r.diagnostics.items[0].message;
    EXPECT_EQ(message.find("XML_ERROR"), std::string::npos) << message;
    EXPECT_EQ(message.find("ErrorID"), std::string::npos) << message;
    EXPECT_NE(message.find("attribute"), std::string::npos) << message;
}

TEST(SceneReaderError, MalformedXmlMismatchedTag) {
    ReadResult r = read("<world>\n    <group>\n    </groop>\n</world>\n");
    ASSERT_EQ(r.diagnostics.items.size(), 1u);
    const Diagnostic& d = r.diagnostics.items[0];
    EXPECT_EQ(d.severity, Severity::Error);
    // The group opened on line 2 is the element closed wrongly (on line 3).
    EXPECT_TRUE(d.line == 2 || d.line == 3) << d.line;
    EXPECT_NE(d.message.find("malformed XML"), std::string::npos) << d.message;
    EXPECT_EQ(d.message.find("XML_ERROR"), std::string::npos) << d.message;
}

TEST(SceneReaderError, MalformedXmlUnclosedComment) {
    ReadResult r = read("<world>\n<!-- never closed\n</world>\n");
    ASSERT_EQ(r.diagnostics.items.size(), 1u);
    EXPECT_EQ(r.diagnostics.items[0].line, 2);
    EXPECT_NE(r.diagnostics.items[0].message.find("comment"), std::string::npos);
    EXPECT_EQ(r.diagnostics.items[0].message.find("XML_ERROR"), std::string::npos);
}

// Forgetting the closing tags is the most common slip; its message must be words too.
TEST(SceneReaderError, MalformedXmlUnclosedElements) {
    for (const char* text :
         {"<world>\n    <group>\n", "<world>\n<![CDATA[ never closed\n", "<world>\n<!DOCTYPE\n"}) {
        ReadResult r = read(text);
        ASSERT_EQ(r.diagnostics.items.size(), 1u) << text;
        const Diagnostic& d = r.diagnostics.items[0];
        EXPECT_EQ(d.severity, Severity::Error);
        EXPECT_GE(d.line, 1) << text;
        EXPECT_NE(d.message.find("malformed XML"), std::string::npos) << d.message;
        EXPECT_EQ(d.message.find("XML_ERROR"), std::string::npos) << d.message;
    }
}

TEST(SceneReaderError, EmptyFile) {
    ReadResult r = read("");
    ASSERT_EQ(r.diagnostics.items.size(), 1u);
    EXPECT_EQ(r.diagnostics.items[0].line, 0);
    EXPECT_NE(r.diagnostics.items[0].message.find("empty"), std::string::npos);
    EXPECT_EQ(r.diagnostics.items[0].message.find("XML_ERROR"), std::string::npos);
    EXPECT_EQ(format_diagnostic(r.diagnostics.items[0]).rfind("dir/scene.xml: error: ", 0), 0u);
}

TEST(SceneReaderError, NonNumberAttribute) {
    expect_single_error(R"(<world>
    <group>
        <transform>
            <translate x="1" y="two" z="0" />
        </transform>
    </group>
</world>)",
                        4, "<translate> attribute 'y' must be a number, not 'two'");
    expect_single_error("<world>\n<window width=\"800px\" height=\"600\"/>\n</world>", 2,
                        "<window> attribute 'width' must be a number, not '800px'");
    expect_single_error("<world>\n<camera>\n<projection fov=\"inf\"/>\n</camera>\n</world>", 3,
                        "<projection> attribute 'fov' must be a number");
}

TEST(SceneReaderError, RotateWithoutAngle) {
    const std::string text = R"(<world>
    <group>
        <transform>
            <translate x="1" />
            <rotate x="0" y="1" z="0" />
        </transform>
    </group>
</world>)";
    expect_single_error(text, 5, "<rotate> needs an 'angle'");
    // The translate beside it is still read; the rotate is dropped.
    ReadResult r = read(text);
    ASSERT_EQ(r.scene.groups.size(), 1u);
    ASSERT_EQ(r.scene.groups[0].transforms.size(), 1u);
    EXPECT_EQ(r.scene.groups[0].transforms[0].kind, TransformKind::Translate);
}

TEST(SceneReaderError, RotateWithZeroAxis) {
    // glRotatef with a zero axis does nothing: read as no rotation, an error under --strict.
    const std::string text =
        "<world>\n<group>\n<transform>\n<rotate angle=\"30\" />\n</transform>\n</group>\n</world>";
    ReadResult r = read(text);
    EXPECT_FALSE(r.diagnostics.has_errors()) << r.diagnostics.to_string();
    ASSERT_EQ(of_severity(r.diagnostics, Severity::Warning).size(), 1u);
    EXPECT_NE(r.diagnostics.items[0].message.find("axis"), std::string::npos);
    EXPECT_TRUE(r.scene.groups[0].transforms.empty());
    Diagnostics strict;
    ReadOptions options;
    options.strict = true;
    read_scene_text(text, "dir/scene.xml", strict, options);
    ASSERT_EQ(of_severity(strict, Severity::Error).size(), 1u) << strict.to_string();
    EXPECT_EQ(strict.items[0].line, 4);
}

TEST(SceneReaderError, ModelWithoutFile) {
    const std::string text = R"(<world>
    <group>
        <models>
            <model file="ok.3d" />
            <model />
            <model file="" />
        </models>
    </group>
</world>)";
    ReadResult r = read(text);
    const std::vector<Diagnostic> errors = of_severity(r.diagnostics, Severity::Error);
    ASSERT_EQ(errors.size(), 2u) << r.diagnostics.to_string();
    EXPECT_EQ(errors[0].line, 5);
    EXPECT_EQ(errors[1].line, 6);
    EXPECT_NE(errors[0].message.find("<model> needs a 'file'"), std::string::npos);
    ASSERT_EQ(r.scene.models.size(), 1u);
    EXPECT_EQ(r.scene.models[0].file, "ok.3d");
}

TEST(SceneReaderError, WrongRootElement) {
    expect_single_error("<html>\n<group/>\n</html>\n", 1,
                        "the root element is <html>; expected <world>");
    expect_single_error("<?xml version=\"1.0\"?>\n\n<Universe></Universe>\n", 3,
                        "expected <world>");
    ReadResult r = read("<?xml version=\"1.0\"?>\n<!-- only a comment -->\n");
    EXPECT_TRUE(r.diagnostics.has_errors());
}

TEST(SceneReaderError, BadValues) {
    expect_single_error("<world>\n<window width=\"0\" height=\"600\"/>\n</world>", 2,
                        "between 1 and 16384");
    expect_single_error(
        "<world>\n<camera>\n<projection fov=\"60\" near=\"10\" far=\"5\"/>\n</camera>\n</world>", 3,
        "0 < near < far");
    expect_single_error("<world>\n<camera>\n<projection fov=\"180\"/>\n</camera>\n</world>", 3,
                        "fov");
    expect_single_error("<world>\n<camera>\n\n<up x=\"0\" y=\"0\" z=\"0\"/>\n</camera>\n</world>",
                        4, "<up> must not be the zero vector");
}

TEST(SceneReaderError, SeveralErrorsInOneRun) {
    ReadResult r = read(R"(<world>
    <window width="abc" />
    <group>
        <transform><rotate x="1" /></transform>
        <models><model /></models>
    </group>
</world>)");
    const std::vector<Diagnostic> errors = of_severity(r.diagnostics, Severity::Error);
    ASSERT_EQ(errors.size(), 3u) << r.diagnostics.to_string();
    EXPECT_EQ(errors[0].line, 2);
    EXPECT_EQ(errors[1].line, 4);
    EXPECT_EQ(errors[2].line, 5);
}

// ---- warnings -------------------------------------------------------------------------------

TEST(SceneReaderWarning, UnknownElements) {
    ReadResult r = read(R"(<world>
    <fog />
    <camera>
        <zoom />
    </camera>
    <group>
        <color />
        <transform>
            <shear x="1" />
        </transform>
        <models>
            <texture file="t.png" />
        </models>
    </group>
</world>)");
    EXPECT_FALSE(r.diagnostics.has_errors()) << r.diagnostics.to_string();
    const std::vector<Diagnostic> warnings = of_severity(r.diagnostics, Severity::Warning);
    ASSERT_EQ(warnings.size(), 5u) << r.diagnostics.to_string();
    const int lines[] = {2, 4, 7, 9, 12};
    const char* names[] = {"<fog>", "<zoom>", "<color>", "<shear>", "<texture>"};
    for (size_t i = 0; i < warnings.size(); ++i) {
        EXPECT_EQ(warnings[i].line, lines[i]) << warnings[i].message;
        EXPECT_NE(warnings[i].message.find(names[i]), std::string::npos) << warnings[i].message;
        EXPECT_NE(warnings[i].message.find("ignored"), std::string::npos) << warnings[i].message;
    }
    EXPECT_EQ(format_diagnostic(warnings[0]), "dir/scene.xml:2: warning: " + warnings[0].message);
    // What is known is still read.
    EXPECT_EQ(r.scene.groups.size(), 1u);
    EXPECT_TRUE(r.scene.groups[0].transforms.empty());
}

TEST(SceneReaderWarning, UnknownAttributes) {
    ReadResult r = read(R"(<world>
    <window width="800" height="600" depth="3" />
    <group>
        <models>
            <model file="a.3d" colour="red" />
        </models>
        <transform>
            <translate x="1" w="2" />
        </transform>
    </group>
</world>)");
    EXPECT_FALSE(r.diagnostics.has_errors()) << r.diagnostics.to_string();
    const std::vector<Diagnostic> warnings = of_severity(r.diagnostics, Severity::Warning);
    ASSERT_EQ(warnings.size(), 3u) << r.diagnostics.to_string();
    EXPECT_EQ(warnings[0].line, 2);
    EXPECT_NE(warnings[0].message.find("'depth'"), std::string::npos) << warnings[0].message;
    EXPECT_EQ(warnings[1].line, 5);
    EXPECT_NE(warnings[1].message.find("'colour'"), std::string::npos) << warnings[1].message;
    EXPECT_EQ(warnings[2].line, 8);
    EXPECT_NE(warnings[2].message.find("'w'"), std::string::npos) << warnings[2].message;
    ASSERT_EQ(r.scene.models.size(), 1u);
    EXPECT_EQ(r.scene.window.height, 600);
}

TEST(SceneReaderWarning, StrayTextInTransform) {
    ReadResult r = read("<world>\n<group>\n<transform>\n  oops\n</transform>\n</group>\n</world>");
    EXPECT_FALSE(r.diagnostics.has_errors());
    ASSERT_EQ(r.diagnostics.items.size(), 1u);
    EXPECT_EQ(r.diagnostics.items[0].severity, Severity::Warning);
    EXPECT_NE(r.diagnostics.items[0].message.find("'oops'"), std::string::npos);
}

// ---- camera framing -------------------------------------------------------------------------

// Whether every corner of `b` projects inside the frame of `camera` with a square aspect.
::testing::AssertionResult in_view(const Camera& camera, const Bounds& b) {
    const glm::mat4 view = glm::lookAt(camera.position, camera.look_at, camera.up);
    const glm::mat4 projection =
        glm::perspective(glm::radians(camera.fov_degrees), 1.0f, camera.near, camera.far);
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec3 p(corner & 1 ? b.max.x : b.min.x, corner & 2 ? b.max.y : b.min.y,
                          corner & 4 ? b.max.z : b.min.z);
        const glm::vec4 clip = projection * view * glm::vec4(p, 1.0f);
        if (!(clip.w > 0.0f))
            return ::testing::AssertionFailure() << "corner " << corner << " behind the camera";
        const glm::vec3 ndc = glm::vec3(clip) / clip.w;
        for (int i = 0; i < 3; ++i)
            if (!(ndc[i] >= -1.0f && ndc[i] <= 1.0f))
                return ::testing::AssertionFailure()
                       << "corner " << corner << " outside the frame: ndc[" << i
                       << "] = " << ndc[i];
    }
    return ::testing::AssertionSuccess();
}

TEST(CameraFraming, KeepsAFullCamera) {
    Camera c;
    c.position = {5, 6, 7};
    c.look_at = {1, 2, 3};
    c.up = {0, 0, 1};
    c.fov_degrees = 40;
    c.near = 0.1f;
    c.far = 10;
    c.has_position = c.has_look_at = true;
    const Bounds far_away{{100, 100, 100}, {200, 200, 200}};
    const Camera out = frame_camera(c, far_away, true);
    EXPECT_EQ(out.position, c.position);
    EXPECT_EQ(out.look_at, c.look_at);
    EXPECT_EQ(out.up, c.up);
    EXPECT_EQ(out.fov_degrees, c.fov_degrees);
    EXPECT_EQ(out.near, c.near);
    EXPECT_EQ(out.far, c.far);
}

// Numbers read as strtod reads them: plain decimals on a fast path, the rest (spaces, '+',
// hexadecimal) as before, and values strtod calls out of range refused.
TEST(SceneReader, NumbersReadAsStrtodReadsThem) {
    const std::pair<const char*, float> good[] = {{"1.5", 1.5f},
                                                  {"-2", -2.0f},
                                                  {"3e2", 300.0f},
                                                  {" 4 ", 4.0f},
                                                  {"+5", 5.0f},
                                                  {"0x10", 16.0f},
                                                  {".25", 0.25f},
                                                  {"6.", 6.0f},
                                                  {"-0", 0.0f},
                                                  {"0e-999", 0.0f},
                                                  {"1e-30", 1e-30f},
                                                  {"0.1", 0.1f},
                                                  {"123456.789", 123456.789f},
                                                  {"-.5", -0.5f},
                                                  {"007", 7.0f},
                                                  {"0.30000000000000004", 0.3f},
                                                  {"123456789012345678", 123456789012345678.0f},
                                                  {"-33.333333333333333", -33.333333f}};
    for (const auto& [text, value] : good) {
        const Scene s = read_clean(std::string("<world><group><transform><translate x=\"") + text +
                                   "\" y=\"0\" z=\"0\"/></transform></group></world>");
        ASSERT_EQ(s.groups.size(), 1u) << text;
        EXPECT_EQ(s.groups[0].transforms.at(0).vector.x, value) << text;
    }
    for (const char* text :
         {"1e-310", "1e-400", "1e999", "inf", "nan", "1,5", "2x", "1.2.3", "-", "."}) {
        const ReadResult r = read(std::string("<world><group><transform><translate x=\"") + text +
                                  "\"/></transform></group></world>");
        const std::vector<Diagnostic> errors = of_severity(r.diagnostics, Severity::Error);
        ASSERT_EQ(errors.size(), 1u) << text << "\n" << r.diagnostics.to_string();
        EXPECT_NE(errors[0].message.find("must be a number"), std::string::npos) << text;
    }
}

// Every group of a long scene keeps the line it is on in the file.
TEST(SceneReader, LinesOfALongSceneAreTheFiles) {
    std::string text = "<world>\n";
    for (int i = 0; i < 2000; ++i)
        text += "<group/>\n\n\n\n\n\n\n\n\n\n";
    text += "</world>\n";
    Diagnostics d;
    const Scene scene = read_scene_text(text, kPath, d);
    ASSERT_EQ(scene.groups.size(), 2000u) << d.to_string();
    EXPECT_EQ(scene.groups[1].line, 2 + 10);
    EXPECT_EQ(scene.groups.back().line, 2 + 1999 * 10);
}

TEST(CameraFraming, FramesAMissingCamera) {
    const Bounds b{{-1, 0, -2}, {3, 4, 6}};
    Camera c; // neither position nor lookAt
    const Camera out = frame_camera(c, b, true);
    EXPECT_TRUE(out.has_position);
    EXPECT_TRUE(out.has_look_at);
    EXPECT_EQ(out.look_at, 0.5f * (b.min + b.max));
    // On the (1, 1, 1) diagonal from the lookAt.
    const glm::vec3 d = glm::normalize(out.position - out.look_at);
    expect_near(d, glm::normalize(glm::vec3(1.0f)), "view direction");
    EXPECT_TRUE(in_view(out, b));
    EXPECT_EQ(out.up, c.up);
    EXPECT_EQ(out.fov_degrees, c.fov_degrees);
}

TEST(CameraFraming, FramesFromAGivenLookAt) {
    const Bounds b{{-10, -10, -10}, {10, 10, 10}};
    Camera c;
    c.look_at = {0, 0, 0};
    c.has_look_at = true;
    c.fov_degrees = 20; // narrow: the camera must back off
    const Camera out = frame_camera(c, b, true);
    EXPECT_EQ(out.look_at, c.look_at);
    EXPECT_TRUE(in_view(out, b));
    EXPECT_GE(out.far, glm::length(out.position) + glm::length(b.max - b.min) / 2);
}

TEST(CameraFraming, FramesAroundAGivenPosition) {
    const Bounds b{{4, 4, 4}, {6, 6, 6}};
    Camera c;
    c.position = {0, 0, 20};
    c.has_position = true;
    const Camera out = frame_camera(c, b, true);
    EXPECT_EQ(out.position, c.position);
    EXPECT_EQ(out.look_at, glm::vec3(5, 5, 5));
    EXPECT_TRUE(in_view(out, b));
}

TEST(CameraFraming, NothingDrawnFramesTheUnitSphere) {
    const Camera out = frame_camera(Camera{}, Bounds{}, false);
    EXPECT_EQ(out.look_at, glm::vec3(0.0f));
    EXPECT_TRUE(in_view(out, Bounds{{-0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, 0.5f}}));
    EXPECT_GT(glm::length(out.position), 1.0f);
}

TEST(CameraFraming, FramingCheckCanFail) {
    // The check itself: a camera looking away from the bounds does not see them.
    Camera c;
    c.position = {0, 0, 10};
    c.look_at = {0, 0, 20};
    EXPECT_FALSE(in_view(c, Bounds{{-1, -1, -1}, {1, 1, 1}}));
}

} // namespace
} // namespace orrery
