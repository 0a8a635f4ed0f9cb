#include "blob/blob.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace orrery {
namespace {

constexpr uint32_t kMaxWindowSize = 16384;
constexpr uintptr_t kPayloadAlignment = 16;
constexpr uint32_t kMaxLights = 8;
constexpr uint32_t kMaxTextureSize = 16384;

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

// FlatBuffers does not align an empty vector (ForceVectorAlignment ignores it); nothing is
// read from one, so only non-empty arrays must be aligned.
template <typename T> bool aligned(const flatbuffers::Vector<T>* v) {
    return v->size() == 0 || reinterpret_cast<uintptr_t>(v->Data()) % kPayloadAlignment == 0;
}

std::string verify_header(const fb::Scene& s) {
    if (s.format_version() != static_cast<uint32_t>(fb::FormatVersion::Current))
        return "format version " + std::to_string(s.format_version()) +
               ", but this runtime reads version " +
               std::to_string(static_cast<uint32_t>(fb::FormatVersion::Current)) +
               ": compile the scene again with this orreryc";
    if (!s.window() || !s.camera() || !s.vertices() || !s.indices() || !s.meshes() || !s.nodes() ||
        !s.materials() || !s.draws() || !s.commands() || !s.batches() || !s.anim_ops() ||
        !s.matrices() || !s.curve_points() || !s.lights() || !s.textures() || !s.texture_levels() ||
        !s.texels())
        return "a required section is missing";
    const fb::Window& w = *s.window();
    if (w.width() < 1 || w.height() < 1 || w.width() > kMaxWindowSize ||
        w.height() > kMaxWindowSize)
        return "the window size is out of range";
    const fb::Camera& c = *s.camera();
    if (!finite(c.position()) || !finite(c.look_at()) || !finite(c.up()) ||
        !(c.fov_y_degrees() > 0 && c.fov_y_degrees() < 180) || !(c.near() > 0) ||
        !(c.far() > c.near()))
        return "the camera is invalid";
    if (!aligned(s.vertices()) || !aligned(s.indices()) || !aligned(s.commands()) ||
        !aligned(s.texels()))
        return "a GPU buffer is not 16-byte aligned";
    return {};
}

// The largest of `count` indices (0 for none). Branch-free, so the compiler vectorises it
// (pmaxud, eight lanes with AVX2 where the CPU has it): the 6.3 million indices of a
// 1024x1024 sphere are checked at memory speed, where a compare and early exit per index ran
// at 2.6 GB/s.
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

std::string verify_meshes(const fb::Scene& s) {
    const auto& meshes = *s.meshes();
    const uint64_t index_total = s.indices()->size();
    const uint64_t vertex_total = s.vertices()->size();
    const uint32_t* indices = s.indices()->data();
    for (uint32_t i = 0; i < meshes.size(); ++i) {
        const fb::Mesh& m = *meshes.Get(i);
        if (uint64_t(m.first_index()) + m.index_count() > index_total || m.index_count() % 3)
            return item("mesh", i) + " has an index range outside the index buffer";
        if (uint64_t(m.base_vertex()) + m.vertex_count() > vertex_total)
            return item("mesh", i) + " has a vertex range outside the vertex buffer";
        if (m.index_count() > 0 &&
            max_index(indices + m.first_index(), m.index_count()) >= m.vertex_count())
            return item("mesh", i) + " has an index past its vertices";
    }
    return {};
}

bool finite(float v) {
    return std::isfinite(v);
}

std::string verify_anim_op(const fb::Scene& s, const fb::AnimOp& op) {
    switch (op.kind()) {
    case fb::AnimOpKind::Matrix:
        if (op.index() >= s.matrices()->size()) return "refers to a matrix that does not exist";
        if (!finite(*s.matrices()->Get(op.index()))) return "has a non-finite matrix";
        return {};
    case fb::AnimOpKind::Spin:
        if (!(op.period() > 0) || !finite(op.period()) || !finite(op.axis()) ||
            (op.axis().x() == 0 && op.axis().y() == 0 && op.axis().z() == 0))
            return "is a rotation with no axis or no positive period";
        return {};
    case fb::AnimOpKind::Curve:
        if (!(op.period() > 0) || !finite(op.period()) || op.count() < 4 ||
            uint64_t(op.index()) + op.count() > s.curve_points()->size())
            return "is a curve with fewer than 4 points, points outside the table, or no period";
        for (uint32_t k = 0; k < op.count(); ++k)
            if (!finite(*s.curve_points()->Get(op.index() + k))) return "has a non-finite point";
        return {};
    }
    return "has an unknown kind";
}

std::string verify_nodes_and_draws(const fb::Scene& s) {
    const auto& nodes = *s.nodes();
    bool animated_seen = false;
    for (uint32_t i = 0; i < nodes.size(); ++i) {
        const fb::Node& n = *nodes.Get(i);
        if (n.parent() < -1 || n.parent() >= static_cast<int64_t>(i))
            return item("node", i) + " has a parent that does not come before it";
        if (!finite(n.world())) return item("node", i) + " has a non-finite matrix";
        const bool animated = n.op_count() > 0;
        if (!animated && animated_seen)
            return item("node", i) + " is static but comes after an animated node";
        animated_seen = animated_seen || animated;
        if (uint64_t(n.first_op()) + n.op_count() > s.anim_ops()->size())
            return item("node", i) + " has animation ops outside the op table";
        for (uint32_t k = 0; k < n.op_count(); ++k) {
            std::string error = verify_anim_op(s, *s.anim_ops()->Get(n.first_op() + k));
            if (!error.empty()) return item("node", i) + ": an animation op " + error;
        }
    }
    const auto& textures = *s.textures();
    const auto& materials = *s.materials();
    for (uint32_t i = 0; i < materials.size(); ++i) {
        const fb::Material& m = *materials.Get(i);
        if (m.texture() < -1 || m.texture() >= static_cast<int64_t>(textures.size()))
            return item("material", i) + " refers to a texture that does not exist";
        // Lit colours may pass 1 (only the lighting sum is clamped) but must be numbers.
        if (!finite(m.diffuse()) || !finite(m.ambient()) || !finite(m.specular()) ||
            !finite(m.emissive()) || !finite(m.color()) || !std::isfinite(m.shininess()))
            return item("material", i) + " has a colour or shininess that is not finite";
    }
    const auto& draws = *s.draws();
    const auto& commands = *s.commands();
    if (commands.size() != draws.size()) return "the draw and command counts differ";
    for (uint32_t i = 0; i < draws.size(); ++i) {
        const fb::Draw& d = *draws.Get(i);
        if (d.node() >= nodes.size() || d.mesh() >= s.meshes()->size() ||
            d.material() >= materials.size())
            return item("draw", i) + " refers to a node, mesh or material that does not exist";
        // The command must draw exactly its mesh: that is what verify_meshes proved safe.
        const fb::Mesh& m = *s.meshes()->Get(d.mesh());
        const fb::DrawCommand& c = *commands.Get(i);
        if (c.count() != m.index_count() || c.first_index() != m.first_index() ||
            c.base_vertex() != static_cast<int32_t>(m.base_vertex()) || c.instance_count() != 1 ||
            c.base_instance() != i)
            return item("draw command", i) + " does not match its mesh";
    }
    return {};
}

std::string verify_batches(const fb::Scene& s) {
    const auto& batches = *s.batches();
    uint64_t next = 0;
    for (uint32_t i = 0; i < batches.size(); ++i) {
        const fb::Batch& b = *batches.Get(i);
        if (b.pipeline() != fb::Pipeline::Wireframe && b.pipeline() != fb::Pipeline::Lit &&
            b.pipeline() != fb::Pipeline::LitLines)
            return item("batch", i) + " uses a pipeline this runtime does not know";
        if (b.texture() < -1 || b.texture() >= static_cast<int64_t>(s.textures()->size()))
            return item("batch", i) + " refers to a texture that does not exist";
        if (b.first_command() != next)
            return item("batch", i) + " does not start where the previous batch ends";
        next = uint64_t(b.first_command()) + b.command_count();
        if (next > s.commands()->size())
            return item("batch", i) + " has a command range outside the command list";
    }
    if (next != s.commands()->size()) return "some draw commands belong to no batch";
    return {};
}

std::string verify_lights(const fb::Scene& s) {
    const auto& lights = *s.lights();
    if (lights.size() > kMaxLights)
        return "the blob has " + std::to_string(lights.size()) + " lights, more than " +
               std::to_string(kMaxLights);
    for (uint32_t i = 0; i < lights.size(); ++i) {
        const fb::Light& l = *lights.Get(i);
        if (l.type() != fb::LightType::Point && l.type() != fb::LightType::Directional &&
            l.type() != fb::LightType::Spot)
            return item("light", i) + " has an unknown type";
        if (l.node() < -1 || l.node() >= static_cast<int64_t>(s.nodes()->size()))
            return item("light", i) + " is on a node that does not exist";
        if (!finite(l.position()) || !finite(l.direction()) ||
            !(l.cutoff_degrees() > 0 && l.cutoff_degrees() <= 180))
            return item("light", i) + " has a non-finite position, direction or cutoff";
        if (!finite(l.diffuse()) || !finite(l.specular()) || !finite(l.ambient()))
            return item("light", i) + " has a colour that is not finite";
        // GL refuses negative factors; all three zero would divide by zero.
        const float k[3] = {l.constant_attenuation(), l.linear_attenuation(),
                            l.quadratic_attenuation()};
        if (!std::all_of(k, k + 3, [](float v) { return std::isfinite(v) && v >= 0; }) ||
            !(k[0] + k[1] + k[2] > 0))
            return item("light", i) +
                   " has an attenuation that is negative, not finite or zero at every distance";
    }
    return {};
}

// Each texture must be a complete mip chain (what glTextureStorage2D allocates) whose every
// level lies inside the texel array.
std::string verify_textures(const fb::Scene& s) {
    const auto& textures = *s.textures();
    const auto& levels = *s.texture_levels();
    const uint64_t texel_total = s.texels()->size();
    for (uint32_t i = 0; i < textures.size(); ++i) {
        const fb::Texture& t = *textures.Get(i);
        if (t.level_count() < 1 || t.level_count() > 15 ||
            uint64_t(t.first_level()) + t.level_count() > levels.size())
            return item("texture", i) + " has a level range outside the level table";
        const fb::TextureLevel& base = *levels.Get(t.first_level());
        if (base.width() < 1 || base.height() < 1 || base.width() > kMaxTextureSize ||
            base.height() > kMaxTextureSize)
            return item("texture", i) + " has an invalid size";
        uint32_t expected_levels = 1;
        for (uint32_t size = std::max(base.width(), base.height()); size > 1; size /= 2)
            ++expected_levels;
        if (t.level_count() != expected_levels)
            return item("texture", i) + " does not have a complete mip chain";
        for (uint32_t k = 0; k < t.level_count(); ++k) {
            const fb::TextureLevel& l = *levels.Get(t.first_level() + k);
            if (l.width() != std::max(1u, base.width() >> k) ||
                l.height() != std::max(1u, base.height() >> k))
                return item("texture", i) + " has a mip level of the wrong size";
            if (uint64_t(l.offset()) + uint64_t(l.width()) * l.height() * 4 > texel_total)
                return item("texture", i) + " has texels outside the texel array";
        }
    }
    return {};
}

// The sky, when there is one: six square faces of one size, each a complete mip chain, every
// level inside the texel array. Counts are multiplied in 64 bits so that no product wraps.
std::string verify_skybox(const fb::Scene& s) {
    const fb::Skybox* sky = s.skybox();
    if (!sky) return {};
    if (!sky->levels()) return "the skybox has no level table";
    const uint32_t size = sky->face_size();
    if (size < 1 || size > kMaxTextureSize) return "the skybox has an invalid face size";
    uint32_t expected_levels = 1;
    for (uint32_t n = size; n > 1; n /= 2)
        ++expected_levels;
    if (sky->level_count() != expected_levels)
        return "the skybox does not have a complete mip chain";
    if (uint64_t(sky->levels()->size()) != 6 * uint64_t(sky->level_count()))
        return "the skybox does not have six faces of " + std::to_string(sky->level_count()) +
               " levels";
    const uint64_t texel_total = s.texels()->size();
    for (uint32_t f = 0; f < 6; ++f) {
        for (uint32_t k = 0; k < sky->level_count(); ++k) {
            const fb::TextureLevel& l = *sky->levels()->Get(f * sky->level_count() + k);
            const uint32_t expected = std::max(1u, size >> k);
            if (l.width() != expected || l.height() != expected)
                return "skybox face " + std::to_string(f) + " has a mip level of the wrong size";
            if (uint64_t(l.offset()) + uint64_t(l.width()) * l.height() * 4 > texel_total)
                return "skybox face " + std::to_string(f) + " has texels outside the texel array";
        }
    }
    if (sky->layout() != fb::SkyboxLayout::Faces &&
        sky->layout() != fb::SkyboxLayout::Equirectangular &&
        sky->layout() != fb::SkyboxLayout::HorizontalCross &&
        sky->layout() != fb::SkyboxLayout::VerticalCross)
        return "the skybox has an unknown layout";
    return {};
}

} // namespace

std::string verify_blob(const uint8_t* data, size_t size) {
    if (size < 8 || !fb::SceneBufferHasIdentifier(data))
        return std::string("not an Orrery blob (the file identifier '") + fb::SceneIdentifier() +
               "' is missing)";
    flatbuffers::Verifier::Options options;
    options.max_depth = 16;        // the schema nests three deep
    options.max_tables = 1u << 30; // one table per blob; vectors of structs are not counted
    options.check_alignment = true;
    flatbuffers::Verifier verifier(data, size, options);
    if (!fb::VerifySceneBuffer(verifier))
        return "the blob is truncated or corrupted (its tables do not verify)";
    const fb::Scene& scene = *fb::GetScene(data);
    for (auto check : {verify_header, verify_meshes, verify_nodes_and_draws, verify_batches,
                       verify_lights, verify_textures, verify_skybox}) {
        std::string error = check(scene);
        if (!error.empty()) return error;
    }
    return {};
}

std::optional<Blob> load_blob(const std::string& path, std::string& error, LoadMode mode) {
    std::optional<MappedFile> file =
        mode == LoadMode::Map ? MappedFile::open(path, error) : MappedFile::read_copy(path, error);
    if (!file) return std::nullopt;
    return verify_file(std::move(*file), error);
}

std::optional<Blob> verify_file(MappedFile file, std::string& error) {
    error = verify_blob(file.data(), file.size());
    if (!error.empty()) return std::nullopt;
    const fb::Scene* scene = fb::GetScene(file.data());
    return Blob{std::move(file), scene};
}

} // namespace orrery
