#include "pack/compiled_scene.h"

#include "gpu_contract.h"
#include "pack/index_chunks.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace orrery {
namespace {

constexpr float kMaxErrorPixels = 0.25f;
// Steps of a quantised position per axis, as the vertex shader decodes it.
constexpr double kSteps = gpu::kQuantizedSteps;

// An upper bound of how much `m` can stretch a vector: its Frobenius norm bounds its largest
// singular value, and the bound of a product is at most the product of the bounds.
float stretch_bound(const glm::mat4& m) {
    const glm::mat3 a(m);
    return std::sqrt(glm::dot(a[0], a[0]) + glm::dot(a[1], a[1]) + glm::dot(a[2], a[2]));
}

// Per node, a bound of its world matrix's stretch at any time: a static node's from its world;
// an animated one's from its parent's times its Matrix ops' (spins and curves are rotations
// and translations, which stretch nothing).
std::vector<float> node_stretch(const FlatScene& flat) {
    std::vector<float> out(flat.nodes.size(), 1.0f);
    for (size_t i = 0; i < flat.nodes.size(); ++i) {
        const FlatNode& n = flat.nodes[i];
        if (n.ops.empty()) {
            out[i] = stretch_bound(n.world);
            continue;
        }
        float s = n.parent >= 0 ? out[n.parent] : 1.0f;
        for (const AnimOp& op : n.ops)
            if (op.kind == AnimKind::Matrix) s *= stretch_bound(op.matrix);
        out[i] = s;
    }
    return out;
}

float distance_to_box(const glm::vec3& p, const Bounds& b) {
    const glm::vec3 nearest = glm::clamp(p, b.min, b.max);
    return glm::length(p - nearest);
}

Bounds world_box(const Bounds& b, const glm::mat4& world) {
    Bounds out{glm::vec3(std::numeric_limits<float>::max()),
               glm::vec3(std::numeric_limits<float>::lowest())};
    for (int k = 0; k < 8; ++k) {
        const glm::vec3 corner((k & 1) ? b.max.x : b.min.x, (k & 2) ? b.max.y : b.min.y,
                               (k & 4) ? b.max.z : b.min.z);
        const glm::vec3 p(world * glm::vec4(corner, 1.0f));
        out.min = glm::min(out.min, p);
        out.max = glm::max(out.max, p);
    }
    return out;
}

// Whether 16-bit positions in the mesh's bounds stay within a quarter of a pixel of the float
// ones wherever the scene's camera sees a draw of it: the half step of each axis, stretched by
// the draw's world matrix, against a pixel's size at the nearest the draw comes to the camera
// (its box for a static node; for an animated one the scene's box; never nearer than the near
// plane, in front of which nothing is drawn).
bool positions_fit(const Bounds& grid, const std::vector<const FlatDraw*>& draws,
                   const std::vector<float>& stretch, const QuantizeView& view) {
    const glm::vec3 half_step = (grid.max - grid.min) / (2.0f * float(kSteps));
    const float model_error = glm::length(half_step);
    const float pixels_per_unit_at_1 =
        view.height_pixels / (2.0f * std::tan(glm::radians(view.camera.fov_degrees) / 2.0f));
    for (const FlatDraw* d : draws) {
        const FlatNode& node = view.flat.nodes[d->node];
        const float distance = std::max(
            view.camera.near,
            node.ops.empty() ? distance_to_box(view.camera.position, world_box(grid, node.world))
                             : distance_to_box(view.camera.position, view.scene_bounds));
        const float error_pixels = model_error * stretch[d->node] * pixels_per_unit_at_1 / distance;
        if (!(error_pixels < kMaxErrorPixels)) return false;
    }
    return true;
}

bool uvs_in_unit_square(const Vertex* vertices, size_t count) {
    for (size_t i = 0; i < count; ++i)
        if (!(vertices[i].uv.x >= 0.0f && vertices[i].uv.x <= 1.0f && vertices[i].uv.y >= 0.0f &&
              vertices[i].uv.y <= 1.0f))
            return false;
    return true;
}

// The unit normal folded onto the octahedron and its lower half onto the upper's corners.
glm::vec2 octahedral(glm::vec3 n) {
    const float l1 = std::abs(n.x) + std::abs(n.y) + std::abs(n.z);
    if (!(l1 > 0.0f)) return {0.0f, 0.0f};
    n /= l1;
    if (n.z >= 0.0f) return {n.x, n.y};
    return {(1.0f - std::abs(n.y)) * (n.x >= 0.0f ? 1.0f : -1.0f),
            (1.0f - std::abs(n.x)) * (n.y >= 0.0f ? 1.0f : -1.0f)};
}

// Rounded to nearest by adding a half and truncating (lround was 15% of quantising a dense
// sphere: a libm call per component).
uint16_t unorm16(float fraction) {
    return static_cast<uint16_t>(std::clamp(fraction, 0.0f, 1.0f) * 65535.0f + 0.5f);
}

int16_t snorm16(float value) {
    const float scaled = std::clamp(value, -1.0f, 1.0f) * 32767.0f;
    return static_cast<int16_t>(scaled + (scaled >= 0.0f ? 0.5f : -0.5f));
}

// What quantize_vertex computes per mesh once: where the grid starts and 1 / its extent.
struct GridScale {
    glm::vec3 min, inverse_extent; // 0 on a flat axis
};

GridScale grid_scale(const Bounds& grid) {
    const glm::vec3 extent = grid.max - grid.min;
    glm::vec3 inverse(0.0f);
    for (int a = 0; a < 3; ++a)
        if (extent[a] > 0.0f) inverse[a] = 1.0f / extent[a];
    return {grid.min, inverse};
}

QuantizedVertex encode(const Vertex& v, const GridScale& g) {
    QuantizedVertex q;
    for (int a = 0; a < 3; ++a)
        q.position[a] = unorm16((v.position[a] - g.min[a]) * g.inverse_extent[a]);
    const glm::vec2 e = octahedral(v.normal);
    q.normal[0] = snorm16(e.x);
    q.normal[1] = snorm16(e.y);
    q.uv[0] = unorm16(v.uv.x);
    q.uv[1] = unorm16(v.uv.y);
    return q;
}

} // namespace

Bounds quantization_grid(const Bounds& b) {
    Bounds grid;
    for (int a = 0; a < 3; ++a) {
        const double extent = double(b.max[a]) - double(b.min[a]);
        if (!(extent > 0.0)) {
            grid.min[a] = grid.max[a] = b.min[a];
            continue;
        }
        // 65534 steps reach from min rounded down to the grid to max.
        const double step = std::exp2(std::ceil(std::log2(extent / 65534.0)));
        const double low = std::floor(double(b.min[a]) / step) * step;
        grid.min[a] = static_cast<float>(low);
        grid.max[a] = static_cast<float>(low + kSteps * step);
    }
    return grid;
}

QuantizedVertex quantize_vertex(const Vertex& v, const Bounds& grid) {
    return encode(v, grid_scale(grid));
}

QuantizeStats quantize_geometry(PackedGeometry& g, const std::vector<FlatDraw>& draws,
                                const QuantizeView& view) {
    QuantizeStats stats;
    std::vector<std::vector<const FlatDraw*>> draws_of(g.meshes.size());
    for (const FlatDraw& d : draws)
        draws_of[d.mesh].push_back(&d);
    const std::vector<float> stretch = node_stretch(view.flat);

    // Every mesh in turn: one that qualifies goes, in chunks, into the 16-bit arrays; the
    // others are laid out again one after another in the float ones.
    std::vector<MeshChunk> chunks;
    uint64_t float_vertices = 0, float_indices = 0;
    // Scratch for a primitive's float mesh, kept for the next one.
    std::vector<Vertex> scratch_vertices;
    std::vector<uint32_t> scratch_indices;
    for (size_t i = 0; i < g.meshes.size(); ++i) {
        MeshRange& range = g.meshes[i];
        PreparedMesh& mesh = g.float_meshes[i];
        const Vertex* vertices = mesh.mesh.vertices.data();
        const uint32_t* indices = mesh.mesh.indices.data();
        const Bounds grid = quantization_grid(range.bounds);
        bool fits = range.index_count > 0 && positions_fit(grid, draws_of[i], stretch, view);
        if (fits && mesh.primitive) {
            scratch_vertices.resize(std::max<size_t>(scratch_vertices.size(), range.vertex_count));
            scratch_indices.resize(std::max<size_t>(scratch_indices.size(), range.index_count));
            tessellate_into(*mesh.primitive, scratch_vertices.data(), scratch_indices.data());
            vertices = scratch_vertices.data();
            indices = scratch_indices.data();
        }
        // Texture coordinates are stored as fractions of 0..1: tiling ones keep floats.
        fits = fits && uvs_in_unit_square(vertices, range.vertex_count);
        if (!fits) {
            range.first_index = static_cast<uint32_t>(float_indices);
            range.base_vertex = static_cast<uint32_t>(float_vertices);
            range.first_chunk = static_cast<uint32_t>(chunks.size());
            range.chunk_count = 1;
            chunks.push_back(
                {range.first_index, range.index_count, range.base_vertex, range.vertex_count});
            float_indices += range.index_count;
            float_vertices += range.vertex_count;
            continue;
        }
        const IndexChunks cut = chunk_indices(indices, range.index_count, range.vertex_count);
        range.format = VertexFormat::Quantized16;
        range.bounds = grid;
        range.first_index = static_cast<uint32_t>(g.indices16.size());
        range.base_vertex = static_cast<uint32_t>(g.quantized_vertices.size());
        range.index_count = static_cast<uint32_t>(cut.indices.size());
        range.vertex_count = static_cast<uint32_t>(cut.vertices.size());
        range.first_chunk = static_cast<uint32_t>(chunks.size());
        range.chunk_count = static_cast<uint32_t>(cut.chunks.size());
        for (const IndexChunk& c : cut.chunks)
            chunks.push_back({range.first_index + c.first_index, c.index_count,
                              range.base_vertex + c.first_vertex, c.vertex_count});
        const GridScale scale = grid_scale(grid);
        const size_t first = g.quantized_vertices.size();
        g.quantized_vertices.resize(first + cut.vertices.size());
        QuantizedVertex* out = g.quantized_vertices.data() + first;
        for (size_t k = 0; k < cut.vertices.size(); ++k)
            out[k] = encode(vertices[cut.vertices[k]], scale);
        g.indices16.insert(g.indices16.end(), cut.indices.begin(), cut.indices.end());
        mesh = {}; // nothing of it is left to write into the float arrays
        ++stats.quantized_meshes;
    }
    g.chunks = std::move(chunks);
    g.vertex_count = float_vertices;
    g.index_count = float_indices;
    stats.float_meshes = g.meshes.size() - stats.quantized_meshes;
    return stats;
}

} // namespace orrery
