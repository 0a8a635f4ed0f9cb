// The two XML dialects: the 2017/18 <scene> (transforms straight in <group>, X= and axisX=,
// colours as <model> attributes in 0..1, the statement's own unquoted and typographic quotes)
// and the <world> dialect's extras (colours, textures, lights, primitives, suggestions), and the
// IR both must agree on.
#include "blob/blob.h"
#include "compile.h"
#include "flatten/flatten.h"
#include "scene_helpers.h"
#include "test_util.h"
#include "xml/scene_reader.h"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

namespace orrery {
namespace {

using test::bin_path;
using test::file_exists;
using test::tmp_path;
using test::write_text;

constexpr const char* kPath = "course/scene.xml";

using test::of_severity;
using test::ReadResult;

ReadResult read(const std::string& text) {
    return test::read_scene(text, kPath);
}

// Under --strict: the statements' rules, where the default reads students' leniencies.
ReadResult read_strict(const std::string& text) {
    ReadResult r;
    ReadOptions options;
    options.strict = true;
    r.scene = read_scene_text(text, kPath, r.diagnostics, options);
    return r;
}

// Reads a scene that must have no diagnostics at all.
Scene read_clean(const std::string& text) {
    return test::read_clean_scene(text, kPath);
}

// The diagnostics of `severity` on `line` whose message contains `text`.
int count_on_line(const Diagnostics& d, Severity severity, int line, const std::string& text) {
    int n = 0;
    for (const Diagnostic& item : d.items)
        n += item.severity == severity && item.line == line &&
             item.message.find(text) != std::string::npos;
    return n;
}

// The statement's typographic closing quote, U+201D, in UTF-8.
const std::string kCurly = "\xe2\x80\x9d";

std::string curly(std::string text) {
    for (size_t at = text.find('@'); at != std::string::npos; at = text.find('@', at))
        text.replace(at, 1, kCurly);
    return text;
}

::testing::AssertionResult near(glm::vec3 got, glm::vec3 want, float tolerance = 1e-6f) {
    if (glm::length(got - want) <= tolerance) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure()
           << "(" << got.x << ", " << got.y << ", " << got.z << ") is not (" << want.x << ", "
           << want.y << ", " << want.z << ")";
}

// ---- the 2017 dialect -----------------------------------------------------------------------

TEST(Dialect2017, TransformsWithCapitalAxes) {
    const Scene s = read_clean(R"(<scene>
    <group>
        <translate X="5" Z="2" />
        <rotate angle="45" axisY="1" />
        <scale X="2" />
        <models><model file="sphere.3d" /></models>
        <group>
            <translate Y="-1.5" />
            <rotate time="10" axisX="0" axisY="1" axisZ="0" />
            <models><model file="cone.3d" /></models>
        </group>
    </group>
</scene>)");
    ASSERT_EQ(s.groups.size(), 2u);
    const std::vector<TransformOp>& t = s.groups[0].transforms;
    ASSERT_EQ(t.size(), 3u);
    EXPECT_EQ(t[0].kind, TransformKind::Translate);
    EXPECT_EQ(t[0].vector, glm::vec3(5, 0, 2)) << "a missing axis is 0";
    EXPECT_EQ(t[0].line, 3);
    EXPECT_EQ(t[1].kind, TransformKind::Rotate);
    EXPECT_EQ(t[1].angle_degrees, 45.0f);
    EXPECT_EQ(t[1].vector, glm::vec3(0, 1, 0)) << "missing axis components are 0";
    EXPECT_EQ(t[2].kind, TransformKind::Scale);
    EXPECT_EQ(t[2].vector, glm::vec3(2, 1, 1)) << "a missing scale factor is 1";
    const std::vector<TransformOp>& child = s.groups[1].transforms;
    EXPECT_EQ(s.groups[1].parent, 0);
    ASSERT_EQ(child.size(), 2u);
    EXPECT_EQ(child[0].vector, glm::vec3(0, -1.5f, 0));
    EXPECT_EQ(child[1].kind, TransformKind::Spin);
    EXPECT_EQ(child[1].period, 10.0f);
    EXPECT_EQ(child[1].vector, glm::vec3(0, 1, 0));
    ASSERT_EQ(s.models.size(), 2u);
    EXPECT_EQ(s.models[0].file, "sphere.3d");
    EXPECT_EQ(s.models[0].group, 0);
    EXPECT_EQ(s.models[1].group, 1);
}

TEST(Dialect2017, CatmullRomTranslateWithCapitalPoints) {
    const Scene s = read_clean(R"(<scene>
    <group>
        <translate time="10">
            <point X="1" Y="0" Z="1" />
            <point X="0.707" Y="0.707" Z="1" />
            <point X="0" Y="1" Z="1" />
            <point X="-1" Z="1" />
        </translate>
        <models><model file="teapot_10.3d" /></models>
    </group>
</scene>)");
    ASSERT_EQ(s.groups.size(), 1u);
    ASSERT_EQ(s.groups[0].transforms.size(), 1u);
    const TransformOp& op = s.groups[0].transforms[0];
    EXPECT_EQ(op.kind, TransformKind::Curve);
    EXPECT_EQ(op.period, 10.0f);
    EXPECT_FALSE(op.align);
    const std::vector<glm::vec3> points = {{1, 0, 1}, {0.707f, 0.707f, 1}, {0, 1, 1}, {-1, 0, 1}};
    EXPECT_EQ(op.points, points);
}

TEST(Dialect2017, CurveWithThreePointsIsAnError) {
    ReadResult r = read(R"(<scene>
    <group>
        <translate time="10">
            <point X="1" /> <point X="2" /> <point X="3" />
        </translate>
    </group>
</scene>)");
    EXPECT_EQ(count_on_line(r.diagnostics, Severity::Error, 3, "4"), 1)
        << r.diagnostics.to_string();
    EXPECT_TRUE(r.scene.groups.at(0).transforms.empty());
}

TEST(Dialect2017, ModelColourAttributes) {
    const Scene s = read_clean(R"(<scene>
    <group>
        <models>
            <model file="a.3d" diffR="0.8" diffG="0.8" diffB="0.15" specR="1" specG="0.5"
                   specB="0.25" emisR="0.1" emisG="0.2" emisB="0.3" ambR="0.05" ambG="0.06"
                   ambB="0.07" shininess="64" texture="earth.jpg" />
            <model file="b.3d" emissR="0.5" emissG="0.25" emissB="1" diffR="0.5" />
            <model file="c.3d" diffuseR="0.1" diffuseG="0.2" diffuseB="0.3" emissiveB="1" />
            <model file="d.3d" />
        </models>
    </group>
</scene>)");
    ASSERT_EQ(s.models.size(), 4u);
    const MaterialDesc& a = s.models[0].material;
    EXPECT_TRUE(near(a.diffuse, {0.8f, 0.8f, 0.15f}));
    EXPECT_TRUE(near(a.specular, {1.0f, 0.5f, 0.25f}));
    EXPECT_TRUE(near(a.emissive, {0.1f, 0.2f, 0.3f}));
    EXPECT_TRUE(near(a.ambient, {0.05f, 0.06f, 0.07f}));
    EXPECT_EQ(a.shininess, 64.0f);
    EXPECT_EQ(s.models[0].texture, "earth.jpg");
    EXPECT_EQ(s.models[0].texture_line, 4);
    const MaterialDesc& b = s.models[1].material;
    EXPECT_TRUE(near(b.emissive, {0.5f, 0.25f, 1.0f})) << "emissR is emisR";
    // Components left out keep the statement's defaults.
    EXPECT_TRUE(near(b.diffuse, {0.5f, 200 / 255.0f, 200 / 255.0f}));
    EXPECT_TRUE(near(b.ambient, glm::vec3(50 / 255.0f)));
    EXPECT_TRUE(s.models[1].texture.empty());
    EXPECT_TRUE(near(s.models[2].material.diffuse, {0.1f, 0.2f, 0.3f}));
    EXPECT_TRUE(near(s.models[2].material.emissive, {0, 0, 1}));
    const MaterialDesc& d = s.models[3].material;
    EXPECT_TRUE(near(d.diffuse, glm::vec3(200 / 255.0f)));
    EXPECT_TRUE(near(d.ambient, glm::vec3(50 / 255.0f)));
    EXPECT_TRUE(near(d.specular, glm::vec3(0)));
    EXPECT_TRUE(near(d.emissive, glm::vec3(0)));
    EXPECT_EQ(d.shininess, 0.0f);
}

TEST(Dialect2017, ColourOutOfZeroToOneIsAnError) {
    ReadResult r = read("<scene>\n<group>\n<models>\n<model file=\"a.3d\" diffR=\"200\" />\n"
                        "</models>\n</group>\n</scene>");
    EXPECT_EQ(count_on_line(r.diagnostics, Severity::Error, 4, "between 0 and 1"), 1)
        << r.diagnostics.to_string();
}

TEST(Dialect2017, Lights) {
    const Scene s = read_clean(R"(<scene>
    <lights>
        <light type="POINT" posX="0" posY="10" posZ="0" />
        <light type="DIRECTIONAL" dirX="1" dirY="1" dirZ="1" />
        <light type="SPOT" posX="1" posY="2" posZ="3" dirX="0" dirY="-1" dirZ="0" angle="30" />
        <light type="SPOT" posX="0" posY="5" posZ="0" dirX="0" dirY="-1" dirZ="0" cutoff="20" />
    </lights>
    <group>
        <models><model file="sphere.3d" /></models>
    </group>
</scene>)");
    ASSERT_EQ(s.lights.size(), 4u);
    EXPECT_EQ(s.lights[0].type, LightType::Point);
    EXPECT_EQ(s.lights[0].position, glm::vec3(0, 10, 0));
    EXPECT_EQ(s.lights[0].group, -1);
    EXPECT_EQ(s.lights[0].line, 3);
    EXPECT_EQ(s.lights[1].type, LightType::Directional);
    EXPECT_EQ(s.lights[1].direction, glm::vec3(1, 1, 1));
    EXPECT_EQ(s.lights[2].type, LightType::Spot);
    EXPECT_EQ(s.lights[2].position, glm::vec3(1, 2, 3));
    EXPECT_EQ(s.lights[2].direction, glm::vec3(0, -1, 0));
    EXPECT_EQ(s.lights[2].cutoff_degrees, 30.0f) << "angle= is the cutoff";
    EXPECT_EQ(s.lights[3].cutoff_degrees, 20.0f);
}

TEST(Dialect2017, ModelsStraightInTheScene) {
    // Phase 1's example, exactly as the statement prints it (typographic quotes).
    ReadResult r = read(curly("<scene>\n     <model file=@sphere.3d@ />\n"
                              "     <model file=@plane.3d@ />\n</scene>"));
    EXPECT_FALSE(r.diagnostics.has_errors()) << r.diagnostics.to_string();
    ASSERT_EQ(r.scene.models.size(), 2u);
    EXPECT_EQ(r.scene.models[0].file, "sphere.3d");
    EXPECT_EQ(r.scene.models[1].file, "plane.3d");
    EXPECT_EQ(r.scene.models[0].line, 2);
    EXPECT_EQ(r.scene.models[1].line, 3);
    ASSERT_EQ(r.scene.groups.size(), 1u);
    EXPECT_EQ(r.scene.models[0].group, 0);
}

TEST(Dialect2017, StatementQuotingIsReadWithAWarning) {
    // The statement's phase 2 example, character for character: X=5 unquoted, file=”sphere.3d”.
    ReadResult r = read(curly(R"(<scene>
      <group>
            <translate X=5 Y=0 Z=2 />
            <rotate angle=45 axisX=0 axisY=1 axisZ=0 />
            <models>
                  <model file=@sphere.3d@ />
            </models>
      </group>
</scene>)"));
    EXPECT_FALSE(r.diagnostics.has_errors()) << r.diagnostics.to_string();
    const std::vector<Diagnostic> warnings = of_severity(r.diagnostics, Severity::Warning);
    ASSERT_EQ(warnings.size(), 1u) << r.diagnostics.to_string();
    EXPECT_EQ(warnings[0].line, 3);
    EXPECT_NE(warnings[0].message.find("quotes"), std::string::npos) << warnings[0].message;
    ASSERT_EQ(r.scene.groups.size(), 1u);
    const std::vector<TransformOp>& t = r.scene.groups[0].transforms;
    ASSERT_EQ(t.size(), 2u);
    EXPECT_EQ(t[0].vector, glm::vec3(5, 0, 2));
    EXPECT_EQ(t[0].line, 3) << "mending the quotes keeps the lines";
    EXPECT_EQ(t[1].angle_degrees, 45.0f);
    EXPECT_EQ(t[1].vector, glm::vec3(0, 1, 0));
    ASSERT_EQ(r.scene.models.size(), 1u);
    EXPECT_EQ(r.scene.models[0].file, "sphere.3d");
    EXPECT_EQ(r.scene.models[0].line, 6);

    // Phase 4's light and model lines.
    ReadResult lights = read(curly(R"(<scene>
      <lights>
            <light type=@POINT@ posX=0 posY=10 posZ=0 />
      </lights>
      <group>
            <models>
                  <model file=@bla.3d@ diffR=0.8 diffG=0.8 diffB=0.15 />
                  <model file=@sphere.3d@ texture=@earth.jpg@/>
            </models>
      </group>
</scene>)"));
    EXPECT_FALSE(lights.diagnostics.has_errors()) << lights.diagnostics.to_string();
    EXPECT_EQ(count_on_line(lights.diagnostics, Severity::Warning, 3, "quotes"), 1)
        << lights.diagnostics.to_string();
    ASSERT_EQ(lights.scene.lights.size(), 1u);
    EXPECT_EQ(lights.scene.lights[0].position, glm::vec3(0, 10, 0));
    ASSERT_EQ(lights.scene.models.size(), 2u);
    EXPECT_TRUE(near(lights.scene.models[0].material.diffuse, {0.8f, 0.8f, 0.15f}));
    EXPECT_EQ(lights.scene.models[1].texture, "earth.jpg");
}

TEST(Dialect2017, StatementInvalidExampleSecondTranslate) {
    // "A group may not have multiple translations": the statement's text as printed. An error
    // under --strict; by default a warning, read in document order.
    ReadResult r = read_strict(curly(R"(<scene>
     <group>
          <translate X=5 Y=0 Z=2 />
          <group>
               <translate Y=1 />
               <models>
                    <model file=@cone.3d@ />
               </models>
          </group>
          <translate X=5 Y=0 Z=2 />
          <group>
               <translate X=1 />
               <models>
                    <model file=@cone.3d@ />
               </models>
          </group>
     </group>
</scene>)"));
    const std::vector<Diagnostic> errors = of_severity(r.diagnostics, Severity::Error);
    // It breaks two rules: a second <translate>, and one after a child group.
    ASSERT_EQ(errors.size(), 2u) << r.diagnostics.to_string();
    EXPECT_EQ(errors[0].line, 10);
    EXPECT_NE(errors[0].message.find("only one <translate>"), std::string::npos)
        << errors[0].message;
    EXPECT_NE(errors[0].message.find("line 3"), std::string::npos) << errors[0].message;
    EXPECT_EQ(format_diagnostic(errors[0]).rfind(std::string(kPath) + ":10: error: ", 0), 0u);
}

TEST(Dialect2017, StatementInvalidExampleSecondTranslateIsReadLeniently) {
    ReadResult r = read(R"(<scene>
     <group>
          <translate X="5" Y="0" Z="2" />
          <group>
               <translate Y="1" />
               <models><model file="cone.3d" /></models>
          </group>
          <translate X="5" Y="0" Z="2" />
          <group>
               <translate X="1" />
               <models><model file="cone.3d" /></models>
          </group>
     </group>
</scene>)");
    EXPECT_FALSE(r.diagnostics.has_errors()) << r.diagnostics.to_string();
    EXPECT_EQ(count_on_line(r.diagnostics, Severity::Warning, 8, "only one <translate>"), 1)
        << r.diagnostics.to_string();
    // The first cone at (5, 1, 2), the second moved by both translates: (11, 0, 4).
    const FlatScene flat = flatten_groups(r.scene.groups);
    std::vector<glm::mat4> worlds;
    for (const FlatNode& n : flat.nodes)
        worlds.push_back(evaluate_node(n, worlds, 0.0));
    ASSERT_EQ(r.scene.models.size(), 2u);
    auto origin = [&](size_t m) {
        return glm::vec3(worlds[flat.group_node[r.scene.models[m].group]] * glm::vec4(0, 0, 0, 1));
    };
    EXPECT_TRUE(near(origin(0), {5, 1, 2}));
    EXPECT_TRUE(near(origin(1), {11, 0, 4}));
}

TEST(Dialect2017, TransformAfterAChildGroupIsAnErrorUnderStrict) {
    ReadResult r = read_strict(R"(<scene>
    <group>
        <group>
            <models><model file="cone.3d" /></models>
        </group>
        <rotate angle="45" axisY="1" />
        <models><model file="sphere.3d" /></models>
    </group>
</scene>)");
    const std::vector<Diagnostic> errors = of_severity(r.diagnostics, Severity::Error);
    ASSERT_EQ(errors.size(), 1u) << r.diagnostics.to_string();
    EXPECT_EQ(errors[0].line, 6);
    EXPECT_NE(errors[0].message.find("before"), std::string::npos) << errors[0].message;
    EXPECT_NE(errors[0].message.find("line 3"), std::string::npos) << errors[0].message;
}

TEST(Dialect2017, StatementInvalidExampleSecondModels) {
    // "Each group can have only a single models tag": the statement's text as printed (its
    // <rotate X=5 Y=0 Z=2 /> has no angle and no axis, an error of its own under --strict).
    ReadResult r = read_strict(curly(R"(<scene>
     <group>
          <translate X=5 Y=0 Z=2 />
          <models>
               <model file=@cone.3d@ />
               <model file=@sphere.3d@ />
          </models>
          <rotate X=5 Y=0 Z=2 />
          <models>
               <model file=@cone.3d@ />
          </models>
     </group>
</scene>)"));
    EXPECT_EQ(count_on_line(r.diagnostics, Severity::Error, 9, "only one <models>"), 1)
        << r.diagnostics.to_string();
    EXPECT_NE(r.diagnostics.to_string().find("line 4"), std::string::npos);
    EXPECT_GE(count_on_line(r.diagnostics, Severity::Error, 8, "<rotate>"), 1)
        << r.diagnostics.to_string();
}

TEST(Dialect2017, StatementValidExamplesHaveNoErrors) {
    // "Hierarchy example with transformations", as printed.
    ReadResult r = read(curly(R"(<scene>
     <group>
          <translate X=5 Y=0 Z=2 />
          <rotate angle=45 axisX=0 axisY=1 axisZ=0 />
          <models>
               <model file=@sphere.3d@ />
          </models>
          <group>
               <translate Y=1 />
               <models>
                    <model file=@cone.3d@ />
               </models>
               <group>
                    <translate X=1 />
                    <models>
                          <model file=@cone.3d@ />
                    </models>
               </group>
          </group>
          <group>
               <translate X=1 />
               <models>
                    <model file=@cone.3d@ />
               </models>
          </group>
     </group>
</scene>)"));
    EXPECT_FALSE(r.diagnostics.has_errors()) << r.diagnostics.to_string();
    ASSERT_EQ(r.scene.groups.size(), 4u);
    EXPECT_EQ(r.scene.groups[1].parent, 0);
    EXPECT_EQ(r.scene.groups[2].parent, 1);
    EXPECT_EQ(r.scene.groups[3].parent, 0);
    EXPECT_EQ(r.scene.models.size(), 4u);
}

// ---- both dialects, one IR ------------------------------------------------------------------

const char* const kScene2017 = R"(<scene>
    <lights>
        <light type="POINT" posX="0" posY="10" posZ="0" />
        <light type="DIRECTIONAL" dirX="1" dirY="1" dirZ="0" />
        <light type="SPOT" posX="1" posY="2" posZ="3" dirX="0" dirY="-1" dirZ="0" angle="30" />
    </lights>
    <group>
        <translate X="5" Z="2" />
        <rotate angle="45" axisY="1" />
        <scale X="1" Y="2" Z="3" />
        <models>
            <model file="sphere.3d" diffR="1" diffG="0.5" diffB="0" specR="0.2" specG="0.2"
                   specB="0.2" emisR="0.4" ambR="0.1" ambG="0.1" ambB="0.1" shininess="32"
                   texture="earth.jpg" />
            <model file="cone.3d" />
        </models>
        <group>
            <rotate time="10" axisY="1" />
            <translate time="5">
                <point X="1" /> <point Z="1" /> <point X="-1" /> <point Z="-1" />
            </translate>
            <lights><light type="POINT" posY="1" /></lights>
            <models><model file="box.3d" /></models>
        </group>
    </group>
    <group>
        <scale Y="0.5" />
    </group>
</scene>)";

const char* const kSceneWorld = R"(<world>
    <lights>
        <light type="point" posx="0" posy="10" posz="0" />
        <light type="directional" dirx="1" diry="1" dirz="0" />
        <light type="spot" posx="1" posy="2" posz="3" dirx="0" diry="-1" dirz="0" cutoff="30" />
    </lights>
    <group>
        <transform>
            <translate x="5" y="0" z="2" />
            <rotate angle="45" x="0" y="1" z="0" />
            <scale x="1" y="2" z="3" />
        </transform>
        <models>
            <model file="sphere.3d">
                <texture file="earth.jpg" />
                <color>
                    <diffuse R="255" G="127.5" B="0" />
                    <specular R="51" G="51" B="51" />
                    <emissive R="102" G="0" B="0" />
                    <ambient R="25.5" G="25.5" B="25.5" />
                    <shininess value="32" />
                </color>
            </model>
            <model file="cone.3d" />
        </models>
        <group>
            <transform>
                <rotate time="10" x="0" y="1" z="0" />
                <translate time="5" align="false">
                    <point x="1" y="0" z="0" />
                    <point x="0" y="0" z="1" />
                    <point x="-1" y="0" z="0" />
                    <point x="0" y="0" z="-1" />
                </translate>
            </transform>
            <lights><light type="point" posy="1" /></lights>
            <models><model file="box.3d" /></models>
        </group>
    </group>
    <group>
        <transform><scale x="1" y="0.5" z="1" /></transform>
    </group>
</world>)";

void expect_same_material(const MaterialDesc& a, const MaterialDesc& b, const std::string& what) {
    EXPECT_TRUE(near(a.diffuse, b.diffuse)) << what << " diffuse";
    EXPECT_TRUE(near(a.ambient, b.ambient)) << what << " ambient";
    EXPECT_TRUE(near(a.specular, b.specular)) << what << " specular";
    EXPECT_TRUE(near(a.emissive, b.emissive)) << what << " emissive";
    EXPECT_EQ(a.shininess, b.shininess) << what;
}

TEST(DialectBoth, EquivalentScenesGiveTheSameIr) {
    const Scene old_scene = read_clean(kScene2017);
    const Scene new_scene = read_clean(kSceneWorld);
    ASSERT_EQ(old_scene.groups.size(), 3u);
    ASSERT_EQ(old_scene.groups.size(), new_scene.groups.size());
    for (size_t g = 0; g < old_scene.groups.size(); ++g) {
        const Group& a = old_scene.groups[g];
        const Group& b = new_scene.groups[g];
        EXPECT_EQ(a.parent, b.parent) << "group " << g;
        ASSERT_EQ(a.transforms.size(), b.transforms.size()) << "group " << g;
        for (size_t k = 0; k < a.transforms.size(); ++k) {
            const TransformOp& x = a.transforms[k];
            const TransformOp& y = b.transforms[k];
            const std::string what = "group " + std::to_string(g) + " op " + std::to_string(k);
            EXPECT_EQ(x.kind, y.kind) << what;
            EXPECT_EQ(x.vector, y.vector) << what;
            EXPECT_EQ(x.angle_degrees, y.angle_degrees) << what;
            EXPECT_EQ(x.period, y.period) << what;
            EXPECT_EQ(x.align, y.align) << what;
            EXPECT_EQ(x.points, y.points) << what;
        }
    }
    ASSERT_EQ(old_scene.models.size(), 3u);
    ASSERT_EQ(old_scene.models.size(), new_scene.models.size());
    for (size_t m = 0; m < old_scene.models.size(); ++m) {
        const Model& a = old_scene.models[m];
        const Model& b = new_scene.models[m];
        const std::string what = "model " + std::to_string(m);
        EXPECT_EQ(a.group, b.group) << what;
        EXPECT_EQ(a.file, b.file) << what;
        EXPECT_EQ(a.texture, b.texture) << what;
        expect_same_material(a.material, b.material, what);
    }
    EXPECT_TRUE(near(old_scene.models[0].material.diffuse, {1.0f, 0.5f, 0.0f}));
    EXPECT_TRUE(near(old_scene.models[0].material.emissive, {0.4f, 0.0f, 0.0f}));
    ASSERT_EQ(old_scene.lights.size(), 4u);
    ASSERT_EQ(old_scene.lights.size(), new_scene.lights.size());
    for (size_t l = 0; l < old_scene.lights.size(); ++l) {
        const Light& a = old_scene.lights[l];
        const Light& b = new_scene.lights[l];
        EXPECT_EQ(a.type, b.type) << "light " << l;
        EXPECT_EQ(a.position, b.position) << "light " << l;
        EXPECT_EQ(a.direction, b.direction) << "light " << l;
        EXPECT_EQ(a.cutoff_degrees, b.cutoff_degrees) << "light " << l;
        EXPECT_EQ(a.group, b.group) << "light " << l;
    }
    EXPECT_EQ(old_scene.lights[3].group, 1) << "a light in the inner group";
    EXPECT_EQ(old_scene.window.width, new_scene.window.width);
    EXPECT_EQ(old_scene.camera.has_position, new_scene.camera.has_position);
}

// ---- the world dialect's extras -------------------------------------------------------------

std::string world_model(const std::string& inside) {
    return "<world>\n<group>\n<models>\n<model file=\"a.3d\">\n" + inside +
           "</model>\n</models>\n</group>\n</world>";
}

TEST(DialectWorld, ColourDefaultsWhenAbsent) {
    for (const std::string& inside : {std::string(""), std::string("<color></color>\n")}) {
        const Scene s = read_clean(world_model(inside));
        ASSERT_EQ(s.models.size(), 1u);
        const MaterialDesc& m = s.models[0].material;
        EXPECT_TRUE(near(m.diffuse, glm::vec3(200 / 255.0f)));
        EXPECT_TRUE(near(m.ambient, glm::vec3(50 / 255.0f)));
        EXPECT_TRUE(near(m.specular, glm::vec3(0.0f)));
        EXPECT_TRUE(near(m.emissive, glm::vec3(0.0f)));
        EXPECT_EQ(m.shininess, 0.0f);
        EXPECT_TRUE(s.models[0].texture.empty());
    }
    // One component given: the others keep their defaults.
    const Scene s = read_clean(world_model("<color><specular R=\"10\" G=\"20\" B=\"30\"/>"
                                           "<shininess value=\"12\"/></color>\n"));
    const MaterialDesc& m = s.models[0].material;
    EXPECT_TRUE(near(m.specular, glm::vec3(10, 20, 30) / 255.0f));
    EXPECT_EQ(m.shininess, 12.0f);
    EXPECT_TRUE(near(m.diffuse, glm::vec3(200 / 255.0f)));
    EXPECT_TRUE(near(m.ambient, glm::vec3(50 / 255.0f)));
}

TEST(DialectWorld, ZeroPaddedColourValues) {
    // As the course's test files write them.
    const Scene s = read_clean(world_model(R"(<color>
<diffuse R="000" G="050" B="255" />
<ambient R="007" G="000" B="000" />
<specular R="0" G="0" B="0" />
<emissive R="255" G="255" B="000" />
<shininess value="000" />
</color>
)"));
    const MaterialDesc& m = s.models.at(0).material;
    EXPECT_TRUE(near(m.diffuse, {0.0f, 50 / 255.0f, 1.0f}));
    EXPECT_TRUE(near(m.ambient, {7 / 255.0f, 0.0f, 0.0f}));
    EXPECT_TRUE(near(m.emissive, {1.0f, 1.0f, 0.0f}));
    EXPECT_EQ(m.shininess, 0.0f);
}

TEST(DialectWorld, ColourOutOfRangeIsAnError) {
    // Negative components are always an error; above 255 only under --strict (by default GL's
    // unclamped material colour, with a warning).
    for (const char* bad :
         {"R=\"256\" G=\"0\" B=\"0\"", "R=\"0\" G=\"-1\" B=\"0\"", "R=\"0\" G=\"0\" B=\"1000\""}) {
        ReadResult r =
            read_strict(world_model(std::string("<color>\n<diffuse ") + bad + " />\n</color>\n"));
        EXPECT_EQ(count_on_line(r.diagnostics, Severity::Error, 6, "between 0 and 255"), 1)
            << bad << "\n"
            << r.diagnostics.to_string();
    }
    ReadResult shiny = read(world_model("<color>\n<shininess value=\"129\" />\n</color>\n"));
    EXPECT_EQ(count_on_line(shiny.diagnostics, Severity::Error, 6, "shininess"), 1)
        << shiny.diagnostics.to_string();
}

TEST(DialectWorld, TextureElement) {
    const Scene s = read_clean(world_model("<texture file=\"earth.jpg\" />\n"));
    ASSERT_EQ(s.models.size(), 1u);
    EXPECT_EQ(s.models[0].texture, "earth.jpg");
    EXPECT_EQ(s.models[0].texture_line, 5);
    ReadResult r = read(world_model("<texture />\n"));
    EXPECT_EQ(count_on_line(r.diagnostics, Severity::Error, 5, "file"), 1)
        << r.diagnostics.to_string();
}

TEST(DialectWorld, LightTypesAndAttributesInAnyCase) {
    const Scene s = read_clean(R"(<world>
    <lights>
        <light type="point" posX="1" posY="2" posZ="3" />
        <light type="POINT" posx="4" POSY="5" PosZ="6" />
        <light type="Directional" dirx="0" diry="1" dirz="0" />
        <light type="spotlight" posX="0" posY="10" posZ="0" dirX="1" dirY="1" dirZ="1" cutoff="45" />
        <light type="SPOT" posx="0" posy="3" posz="0" dirx="0" diry="-1" dirz="0" CUTOFF="12.5" />
        <light type="Spot" posx="0" posy="3" posz="0" dirx="0" diry="-1" dirz="0" angle="33" />
    </lights>
</world>)");
    ASSERT_EQ(s.lights.size(), 6u);
    EXPECT_EQ(s.lights[0].type, LightType::Point);
    EXPECT_EQ(s.lights[0].position, glm::vec3(1, 2, 3));
    EXPECT_EQ(s.lights[1].type, LightType::Point);
    EXPECT_EQ(s.lights[1].position, glm::vec3(4, 5, 6));
    EXPECT_EQ(s.lights[2].type, LightType::Directional);
    EXPECT_EQ(s.lights[2].direction, glm::vec3(0, 1, 0));
    EXPECT_EQ(s.lights[3].type, LightType::Spot);
    EXPECT_EQ(s.lights[3].position, glm::vec3(0, 10, 0));
    EXPECT_EQ(s.lights[3].direction, glm::vec3(1, 1, 1));
    EXPECT_EQ(s.lights[3].cutoff_degrees, 45.0f);
    EXPECT_EQ(s.lights[4].cutoff_degrees, 12.5f);
    EXPECT_EQ(s.lights[5].cutoff_degrees, 33.0f);
    for (size_t i = 0; i < s.lights.size(); ++i) {
        EXPECT_EQ(s.lights[i].group, -1);
        EXPECT_EQ(s.lights[i].line, static_cast<int>(3 + i));
    }
    ReadResult bad = read("<world>\n<lights>\n<light type=\"laser\" />\n</lights>\n</world>");
    EXPECT_EQ(count_on_line(bad.diagnostics, Severity::Error, 3, "laser"), 1)
        << bad.diagnostics.to_string();
}

TEST(DialectWorld, MoreThanEightLightsIsAnError) {
    std::string xml = "<world>\n<lights>\n";
    for (int i = 0; i < 9; ++i)
        xml += "<light type=\"point\" posX=\"" + std::to_string(i) + "\" />\n";
    xml += "</lights>\n</world>";
    ReadResult r = read(xml);
    const std::vector<Diagnostic> errors = of_severity(r.diagnostics, Severity::Error);
    ASSERT_EQ(errors.size(), 1u) << r.diagnostics.to_string();
    EXPECT_EQ(errors[0].line, 11) << "the ninth light";
    EXPECT_NE(errors[0].message.find("8"), std::string::npos) << errors[0].message;
    // Eight are fine, across the world and groups together.
    std::string eight = "<world>\n<lights>\n";
    for (int i = 0; i < 4; ++i)
        eight += "<light type=\"point\" />\n";
    eight += "</lights>\n<group>\n<lights>\n";
    for (int i = 0; i < 4; ++i)
        eight += "<light type=\"point\" />\n";
    eight += "</lights>\n</group>\n</world>";
    EXPECT_EQ(read_clean(eight).lights.size(), 8u);
    const std::string nine = eight.substr(0, eight.rfind("</lights>")) +
                             "<light type=\"point\" />\n" + eight.substr(eight.rfind("</lights>"));
    EXPECT_TRUE(read(nine).diagnostics.has_errors()) << "the limit counts lights in groups";
}

TEST(DialectWorld, LightsInsideAGroupGetThatGroup) {
    const Scene s = read_clean(R"(<world>
    <lights><light type="point" posY="9" /></lights>
    <group>
        <lights><light type="point" posX="1" /></lights>
        <group>
            <transform><translate x="3" y="0" z="0" /></transform>
            <lights><light type="directional" dirX="1" dirY="0" dirZ="0" /></lights>
        </group>
    </group>
    <group>
        <lights><light type="spot" dirY="-1" cutoff="10" /></lights>
    </group>
</world>)");
    ASSERT_EQ(s.lights.size(), 4u);
    ASSERT_EQ(s.groups.size(), 3u);
    EXPECT_EQ(s.lights[0].group, -1);
    EXPECT_EQ(s.lights[1].group, 0);
    EXPECT_EQ(s.lights[2].group, 1);
    EXPECT_EQ(s.lights[3].group, 2);
    EXPECT_EQ(s.groups[2].parent, -1);
}

// Compiles `xml` written to a temporary file.
CompileResult compile_text(const std::string& name, const std::string& xml,
                           Diagnostics& diagnostics) {
    const std::string path = tmp_path("dialect_" + name + ".xml");
    write_text(path, xml);
    return compile_scene(path, diagnostics);
}

TEST(DialectWorld, PrimitiveModelResolves) {
    Diagnostics diagnostics;
    CompileResult r = compile_text("primitive", R"(<world>
    <group>
        <models>
            <model primitive="sphere" radius="1" slices="8" stacks="6" />
            <model primitive="SPHERE" stacks="6" slices="8" radius="1.0" />
            <model primitive="torus" radius="2" tube="0.5" slices="12" stacks="6" />
        </models>
    </group>
</world>)",
                                   diagnostics);
    ASSERT_FALSE(diagnostics.has_errors()) << diagnostics.to_string();
    ASSERT_FALSE(r.blob.empty());
    const PackedGeometry& g = r.scene.geometry;
    ASSERT_EQ(g.meshes.size(), 2u) << "the two spellings of one sphere are one mesh";
    EXPECT_EQ(g.meshes[0].index_count, 3u * 2 * 8 * (6 - 1));
    EXPECT_NEAR(g.meshes[0].bounds.max.y, 1.0f, 1e-5f);
    EXPECT_NEAR(g.meshes[0].bounds.min.y, -1.0f, 1e-5f);
    EXPECT_EQ(g.meshes[1].index_count, 3u * 2 * 12 * 6);
    EXPECT_NEAR(g.meshes[1].bounds.max.x, 2.5f, 1e-5f);
    EXPECT_EQ(r.scene.commands.draws.size(), 3u);
}

TEST(DialectWorld, PrimitiveMissingParameterIsAnErrorNamingIt) {
    Diagnostics diagnostics;
    CompileResult r = compile_text("primitive_missing", R"(<world>
    <group>
        <models>
            <model primitive="sphere" radius="1" slices="8" />
            <model primitive="cone" radius="1" height="2" slices="0" stacks="2" />
            <model primitive="teacup" />
        </models>
    </group>
</world>)",
                                   diagnostics);
    EXPECT_TRUE(r.blob.empty());
    EXPECT_EQ(count_on_line(diagnostics, Severity::Error, 6, "'teacup'"), 1)
        << diagnostics.to_string();
    // The reader stops the compile before models are resolved; resolve the rest alone.
    Diagnostics second;
    compile_text("primitive_missing2", R"(<world>
    <group>
        <models>
            <model primitive="sphere" radius="1" slices="8" />
            <model primitive="cone" radius="1" height="2" slices="0" stacks="2" />
        </models>
    </group>
</world>)",
                 second);
    EXPECT_EQ(count_on_line(second, Severity::Error, 4, "'stacks'"), 1) << second.to_string();
    EXPECT_EQ(count_on_line(second, Severity::Error, 5, "slices"), 1) << second.to_string();
}

TEST(DialectWorld, DidYouMeanSuggestions) {
    ReadResult r = read(R"(<world>
    <group>
        <transform>
            <trnaslate x="1" y="0" z="0" />
            <rotate angle="30" x="0" y="1" z="0" />
        </transform>
        <models>
            <model file="a.3d">
                <colour><diffuse R="1" G="2" B="3" /></colour>
            </model>
            <model primitive="sphere" radus="1" slices="8" stacks="6" />
        </models>
    </group>
    <lights><light type="point" posX="1" posY="2" pozZ="3" /></lights>
</world>)");
    EXPECT_EQ(count_on_line(r.diagnostics, Severity::Warning, 4, "did you mean 'translate'"), 1)
        << r.diagnostics.to_string();
    EXPECT_EQ(count_on_line(r.diagnostics, Severity::Warning, 9, "did you mean 'color'"), 1)
        << r.diagnostics.to_string();
    EXPECT_EQ(count_on_line(r.diagnostics, Severity::Warning, 14, "did you mean 'posZ'"), 1)
        << r.diagnostics.to_string();
    EXPECT_EQ(count_on_line(r.diagnostics, Severity::Warning, 11, "'radus'"), 1)
        << r.diagnostics.to_string();
    // Nothing far from every known name is suggested.
    ReadResult far = read("<world>\n<group>\n<transform>\n<wobble />\n</transform>\n</group>\n"
                          "</world>");
    ASSERT_EQ(far.diagnostics.items.size(), 1u) << far.diagnostics.to_string();
    EXPECT_EQ(far.diagnostics.items[0].message.find("did you mean"), std::string::npos)
        << far.diagnostics.items[0].message;
}

TEST(DialectWorld, DidYouMeanForPrimitiveParameters) {
    // reader_context.h: "unknown names get a warning with the nearest known one". A misspelt
    // primitive parameter is an unknown attribute like any other.
    ReadResult r = read(R"(<world>
    <group>
        <models>
            <model primitive="sphere" radus="1" slices="8" stacks="6" />
            <model primitive="torus" radius="1" tub="0.2" slices="8" stacks="6" />
        </models>
    </group>
</world>)");
    EXPECT_EQ(count_on_line(r.diagnostics, Severity::Warning, 4, "did you mean 'radius'"), 1)
        << r.diagnostics.to_string();
    EXPECT_EQ(count_on_line(r.diagnostics, Severity::Warning, 5, "did you mean 'tube'"), 1)
        << r.diagnostics.to_string();
}

TEST(DialectWorld, SeveralErrorsInOneRun) {
    ReadResult r = read_strict(R"(<world>
    <window width="-5" height="600" />
    <lights><light type="laser" /></lights>
    <group>
        <transform><rotate angle="abc" x="0" y="1" z="0" /></transform>
        <models>
            <model file="a.3d"><color><ambient R="300" G="0" B="0" /></color></model>
        </models>
    </group>
</world>)");
    const std::vector<Diagnostic> errors = of_severity(r.diagnostics, Severity::Error);
    ASSERT_EQ(errors.size(), 4u) << r.diagnostics.to_string();
    EXPECT_EQ(errors[0].line, 2);
    EXPECT_EQ(errors[1].line, 3);
    EXPECT_EQ(errors[2].line, 5);
    EXPECT_EQ(errors[3].line, 7);
}

TEST(DialectWorld, WerrorTurnsAWarningIntoExitOne) {
    const std::string scene = tmp_path("dialect_werror.xml");
    const std::string blob = tmp_path("dialect_werror.orb");
    write_text(scene, R"(<world>
    <fgo />
    <group><models><model file="sphere_1_8_8.3d" /></models></group>
</world>)");
    std::remove(blob.c_str());
    const test::CommandResult plain = test::run(bin_path("orreryc") + " " + scene + " -o " + blob);
    EXPECT_EQ(plain.status, 0) << plain.output;
    EXPECT_NE(plain.output.find(":2: warning:"), std::string::npos) << plain.output;
    EXPECT_TRUE(file_exists(blob));

    const test::CommandResult strict =
        test::run(bin_path("orreryc") + " --werror " + scene + " -o " + blob);
    EXPECT_EQ(strict.status, 1) << strict.output;
    EXPECT_NE(strict.output.find(":2: error:"), std::string::npos) << strict.output;
    EXPECT_FALSE(file_exists(blob)) << "a failed compile leaves no blob";

    // A clean scene is unaffected by --werror.
    write_text(scene, "<world>\n<group><models><model file=\"sphere_1_8_8.3d\" /></models>"
                      "</group>\n</world>");
    const std::string clean_blob = tmp_path("dialect_werror_clean.orb");
    const test::CommandResult clean =
        test::run(bin_path("orreryc") + " --werror " + scene + " -o " + clean_blob);
    EXPECT_EQ(clean.status, 0) << clean.output;
    EXPECT_TRUE(file_exists(clean_blob));
}

TEST(DialectWorld, MissingWindowIs800By800) {
    for (const char* text :
         {"<world>\n<camera><position x=\"1\" y=\"2\" z=\"3\"/></camera>\n</world>",
          "<scene>\n<model file=\"a.3d\"/>\n</scene>"}) {
        const Scene s = read_clean(text);
        EXPECT_EQ(s.window.width, 800);
        EXPECT_EQ(s.window.height, 800);
    }
    const Scene partial = read_clean("<world>\n<window width=\"640\" />\n</world>");
    EXPECT_EQ(partial.window.width, 640);
    EXPECT_EQ(partial.window.height, 800);
}

struct FramingCase {
    const char* camera;
    bool position_given, look_at_given;
};

void expect_framed(const FramingCase& c) {
    const std::string groups = R"(
    <group>
        <transform><translate x="10" y="0" z="0" /></transform>
        <models><model primitive="sphere" radius="1" slices="8" stacks="6" /></models>
    </group>
</world>)";
    {
        SCOPED_TRACE(c.camera);
        const std::string xml = std::string("<world>\n") + c.camera + groups;
        const Scene ir = read_clean(xml);
        EXPECT_EQ(ir.camera.has_position, c.position_given);
        EXPECT_EQ(ir.camera.has_look_at, c.look_at_given);
        Diagnostics diagnostics;
        CompileResult r = compile_text("framed", xml, diagnostics);
        ASSERT_FALSE(diagnostics.has_errors()) << diagnostics.to_string();
        const Camera& cam = r.scene.camera;
        const glm::vec3 centre(10, 0, 0);
        if (c.look_at_given) {
            EXPECT_TRUE(near(cam.look_at, {0, 0, 0}));
        } else {
            EXPECT_TRUE(near(cam.look_at, centre, 1e-4f)) << "the centre of what is drawn";
        }
        if (c.position_given) {
            EXPECT_TRUE(near(cam.position, {0, 30, 0}));
        } else {
            // On the (1, 1, 1) diagonal from the lookAt, outside the sphere.
            const glm::vec3 d = cam.position - cam.look_at;
            EXPECT_NEAR(d.x, d.y, 1e-4f);
            EXPECT_NEAR(d.y, d.z, 1e-4f);
            EXPECT_GT(d.x, 0.0f);
            EXPECT_GT(glm::length(cam.position - centre), 1.5f);
        }
        // The whole sphere (radius 1) is in view: the angle to its centre plus its angular
        // radius is within half the field of view (the window is square).
        const glm::vec3 to_centre = centre - cam.position;
        const glm::vec3 forward = glm::normalize(cam.look_at - cam.position);
        const float cosine = glm::dot(glm::normalize(to_centre), forward);
        const float angle = std::acos(std::min(1.0f, std::max(-1.0f, cosine)));
        EXPECT_LT(angle + std::asin(1.0f / glm::length(to_centre)),
                  glm::radians(0.5f * cam.fov_degrees))
            << "the model at (10, 0, 0) is off screen: the camera at (" << cam.position.x << ", "
            << cam.position.y << ", " << cam.position.z << ") looks at (" << cam.look_at.x << ", "
            << cam.look_at.y << ", " << cam.look_at.z << ")";
        EXPECT_GT(cam.far, glm::length(to_centre) + 1.0f);
    }
}

TEST(DialectWorld, MissingCameraIsFramed) {
    expect_framed({"", false, false});
    expect_framed(
        {"<camera><projection fov=\"30\" near=\"1\" far=\"1000\" /></camera>", false, false});
}

TEST(DialectWorld, MissingLookAtIsTheCentreOfTheScene) {
    expect_framed({"<camera><position x=\"0\" y=\"30\" z=\"0\" />"
                   "<up x=\"1\" y=\"0\" z=\"0\" /></camera>",
                   true, false});
}

TEST(DialectWorld, MissingPositionIsFramedAroundAGivenLookAt) {
    // camera_framing.h: the position goes "on the (1, 1, 1) diagonal from the lookAt, far enough
    // that the bounding sphere fits the vertical field of view", also when the lookAt is not
    // the centre of what is drawn.
    expect_framed({"<camera><lookAt x=\"0\" y=\"0\" z=\"0\" /></camera>", false, true});
}

} // namespace
} // namespace orrery
