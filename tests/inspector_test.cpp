// The inspector's data model (view/inspector_model.h): the node tree, each model's mesh,
// material, texture and source place, the lights and camera, all read from a compiled blob,
// and the frame-time history. Plain data: no GL, no window.
#include "info/blob_info.h"
#include "render_helpers.h"
#include "view/inspector_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

namespace orrery {
namespace {

using test::tmp_path;
using test::write_text;

// Lines matter: the tests name them.
const char* const kScene = R"(<world>
<window width="320" height="240" />
<camera><position x="4" y="3" z="5" /><lookAt x="0" y="0" z="0" /></camera>
<lights>
<light type="point" posX="5" posY="8" posZ="4" />
<light type="directional" dirX="0" dirY="1" dirZ="0" />
</lights>
<group>
<models>
<model file="sphere_1_16_12.3d"><color><diffuse R="255" G="0" B="0" /></color></model>
</models>
<group>
<transform><translate x="2" y="0" z="0" /><rotate time="4" x="0" y="1" z="0" /></transform>
<models><model file="box_1_1.3d" /></models>
</group>
<group file="inspector_part.xml" />
</group>
</world>
)";

const char* const kPart = R"(<group>
<transform><scale x="2" y="2" z="2" /></transform>
<models>
<model file="cone_1_2_8_2.3d" />
</models>
</group>
)";

class InspectorModelTest : public ::testing::Test {
  protected:
    void SetUp() override {
        write_text(tmp_path("inspector_part.xml"), kPart);
        blob_ = test::compile_to_blob("inspector_scene", "inspector scene", kScene);
        ASSERT_TRUE(blob_);
        scene_ = build_inspector_scene(blob_->view);
    }
    const InspectorModel* model_at_line(uint32_t line) const {
        for (const InspectorModel& m : scene_.models)
            if (m.line == line) return &m;
        return nullptr;
    }
    std::optional<Blob> blob_;
    InspectorScene scene_;
};

TEST_F(InspectorModelTest, TreeHasTheGroupsWithTheirLinesAndParents) {
    // The root group (line 8), its child groups (the animated one at line 12 and the one that
    // includes the part at line 16), and the part's group inside the latter.
    ASSERT_EQ(scene_.nodes.size(), 4u);
    ASSERT_EQ(scene_.roots.size(), 1u);
    const InspectorNode& root = scene_.nodes[scene_.roots[0]];
    EXPECT_EQ(root.line, 8u);
    EXPECT_EQ(root.children.size(), 2u);
    EXPECT_FALSE(root.animated);
    for (uint32_t child : root.children)
        EXPECT_EQ(scene_.nodes[child].parent, static_cast<int>(scene_.roots[0]));
}

TEST_F(InspectorModelTest, AnimatedGroupHasItsTransformsAsWrittenAndItsOps) {
    const auto it = std::find_if(scene_.nodes.begin(), scene_.nodes.end(),
                                 [](const InspectorNode& n) { return n.line == 12; });
    ASSERT_NE(it, scene_.nodes.end());
    EXPECT_TRUE(it->animated);
    ASSERT_EQ(it->transforms.size(), 2u);
    EXPECT_EQ(it->transforms[0], "translate 2 0 0");
    EXPECT_EQ(it->transforms[1], "rotate time=4 about 0 1 0");
    ASSERT_FALSE(it->ops.empty());
    EXPECT_NE(std::find_if(it->ops.begin(), it->ops.end(),
                           [](const std::string& op) { return op.find("spin") == 0; }),
              it->ops.end());
}

// Three loops, one for each align; the op text of the inspector and of `orrery info` of each.
TEST(InspectorCurveOps, SayHowEachCurveIsAligned) {
    std::string xml = "<world>";
    for (const char* align : {"false", "true", "course"})
        xml += std::string("<group><transform><translate time=\"4\" align=\"") + align +
               "\"><point x=\"0\" y=\"0\" z=\"3\"/><point x=\"3\" y=\"0\" z=\"0\"/><point "
               "x=\"0\" y=\"0\" z=\"-3\"/><point x=\"-3\" y=\"1\" z=\"0\"/></translate>"
               "</transform><models><model file=\"box_1_1.3d\"/></models></group>";
    std::optional<Blob> blob =
        test::compile_to_blob("inspector_aligns", "aligns", xml + "</world>");
    ASSERT_TRUE(blob);
    std::vector<std::string> ops;
    for (const InspectorNode& node : build_inspector_scene(blob->view).nodes)
        ops.insert(ops.end(), node.ops.begin(), node.ops.end());
    const std::string loop = "Catmull-Rom loop, 4 points, 4 s";
    EXPECT_EQ(ops, (std::vector<std::string>{loop, loop + ", aligned",
                                             loop + ", aligned as the course"}));
    const std::string info = describe_blob_text(*blob->scene, 0);
    EXPECT_NE(info.find(": curve 4 s\n"), std::string::npos) << info;
    EXPECT_NE(info.find(": curve 4 s aligned\n"), std::string::npos) << info;
    EXPECT_NE(info.find(": curve 4 s aligned as the course\n"), std::string::npos) << info;
}

TEST_F(InspectorModelTest, ModelsKnowTheirMeshFileLineAndMaterial) {
    ASSERT_EQ(scene_.models.size(), 3u);
    const InspectorModel* sphere = model_at_line(10);
    ASSERT_NE(sphere, nullptr);
    EXPECT_EQ(sphere->file, tmp_path("inspector_scene.xml"));
    EXPECT_EQ(sphere->location(), tmp_path("inspector_scene.xml") + ":10");
    EXPECT_NE(sphere->mesh_source.find("sphere"), std::string::npos) << sphere->mesh_source;
    // 16 slices x 12 stacks: (16 + 1) x (12 + 1) vertices at most, 2 x 16 x (12 - 1) triangles.
    EXPECT_GT(sphere->vertices, 0u);
    EXPECT_EQ(sphere->triangles, 2u * 16u * 11u);
    EXPECT_FLOAT_EQ(sphere->diffuse.x, 1.0f);
    EXPECT_FLOAT_EQ(sphere->diffuse.y, 0.0f);
    EXPECT_EQ(sphere->texture, -1);
    EXPECT_EQ(sphere->draws.size(), 1u);
    // Every draw maps back to its model.
    for (uint32_t m = 0; m < scene_.models.size(); ++m)
        for (uint32_t d : scene_.models[m].draws)
            EXPECT_EQ(scene_.model_of_draw(d), m);
    EXPECT_FALSE(scene_.model_of_draw(1000));
}

TEST_F(InspectorModelTest, ModelInAnIncludedFileNamesThatFile) {
    const InspectorModel* cone = model_at_line(4);
    ASSERT_NE(cone, nullptr);
    EXPECT_NE(cone->file.find("inspector_part.xml"), std::string::npos) << cone->file;
    EXPECT_NE(cone->mesh_source.find("cone"), std::string::npos) << cone->mesh_source;
    const InspectorNode& group = scene_.nodes[cone->node];
    EXPECT_NE(group.file.find("inspector_part.xml"), std::string::npos) << group.file;
    ASSERT_EQ(group.transforms.size(), 1u);
    EXPECT_EQ(group.transforms[0], "scale 2 2 2");
    // The tree opens from the root down to it.
    const std::vector<uint32_t> path = scene_.path_to(cone->node);
    ASSERT_EQ(path.size(), 3u);
    EXPECT_EQ(path[0], scene_.roots[0]);
    EXPECT_EQ(scene_.nodes[path[1]].line, 16u);
    EXPECT_EQ(path[2], cone->node);
}

// `orrery info` names the included file too, and only for what came from one.
TEST_F(InspectorModelTest, InfoNamesTheIncludedFile) {
    const std::string text = describe_blob_text(*blob_->scene, 0);
    const std::string part = tmp_path("inspector_part.xml");
    EXPECT_NE(text.find("model (line 4 of " + part + "): mesh"), std::string::npos) << text;
    EXPECT_NE(text.find("(line 1 of " + part + ")"), std::string::npos) << text;
    EXPECT_NE(text.find("model (line 10): mesh"), std::string::npos) << text;
}

TEST_F(InspectorModelTest, LightsAndCameraComeFromTheBlob) {
    ASSERT_EQ(scene_.lights.size(), 2u);
    EXPECT_EQ(scene_.lights[0].type, "point");
    EXPECT_EQ(scene_.lights[0].line, 5u);
    EXPECT_EQ(scene_.lights[1].line, 6u);
    EXPECT_FLOAT_EQ(scene_.lights[0].position.y, 8.0f);
    EXPECT_EQ(scene_.lights[1].type, "directional");
    EXPECT_FLOAT_EQ(scene_.camera.position.x, 4.0f);
    EXPECT_FLOAT_EQ(scene_.camera.position.z, 5.0f);
    EXPECT_EQ(scene_.window_width, 320u);
    EXPECT_EQ(scene_.window_height, 240u);
    uint64_t triangles = 0;
    for (const InspectorModel& m : scene_.models)
        triangles += m.triangles;
    EXPECT_EQ(scene_.triangles, triangles);
}

TEST(FrameHistory, AveragesOverItsWindowAndKeepsTheLastCounts) {
    FrameHistory history(4);
    EXPECT_EQ(history.cpu_ms(), 0.0);
    EXPECT_FALSE(history.gpu_ms());
    for (double ms : {1.0, 2.0, 3.0, 4.0})
        history.add_cpu(ms, 7, 100);
    EXPECT_DOUBLE_EQ(history.cpu_ms(), 2.5);
    history.add_cpu(10.0, 9, 200); // 1.0 leaves the window
    EXPECT_DOUBLE_EQ(history.cpu_ms(), (2.0 + 3.0 + 4.0 + 10.0) / 4);
    EXPECT_EQ(history.draw_calls(), 9u);
    EXPECT_EQ(history.triangles(), 200u);
    EXPECT_EQ(history.frames(), 5u);
    ASSERT_EQ(history.cpu_count(), 4u);
    EXPECT_DOUBLE_EQ(history.cpu_at(0), 2.0);
    EXPECT_DOUBLE_EQ(history.cpu_at(1), 3.0);
    EXPECT_DOUBLE_EQ(history.cpu_at(3), 10.0);
    EXPECT_DOUBLE_EQ(history.cpu_at(4), 0.0);
    history.add_gpu(0.5);
    history.add_gpu(1.5);
    ASSERT_TRUE(history.gpu_ms());
    EXPECT_DOUBLE_EQ(*history.gpu_ms(), 1.0);
}

} // namespace
} // namespace orrery
