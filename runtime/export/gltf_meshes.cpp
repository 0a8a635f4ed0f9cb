// Meshes: the blob's vertex and index ranges as glTF accessors (quantised vertices decoded to
// float, texture coordinates turned to glTF's top-left origin), one glTF mesh per pair of a
// blob mesh and a material that some draw uses, sharing the mesh's accessors.
#include "export/gltf_internal.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace orrery::gltf {
namespace {

// Octahedral normals in 12 of their 16 bits (at most 0.048 degrees off on the demo, which
// per-vertex lighting does not show; fewer low bits for the codec to store), positions with
// 16-bit mantissas.
constexpr int kNormalBits = 12;
constexpr int kPositionBits = 16;

void push_vertex(FloatMesh& out, const glm::vec3& p, glm::vec3 n, float u, float v) {
    const float length = glm::length(n);
    n = length > 0 ? n / length : glm::vec3(0, 0, 1);
    out.positions.insert(out.positions.end(), {p.x, p.y, p.z});
    out.normals.insert(out.normals.end(), {n.x, n.y, n.z});
    out.texcoords.insert(out.texcoords.end(), {u, 1.0f - v}); // glTF: v = 0 at the top
}

glm::vec3 octahedral_normal(int16_t x16, int16_t y16) {
    const float x = std::max(float(x16) / 32767.0f, -1.0f);
    const float y = std::max(float(y16) / 32767.0f, -1.0f);
    glm::vec3 n(x, y, 1.0f - std::fabs(x) - std::fabs(y));
    if (n.z < 0) {
        const float nx = (1.0f - std::fabs(n.y)) * (n.x >= 0 ? 1.0f : -1.0f);
        const float ny = (1.0f - std::fabs(n.x)) * (n.y >= 0 ? 1.0f : -1.0f);
        n.x = nx, n.y = ny;
    }
    return n;
}

FloatMesh float_mesh(const BlobView& blob, const fb::Mesh& mesh) {
    FloatMesh out;
    for (uint32_t i = 0; i < mesh.vertex_count(); ++i) {
        const fb::Vertex& v = blob.vertices[mesh.base_vertex() + i];
        push_vertex(out, {v.position().x(), v.position().y(), v.position().z()},
                    {v.normal().x(), v.normal().y(), v.normal().z()}, v.uv()->Get(0),
                    v.uv()->Get(1));
    }
    for (uint32_t i = 0; i < mesh.index_count(); ++i)
        out.indices.push_back(blob.indices[mesh.first_index() + i]);
    return out;
}

// As the vertex shader decodes them (docs/blob-format.md: min + q * (max - min) / 65535).
FloatMesh quantized_mesh(const BlobView& blob, const fb::Scene& scene, const fb::Mesh& mesh) {
    FloatMesh out;
    const glm::vec3 lo(mesh.bounds().min().x(), mesh.bounds().min().y(), mesh.bounds().min().z());
    const glm::vec3 hi(mesh.bounds().max().x(), mesh.bounds().max().y(), mesh.bounds().max().z());
    const glm::vec3 step = (hi - lo) / 65535.0f;
    for (uint32_t i = 0; i < mesh.vertex_count(); ++i) {
        const fb::QuantizedVertex& q = blob.quantized_vertices[mesh.base_vertex() + i];
        const glm::vec3 p =
            lo + glm::vec3(q.position()->Get(0), q.position()->Get(1), q.position()->Get(2)) * step;
        push_vertex(out, p, octahedral_normal(q.normal()->Get(0), q.normal()->Get(1)),
                    q.uv()->Get(0) / 65535.0f, q.uv()->Get(1) / 65535.0f);
    }
    // Each chunk's indices count from the chunk's base_vertex (absolute).
    for (uint32_t c = 0; c < mesh.chunk_count(); ++c) {
        const fb::MeshChunk& chunk = *scene.mesh_chunks()->Get(mesh.first_chunk() + c);
        const uint32_t base = chunk.base_vertex() - mesh.base_vertex();
        for (uint32_t i = 0; i < chunk.index_count(); ++i)
            out.indices.push_back(base + blob.indices16[chunk.first_index() + i]);
    }
    return out;
}

void set_position_bounds(tinygltf::Accessor& accessor, const std::vector<float>& positions) {
    glm::vec3 lo(FLT_MAX), hi(-FLT_MAX);
    for (size_t i = 0; i + 2 < positions.size(); i += 3)
        for (int k = 0; k < 3; ++k)
            lo[k] = std::min(lo[k], positions[i + k]), hi[k] = std::max(hi[k], positions[i + k]);
    accessor.minValues = {lo.x, lo.y, lo.z};
    accessor.maxValues = {hi.x, hi.y, hi.z};
}

// Positions through the exponential filter: floats whose x, y and z share one exponent and
// keep kPositionBits bits of mantissa, an error of at most 2^(1 - kPositionBits) of the largest
// coordinate; min and max are the values a reader decodes.
std::vector<uint32_t> filtered_positions(const std::vector<float>& p,
                                         tinygltf::Accessor& accessor) {
    std::vector<uint32_t> out = exponential3(p, kPositionBits);
    std::vector<float> decoded = decoded_exponential3(out);
    set_position_bounds(accessor, decoded);
    return out;
}

bool in_unit_square(const std::vector<float>& uv) {
    return std::all_of(uv.begin(), uv.end(), [](float x) { return x >= 0.0f && x <= 1.0f; });
}

} // namespace

int add_buffer_view(Builder& b, const void* bytes, size_t size, int target) {
    b.bin.resize((b.bin.size() + 3) & ~size_t(3), 0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = b.bin.size();
    view.byteLength = size;
    view.target = target;
    const uint8_t* p = static_cast<const uint8_t*>(bytes);
    b.bin.insert(b.bin.end(), p, p + size);
    b.model.bufferViews.push_back(std::move(view));
    return int(b.model.bufferViews.size() - 1);
}

int add_accessor(Builder& b, const void* bytes, size_t count, int component_type, int type,
                 int target) {
    const size_t size = count * size_t(tinygltf::GetComponentSizeInBytes(component_type)) *
                        size_t(tinygltf::GetNumComponentsInType(type));
    tinygltf::Accessor accessor;
    accessor.bufferView = add_buffer_view(b, bytes, size, target);
    accessor.componentType = component_type;
    accessor.type = type;
    accessor.count = count;
    b.model.accessors.push_back(std::move(accessor));
    return int(b.model.accessors.size() - 1);
}

void MeshTable::add_compressed(Attributes& a, const FloatMesh& m) {
    const size_t n = m.positions.size() / 3;
    tinygltf::Accessor bounds;
    const std::vector<uint32_t> p = filtered_positions(m.positions, bounds);
    a.position = add_meshopt_accessor(builder_, p.data(), n, 12, TINYGLTF_COMPONENT_TYPE_FLOAT,
                                      TINYGLTF_TYPE_VEC3, MeshoptFilter::Exponential,
                                      TINYGLTF_TARGET_ARRAY_BUFFER);
    builder_.model.accessors[a.position].minValues = bounds.minValues;
    builder_.model.accessors[a.position].maxValues = bounds.maxValues;
    std::vector<float> xyzw;
    for (size_t i = 0; i < n; ++i)
        xyzw.insert(xyzw.end(),
                    {m.normals[i * 3], m.normals[i * 3 + 1], m.normals[i * 3 + 2], 0.0f});
    const std::vector<int16_t> normals = octahedral(xyzw, kNormalBits);
    a.normal = add_meshopt_accessor(builder_, normals.data(), n, 8, TINYGLTF_COMPONENT_TYPE_SHORT,
                                    TINYGLTF_TYPE_VEC3, MeshoptFilter::Octahedral,
                                    TINYGLTF_TARGET_ARRAY_BUFFER);
    builder_.model.accessors[a.normal].normalized = true;
    if (in_unit_square(m.texcoords)) {
        std::vector<uint16_t> uv;
        for (float x : m.texcoords)
            uv.push_back(uint16_t(std::lround(x * 65535.0f)));
        a.texcoord = add_meshopt_accessor(
            builder_, uv.data(), n, 4, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_VEC2,
            MeshoptFilter::None, TINYGLTF_TARGET_ARRAY_BUFFER);
        builder_.model.accessors[a.texcoord].normalized = true;
    } else {
        a.texcoord = add_meshopt_accessor(builder_, m.texcoords.data(), n, 8,
                                          TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2,
                                          MeshoptFilter::None, TINYGLTF_TARGET_ARRAY_BUFFER);
    }
    if (n <= 65535) {
        const std::vector<uint16_t> small(m.indices.begin(), m.indices.end());
        a.indices = add_meshopt_accessor(
            builder_, small.data(), small.size(), 2, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
            TINYGLTF_TYPE_SCALAR, MeshoptFilter::None, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    } else {
        a.indices = add_meshopt_accessor(builder_, m.indices.data(), m.indices.size(), 4,
                                         TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR,
                                         MeshoptFilter::None, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    }
}

const MeshTable::Attributes& MeshTable::attributes(uint32_t index) {
    const fb::Scene& scene = *blob_.scene;
    if (attributes_.empty()) attributes_.resize(scene.meshes()->size());
    Attributes& a = attributes_[index];
    if (a.position >= 0) return a;
    const fb::Mesh& mesh = *scene.meshes()->Get(index);
    const FloatMesh m = mesh.format() == fb::VertexFormat::Float32
                            ? float_mesh(blob_, mesh)
                            : quantized_mesh(blob_, scene, mesh);
    if (builder_.compress) {
        add_compressed(a, m);
        return a;
    }
    const size_t n = mesh.vertex_count();
    a.position = add_accessor(builder_, m.positions.data(), n, TINYGLTF_COMPONENT_TYPE_FLOAT,
                              TINYGLTF_TYPE_VEC3, TINYGLTF_TARGET_ARRAY_BUFFER);
    set_position_bounds(builder_.model.accessors[a.position], m.positions);
    a.normal = add_accessor(builder_, m.normals.data(), n, TINYGLTF_COMPONENT_TYPE_FLOAT,
                            TINYGLTF_TYPE_VEC3, TINYGLTF_TARGET_ARRAY_BUFFER);
    a.texcoord = add_accessor(builder_, m.texcoords.data(), n, TINYGLTF_COMPONENT_TYPE_FLOAT,
                              TINYGLTF_TYPE_VEC2, TINYGLTF_TARGET_ARRAY_BUFFER);
    if (n <= 65535) { // 65535 itself is the primitive restart value glTF forbids
        const std::vector<uint16_t> small(m.indices.begin(), m.indices.end());
        a.indices = add_accessor(builder_, small.data(), small.size(),
                                 TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_SCALAR,
                                 TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    } else {
        a.indices = add_accessor(builder_, m.indices.data(), m.indices.size(),
                                 TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR,
                                 TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    }
    return a;
}

int MeshTable::mesh_for(uint32_t mesh, uint32_t material) {
    const uint64_t key = uint64_t(mesh) << 32 | material;
    if (auto found = meshes_.find(key); found != meshes_.end()) return found->second;
    const Attributes& a = attributes(mesh);
    tinygltf::Primitive primitive;
    primitive.attributes = {
        {"POSITION", a.position}, {"NORMAL", a.normal}, {"TEXCOORD_0", a.texcoord}};
    primitive.indices = a.indices;
    primitive.material = int(material);
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    tinygltf::Mesh out;
    out.name = "mesh " + std::to_string(mesh) + " material " + std::to_string(material);
    if (const auto* sources = blob_.scene->mesh_sources(); sources && mesh < sources->size())
        out.name = utf8_text(sources->Get(mesh)->string_view()) + " (" + out.name + ")";
    out.primitives.push_back(std::move(primitive));
    builder_.model.meshes.push_back(std::move(out));
    return meshes_[key] = int(builder_.model.meshes.size() - 1);
}

} // namespace orrery::gltf
