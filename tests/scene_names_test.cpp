// name= on <group> and <model>: kept in the blob (names, node_names, draw_names; absent when
// the scene names nothing), checked by the verifier, and shown by `orrery info`, the
// inspector's model and picking's line, and the glTF export's node names.
#include "export/gltf_export.h"
#include "info/blob_info.h"
#include "render_helpers.h"
#include "view/inspector_model.h"

#include "orrery_generated.h"

#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

namespace orrery {
namespace {

using test::contains;
using test::tmp_path;
using test::write_text;

// Lines matter: the tests name them.
const char* const kNamed = R"(<world>
<window width="256" height="256" />
<camera><position x="5" y="5" z="5" /><lookAt x="0" y="0" z="0" /></camera>
<group name="Sun">
<models><model file="sphere_1_8_8.3d" name="Sun ball" /></models>
<group name="Earth">
<transform><translate x="3" y="0" z="0" /></transform>
<models><model file="sphere_1_8_8.3d" name="Earth ball" /><model file="box_1_1.3d" /></models>
<group>
<transform><rotate time="4" x="0" y="1" z="0" /></transform>
<models><model file="sphere_1_8_8.3d" name="Moon" /></models>
</group>
</group>
</group>
<group name="Sun"><models><model file="box_2_1.3d" name="Moon" /></models></group>
</world>
)";

const char* const kUnnamed = R"(<world>
<window width="256" height="256" />
<group><models><model file="sphere_1_8_8.3d" /></models>
<group><transform><translate x="3" y="0" z="0" /></transform>
<models><model file="box_1_1.3d" /></models></group></group>
</world>
)";

struct Compiled {
    std::vector<uint8_t> bytes;
    std::string diagnostics;
};

Compiled compile(const std::string& stem, const std::string& xml) {
    const std::string path = tmp_path("names_" + stem + ".xml");
    write_text(path, xml);
    Diagnostics diagnostics;
    CompileResult compiled = compile_scene(path, diagnostics, {});
    EXPECT_FALSE(diagnostics.has_errors()) << diagnostics.to_string();
    return {std::move(compiled.blob), diagnostics.to_string()};
}

const fb::Scene& scene_of(const std::vector<uint8_t>& bytes) {
    Result<BlobView> view = view_blob(bytes.data(), bytes.size());
    EXPECT_TRUE(view) << view.error().what;
    return *view->scene;
}

// The node whose <group> is on `line`.
uint32_t node_at(const fb::Scene& s, uint32_t line) {
    for (uint32_t i = 0; i < s.nodes()->size(); ++i)
        if (s.nodes()->Get(i)->source_line() == line) return i;
    ADD_FAILURE() << "no node on line " << line;
    return 0;
}

TEST(SceneNames, AreKeptWithoutAWarning) {
    const Compiled c = compile("named", kNamed);
    ASSERT_FALSE(c.bytes.empty());
    EXPECT_FALSE(contains(c.diagnostics, "name")) << c.diagnostics;
    const fb::Scene& s = scene_of(c.bytes);
    ASSERT_TRUE(s.names() && s.node_names() && s.draw_names());
    // Each distinct name once, in order of first use: nodes first, then draws.
    std::vector<std::string> names;
    for (const flatbuffers::String* n : *s.names())
        names.push_back(n->str());
    EXPECT_EQ(names, (std::vector<std::string>{"Sun", "Earth", "Sun ball", "Earth ball", "Moon"}));
    ASSERT_EQ(s.node_names()->size(), s.nodes()->size());
    ASSERT_EQ(s.draw_names()->size(), s.draws()->size());
    EXPECT_EQ(node_name(s, node_at(s, 4)), "Sun");
    EXPECT_EQ(node_name(s, node_at(s, 6)), "Earth");
    EXPECT_EQ(s.node_names()->Get(node_at(s, 9)), -1);
    EXPECT_EQ(node_name(s, node_at(s, 15)), "Sun");      // a second group of the same name
    std::vector<std::pair<uint32_t, std::string>> draws; // line, name
    for (uint32_t i = 0; i < s.draws()->size(); ++i)
        draws.emplace_back(s.draws()->Get(i)->source_line(), draw_name(s, i));
    std::sort(draws.begin(), draws.end());
    EXPECT_EQ(draws, (std::vector<std::pair<uint32_t, std::string>>{
                         {5, "Sun ball"}, {8, ""}, {8, "Earth ball"}, {11, "Moon"}, {15, "Moon"}}));
}

TEST(SceneNames, AScene2017KeepsThemToo) {
    const Compiled c = compile("named_2017", R"(<scene>
<group name="Table"><translate X="1" />
<models><model file="box_1_1.3d" name="Top" /></models></group>
</scene>
)");
    ASSERT_FALSE(c.bytes.empty());
    EXPECT_FALSE(contains(c.diagnostics, "name")) << c.diagnostics;
    const fb::Scene& s = scene_of(c.bytes);
    EXPECT_EQ(node_name(s, node_at(s, 2)), "Table");
    ASSERT_EQ(s.draws()->size(), 1u);
    EXPECT_EQ(draw_name(s, 0), "Top");
}

// A scene without names writes no name tables: its bytes are what they were before names
// were kept (the vtable ends at the last table written).
TEST(SceneNames, AbsentWhenNothingIsNamed) {
    const Compiled c = compile("unnamed", kUnnamed);
    ASSERT_FALSE(c.bytes.empty());
    const fb::Scene& s = scene_of(c.bytes);
    EXPECT_EQ(s.names(), nullptr);
    EXPECT_EQ(s.node_names(), nullptr);
    EXPECT_EQ(s.draw_names(), nullptr);
    EXPECT_EQ(node_name(s, 0), "");
    EXPECT_EQ(draw_name(s, 0), "");
    // The vtable has no room for them at all: its last entry is node_transforms.
    const uint8_t* table = reinterpret_cast<const uint8_t*>(&s);
    int32_t to_vtable = 0;
    std::memcpy(&to_vtable, table, 4);
    uint16_t vtable_bytes = 0;
    std::memcpy(&vtable_bytes, table - to_vtable, 2);
    EXPECT_EQ(vtable_bytes, uint16_t(fb::Scene::VT_NAMES));
}

// The index of a name in a blob, overwritten in a copy: the verifier refuses it.
TEST(SceneNames, TheVerifierChecksEveryIndex) {
    const Compiled c = compile("named_bad", kNamed);
    ASSERT_FALSE(c.bytes.empty());
    const fb::Scene& s = scene_of(c.bytes);
    const auto patched = [&](const flatbuffers::Vector<int32_t>* table, int32_t value) {
        std::vector<uint8_t> copy = c.bytes;
        const size_t at = size_t(reinterpret_cast<const uint8_t*>(table->data()) - c.bytes.data());
        std::memcpy(copy.data() + at, &value, 4);
        return copy;
    };
    for (const int32_t bad : {5, 99, -2}) {
        const std::vector<uint8_t> nodes = patched(s.node_names(), bad);
        const Result<void> n = verify_blob(nodes.data(), nodes.size());
        ASSERT_FALSE(n) << bad;
        EXPECT_TRUE(contains(n.error().what, "node name 0")) << n.error().what;
        const std::vector<uint8_t> draws = patched(s.draw_names(), bad);
        const Result<void> d = verify_blob(draws.data(), draws.size());
        ASSERT_FALSE(d) << bad;
        EXPECT_TRUE(contains(d.error().what, "draw name 0")) << d.error().what;
    }
    const std::vector<uint8_t> last = patched(s.node_names(), 4); // "Moon": there
    EXPECT_TRUE(verify_blob(last.data(), last.size()));
}

TEST(SceneNames, InfoShowsThem) {
    const Compiled c = compile("named_info", kNamed);
    const fb::Scene& s = scene_of(c.bytes);
    const std::string text = describe_blob_text(s, c.bytes.size());
    EXPECT_TRUE(contains(text, "group " + std::to_string(node_at(s, 4)) + " \"Sun\" (line 4)"))
        << text;
    EXPECT_TRUE(contains(text, "group " + std::to_string(node_at(s, 9)) + " (line 9)")) << text;
    EXPECT_TRUE(contains(text, "model \"Earth ball\" (line 8)")) << text;
    EXPECT_TRUE(contains(text, "  model (line 8)")) << text; // the box beside it has no name
    const nlohmann::json json = nlohmann::json::parse(describe_blob_json(s, c.bytes.size()));
    EXPECT_EQ(json["nodes"][node_at(s, 6)]["name"], "Earth");
    EXPECT_FALSE(json["nodes"][node_at(s, 9)].contains("name"));
    size_t moons = 0, unnamed = 0;
    for (const nlohmann::json& d : json["draws"]) {
        moons += d.value("name", "") == "Moon";
        unnamed += !d.contains("name");
    }
    EXPECT_EQ(moons, 2u);
    EXPECT_EQ(unnamed, 1u);
    // And a scene without names prints no name at all.
    const Compiled plain = compile("unnamed_info", kUnnamed);
    const fb::Scene& p = scene_of(plain.bytes);
    EXPECT_FALSE(contains(describe_blob_text(p, plain.bytes.size()), "\""));
    EXPECT_FALSE(contains(describe_blob_json(p, plain.bytes.size()), "\"name\""));
}

TEST(SceneNames, TheInspectorAndPickingShowThem) {
    std::optional<Blob> blob = test::compile_to_blob("names_inspector", "named", kNamed);
    ASSERT_TRUE(blob);
    const InspectorScene scene = build_inspector_scene(blob->view);
    const fb::Scene& s = *blob->view.scene;
    EXPECT_EQ(scene.nodes[node_at(s, 4)].name, "Sun");
    EXPECT_EQ(scene.nodes[node_at(s, 9)].name, "");
    const auto model_at = [&](uint32_t line, const std::string& name) -> uint32_t {
        for (uint32_t m = 0; m < scene.models.size(); ++m)
            if (scene.models[m].line == line && scene.models[m].name == name) return m;
        ADD_FAILURE() << "no model \"" << name << "\" on line " << line;
        return 0;
    };
    const std::string file = tmp_path("names_inspector.xml");
    const uint32_t moon = model_at(11, "Moon");
    // The moon's own group has no name: the nearest one above it that has one.
    EXPECT_EQ(scene.picked_text(moon), file + ":11 (model " + std::to_string(moon) +
                                           " \"Moon\" in \"Earth\", sphere 1 8 8)");
    const uint32_t box = model_at(8, "");
    EXPECT_EQ(scene.picked_text(box),
              file + ":8 (model " + std::to_string(box) + " in \"Earth\", box 1 1)");
    // A scene without names: the line as it always was.
    std::optional<Blob> plain = test::compile_to_blob("names_plain", "unnamed", kUnnamed);
    ASSERT_TRUE(plain);
    const InspectorScene unnamed = build_inspector_scene(plain->view);
    EXPECT_EQ(unnamed.picked_text(0), tmp_path("names_plain.xml") + ":" +
                                          std::to_string(unnamed.models[0].line) + " (model 0, " +
                                          unnamed.models[0].mesh_source + ")");
}

std::vector<std::string> gltf_node_names(const BlobView& blob) {
    Result<GltfExport> out = export_gltf(blob, {}, GltfContainer::Binary, "");
    EXPECT_TRUE(out) << out.error().what;
    if (!out) return {};
    tinygltf::Model model;
    tinygltf::TinyGLTF loader;
    std::string error, warning;
    EXPECT_TRUE(loader.LoadBinaryFromMemory(&model, &error, &warning, out->json_or_glb.data(),
                                            unsigned(out->json_or_glb.size())))
        << error;
    std::vector<std::string> names;
    for (const tinygltf::Node& n : model.nodes)
        names.push_back(n.name);
    return names;
}

TEST(SceneNames, BecomeTheGltfNodeNames) {
    std::optional<Blob> blob = test::compile_to_blob("names_gltf", "named", kNamed);
    ASSERT_TRUE(blob);
    const std::vector<std::string> names = gltf_node_names(blob->view);
    const auto has = [&](const std::string& name) {
        return std::find(names.begin(), names.end(), name) != names.end();
    };
    EXPECT_TRUE(has("Sun (line 4)"));
    EXPECT_TRUE(has("Earth (line 6)"));
    EXPECT_TRUE(has("Sun (line 15)"));
    // Two models on one group: a node each, the named one by its name.
    EXPECT_TRUE(has("Earth ball (line 8)"));
    EXPECT_TRUE(has("Earth (line 6) model 1"));
    // An unnamed group keeps its number.
    const uint32_t moon_group = node_at(*blob->view.scene, 9);
    EXPECT_TRUE(std::any_of(names.begin(), names.end(), [&](const std::string& n) {
        return n.rfind("node " + std::to_string(moon_group) + " (line 9)", 0) == 0;
    }));
    for (const std::string& n : names)
        EXPECT_FALSE(contains(n, "node 0 ") || contains(n, "node 1 ")) << n;
}

} // namespace
} // namespace orrery
