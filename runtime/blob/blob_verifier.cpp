#include "blob/blob.h"
#include "blob/texture_verifier.h"

#include "blob_layout.h"
#include "gpu_contract.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace orrery {
namespace {

using gpu::kCommandAlignment;
using gpu::kMaxChunkVertices;
using gpu::kMaxLights;
using gpu::kMaxWindowSize;

std::string item(const char* what, size_t index) {
    return std::string(what) + " " + std::to_string(index);
}

bool finite(const fb::Vec3& v) {
    return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

bool finite(const fb::Vec4& v) {
    return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()) &&
           std::isfinite(v.w());
}

bool finite(const fb::Mat4& m) {
    for (uint32_t i = 0; i < 16; ++i)
        if (!std::isfinite(m.m()->Get(i))) return false;
    return true;
}

bool finite(const fb::Bounds& b) {
    return finite(b.min()) && finite(b.max());
}

Result<void> verify_header(const BlobView& v) {
    const fb::Scene& s = *v.scene;
    if (!s.window() || !s.camera() || !s.vertices() || !s.indices() || !s.quantized_vertices() ||
        !s.indices16() || !s.texels() || !s.meshes() || !s.mesh_chunks() || !s.nodes() ||
        !s.materials() || !s.draws() || !s.commands() || !s.batches() || !s.anim_ops() ||
        !s.matrices() || !s.curve_points() || !s.lights() || !s.textures() || !s.texture_levels())
        return Error{"a required table is missing"};
    const fb::Window& w = *s.window();
    if (w.width() < 1 || w.height() < 1 || w.width() > kMaxWindowSize ||
        w.height() > kMaxWindowSize)
        return Error{"the window size is out of range"};
    const fb::Camera& c = *s.camera();
    if (!finite(c.position()) || !finite(c.look_at()) || !finite(c.up()) ||
        !(c.fov_y_degrees() > 0 && c.fov_y_degrees() < 180) || !(c.near() > 0) ||
        !(c.far() > c.near()))
        return Error{"the camera is invalid"};
    // FlatBuffers does not align an empty vector (ForceVectorAlignment ignores it).
    if (s.commands()->size() &&
        reinterpret_cast<uintptr_t>(s.commands()->Data()) % kCommandAlignment)
        return Error{"the command list is not 16-byte aligned"};
    return {};
}

// The largest of `count` indices (0 for none). Branch-free, so that the compiler vectorises
// it (pmaxud, eight lanes with AVX2 where the CPU has it) and a large mesh's indices are
// checked at memory speed; docs/BENCHMARKS.md has the figure.
#if defined(__x86_64__) && defined(__GNUC__)
__attribute__((target_clones("avx2", "default")))
#endif
uint32_t
max_index(const uint32_t* indices, size_t count) {
    uint32_t largest = 0;
    for (size_t k = 0; k < count; ++k)
        largest = std::max(largest, indices[k]);
    return largest;
}

#if defined(__x86_64__) && defined(__GNUC__)
__attribute__((target_clones("avx2", "default")))
#endif
uint32_t
max_index(const uint16_t* indices, size_t count) {
    uint16_t largest = 0;
    for (size_t k = 0; k < count; ++k)
        largest = std::max(largest, indices[k]);
    return largest;
}

// The index and vertex counts of a mesh's format's arrays, and the largest index of a range.
struct FormatArrays {
    uint64_t indices = 0, vertices = 0;
    const uint32_t* indices32 = nullptr;
    const uint16_t* indices16 = nullptr;
    uint32_t largest(uint32_t first, uint32_t count) const {
        return indices32 ? max_index(indices32 + first, count)
                         : max_index(indices16 + first, count);
    }
};

// Each chunk draws whole triangles inside its mesh's ranges, one after another, with indices
// below its own vertex count; together they are the mesh.
Result<void> verify_chunks(const fb::Scene& s, const fb::Mesh& m, const FormatArrays& a,
                           uint32_t i) {
    const auto& chunks = *s.mesh_chunks();
    if (m.chunk_count() < 1 || uint64_t(m.first_chunk()) + m.chunk_count() > chunks.size())
        return Error{item("mesh", i) + " has a chunk range outside the chunk table"};
    uint64_t next_index = m.first_index();
    for (uint32_t k = 0; k < m.chunk_count(); ++k) {
        const fb::MeshChunk& c = *chunks.Get(m.first_chunk() + k);
        if (c.first_index() != next_index || c.index_count() % 3)
            return Error{item("mesh", i) + " has chunks that do not follow one another"};
        next_index += c.index_count();
        if (next_index > uint64_t(m.first_index()) + m.index_count())
            return Error{item("mesh", i) + " has chunks that run past its indices"};
        if (c.base_vertex() < m.base_vertex() || uint64_t(c.base_vertex()) + c.vertex_count() >
                                                     uint64_t(m.base_vertex()) + m.vertex_count())
            return Error{item("mesh", i) + " has a chunk whose vertices are outside the mesh's"};
        if (m.format() == fb::VertexFormat::Quantized16 && c.vertex_count() > kMaxChunkVertices)
            return Error{item("mesh", i) +
                         " has a chunk of more vertices than 16-bit indices reach"};
        if (c.index_count() > 0 && a.largest(c.first_index(), c.index_count()) >= c.vertex_count())
            return Error{item("mesh", i) + " has an index past its chunk's vertices"};
    }
    if (next_index != uint64_t(m.first_index()) + m.index_count())
        return Error{item("mesh", i) + " has chunks that do not cover its indices"};
    return {};
}

Result<void> verify_meshes(const BlobView& v) {
    const fb::Scene& s = *v.scene;
    const auto& meshes = *s.meshes();
    const FormatArrays float32{v.indices.size, v.vertices.size, v.indices.data, nullptr};
    const FormatArrays quantized16{v.indices16.size, v.quantized_vertices.size, nullptr,
                                   v.indices16.data};
    for (uint32_t i = 0; i < meshes.size(); ++i) {
        const fb::Mesh& m = *meshes.Get(i);
        if (m.format() != fb::VertexFormat::Float32 && m.format() != fb::VertexFormat::Quantized16)
            return Error{item("mesh", i) + " has a vertex format this runtime does not know"};
        const FormatArrays& a = m.format() == fb::VertexFormat::Float32 ? float32 : quantized16;
        if (uint64_t(m.first_index()) + m.index_count() > a.indices || m.index_count() % 3)
            return Error{item("mesh", i) + " has an index range outside the index buffer"};
        if (uint64_t(m.base_vertex()) + m.vertex_count() > a.vertices)
            return Error{item("mesh", i) + " has a vertex range outside the vertex buffer"};
        // The bounds place a quantised mesh's vertices and bound every mesh for culling.
        if (!finite(m.bounds())) return Error{item("mesh", i) + " has bounds that are not finite"};
        if (Result<void> chunks = verify_chunks(s, m, a, i); !chunks) return chunks;
    }
    return {};
}

bool finite(float v) {
    return std::isfinite(v);
}

Result<void> verify_anim_op(const fb::Scene& s, const fb::AnimOp& op) {
    switch (op.kind()) {
    case fb::AnimOpKind::Matrix:
        if (op.index() >= s.matrices()->size())
            return Error{"refers to a matrix that does not exist"};
        if (!finite(*s.matrices()->Get(op.index()))) return Error{"has a non-finite matrix"};
        return {};
    case fb::AnimOpKind::Spin:
        if (!(op.period() > 0) || !finite(op.period()) || !finite(op.axis()) ||
            (op.axis().x() == 0 && op.axis().y() == 0 && op.axis().z() == 0))
            return Error{"is a rotation with no axis or no positive period"};
        return {};
    case fb::AnimOpKind::Curve:
        if (!(op.period() > 0) || !finite(op.period()) || op.count() < 4 ||
            uint64_t(op.index()) + op.count() > s.curve_points()->size())
            return Error{
                "is a curve with fewer than 4 points, points outside the table, or no period"};
        for (uint32_t k = 0; k < op.count(); ++k)
            if (!finite(*s.curve_points()->Get(op.index() + k)))
                return Error{"has a non-finite point"};
        return {};
    }
    return Error{"has an unknown kind"};
}

// The course's align tables: both or neither; each entry names a distinct aligned Curve op and
// a run of at least two finite unit-length up vectors inside course_up.
Result<void> verify_course_frames(const BlobView& v) {
    const fb::Scene& s = *v.scene;
    if (!s.course_frames() && !s.course_up()) return {};
    if (!s.course_frames() || !s.course_up())
        return Error{"the blob has one of the course align tables without the other"};
    std::vector<bool> seen(s.anim_ops()->size(), false);
    for (uint32_t i = 0; i < s.course_frames()->size(); ++i) {
        const fb::CourseFrames& f = *s.course_frames()->Get(i);
        const std::string name = item("course frame table", i);
        if (f.op() >= s.anim_ops()->size() || seen[f.op()])
            return Error{name + " refers to an animation op that does not exist or has one"};
        seen[f.op()] = true;
        const fb::AnimOp& op = *s.anim_ops()->Get(f.op());
        if (op.kind() != fb::AnimOpKind::Curve || !op.align())
            return Error{name + " refers to an op that is not an aligned curve"};
        if (f.count() < 2 || uint64_t(f.first()) + f.count() > s.course_up()->size())
            return Error{name + " has fewer than 2 up vectors or some outside the table"};
        for (uint32_t k = 0; k < f.count(); ++k) {
            const fb::Vec3& up = *s.course_up()->Get(f.first() + k);
            const double length2 =
                double(up.x()) * up.x() + double(up.y()) * up.y() + double(up.z()) * up.z();
            if (!finite(up) || !(std::fabs(length2 - 1.0) < 1e-3))
                return Error{name + " has an up vector that is not a finite unit vector"};
        }
    }
    return {};
}

// The per-op path segments, when present: one per op, and non-zero only on a Curve op, at most
// gpu::kMaxPathSegments.
Result<void> verify_path_segments(const BlobView& v) {
    const fb::Scene& s = *v.scene;
    if (!s.path_segments()) return {};
    if (s.path_segments()->size() != s.anim_ops()->size())
        return Error{"the blob's path segment table does not have one entry per animation op"};
    for (uint32_t i = 0; i < s.path_segments()->size(); ++i) {
        const uint32_t segments = s.path_segments()->Get(i);
        if (segments == 0) continue;
        if (s.anim_ops()->Get(i)->kind() != fb::AnimOpKind::Curve ||
            segments > gpu::kMaxPathSegments)
            return Error{item("path segment entry", i) +
                         " is on an op that is not a curve or asks for too many segments"};
    }
    return {};
}

// The per-draw axis lengths, when present: one per draw, each 0 or finite and positive.
Result<void> verify_draw_axes(const BlobView& v) {
    const fb::Scene& s = *v.scene;
    if (!s.draw_axes()) return {};
    if (s.draw_axes()->size() != s.draws()->size())
        return Error{"the blob's draw axes table does not have one entry per draw"};
    for (uint32_t i = 0; i < s.draw_axes()->size(); ++i) {
        const float length = s.draw_axes()->Get(i);
        if (length != 0.0f && !(std::isfinite(length) && length > 0.0f))
            return Error{item("draw axes entry", i) + " is not 0 or a finite positive length"};
    }
    return {};
}

// The per-light spot falloff, when present: one per light; on a spot an exponent in GL's
// range and an outer cutoff from the cutoff to 90 degrees; on any other light exponent 0 and
// the light's own cutoff (no falloff).
Result<void> verify_light_spots(const BlobView& v) {
    const fb::Scene& s = *v.scene;
    if (!s.light_spots()) return {};
    if (s.light_spots()->size() != s.lights()->size())
        return Error{"the blob's light spot table does not have one entry per light"};
    for (uint32_t i = 0; i < s.light_spots()->size(); ++i) {
        const fb::LightSpot& spot = *s.light_spots()->Get(i);
        const fb::Light& light = *s.lights()->Get(i);
        const float cutoff = light.cutoff_degrees(), outer = spot.outer_cutoff_degrees();
        const bool valid = light.type() == fb::LightType::Spot
                               ? spot.exponent() >= 0 && spot.exponent() <= gpu::kMaxSpotExponent &&
                                     outer >= cutoff && outer <= 90
                               : spot.exponent() == 0 && outer == cutoff;
        if (!valid)
            return Error{item("light spot entry", i) +
                         " has an exponent or outer cutoff out of range for its light"};
    }
    return {};
}

// Whether `c` draws exactly one of mesh `m`'s chunks (the chunks are in index order).
bool draws_a_chunk(const fb::Scene& s, const fb::Mesh& m, const fb::DrawCommand& c) {
    const auto& chunks = *s.mesh_chunks();
    uint32_t lo = m.first_chunk(), hi = m.first_chunk() + m.chunk_count();
    while (lo < hi) {
        const uint32_t mid = lo + (hi - lo) / 2;
        if (chunks.Get(mid)->first_index() < c.first_index())
            lo = mid + 1;
        else
            hi = mid;
    }
    if (lo == m.first_chunk() + m.chunk_count()) return false;
    const fb::MeshChunk& chunk = *chunks.Get(lo);
    return chunk.first_index() == c.first_index() && chunk.index_count() == c.count() &&
           c.base_vertex() >= 0 && static_cast<uint32_t>(c.base_vertex()) == chunk.base_vertex();
}

Result<void> verify_nodes_and_draws(const BlobView& v) {
    const fb::Scene& s = *v.scene;
    const auto& nodes = *s.nodes();
    bool animated_seen = false;
    for (uint32_t i = 0; i < nodes.size(); ++i) {
        const fb::Node& n = *nodes.Get(i);
        if (n.parent() < -1 || n.parent() >= static_cast<int64_t>(i))
            return Error{item("node", i) + " has a parent that does not come before it"};
        if (!finite(n.world())) return Error{item("node", i) + " has a non-finite matrix"};
        const bool animated = n.op_count() > 0;
        if (!animated && animated_seen)
            return Error{item("node", i) + " is static but comes after an animated node"};
        animated_seen = animated_seen || animated;
        if (uint64_t(n.first_op()) + n.op_count() > s.anim_ops()->size())
            return Error{item("node", i) + " has animation ops outside the op table"};
        for (uint32_t k = 0; k < n.op_count(); ++k) {
            const Result<void> op = verify_anim_op(s, *s.anim_ops()->Get(n.first_op() + k));
            if (!op) return Error{item("node", i) + ": an animation op " + op.error().what};
        }
    }
    const auto& textures = *s.textures();
    const auto& materials = *s.materials();
    for (uint32_t i = 0; i < materials.size(); ++i) {
        const fb::Material& m = *materials.Get(i);
        if (m.texture() < -1 || m.texture() >= static_cast<int64_t>(textures.size()))
            return Error{item("material", i) + " refers to a texture that does not exist"};
        // Lit colours may pass 1 (only the lighting sum is clamped) but must be numbers.
        if (!finite(m.diffuse()) || !finite(m.ambient()) || !finite(m.specular()) ||
            !finite(m.emissive()) || !finite(m.color()) || !std::isfinite(m.shininess()))
            return Error{item("material", i) + " has a colour or shininess that is not finite"};
    }
    const auto& draws = *s.draws();
    const auto& commands = *s.commands();
    if (commands.size() != draws.size()) return Error{"the draw and command counts differ"};
    for (uint32_t i = 0; i < draws.size(); ++i) {
        const fb::Draw& d = *draws.Get(i);
        if (d.node() >= nodes.size() || d.mesh() >= s.meshes()->size() ||
            d.material() >= materials.size())
            return Error{item("draw", i) +
                         " refers to a node, mesh or material that does not exist"};
        // The command must draw exactly a chunk of its mesh: what verify_meshes proved safe.
        const fb::Mesh& m = *s.meshes()->Get(d.mesh());
        const fb::DrawCommand& c = *commands.Get(i);
        if (!draws_a_chunk(s, m, c) || c.instance_count() != 1 || c.base_instance() != i)
            return Error{item("draw command", i) + " does not match a chunk of its mesh"};
    }
    return {};
}

// The inspector's tables, each optional (older blobs lack them): one entry per node or draw,
// every file index inside source_files.
Result<void> verify_source_files(const BlobView& v) {
    const fb::Scene& s = *v.scene;
    const size_t files = s.source_files() ? s.source_files()->size() : 0;
    auto check = [files](const flatbuffers::Vector<uint32_t>* table, size_t expected,
                         const char* what) -> Result<void> {
        if (!table) return {};
        if (table->size() != expected)
            return Error{std::string("the ") + what + " table does not have one entry per " +
                         (std::string(what) == "node file" ? "node" : "draw")};
        for (uint32_t i = 0; i < table->size(); ++i)
            if (table->Get(i) >= files)
                return Error{item(what, i) + " refers to a source file that does not exist"};
        return {};
    };
    if (Result<void> nodes = check(s.node_files(), s.nodes()->size(), "node file"); !nodes)
        return nodes;
    if (Result<void> draws = check(s.draw_files(), s.draws()->size(), "draw file"); !draws)
        return draws;
    if (s.node_transforms() && s.node_transforms()->size() != s.nodes()->size())
        return Error{"the node transform table does not have one entry per node"};
    return {};
}

// The names of groups and models: absent all together, or a string table and one entry per
// node and per draw, each -1 or an index into it.
Result<void> verify_names(const BlobView& v) {
    const fb::Scene& s = *v.scene;
    if (!s.names() && !s.node_names() && !s.draw_names()) return {};
    if (!s.names() || !s.node_names() || !s.draw_names())
        return Error{
            "the name tables are incomplete: names, node names and draw names go together"};
    const int64_t names = s.names()->size();
    auto check = [names](const flatbuffers::Vector<int32_t>& table, size_t expected,
                         const char* what, const char* per) -> Result<void> {
        if (table.size() != expected)
            return Error{std::string("the ") + what + " table does not have one entry per " + per};
        for (uint32_t i = 0; i < table.size(); ++i)
            if (table.Get(i) < -1 || table.Get(i) >= names)
                return Error{item(what, i) + " refers to a name that does not exist"};
        return {};
    };
    if (Result<void> nodes = check(*s.node_names(), s.nodes()->size(), "node name", "node"); !nodes)
        return nodes;
    return check(*s.draw_names(), s.draws()->size(), "draw name", "draw");
}

Result<void> verify_batches(const BlobView& v) {
    const fb::Scene& s = *v.scene;
    const auto& batches = *s.batches();
    uint64_t next = 0;
    for (uint32_t i = 0; i < batches.size(); ++i) {
        const fb::Batch& b = *batches.Get(i);
        if (b.pipeline() != fb::Pipeline::Wireframe && b.pipeline() != fb::Pipeline::Lit &&
            b.pipeline() != fb::Pipeline::LitLines)
            return Error{item("batch", i) + " uses a pipeline this runtime does not know"};
        if (b.texture() < -1 || b.texture() >= static_cast<int64_t>(s.textures()->size()))
            return Error{item("batch", i) + " refers to a texture that does not exist"};
        if (b.first_command() != next)
            return Error{item("batch", i) + " does not start where the previous batch ends"};
        next = uint64_t(b.first_command()) + b.command_count();
        if (next > s.commands()->size())
            return Error{item("batch", i) + " has a command range outside the command list"};
        // One batch is one vertex layout and one index type.
        for (uint32_t k = b.first_command(); k < next; ++k)
            if (s.meshes()->Get(s.draws()->Get(k)->mesh())->format() != b.format())
                return Error{item("batch", i) + " draws a mesh of another vertex format"};
    }
    if (next != s.commands()->size()) return Error{"some draw commands belong to no batch"};
    return {};
}

Result<void> verify_lights(const BlobView& v) {
    const fb::Scene& s = *v.scene;
    const auto& lights = *s.lights();
    if (lights.size() > kMaxLights)
        return Error{"the blob has " + std::to_string(lights.size()) + " lights, more than " +
                     std::to_string(kMaxLights)};
    for (uint32_t i = 0; i < lights.size(); ++i) {
        const fb::Light& l = *lights.Get(i);
        if (l.type() != fb::LightType::Point && l.type() != fb::LightType::Directional &&
            l.type() != fb::LightType::Spot)
            return Error{item("light", i) + " has an unknown type"};
        if (l.node() < -1 || l.node() >= static_cast<int64_t>(s.nodes()->size()))
            return Error{item("light", i) + " is on a node that does not exist"};
        if (!finite(l.position()) || !finite(l.direction()) ||
            !(l.cutoff_degrees() >= 0 && l.cutoff_degrees() <= 180))
            return Error{item("light", i) + " has a non-finite position, direction or cutoff"};
        if (!finite(l.diffuse()) || !finite(l.specular()) || !finite(l.ambient()))
            return Error{item("light", i) + " has a colour that is not finite"};
        // GL refuses negative factors; all three zero would divide by zero.
        const float k[3] = {l.constant_attenuation(), l.linear_attenuation(),
                            l.quadratic_attenuation()};
        if (!std::all_of(k, k + 3, [](float f) { return std::isfinite(f) && f >= 0; }) ||
            !(k[0] + k[1] + k[2] > 0))
            return Error{
                item("light", i) +
                " has an attenuation that is negative, not finite or zero at every distance"};
    }
    return {};
}

// A vector of structs must start where its elements may be read: the FlatBuffers Verifier
// checks a vector's length field (4 bytes) for alignment, not its elements, and TextureLevel,
// for one, holds 8-byte fields, so a table placed 4 bytes past an 8-byte boundary would be read
// through misaligned references (undefined behaviour). An empty vector has no element to read.
template <typename T> bool elements_aligned(const flatbuffers::Vector<const T*>* vector) {
    return !vector || vector->size() == 0 ||
           reinterpret_cast<uintptr_t>(vector->Data()) % alignof(T) == 0;
}

Result<void> verify_struct_alignment(const BlobView& v) {
    const fb::Scene& s = *v.scene;
    const fb::Skybox* sky = s.skybox();
    if (!elements_aligned(s.meshes()) || !elements_aligned(s.mesh_chunks()) ||
        !elements_aligned(s.nodes()) || !elements_aligned(s.materials()) ||
        !elements_aligned(s.draws()) || !elements_aligned(s.batches()) ||
        !elements_aligned(s.anim_ops()) || !elements_aligned(s.matrices()) ||
        !elements_aligned(s.curve_points()) || !elements_aligned(s.lights()) ||
        !elements_aligned(s.textures()) || !elements_aligned(s.texture_levels()) ||
        (sky && !elements_aligned(sky->levels())) ||
        (s.course_frames() && !elements_aligned(s.course_frames())) ||
        (s.course_up() && !elements_aligned(s.course_up())) ||
        (s.light_spots() && !elements_aligned(s.light_spots())))
        return Error{"the blob is truncated or corrupted (a table of structs is misaligned)"};
    return {};
}

std::string version_mismatch(uint32_t version) {
    return "format version " + std::to_string(version) + ", but this runtime reads version " +
           std::to_string(static_cast<uint32_t>(fb::FormatVersion::Current)) +
           ": compile the scene again with this orreryc";
}

// A blob of format 3 or older: a plain FlatBuffer, identifier at byte 4. Its version is the
// root table's first field in every format.
Error old_layout(const uint8_t* data, size_t size) {
    flatbuffers::Verifier verifier(data, std::min<size_t>(size, blob_layout::kMaxFlatBufferBytes));
    const auto* root = flatbuffers::GetRoot<flatbuffers::Table>(data);
    constexpr flatbuffers::voffset_t kFormatVersion = 4; // fb::Scene::VT_FORMAT_VERSION
    if (!root->VerifyTableStart(verifier) ||
        !root->VerifyField<uint32_t>(verifier, kFormatVersion, sizeof(uint32_t)))
        return Error{
            "the blob is truncated or corrupted (an older layout whose tables do not verify)"};
    return Error{version_mismatch(root->GetField<uint32_t>(kFormatVersion, 0))};
}

// Where each section lies, once it is proved to lie inside the file, aligned for its elements,
// apart from the others.
template <typename T>
Result<void> place_section(const fb::Section* section, const char* name, const uint8_t* data,
                           uint64_t base, uint64_t size, BlobSpan<T>& out) {
    if (section->offset() % blob_layout::kSectionAlignment)
        return Error{std::string("the ") + name + " section is not 64-byte aligned"};
    if (!blob_layout::section_fits(section->offset(), section->size(), base, size))
        return Error{std::string("the blob is truncated or corrupted (its ") + name +
                     " section lies outside the file)"};
    if (section->size() % sizeof(T))
        return Error{std::string("the ") + name + " section is not a whole number of elements"};
    out = {reinterpret_cast<const T*>(data + base + section->offset()),
           static_cast<size_t>(section->size() / sizeof(T))};
    return {};
}

Result<void> place_sections(const uint8_t* data, uint64_t size, BlobView& v) {
    const fb::Scene& s = *v.scene;
    if (!s.vertices() || !s.indices() || !s.quantized_vertices() || !s.indices16() || !s.texels())
        return Error{"a required section is missing"};
    const uint64_t base = blob_layout::section_base(v.flatbuffer_bytes - blob_layout::kPrefixBytes);
    for (const Result<void>& placed :
         {place_section(s.vertices(), "vertex", data, base, size, v.vertices),
          place_section(s.indices(), "index", data, base, size, v.indices),
          place_section(s.quantized_vertices(), "quantised vertex", data, base, size,
                        v.quantized_vertices),
          place_section(s.indices16(), "16-bit index", data, base, size, v.indices16),
          place_section(s.texels(), "texel", data, base, size, v.texels)})
        if (!placed) return placed;
    const fb::Section* all[] = {s.vertices(), s.indices(), s.quantized_vertices(), s.indices16(),
                                s.texels()};
    for (size_t a = 0; a < 5; ++a)
        for (size_t b = a + 1; b < 5; ++b)
            if (blob_layout::sections_overlap(all[a]->offset(), all[a]->size(), all[b]->offset(),
                                              all[b]->size()))
                return Error{"two sections of the blob overlap"};
    return {};
}

} // namespace

Result<BlobView> view_blob(const uint8_t* data, size_t size) {
    const char* id = fb::SceneIdentifier();
    // The size-prefixed identifier lies at bytes 8..11, the unprefixed one at 4..7: an 8- to
    // 11-byte file has only the second to look at (reading the first read past the end;
    // fuzz/blob_fuzzer.cpp, tests/fuzz/regressions/blob/).
    if (size >= 8 && (size < 12 || !flatbuffers::BufferHasIdentifier(data, id, true)) &&
        flatbuffers::BufferHasIdentifier(data, id, false))
        return old_layout(data, size);
    if (size < 12 || !flatbuffers::BufferHasIdentifier(data, id, true))
        return Error{std::string("not an Orrery blob (the file identifier '") + id +
                     "' is missing)"};
    if (reinterpret_cast<uintptr_t>(data) % kCommandAlignment)
        return Error{"the blob is not 16-byte aligned in memory"};
    const uint64_t flatbuffer = flatbuffers::GetPrefixedSize(data);
    if (flatbuffer > blob_layout::kMaxFlatBufferBytes ||
        blob_layout::kPrefixBytes + flatbuffer > size)
        return Error{"the blob is truncated or corrupted (its FlatBuffer is longer than the file)"};
    BlobView v;
    v.flatbuffer_bytes = static_cast<size_t>(blob_layout::kPrefixBytes + flatbuffer);
    flatbuffers::Verifier::Options options;
    options.max_depth = 16;        // the schema nests three deep
    options.max_tables = 1u << 30; // one table per blob; vectors of structs are not counted
    options.check_alignment = true;
    // The version first: a blob of another format need not verify against this schema.
    v.scene = fb::GetSizePrefixedScene(data);
    const auto* root = reinterpret_cast<const flatbuffers::Table*>(v.scene);
    flatbuffers::Verifier header(data, v.flatbuffer_bytes, options);
    if (root->VerifyTableStart(header) &&
        root->VerifyField<uint32_t>(header, fb::Scene::VT_FORMAT_VERSION, sizeof(uint32_t)) &&
        v.scene->format_version() != static_cast<uint32_t>(fb::FormatVersion::Current))
        return Error{version_mismatch(v.scene->format_version())};
    flatbuffers::Verifier verifier(data, v.flatbuffer_bytes, options);
    if (!fb::VerifySizePrefixedSceneBuffer(verifier))
        return Error{"the blob is truncated or corrupted (its tables do not verify)"};
    if (Result<void> placed = place_sections(data, size, v); !placed) return placed.error();
    for (auto check : {verify_struct_alignment, verify_header, verify_meshes,
                       verify_nodes_and_draws, verify_source_files, verify_names, verify_batches,
                       verify_lights, verify_textures, verify_skybox, verify_course_frames,
                       verify_path_segments, verify_draw_axes, verify_light_spots})
        if (Result<void> checked = check(v); !checked) return checked.error();
    return v;
}

Result<void> verify_blob(const uint8_t* data, size_t size) {
    const Result<BlobView> view = view_blob(data, size);
    if (!view) return view.error();
    return {};
}

Result<Blob> load_blob(const std::string& path, LoadMode mode) {
    Result<MappedFile> file =
        mode == LoadMode::Map ? MappedFile::open(path) : MappedFile::read_copy(path);
    if (!file) return file.error();
    return verify_file(std::move(*file));
}

Result<Blob> verify_file(MappedFile file) {
    const Result<BlobView> view = view_blob(file.data(), file.size());
    if (!view) return view.error();
    return Blob{std::move(file), view->scene, *view};
}

} // namespace orrery
