// A student's project as they laid it out for their own engine, compiled and drawn as orreryc
// and `orrery render` do: a 2017 scene in scenes/ naming models in ../models with Windows
// separators and another letter case, an OBJ with quads and no normals, a part included from
// another file, group colours, transforms after child groups, a <model> without <models> and a
// camera the 2017 statement does not have. The picture must show each part where, and in the
// colour, the student's engine drew it.
#include "render_helpers.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace orrery {
namespace {

namespace fs = std::filesystem;

// An octahedron of radius 2 as a Blender-style OBJ: quads would be split, but it is all
// triangles with 1-based and negative indices, no normals, no UVs, and an mtllib that is absent.
const char* kOctahedronObj = R"(# our own octahedron
mtllib planet.mtl
o Planet
v 2 0 0
v -2 0 0
v 0 2 0
v 0 -2 0
v 0 0 2
v 0 0 -2
usemtl rock
f 1 3 5
f 3 2 5
f 2 4 5
f 4 1 5
f 3 1 6
f 2 3 6
f 4 2 6
f -6 -3 -1
)";

const char* kScene = R"(<scene>
    <window width="200" height="200" />
    <camera><position x="0" y="0" z="20" /><lookAt x="0" y="0" z="0" /></camera>
    <group>
        <color R="1" G="0.5" B="0" />
        <Models><model file="..\models\planet.obj" /></Models>
        <group>
            <rotate angle="30" axisX="0" axisY="0" axisZ="0" />
            <translate X="6" />
            <group file="parts/moon.xml" />
        </group>
        <translate X="-6" />
        <model file="..\Models\Planet.OBJ" r="0" g="0" b="255" />
    </group>
</scene>
)";

const char* kMoonPart = R"(<scene>
    <group>
        <color R="0" G="255" B="0" />
        <models><model file="../../models/planet.obj" /></models>
    </group>
</scene>
)";

class StudentProject : public test::HeadlessTest {
  protected:
    StudentProject() : HeadlessTest("student_") {}
};

// Pixels in the square of half-side `r` around (x, y) (image rows bottom-up, as read back)
// whose colour is mostly `channel` (0 red-orange, 1 green, 2 blue).
int coloured_pixels(const Image& image, int cx, int cy, int r, int channel) {
    int n = 0;
    for (int y = cy - r; y <= cy + r; ++y)
        for (int x = cx - r; x <= cx + r; ++x) {
            if (!test::inside(image, x, y)) continue;
            const uint8_t* p = image.pixel(x, y);
            const int red = p[0], green = p[1], blue = p[2];
            if (channel == 0) n += red > 150 && green > 40 && green < red && blue < 40;
            if (channel == 1) n += green > 150 && red < 40 && blue < 40;
            if (channel == 2) n += blue > 150 && red < 40 && green < 40;
        }
    return n;
}

TEST_F(StudentProject, DrawsAsTheirEngineDid) {
    const fs::path root = test::tmp_path("student_project");
    fs::remove_all(root);
    fs::create_directories(root / "models");
    fs::create_directories(root / "scenes" / "parts");
    test::write_text((root / "models" / "planet.obj").string(), kOctahedronObj);
    test::write_text((root / "scenes" / "solar.xml").string(), kScene);
    test::write_text((root / "scenes" / "parts" / "moon.xml").string(), kMoonPart);

    Diagnostics diagnostics;
    const CompileResult compiled =
        compile_scene((root / "scenes" / "solar.xml").string(), diagnostics);
    ASSERT_FALSE(diagnostics.has_errors()) << diagnostics.to_string();
    const std::string said = diagnostics.to_string();
    // Each leniency is named where it was bent.
    EXPECT_TRUE(test::contains(said, "solar.xml:3: warning: <camera> is not in the 2017")) << said;
    EXPECT_TRUE(test::contains(said, "solar.xml:6: warning: <Models> is read as <models>")) << said;
    EXPECT_TRUE(test::contains(said, "solar.xml:8: warning: <rotate> axis must not be all zero"))
        << said;
    EXPECT_TRUE(test::contains(said, "solar.xml:12: warning: <translate> must come before"))
        << said;
    EXPECT_TRUE(test::contains(said, "solar.xml:13: warning: <model> belongs inside <models>"))
        << said;
    EXPECT_TRUE(test::contains(said, "differs in letter case")) << said;
    // Three models, one mesh: the same OBJ however it was named.
    EXPECT_EQ(compiled.scene.commands.draws.size(), 3u);
    EXPECT_EQ(compiled.scene.geometry.meshes.size(), 1u);
    ASSERT_EQ(compiled.mesh_formats.size(), 1u);
    EXPECT_TRUE(test::contains(compiled.mesh_formats[0], "Wavefront OBJ"))
        << compiled.mesh_formats[0];

    const std::string blob_path = (root / "solar.orb").string();
    test::write_text(blob_path, std::string(compiled.blob.begin(), compiled.blob.end()));
    Result<Blob> blob = load_blob(blob_path);
    ASSERT_TRUE(blob) << blob.error().what;
    RenderRequest request;
    request.width = 200;
    request.height = 200;
    std::optional<RenderResult> frame = render_and_keep("solar", blob->view, request);
    ASSERT_TRUE(frame);
    // The camera is 20 away with a 60° field of view: x = ±6 lands 52 pixels from the centre.
    EXPECT_GT(coloured_pixels(frame->image, 100, 100, 12, 0), 20) << "the orange sun";
    EXPECT_GT(coloured_pixels(frame->image, 152, 100, 12, 1), 20) << "the included green moon";
    EXPECT_GT(coloured_pixels(frame->image, 48, 100, 12, 2), 20)
        << "the blue planet moved only by the translate written before it";
    // Nothing of any colour is left at the centre of where a wrong order would have put it.
    EXPECT_EQ(coloured_pixels(frame->image, 48, 100, 12, 1), 0);
    EXPECT_EQ(coloured_pixels(frame->image, 152, 100, 12, 2), 0);
}

} // namespace
} // namespace orrery
