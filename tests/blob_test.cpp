// The blob: compile_scene's output read back through the runtime's loader, and the loader's
// refusal of blobs that are truncated, corrupted or inconsistent.
#include "blob/blob.h"
#include "blob_layout.h"
#include "compile.h"
#include "model_files/model_file.h"
#include "tessellate/primitives.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <random>
#include <string>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace orrery {
namespace {

namespace fs = std::filesystem;
using test::contains;
using test::read_text;
using test::tmp_path;
using test::write_text;

// "Suite_Name" of the running test, for files no other test uses.
std::string test_name() {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    return std::string(info->test_suite_name()) + "_" + info->name();
}

// A fresh directory under the test tmp folder, for one test's scene and models.
std::string fresh_dir(const std::string& name) {
    const std::string dir = tmp_path("blob_" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

struct Compiled {
    CompileResult result;
    Diagnostics diagnostics;
    std::string blob_path;
};

// Writes `xml` as scene.xml in `dir`, compiles it and writes the blob beside it.
Compiled compile_text(const std::string& dir, const std::string& xml) {
    Compiled c;
    const std::string scene = dir + "/scene.xml";
    write_text(scene, xml);
    c.result = compile_scene(scene, c.diagnostics);
    c.blob_path = dir + "/scene.orb";
    write_text(c.blob_path, std::string(c.result.blob.begin(), c.result.blob.end()));
    return c;
}

using test::AlignedBytes;

// verify_blob's error, or "" for a blob it accepts.
std::string error_of(const Result<void>& verified) {
    return verified ? "" : verified.error().what;
}

std::string verify(const std::vector<uint8_t>& bytes) {
    AlignedBytes aligned(bytes);
    return error_of(verify_blob(aligned.data(), aligned.size()));
}

// The parts of a compiled blob (its bytes must outlive the view), failing the test if it does
// not verify.
BlobView view_of(const std::vector<uint8_t>& bytes) {
    Result<BlobView> view = view_blob(bytes.data(), bytes.size());
    EXPECT_TRUE(view) << view.error().what;
    return view ? *view : BlobView{};
}

// What `fn` returned, run in a child process so that a crash fails one check instead of ending
// the whole test program; `crashed` says the child died (`signal` names how).
struct Isolated {
    bool crashed = false;
    int signal = 0;
    std::string result;
};

Isolated run_isolated(const std::function<std::string()>& fn) {
    Isolated out;
    int fds[2];
    if (pipe(fds) != 0) {
        out.crashed = true;
        return out;
    }
    std::fflush(nullptr);
    const pid_t pid = fork();
    if (pid == 0) {
        close(fds[0]);
        const std::string result = fn();
        size_t written = 0;
        while (written < result.size()) {
            const ssize_t n = write(fds[1], result.data() + written, result.size() - written);
            if (n <= 0) break;
            written += static_cast<size_t>(n);
        }
        _exit(0);
    }
    close(fds[1]);
    char buffer[4096];
    ssize_t n;
    while ((n = read(fds[0], buffer, sizeof buffer)) > 0)
        out.result.append(buffer, n);
    close(fds[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    out.crashed = !WIFEXITED(status) || WEXITSTATUS(status) != 0;
    out.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
    return out;
}

// verify_blob's answer, or a failure of the calling test if it crashed.
std::string verify_isolated(const std::vector<uint8_t>& bytes, const std::string& what) {
    const Isolated r = run_isolated([&] { return verify(bytes); });
    EXPECT_FALSE(r.crashed) << "verify_blob crashed (signal " << r.signal << ") on " << what;
    return r.crashed ? "crashed" : r.result;
}

std::string load_error(const std::string& path) {
    Result<Blob> blob = load_blob(path);
    EXPECT_FALSE(blob) << path << " loaded";
    if (blob) return "";
    EXPECT_FALSE(blob.error().what.empty()) << path;
    return blob.error().what;
}

void write_bytes(const std::string& path, const std::vector<uint8_t>& bytes, size_t length) {
    write_text(path, std::string(bytes.begin(), bytes.begin() + length));
}

// One vertex as its eight floats, as the blob stores it.
using VertexKey = std::array<float, 8>;

VertexKey key_of(const Vertex& v) {
    return {v.position.x, v.position.y, v.position.z, v.normal.x,
            v.normal.y,   v.normal.z,   v.uv.x,       v.uv.y};
}

VertexKey key_of(const fb::Vertex& v) {
    return {v.position().x(), v.position().y(), v.position().z(), v.normal().x(),
            v.normal().y(),   v.normal().z(),   v.uv()->Get(0),   v.uv()->Get(1)};
}

// The triangles as vertex triples, each turned to start at its smallest corner (keeping its
// winding), sorted: equal for meshes that draw the same triangles in any order.
using Triangle = std::array<VertexKey, 3>;

Triangle canonical(Triangle t) {
    const size_t first = static_cast<size_t>(std::min_element(t.begin(), t.end()) - t.begin());
    std::rotate(t.begin(), t.begin() + first, t.end());
    return t;
}

std::vector<Triangle> triangles_of(const Mesh& mesh) {
    std::vector<Triangle> out;
    for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3)
        out.push_back(canonical({key_of(mesh.vertices[mesh.indices[i]]),
                                 key_of(mesh.vertices[mesh.indices[i + 1]]),
                                 key_of(mesh.vertices[mesh.indices[i + 2]])}));
    std::sort(out.begin(), out.end());
    return out;
}

// A Float32 mesh's triangles, from a verified blob's sections.
std::vector<Triangle> triangles_of(const BlobView& v, const fb::Mesh& m) {
    std::vector<Triangle> out;
    auto vertex = [&](uint32_t k) {
        return key_of(v.vertices[m.base_vertex() + v.indices[m.first_index() + k]]);
    };
    for (uint32_t k = 0; k + 2 < m.index_count(); k += 3)
        out.push_back(canonical({vertex(k), vertex(k + 1), vertex(k + 2)}));
    std::sort(out.begin(), out.end());
    return out;
}

glm::vec3 vec(const fb::Vec3& v) {
    return {v.x(), v.y(), v.z()};
}

void expect_bounds_near(const fb::Bounds& b, glm::vec3 min, glm::vec3 max, const char* what) {
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(vec(b.min())[i], min[i], 1e-5f) << what << " min[" << i << "]";
        EXPECT_NEAR(vec(b.max())[i], max[i], 1e-5f) << what << " max[" << i << "]";
    }
}

constexpr uint32_t kVersion = static_cast<uint32_t>(fb::FormatVersion::Current);

const char* kScene = R"(<world>
    <window width="640" height="480" />
    <camera><position x="5" y="5" z="5" /><lookAt x="0" y="0" z="0" /></camera>
    <group>
        <transform><translate x="3" y="0" z="-1" /></transform>
        <models>
            <model file="sphere_1_10_10.3d" />
            <model file="box_2_3.3d" />
        </models>
        <group>
            <transform><scale x="2" y="2" z="2" /></transform>
            <models><model file="cone_1_2_4_3.3d" /></models>
        </group>
    </group>
</world>
)";

// ---- compile and load -----------------------------------------------------------------------

class CompiledBlob : public ::testing::Test {
  protected:
    void SetUp() override {
        compiled_ = compile_text(fresh_dir(test_name()), kScene);
        ASSERT_FALSE(compiled_.diagnostics.has_errors()) << compiled_.diagnostics.to_string();
        ASSERT_FALSE(compiled_.result.blob.empty());
        Result<Blob> blob = load_blob(compiled_.blob_path);
        ASSERT_TRUE(blob) << blob.error().what;
        blob_ = std::move(*blob);
        scene_ = blob_->scene;
    }

    Compiled compiled_;
    std::optional<Blob> blob_;
    const fb::Scene* scene_ = nullptr;
};

TEST_F(CompiledBlob, Header) {
    EXPECT_EQ(scene_->format_version(), kVersion);
    ASSERT_TRUE(scene_->generator());
    EXPECT_EQ(scene_->generator()->str().rfind("orreryc ", 0), 0u) << scene_->generator()->str();
    EXPECT_EQ(scene_->window()->width(), 640u);
    EXPECT_EQ(scene_->window()->height(), 480u);
    EXPECT_EQ(vec(scene_->camera()->position()), glm::vec3(5.0f));
    EXPECT_EQ(vec(scene_->camera()->look_at()), glm::vec3(0.0f));
    EXPECT_EQ(vec(scene_->camera()->up()), glm::vec3(0.0f, 1.0f, 0.0f));
    EXPECT_EQ(scene_->camera()->fov_y_degrees(), 60.0f);
    EXPECT_EQ(scene_->camera()->near(), 1.0f);
    EXPECT_EQ(scene_->camera()->far(), 1000.0f);
    ASSERT_EQ(scene_->materials()->size(), 1u);
    EXPECT_EQ(scene_->materials()->Get(0)->texture(), -1);
}

TEST_F(CompiledBlob, Meshes) {
    const auto& meshes = *scene_->meshes();
    ASSERT_EQ(meshes.size(), 3u);
    // In the order the models first name them: sphere, box, cone.
    const Mesh expected[] = {make_sphere(1.0f, 10, 10), make_box(2.0f, 3),
                             make_cone(1.0f, 2.0f, 4, 3)};
    const uint32_t vertex_counts[] = {2 * 10 + 11 * 9, 6 * 16, 1 + 4 + 5 * 3 + 4};
    const uint32_t triangle_counts[] = {2 * 10 * 9, 12 * 9, 2 * 4 * 3};
    uint32_t first_index = 0, base_vertex = 0;
    for (uint32_t i = 0; i < 3; ++i) {
        const fb::Mesh& m = *meshes.Get(i);
        EXPECT_EQ(m.vertex_count(), vertex_counts[i]) << "mesh " << i;
        EXPECT_EQ(m.index_count(), 3 * triangle_counts[i]) << "mesh " << i;
        EXPECT_EQ(m.first_index(), first_index) << "mesh " << i;
        EXPECT_EQ(m.base_vertex(), base_vertex) << "mesh " << i;
        first_index += m.index_count();
        base_vertex += m.vertex_count();
        // The same triangles as the tessellation, whatever order the packer chose.
        EXPECT_TRUE(triangles_of(blob_->view, m) == triangles_of(expected[i])) << "mesh " << i;
        EXPECT_EQ(m.format(), fb::VertexFormat::Float32) << "mesh " << i;
        ASSERT_EQ(m.chunk_count(), 1u) << "mesh " << i;
        const fb::MeshChunk& chunk = *scene_->mesh_chunks()->Get(m.first_chunk());
        EXPECT_EQ(chunk.first_index(), m.first_index()) << "mesh " << i;
        EXPECT_EQ(chunk.index_count(), m.index_count()) << "mesh " << i;
        EXPECT_EQ(chunk.base_vertex(), m.base_vertex()) << "mesh " << i;
        EXPECT_EQ(chunk.vertex_count(), m.vertex_count()) << "mesh " << i;
    }
    EXPECT_EQ(blob_->view.indices.size, first_index);
    EXPECT_EQ(blob_->view.vertices.size, base_vertex);
    EXPECT_EQ(blob_->view.quantized_vertices.size, 0u);
    EXPECT_EQ(blob_->view.indices16.size, 0u);
    // Bounds of the positions, in model space.
    for (uint32_t i = 0; i < 3; ++i) {
        const Bounds b = mesh_bounds(expected[i]);
        EXPECT_EQ(vec(meshes.Get(i)->bounds().min()), b.min) << "mesh " << i;
        EXPECT_EQ(vec(meshes.Get(i)->bounds().max()), b.max) << "mesh " << i;
    }
    expect_bounds_near(meshes.Get(1)->bounds(), glm::vec3(-1.0f), glm::vec3(1.0f), "box");
    expect_bounds_near(meshes.Get(2)->bounds(), {-1, 0, -1}, {1, 2, 1}, "cone");
    EXPECT_EQ(meshes.Get(0)->bounds().min().y(), -1.0f);
    EXPECT_EQ(meshes.Get(0)->bounds().max().y(), 1.0f);
}

TEST_F(CompiledBlob, MatchesCompiledScene) {
    const CompiledScene& s = compiled_.result.scene;
    const BlobView& v = blob_->view;
    const PackedGeometry& g = s.geometry;
    ASSERT_EQ(v.vertices.size, g.vertex_count);
    ASSERT_EQ(v.indices.size, g.index_count);
    ASSERT_EQ(g.float_meshes.size(), g.meshes.size());
    uint64_t vertices = 0, indices = 0;
    for (size_t m = 0; m < g.meshes.size(); ++m) {
        const MeshRange& range = g.meshes[m];
        const Mesh mesh = drawn_mesh(g.float_meshes[m]);
        ASSERT_EQ(range.vertex_count, mesh.vertices.size()) << "mesh " << m;
        ASSERT_EQ(range.index_count, mesh.indices.size()) << "mesh " << m;
        for (uint32_t i = 0; i < range.vertex_count; ++i)
            ASSERT_EQ(key_of(v.vertices[range.base_vertex + i]), key_of(mesh.vertices[i]))
                << "mesh " << m << " vertex " << i;
        EXPECT_TRUE(std::equal(mesh.indices.begin(), mesh.indices.end(),
                               v.indices.begin() + range.first_index))
            << "mesh " << m;
        vertices += range.vertex_count;
        indices += range.index_count;
    }
    EXPECT_EQ(vertices, g.vertex_count) << "the ranges cover the arrays";
    EXPECT_EQ(indices, g.index_count);
    EXPECT_EQ(compiled_.result.inputs.size(), 1u); // course names read no files
}

TEST_F(CompiledBlob, Nodes) {
    const auto& nodes = *scene_->nodes();
    ASSERT_EQ(nodes.size(), 2u);
    EXPECT_EQ(nodes.Get(0)->parent(), -1);
    EXPECT_EQ(nodes.Get(0)->source_line(), 4u);
    EXPECT_EQ(nodes.Get(1)->parent(), 0);
    EXPECT_EQ(nodes.Get(1)->source_line(), 10u);
    // Column-major: the translation is in elements 12..14.
    const float translate[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 3, 0, -1, 1};
    const float child[16] = {2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 3, 0, -1, 1};
    for (uint32_t k = 0; k < 16; ++k) {
        EXPECT_EQ(nodes.Get(0)->world().m()->Get(k), translate[k]) << "node 0 m[" << k << "]";
        EXPECT_EQ(nodes.Get(1)->world().m()->Get(k), child[k]) << "node 1 m[" << k << "]";
    }
    // World-space bounds: the sphere and box at (3, 0, -1), the cone scaled by 2 there.
    expect_bounds_near(*scene_->scene_bounds(), {1, -1, -3}, {5, 4, 1}, "scene");
}

TEST_F(CompiledBlob, DrawsCommandsAndBatches) {
    const auto& draws = *scene_->draws();
    const auto& commands = *scene_->commands();
    ASSERT_EQ(draws.size(), 3u);
    ASSERT_EQ(commands.size(), 3u);
    const uint32_t nodes[] = {0, 0, 1}, meshes[] = {0, 1, 2}, lines[] = {7, 8, 12};
    for (uint32_t i = 0; i < 3; ++i) {
        const fb::Draw& d = *draws.Get(i);
        EXPECT_EQ(d.node(), nodes[i]) << "draw " << i;
        EXPECT_EQ(d.mesh(), meshes[i]) << "draw " << i;
        EXPECT_EQ(d.material(), 0u) << "draw " << i;
        EXPECT_EQ(d.source_line(), lines[i]) << "draw " << i;
        const fb::Mesh& m = *scene_->meshes()->Get(d.mesh());
        const fb::DrawCommand& c = *commands.Get(i);
        EXPECT_EQ(c.count(), m.index_count()) << "command " << i;
        EXPECT_EQ(c.first_index(), m.first_index()) << "command " << i;
        EXPECT_EQ(c.base_vertex(), static_cast<int32_t>(m.base_vertex())) << "command " << i;
        EXPECT_EQ(c.instance_count(), 1u) << "command " << i;
        EXPECT_EQ(c.base_instance(), i) << "command " << i;
    }
    const auto& batches = *scene_->batches();
    ASSERT_EQ(batches.size(), 1u);
    EXPECT_EQ(batches.Get(0)->pipeline(), fb::Pipeline::Wireframe);
    EXPECT_EQ(batches.Get(0)->texture(), -1);
    EXPECT_EQ(batches.Get(0)->first_command(), 0u);
    EXPECT_EQ(batches.Get(0)->command_count(), 3u);
}

TEST_F(CompiledBlob, GpuArraysAligned) {
    const uint8_t* base = blob_->file.data();
    auto offset = [&](const void* p) { return static_cast<const uint8_t*>(p) - base; };
    EXPECT_EQ(offset(blob_->view.vertices.data) % 64, 0);
    EXPECT_EQ(offset(blob_->view.indices.data) % 64, 0);
    EXPECT_EQ(offset(blob_->view.texels.data) % 64, 0);
    EXPECT_EQ(offset(scene_->commands()->Data()) % 16, 0);
}

// The file is the size-prefixed FlatBuffer, then the sections from the next 64-byte boundary,
// each where lay_out_sections puts it: the writer and blob_layout.h agree.
TEST_F(CompiledBlob, SectionsFollowTheFlatBuffer) {
    const std::vector<uint8_t>& bytes = compiled_.result.blob;
    uint32_t prefix = 0;
    std::memcpy(&prefix, bytes.data(), 4);
    const uint64_t base = blob_layout::section_base(prefix);
    EXPECT_EQ(base % 64, 0u);
    EXPECT_GE(base, 4u + prefix);
    const uint64_t sizes[] = {scene_->vertices()->size(), scene_->indices()->size(),
                              scene_->quantized_vertices()->size(), scene_->indices16()->size(),
                              scene_->texels()->size()};
    uint64_t offsets[5];
    const uint64_t end = blob_layout::lay_out_sections(sizes, 5, offsets);
    EXPECT_EQ(offsets[0], 0u);
    EXPECT_EQ(scene_->vertices()->offset(), offsets[0]);
    EXPECT_EQ(scene_->indices()->offset(), offsets[1]);
    EXPECT_EQ(scene_->quantized_vertices()->offset(), offsets[2]);
    EXPECT_EQ(scene_->indices16()->offset(), offsets[3]);
    EXPECT_EQ(scene_->texels()->offset(), offsets[4]);
    EXPECT_EQ(bytes.size(), base + end);
    // The padding between the FlatBuffer and the sections is zero.
    for (uint64_t k = 4 + prefix; k < base; ++k)
        ASSERT_EQ(bytes[k], 0) << k;
}

// The alignment holds whatever the sizes before and after the arrays are.
TEST(Blob, GpuArraysAlignedForManyScenes) {
    const std::string dir = fresh_dir("aligned");
    const char* models[] = {"plane_1_1.3d", "box_1_2.3d", "sphere_1_3_2.3d", "cone_1_1_3_1.3d",
                            "sphere_2_5_3.3d"};
    std::string list;
    for (const char* model : models) {
        list += std::string("<model file=\"") + model + "\" />";
        Compiled c =
            compile_text(dir, "<world><group><models>" + list + "</models></group></world>");
        ASSERT_FALSE(c.result.blob.empty()) << c.diagnostics.to_string();
        const BlobView v = view_of(c.result.blob);
        ASSERT_TRUE(v.scene) << list;
        const uint8_t* base = c.result.blob.data();
        auto offset = [&](const void* p) { return static_cast<const uint8_t*>(p) - base; };
        EXPECT_EQ(offset(v.vertices.data) % 64, 0) << list;
        EXPECT_EQ(offset(v.indices.data) % 64, 0) << list;
        EXPECT_EQ(offset(v.scene->commands()->Data()) % 16, 0) << list;
        EXPECT_EQ(verify(c.result.blob), "") << list;
    }
}

// ---- mesh sharing and model files -----------------------------------------------------------

TEST(Blob, IdenticalCourseNamesStoredOnce) {
    const std::string dir = fresh_dir("same_name");
    Compiled c = compile_text(dir, R"(<world>
    <group><models><model file="sphere_1_10_10.3d" /></models></group>
    <group><models><model file="sphere_1_10_10.3d" /></models></group>
</world>)");
    ASSERT_FALSE(c.result.blob.empty()) << c.diagnostics.to_string();
    const fb::Scene* s = fb::GetSizePrefixedScene(c.result.blob.data());
    ASSERT_EQ(s->meshes()->size(), 1u);
    EXPECT_EQ(view_of(c.result.blob).vertices.size, 119u);
    ASSERT_EQ(s->draws()->size(), 2u);
    EXPECT_EQ(s->draws()->Get(0)->mesh(), 0u);
    EXPECT_EQ(s->draws()->Get(1)->mesh(), 0u);
    EXPECT_NE(s->draws()->Get(0)->node(), s->draws()->Get(1)->node());
}

TEST(Blob, EqualParametersSpelledDifferentlyStoredOnce) {
    const std::string dir = fresh_dir("same_shape");
    Compiled c = compile_text(dir, R"(<world><group><models>
    <model file="sphere_1_10_10.3d" />
    <model file="sphere_1.0_10_10.3d" />
    <model file="sphere_1.5_10_10.3d" />
</models></group></world>)");
    ASSERT_FALSE(c.result.blob.empty()) << c.diagnostics.to_string();
    const fb::Scene* s = fb::GetSizePrefixedScene(c.result.blob.data());
    EXPECT_EQ(s->meshes()->size(), 2u); // radius 1 once, radius 1.5 once
    ASSERT_EQ(s->draws()->size(), 3u);
    EXPECT_EQ(s->draws()->Get(0)->mesh(), s->draws()->Get(1)->mesh());
}

TEST(Blob, ReadsModelFileBesideScene) {
    const std::string dir = fresh_dir("model_file");
    const Mesh cone = make_cone(1.0f, 2.0f, 5, 2);
    write_text(dir + "/pointy.3d", format_3d(cone, "a cone"));
    Compiled c = compile_text(dir, R"(<world><group><models>
    <model file="pointy.3d" />
    <model file="./pointy.3d" />
</models></group></world>)");
    ASSERT_FALSE(c.result.blob.empty()) << c.diagnostics.to_string();
    const fb::Scene* s = fb::GetSizePrefixedScene(c.result.blob.data());
    ASSERT_EQ(s->meshes()->size(), 1u); // one file, however it is named
    EXPECT_EQ(s->meshes()->Get(0)->vertex_count(), cone.vertices.size());
    EXPECT_EQ(s->meshes()->Get(0)->index_count(), cone.indices.size());
    EXPECT_EQ(s->draws()->size(), 2u);
    ASSERT_EQ(c.result.inputs.size(), 2u);
    EXPECT_EQ(fs::path(c.result.inputs[1]).filename().string(), "pointy.3d");
    // Up to the normals parse_3d renormalises, the same triangles as the cone.
    EXPECT_EQ(triangles_of(view_of(c.result.blob), *s->meshes()->Get(0)).size(),
              cone.indices.size() / 3);
}

TEST(Blob, FileBesideSceneWinsOverCourseName) {
    const std::string dir = fresh_dir("file_wins");
    write_text(dir + "/box_1_1.3d", format_3d(make_plane(1.0f, 1), "really a plane"));
    Compiled c = compile_text(dir, R"(<world><group><models>
    <model file="box_1_1.3d" />
</models></group></world>)");
    ASSERT_FALSE(c.result.blob.empty()) << c.diagnostics.to_string();
    const fb::Scene* s = fb::GetSizePrefixedScene(c.result.blob.data());
    ASSERT_EQ(s->meshes()->size(), 1u);
    EXPECT_EQ(s->meshes()->Get(0)->vertex_count(), 4u);
    EXPECT_EQ(s->meshes()->Get(0)->index_count(), 6u);
}

TEST(Blob, TwoCompilesAreByteIdentical) {
    const std::string dir = fresh_dir("deterministic");
    Compiled a = compile_text(dir, kScene);
    Compiled b = compile_text(dir, kScene);
    ASSERT_FALSE(a.result.blob.empty()) << a.diagnostics.to_string();
    EXPECT_TRUE(a.result.blob == b.result.blob);
    // A scene with a camera to frame and models from a file, too.
    write_text(dir + "/m.3d", format_3d(make_sphere(1.0f, 7, 5), ""));
    const char* framed = R"(<world><group><models><model file="m.3d" /><model file="box_1_2.3d" />
</models></group></world>)";
    Compiled c = compile_text(dir, framed);
    Compiled d = compile_text(dir, framed);
    ASSERT_FALSE(c.result.blob.empty()) << c.diagnostics.to_string();
    EXPECT_TRUE(c.result.blob == d.result.blob);
    EXPECT_EQ(read_text(c.blob_path), read_text(d.blob_path));
}

TEST(Blob, FailedCompileGivesNoBlob) {
    const std::string dir = fresh_dir("failed");
    Compiled c = compile_text(dir, "<world><group><models><model file=\"nothing.3d\" />"
                                   "</models></group></world>");
    EXPECT_TRUE(c.diagnostics.has_errors());
    EXPECT_TRUE(c.result.blob.empty());
}

// ---- the loader's refusals ------------------------------------------------------------------

class BadBlob : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fresh_dir(test_name());
        Compiled c = compile_text(dir_, kScene);
        ASSERT_FALSE(c.result.blob.empty()) << c.diagnostics.to_string();
        bytes_ = c.result.blob;
        ASSERT_EQ(verify(bytes_), "");
    }
    std::string path(const std::string& name) const { return dir_ + "/" + name; }
    // Offset of `p` (a pointer into a verified copy's scene) in the blob.
    size_t offset_in_blob(const void* p, const uint8_t* base) const {
        return static_cast<size_t>(static_cast<const uint8_t*>(p) - base);
    }

    std::string dir_;
    std::vector<uint8_t> bytes_;
};

TEST_F(BadBlob, Truncated) {
    const size_t n = bytes_.size();
    for (size_t length : {size_t(1), size_t(4), size_t(7), size_t(8), size_t(12), size_t(16),
                          size_t(64), n / 4, n / 2, n - 64, n - 16, n - 4, n - 1}) {
        const std::string file = path("truncated.orb");
        write_bytes(file, bytes_, length);
        const std::string error = load_error(file);
        if (length < 12)
            EXPECT_TRUE(contains(error, "not an Orrery blob")) << length << ": " << error;
        else
            EXPECT_TRUE(contains(error, "truncated or corrupted")) << length << ": " << error;
    }
}

TEST_F(BadBlob, EveryTruncationRejected) {
    for (size_t length = 0; length < bytes_.size(); ++length) {
        const std::vector<uint8_t> prefix(bytes_.begin(), bytes_.begin() + length);
        EXPECT_NE(verify(prefix), "") << "a blob cut to " << length << " bytes verified";
    }
}

TEST_F(BadBlob, HugeRootOffset) {
    std::vector<uint8_t> bad = bytes_;
    const uint32_t huge = 0xFFFFFF00u;
    std::memcpy(bad.data() + 4, &huge, 4); // after the size prefix
    write_bytes(path("root.orb"), bad, bad.size());
    EXPECT_TRUE(contains(load_error(path("root.orb")), "truncated or corrupted"));
    // An offset that stays inside the buffer but points at no table.
    const uint32_t inside = 8;
    std::memcpy(bad.data() + 4, &inside, 4);
    EXPECT_NE(verify(bad), "");
}

TEST_F(BadBlob, SizePrefixPastTheFile) {
    std::vector<uint8_t> bad = bytes_;
    for (uint32_t prefix : {0xFFFFFFF0u, 0x7FFFFFFFu, static_cast<uint32_t>(bad.size())}) {
        std::memcpy(bad.data(), &prefix, 4);
        EXPECT_EQ(verify(bad),
                  "the blob is truncated or corrupted (its FlatBuffer is longer than the file)")
            << prefix;
    }
}

TEST_F(BadBlob, HugeVectorLength) {
    AlignedBytes copy(bytes_);
    const fb::Scene* s = fb::GetSizePrefixedScene(copy.data());
    // A vector's pointer is its 32-bit length, followed by the elements.
    for (const void* vector :
         {static_cast<const void*>(s->meshes()), static_cast<const void*>(s->nodes()),
          static_cast<const void*>(s->commands())}) {
        std::vector<uint8_t> bad = bytes_;
        const uint32_t huge = 0x7FFFFFF0u;
        std::memcpy(bad.data() + offset_in_blob(vector, copy.data()), &huge, 4);
        write_bytes(path("length.orb"), bad, bad.size());
        EXPECT_TRUE(contains(load_error(path("length.orb")), "truncated or corrupted"));
    }
}

TEST_F(BadBlob, NotABlob) {
    write_text(path("scene.txt"), "<world>\n  <group/>\n</world>\n");
    const std::string error = load_error(path("scene.txt"));
    EXPECT_TRUE(contains(error, "not an Orrery blob")) << error;
    EXPECT_TRUE(contains(error, "ORB0")) << error;
}

TEST_F(BadBlob, EmptyFile) {
    write_text(path("empty.orb"), "");
    EXPECT_TRUE(contains(load_error(path("empty.orb")), "the file is empty")) << path("empty.orb");
}

TEST_F(BadBlob, MissingFile) {
    const std::string error = load_error(path("no_such.orb"));
    EXPECT_TRUE(contains(error, "cannot open")) << error;
    EXPECT_TRUE(contains(error, "No such file")) << error;
}

TEST_F(BadBlob, Directory) {
    EXPECT_TRUE(contains(load_error(dir_), "not a regular file"));
}

TEST_F(BadBlob, WrongFormatVersion) {
    AlignedBytes copy(bytes_);
    const fb::Scene* s = fb::GetSizePrefixedScene(copy.data());
    const uint8_t* field =
        reinterpret_cast<const flatbuffers::Table*>(s)->GetAddressOf(fb::Scene::VT_FORMAT_VERSION);
    ASSERT_NE(field, nullptr); // the writer forces defaults, so the field is stored
    std::vector<uint8_t> bad = bytes_;
    const uint32_t version = kVersion + 1;
    std::memcpy(bad.data() + offset_in_blob(field, copy.data()), &version, 4);
    write_bytes(path("version.orb"), bad, bad.size());
    const std::string error = load_error(path("version.orb"));
    EXPECT_TRUE(contains(error, "format version " + std::to_string(kVersion + 1))) << error;
    EXPECT_TRUE(contains(error, "reads version " + std::to_string(kVersion))) << error;
}

TEST_F(BadBlob, RandomByteFlipsNeverCrash) {
    // The loop runs in a child; the round it is on and that round's flips are kept in shared
    // memory, so a crash is reported with what caused it.
    struct Progress {
        int round;
        int flips;
        size_t offset[4];
    };
    void* shared =
        mmap(nullptr, sizeof(Progress), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
    ASSERT_NE(shared, MAP_FAILED);
    Progress* progress = static_cast<Progress*>(shared);
    const std::vector<uint8_t>& original = bytes_;
    const Isolated r = run_isolated([&] {
        std::mt19937 rng(20240601u);
        AlignedBytes copy(original);
        int rejected = 0;
        for (int round = 0; round < 2000; ++round) {
            std::memcpy(copy.data(), original.data(), original.size());
            progress->round = round;
            progress->flips = 1 + static_cast<int>(rng() % 4);
            for (int f = 0; f < progress->flips; ++f) {
                progress->offset[f] = rng() % original.size();
                copy.data()[progress->offset[f]] ^= static_cast<uint8_t>(1 + rng() % 255);
            }
            rejected += !verify_blob(copy.data(), copy.size());
        }
        return std::to_string(rejected);
    });
    if (r.crashed) {
        std::string offsets;
        for (int f = 0; f < progress->flips; ++f)
            offsets += " " + std::to_string(progress->offset[f]);
        ADD_FAILURE() << "verify_blob crashed (signal " << r.signal << ") in round "
                      << progress->round << ", bytes changed at" << offsets;
    } else {
        // Flips in vertex data are harmless; flips in offsets and ranges are caught.
        const int rejected = std::stoi(r.result);
        EXPECT_GT(rejected, 0);
        EXPECT_LT(rejected, 2000);
    }
    munmap(shared, sizeof(Progress));
}

// A FlatBuffers table may leave out any field (an older or foreign writer does): the loader
// must refuse a blob without a section it reads, never read through the missing offset.
TEST_F(BadBlob, EachSectionAbsent) {
    const char* names[] = {
        "format_version",     "generator",    "window",   "camera",   "vertices",      "indices",
        "quantized_vertices", "indices16",    "texels",   "meshes",   "mesh_chunks",   "nodes",
        "materials",          "draws",        "commands", "batches",  "scene_bounds",  "anim_ops",
        "matrices",           "curve_points", "lights",   "textures", "texture_levels"};
    // The root table's vtable (after the size prefix): its size, the table's size, then one
    // offset per field.
    uint32_t root;
    std::memcpy(&root, bytes_.data() + 4, 4);
    root += 4;
    int32_t to_vtable;
    std::memcpy(&to_vtable, bytes_.data() + root, 4);
    const size_t vtable = static_cast<size_t>(static_cast<int64_t>(root) - to_vtable);
    uint16_t vtable_size;
    std::memcpy(&vtable_size, bytes_.data() + vtable, 2);
    const size_t fields = (vtable_size - 4u) / 2;
    ASSERT_GE(fields, 12u);
    for (size_t k = 0; k < fields; ++k) {
        const std::string name = k < std::size(names) ? names[k] : "field " + std::to_string(k);
        std::vector<uint8_t> bad = bytes_;
        const size_t entry = vtable + 4 + 2 * k;
        if (bad[entry] == 0 && bad[entry + 1] == 0) continue; // not written
        bad[entry] = bad[entry + 1] = 0;
        const std::string error = verify_isolated(bad, "a blob without " + name);
        // The tables and sections every blob needs.
        if (k >= 2 && k <= 15) {
            EXPECT_NE(error, "") << "a blob without " << name << " verified";
        }
    }
}

// ---- hand-built blobs -----------------------------------------------------------------------

// The sections of a blob as plain structs, so that a test can change one and build it again.
struct BlobParts {
    uint32_t format_version = kVersion;
    fb::Window window;
    fb::Camera camera;
    fb::Bounds bounds;
    std::vector<fb::Vertex> vertices;
    std::vector<uint32_t> indices;
    std::vector<fb::QuantizedVertex> quantized_vertices;
    std::vector<uint16_t> indices16;
    std::vector<fb::Mesh> meshes;
    std::vector<fb::MeshChunk> mesh_chunks;
    std::vector<fb::Node> nodes;
    std::vector<fb::Material> materials;
    std::vector<fb::Draw> draws;
    std::vector<fb::DrawCommand> commands;
    std::vector<fb::Batch> batches;
    std::vector<fb::AnimOp> anim_ops;
    std::vector<fb::Mat4> matrices;
    std::vector<fb::Vec3> curve_points;
    std::vector<fb::Light> lights;
    std::vector<fb::Texture> textures;
    std::vector<fb::TextureLevel> texture_levels;
    std::vector<uint8_t> texels;
    bool with_indices = true;
    bool with_meshes = true;     // the meshes table
    int pad_before_commands = 0; // 4-byte words between the command list and what precedes it,
                                 // its alignment then not forced
    // Sections as the Scene table states them, replacing where they were laid out (in the
    // order vertices, indices, quantized_vertices, indices16, texels).
    std::optional<fb::Section> section_override[5];
    uint64_t trailing_bytes = 0; // zeros after the last section
    // The skybox table, written only when with_skybox (with_sky_levels: its level vector).
    bool with_skybox = false;
    bool with_sky_levels = true;
    uint32_t sky_face_size = 0;
    uint32_t sky_level_count = 0;
    std::vector<fb::TextureLevel> sky_levels;
    fb::SkyboxLayout sky_layout = fb::SkyboxLayout::Faces;
    fb::TextureFormat sky_format = fb::TextureFormat::RGBA8;
    // The inspector's optional tables, written only when set.
    std::optional<std::vector<std::string>> source_files;
    std::optional<std::vector<uint32_t>> node_files, draw_files;
    std::optional<std::vector<std::string>> node_transforms;
};

// A Float32 mesh drawn in one chunk, chunk 0.
fb::Mesh float_mesh(uint32_t first_index, uint32_t index_count, uint32_t base_vertex,
                    uint32_t vertex_count, const fb::Bounds& bounds) {
    return fb::Mesh(first_index, index_count, base_vertex, vertex_count, bounds,
                    fb::VertexFormat::Float32, 0, 1);
}

template <typename T> std::vector<T> copy_of(const flatbuffers::Vector<const T*>* v) {
    std::vector<T> out;
    for (const T* item : *v)
        out.push_back(*item);
    return out;
}

// The parts of a compiled one-plane scene: 4 vertices, 2 triangles, one node, mesh and draw.
BlobParts valid_parts() {
    const std::string scene = tmp_path("blob_built_" + test_name() + ".xml");
    write_text(scene, "<world><group><models><model file=\"plane_1_1.3d\" /></models></group>"
                      "</world>");
    Diagnostics diagnostics;
    const CompileResult compiled = compile_scene(scene, diagnostics);
    EXPECT_FALSE(compiled.blob.empty()) << diagnostics.to_string();
    BlobParts p;
    if (compiled.blob.empty()) return p;
    const BlobView v = view_of(compiled.blob);
    const fb::Scene& s = *v.scene;
    p.format_version = s.format_version();
    p.window = *s.window();
    p.camera = *s.camera();
    p.bounds = *s.scene_bounds();
    p.vertices.assign(v.vertices.begin(), v.vertices.end());
    p.indices.assign(v.indices.begin(), v.indices.end());
    p.meshes = copy_of(s.meshes());
    p.mesh_chunks = copy_of(s.mesh_chunks());
    p.nodes = copy_of(s.nodes());
    p.materials = copy_of(s.materials());
    p.draws = copy_of(s.draws());
    p.commands = copy_of(s.commands());
    p.batches = copy_of(s.batches());
    p.anim_ops = copy_of(s.anim_ops());
    p.matrices = copy_of(s.matrices());
    p.curve_points = copy_of(s.curve_points());
    p.lights = copy_of(s.lights());
    p.textures = copy_of(s.textures());
    p.texture_levels = copy_of(s.texture_levels());
    p.texels.assign(v.texels.begin(), v.texels.end());
    EXPECT_EQ(p.vertices.size(), 4u);
    EXPECT_EQ(p.indices.size(), 6u);
    EXPECT_EQ(p.meshes.size(), 1u);
    EXPECT_EQ(p.nodes.size(), 1u);
    EXPECT_EQ(p.draws.size(), 1u);
    EXPECT_EQ(p.batches.size(), 1u);
    return p;
}

template <typename T>
flatbuffers::Offset<flatbuffers::Vector<const T*>>
structs(flatbuffers::FlatBufferBuilder& fbb, const std::vector<T>& items, bool align) {
    if (align) fbb.ForceVectorAlignment(items.size(), sizeof(T), 16);
    return fbb.CreateVectorOfStructs(items.data(), items.size());
}

// Where build_blob puts the five sections: as blob_layout.h lays them out, or as the parts'
// overrides say they are.
struct SectionLayout {
    uint64_t sizes[5] = {};
    uint64_t offsets[5] = {};
    fb::Section sections[5];
    uint64_t end = 0; // past the last section, from the section base
};

SectionLayout lay_out(const BlobParts& p) {
    SectionLayout l;
    const uint64_t sizes[5] = {p.vertices.size() * sizeof(fb::Vertex), p.indices.size() * 4,
                               p.quantized_vertices.size() * sizeof(fb::QuantizedVertex),
                               p.indices16.size() * 2, p.texels.size()};
    std::copy(sizes, sizes + 5, l.sizes);
    l.end = blob_layout::lay_out_sections(l.sizes, 5, l.offsets);
    for (int i = 0; i < 5; ++i)
        l.sections[i] =
            p.section_override[i] ? *p.section_override[i] : fb::Section(l.offsets[i], l.sizes[i]);
    return l;
}

using StringList =
    flatbuffers::Offset<flatbuffers::Vector<flatbuffers::Offset<flatbuffers::String>>>;

// The Scene table's children, built before the table itself as FlatBuffers requires.
struct SceneChildren {
    flatbuffers::Offset<flatbuffers::Vector<const fb::Mesh*>> meshes;
    flatbuffers::Offset<flatbuffers::Vector<const fb::MeshChunk*>> chunks;
    flatbuffers::Offset<flatbuffers::Vector<const fb::Node*>> nodes;
    flatbuffers::Offset<flatbuffers::Vector<const fb::Material*>> materials;
    flatbuffers::Offset<flatbuffers::Vector<const fb::Draw*>> draws;
    flatbuffers::Offset<flatbuffers::Vector<const fb::DrawCommand*>> commands;
    flatbuffers::Offset<flatbuffers::Vector<const fb::Batch*>> batches;
    flatbuffers::Offset<flatbuffers::Vector<const fb::AnimOp*>> anim_ops;
    flatbuffers::Offset<flatbuffers::Vector<const fb::Mat4*>> matrices;
    flatbuffers::Offset<flatbuffers::Vector<const fb::Vec3*>> curve_points;
    flatbuffers::Offset<flatbuffers::Vector<const fb::Light*>> lights;
    flatbuffers::Offset<flatbuffers::Vector<const fb::Texture*>> textures;
    flatbuffers::Offset<flatbuffers::Vector<const fb::TextureLevel*>> texture_levels;
    flatbuffers::Offset<flatbuffers::String> generator;
    flatbuffers::Offset<fb::Skybox> skybox;
    StringList source_files, node_transforms;
    flatbuffers::Offset<flatbuffers::Vector<uint32_t>> node_files, draw_files;
};

SceneChildren build_children(flatbuffers::FlatBufferBuilder& fbb, const BlobParts& p) {
    SceneChildren c;
    c.meshes = structs(fbb, p.meshes, false);
    c.chunks = structs(fbb, p.mesh_chunks, false);
    c.nodes = structs(fbb, p.nodes, false);
    c.materials = structs(fbb, p.materials, false);
    c.draws = structs(fbb, p.draws, false);
    for (int k = 0; k < p.pad_before_commands; ++k)
        fbb.PushElement<uint32_t>(0);
    c.commands = structs(fbb, p.commands, p.pad_before_commands == 0);
    c.batches = structs(fbb, p.batches, false);
    c.anim_ops = structs(fbb, p.anim_ops, false);
    c.matrices = structs(fbb, p.matrices, false);
    c.curve_points = structs(fbb, p.curve_points, false);
    c.lights = structs(fbb, p.lights, false);
    c.textures = structs(fbb, p.textures, false);
    c.texture_levels = structs(fbb, p.texture_levels, false);
    c.generator = fbb.CreateString("blob_test");
    if (p.with_skybox) {
        flatbuffers::Offset<flatbuffers::Vector<const fb::TextureLevel*>> sky_levels;
        if (p.with_sky_levels) sky_levels = structs(fbb, p.sky_levels, false);
        c.skybox = fb::CreateSkybox(fbb, p.sky_face_size, p.sky_level_count, sky_levels,
                                    p.sky_layout, 0, 1, p.sky_format);
    }
    if (p.source_files) c.source_files = fbb.CreateVectorOfStrings(*p.source_files);
    if (p.node_transforms) c.node_transforms = fbb.CreateVectorOfStrings(*p.node_transforms);
    if (p.node_files) c.node_files = fbb.CreateVector(*p.node_files);
    if (p.draw_files) c.draw_files = fbb.CreateVector(*p.draw_files);
    return c;
}

flatbuffers::Offset<fb::Scene> build_scene(flatbuffers::FlatBufferBuilder& fbb, const BlobParts& p,
                                           const SceneChildren& c, const SectionLayout& l) {
    fb::SceneBuilder scene(fbb);
    scene.add_format_version(p.format_version);
    scene.add_generator(c.generator);
    scene.add_window(&p.window);
    scene.add_camera(&p.camera);
    scene.add_vertices(&l.sections[0]);
    if (p.with_indices) scene.add_indices(&l.sections[1]);
    scene.add_quantized_vertices(&l.sections[2]);
    scene.add_indices16(&l.sections[3]);
    scene.add_texels(&l.sections[4]);
    if (p.with_meshes) scene.add_meshes(c.meshes);
    scene.add_mesh_chunks(c.chunks);
    scene.add_nodes(c.nodes);
    scene.add_materials(c.materials);
    scene.add_draws(c.draws);
    scene.add_commands(c.commands);
    scene.add_batches(c.batches);
    scene.add_scene_bounds(&p.bounds);
    scene.add_anim_ops(c.anim_ops);
    scene.add_matrices(c.matrices);
    scene.add_curve_points(c.curve_points);
    scene.add_lights(c.lights);
    scene.add_textures(c.textures);
    scene.add_texture_levels(c.texture_levels);
    if (p.with_skybox) scene.add_skybox(c.skybox);
    if (p.source_files) scene.add_source_files(c.source_files);
    if (p.node_files) scene.add_node_files(c.node_files);
    if (p.draw_files) scene.add_draw_files(c.draw_files);
    if (p.node_transforms) scene.add_node_transforms(c.node_transforms);
    return scene.Finish();
}

// The blob's bytes: the size-prefixed FlatBuffer, then the sections where lay_out puts them.
std::vector<uint8_t> build_blob(const BlobParts& p) {
    const SectionLayout l = lay_out(p);
    flatbuffers::FlatBufferBuilder fbb;
    fbb.ForceDefaults(true);
    const SceneChildren children = build_children(fbb, p);
    fbb.FinishSizePrefixed(build_scene(fbb, p, children, l), fb::SceneIdentifier());

    const uint64_t base = blob_layout::section_base(fbb.GetSize() - 4);
    std::vector<uint8_t> bytes(base + l.end + p.trailing_bytes, 0);
    std::memcpy(bytes.data(), fbb.GetBufferPointer(), fbb.GetSize());
    const void* data[5] = {p.vertices.data(), p.indices.data(), p.quantized_vertices.data(),
                           p.indices16.data(), p.texels.data()};
    for (int i = 0; i < 5; ++i)
        if (l.sizes[i]) std::memcpy(bytes.data() + base + l.offsets[i], data[i], l.sizes[i]);
    return bytes;
}

// Writes the blob and returns load_blob's error, checking that verify_blob says the same.
// Both run in a child process, so a crash fails the test that found it and no other.
std::string built_error(const BlobParts& parts) {
    static int serial = 0;
    const std::vector<uint8_t> bytes = build_blob(parts);
    const std::string file =
        tmp_path("blob_built_" + test_name() + "_" + std::to_string(serial++) + ".orb");
    write_bytes(file, bytes, bytes.size());
    const Isolated loaded = run_isolated([&] {
        Result<Blob> blob = load_blob(file);
        return blob ? std::string("loaded:") : "refused:" + blob.error().what;
    });
    EXPECT_FALSE(loaded.crashed) << "load_blob crashed (signal " << loaded.signal << ")";
    if (loaded.crashed) return "crashed";
    const std::string error = verify_isolated(bytes, "a built blob");
    EXPECT_EQ(loaded.result, (error.empty() ? "loaded:" : "refused:") + error);
    return error;
}

// A struct with its leading 32-bit field (Node::parent, DrawCommand::count, ...) replaced.
template <typename T> T with_first_field(T item, int32_t value) {
    static_assert(sizeof(T) >= 4, "a struct with a 32-bit first field");
    std::memcpy(reinterpret_cast<uint8_t*>(&item), &value, 4);
    return item;
}

TEST(BuiltBlob, ValidOneLoads) {
    EXPECT_EQ(built_error(valid_parts()), "");
}

// The inspector's tables (source files, per node and draw the file, per node the transform
// text) are optional: a blob without them (an older orreryc's, as valid_parts builds it) loads,
// one with them loads, and every file index and count is checked.
TEST(BuiltBlob, InspectorTablesOptionalAndChecked) {
    BlobParts p = valid_parts();
    p.source_files = std::vector<std::string>{"scene.xml", "part.xml"};
    p.node_files = std::vector<uint32_t>{1};
    p.draw_files = std::vector<uint32_t>{0};
    p.node_transforms = std::vector<std::string>{"translate 1 2 3"};
    EXPECT_EQ(built_error(p), "");

    BlobParts bad_node = p;
    bad_node.node_files = std::vector<uint32_t>{2};
    EXPECT_EQ(built_error(bad_node), "node file 0 refers to a source file that does not exist");
    BlobParts bad_draw = p;
    bad_draw.draw_files = std::vector<uint32_t>{0x7fffffff};
    EXPECT_EQ(built_error(bad_draw), "draw file 0 refers to a source file that does not exist");
    BlobParts no_files = p;
    no_files.source_files.reset();
    EXPECT_EQ(built_error(no_files), "node file 0 refers to a source file that does not exist");
    BlobParts short_draws = p;
    short_draws.draw_files = std::vector<uint32_t>{};
    EXPECT_EQ(built_error(short_draws), "the draw file table does not have one entry per draw");
    BlobParts long_nodes = p;
    long_nodes.node_files = std::vector<uint32_t>{0, 0};
    EXPECT_EQ(built_error(long_nodes), "the node file table does not have one entry per node");
    BlobParts short_transforms = p;
    short_transforms.node_transforms = std::vector<std::string>{};
    EXPECT_EQ(built_error(short_transforms),
              "the node transform table does not have one entry per node");
}

TEST(BuiltBlob, WrongFormatVersion) {
    BlobParts p = valid_parts();
    p.format_version = kVersion + 6;
    const std::string error = built_error(p);
    EXPECT_TRUE(contains(error, "format version " + std::to_string(kVersion + 6) +
                                    ", but this runtime reads version " + std::to_string(kVersion)))
        << error;
    p.format_version = 0;
    EXPECT_TRUE(contains(built_error(p), "format version 0"));
}

TEST(BuiltBlob, MeshIndexRangePastIndexBuffer) {
    const BlobParts valid = valid_parts();
    BlobParts p = valid;
    const fb::Bounds b = p.meshes[0].bounds();
    p.meshes[0] = float_mesh(0, 9, 0, 4, b);
    p.commands[0] = fb::DrawCommand(9, 1, 0, 0, 0);
    EXPECT_EQ(built_error(p), "mesh 0 has an index range outside the index buffer");
    p.meshes[0] = float_mesh(3, 6, 0, 4, b);
    p.commands[0] = fb::DrawCommand(6, 1, 3, 0, 0);
    EXPECT_EQ(built_error(p), "mesh 0 has an index range outside the index buffer");
    // A first index so large that first + count wraps around 32 bits.
    p.meshes[0] = float_mesh(0xFFFFFFFDu, 6, 0, 4, b);
    p.commands[0] = fb::DrawCommand(6, 1, 0xFFFFFFFDu, 0, 0);
    EXPECT_EQ(built_error(p), "mesh 0 has an index range outside the index buffer");
    // The index buffer itself cut short under an intact mesh.
    p = valid;
    p.indices.resize(3);
    EXPECT_EQ(built_error(p), "mesh 0 has an index range outside the index buffer");
}

TEST(BuiltBlob, MeshVertexRangeAndIndicesChecked) {
    const BlobParts valid = valid_parts();
    BlobParts p = valid;
    const fb::Bounds b = p.meshes[0].bounds();
    p.meshes[0] = float_mesh(0, 6, 1, 4, b);
    p.commands[0] = fb::DrawCommand(6, 1, 0, 1, 0);
    EXPECT_EQ(built_error(p), "mesh 0 has a vertex range outside the vertex buffer");
    p = valid;
    p.indices[4] = 4;
    EXPECT_EQ(built_error(p), "mesh 0 has an index past its chunk's vertices");
    p = valid;
    p.meshes[0] = float_mesh(0, 5, 0, 4, b);
    p.commands[0] = fb::DrawCommand(5, 1, 0, 0, 0);
    EXPECT_TRUE(contains(built_error(p), "mesh 0")); // not whole triangles
}

TEST(BuiltBlob, CommandMustMatchItsMesh) {
    const BlobParts valid = valid_parts();
    BlobParts p = valid;
    p.commands[0] = fb::DrawCommand(6, 1, 0, 0, 1); // base_instance is not its index
    EXPECT_EQ(built_error(p), "draw command 0 does not match a chunk of its mesh");
    p.commands[0] = fb::DrawCommand(6, 2, 0, 0, 0);
    EXPECT_EQ(built_error(p), "draw command 0 does not match a chunk of its mesh");
    p.commands[0] = fb::DrawCommand(3, 1, 0, 0, 0);
    EXPECT_EQ(built_error(p), "draw command 0 does not match a chunk of its mesh");
    p = valid;
    const fb::Draw& d = p.draws[0];
    p.draws[0] = fb::Draw(d.node(), 1, d.material(), d.source_line());
    EXPECT_TRUE(contains(built_error(p), "draw 0 refers to a node, mesh or material"));
    p = valid;
    p.commands.push_back(fb::DrawCommand(6, 1, 0, 0, 1));
    EXPECT_EQ(built_error(p), "the draw and command counts differ");
}

TEST(BuiltBlob, NodeParentMustComeFirst) {
    BlobParts p = valid_parts();
    ASSERT_EQ(p.nodes[0].parent(), -1);
    p.nodes[0] = with_first_field(p.nodes[0], 0);
    ASSERT_EQ(p.nodes[0].parent(), 0);
    EXPECT_EQ(built_error(p), "node 0 has a parent that does not come before it");
    p.nodes[0] = with_first_field(p.nodes[0], -2);
    EXPECT_EQ(built_error(p), "node 0 has a parent that does not come before it");
}

TEST(BuiltBlob, BatchesMustCoverCommands) {
    const BlobParts valid = valid_parts();
    BlobParts p = valid;
    const fb::Batch& b = valid.batches[0];
    p.batches[0] = fb::Batch(b.pipeline(), b.format(), b.texture(), 0, 2);
    EXPECT_EQ(built_error(p), "batch 0 has a command range outside the command list");
    p.batches.clear();
    EXPECT_EQ(built_error(p), "some draw commands belong to no batch");
    p.batches = {fb::Batch(b.pipeline(), b.format(), b.texture(), 1, 1)};
    EXPECT_EQ(built_error(p), "batch 0 does not start where the previous batch ends");
    p.batches = {fb::Batch(static_cast<fb::Pipeline>(200), b.format(), b.texture(), 0, 1)};
    EXPECT_TRUE(contains(built_error(p), "pipeline"));
}

TEST(BuiltBlob, MissingSectionAndBadWindow) {
    BlobParts p = valid_parts();
    p.with_indices = false;
    EXPECT_EQ(built_error(p), "a required section is missing");
    p = valid_parts();
    p.window = fb::Window(0, 600);
    EXPECT_EQ(built_error(p), "the window size is out of range");
    p.window = fb::Window(800, 20000);
    EXPECT_EQ(built_error(p), "the window size is out of range");
}

// ---- version 4: sections beside the FlatBuffer, chunks, formats --------------------------------

TEST(BuiltBlob, SectionMustBeAligned) {
    BlobParts p = valid_parts();
    p.section_override[1] = fb::Section(p.vertices.size() * sizeof(fb::Vertex) + 4, 24);
    EXPECT_EQ(built_error(p), "the index section is not 64-byte aligned");
    p = valid_parts();
    p.section_override[4] = fb::Section(16, 0);
    EXPECT_EQ(built_error(p), "the texel section is not 64-byte aligned");
}

TEST(BuiltBlob, SectionMustLieInsideTheFile) {
    const BlobParts valid = valid_parts();
    BlobParts p = valid;
    // The vertices' 128 bytes start at 0 and the indices at 128: the file ends after them.
    p.section_override[1] = fb::Section(128, 24 + 4);
    EXPECT_EQ(built_error(p),
              "the blob is truncated or corrupted (its index section lies outside the file)");
    p.section_override[1] = fb::Section(0xFFFFFFFFFFFFFFC0ull, 128); // offset + size wraps
    EXPECT_EQ(built_error(p),
              "the blob is truncated or corrupted (its index section lies outside the file)");
    p.section_override[1] = fb::Section(128, 0xFFFFFFFFFFFFFFF8ull);
    EXPECT_EQ(built_error(p),
              "the blob is truncated or corrupted (its index section lies outside the file)");
    // A blob cut inside its last section.
    const std::vector<uint8_t> whole = build_blob(valid);
    const std::vector<uint8_t> cut(whole.begin(), whole.end() - 1);
    EXPECT_EQ(verify(cut),
              "the blob is truncated or corrupted (its index section lies outside the file)");
}

TEST(BuiltBlob, SectionMustHoldWholeElements) {
    BlobParts p = valid_parts();
    p.section_override[0] = fb::Section(0, 4 * sizeof(fb::Vertex) - 4);
    EXPECT_EQ(built_error(p), "the vertex section is not a whole number of elements");
    p = valid_parts();
    p.section_override[3] = fb::Section(192, 3);
    p.trailing_bytes = 64;
    EXPECT_EQ(built_error(p), "the 16-bit index section is not a whole number of elements");
}

TEST(BuiltBlob, SectionsMustNotOverlap) {
    BlobParts p = valid_parts();
    p.section_override[1] = fb::Section(64, 24); // inside the vertices' 128 bytes
    EXPECT_EQ(built_error(p), "two sections of the blob overlap");
    p = valid_parts();
    p.trailing_bytes = 128;
    p.section_override[2] = fb::Section(192, 32);
    p.section_override[3] = fb::Section(192, 16);
    EXPECT_EQ(built_error(p), "two sections of the blob overlap");
    // Empty sections overlap nothing.
    p = valid_parts();
    p.section_override[2] = fb::Section(0, 0);
    EXPECT_EQ(built_error(p), "");
}

// The valid one-plane scene, its mesh quantised: four 16-byte vertices at the corners of its
// bounds, 16-bit indices, in two chunks of one triangle each.
BlobParts quantized_parts() {
    BlobParts p = valid_parts();
    const fb::Bounds b = p.meshes[0].bounds();
    for (const fb::Vertex& v : p.vertices) {
        auto fraction = [](float x, float lo, float hi) {
            return static_cast<uint16_t>(hi > lo ? std::lround((x - lo) / (hi - lo) * 65535) : 0);
        };
        const uint16_t position[4] = {fraction(v.position().x(), b.min().x(), b.max().x()),
                                      fraction(v.position().y(), b.min().y(), b.max().y()),
                                      fraction(v.position().z(), b.min().z(), b.max().z()), 0};
        const int16_t normal[2] = {0, 0};
        const uint16_t uv[2] = {0, 0};
        p.quantized_vertices.emplace_back(flatbuffers::make_span(position),
                                          flatbuffers::make_span(normal),
                                          flatbuffers::make_span(uv));
    }
    p.indices16.assign(p.indices.begin(), p.indices.end());
    p.vertices.clear();
    p.indices.clear();
    p.meshes[0] = fb::Mesh(0, 6, 0, 4, b, fb::VertexFormat::Quantized16, 0, 2);
    p.mesh_chunks = {fb::MeshChunk(0, 3, 0, 4), fb::MeshChunk(3, 3, 0, 4)};
    const fb::Draw d = p.draws[0];
    p.draws = {d, d};
    p.commands = {fb::DrawCommand(3, 1, 0, 0, 0), fb::DrawCommand(3, 1, 3, 0, 1)};
    const fb::Batch batch = p.batches[0];
    p.batches = {fb::Batch(batch.pipeline(), fb::VertexFormat::Quantized16, batch.texture(), 0, 2)};
    return p;
}

TEST(BuiltBlob, QuantizedMeshInChunksLoads) {
    EXPECT_EQ(built_error(quantized_parts()), "");
}

TEST(BuiltBlob, ChunksMustFollowOneAnotherAndCoverTheMesh) {
    BlobParts p = quantized_parts();
    p.mesh_chunks[1] = fb::MeshChunk(0, 3, 0, 4);
    EXPECT_EQ(built_error(p), "mesh 0 has chunks that do not follow one another");
    p = quantized_parts();
    p.mesh_chunks[1] = fb::MeshChunk(3, 0x7FFFFFF8u, 0, 4); // would read far past the mesh
    EXPECT_EQ(built_error(p), "mesh 0 has chunks that run past its indices");
    p = quantized_parts();
    p.meshes[0] = fb::Mesh(0, 6, 0, 4, p.meshes[0].bounds(), fb::VertexFormat::Quantized16, 0, 1);
    p.mesh_chunks.pop_back();
    p.draws.pop_back();
    p.commands.pop_back();
    p.batches[0] = fb::Batch(p.batches[0].pipeline(), fb::VertexFormat::Quantized16, -1, 0, 1);
    EXPECT_EQ(built_error(p), "mesh 0 has chunks that do not cover its indices");
    p = quantized_parts();
    p.meshes[0] = fb::Mesh(0, 6, 0, 4, p.meshes[0].bounds(), fb::VertexFormat::Quantized16, 1, 2);
    EXPECT_EQ(built_error(p), "mesh 0 has a chunk range outside the chunk table");
    p = quantized_parts();
    p.meshes[0] = fb::Mesh(0, 6, 0, 4, p.meshes[0].bounds(), fb::VertexFormat::Quantized16, 0, 0);
    EXPECT_EQ(built_error(p), "mesh 0 has a chunk range outside the chunk table");
}

TEST(BuiltBlob, ChunkVerticesAndIndicesChecked) {
    BlobParts p = quantized_parts();
    p.mesh_chunks[1] = fb::MeshChunk(3, 3, 1, 4); // vertices 1..5 of the mesh's 0..4
    EXPECT_EQ(built_error(p), "mesh 0 has a chunk whose vertices are outside the mesh's");
    p = quantized_parts();
    p.mesh_chunks[0] = fb::MeshChunk(0, 3, 0, 2); // its triangle uses vertex 2
    EXPECT_EQ(built_error(p), "mesh 0 has an index past its chunk's vertices");
    // Past 65536 vertices, 16-bit indices cannot reach a chunk's last ones.
    p = quantized_parts();
    p.quantized_vertices.resize(65537, p.quantized_vertices[0]);
    p.meshes[0] =
        fb::Mesh(0, 6, 0, 65537, p.meshes[0].bounds(), fb::VertexFormat::Quantized16, 0, 2);
    p.mesh_chunks[0] = fb::MeshChunk(0, 3, 0, 65537);
    EXPECT_EQ(built_error(p), "mesh 0 has a chunk of more vertices than 16-bit indices reach");
}

TEST(BuiltBlob, CommandMustDrawAChunk) {
    BlobParts p = quantized_parts();
    p.commands[1] = fb::DrawCommand(6, 1, 0, 0, 1); // the whole mesh: no chunk is that
    EXPECT_EQ(built_error(p), "draw command 1 does not match a chunk of its mesh");
    p.commands[1] = fb::DrawCommand(3, 1, 3, 1, 1); // chunk 1's indices, another base
    EXPECT_EQ(built_error(p), "draw command 1 does not match a chunk of its mesh");
    p.commands[1] = fb::DrawCommand(3, 1, 3, -1, 1);
    EXPECT_EQ(built_error(p), "draw command 1 does not match a chunk of its mesh");
}

TEST(BuiltBlob, MeshFormatMustBeKnownAndMatchItsBatch) {
    BlobParts p = quantized_parts();
    p.batches[0] = fb::Batch(p.batches[0].pipeline(), fb::VertexFormat::Float32, -1, 0, 2);
    EXPECT_EQ(built_error(p), "batch 0 draws a mesh of another vertex format");
    p = quantized_parts();
    p.meshes[0] =
        fb::Mesh(0, 6, 0, 4, p.meshes[0].bounds(), static_cast<fb::VertexFormat>(7), 0, 2);
    EXPECT_EQ(built_error(p), "mesh 0 has a vertex format this runtime does not know");
    // A quantised mesh's indices are in indices16, not in the 32-bit section.
    p = valid_parts();
    p.meshes[0] = fb::Mesh(0, 6, 0, 4, p.meshes[0].bounds(), fb::VertexFormat::Quantized16, 0, 1);
    EXPECT_EQ(built_error(p), "mesh 0 has an index range outside the index buffer");
}

TEST(BuiltBlob, MeshBoundsMustBeFinite) {
    BlobParts p = quantized_parts();
    const fb::Bounds b = p.meshes[0].bounds();
    const fb::Bounds bad(fb::Vec3(b.min().x(), std::nanf(""), b.min().z()), b.max());
    p.meshes[0] = fb::Mesh(0, 6, 0, 4, bad, fb::VertexFormat::Quantized16, 0, 2);
    EXPECT_EQ(built_error(p), "mesh 0 has bounds that are not finite");
}

// A blob of format 3 or older is a plain FlatBuffer: its version is read and named.
TEST(BuiltBlob, OlderLayoutNamesItsVersion) {
    for (uint32_t version : {1u, 2u, 3u}) {
        flatbuffers::FlatBufferBuilder fbb;
        fbb.ForceDefaults(true);
        fb::SceneBuilder scene(fbb);
        scene.add_format_version(version);
        fbb.Finish(scene.Finish(), fb::SceneIdentifier());
        const std::vector<uint8_t> bytes(fbb.GetBufferPointer(),
                                         fbb.GetBufferPointer() + fbb.GetSize());
        EXPECT_EQ(verify(bytes), "format version " + std::to_string(version) +
                                     ", but this runtime reads version " +
                                     std::to_string(kVersion) +
                                     ": compile the scene again with this orreryc");
    }
}

// ---- version 3: colours, lights, lines, the skybox --------------------------------------------

// The valid one-plane scene with a 2×2 skybox: six faces of levels 2×2 and 1×1 after the (empty)
// texture texels.
BlobParts parts_with_sky() {
    BlobParts p = valid_parts();
    p.with_skybox = true;
    p.sky_face_size = 2;
    p.sky_level_count = 2;
    uint64_t offset = p.texels.size();
    for (int face = 0; face < 6; ++face) {
        p.sky_levels.emplace_back(offset, 2 * 2 * 4, 2, 2);
        offset += 2 * 2 * 4;
        p.sky_levels.emplace_back(offset, 4, 1, 1);
        offset += 4;
    }
    p.texels.resize(offset, 77);
    return p;
}

TEST(BuiltBlob, SkyboxValidOneLoads) {
    EXPECT_EQ(built_error(parts_with_sky()), "");
    BlobParts p = parts_with_sky();
    p.sky_layout = fb::SkyboxLayout::VerticalCross;
    EXPECT_EQ(built_error(p), "");
}

TEST(BuiltBlob, SkyboxNeedsSixFacesOfItsLevelCount) {
    BlobParts p = parts_with_sky();
    p.sky_levels.pop_back();
    EXPECT_EQ(built_error(p), "the skybox does not have six faces of 2 levels");
    p = parts_with_sky();
    p.sky_levels.push_back(p.sky_levels.back());
    EXPECT_EQ(built_error(p), "the skybox does not have six faces of 2 levels");
    p = parts_with_sky();
    p.sky_levels.resize(2); // one face
    EXPECT_EQ(built_error(p), "the skybox does not have six faces of 2 levels");
    p = parts_with_sky();
    p.with_sky_levels = false;
    EXPECT_EQ(built_error(p), "the skybox has no level table");
}

TEST(BuiltBlob, SkyboxNeedsACompleteChainOfHalvingSquares) {
    BlobParts p = parts_with_sky();
    p.sky_level_count = 1;
    EXPECT_EQ(built_error(p), "the skybox does not have a complete mip chain");
    p.sky_level_count = 3;
    EXPECT_EQ(built_error(p), "the skybox does not have a complete mip chain");
    p = parts_with_sky();
    p.sky_face_size = 0;
    EXPECT_EQ(built_error(p), "the skybox has an invalid face size");
    p.sky_face_size = 20000;
    EXPECT_EQ(built_error(p), "the skybox has an invalid face size");
    p = parts_with_sky();
    p.sky_levels[1] = fb::TextureLevel(p.sky_levels[1].offset(), 8, 1, 2);
    EXPECT_EQ(built_error(p), "skybox face 0 has a mip level of the wrong size");
    p = parts_with_sky();
    p.sky_levels[3 * 2] = fb::TextureLevel(p.sky_levels[6].offset(), 8, 2, 1); // face 3, level 0
    EXPECT_EQ(built_error(p), "skybox face 3 has a mip level of the wrong size");
    p = parts_with_sky();
    p.sky_face_size = 4; // the levels say 2
    p.sky_level_count = 3;
    p.sky_levels.clear();
    for (int face = 0; face < 6; ++face)
        for (uint32_t size : {2u, 1u, 1u})
            p.sky_levels.emplace_back(0, size * size * 4, size, size);
    EXPECT_EQ(built_error(p), "skybox face 0 has a mip level of the wrong size");
}

TEST(BuiltBlob, SkyboxTexelsMustLieInsideTheTexelArray) {
    BlobParts p = parts_with_sky();
    const uint64_t total = p.texels.size();
    p.sky_levels[11] = fb::TextureLevel(total - 3, 4, 1, 1); // face 5's last texel, one byte short
    EXPECT_EQ(built_error(p), "skybox face 5 has texels outside the texel section");
    p = parts_with_sky();
    p.sky_levels[4] = fb::TextureLevel(0xFFFFFFFFFFFFFFF8ull, 16, 2, 2); // offset + size wraps
    EXPECT_EQ(built_error(p), "skybox face 2 has texels outside the texel section");
    p = parts_with_sky();
    p.texels.resize(p.texels.size() - 1);
    EXPECT_EQ(built_error(p), "skybox face 5 has texels outside the texel section");
    // A level's byte size must be what its size and format take.
    p = parts_with_sky();
    p.sky_levels[2] = fb::TextureLevel(p.sky_levels[2].offset(), 15, 2, 2);
    EXPECT_EQ(built_error(p),
              "skybox face 1 has a mip level whose byte size does not match its size and format");
    p = parts_with_sky();
    p.sky_format = static_cast<fb::TextureFormat>(9);
    EXPECT_EQ(built_error(p), "the skybox has a format this runtime does not know");
    // The largest face the verifier allows, with a full chain and no texels behind it: refused,
    // without a product overflowing.
    p = parts_with_sky();
    p.sky_face_size = 16384;
    p.sky_level_count = 15;
    p.sky_levels.clear();
    for (int face = 0; face < 6; ++face)
        for (uint32_t k = 0; k < 15; ++k)
            p.sky_levels.emplace_back(
                0x40000000u, uint64_t(std::max(1u, 16384u >> k)) * std::max(1u, 16384u >> k) * 4,
                std::max(1u, 16384u >> k), std::max(1u, 16384u >> k));
    EXPECT_EQ(built_error(p), "skybox face 0 has texels outside the texel section");
}

TEST(BuiltBlob, SkyboxLayoutMustBeKnown) {
    BlobParts p = parts_with_sky();
    p.sky_layout = static_cast<fb::SkyboxLayout>(9);
    EXPECT_EQ(built_error(p), "the skybox has an unknown layout");
}

// A valid blob with one 5x3 texture in `format`: levels 5x3, 2x1, 1x1, each its format's
// bytes (BC1: 2, 1 and 1 blocks of 8 bytes; BC3: of 16; RGBA8: 60, 8 and 4 bytes).
BlobParts parts_with_texture(fb::TextureFormat format) {
    BlobParts p = valid_parts();
    const uint32_t sizes[3][2] = {{5, 3}, {2, 1}, {1, 1}};
    uint64_t offset = p.texels.size();
    for (const auto& wh : sizes) {
        const uint64_t blocks = uint64_t((wh[0] + 3) / 4) * ((wh[1] + 3) / 4);
        const uint64_t bytes = format == fb::TextureFormat::RGBA8 ? uint64_t(wh[0]) * wh[1] * 4
                               : format == fb::TextureFormat::BC1 ? blocks * 8
                                                                  : blocks * 16;
        p.texture_levels.emplace_back(offset, bytes, wh[0], wh[1]);
        offset += bytes;
    }
    p.textures.emplace_back(0, 3, 1, format);
    p.texels.resize(offset, 55);
    return p;
}

TEST(BuiltBlob, CompressedTexturesLoad) {
    for (fb::TextureFormat f :
         {fb::TextureFormat::RGBA8, fb::TextureFormat::BC1, fb::TextureFormat::BC3})
        EXPECT_EQ(built_error(parts_with_texture(f)), "") << int(f);
    // BC1 levels are a third the size of BC3's here: 16 + 8 + 8 bytes against 32 + 16 + 16.
    EXPECT_EQ(parts_with_texture(fb::TextureFormat::BC1).texture_levels[0].size(), 16u);
    EXPECT_EQ(parts_with_texture(fb::TextureFormat::BC3).texture_levels[2].size(), 16u);
}

TEST(BuiltBlob, TextureLevelBytesMustMatchSizeAndFormat) {
    // The BC1 chain's bytes called BC3 (too few), and BC3's called BC1 (too many).
    BlobParts p = parts_with_texture(fb::TextureFormat::BC1);
    p.textures[0] = fb::Texture(0, 3, 1, fb::TextureFormat::BC3);
    EXPECT_EQ(built_error(p),
              "texture 0 has a mip level whose byte size does not match its size and format");
    p = parts_with_texture(fb::TextureFormat::BC3);
    p.textures[0] = fb::Texture(0, 3, 1, fb::TextureFormat::BC1);
    EXPECT_EQ(built_error(p),
              "texture 0 has a mip level whose byte size does not match its size and format");
    // RGBA8 bytes under a compressed format, and a 1x1 BC1 level of less than one block.
    p = parts_with_texture(fb::TextureFormat::RGBA8);
    p.textures[0] = fb::Texture(0, 3, 1, fb::TextureFormat::BC1);
    EXPECT_EQ(built_error(p),
              "texture 0 has a mip level whose byte size does not match its size and format");
    p = parts_with_texture(fb::TextureFormat::BC1);
    p.texture_levels[2] = fb::TextureLevel(p.texture_levels[2].offset(), 4, 1, 1);
    EXPECT_EQ(built_error(p),
              "texture 0 has a mip level whose byte size does not match its size and format");
}

TEST(BuiltBlob, CompressedTextureLevelsHalveDownTheChain) {
    BlobParts p = parts_with_texture(fb::TextureFormat::BC1);
    p.texture_levels[1] = fb::TextureLevel(p.texture_levels[1].offset(), 8, 3, 1); // not 2x1
    EXPECT_EQ(built_error(p), "texture 0 has a mip level of the wrong size");
    p = parts_with_texture(fb::TextureFormat::BC3);
    p.texture_levels[1] = fb::TextureLevel(p.texture_levels[1].offset(), 16, 2, 2); // not 2x1
    EXPECT_EQ(built_error(p), "texture 0 has a mip level of the wrong size");
    p = parts_with_texture(fb::TextureFormat::BC1);
    p.textures[0] = fb::Texture(0, 2, 1, fb::TextureFormat::BC1); // stops at 2x1
    EXPECT_EQ(built_error(p), "texture 0 does not have a complete mip chain");
}

TEST(BuiltBlob, CompressedTextureBlocksMustLieInsideTheTexelSection) {
    BlobParts p = parts_with_texture(fb::TextureFormat::BC3);
    p.texels.resize(p.texels.size() - 1); // the 1x1 level's block one byte short
    EXPECT_EQ(built_error(p), "texture 0 has texels outside the texel section");
    p = parts_with_texture(fb::TextureFormat::BC1);
    p.texture_levels[0] = fb::TextureLevel(0xFFFFFFFFFFFFFFF8ull, 16, 5, 3); // offset + size wraps
    EXPECT_EQ(built_error(p), "texture 0 has texels outside the texel section");
    p = parts_with_texture(fb::TextureFormat::BC1);
    p.textures[0] = fb::Texture(0, 3, 1, static_cast<fb::TextureFormat>(7));
    EXPECT_EQ(built_error(p), "texture 0 has a format this runtime does not know");
}

TEST(BuiltBlob, LightColoursAndAttenuationChecked) {
    const BlobParts valid = valid_parts();
    auto with_light = [&](fb::Vec3 diffuse, float kc, float kl, float kq) {
        BlobParts p = valid;
        p.lights = {fb::Light(fb::LightType::Point, -1, fb::Vec3(0, 1, 0), fb::Vec3(0, 0, -1),
                              180.0f, 1, diffuse, fb::Vec3(1, 1, 1), fb::Vec3(0, 0, 0), kc, kl,
                              kq)};
        return p;
    };
    const fb::Vec3 white(1, 1, 1);
    EXPECT_EQ(built_error(with_light(white, 1, 0, 0)), "");
    EXPECT_EQ(built_error(with_light(white, 0, 0, 0.5f)), "") << "quadratic alone is fine";
    EXPECT_EQ(built_error(with_light(fb::Vec3(3, 0.5f, 0), 1, 0, 0)), "") << "bright is fine";
    const std::string attenuation =
        "light 0 has an attenuation that is negative, not finite or zero at every distance";
    EXPECT_EQ(built_error(with_light(white, 0, 0, 0)), attenuation);
    EXPECT_EQ(built_error(with_light(white, 1, -0.1f, 0)), attenuation);
    EXPECT_EQ(built_error(with_light(white, std::nanf(""), 0, 0)), attenuation);
    EXPECT_EQ(built_error(with_light(white, 1, 0, INFINITY)), attenuation);
    EXPECT_EQ(built_error(with_light(fb::Vec3(1, std::nanf(""), 1), 1, 0, 0)),
              "light 0 has a colour that is not finite");
}

TEST(BuiltBlob, MaterialColoursMustBeFiniteButMayPassOne) {
    const BlobParts valid = valid_parts();
    ASSERT_EQ(valid.materials.size(), 1u);
    const fb::Material& m = valid.materials[0];
    BlobParts p = valid;
    p.materials[0] =
        fb::Material(m.diffuse(), m.ambient(), m.specular(), fb::Vec4(762 / 255.0f, 0, 0, 1),
                     m.color(), m.shininess(), m.texture(), 0, 0);
    EXPECT_EQ(built_error(p), "");
    p.materials[0] = fb::Material(m.diffuse(), m.ambient(), m.specular(), m.emissive(),
                                  fb::Vec4(1, INFINITY, 1, 1), m.shininess(), m.texture(), 0, 0);
    EXPECT_EQ(built_error(p), "material 0 has a colour or shininess that is not finite");
}

TEST(BuiltBlob, LitLinesIsAKnownPipeline) {
    BlobParts p = valid_parts();
    const fb::Batch b = p.batches[0];
    p.batches = {fb::Batch(fb::Pipeline::LitLines, b.format(), b.texture(), 0, 1)};
    EXPECT_EQ(built_error(p), "");
    p.batches = {fb::Batch(static_cast<fb::Pipeline>(3), b.format(), b.texture(), 0, 1)};
    EXPECT_EQ(built_error(p), "batch 0 uses a pipeline this runtime does not know");
}

TEST(BuiltBlob, VersionThreeInTheNewLayoutIsRefused) {
    BlobParts p = valid_parts();
    p.format_version = 3;
    EXPECT_EQ(built_error(p),
              "format version 3, but this runtime reads version 4: compile the scene again with "
              "this orreryc");
}

// ---- one hand-built blob per remaining check ---------------------------------------------------

TEST(BuiltBlob, RequiredTableMissing) {
    BlobParts p = valid_parts();
    p.with_meshes = false;
    EXPECT_EQ(built_error(p), "a required table is missing");
}

TEST(BuiltBlob, CameraMustBeFiniteWithNearBeforeFar) {
    const BlobParts valid = valid_parts();
    const fb::Camera& c = valid.camera;
    auto with = [&](fb::Vec3 position, float fov, float near_plane, float far_plane) {
        BlobParts p = valid;
        p.camera = fb::Camera(position, c.look_at(), c.up(), fov, near_plane, far_plane);
        return built_error(p);
    };
    EXPECT_EQ(with(c.position(), 60, 1, 1000), "");
    EXPECT_EQ(with(fb::Vec3(std::nanf(""), 0, 0), 60, 1, 1000), "the camera is invalid");
    EXPECT_EQ(with(c.position(), 180, 1, 1000), "the camera is invalid");
    EXPECT_EQ(with(c.position(), 60, 0, 1000), "the camera is invalid");
    EXPECT_EQ(with(c.position(), 60, 5, 5), "the camera is invalid");
}

TEST(BuiltBlob, CommandListMustBeAligned) {
    // Without forced alignment, some padding before the command list leaves it off 16.
    const BlobParts valid = valid_parts();
    for (int pad = 1; pad <= 4; ++pad) {
        BlobParts p = valid;
        p.pad_before_commands = pad;
        const std::vector<uint8_t> bytes = build_blob(p);
        const fb::Scene* s = fb::GetSizePrefixedScene(bytes.data());
        const auto offset = reinterpret_cast<const uint8_t*>(s->commands()->Data()) - bytes.data();
        if (offset % 16 == 0) continue;
        EXPECT_EQ(verify(bytes), "the command list is not 16-byte aligned");
        return;
    }
    FAIL() << "no padding left the command list unaligned";
}

TEST(BuiltBlob, BlobMustBeAlignedInMemory) {
    const std::vector<uint8_t> bytes = build_blob(valid_parts());
    std::vector<uint8_t> shifted(bytes.size() + 16);
    AlignedBytes aligned(shifted);
    std::memcpy(aligned.data() + 4, bytes.data(), bytes.size());
    EXPECT_EQ(error_of(verify_blob(aligned.data() + 4, bytes.size())),
              "the blob is not 16-byte aligned in memory");
}

TEST(BuiltBlob, OlderLayoutThatDoesNotVerify) {
    // "ORB0" at bytes 4-8 (format 3's place) and a root offset past the end.
    std::vector<uint8_t> bytes(32, 0);
    const uint32_t root = 0xFFFFFF00u;
    std::memcpy(bytes.data(), &root, 4);
    std::memcpy(bytes.data() + 4, "ORB0", 4);
    EXPECT_EQ(verify(bytes),
              "the blob is truncated or corrupted (an older layout whose tables do not verify)");
}

TEST(BuiltBlob, TablesThatDoNotVerify) {
    std::vector<uint8_t> bytes = build_blob(valid_parts());
    // The root table's offset (after the size prefix) pointed past the FlatBuffer.
    const uint32_t root = 0x00FFFFF0u;
    std::memcpy(bytes.data() + 4, &root, 4);
    EXPECT_EQ(verify(bytes), "the blob is truncated or corrupted (its tables do not verify)");
}

TEST(BuiltBlob, NodeMatrixMustBeFinite) {
    BlobParts p = valid_parts();
    const fb::Node n = p.nodes[0];
    float m[16];
    for (int k = 0; k < 16; ++k)
        m[k] = n.world().m()->Get(k);
    m[13] = INFINITY;
    p.nodes[0] = fb::Node(n.parent(), n.source_line(), n.first_op(), n.op_count(),
                          fb::Mat4(flatbuffers::span<const float, 16>(m, 16)));
    EXPECT_EQ(built_error(p), "node 0 has a non-finite matrix");
}

// The valid blob with a second node, animated by `op` (and the tables it refers to).
BlobParts parts_with_op(const fb::AnimOp& op) {
    BlobParts p = valid_parts();
    p.nodes.push_back(fb::Node(0, 2, 0, 1, p.nodes[0].world()));
    p.anim_ops = {op};
    const float identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    p.matrices = {fb::Mat4(flatbuffers::span<const float, 16>(identity, 16))};
    p.curve_points = {fb::Vec3(0, 0, 0), fb::Vec3(1, 0, 0), fb::Vec3(1, 0, 1), fb::Vec3(0, 0, 1)};
    return p;
}

TEST(BuiltBlob, AnimationOpsChecked) {
    const fb::Vec3 y(0, 1, 0), none(0, 0, 0);
    EXPECT_EQ(built_error(parts_with_op(fb::AnimOp(fb::AnimOpKind::Spin, false, 0, 0, 4, y))), "");
    EXPECT_EQ(built_error(parts_with_op(fb::AnimOp(fb::AnimOpKind::Curve, true, 0, 4, 4, none))),
              "");
    EXPECT_EQ(built_error(parts_with_op(fb::AnimOp(fb::AnimOpKind::Matrix, false, 0, 1, 0, none))),
              "");
    EXPECT_EQ(built_error(parts_with_op(fb::AnimOp(fb::AnimOpKind::Matrix, false, 1, 1, 0, none))),
              "node 1: an animation op refers to a matrix that does not exist");
    BlobParts p = parts_with_op(fb::AnimOp(fb::AnimOpKind::Matrix, false, 0, 1, 0, none));
    const float bad[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, std::nanf(""), 0, 0, 1};
    p.matrices = {fb::Mat4(flatbuffers::span<const float, 16>(bad, 16))};
    EXPECT_EQ(built_error(p), "node 1: an animation op has a non-finite matrix");
    const std::string spin = "node 1: an animation op is a rotation with no axis or no positive "
                             "period";
    EXPECT_EQ(built_error(parts_with_op(fb::AnimOp(fb::AnimOpKind::Spin, false, 0, 0, 4, none))),
              spin);
    EXPECT_EQ(built_error(parts_with_op(fb::AnimOp(fb::AnimOpKind::Spin, false, 0, 0, 0, y))),
              spin);
    EXPECT_EQ(
        built_error(parts_with_op(fb::AnimOp(fb::AnimOpKind::Spin, false, 0, 0, INFINITY, y))),
        spin);
    const std::string curve = "node 1: an animation op is a curve with fewer than 4 points, "
                              "points outside the table, or no period";
    EXPECT_EQ(built_error(parts_with_op(fb::AnimOp(fb::AnimOpKind::Curve, false, 0, 3, 4, none))),
              curve);
    EXPECT_EQ(built_error(parts_with_op(fb::AnimOp(fb::AnimOpKind::Curve, false, 1, 4, 4, none))),
              curve);
    EXPECT_EQ(built_error(
                  parts_with_op(fb::AnimOp(fb::AnimOpKind::Curve, false, 0xFFFFFFFEu, 4, 4, none))),
              curve)
        << "index + count wraps 32 bits";
    EXPECT_EQ(built_error(parts_with_op(fb::AnimOp(fb::AnimOpKind::Curve, false, 0, 4, -1, none))),
              curve);
    p = parts_with_op(fb::AnimOp(fb::AnimOpKind::Curve, false, 0, 4, 4, none));
    p.curve_points[2] = fb::Vec3(0, std::nanf(""), 0);
    EXPECT_EQ(built_error(p), "node 1: an animation op has a non-finite point");
    EXPECT_EQ(built_error(
                  parts_with_op(fb::AnimOp(static_cast<fb::AnimOpKind>(7), false, 0, 0, 4, none))),
              "node 1: an animation op has an unknown kind");
}

TEST(BuiltBlob, NodeOpsAndOrderChecked) {
    BlobParts p =
        parts_with_op(fb::AnimOp(fb::AnimOpKind::Spin, false, 0, 0, 4, fb::Vec3(0, 1, 0)));
    const fb::Node n = p.nodes[1];
    p.nodes[1] = fb::Node(n.parent(), n.source_line(), 1, 1, n.world());
    EXPECT_EQ(built_error(p), "node 1 has animation ops outside the op table");
    p.nodes[1] = fb::Node(n.parent(), n.source_line(), 0xFFFFFFFFu, 2, n.world());
    EXPECT_EQ(built_error(p), "node 1 has animation ops outside the op table") << "wraps 32 bits";
    // A static node after an animated one.
    p = parts_with_op(fb::AnimOp(fb::AnimOpKind::Spin, false, 0, 0, 4, fb::Vec3(0, 1, 0)));
    p.nodes.push_back(fb::Node(0, 3, 0, 0, p.nodes[0].world()));
    EXPECT_EQ(built_error(p), "node 2 is static but comes after an animated node");
}

TEST(BuiltBlob, TextureReferencesChecked) {
    BlobParts p = valid_parts();
    const fb::Material m = p.materials[0];
    p.materials[0] = fb::Material(m.diffuse(), m.ambient(), m.specular(), m.emissive(), m.color(),
                                  m.shininess(), 0, 0, 0);
    EXPECT_EQ(built_error(p), "material 0 refers to a texture that does not exist");
    p.materials[0] = fb::Material(m.diffuse(), m.ambient(), m.specular(), m.emissive(), m.color(),
                                  m.shininess(), -2, 0, 0);
    EXPECT_EQ(built_error(p), "material 0 refers to a texture that does not exist");
    p = valid_parts();
    const fb::Batch b = p.batches[0];
    p.batches[0] = fb::Batch(b.pipeline(), b.format(), 0, b.first_command(), b.command_count());
    EXPECT_EQ(built_error(p), "batch 0 refers to a texture that does not exist");
}

TEST(BuiltBlob, TextureLevelRangeAndSizeChecked) {
    BlobParts p = parts_with_texture(fb::TextureFormat::RGBA8);
    p.textures[0] = fb::Texture(1, 3, 1, fb::TextureFormat::RGBA8);
    EXPECT_EQ(built_error(p), "texture 0 has a level range outside the level table");
    p.textures[0] = fb::Texture(0, 0, 1, fb::TextureFormat::RGBA8);
    EXPECT_EQ(built_error(p), "texture 0 has a level range outside the level table");
    p.textures[0] = fb::Texture(0, 16, 1, fb::TextureFormat::RGBA8);
    EXPECT_EQ(built_error(p), "texture 0 has a level range outside the level table");
    p = parts_with_texture(fb::TextureFormat::RGBA8);
    p.texture_levels[0] = fb::TextureLevel(p.texture_levels[0].offset(), 0, 0, 3);
    EXPECT_EQ(built_error(p), "texture 0 has an invalid size");
    p.texture_levels[0] = fb::TextureLevel(p.texture_levels[0].offset(), 0, 20000, 3);
    EXPECT_EQ(built_error(p), "texture 0 has an invalid size");
}

TEST(BuiltBlob, LightsChecked) {
    const BlobParts valid = valid_parts();
    auto light = [](fb::LightType type, int node, fb::Vec3 position, float cutoff) {
        return fb::Light(type, node, position, fb::Vec3(0, 0, -1), cutoff, 1, fb::Vec3(1, 1, 1),
                         fb::Vec3(1, 1, 1), fb::Vec3(0, 0, 0), 1, 0, 0);
    };
    const fb::Vec3 up(0, 1, 0);
    BlobParts p = valid;
    p.lights = {light(fb::LightType::Spot, 0, up, 30)};
    EXPECT_EQ(built_error(p), "");
    p.lights = {light(static_cast<fb::LightType>(5), -1, up, 180)};
    EXPECT_EQ(built_error(p), "light 0 has an unknown type");
    p.lights = {light(fb::LightType::Point, 1, up, 180)};
    EXPECT_EQ(built_error(p), "light 0 is on a node that does not exist");
    p.lights = {light(fb::LightType::Point, -2, up, 180)};
    EXPECT_EQ(built_error(p), "light 0 is on a node that does not exist");
    const std::string bad = "light 0 has a non-finite position, direction or cutoff";
    p.lights = {light(fb::LightType::Point, -1, fb::Vec3(INFINITY, 0, 0), 180)};
    EXPECT_EQ(built_error(p), bad);
    p.lights = {light(fb::LightType::Spot, -1, up, 0)}; // GL's narrowest cone
    EXPECT_EQ(built_error(p), "");
    p.lights = {light(fb::LightType::Spot, -1, up, -1)};
    EXPECT_EQ(built_error(p), bad);
    p.lights = {light(fb::LightType::Spot, -1, up, 181)};
    EXPECT_EQ(built_error(p), bad);
    p.lights.assign(9, light(fb::LightType::Point, -1, up, 180));
    EXPECT_EQ(built_error(p), "the blob has 9 lights, more than 8");
    p.lights.assign(8, light(fb::LightType::Point, -1, up, 180));
    EXPECT_EQ(built_error(p), "");
}

TEST(BlobVerify, FilesOf8To11BytesAreRefusedWithoutReadingPastTheirEnd) {
    // tests/fuzz/regressions/blob/short_8_bytes.orb: view_blob looked for the size-prefixed
    // identifier at bytes 8..11 of an 8-byte file (AddressSanitizer: heap-buffer-overflow).
    // Each buffer here is exactly its size (malloc's storage is 16-byte aligned), so an
    // AddressSanitizer build sees any read past it.
    const char* id = fb::SceneIdentifier();
    for (size_t n = 8; n < 12; ++n) {
        std::vector<uint8_t> bytes(n, 0);
        bytes[0] = 0xc9;
        EXPECT_FALSE(verify_blob(bytes.data(), bytes.size())) << n << " bytes";
        std::memcpy(bytes.data() + 4, id, 4); // an unprefixed (older) layout's identifier
        EXPECT_FALSE(verify_blob(bytes.data(), bytes.size())) << n << " bytes";
    }
}

TEST(BlobVerify, MisalignedTableOfStructsIsRefused) {
    // tests/fuzz/regressions/blob/texture_levels_misaligned.orb: its texture level table
    // starts 4 bytes past an 8-byte boundary, which the FlatBuffers Verifier does not check
    // for a vector's elements; reading it was undefined behaviour (blob_fuzzer, UBSan).
    std::ifstream in(std::string(ORRERY_SOURCE_DIR) +
                         "/tests/fuzz/regressions/blob/texture_levels_misaligned.orb",
                     std::ios::binary);
    const std::vector<uint8_t> bytes{std::istreambuf_iterator<char>(in),
                                     std::istreambuf_iterator<char>()};
    ASSERT_FALSE(bytes.empty());
    EXPECT_NE(verify(bytes).find("misaligned"), std::string::npos) << verify(bytes);
}

} // namespace
} // namespace orrery
