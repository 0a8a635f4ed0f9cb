// orreryc --quantize: index chunks, the quantisation grid, vertex encoding, which meshes are
// quantised, and that a quantised blob verifies and draws the picture the float one draws.
#include "pack/compiled_scene.h"
#include "pack/index_chunks.h"
#include "render_helpers.h"
#include "tessellate/primitives.h"
#include "test_util.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>

namespace orrery {
namespace {

using test::contains;

// The triangles of `indices` as sets of source vertices, in order.
using Triangle = std::tuple<uint32_t, uint32_t, uint32_t>;

std::vector<Triangle> triangles_of(const IndexChunks& cut) {
    std::vector<Triangle> out;
    for (const IndexChunk& c : cut.chunks)
        for (uint32_t k = 0; k < c.index_count; k += 3) {
            auto source = [&](uint32_t i) {
                return cut.vertices[c.first_vertex + cut.indices[c.first_index + k + i]];
            };
            out.emplace_back(source(0), source(1), source(2));
        }
    return out;
}

TEST(IndexChunks, KeepsEveryTriangleInOrderWithinTheLimit) {
    const Mesh sphere = make_sphere(1.0f, 64, 64);
    for (uint32_t limit : {3u, 64u, 1000u, 65536u}) {
        const IndexChunks cut = chunk_indices(sphere.indices.data(), sphere.indices.size(),
                                              static_cast<uint32_t>(sphere.vertices.size()), limit);
        std::vector<Triangle> expected;
        for (size_t i = 0; i < sphere.indices.size(); i += 3)
            expected.emplace_back(sphere.indices[i], sphere.indices[i + 1], sphere.indices[i + 2]);
        EXPECT_EQ(triangles_of(cut), expected) << "limit " << limit;
        uint32_t next_index = 0, next_vertex = 0;
        for (const IndexChunk& c : cut.chunks) {
            EXPECT_LE(c.vertex_count, limit);
            EXPECT_EQ(c.first_index, next_index);
            EXPECT_EQ(c.first_vertex, next_vertex);
            EXPECT_EQ(c.index_count % 3, 0u);
            // Each chunk's vertices are distinct and each is used.
            std::set<uint32_t> seen(cut.vertices.begin() + c.first_vertex,
                                    cut.vertices.begin() + c.first_vertex + c.vertex_count);
            EXPECT_EQ(seen.size(), c.vertex_count);
            next_index += c.index_count;
            next_vertex += c.vertex_count;
        }
        EXPECT_EQ(next_index, sphere.indices.size());
    }
}

TEST(IndexChunks, OneChunkWhenItFitsAndFewSeamVertices) {
    const Mesh small = make_sphere(1.0f, 16, 16);
    const IndexChunks one = chunk_indices(small.indices.data(), small.indices.size(),
                                          static_cast<uint32_t>(small.vertices.size()));
    ASSERT_EQ(one.chunks.size(), 1u);
    EXPECT_EQ(one.vertices.size(), small.vertices.size());
    // A 512 x 512 sphere in strip order: 263,169 vertices in five chunks, each seam repeating
    // about one ring of vertices.
    Mesh big = make_sphere(1.0f, 512, 512);
    const IndexChunks cut = chunk_indices(big.indices.data(), big.indices.size(),
                                          static_cast<uint32_t>(big.vertices.size()));
    EXPECT_EQ(cut.chunks.size(), (big.vertices.size() + 65535) / 65536);
    EXPECT_LT(cut.vertices.size(), big.vertices.size() * 102 / 100) << "under 2% repeated";
}

TEST(IndexChunks, DegenerateTriangleCountsItsVertexOnce) {
    const uint32_t indices[] = {0, 0, 1, 1, 2, 2, 2, 3, 3};
    const IndexChunks cut = chunk_indices(indices, 9, 4, 3);
    ASSERT_EQ(cut.chunks.size(), 2u);
    EXPECT_EQ(cut.chunks[0].vertex_count, 3u); // 0, 1, 2
    EXPECT_EQ(cut.chunks[1].vertex_count, 2u); // 2, 3
}

TEST(QuantizationGrid, PowerOfTwoStepsCoverTheBoundsAndKeepRoundNumbersExact) {
    const Bounds unit{glm::vec3(-1.0f), glm::vec3(1.0f)};
    const Bounds grid = quantization_grid(unit);
    for (int a = 0; a < 3; ++a) {
        const float step = (grid.max[a] - grid.min[a]) / 65535.0f;
        EXPECT_EQ(std::exp2(std::round(std::log2(step))), step) << "a power of two";
        EXPECT_LE(grid.min[a], -1.0f);
        EXPECT_GE(grid.max[a], 1.0f);
        EXPECT_LE(step, 2.0f / 65534.0f * 2.0f);
    }
    // 0, ±1 and ±0.5 come back bit for bit, decoded as the vertex shader does.
    for (float x : {-1.0f, -0.5f, 0.0f, 0.5f, 1.0f}) {
        Vertex v;
        v.position = glm::vec3(x, x, x);
        const QuantizedVertex q = quantize_vertex(v, grid);
        const float step = (grid.max.x - grid.min.x) / 65535.0f;
        EXPECT_EQ(grid.min.x + float(q.position[0]) * step, x) << x;
    }
    // A flat axis stays flat.
    const Bounds flat = quantization_grid({{-2, 0, -2}, {2, 0, 2}});
    EXPECT_EQ(flat.min.y, 0.0f);
    EXPECT_EQ(flat.max.y, 0.0f);
}

TEST(QuantizeVertex, PositionsNormalsAndUvsWithinTheirSteps) {
    const Bounds grid = quantization_grid({{-3, -1, 0}, {5, 2, 7}});
    const glm::vec3 step = (grid.max - grid.min) / 65535.0f;
    for (int i = 0; i < 200; ++i) {
        Vertex v;
        v.position = glm::vec3(-3 + 8 * std::fmod(i * 0.37f, 1.0f),
                               -1 + 3 * std::fmod(i * 0.61f, 1.0f), 7 * std::fmod(i * 0.13f, 1.0f));
        const float theta = i * 0.7f, phi = i * 0.31f;
        v.normal = glm::normalize(glm::vec3(std::cos(theta) * std::sin(phi), std::cos(phi),
                                            std::sin(theta) * std::sin(phi)));
        v.uv = glm::vec2(std::fmod(i * 0.17f, 1.0f), std::fmod(i * 0.29f, 1.0f));
        const QuantizedVertex q = quantize_vertex(v, grid);
        for (int a = 0; a < 3; ++a)
            EXPECT_LE(std::abs(grid.min[a] + q.position[a] * step[a] - v.position[a]),
                      step[a] / 2 * 1.001f);
        // Octahedral decoding, as the vertex shader does it.
        glm::vec3 n(q.normal[0] / 32767.0f, q.normal[1] / 32767.0f, 0.0f);
        n.z = 1.0f - std::abs(n.x) - std::abs(n.y);
        const float fold = std::max(-n.z, 0.0f);
        n.x += n.x >= 0 ? -fold : fold;
        n.y += n.y >= 0 ? -fold : fold;
        EXPECT_GT(glm::dot(glm::normalize(n), v.normal), std::cos(0.001f)) << "under 0.06°";
        EXPECT_NEAR(q.uv[0] / 65535.0f, v.uv.x, 0.5f / 65535.0f * 1.001f);
        EXPECT_NEAR(q.uv[1] / 65535.0f, v.uv.y, 0.5f / 65535.0f * 1.001f);
    }
}

const char* kLitSphere = R"(<world>
    <window width="256" height="256" />
    <camera><position x="3" y="2" z="4" /><lookAt x="0" y="0" z="0" /><up x="0" y="1" z="0" />
        <projection fov="60" near="1" far="1000" /></camera>
    <lights><light type="point" posX="5" posY="5" posZ="5" /></lights>
    <group><models><model file="sphere_1_256_256.3d" /><model file="box_1_4.3d" /></models></group>
    <group><translate x="0" y="0" z="-900" /><scale x="300" y="300" z="300" />
        <models><model file="box_1_1.3d" /></models></group>
</world>
)";

class QuantizeRender : public test::HeadlessTest {
  protected:
    QuantizeRender() : HeadlessTest("quantize_") {}
};

TEST_F(QuantizeRender, QuantizedBlobVerifiesAndDrawsTheFloatPicture) {
    std::optional<Blob> plain = compile("float", kLitSphere);
    CompileOptions options;
    options.quantize = true;
    std::optional<Blob> packed = compile("quantized", kLitSphere, options);
    ASSERT_TRUE(plain && packed);
    const fb::Scene& s = *packed->scene;
    ASSERT_EQ(s.meshes()->size(), 3u);
    // The sphere and the small box are near and small: quantised. The box scaled by 300, 900
    // away, still fits: its error stretches by 300 but shrinks with distance by 900.
    for (const fb::Mesh* m : *s.meshes())
        EXPECT_EQ(m->format(), fb::VertexFormat::Quantized16);
    EXPECT_EQ(packed->view.vertices.size, 0u);
    EXPECT_GT(packed->view.indices16.size, 0u);

    RenderRequest request;
    std::optional<RenderResult> a = render_and_keep("float", plain->view, request);
    std::optional<RenderResult> b = render_and_keep("quantized", packed->view, request);
    ASSERT_TRUE(a && b);
    ASSERT_EQ(a->image.rgba.size(), b->image.rgba.size());
    size_t differing = 0, lit = 0;
    int largest = 0;
    for (size_t i = 0; i < a->image.rgba.size(); i += 4) {
        int d = 0;
        for (int c = 0; c < 3; ++c)
            d = std::max(d, std::abs(int(a->image.rgba[i + c]) - int(b->image.rgba[i + c])));
        differing += d > 0;
        largest = std::max(largest, d);
        lit += a->image.rgba[i] > 0;
    }
    EXPECT_GT(lit, 5000u);
    EXPECT_LE(largest, 2) << "a shade apart at most";
    EXPECT_LT(differing, lit / 100) << "under 1% of the lit pixels differ at all";
}

TEST_F(QuantizeRender, NearTheCameraAMeshStaysFloat) {
    // A box of 1000 whose near face is 2 in front of the camera: a step of its grid is 1/64
    // of a unit, several pixels there.
    const char* xml = R"(<world>
    <window width="512" height="512" />
    <camera><position x="0" y="0" z="502" /><lookAt x="0" y="0" z="0" /><up x="0" y="1" z="0" />
        <projection fov="60" near="1" far="2000" /></camera>
    <group><models><model file="box_1000_1.3d" /><model file="sphere_1_8_8.3d" /></models></group>
</world>
)";
    CompileOptions options;
    options.quantize = true;
    std::optional<Blob> blob = compile("near", xml, options);
    ASSERT_TRUE(blob);
    const fb::Scene& s = *blob->scene;
    ASSERT_EQ(s.meshes()->size(), 2u);
    EXPECT_EQ(s.meshes()->Get(0)->format(), fb::VertexFormat::Float32) << "the big box";
    EXPECT_EQ(s.meshes()->Get(1)->format(), fb::VertexFormat::Quantized16) << "the sphere";
    // Two formats: two batches, each one format.
    ASSERT_EQ(s.batches()->size(), 2u);
    EXPECT_NE(s.batches()->Get(0)->format(), s.batches()->Get(1)->format());
    RenderRequest request;
    EXPECT_TRUE(render_and_keep("near", blob->view, request));
}

TEST_F(QuantizeRender, DenseSphereTakesAtMostFifteenBytesATriangle) {
    const char* xml = R"(<world><window width="512" height="512" />
    <camera><position x="3" y="2" z="4" /><lookAt x="0" y="0" z="0" /><up x="0" y="1" z="0" /></camera>
    <group><models><model file="sphere_1_512_512.3d" /></models></group></world>
)";
    CompileOptions options;
    options.quantize = true;
    const std::string path = test::tmp_path("quantize_dense.xml");
    test::write_text(path, xml);
    Diagnostics diagnostics;
    const CompileResult q = compile_scene(path, diagnostics, options);
    ASSERT_FALSE(q.blob.empty()) << diagnostics.to_string();
    const CompileResult f = compile_scene(path, diagnostics);
    const double triangles = 2.0 * 512 * 511;
    EXPECT_LE(q.blob.size() / triangles, 15.0) << q.blob.size() << " bytes";
    EXPECT_GE(f.blob.size() / triangles, 27.0) << "float: 32-byte vertices and 32-bit indices";
    // Chunks of at most 65536 vertices, commands one per chunk.
    Result<BlobView> view = view_blob(q.blob.data(), q.blob.size());
    ASSERT_TRUE(view) << view.error().what;
    const fb::Mesh& m = *view->scene->meshes()->Get(0);
    EXPECT_EQ(m.chunk_count(), view->scene->commands()->size());
    EXPECT_GE(m.chunk_count(), 4u);
    // Deterministic.
    EXPECT_TRUE(compile_scene(path, diagnostics, options).blob == q.blob);
}

} // namespace
} // namespace orrery
