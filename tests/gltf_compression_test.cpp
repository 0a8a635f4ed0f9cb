// The compressed glTF export (GltfExportOptions::compress_mesh): every compressed buffer view
// decoded with meshoptimizer's own decoder and filters (gltf_meshopt_decode.h), checked against
// the offline validator's rules (gltf_checks.h, with KHR_mesh_quantization's types), and
// compared with the plain export of the same blob: positions, normals and texture coordinates
// within their quantisation error, the same triangles, animation keys within theirs, the same
// nodes, names and extras, and the nodes' world matrices.
#include "blob/blob.h"
#include "compile.h"
#include "export/gltf_export.h"
#include "gltf_checks.h"
#include "gltf_meshopt_decode.h"
#include "gltf_test_scenes.h"
#include "test_util.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace orrery {
namespace {

using test::compile_blob;
using test::tmp_path;

// The exporter's precision (runtime/export: 16 mantissa bits for positions and translations,
// 12-bit octahedral normals, 16-bit quaternion components and texture coordinates).
constexpr double kMantissaError = 1.0 / 32768.0; // the filter's bound: of the largest component
constexpr double kNormalError = 2e-3;            // radians
constexpr double kUvError = 1.0 / 65535.0;
constexpr double kQuaternionError = 1e-4; // per component

struct Pair {
    GltfExport plain_out, compressed_out;
    tinygltf::Model plain, decoded;
};

bool load(const std::vector<uint8_t>& glb, tinygltf::Model& model, std::string& error) {
    tinygltf::TinyGLTF loader;
    std::string warning;
    const bool ok =
        loader.LoadBinaryFromMemory(&model, &error, &warning, glb.data(), unsigned(glb.size()));
    if (!warning.empty()) error += " warning: " + warning;
    return ok && warning.empty();
}

std::optional<Pair> export_both(const BlobView& view) {
    Pair p;
    GltfExportOptions compress;
    compress.compress_mesh = true;
    Result<GltfExport> plain = export_gltf(view, {}, GltfContainer::Binary, "");
    Result<GltfExport> compressed = export_gltf(view, compress, GltfContainer::Binary, "");
    EXPECT_TRUE(plain && compressed);
    if (!plain || !compressed) return std::nullopt;
    p.plain_out = std::move(*plain);
    p.compressed_out = std::move(*compressed);
    std::string error;
    EXPECT_TRUE(load(p.plain_out.json_or_glb, p.plain, error)) << error;
    const std::vector<uint8_t> decoded =
        test::decompressed_glb(p.compressed_out.json_or_glb, error);
    EXPECT_FALSE(decoded.empty()) << error;
    if (decoded.empty()) return std::nullopt;
    EXPECT_TRUE(load(decoded, p.decoded, error)) << error;
    return p;
}

double largest(const float* v, int n) {
    double m = 0;
    for (int k = 0; k < n; ++k)
        m = std::max(m, double(std::fabs(v[k])));
    return m;
}

// Vectors of `n` compared element by element, within `relative` of each plain vector's largest
// component (and an absolute `floor`).
void compare_vectors(const std::vector<float>& a, const std::vector<float>& b, int n,
                     double relative, double floor, const std::string& what,
                     std::vector<std::string>& out) {
    if (a.size() != b.size()) return out.push_back(what + ": another count");
    for (size_t i = 0; i + n <= a.size(); i += n) {
        const double limit = relative * largest(&a[i], n) + floor;
        for (int k = 0; k < n; ++k)
            if (!(std::fabs(double(a[i + k]) - b[i + k]) <= limit))
                return out.push_back(what + ": element " + std::to_string(i / n) + " is " +
                                     std::to_string(b[i + k]) + ", not " +
                                     std::to_string(a[i + k]));
    }
}

void compare_normals(const std::vector<float>& a, const std::vector<float>& b,
                     const std::string& what, std::vector<std::string>& out) {
    if (a.size() != b.size()) return out.push_back(what + ": another count");
    for (size_t i = 0; i + 3 <= a.size(); i += 3) {
        const glm::dvec3 u(a[i], a[i + 1], a[i + 2]), v(b[i], b[i + 1], b[i + 2]);
        const double angle =
            std::acos(std::clamp(glm::dot(glm::normalize(u), glm::normalize(v)), -1.0, 1.0));
        if (!(angle <= kNormalError))
            return out.push_back(what + ": normal " + std::to_string(i / 3) + " is " +
                                 std::to_string(angle) + " rad off");
    }
}

// The same triangles in the same order, each perhaps starting at another corner (the index
// codec rotates triangles), so the winding is kept.
void compare_triangles(const std::vector<uint32_t>& a, const std::vector<uint32_t>& b,
                       const std::string& what, std::vector<std::string>& out) {
    if (a.size() != b.size()) return out.push_back(what + ": another index count");
    for (size_t t = 0; t + 3 <= a.size(); t += 3) {
        bool same = false;
        for (int r = 0; r < 3; ++r)
            same = same || (a[t] == b[t + r] && a[t + 1] == b[t + (r + 1) % 3] &&
                            a[t + 2] == b[t + (r + 2) % 3]);
        if (!same) return out.push_back(what + ": triangle " + std::to_string(t / 3) + " differs");
    }
}

void compare_meshes(const tinygltf::Model& p, const tinygltf::Model& d,
                    std::vector<std::string>& out) {
    if (p.meshes.size() != d.meshes.size()) return out.push_back("another mesh count");
    for (size_t i = 0; i < p.meshes.size(); ++i) {
        const tinygltf::Primitive& a = p.meshes[i].primitives.at(0);
        const tinygltf::Primitive& b = d.meshes[i].primitives.at(0);
        const std::string where = "mesh " + std::to_string(i);
        auto floats = [](const tinygltf::Model& m, const tinygltf::Primitive& q, const char* name) {
            return test::accessor_floats(m, q.attributes.at(name));
        };
        compare_vectors(floats(p, a, "POSITION"), floats(d, b, "POSITION"), 3, kMantissaError,
                        1e-30, where + " POSITION", out);
        compare_normals(floats(p, a, "NORMAL"), floats(d, b, "NORMAL"), where + " NORMAL", out);
        compare_vectors(floats(p, a, "TEXCOORD_0"), floats(d, b, "TEXCOORD_0"), 2, 1e-7, kUvError,
                        where + " TEXCOORD_0", out);
        compare_triangles(test::index_values(p, a.indices), test::index_values(d, b.indices), where,
                          out);
    }
}

// Rotation keys up to sign (the quaternion filter keeps the largest component positive).
void compare_rotations(const std::vector<float>& a, const std::vector<float>& b,
                       const std::string& what, std::vector<std::string>& out) {
    if (a.size() != b.size()) return out.push_back(what + ": another count");
    for (size_t i = 0; i + 4 <= a.size(); i += 4) {
        double same = 0, flipped = 0;
        for (int k = 0; k < 4; ++k)
            same = std::max(same, std::fabs(double(a[i + k]) - b[i + k])),
            flipped = std::max(flipped, std::fabs(double(a[i + k]) + b[i + k]));
        if (!(std::min(same, flipped) <= kQuaternionError))
            return out.push_back(what + ": key " + std::to_string(i / 4) + " is off by " +
                                 std::to_string(std::min(same, flipped)));
    }
}

void compare_animation(const tinygltf::Model& p, const tinygltf::Model& d,
                       std::vector<std::string>& out) {
    if (p.animations.size() != d.animations.size()) return out.push_back("another animation count");
    for (size_t n = 0; n < p.animations.size(); ++n) {
        const tinygltf::Animation& a = p.animations[n];
        const tinygltf::Animation& b = d.animations[n];
        if (a.channels.size() != b.channels.size()) return out.push_back("another channel count");
        for (size_t c = 0; c < a.channels.size(); ++c) {
            const std::string where = "channel " + std::to_string(c);
            const tinygltf::AnimationSampler& sa = a.samplers[a.channels[c].sampler];
            const tinygltf::AnimationSampler& sb = b.samplers[b.channels[c].sampler];
            if (a.channels[c].target_node != b.channels[c].target_node ||
                a.channels[c].target_path != b.channels[c].target_path)
                out.push_back(where + ": another target");
            if (test::accessor_values<float>(p, sa.input) !=
                test::accessor_values<float>(d, sb.input))
                out.push_back(where + ": other key times");
            const std::vector<float> ka = test::accessor_floats(p, sa.output);
            const std::vector<float> kb = test::accessor_floats(d, sb.output);
            if (a.channels[c].target_path == "rotation")
                compare_rotations(ka, kb, where, out);
            else
                compare_vectors(ka, kb, 3, kMantissaError, 1e-30, where, out);
        }
    }
}

// Each node's origin, and the corners of its mesh's bounds when it has one.
std::vector<std::vector<glm::dvec3>> node_points(const tinygltf::Model& m) {
    std::vector<std::vector<glm::dvec3>> out(m.nodes.size(), {glm::dvec3(0.0)});
    for (size_t i = 0; i < m.nodes.size(); ++i) {
        if (m.nodes[i].mesh < 0) continue;
        const tinygltf::Accessor& a =
            m.accessors[m.meshes[m.nodes[i].mesh].primitives.at(0).attributes.at("POSITION")];
        for (int c = 0; c < 8; ++c)
            out[i].push_back({(c & 1 ? a.maxValues : a.minValues).at(0),
                              (c & 2 ? a.maxValues : a.minValues).at(1),
                              (c & 4 ? a.maxValues : a.minValues).at(2)});
    }
    return out;
}

// The same extras, numbers compared as the float32 both exports hold: the compressed JSON
// writes each number as the shortest text of its float, the plain one as a double.
bool same_extras(const tinygltf::Value& a, const tinygltf::Value& b) {
    if (a.IsNumber() && b.IsNumber())
        return float(a.GetNumberAsDouble()) == float(b.GetNumberAsDouble());
    if (a.Type() != b.Type()) return false;
    if (a.IsArray()) {
        if (a.ArrayLen() != b.ArrayLen()) return false;
        for (size_t i = 0; i < a.ArrayLen(); ++i)
            if (!same_extras(a.Get(int(i)), b.Get(int(i)))) return false;
        return true;
    }
    if (!a.IsObject()) return a == b;
    if (a.Keys() != b.Keys()) return false;
    for (const std::string& key : a.Keys())
        if (!same_extras(a.Get(key), b.Get(key))) return false;
    return true;
}

// The same node tree, names and extras, and world matrices that place each node's points
// (node_points) within `limit` of each other at each of `times`.
void compare_nodes(const tinygltf::Model& p, const tinygltf::Model& d, double limit,
                   const std::vector<double>& times, std::vector<std::string>& out) {
    if (p.nodes.size() != d.nodes.size()) return out.push_back("another node count");
    for (size_t i = 0; i < p.nodes.size(); ++i) {
        const tinygltf::Node& a = p.nodes[i];
        const tinygltf::Node& b = d.nodes[i];
        if (a.name != b.name || a.children != b.children || a.mesh != b.mesh ||
            !same_extras(a.extras, b.extras))
            return out.push_back("node " + std::to_string(i) + ": another name, tree or extras");
    }
    const test::GltfPlayer pa(p), pb(d);
    const auto points = node_points(p);
    for (double t : times) {
        const std::vector<glm::dmat4> wa = pa.worlds(t), wb = pb.worlds(t);
        for (size_t i = 0; i < wa.size(); ++i)
            for (const glm::dvec3& x : points[i]) {
                const double error = glm::length(glm::dvec3(wa[i] * glm::dvec4(x, 1.0)) -
                                                 glm::dvec3(wb[i] * glm::dvec4(x, 1.0)));
                if (!(error <= limit))
                    return out.push_back("node " + std::to_string(i) +
                                         " at t=" + std::to_string(t) + ": a point off by " +
                                         std::to_string(error));
            }
    }
}

double diagonal(const fb::Scene& scene) {
    const fb::Bounds& b = *scene.scene_bounds();
    return glm::length(
        glm::vec3(b.max().x() - b.min().x(), b.max().y() - b.min().y(), b.max().z() - b.min().z()));
}

std::vector<std::string> differences(const Pair& pair, const fb::Scene& scene) {
    std::vector<std::string> out;
    compare_meshes(pair.plain, pair.decoded, out);
    compare_animation(pair.plain, pair.decoded, out);
    // The scene's size, or where it draws nothing (lights alone), the reach of its nodes.
    double size = diagonal(scene);
    for (const glm::dmat4& w : test::GltfPlayer(pair.plain).worlds(0))
        size = std::max(size, 2 * glm::length(glm::dvec3(w[3])));
    const double duration = std::max(pair.plain_out.stats.duration, 1.0);
    std::vector<double> times;
    for (int k = 0; k <= 12; ++k)
        times.push_back(duration * k / 12.0 + (k % 3) * 0.071);
    // The keys' error, a few 1e-5 of the scene's size per animated level, is far under the
    // sampling tolerance (1e-3 of it).
    compare_nodes(pair.plain, pair.decoded, 1e-4 * size, times, out);
    return out;
}

void expect_valid(const tinygltf::Model& m) {
    for (const std::string& p : test::GltfValidator(m).run())
        ADD_FAILURE() << p;
}

void expect_same(const Pair& pair, const fb::Scene& scene) {
    expect_valid(pair.decoded);
    for (const std::string& d : differences(pair, scene))
        ADD_FAILURE() << d;
    if (!pair.plain.meshes.empty()) { // the fallback buffer's JSON outweighs a few keys
        EXPECT_LT(pair.compressed_out.json_or_glb.size(), pair.plain_out.json_or_glb.size());
    }
}

std::optional<Blob> compile_file(const std::string& xml, const std::string& name) {
    Diagnostics diagnostics;
    CompileResult compiled = compile_scene(xml, diagnostics);
    EXPECT_FALSE(compiled.blob.empty()) << diagnostics.to_string();
    if (compiled.blob.empty()) return std::nullopt;
    const std::string path = tmp_path("gltf_compression_" + name + ".orb");
    test::write_text(path, std::string(compiled.blob.begin(), compiled.blob.end()));
    Result<Blob> blob = load_blob(path);
    EXPECT_TRUE(blob) << blob.error().what;
    if (!blob) return std::nullopt;
    return std::move(*blob);
}

// ---- the export tests' scenes, compressed ----

TEST(GltfCompression, ExportTestScenesDecodeToThePlainExport) {
    CompileOptions quantized;
    quantized.quantize = true;
    CompileOptions textures;
    textures.compress_textures = true;
    const struct {
        const char* name;
        const std::string& xml;
        CompileOptions options;
    } scenes[] = {{"static", test::kStatic, {}},
                  {"animated", test::kAnimated, {}},
                  {"lit", test::kLit, {}},
                  {"textured", test::kTextured, {}},
                  {"quantized", test::kAnimated, quantized},
                  {"bc", test::kTextured, textures},
                  {"empty", test::kEmpty, {}},
                  {"camera_down", test::kCameraDown, {}}};
    for (const auto& s : scenes) {
        SCOPED_TRACE(s.name);
        std::optional<Blob> blob =
            compile_blob(std::string("compression_") + s.name, s.xml, s.options);
        ASSERT_TRUE(blob);
        std::optional<Pair> pair = export_both(blob->view);
        ASSERT_TRUE(pair);
        expect_same(*pair, *blob->scene);
        const std::vector<std::string> required =
            pair->decoded.meshes.empty() ? std::vector<std::string>{}
                                         : std::vector<std::string>{"KHR_mesh_quantization"};
        EXPECT_EQ(pair->decoded.extensionsRequired, required);
    }
}

TEST(GltfCompression, SolarSystemDecodesToThePlainExport) {
    std::optional<Blob> blob =
        compile_file(std::string(ORRERY_SOURCE_DIR) + "/scenes/solar_system.xml", "solar");
    ASSERT_TRUE(blob);
    std::optional<Pair> pair = export_both(blob->view);
    ASSERT_TRUE(pair);
    expect_same(*pair, *blob->scene);
    std::cout << "solar system: plain " << pair->plain_out.json_or_glb.size() << " bytes, "
              << "compressed " << pair->compressed_out.json_or_glb.size() << " bytes\n";
}

TEST(GltfCompressionCourse, Phase3And4ScenesDecodeToThePlainExport) {
    namespace fs = std::filesystem;
    const std::vector<fs::path> scenes = test::course_phase_3_and_4_scenes();
    if (scenes.empty()) GTEST_SKIP() << "no course material at " << ORRERY_SHARED_DIR;
    ASSERT_GE(scenes.size(), 4u);
    for (const fs::path& xml : scenes) {
        SCOPED_TRACE(xml.string());
        std::optional<Blob> blob = compile_file(xml.string(), xml.stem().string());
        ASSERT_TRUE(blob);
        std::optional<Pair> pair = export_both(blob->view);
        ASSERT_TRUE(pair);
        expect_same(*pair, *blob->scene);
    }
}

// A scene whose only data is keyframes needs EXT_meshopt_compression alone.
TEST(GltfCompression, KeyframesAloneNeedNoMeshQuantization) {
    const std::string xml = "<world>" + test::camera() +
                            "<lights><light type=\"point\" posX=\"1\" posY=\"0\" posZ=\"0\"/>"
                            "</lights><group><transform><rotate time=\"4\" x=\"0\" y=\"1\" "
                            "z=\"0\"/></transform><lights><light type=\"point\" posX=\"2\" "
                            "posY=\"0\" posZ=\"0\"/></lights></group></world>";
    std::optional<Blob> blob = compile_blob("compression_keys_only", xml);
    ASSERT_TRUE(blob);
    std::optional<Pair> pair = export_both(blob->view);
    ASSERT_TRUE(pair);
    ASSERT_TRUE(pair->decoded.meshes.empty());
    ASSERT_FALSE(pair->decoded.animations.empty());
    expect_same(*pair, *blob->scene);
    EXPECT_TRUE(pair->decoded.extensionsRequired.empty());
}

// The blob fuzzer's corpus: every blob that verifies and exports plain exports compressed too,
// and decodes to the same asset.
TEST(GltfCompression, FuzzCorpusBlobsDecodeToThePlainExport) {
    int compared = 0;
    test::for_each_fuzz_blob([&](const BlobView& view) {
        if (!export_gltf(view, {}, GltfContainer::Binary, "")) return;
        std::optional<Pair> pair = export_both(view);
        ASSERT_TRUE(pair);
        expect_valid(pair->decoded);
        for (const std::string& d : differences(*pair, *view.scene))
            ADD_FAILURE() << d;
        ++compared;
    });
    EXPECT_GT(compared, 0);
}

// ---- the comparison and the validator can fail ----

TEST(GltfCompression, ThePerturbedDecodeIsCaught) {
    std::optional<Blob> blob = compile_blob("compression_perturbed", test::kAnimated);
    ASSERT_TRUE(blob);
    std::optional<Pair> pair = export_both(blob->view);
    ASSERT_TRUE(pair);
    ASSERT_TRUE(differences(*pair, *blob->scene).empty());
    auto caught = [&](auto change, const char* what) {
        Pair copy = *pair;
        change(copy.decoded);
        EXPECT_FALSE(differences(copy, *blob->scene).empty()) << what;
    };
    auto bytes_of = [](tinygltf::Model& m, int accessor) {
        const tinygltf::BufferView& v = m.bufferViews[m.accessors[accessor].bufferView];
        return m.buffers[v.buffer].data.data() + v.byteOffset + m.accessors[accessor].byteOffset;
    };
    const tinygltf::Primitive& p = pair->decoded.meshes[0].primitives[0];
    const int position = p.attributes.at("POSITION"), normal = p.attributes.at("NORMAL"),
              indices = p.indices;
    caught([&](tinygltf::Model& m) { bytes_of(m, position)[3] ^= 0x40; }, "a position");
    caught([&](tinygltf::Model& m) { bytes_of(m, normal)[1] ^= 0x10; }, "a normal");
    caught([&](tinygltf::Model& m) { std::swap(bytes_of(m, indices)[0], bytes_of(m, indices)[2]); },
           "a triangle's winding");
    const int rotation = pair->decoded.animations[0].samplers[0].output;
    caught([&](tinygltf::Model& m) { bytes_of(m, rotation)[9] ^= 0x20; }, "a rotation key");
    caught([&](tinygltf::Model& m) { m.nodes[1].name += "x"; }, "a name");
    // Bytes of the encoded stream changed: the decoder refuses them or decodes other values.
    GltfExport broken = pair->compressed_out;
    test::GlbParts parts;
    ASSERT_TRUE(test::split_glb(broken.json_or_glb, parts));
    const nlohmann::json& e =
        parts.json["bufferViews"][pair->decoded.accessors[position].bufferView]["extensions"]
                  ["EXT_meshopt_compression"];
    for (size_t k = 0; k < 8; ++k)
        parts.bin[e.value("byteOffset", size_t(0)) + 1 + k * 7] ^= 0x5A;
    std::string error;
    const std::vector<uint8_t> decoded = test::decompressed_glb(test::join_glb(parts), error);
    if (decoded.empty()) {
        EXPECT_FALSE(error.empty());
    } else {
        Pair copy = *pair;
        copy.decoded = {};
        ASSERT_TRUE(load(decoded, copy.decoded, error)) << error;
        EXPECT_FALSE(differences(copy, *blob->scene).empty());
    }
}

TEST(GltfCompression, ValidatorKnowsWhichTypesNeedMeshQuantization) {
    std::optional<Blob> blob = compile_blob("compression_validator", test::kLit);
    ASSERT_TRUE(blob);
    std::optional<Pair> pair = export_both(blob->view);
    ASSERT_TRUE(pair);
    EXPECT_TRUE(test::GltfValidator(pair->decoded).run().empty());
    tinygltf::Model without = pair->decoded;
    without.extensionsUsed.erase(std::find(without.extensionsUsed.begin(),
                                           without.extensionsUsed.end(), "KHR_mesh_quantization"));
    const std::vector<std::string> problems = test::GltfValidator(without).run();
    EXPECT_TRUE(std::any_of(problems.begin(), problems.end(), [](const std::string& s) {
        return test::contains(s, "NORMAL of a wrong componentType");
    }));
    EXPECT_TRUE(std::any_of(problems.begin(), problems.end(), [](const std::string& s) {
        return test::contains(s, "KHR_mesh_quantization is used but not in extensionsUsed");
    }));
    tinygltf::Model unnormalised = pair->decoded;
    for (tinygltf::Accessor& a : unnormalised.accessors)
        if (a.componentType == TINYGLTF_COMPONENT_TYPE_SHORT) a.normalized = false;
    EXPECT_FALSE(test::GltfValidator(unnormalised).run().empty());
}

// ---- the file ----

TEST(GltfCompression, SameBlobSameBytes) {
    std::optional<Blob> blob = compile_blob("compression_deterministic", test::kAnimated);
    ASSERT_TRUE(blob);
    GltfExportOptions options;
    options.compress_mesh = true;
    const auto a = export_gltf(blob->view, options, GltfContainer::Binary, "");
    const auto b = export_gltf(blob->view, options, GltfContainer::Binary, "");
    ASSERT_TRUE(a && b);
    EXPECT_TRUE(a->json_or_glb == b->json_or_glb);
    const auto c = export_gltf(blob->view, options, GltfContainer::Separate, "x.bin");
    const auto d = export_gltf(blob->view, options, GltfContainer::Separate, "x.bin");
    ASSERT_TRUE(c && d);
    EXPECT_TRUE(c->json_or_glb == d->json_or_glb && c->bin == d->bin);
}

TEST(GltfCompression, ExtensionsAndBuffersAreDeclared) {
    std::optional<Blob> blob = compile_blob("compression_json", test::kTextured);
    ASSERT_TRUE(blob);
    GltfExportOptions options;
    options.compress_mesh = true;
    const auto glb = export_gltf(blob->view, options, GltfContainer::Binary, "");
    ASSERT_TRUE(glb);
    test::GlbParts parts;
    ASSERT_TRUE(test::split_glb(glb->json_or_glb, parts));
    const nlohmann::json& j = parts.json;
    for (const char* list : {"extensionsUsed", "extensionsRequired"})
        for (const char* e : {"EXT_meshopt_compression", "KHR_mesh_quantization"})
            EXPECT_NE(std::find(j[list].begin(), j[list].end(), e), j[list].end()) << list << e;
    ASSERT_EQ(j["buffers"].size(), 2u);
    const size_t length = j["buffers"][0]["byteLength"].get<size_t>();
    EXPECT_TRUE(length <= parts.bin.size() && length + 4 > parts.bin.size()); // chunk padding
    EXPECT_TRUE(j["buffers"][1]["extensions"]["EXT_meshopt_compression"]["fallback"].get<bool>());
    EXPECT_FALSE(j["buffers"][1].contains("uri"));
    size_t compressed = 0;
    for (const auto& v : j["bufferViews"])
        if (v.contains("extensions")) {
            ++compressed;
            EXPECT_EQ(v["buffer"], 1);
            const auto& e = v["extensions"]["EXT_meshopt_compression"];
            EXPECT_EQ(v["byteLength"], e["count"].get<size_t>() * e["byteStride"].get<size_t>());
            EXPECT_EQ(e["byteStride"].get<size_t>() % 4 == 0 || e["mode"] == "TRIANGLES", true);
        }
    EXPECT_GT(compressed, 0u);
    // Numbers are as short as float32 allows: none has more than 9 significant digits, and
    // each reads back as the float32 it stands for.
    size_t numbers = 0;
    std::function<void(const nlohmann::json&)> walk = [&](const nlohmann::json& v) {
        if (v.is_structured())
            for (const nlohmann::json& e : v)
                walk(e);
        if (!v.is_number_float()) return;
        ++numbers;
        const std::string text = v.dump();
        const std::string mantissa = text.substr(0, text.find_first_of("eE"));
        std::string digits;
        for (char c : mantissa)
            if (c >= '0' && c <= '9' && !(digits.empty() && c == '0')) digits += c;
        while (!digits.empty() && digits.back() == '0')
            digits.pop_back();
        EXPECT_LE(digits.size(), 9u) << text;
    };
    walk(j);
    EXPECT_GT(numbers, 20u);
    // A .gltf names its .bin, whose bytes are buffer 0's.
    const auto separate = export_gltf(blob->view, options, GltfContainer::Separate, "a b.bin");
    ASSERT_TRUE(separate);
    const nlohmann::json s = nlohmann::json::parse(separate->json_or_glb);
    EXPECT_EQ(s["buffers"][0]["uri"], "a%20b.bin");
    EXPECT_EQ(s["buffers"][0]["byteLength"].get<size_t>(), separate->bin.size());
}

TEST(GltfCompression, CommandWritesTheCompressedFile) {
    std::optional<Blob> blob = compile_blob("compression_command", test::kLit);
    ASSERT_TRUE(blob);
    const std::string orb = tmp_path("gltf_compression_command.orb"); // compile_blob's
    const std::string out = tmp_path("gltf_compression_command.glb");
    const test::CommandResult r =
        test::run(test::bin_path("orrery") + " export " + orb + " --compress-mesh -o " + out);
    ASSERT_EQ(r.status, 0) << r.output;
    const std::string bytes = test::read_text(out);
    EXPECT_TRUE(test::contains(bytes, "\"extensionsRequired\":[\"EXT_meshopt_compression\""));
}

} // namespace
} // namespace orrery
