// glTF export: scenes compiled here (static, animated, lit, textured, quantised,
// compressed) and the repository's solar system are exported, checked against the glTF
// validator's offline structural rules (gltf_checks.h), loaded back with tinygltf and compared
// with the blob: vertices and indices, world matrices at several times against the runtime's
// own NodeAnimator, materials, decoded texture pixels, lights and the camera.
#include "anim/node_animator.h"
#include "blob/blob.h"
#include "compile.h"
#include "export/gltf_export.h"
#include "gltf_checks.h"
#include "gltf_test_scenes.h"
#include "info/blob_info.h"
#include "test_util.h"
#include "text/utf8_text.h"

#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <gtest/gtest.h>
#include <squish.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace orrery {
namespace {

using test::camera;
using test::compile_blob;
using test::kAnimated;
using test::kLit;
using test::kStatic;
using test::kTextured;
using test::tmp_path;
using test::write_alpha_png;

struct Exported {
    std::optional<Blob> blob;
    GltfExport out;
    tinygltf::Model model;
};

bool load_glb(const std::vector<uint8_t>& glb, tinygltf::Model& model) {
    tinygltf::TinyGLTF loader;
    std::string error, warning;
    const bool ok =
        loader.LoadBinaryFromMemory(&model, &error, &warning, glb.data(), unsigned(glb.size()));
    EXPECT_TRUE(ok) << error;
    EXPECT_EQ(warning, "");
    return ok;
}

std::optional<Exported> export_blob(std::optional<Blob> blob,
                                    const GltfExportOptions& options = {}) {
    if (!blob) return std::nullopt;
    Exported e;
    e.blob = std::move(blob);
    Result<GltfExport> out = export_gltf(e.blob->view, options, GltfContainer::Binary, "");
    EXPECT_TRUE(out) << out.error().what;
    if (!out) return std::nullopt;
    e.out = std::move(*out);
    if (!load_glb(e.out.json_or_glb, e.model)) return std::nullopt;
    return e;
}

std::optional<Exported> exported(const std::string& name, const std::string& xml,
                                 const CompileOptions& compile = {},
                                 const GltfExportOptions& options = {}) {
    return export_blob(compile_blob(name, xml, compile), options);
}

// The glTF node with blob node `i`'s world (extras.orrery.world).
std::vector<int> world_nodes(const tinygltf::Model& m, size_t blob_nodes) {
    std::vector<int> out(blob_nodes, -1);
    for (size_t n = 0; n < m.nodes.size(); ++n) {
        if (!m.nodes[n].extras.Has("orrery")) continue; // a light's or the camera's node
        const tinygltf::Value& o = m.nodes[n].extras.Get("orrery");
        if (o.Has("world") && o.Get("world").Get<bool>()) {
            const int i = o.Get("node").GetNumberAsInt();
            EXPECT_EQ(out.at(i), -1) << "blob node " << i << " has two world nodes";
            out.at(i) = int(n);
        }
    }
    for (size_t i = 0; i < out.size(); ++i)
        EXPECT_GE(out[i], 0) << "blob node " << i;
    return out;
}

glm::dmat4 to_dmat4(const glm::mat4& m) {
    return glm::dmat4(m);
}

// Corners of the bounds of every mesh drawn on each blob node, and its origin.
std::vector<std::vector<glm::dvec3>> drawn_points(const fb::Scene& scene) {
    std::vector<std::vector<glm::dvec3>> out(scene.nodes()->size(), {glm::dvec3(0.0)});
    for (const fb::Draw* d : *scene.draws()) {
        const fb::Bounds& b = scene.meshes()->Get(d->mesh())->bounds();
        for (int c = 0; c < 8; ++c)
            out[d->node()].push_back({c & 1 ? b.max().x() : b.min().x(),
                                      c & 2 ? b.max().y() : b.min().y(),
                                      c & 4 ? b.max().z() : b.min().z()});
    }
    return out;
}

// The largest distance between a drawn point placed by the runtime's animator and by the glTF
// player, over `times`.
double max_world_error(const Exported& e, const std::vector<double>& times) {
    const fb::Scene& scene = *e.blob->scene;
    const std::vector<int> world = world_nodes(e.model, scene.nodes()->size());
    const auto points = drawn_points(scene);
    NodeAnimator animator(scene);
    test::GltfPlayer player(e.model);
    double worst = 0;
    for (double t : times) {
        animator.evaluate(t);
        const std::vector<glm::dmat4> g = player.worlds(t);
        for (size_t i = 0; i < world.size(); ++i) {
            const glm::dmat4 truth = to_dmat4(animator.worlds()[i]);
            for (const glm::dvec3& p : points[i]) {
                const double error = glm::length(glm::dvec3(truth * glm::dvec4(p, 1)) -
                                                 glm::dvec3(g[world[i]] * glm::dvec4(p, 1)));
                worst = std::max(worst, error);
            }
        }
    }
    return worst;
}

double diagonal(const fb::Scene& scene) {
    const fb::Bounds& b = *scene.scene_bounds();
    return glm::length(
        glm::vec3(b.max().x() - b.min().x(), b.max().y() - b.min().y(), b.max().z() - b.min().z()));
}

void expect_valid(const tinygltf::Model& m) {
    const std::vector<std::string> problems = test::GltfValidator(m).run();
    for (const std::string& p : problems)
        ADD_FAILURE() << p;
}

// Many times in [0, duration]: keys, between keys, and the ends.
std::vector<double> sample_times(double duration) {
    std::vector<double> out{0.0, duration};
    for (int k = 1; k < 97; ++k)
        out.push_back(duration * k / 97.0 + 0.013 * (k % 5));
    for (double& t : out)
        t = std::min(t, duration);
    return out;
}

// ---- the validator's own checks fail where they should ----

TEST(GltfValidator, FindsBrokenModels) {
    std::optional<Exported> e = exported("validator", kAnimated);
    ASSERT_TRUE(e);
    expect_valid(e->model);
    const auto fails = [](tinygltf::Model m,
                          const std::function<void(tinygltf::Model&)>& breaking) {
        breaking(m);
        return !test::GltfValidator(m).run().empty();
    };
    EXPECT_TRUE(fails(e->model, [](tinygltf::Model& m) {
        for (tinygltf::Accessor& a : m.accessors)
            if (a.maxValues.size() == 3) {
                a.maxValues[0] += 1;
                break;
            }
    })) << "POSITION max";
    EXPECT_TRUE(
        fails(e->model, [](tinygltf::Model& m) { m.bufferViews[0].byteLength += 1u << 30; }));
    EXPECT_TRUE(fails(e->model, [](tinygltf::Model& m) { m.nodes[1].children.push_back(0); }))
        << "cycle";
    EXPECT_TRUE(fails(e->model, [](tinygltf::Model& m) {
        m.nodes.back().children.push_back(m.nodes[0].children.empty() ? 1 : m.nodes[0].children[0]);
    })) << "two parents";
    EXPECT_TRUE(fails(e->model, [](tinygltf::Model& m) {
        const int input = m.animations[0].samplers[0].input;
        std::vector<uint8_t>& data = m.buffers[0].data;
        const tinygltf::BufferView& v = m.bufferViews[m.accessors[input].bufferView];
        std::memcpy(&data[v.byteOffset + 4], &data[v.byteOffset], 4); // key 1 = key 0
    })) << "input not increasing";
    EXPECT_TRUE(fails(e->model, [](tinygltf::Model& m) {
        m.accessors[m.meshes[0].primitives[0].attributes["NORMAL"]].type = TINYGLTF_TYPE_VEC4;
    }));
    EXPECT_TRUE(fails(e->model, [](tinygltf::Model& m) {
        const int indices = m.meshes[0].primitives[0].indices;
        m.accessors[m.meshes[0].primitives[0].attributes["POSITION"]].count = 3;
        (void)indices;
    })) << "index past the vertex count";
    EXPECT_TRUE(fails(e->model, [](tinygltf::Model& m) { m.extensionsUsed.clear(); }));
}

// ---- round trips ----

TEST(GltfExport, StaticSceneMeshesAndMatricesAreTheBlobs) {
    std::optional<Exported> e = exported("static", kStatic);
    ASSERT_TRUE(e);
    expect_valid(e->model);
    const fb::Scene& scene = *e->blob->scene;
    EXPECT_TRUE(e->model.animations.empty());
    const std::vector<int> world = world_nodes(e->model, scene.nodes()->size());
    const std::vector<glm::dmat4> g = test::GltfPlayer(e->model).worlds(0.0);
    for (size_t i = 0; i < world.size(); ++i) {
        const glm::dmat4 truth =
            to_dmat4(glm::make_mat4(scene.nodes()->Get(i)->world().m()->data()));
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                EXPECT_NEAR(g[world[i]][c][r], truth[c][r], 1e-5)
                    << "node " << i << " [" << c << "][" << r << "]";
    }
    // Every draw: its node's world node (or a child of it) draws the mesh with the material,
    // whose vertices and indices are the blob's.
    size_t checked = 0;
    for (const fb::Draw* d : *scene.draws()) {
        const tinygltf::Node& node = e->model.nodes[world[d->node()]];
        std::vector<int> candidates{node.mesh};
        for (int c : node.children)
            candidates.push_back(e->model.nodes[c].mesh);
        const fb::Mesh& mesh = *scene.meshes()->Get(d->mesh());
        bool found = false;
        for (int m : candidates) {
            if (m < 0) continue;
            const tinygltf::Primitive& p = e->model.meshes[m].primitives[0];
            if (p.material != int(d->material())) continue;
            const std::vector<float> pos =
                test::accessor_values<float>(e->model, p.attributes.at("POSITION"));
            const std::vector<float> nrm =
                test::accessor_values<float>(e->model, p.attributes.at("NORMAL"));
            const std::vector<float> uv =
                test::accessor_values<float>(e->model, p.attributes.at("TEXCOORD_0"));
            if (pos.size() != mesh.vertex_count() * 3) continue;
            bool same = true;
            for (uint32_t v = 0; v < mesh.vertex_count() && same; ++v) {
                const fb::Vertex& bv = e->blob->view.vertices[mesh.base_vertex() + v];
                same = pos[v * 3] == bv.position().x() && pos[v * 3 + 1] == bv.position().y() &&
                       pos[v * 3 + 2] == bv.position().z() &&
                       std::fabs(nrm[v * 3] - bv.normal().x()) < 1e-6f &&
                       uv[v * 2] == bv.uv()->Get(0) && uv[v * 2 + 1] == 1.0f - bv.uv()->Get(1);
            }
            const std::vector<uint32_t> idx = test::index_values(e->model, p.indices);
            same = same && idx.size() == mesh.index_count();
            for (uint32_t k = 0; k < mesh.index_count() && same; ++k)
                same = idx[k] == e->blob->view.indices[mesh.first_index() + k];
            found = found || same;
        }
        EXPECT_TRUE(found) << "draw of mesh " << d->mesh() << " on node " << d->node();
        ++checked;
    }
    EXPECT_EQ(checked, 6u);
}

TEST(GltfExport, AnimatedSceneFollowsTheAnimatorWithinTheTolerance) {
    std::optional<Exported> e = exported("animated", kAnimated);
    ASSERT_TRUE(e);
    expect_valid(e->model);
    const GltfExportStats& stats = e->out.stats;
    const double size = diagonal(*e->blob->scene);
    EXPECT_NEAR(stats.tolerance, 1e-3 * size, 1e-6 * size);
    EXPECT_DOUBLE_EQ(stats.duration, 8.0)
        << "the periods' lcm, 120, is over 10 times the longest, 8: the longest";
    ASSERT_EQ(e->model.animations.size(), 1u);
    const double error = max_world_error(*e, sample_times(stats.duration));
    std::cout << "animated: " << stats.keyframes << " keyframes, " << stats.min_samples << "-"
              << stats.max_samples << " per segment/period, max error " << error << " = "
              << error / size * 100 << "% of the scene's size (estimate " << stats.max_error
              << ")\n";
    EXPECT_LT(error, stats.tolerance);
    EXPECT_GT(error, 0.0) << "sampled, so not exact";
    // The whole loop, when asked for.
    GltfExportOptions whole;
    whole.duration = 120;
    std::optional<Exported> w = exported("animated_whole", kAnimated, {}, whole);
    ASSERT_TRUE(w);
    EXPECT_DOUBLE_EQ(w->out.stats.duration, 120.0);
    EXPECT_LT(max_world_error(*w, sample_times(120.0)), stats.tolerance);
    // The check can fail: one key per segment is far off.
    GltfExportOptions coarse;
    coarse.samples_per_segment = 1;
    std::optional<Exported> c = exported("animated_coarse", kAnimated, {}, coarse);
    ASSERT_TRUE(c);
    EXPECT_GT(max_world_error(*c, sample_times(stats.duration)), 10 * stats.tolerance);
}

TEST(GltfExport, ATighterToleranceTakesMoreKeys) {
    GltfExportOptions tight;
    tight.tolerance = 1e-5;
    std::optional<Exported> e = exported("animated_tight", kAnimated, {}, tight);
    ASSERT_TRUE(e);
    const double error = max_world_error(*e, sample_times(e->out.stats.duration));
    EXPECT_LT(error, e->out.stats.tolerance);
    std::optional<Exported> d = exported("animated_default", kAnimated);
    ASSERT_TRUE(d);
    EXPECT_GT(e->out.stats.keyframes, 2 * d->out.stats.keyframes);
}

// A light on an animated node: its glTF node's position and -Z at several times against the
// runtime's (the node's world at t times the light's position and direction).
void expect_moving_lights_follow(const Exported& e) {
    const fb::Scene& scene = *e.blob->scene;
    NodeAnimator animator(scene);
    test::GltfPlayer player(e.model);
    int moving = 0;
    for (double t : sample_times(e.out.stats.duration)) {
        animator.evaluate(t);
        const std::vector<glm::dmat4> g = player.worlds(t);
        for (size_t n = 0; n < e.model.nodes.size(); ++n) {
            const auto ext = e.model.nodes[n].extensions.find("KHR_lights_punctual");
            if (ext == e.model.nodes[n].extensions.end()) continue;
            const fb::Light& b = *scene.lights()->Get(ext->second.Get("light").GetNumberAsInt());
            if (b.node() < 0) continue;
            ++moving;
            const glm::dmat4 w(animator.worlds()[b.node()]);
            const glm::dvec3 at(
                w * glm::dvec4(b.position().x(), b.position().y(), b.position().z(), 1));
            const glm::dvec3 dir = glm::normalize(glm::dvec3(
                w * glm::dvec4(b.direction().x(), b.direction().y(), b.direction().z(), 0)));
            EXPECT_LT(glm::length(glm::dvec3(g[n][3]) - at), e.out.stats.tolerance) << "t = " << t;
            const glm::dvec3 forward = glm::normalize(glm::dvec3(g[n] * glm::dvec4(0, 0, -1, 0)));
            EXPECT_GT(glm::dot(forward, dir), std::cos(1e-3)) << "t = " << t;
        }
    }
    EXPECT_GT(moving, 0);
}

TEST(GltfExport, SoftSpotConesAndTheirGlValues) {
    const std::string xml =
        "<world><lights>"
        "<light type=\"spot\" posX=\"0\" posY=\"4\" posZ=\"0\" dirX=\"0\" dirY=\"-1\" "
        "dirZ=\"0\" cutoff=\"20\" outtercutoff=\"30\" exponent=\"8\" />"
        "<light type=\"spot\" posX=\"0\" posY=\"4\" posZ=\"0\" dirX=\"0\" dirY=\"-1\" "
        "dirZ=\"0\" cutoff=\"25\" /></lights>"
        "<group><models><model file=\"plane_2_1.3d\" /></models></group></world>";
    std::optional<Exported> e = exported("soft_spot", xml);
    ASSERT_TRUE(e);
    expect_valid(e->model);
    ASSERT_EQ(e->model.lights.size(), 2u);
    const tinygltf::Light& soft = e->model.lights[0];
    EXPECT_NEAR(soft.spot.innerConeAngle, 20 * M_PI / 180, 1e-6);
    EXPECT_NEAR(soft.spot.outerConeAngle, 30 * M_PI / 180, 1e-6);
    const tinygltf::Value& gl = soft.extras.Get("orrery");
    EXPECT_EQ(gl.Get("cutoff_degrees").GetNumberAsDouble(), 20.0);
    EXPECT_EQ(gl.Get("spot_exponent").GetNumberAsDouble(), 8.0);
    EXPECT_EQ(gl.Get("outer_cutoff_degrees").GetNumberAsDouble(), 30.0);
    // A hard spot: as before, the inner cone all but the outer, and no falloff in its extras.
    const tinygltf::Light& hard = e->model.lights[1];
    EXPECT_NEAR(hard.spot.outerConeAngle, 25 * M_PI / 180, 1e-6);
    EXPECT_DOUBLE_EQ(hard.spot.innerConeAngle, hard.spot.outerConeAngle * 0.999);
    EXPECT_FALSE(hard.extras.Get("orrery").Has("spot_exponent"));
    EXPECT_FALSE(hard.extras.Get("orrery").Has("outer_cutoff_degrees"));
}

TEST(GltfExport, LitMaterialsAndLights) {
    std::optional<Exported> e = exported("lit", kLit);
    ASSERT_TRUE(e);
    expect_valid(e->model);
    const fb::Scene& scene = *e->blob->scene;
    ASSERT_EQ(e->model.materials.size(), scene.materials()->size());
    for (uint32_t i = 0; i < scene.materials()->size(); ++i) {
        const fb::Material& b = *scene.materials()->Get(i);
        const tinygltf::Material& g = e->model.materials[i];
        EXPECT_EQ(g.extensions.count("KHR_materials_unlit"), 0u);
        const auto& base = g.pbrMetallicRoughness.baseColorFactor;
        EXPECT_DOUBLE_EQ(base[0], std::min(1.0f, b.diffuse().x()));
        EXPECT_DOUBLE_EQ(base[1], std::min(1.0f, b.diffuse().y()));
        EXPECT_DOUBLE_EQ(base[2], std::min(1.0f, b.diffuse().z()));
        EXPECT_DOUBLE_EQ(g.pbrMetallicRoughness.metallicFactor, 0.0);
        const tinygltf::Value& x = g.extras.Get("orrery");
        EXPECT_EQ(float(x.Get("diffuse").Get(0).GetNumberAsDouble()), b.diffuse().x());
        EXPECT_EQ(float(x.Get("emissive").Get(2).GetNumberAsDouble()), b.emissive().z());
        EXPECT_EQ(float(x.Get("specular").Get(1).GetNumberAsDouble()), b.specular().y());
        EXPECT_EQ(float(x.Get("shininess").GetNumberAsDouble()), b.shininess());
    }
    // The blue sphere: specular white, shininess 64, emissive 700/255 kept in extras only.
    bool blue = false;
    for (const tinygltf::Material& g : e->model.materials)
        if (std::fabs(g.pbrMetallicRoughness.baseColorFactor[2] - 0.6) < 1e-6) {
            blue = true;
            EXPECT_NEAR(g.pbrMetallicRoughness.roughnessFactor, std::pow(2.0 / 66.0, 0.25), 1e-6);
            EXPECT_DOUBLE_EQ(g.emissiveFactor[2], 1.0);
            EXPECT_NEAR(g.emissiveFactor[0], 10.0 / 700.0, 1e-6);
            ASSERT_EQ(g.extensions.count("KHR_materials_emissive_strength"), 1u);
            EXPECT_NEAR(g.extensions.at("KHR_materials_emissive_strength")
                            .Get("emissiveStrength")
                            .GetNumberAsDouble(),
                        700 / 255.0, 1e-6);
            EXPECT_NEAR(g.extras.Get("orrery").Get("emissive").Get(2).GetNumberAsDouble(),
                        700 / 255.0, 1e-6);
        }
    EXPECT_TRUE(blue);

    ASSERT_EQ(e->model.lights.size(), 4u);
    EXPECT_EQ(std::count(e->model.extensionsUsed.begin(), e->model.extensionsUsed.end(),
                         "KHR_lights_punctual"),
              1);
    const std::vector<glm::dmat4> g = test::GltfPlayer(e->model).worlds(0.0);
    for (size_t n = 0; n < e->model.nodes.size(); ++n) {
        const auto ext = e->model.nodes[n].extensions.find("KHR_lights_punctual");
        if (ext == e->model.nodes[n].extensions.end()) continue;
        const int i = ext->second.Get("light").GetNumberAsInt();
        const fb::Light& b = *scene.lights()->Get(i);
        const tinygltf::Light& l = e->model.lights[i];
        const glm::dvec3 forward = glm::normalize(glm::dvec3(g[n] * glm::dvec4(0, 0, -1, 0)));
        const glm::dvec3 dir =
            glm::normalize(glm::dvec3(b.direction().x(), b.direction().y(), b.direction().z()));
        if (b.node() >= 0) continue; // on an animated node: below
        if (b.type() == fb::LightType::Directional) {
            EXPECT_EQ(l.type, "directional");
            EXPECT_NEAR(glm::dot(forward, -dir), 1.0, 1e-9) << "glTF's travels away from the light";
            EXPECT_DOUBLE_EQ(l.intensity * l.color[0], b.diffuse().x());
        } else {
            EXPECT_EQ(l.type, b.type() == fb::LightType::Spot ? "spot" : "point");
            const glm::dvec3 at(g[n][3]);
            EXPECT_NEAR(
                glm::length(at - glm::dvec3(b.position().x(), b.position().y(), b.position().z())),
                0, 1e-6);
            if (b.type() == fb::LightType::Spot) {
                EXPECT_NEAR(glm::dot(forward, dir), 1.0, 1e-9);
                EXPECT_NEAR(l.spot.outerConeAngle, 25 * M_PI / 180, 1e-6);
            }
        }
    }
    const double error = max_world_error(*e, sample_times(e->out.stats.duration));
    EXPECT_LT(error, e->out.stats.tolerance);
    expect_moving_lights_follow(*e);
}

TEST(GltfExport, UnlitSceneUsesKhrMaterialsUnlitAndTheColour) {
    std::optional<Exported> e = exported("unlit", kStatic);
    ASSERT_TRUE(e);
    EXPECT_EQ(std::count(e->model.extensionsUsed.begin(), e->model.extensionsUsed.end(),
                         "KHR_materials_unlit"),
              1);
    for (size_t i = 0; i < e->model.materials.size(); ++i) {
        EXPECT_EQ(e->model.materials[i].extensions.count("KHR_materials_unlit"), 1u);
        const fb::Material& b = *e->blob->scene->materials()->Get(uint32_t(i));
        EXPECT_DOUBLE_EQ(e->model.materials[i].pbrMetallicRoughness.baseColorFactor[0],
                         b.color().x());
    }
}

// Level 0 of texture `t`, RGBA8, rows top-down, as the GPU decodes the blob's texels.
std::vector<uint8_t> blob_pixels(const Blob& blob, uint32_t t) {
    const fb::Texture& tex = *blob.scene->textures()->Get(t);
    const fb::TextureLevel& level = *blob.scene->texture_levels()->Get(tex.first_level());
    const size_t w = level.width(), h = level.height();
    std::vector<uint8_t> up(w * h * 4), out(w * h * 4);
    if (tex.format() == fb::TextureFormat::RGBA8)
        std::memcpy(up.data(), blob.view.texels.data + level.offset(), up.size());
    else
        squish::DecompressImage(up.data(), int(w), int(h), blob.view.texels.data + level.offset(),
                                tex.format() == fb::TextureFormat::BC1 ? squish::kDxt1
                                                                       : squish::kDxt5);
    for (size_t r = 0; r < h; ++r)
        std::memcpy(&out[r * w * 4], &up[(h - 1 - r) * w * 4], w * 4);
    return out;
}

void expect_textures_equal(const Exported& e) {
    const fb::Scene& scene = *e.blob->scene;
    ASSERT_EQ(e.model.textures.size(), scene.textures()->size());
    ASSERT_GT(e.model.textures.size(), 0u);
    for (uint32_t t = 0; t < scene.textures()->size(); ++t) {
        const tinygltf::Image& im = e.model.images[e.model.textures[t].source];
        const fb::TextureLevel& level =
            *scene.texture_levels()->Get(scene.textures()->Get(t)->first_level());
        EXPECT_EQ(im.mimeType, "image/png");
        ASSERT_EQ(im.width, int(level.width()));
        ASSERT_EQ(im.height, int(level.height()));
        ASSERT_EQ(im.component, 4);
        const std::vector<uint8_t> want = blob_pixels(*e.blob, t);
        size_t differ = 0, first = 0;
        for (size_t k = 0; k < want.size() && k < im.image.size(); ++k)
            if (want[k] != im.image[k] && differ++ == 0) first = k;
        EXPECT_EQ(im.image.size(), want.size());
        EXPECT_EQ(differ, 0u) << "texture " << t << ": first at byte " << first << ": "
                              << int(im.image[first]) << " not " << int(want[first]);
    }
    for (const tinygltf::Material& m : e.model.materials)
        EXPECT_GE(m.pbrMetallicRoughness.baseColorTexture.index, 0);
}

TEST(GltfExport, TexturesArePngsOfTheSamePixels) {
    std::optional<Exported> e = exported("textured", kTextured);
    ASSERT_TRUE(e);
    expect_valid(e->model);
    expect_textures_equal(*e);
}

TEST(GltfExport, NamesThatAreNotUtf8BecomeUtf8) {
    // A texture named in bytes that are not UTF-8 (as an ISO-8859-1 system writes
    // "t\xe9xture.png"): nlohmann::json, inside tinygltf, throws on them, which would end
    // `orrery export` in std::terminate. Such a byte is read as Latin-1.
    write_alpha_png();
    std::filesystem::copy_file(tmp_path("gltf_alpha.png"), tmp_path("t\xe9xture.png"),
                               std::filesystem::copy_options::overwrite_existing);
    std::optional<Exported> e = exported(
        "latin1", "<world>" + camera() +
                      "<group><models><model file=\"box_1_2.3d\">"
                      "<texture file=\"t\xe9xture.png\"/></model></models></group></world>");
    ASSERT_TRUE(e);
    expect_valid(e->model);
    ASSERT_EQ(e->model.images.size(), 1u);
    EXPECT_EQ(e->model.images[0].name, "t\xc3\xa9xture.png");
    // `orrery info --json` writes the name as UTF-8 too.
    const std::string info = describe_blob_json(*e->blob->scene, e->blob->file.size());
    EXPECT_TRUE(test::contains(info, "t\xc3\xa9xture.png")) << info.substr(0, 600);
    EXPECT_FALSE(test::contains(info, "t\xe9xture.png"));
    // The .bin's name in a .gltf is a URI: a space and a non-ASCII byte are percent-encoded.
    const Result<GltfExport> separate =
        export_gltf(e->blob->view, {}, GltfContainer::Separate, "my sc\xe9ne.bin");
    ASSERT_TRUE(separate) << separate.error().what;
    const std::string json(separate->json_or_glb.begin(), separate->json_or_glb.end());
    EXPECT_TRUE(test::contains(json, "\"uri\": \"my%20sc%E9ne.bin\"")) << json.substr(0, 400);
}

TEST(Utf8Text, KeepsUtf8AndReadsEveryOtherByteAsLatin1) {
    EXPECT_EQ(utf8_text("plain.png"), "plain.png");
    EXPECT_EQ(utf8_text("caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x8c\x8d"),
              "caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x8c\x8d"); // é, €, a 4-byte emoji kept
    EXPECT_EQ(utf8_text("t\xe9xture"), "t\xc3\xa9xture");   // Latin-1 é
    EXPECT_EQ(utf8_text("\xc0\xaf"), "\xc3\x80\xc2\xaf");   // an overlong '/'
    EXPECT_EQ(utf8_text("\xed\xa0\x80"), "\xc3\xad\xc2\xa0\xc2\x80");             // a surrogate
    EXPECT_EQ(utf8_text("\xf4\x90\x80\x80"), "\xc3\xb4\xc2\x90\xc2\x80\xc2\x80"); // past U+10FFFF
    EXPECT_EQ(utf8_text("\xe2\x82"), "\xc3\xa2\xc2\x82");                         // cut short
    EXPECT_EQ(utf8_text(std::string_view("a\0b", 3)), std::string("a\0b", 3));
}

TEST(GltfExport, CompressedTexturesAreDecoded) {
    CompileOptions options;
    options.compress_textures = true;
    std::optional<Exported> e = exported("compressed", kTextured, options);
    ASSERT_TRUE(e);
    expect_valid(e->model);
    bool bc3 = false, bc1 = false;
    for (const fb::Texture* t : *e->blob->scene->textures())
        bc1 = bc1 || t->format() == fb::TextureFormat::BC1,
        bc3 = bc3 || t->format() == fb::TextureFormat::BC3;
    EXPECT_TRUE(bc1);
    EXPECT_TRUE(bc3) << "gltf_alpha.png has alpha";
    expect_textures_equal(*e);
}

TEST(GltfExport, QuantizedMeshesAreDecodedToFloat) {
    CompileOptions options;
    options.quantize = true;
    std::optional<Blob> blob = compile_blob("quantized", kAnimated, options);
    ASSERT_TRUE(blob);
    bool any = false;
    for (const fb::Mesh* m : *blob->scene->meshes())
        any = any || m->format() == fb::VertexFormat::Quantized16;
    ASSERT_TRUE(any) << "the scene should have quantised meshes";
    std::optional<Exported> e = export_blob(std::move(blob));
    ASSERT_TRUE(e);
    expect_valid(e->model);
    // Positions: min + q * step, per mesh; compared through the drawn points' world error.
    const fb::Scene& scene = *e->blob->scene;
    const std::vector<int> world = world_nodes(e->model, scene.nodes()->size());
    for (const fb::Draw* d : *scene.draws()) {
        const fb::Mesh& mesh = *scene.meshes()->Get(d->mesh());
        if (mesh.format() != fb::VertexFormat::Quantized16) continue;
        const tinygltf::Node& node = e->model.nodes[world[d->node()]];
        ASSERT_GE(node.mesh, 0);
        const tinygltf::Primitive& p = e->model.meshes[node.mesh].primitives[0];
        const std::vector<float> pos =
            test::accessor_values<float>(e->model, p.attributes.at("POSITION"));
        ASSERT_EQ(pos.size(), mesh.vertex_count() * 3);
        const fb::Bounds& b = mesh.bounds();
        for (uint32_t v = 0; v < mesh.vertex_count(); ++v) {
            const fb::QuantizedVertex& q = e->blob->view.quantized_vertices[mesh.base_vertex() + v];
            EXPECT_FLOAT_EQ(pos[v * 3], b.min().x() + q.position()->Get(0) *
                                                          ((b.max().x() - b.min().x()) / 65535.0f));
        }
        const std::vector<uint32_t> idx = test::index_values(e->model, p.indices);
        EXPECT_EQ(idx.size(), mesh.index_count());
    }
    EXPECT_LT(max_world_error(*e, sample_times(e->out.stats.duration)), e->out.stats.tolerance);
}

TEST(GltfExport, CameraLooksAtTheLookAtPoint) {
    std::optional<Exported> e = exported("camera", kStatic);
    ASSERT_TRUE(e);
    ASSERT_EQ(e->model.cameras.size(), 1u);
    const fb::Camera& c = *e->blob->scene->camera();
    const tinygltf::Camera& g = e->model.cameras[0];
    EXPECT_NEAR(g.perspective.yfov, c.fov_y_degrees() * M_PI / 180, 1e-6);
    EXPECT_FLOAT_EQ(float(g.perspective.znear), c.near());
    EXPECT_FLOAT_EQ(float(g.perspective.zfar), c.far());
    const std::vector<glm::dmat4> w = test::GltfPlayer(e->model).worlds(0);
    for (size_t n = 0; n < e->model.nodes.size(); ++n) {
        if (e->model.nodes[n].camera != 0) continue;
        const glm::dvec3 eye(w[n][3]);
        EXPECT_NEAR(glm::length(eye - glm::dvec3(10, 8, 12)), 0, 1e-6);
        const glm::dvec3 forward = glm::normalize(glm::dvec3(w[n] * glm::dvec4(0, 0, -1, 0)));
        EXPECT_NEAR(glm::dot(forward, glm::normalize(-eye)), 1.0, 1e-9);
        EXPECT_GT(glm::dvec3(w[n] * glm::dvec4(0, 1, 0, 0)).y, 0);
    }
}

TEST(GltfExport, RefusesAnAnimationTooLongToWrite) {
    std::optional<Blob> blob = compile_blob("too_long", kAnimated);
    ASSERT_TRUE(blob);
    GltfExportOptions options;
    options.duration = 1e6;
    const Result<GltfExport> long_one = export_gltf(blob->view, options, GltfContainer::Binary, "");
    ASSERT_FALSE(long_one);
    const std::string& error = long_one.error().what;
    EXPECT_TRUE(test::contains(error, "keyframes")) << error;
    EXPECT_TRUE(test::contains(error, "--duration")) << error;
    EXPECT_EQ(long_one.error().line, 0) << "a blob has no lines";
    // More keyframes than a 64-bit integer holds (a period of ~1e-30 s) are still a message,
    // the count written as a double rather than converted to an integer type it overflows.
    options.duration = 1e40;
    const Result<GltfExport> longer = export_gltf(blob->view, options, GltfContainer::Binary, "");
    ASSERT_FALSE(longer);
    EXPECT_TRUE(test::contains(longer.error().what, "e+4")) << longer.error().what;
}

TEST(GltfExport, EmptySceneHasNoBuffer) {
    std::optional<Exported> e = exported("empty", test::kEmpty);
    ASSERT_TRUE(e);
    expect_valid(e->model);
    EXPECT_TRUE(e->model.buffers.empty());
    EXPECT_EQ(e->model.cameras.size(), 1u);
}

TEST(GltfExport, CameraLookingAlongItsUpIsStillAValidRotation) {
    std::optional<Exported> e = exported("camera_down", test::kCameraDown);
    ASSERT_TRUE(e);
    expect_valid(e->model);
    const std::vector<glm::dmat4> w = test::GltfPlayer(e->model).worlds(0);
    for (size_t n = 0; n < e->model.nodes.size(); ++n) {
        if (e->model.nodes[n].camera != 0) continue;
        EXPECT_NEAR(glm::dvec3(w[n] * glm::dvec4(0, 0, -1, 0)).y, -1.0, 1e-9);
    }
}

TEST(GltfExport, SameBlobSameBytes) {
    std::optional<Blob> blob = compile_blob("deterministic", kAnimated);
    ASSERT_TRUE(blob);
    const auto a = export_gltf(blob->view, {}, GltfContainer::Binary, "");
    const auto b = export_gltf(blob->view, {}, GltfContainer::Binary, "");
    ASSERT_TRUE(a && b);
    EXPECT_TRUE(a->json_or_glb == b->json_or_glb);
}

TEST(GltfExport, SolarSystemRoundTrip) {
    const std::string xml = std::string(ORRERY_SOURCE_DIR) + "/scenes/solar_system.xml";
    Diagnostics diagnostics;
    CompileResult compiled = compile_scene(xml, diagnostics);
    ASSERT_FALSE(compiled.blob.empty()) << diagnostics.to_string();
    const std::string path = tmp_path("gltf_solar.orb");
    test::write_text(path, std::string(compiled.blob.begin(), compiled.blob.end()));
    Result<Blob> blob = load_blob(path);
    ASSERT_TRUE(blob) << blob.error().what;
    std::optional<Exported> e = export_blob(std::move(*blob));
    ASSERT_TRUE(e);
    expect_valid(e->model);
    expect_textures_equal(*e);
    const double size = diagonal(*e->blob->scene);
    std::vector<double> times;
    for (int k = 0; k <= 40; ++k)
        times.push_back(e->out.stats.duration * k / 40.0 + (k % 3) * 0.137);
    for (double& t : times)
        t = std::min(t, e->out.stats.duration);
    const double error_found = max_world_error(*e, times);
    std::cout << "solar system: " << e->out.json_or_glb.size() << " bytes, " << e->out.stats.nodes
              << " nodes, " << e->out.stats.keyframes << " keyframes over " << e->out.stats.duration
              << " s, " << e->out.stats.min_samples << "-" << e->out.stats.max_samples
              << " per segment/period, max error " << error_found / size * 100
              << "% of the scene's size\n";
    EXPECT_LT(error_found, e->out.stats.tolerance);
    EXPECT_EQ(e->model.lights.size(), e->blob->scene->lights()->size());
}

// The course's phase 3 and 4 tests (curves, timed rotations, lights, textures), when the
// course material is beside the checkout.
TEST(GltfExportCourse, Phase3And4ScenesRoundTrip) {
    namespace fs = std::filesystem;
    const std::vector<fs::path> scenes = test::course_phase_3_and_4_scenes();
    if (scenes.empty()) GTEST_SKIP() << "no course material at " << ORRERY_SHARED_DIR;
    ASSERT_GE(scenes.size(), 4u);
    for (const fs::path& xml : scenes) {
        SCOPED_TRACE(xml.string());
        Diagnostics diagnostics;
        CompileResult compiled = compile_scene(xml.string(), diagnostics);
        ASSERT_FALSE(compiled.blob.empty()) << diagnostics.to_string();
        const std::string path = tmp_path("gltf_course_" + xml.stem().string() + ".orb");
        test::write_text(path, std::string(compiled.blob.begin(), compiled.blob.end()));
        Result<Blob> blob = load_blob(path);
        ASSERT_TRUE(blob) << blob.error().what;
        std::optional<Exported> e = export_blob(std::move(*blob));
        ASSERT_TRUE(e);
        expect_valid(e->model);
        if (e->blob->scene->textures()->size() > 0) expect_textures_equal(*e);
        const double found =
            max_world_error(*e, sample_times(std::max(e->out.stats.duration, 1.0)));
        EXPECT_LT(found, e->out.stats.tolerance + 1e-9);
        std::cout << xml.stem().string() << ": " << e->out.json_or_glb.size() << " bytes, "
                  << e->out.stats.keyframes << " keyframes, max error "
                  << found / diagonal(*e->blob->scene) * 100 << "% of the scene's size\n";
    }
}

// The blob fuzzer's corpus and regression inputs: every one that verifies exports to a valid
// model or is refused with a reason (never a crash, under ASan too).
TEST(GltfExport, FuzzCorpusBlobsExportOrAreRefused) {
    int exported_ok = 0;
    const int verified = test::for_each_fuzz_blob([&](const BlobView& view) {
        Result<GltfExport> out = export_gltf(view, {}, GltfContainer::Binary, "");
        if (!out) {
            EXPECT_FALSE(out.error().what.empty());
            return;
        }
        ++exported_ok;
        tinygltf::Model model;
        ASSERT_TRUE(load_glb(out->json_or_glb, model));
        expect_valid(model);
    });
    std::cout << verified << " corpus blobs verify, " << exported_ok << " export\n";
    EXPECT_GT(verified, 0);
}

// ---- the command ----

TEST(GltfCommand, WritesGlbAndGltfWithBin) {
    std::optional<Blob> blob = compile_blob("command", kLit);
    ASSERT_TRUE(blob);
    const std::string orb = tmp_path("gltf_command.orb");
    const std::string glb = tmp_path("gltf_command_out.glb");
    const std::string gltf = tmp_path("gltf_command_out.gltf");
    std::remove(glb.c_str());
    std::remove(gltf.c_str());
    std::remove(tmp_path("gltf_command_out.bin").c_str());
    test::CommandResult r =
        test::run(test::bin_path("orrery") + " export " + orb + " -o " + glb + " -v");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(test::contains(r.output, "keyframes")) << r.output;
    r = test::run(test::bin_path("orrery") + " export " + orb + " -o " + gltf);
    EXPECT_EQ(r.status, 0) << r.output;
    tinygltf::Model a, b;
    tinygltf::TinyGLTF loader;
    std::string error, warning;
    ASSERT_TRUE(loader.LoadBinaryFromFile(&a, &error, &warning, glb)) << error;
    ASSERT_TRUE(loader.LoadASCIIFromFile(&b, &error, &warning, gltf)) << error;
    EXPECT_TRUE(test::file_exists(tmp_path("gltf_command_out.bin")));
    ASSERT_EQ(a.buffers.size(), 1u);
    ASSERT_EQ(b.buffers.size(), 1u);
    EXPECT_TRUE(a.buffers[0].data == b.buffers[0].data)
        << "the same bytes in the .glb and the .bin";
    expect_valid(b);
}

TEST(GltfExport, OutputPathsNameTheirContainerAndBin) {
    ASSERT_TRUE(gltf_container_of("a/scene.glb"));
    EXPECT_EQ(*gltf_container_of("a/scene.glb"), GltfContainer::Binary);
    ASSERT_TRUE(gltf_container_of("a.b/scene.gltf"));
    EXPECT_EQ(*gltf_container_of("a.b/scene.gltf"), GltfContainer::Separate);
    for (const char* bad : {"scene.obj", "scene", "a.glb/scene", "scene.glb.bak"}) {
        const Result<GltfContainer> c = gltf_container_of(bad);
        ASSERT_FALSE(c) << bad;
        EXPECT_EQ(c.error().what, "the output must end in .glb or .gltf");
    }
    EXPECT_EQ(gltf_bin_name("a.b/my scene.gltf"), "my scene.bin");
}

TEST(GltfExport, AFailedBinLeavesNoGltf) {
    std::optional<Blob> blob = compile_blob("bin_fails", kLit);
    ASSERT_TRUE(blob);
    const std::string gltf = tmp_path("gltf_bin_fails.gltf");
    const std::string bin = tmp_path("gltf_bin_fails.bin");
    std::remove(gltf.c_str());
    std::filesystem::remove_all(bin);
    std::filesystem::create_directory(bin); // a folder where the .bin should go
    const Result<GltfExport> out =
        export_gltf(blob->view, {}, GltfContainer::Separate, gltf_bin_name(gltf));
    ASSERT_TRUE(out) << out.error().what;
    ASSERT_FALSE(out->bin.empty());
    const Result<void> written = write_gltf(gltf, *out);
    ASSERT_FALSE(written);
    EXPECT_TRUE(test::contains(written.error().what, "cannot write its buffer " + bin + ": "))
        << written.error().what;
    EXPECT_FALSE(test::file_exists(gltf)) << "the .gltf names a .bin that is not there";
    std::filesystem::remove_all(bin);
    ASSERT_TRUE(write_gltf(gltf, *out));
    EXPECT_TRUE(test::file_exists(gltf));
    EXPECT_EQ(test::read_text(bin), std::string(out->bin.begin(), out->bin.end()));
}

TEST(GltfCommand, BadUsageAndBadInput) {
    const std::string orrery = test::bin_path("orrery");
    std::optional<Blob> blob = compile_blob("command_bad", kStatic);
    ASSERT_TRUE(blob);
    const std::string orb = tmp_path("gltf_command_bad.orb");
    test::CommandResult r = test::run(orrery + " export " + orb + " -o " + tmp_path("x.obj"));
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_TRUE(test::contains(r.output, "error: the output must end in .glb or .gltf"))
        << r.output;
    r = test::run(orrery + " export " + orb);
    EXPECT_EQ(r.status, 2) << r.output;
    const std::string junk = tmp_path("gltf_junk.orb");
    test::write_text(junk, "not a blob at all, not a blob at all");
    const std::string out = tmp_path("gltf_junk.glb");
    std::remove(out.c_str());
    r = test::run(orrery + " export " + junk + " -o " + out);
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_TRUE(test::contains(r.output, junk + ": error: ")) << r.output;
    EXPECT_FALSE(test::file_exists(out));
    // A failed export leaves the previous output as it was, and no temporary file.
    test::write_text(out, "previous");
    r = test::run(orrery + " export " + junk + " -o " + out);
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_EQ(test::read_text(out), "previous");
    r = test::run(orrery + " export " + orb + " -o " + out + " --duration 1e9");
    EXPECT_EQ(r.status, 0) << r.output << " (a static scene has nothing to sample)";
    EXPECT_NE(test::read_text(out), "previous");
    for (const auto& entry : std::filesystem::directory_iterator(tmp_path("")))
        EXPECT_EQ(entry.path().filename().string().find("gltf_junk.glb.orreryc-tmp-"),
                  std::string::npos)
            << entry.path();
    const std::string nowhere = tmp_path("no/such/folder/x.glb");
    r = test::run(orrery + " export " + orb + " -o " + nowhere);
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_TRUE(test::contains(r.output, nowhere + ": error: ")) << r.output;
}

} // namespace
} // namespace orrery
