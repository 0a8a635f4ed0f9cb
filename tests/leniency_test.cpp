// Scenes as students write them: what their engines accept is read here too, with a warning
// that names the course rule being bent, and is an error under --strict. Also the reader side
// of our extensions (group colours, model colours, lines, light colours and attenuation,
// skyboxes) and the diagnostics for malformed XML. Every scene here is written for this test.
#include "compile.h"
#include "flatten/flatten.h"
#include "scene_helpers.h"
#include "test_util.h"
#include "xml/scene_reader.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace orrery {
namespace {

constexpr const char* kPath = "students/scene.xml";

using test::of_severity;
using test::ReadResult;

ReadResult read(const std::string& text, bool strict = false) {
    ReadResult r;
    ReadOptions options;
    options.strict = strict;
    r.scene = read_scene_text(text, kPath, r.diagnostics, options);
    return r;
}

// How many diagnostics of `severity` on `line` contain `text`.
int count(const Diagnostics& d, Severity severity, int line, const std::string& text) {
    int n = 0;
    for (const Diagnostic& item : d.items)
        n += item.severity == severity && item.line == line &&
             item.message.find(text) != std::string::npos;
    return n;
}

// Reads `text` leniently, expecting exactly one warning on `line` containing `text_part` and no
// error; then strictly, expecting that warning as an error.
void expect_lenient(const std::string& text, int line, const std::string& text_part) {
    const ReadResult lenient = read(text);
    EXPECT_FALSE(lenient.diagnostics.has_errors()) << lenient.diagnostics.to_string();
    EXPECT_EQ(count(lenient.diagnostics, Severity::Warning, line, text_part), 1)
        << lenient.diagnostics.to_string();
    const ReadResult strict = read(text, true);
    EXPECT_EQ(count(strict.diagnostics, Severity::Error, line, text_part), 1)
        << strict.diagnostics.to_string();
}

// The world matrix of every group, evaluated at `time`, in the IR's group order.
std::vector<glm::mat4> group_worlds(const Scene& scene, double time = 0.0) {
    const FlatScene flat = flatten_groups(scene.groups);
    std::vector<glm::mat4> worlds;
    for (const FlatNode& n : flat.nodes)
        worlds.push_back(evaluate_node(n, worlds, time));
    std::vector<glm::mat4> out;
    for (int node : flat.group_node)
        out.push_back(worlds[node]);
    return out;
}

glm::vec3 origin_of(const Scene& scene, size_t model, double time = 0.0) {
    const std::vector<glm::mat4> worlds = group_worlds(scene, time);
    return glm::vec3(worlds[scene.models[model].group] * glm::vec4(0, 0, 0, 1));
}

::testing::AssertionResult near(glm::vec3 got, glm::vec3 want, float tolerance = 1e-5f) {
    if (glm::length(got - want) <= tolerance) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure()
           << "(" << got.x << ", " << got.y << ", " << got.z << ") is not (" << want.x << ", "
           << want.y << ", " << want.z << ")";
}

// ---- 1. document order ----------------------------------------------------------------------

TEST(DocumentOrder, SeveralTranslatesInA2017GroupAddUp) {
    const std::string text = R"(<scene>
    <group>
        <translate X="1" />
        <translate Y="2" />
        <models><model file="sphere_1_4_4.3d" /></models>
    </group>
</scene>)";
    expect_lenient(text, 4, "only one <translate>");
    const ReadResult r = read(text);
    ASSERT_EQ(r.scene.models.size(), 1u);
    EXPECT_TRUE(near(origin_of(r.scene, 0), {1, 2, 0}));
}

TEST(DocumentOrder, ATransformAfterAModelMovesOnlyWhatFollows) {
    // An engine running this file top to bottom draws A at x = 5 and B at x = 5 + 10, scaled.
    const std::string text = R"(<scene>
    <group>
        <translate X="5" />
        <models><model file="a.3d" /></models>
        <translate X="10" />
        <scale X="2" Y="2" Z="2" />
        <models><model file="b.3d" /></models>
        <group>
            <translate X="1" />
            <models><model file="c.3d" /></models>
        </group>
    </group>
</scene>)";
    const ReadResult r = read(text);
    EXPECT_FALSE(r.diagnostics.has_errors()) << r.diagnostics.to_string();
    EXPECT_EQ(count(r.diagnostics, Severity::Warning, 5, "moves only what follows it"), 1)
        << r.diagnostics.to_string();
    EXPECT_EQ(count(r.diagnostics, Severity::Warning, 7, "only one <models>"), 1);
    ASSERT_EQ(r.scene.models.size(), 3u);
    EXPECT_TRUE(near(origin_of(r.scene, 0), {5, 0, 0}));
    EXPECT_TRUE(near(origin_of(r.scene, 1), {15, 0, 0}));
    // The child group comes after the scale: its translate is scaled too.
    EXPECT_TRUE(near(origin_of(r.scene, 2), {17, 0, 0}));
    const ReadResult strict = read(text, true);
    EXPECT_EQ(count(strict.diagnostics, Severity::Error, 5, "must come before"), 1)
        << strict.diagnostics.to_string();
}

TEST(DocumentOrder, ATransformAfterAChildGroupLeavesThatGroupAlone) {
    const std::string text = R"(<scene>
    <group>
        <group><models><model file="a.3d" /></models></group>
        <translate Y="3" />
        <group><models><model file="b.3d" /></models></group>
    </group>
</scene>)";
    expect_lenient(text, 4, "must come before");
    const ReadResult r = read(text);
    ASSERT_EQ(r.scene.models.size(), 2u);
    EXPECT_TRUE(near(origin_of(r.scene, 0), {0, 0, 0}));
    EXPECT_TRUE(near(origin_of(r.scene, 1), {0, 3, 0}));
    for (size_t g = 0; g < r.scene.groups.size(); ++g)
        EXPECT_LT(r.scene.groups[g].parent, static_cast<int>(g)) << "parent-first order";
}

TEST(DocumentOrder, IncludedContentSeesEveryTransformOfA2017Group) {
    test::write_text(test::tmp_path("lenient_part.xml"),
                     "<scene><group><models><model file=\"b.3d\" /></models></group></scene>");
    const std::string scene_path = test::tmp_path("lenient_includer.xml");
    test::write_text(scene_path, R"(<scene><group file="lenient_part.xml">
    <models><model file="a.3d" /></models>
    <translate X="5" />
</group></scene>)");
    Diagnostics diagnostics;
    const Scene scene = read_scene_file(scene_path, diagnostics);
    EXPECT_FALSE(diagnostics.has_errors()) << diagnostics.to_string();
    ASSERT_EQ(scene.models.size(), 2u);
    EXPECT_TRUE(near(origin_of(scene, 0), {0, 0, 0}));
    EXPECT_TRUE(near(origin_of(scene, 1), {5, 0, 0})) << "the included model, after the translate";
}

TEST(DocumentOrder, WorldStatementsOneOfEachTypeUnderStrict) {
    // "There can only be one transformation of each type": engines apply them all, in order;
    // only --strict holds a scene to it.
    const std::string text = R"(<world><group>
    <transform><rotate angle="10" y="1" /><translate x="1" /></transform>
    <transform><rotate time="4" y="1" /></transform>
    <models><model file="a.3d" /></models>
</group></world>)";
    EXPECT_TRUE(read(text).diagnostics.items.empty()) << read(text).diagnostics.to_string();
    const ReadResult strict = read(text, true);
    EXPECT_EQ(count(strict.diagnostics, Severity::Error, 3,
                    "only one <rotate> (the first is on "
                    "line 2)"),
              1)
        << strict.diagnostics.to_string();
}

TEST(DocumentOrder, WorldTransformAppliesToTheWholeGroupWhereverWritten) {
    // The 2021+ statement: a group's transform applies to all its models and subgroups.
    const ReadResult r = read(R"(<world>
    <group>
        <models><model file="a.3d" /></models>
        <transform><translate x="4" /></transform>
        <transform><translate y="1" /></transform>
    </group>
</world>)");
    EXPECT_TRUE(r.diagnostics.items.empty()) << r.diagnostics.to_string();
    EXPECT_TRUE(near(origin_of(r.scene, 0), {4, 1, 0}));
}

// ---- 1. values students write ---------------------------------------------------------------

TEST(Leniency, ZeroAxisRotateIsNoRotation) {
    const std::string text = R"(<world><group><transform>
    <rotate angle="90" x="0" y="0" z="0" />
    <translate x="1" />
</transform><models><model file="a.3d" /></models></group></world>)";
    expect_lenient(text, 2, "axis must not be all zero");
    const ReadResult r = read(text);
    EXPECT_TRUE(near(origin_of(r.scene, 0), {1, 0, 0}));
    ASSERT_EQ(r.scene.groups[0].transforms.size(), 1u);
}

TEST(Leniency, EmptyAttributeTakesItsDefault) {
    const std::string text = R"(<world><group><transform>
    <translate x="2" y="" z="3" />
</transform><models><model file="a.3d" /></models></group></world>)";
    expect_lenient(text, 2, "'y' is empty");
    EXPECT_TRUE(near(origin_of(read(text).scene, 0), {2, 0, 3}));
}

TEST(Leniency, ColourAbove255IsKeptUnclamped) {
    const std::string text = R"(<world><group><models><model file="a.3d"><color>
    <emissive R="762" G="0" B="255" />
</color></model></models></group></world>)";
    expect_lenient(text, 2, "between 0 and 255");
    const ReadResult r = read(text);
    EXPECT_TRUE(near(r.scene.models[0].material.emissive, {762.0f / 255.0f, 0, 1}));
}

TEST(Leniency, ElementNamesInAnyCase) {
    const std::string text = R"(<world>
    <Camera><Position x="1" y="2" z="3" /><LOOKAT x="0" y="0" z="0" /></Camera>
    <group><transform><translate time="4"><Point x="1" /><Point y="1" /><point x="-1" /><point y="-1" /></translate></transform>
    <Models><MODEL file="a.3d" /></Models></group>
</world>)";
    const ReadResult r = read(text);
    EXPECT_FALSE(r.diagnostics.has_errors()) << r.diagnostics.to_string();
    EXPECT_TRUE(near(r.scene.camera.position, {1, 2, 3}));
    EXPECT_TRUE(r.scene.camera.has_look_at);
    ASSERT_EQ(r.scene.models.size(), 1u);
    ASSERT_EQ(r.scene.groups[0].transforms.size(), 1u);
    EXPECT_EQ(r.scene.groups[0].transforms[0].points.size(), 4u);
    // One warning per spelling, not one per use: <Point> twice is warned about once.
    EXPECT_EQ(count(r.diagnostics, Severity::Warning, 3, "<Point> is read as <point>"), 1)
        << r.diagnostics.to_string();
    EXPECT_EQ(count(r.diagnostics, Severity::Warning, 2, "<Camera> is read as <camera>"), 1);
    EXPECT_TRUE(read(text, true).diagnostics.has_errors());
}

TEST(Leniency, NegativeSpinTimeTurnsBackwards) {
    const std::string text = R"(<world><group><transform>
    <rotate time="-8" y="1" />
    <translate x="1" />
</transform><models><model file="a.3d" /></models></group></world>)";
    expect_lenient(text, 2, "turns the other way");
    const ReadResult r = read(text);
    // A quarter period later the object has turned -90° about Y: +X goes to +Z.
    EXPECT_TRUE(near(origin_of(r.scene, 0, 2.0), {0, 0, 1}));
}

TEST(Leniency, NegativeCurveTimeRunsBackwards) {
    const std::string forwards = R"(<world><group><transform>
    <translate time="4"><point x="1" /><point z="1" /><point x="-1" /><point z="-1" /></translate>
</transform><models><model file="a.3d" /></models></group></world>)";
    std::string backwards = forwards;
    backwards.replace(backwards.find("time=\"4\""), 8, "time=\"-4\"");
    expect_lenient(backwards, 2, "runs the curve backwards");
    const Scene f = read(forwards).scene;
    const Scene b = read(backwards).scene;
    for (double t : {0.0, 0.3, 1.0, 1.7, 2.0, 3.1})
        EXPECT_TRUE(near(origin_of(b, 0, t), origin_of(f, 0, 4.0 - t))) << "t = " << t;
    EXPECT_TRUE(near(origin_of(b, 0, 1.0), {0, 0, -1}));
}

TEST(Leniency, SpotCutoffOutside0To90IsAPointLight) {
    const std::string text = R"(<world><lights>
    <light type="spot" posX="1" dirY="-1" cutoff="120" />
</lights><group><models><model file="a.3d" /></models></group></world>)";
    expect_lenient(text, 2, "as a point light");
    const ReadResult r = read(text);
    ASSERT_EQ(r.scene.lights.size(), 1u);
    EXPECT_EQ(r.scene.lights[0].type, LightType::Point);
    EXPECT_TRUE(near(r.scene.lights[0].position, {1, 0, 0}));
}

TEST(Leniency, LightPositionSpellings) {
    const std::string text = R"(<scene><lights>
    <light type="DIRECTIONAL" posX="1" posY="2" posZ="0" />
    <light type="POINT" X="3" Y="4" Z="5" />
</lights><group><models><model file="a.3d" /></models></group></scene>)";
    expect_lenient(text, 2, "read as the direction towards the light");
    expect_lenient(text, 3, "x, y, z read as it");
    const ReadResult r = read(text);
    ASSERT_EQ(r.scene.lights.size(), 2u);
    EXPECT_TRUE(near(r.scene.lights[0].direction, {1, 2, 0}));
    EXPECT_TRUE(near(r.scene.lights[1].position, {3, 4, 5}));
}

TEST(Leniency, ModelWithoutModelsBlock) {
    std::string text = "<world><group>\n";
    for (int i = 0; i < 5; ++i)
        text += "<group><transform><translate x=\"" + std::to_string(i) +
                "\" /></transform><model file=\"moon.3d\" /></group>\n";
    text += "</group></world>";
    const ReadResult r = read(text);
    EXPECT_FALSE(r.diagnostics.has_errors()) << r.diagnostics.to_string();
    ASSERT_EQ(r.scene.models.size(), 5u);
    EXPECT_TRUE(near(origin_of(r.scene, 4), {4, 0, 0}));
    EXPECT_EQ(of_severity(r.diagnostics, Severity::Warning).size(), 5u);
    EXPECT_EQ(count(r.diagnostics, Severity::Warning, 2, "belongs inside <models>"), 1);
}

TEST(Leniency, TextureAndColorAfterASelfClosedModel) {
    const std::string text =
        R"(<world><lights><light type="point" posX="5" /></lights><group><models>
    <model file="a.3d" />
    <texture file="earth.png" />
    <color><diffuse R="10" G="20" B="30" /></color>
    <model file="b.3d" />
</models></group></world>)";
    expect_lenient(text, 3, "applied to the <model/> on line 2");
    const ReadResult r = read(text);
    ASSERT_EQ(r.scene.models.size(), 2u);
    EXPECT_EQ(r.scene.models[0].texture, "earth.png");
    EXPECT_TRUE(near(r.scene.models[0].material.diffuse, glm::vec3(10, 20, 30) / 255.0f));
    EXPECT_TRUE(r.scene.models[1].texture.empty());
    EXPECT_EQ(count(r.diagnostics, Severity::Warning, 4, "applied to the <model/> on line 2"), 1);
}

TEST(Leniency, The2017StatementsInvalidExamplesStayErrorsUnderStrict) {
    const std::string text = R"(<scene>
    <group>
        <translate X="1" />
        <rotate angle="10" axisY="1" />
        <translate X="2" />
        <models><model file="a.3d" /></models>
        <models><model file="b.3d" /></models>
        <group><models><model file="c.3d" /></models></group>
        <scale X="2" />
    </group>
</scene>)";
    const ReadResult strict = read(text, true);
    EXPECT_EQ(count(strict.diagnostics, Severity::Error, 5, "only one <translate>"), 1)
        << strict.diagnostics.to_string();
    EXPECT_EQ(count(strict.diagnostics, Severity::Error, 7, "only one <models>"), 1);
    EXPECT_EQ(count(strict.diagnostics, Severity::Error, 9, "must come before"), 1);
    EXPECT_FALSE(read(text).diagnostics.has_errors());
}

TEST(Leniency, WorldModelWith2017Attributes) {
    const std::string text =
        R"(<world><lights><light type="point" posX="3" /></lights><group><models>
    <model file="a.3d" texture="earth.jpg" diffR="0.5" diffG="0.25" diffB="1" />
</models></group></world>)";
    expect_lenient(text, 2, "the 2017 statement's form");
    const ReadResult r = read(text);
    ASSERT_EQ(r.scene.models.size(), 1u);
    EXPECT_EQ(r.scene.models[0].texture, "earth.jpg");
    EXPECT_TRUE(r.scene.models[0].has_material);
    EXPECT_TRUE(near(r.scene.models[0].material.diffuse, {0.5f, 0.25f, 1}));
}

TEST(Leniency, ADecimalCommaSaysWhatToWrite) {
    const ReadResult r = read("<world><group><transform>\n<translate x=\"1,5\" />\n"
                              "</transform></group></world>");
    EXPECT_EQ(count(r.diagnostics, Severity::Error, 2, "write '1.5': a decimal point"), 1)
        << r.diagnostics.to_string();
}

TEST(Leniency, DialectsMixed) {
    // A <world> scene with a 2017-style transform straight in its group and axisY.
    const std::string world = R"(<world><group>
    <translate x="1" />
    <transform><rotate angle="90" axisZ="1" /><translate x="1" /></transform>
    <models><model file="a.3d" /></models>
</group></world>)";
    expect_lenient(world, 2, "belongs inside <transform>");
    EXPECT_TRUE(near(origin_of(read(world).scene, 0), {1, 1, 0}));
    // A <scene> with the later <transform> block, a camera and a window.
    const std::string scene = R"(<scene>
    <window width="300" height="200" />
    <camera><position x="0" y="0" z="9" /></camera>
    <group><transform><translate x="2" /></transform><models><model file="a.3d" /></models></group>
</scene>)";
    expect_lenient(scene, 4, "<transform> is the later statements' form");
    const ReadResult r = read(scene);
    EXPECT_EQ(r.scene.window.width, 300);
    EXPECT_TRUE(near(r.scene.camera.position, {0, 0, 9}));
    EXPECT_TRUE(near(origin_of(r.scene, 0), {2, 0, 0}));
    EXPECT_EQ(count(r.diagnostics, Severity::Warning, 3, "not in the 2017 statement"), 1);
}

// ---- 2. the reader side of the extensions ----------------------------------------------------

TEST(Extensions, GroupColourIn0To1And0To255) {
    const ReadResult r = read(R"(<world>
    <group><color R="1" G="0.6" B="0" /><models><model file="a.3d" /></models>
        <group><color R="255" G="51" B="0" /><models><model file="b.3d" r="0" g="0" b="255" /></models></group>
    </group>
</world>)");
    EXPECT_TRUE(r.diagnostics.items.empty()) << r.diagnostics.to_string();
    ASSERT_EQ(r.scene.groups.size(), 2u);
    ASSERT_TRUE(r.scene.groups[0].color);
    EXPECT_TRUE(near(*r.scene.groups[0].color, {1, 0.6f, 0}));
    ASSERT_TRUE(r.scene.groups[1].color);
    EXPECT_TRUE(near(*r.scene.groups[1].color, {1, 0.2f, 0}));
    EXPECT_FALSE(r.scene.models[0].color);
    ASSERT_TRUE(r.scene.models[1].color);
    EXPECT_TRUE(near(*r.scene.models[1].color, {0, 0, 1}));
}

TEST(Extensions, ModelColourElementAndLines) {
    const ReadResult r = read(R"(<world><group><models>
    <model file="a.3d" lines="true"><color R="0" G="128" B="255" /></model>
    <model file="b.3d"><color><diffuse R="255" G="0" B="0" /></color></model>
</models></group></world>)");
    EXPECT_TRUE(r.diagnostics.items.empty()) << r.diagnostics.to_string();
    ASSERT_EQ(r.scene.models.size(), 2u);
    EXPECT_TRUE(r.scene.models[0].lines);
    ASSERT_TRUE(r.scene.models[0].color);
    EXPECT_TRUE(near(*r.scene.models[0].color, {0, 128.0f / 255.0f, 1}));
    EXPECT_FALSE(r.scene.models[0].has_material);
    EXPECT_FALSE(r.scene.models[1].lines);
    EXPECT_TRUE(r.scene.models[1].has_material);
    EXPECT_FALSE(r.scene.models[1].color);
}

TEST(Extensions, LightColoursAndAttenuation) {
    const ReadResult r = read(R"(<world><lights>
    <light type="point" posY="3" r="255" g="128" b="0" constant="0.5" linear="0.25" quadratic="0.125" />
    <light type="directional" dirY="1"><diffuse R="0" G="0" B="255" /><ambient R="51" G="51" B="51" /></light>
</lights><group><models><model file="a.3d" /></models></group></world>)");
    EXPECT_TRUE(r.diagnostics.items.empty()) << r.diagnostics.to_string();
    ASSERT_EQ(r.scene.lights.size(), 2u);
    const Light& a = r.scene.lights[0];
    EXPECT_TRUE(near(a.diffuse, {1, 128.0f / 255.0f, 0}));
    EXPECT_TRUE(near(a.specular, a.diffuse));
    EXPECT_FLOAT_EQ(a.constant_attenuation, 0.5f);
    EXPECT_FLOAT_EQ(a.linear_attenuation, 0.25f);
    EXPECT_FLOAT_EQ(a.quadratic_attenuation, 0.125f);
    const Light& b = r.scene.lights[1];
    EXPECT_TRUE(near(b.diffuse, {0, 0, 1}));
    EXPECT_TRUE(near(b.specular, {1, 1, 1}));
    EXPECT_TRUE(near(b.ambient, glm::vec3(0.2f)));
    EXPECT_FLOAT_EQ(b.constant_attenuation, 1.0f);
}

TEST(Extensions, BadAttenuationIsAnError) {
    const ReadResult r = read(R"(<world><lights>
    <light type="point" constant="0" />
    <light type="point" linear="-1" />
</lights></world>)");
    EXPECT_EQ(count(r.diagnostics, Severity::Error, 2, "must not all be 0"), 1)
        << r.diagnostics.to_string();
    EXPECT_EQ(count(r.diagnostics, Severity::Error, 3, "must not be negative"), 1);
}

TEST(Extensions, SkyboxFacesOrOneFile) {
    const ReadResult six = read(R"(<world>
    <skybox right="px.png" left="nx.png" top="py.png" bottom="ny.png" front="pz.png" back="nz.png" />
</world>)");
    ASSERT_TRUE(six.scene.skybox);
    EXPECT_EQ(six.scene.skybox->faces[0], "px.png");
    EXPECT_EQ(six.scene.skybox->faces[3], "ny.png");
    EXPECT_EQ(six.scene.skybox->faces[5], "nz.png");
    EXPECT_TRUE(six.scene.skybox->file.empty());
    const ReadResult one = read("<world>\n<skybox file=\"stars.png\" />\n</world>");
    ASSERT_TRUE(one.scene.skybox);
    EXPECT_EQ(one.scene.skybox->file, "stars.png");
    EXPECT_EQ(one.scene.skybox->line, 2);
    const ReadResult partial = read("<world>\n<skybox left=\"a.png\" file=\"b.png\" />\n</world>");
    EXPECT_EQ(count(partial.diagnostics, Severity::Error, 2, "all six faces"), 1);
}

// ---- 5. diagnostics for malformed XML --------------------------------------------------------

TEST(MalformedXml, NamesTheElementLeftOpenAndWhereItBegan) {
    const ReadResult r = read(R"(<world>
    <group>
        <models>
            <model file="a.3d" />
        </models>
    <group>
        <models><model file="b.3d" /></models>
    </group>
</world>)");
    ASSERT_TRUE(r.diagnostics.has_errors());
    const std::string text = r.diagnostics.to_string();
    EXPECT_EQ(text.find("XMLElement"), std::string::npos) << text;
    EXPECT_EQ(text.find("XML_ERROR"), std::string::npos) << text;
    EXPECT_NE(text.find("</world> closes <group>, opened on line 2"), std::string::npos) << text;
    EXPECT_EQ(count(r.diagnostics, Severity::Error, 9, "closes <group>"), 1) << text;
}

TEST(MalformedXml, AnElementNeverClosed) {
    const ReadResult r = read("<world>\n  <group>\n    <models>\n      <model file=\"a.3d\">\n");
    const std::string text = r.diagnostics.to_string();
    EXPECT_EQ(count(r.diagnostics, Severity::Error, 4, "<model> opened on line 4 is never closed"),
              1)
        << text;
    EXPECT_EQ(text.find("XMLElement"), std::string::npos) << text;
}

TEST(MalformedXml, AModelNotSelfClosed) {
    const ReadResult r = read(R"(<world><group><models>
    <model file="a.3d">
</models></group></world>)");
    EXPECT_EQ(
        count(r.diagnostics, Severity::Error, 3, "</models> closes <model>, opened on line 2"), 1)
        << r.diagnostics.to_string();
}

// ---- 6. review regressions -------------------------------------------------------------------

TEST(Review, ALongWordInABrokenTagDoesNotOverflowTheStack) {
    // A malformed tag makes the reader try the statement's unquoted form; that must not recurse
    // once per character (std::regex did, and a 100,000-character word crashed the compiler).
    const std::string word(200000, 'A');
    const ReadResult r = read("<world>\n<group " + word + " x=\"1\n</group>\n</world>\n");
    EXPECT_TRUE(r.diagnostics.has_errors());
    // The unquoted form itself still reads, quoted values untouched, lines unchanged.
    const ReadResult bare =
        read("<scene>\n<group>\n<translate X=5 Y = 2 Z=\"3\" />\n<models><model "
             "file=\"a b=c.3d\" /></models></group></scene>");
    EXPECT_FALSE(bare.diagnostics.has_errors()) << bare.diagnostics.to_string();
    ASSERT_EQ(bare.scene.groups.size(), 1u);
    ASSERT_EQ(bare.scene.groups[0].transforms.size(), 1u);
    EXPECT_TRUE(near(bare.scene.groups[0].transforms[0].vector, {5, 2, 3}));
    EXPECT_EQ(bare.scene.groups[0].transforms[0].line, 3);
    ASSERT_EQ(bare.scene.models.size(), 1u);
    EXPECT_EQ(bare.scene.models[0].file, "a b=c.3d");
}

TEST(Review, AnEmptyTimeIsAbsentSoTheTransformIsStatic) {
    // time="" is read as if absent: the rotate turns by its angle and the translate moves by its
    // x, where both used to be errors after a warning that said they were read as absent.
    const std::string text = R"(<scene><group>
    <rotate time="" angle="90" axisZ="1" />
    <translate time="" X="1" />
    <models><model file="a.3d" /></models>
</group></scene>)";
    expect_lenient(text, 2, "'time' is empty");
    expect_lenient(text, 3, "'time' is empty");
    const ReadResult r = read(text);
    EXPECT_TRUE(r.diagnostics.items.size() == 2u) << r.diagnostics.to_string();
    ASSERT_EQ(r.scene.groups.size(), 1u);
    ASSERT_EQ(r.scene.groups[0].transforms.size(), 2u);
    EXPECT_EQ(r.scene.groups[0].transforms[0].kind, TransformKind::Rotate);
    EXPECT_EQ(r.scene.groups[0].transforms[1].kind, TransformKind::Translate);
    EXPECT_TRUE(near(origin_of(r.scene, 0), {0, 1, 0}));
    // An empty r g b is no colour at all, not black.
    const ReadResult colour = read(
        R"(<world><group><models><model file="a.3d" r="" g="" b="" /></models></group></world>)");
    ASSERT_EQ(colour.scene.models.size(), 1u);
    EXPECT_FALSE(colour.scene.models[0].color);
}

TEST(Review, SkyboxInA2017Scene) {
    // The extensions are accepted in both dialects.
    const ReadResult r = read("<scene>\n<skybox file=\"stars.png\" />\n<group><models><model "
                              "file=\"a.3d\" /></models></group>\n</scene>");
    EXPECT_TRUE(r.diagnostics.items.empty()) << r.diagnostics.to_string();
    ASSERT_TRUE(r.scene.skybox);
    EXPECT_EQ(r.scene.skybox->file, "stars.png");
    EXPECT_EQ(r.scene.skybox->line, 2);
}

TEST(Review, NestingTooDeepSaysSo) {
    std::string text = "<world>";
    for (int i = 0; i < 150; ++i)
        text += "<group>";
    for (int i = 0; i < 150; ++i)
        text += "</group>";
    const ReadResult r = read(text + "</world>");
    EXPECT_EQ(count(r.diagnostics, Severity::Error, 1, "nested more than 100 deep"), 1)
        << r.diagnostics.to_string();
}

TEST(Review, ABadAttributeNamesItsElementInTheScenesWords) {
    const ReadResult r = read("<world><group><models>\n<model file=\"a.3d\" lines />\n"
                              "</models></group></world>");
    const std::string text = r.diagnostics.to_string();
    EXPECT_EQ(count(r.diagnostics, Severity::Error, 2, "an attribute is badly formed"), 1) << text;
    EXPECT_NE(text.find("in <model>"), std::string::npos) << text;
    EXPECT_EQ(text.find("XMLElement"), std::string::npos) << text;
}

} // namespace
} // namespace orrery

namespace orrery {
namespace {

// What `orrery info` and the inspector show of a group's transforms is written with
// std::to_chars; it must be the text printf's %g gave, number for number, so that a blob's
// bytes do not change.
std::string printf_g(double value) {
    char text[64];
    std::snprintf(text, sizeof text, "%g", value);
    return text;
}

TEST(DescribeTransforms, NumbersAreWrittenAsPrintfWritesThem) {
    std::vector<float> values = {0.0f,     -0.0f, 1.0f,      -1.0f,      0.5f,     1e-5f,
                                 1.5e-5f,  1e6f,  999999.5f, 1234567.0f, 0.1f,     3.14159265f,
                                 -2.5e-7f, 1e30f, -1e-30f,   100000.0f,  99999.95f};
    uint32_t state = 12345;
    for (int i = 0; i < 20000; ++i) { // random bit patterns, finite ones only
        state = state * 1664525u + 1013904223u;
        float f;
        std::memcpy(&f, &state, sizeof f);
        if (std::isfinite(f)) values.push_back(f);
    }
    for (float v : values) {
        TransformOp op;
        op.kind = TransformKind::Scale;
        op.vector = glm::vec3(v, -v, v * 0.5f);
        const std::string expected =
            "scale " + printf_g(v) + " " + printf_g(-v) + " " + printf_g(v * 0.5f);
        ASSERT_EQ(describe_transforms({op}), expected) << "value " << printf_g(v);
    }
}

TEST(DescribeTransforms, EveryKindOfOpOnItsOwnLine) {
    TransformOp rotate;
    rotate.kind = TransformKind::Rotate;
    rotate.angle_degrees = 45.0f;
    rotate.vector = glm::vec3(0.0f, 1.0f, 0.0f);
    TransformOp spin;
    spin.kind = TransformKind::Spin;
    spin.period = 10.0f;
    spin.vector = glm::vec3(0.0f, 0.0f, 1.0f);
    TransformOp curve;
    curve.kind = TransformKind::Curve;
    curve.period = 2.5f;
    curve.align = true;
    curve.points.resize(4);
    TransformOp translate;
    translate.vector = glm::vec3(1.25f, -3.0f, 0.0f);
    EXPECT_EQ(describe_transforms({rotate, spin, curve, translate}),
              "rotate 45 about 0 1 0\nrotate time=10 about 0 0 1\n"
              "translate time=2.5 align through 4 points\ntranslate 1.25 -3 0");
}

} // namespace
} // namespace orrery
