// The glTF exporter's parts, shared by its files (not part of the module's interface): the
// model being built, with its one binary buffer, and one function per concern.
#pragma once

#include "export/gltf_export.h"
#include "result.h"
#include "text/utf8_text.h"

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <tiny_gltf.h>

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace orrery::gltf {

// How EXT_meshopt_compression decodes a buffer view (its `mode` and `filter`).
enum class MeshoptMode { Attributes, Triangles };
enum class MeshoptFilter { None, Octahedral, Quaternion, Exponential };

// A buffer view whose bytes are meshopt-encoded in buffer 0 and decode into the fallback
// buffer (buffer 1), where the view itself lies (tinygltf 2.7 writes no bufferView or buffer
// extensions, so they are added to its JSON afterwards: gltf_json.cpp).
struct MeshoptView {
    int buffer_view = -1;
    size_t offset = 0, length = 0; // the encoded bytes in buffer 0
    size_t stride = 0, count = 0;  // the decoded elements
    MeshoptMode mode = MeshoptMode::Attributes;
    MeshoptFilter filter = MeshoptFilter::None;
};

// The model and its binary buffer, filled in by the functions below in a fixed order.
struct Builder {
    tinygltf::Model model;
    std::vector<uint8_t> bin; // buffer 0
    bool compress = false;    // GltfExportOptions::compress_mesh
    size_t fallback_size = 0; // the decoded views' bytes (buffer 1)
    std::vector<MeshoptView> meshopt;
};

// Blob text as the UTF-8 that JSON requires (nlohmann::json, inside tinygltf, throws on
// anything else): text/utf8_text.h.
using orrery::utf8_text;

// A file name as a relative URI reference: every byte but A-Z a-z 0-9 - . _ ~ percent-encoded
// (a space, a quote, a byte of a non-ASCII name), as glTF's `uri` must be.
std::string uri_of_file_name(std::string_view name);

// Appends `bytes` to the buffer (4-byte aligned) as a new buffer view; returns its index.
int add_buffer_view(Builder& b, const void* bytes, size_t size, int target);

// A new accessor over a new buffer view of `count` elements; returns its index.
int add_accessor(Builder& b, const void* bytes, size_t count, int component_type, int type,
                 int target);

// Encodes `count` elements of `stride` bytes (already filtered when `filter` is not None) as
// a new meshopt-compressed buffer view; returns its index. Vertex attributes (`target`
// ARRAY_BUFFER) get the stride as their byteStride.
int add_meshopt_view(Builder& b, const void* bytes, size_t count, size_t stride, MeshoptMode mode,
                     MeshoptFilter filter, int target);

// A new accessor over a new meshopt buffer view (add_meshopt_view); returns its index.
int add_meshopt_accessor(Builder& b, const void* bytes, size_t count, size_t stride,
                         int component_type, int type, MeshoptFilter filter, int target);

// The filters' encodings (meshoptimizer's), 4 floats in per element: unit vectors as
// octahedral 16-bit snorm x, y (z, w as the filter leaves them), unit quaternions as 16-bit
// components, vectors of 3 as 8-bit exponent and `bits`-bit mantissas (12 bytes each).
std::vector<int16_t> octahedral(const std::vector<float>& xyzw, int bits);
std::vector<int16_t> quaternions(const std::vector<float>& xyzw, int bits);
std::vector<uint32_t> exponential3(const std::vector<float>& xyz, int bits);
// What a reader decodes of exponential3's output.
std::vector<float> decoded_exponential3(std::vector<uint32_t> encoded);

// The serialised model with what tinygltf does not write: EXT_meshopt_compression on the
// buffer views and the two buffers (buffer 0 as the .glb's chunk or at `bin_uri`), numbers as
// the shortest text that reads back to the same float32; the .glb when `binary`, else the
// .gltf's JSON. An error when the JSON cannot be made.
Result<std::vector<uint8_t>> compact_gltf(const std::string& tinygltf_json, const Builder& b,
                                          bool binary, const std::string& bin_uri);

// A translation, rotation and scale whose product is a matrix (or part of one).
struct Trs {
    glm::dvec3 translation{0.0};
    glm::dquat rotation{1.0, 0.0, 0.0, 0.0};
    glm::dvec3 scale{1.0};
};

// An affine matrix as one TRS (when its columns are orthogonal) or two, applied first to
// last (T R S of the first, then the rotation of the second: a singular value decomposition),
// whose product is the matrix. False when the matrix is not affine.
bool decompose(const glm::dmat4& m, std::vector<Trs>& out);

// Sets a node's TRS fields, leaving out the identity ones.
void set_trs(tinygltf::Node& node, const Trs& trs);

// Materials (and the textures they use, as PNG images) in the blob's order. An error when a
// texture cannot be decoded.
Result<void> add_materials(Builder& b, const fb::Scene& scene, const BlobView& blob);

// A blob mesh's vertices as glTF reads them (texture coordinates with v = 0 at the top).
struct FloatMesh {
    std::vector<float> positions, normals, texcoords; // 3, 3, 2 per vertex
    std::vector<uint32_t> indices;                    // relative to the mesh's first vertex
};

// One accessor set per blob mesh; glTF meshes per (mesh, material) pair, made on demand.
class MeshTable {
  public:
    MeshTable(Builder& b, const BlobView& blob) : builder_(b), blob_(blob) {}
    // The glTF mesh drawing blob mesh `mesh` with material `material`.
    int mesh_for(uint32_t mesh, uint32_t material);

  private:
    struct Attributes {
        int position = -1, normal = -1, texcoord = -1, indices = -1;
    };
    const Attributes& attributes(uint32_t mesh);
    // Quantised and meshopt-encoded (Builder::compress).
    void add_compressed(Attributes& a, const FloatMesh& m);
    Builder& builder_;
    const BlobView& blob_;
    std::vector<Attributes> attributes_;
    std::map<uint64_t, int> meshes_; // (mesh << 32 | material) -> glTF mesh
};

// What the animation sampler needs of a blob node's glTF nodes.
struct OpNode {
    uint32_t blob_node = 0;
    uint32_t op = 0; // index among the node's ops
    int gltf = -1;   // the glTF node the op's channels target
};

// The node hierarchy: every blob node as a chain of TRS nodes (its static matrix, or each of
// its ops), draws as meshes on it, lights and the camera. Fills `animated` with the glTF node
// of each Spin and Curve op. An error when a matrix cannot be written.
Result<void> add_nodes(Builder& b, const fb::Scene& scene, const BlobView& blob,
                       std::vector<OpNode>& animated, GltfExportStats& stats);

// The animation: one glTF animation whose channels drive the Spin and Curve op nodes. An error
// when it would take more keyframes than the exporter writes.
Result<void> add_animation(Builder& b, const fb::Scene& scene, const std::vector<OpNode>& animated,
                           const GltfExportOptions& options, GltfExportStats& stats);

// Helpers over the blob's plain structs.
glm::dmat4 to_dmat4(const fb::Mat4& m);
glm::dvec3 to_dvec3(const fb::Vec3& v);
tinygltf::Value number_array(std::initializer_list<double> values);

} // namespace orrery::gltf
