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

// The model and its binary buffer, filled in by the functions below in a fixed order.
struct Builder {
    tinygltf::Model model;
    std::vector<uint8_t> bin; // buffer 0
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
