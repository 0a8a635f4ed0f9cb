#include "pack/compiled_scene.h"

#include "geometry/fresh_memory.h"
#include "orrery_generated.h"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cstddef>

namespace orrery {
namespace {

// FlatBuffers offsets are signed 32-bit: a buffer must stay below 2 GiB.
constexpr uint64_t kMaxBlobBytes = (uint64_t(1) << 31) - 1;
// Large arrays are aligned so the runtime can hand them to GL straight from the mapping.
constexpr size_t kPayloadAlignment = 16;

fb::Vec3 to_fb(const glm::vec3& v) {
    return {v.x, v.y, v.z};
}
fb::Vec4 to_fb(const glm::vec4& v) {
    return {v.x, v.y, v.z, v.w};
}
fb::Bounds to_fb(const Bounds& b) {
    return {to_fb(b.min), to_fb(b.max)};
}
fb::Mat4 to_fb(const glm::mat4& m) {
    return fb::Mat4(flatbuffers::span<const float, 16>(glm::value_ptr(m), 16));
}

template <typename Fb, typename T, typename Convert>
flatbuffers::Offset<flatbuffers::Vector<const Fb*>>
create_structs(flatbuffers::FlatBufferBuilder& fbb, const std::vector<T>& items, Convert convert,
               size_t alignment = 0) {
    std::vector<Fb> converted;
    converted.reserve(items.size());
    for (const T& item : items)
        converted.push_back(convert(item));
    if (alignment) fbb.ForceVectorAlignment(converted.size(), sizeof(Fb), alignment);
    return fbb.CreateVectorOfStructs(converted);
}

// Everything but the big arrays; an estimate of the bytes it will take, so that the size check
// happens before the builder allocates.
uint64_t texel_bytes(const CompiledScene& s) {
    uint64_t total = 0;
    for (const CookedTexture& t : s.textures)
        for (const MipLevel& l : t.levels)
            total += l.rgba.size();
    if (s.skybox)
        for (const std::vector<MipLevel>& face : s.skybox->faces)
            for (const MipLevel& l : face)
                total += l.rgba.size();
    return total;
}

fb::SkyboxLayout to_fb(SkyboxLayout layout) {
    switch (layout) {
    case SkyboxLayout::Faces:
        return fb::SkyboxLayout::Faces;
    case SkyboxLayout::Equirectangular:
        return fb::SkyboxLayout::Equirectangular;
    case SkyboxLayout::HorizontalCross:
        return fb::SkyboxLayout::HorizontalCross;
    case SkyboxLayout::VerticalCross:
        return fb::SkyboxLayout::VerticalCross;
    }
    return fb::SkyboxLayout::Faces;
}

uint64_t string_bytes(const std::vector<std::string>& strings) {
    uint64_t total = 0;
    for (const std::string& text : strings)
        total += text.size() + 12; // the offset to it, its length, terminator and padding
    return total;
}

uint64_t estimated_size(const CompiledScene& s) {
    return texel_bytes(s) + uint64_t(s.textures.size()) * 16 * sizeof(fb::TextureLevel) +
           s.geometry.vertex_count * sizeof(fb::Vertex) + s.geometry.index_count * 4 +
           s.source.size() + string_bytes(s.mesh_sources) + string_bytes(s.texture_sources) +
           (s.skybox ? string_bytes(s.skybox->sources) : 0) +
           uint64_t(s.geometry.meshes.size()) * sizeof(fb::Mesh) +
           uint64_t(s.flat.nodes.size()) * (sizeof(fb::Node) + 4 * sizeof(fb::Mat4)) +
           uint64_t(s.materials.size()) * sizeof(fb::Material) +
           uint64_t(s.commands.draws.size()) * (sizeof(fb::Draw) + sizeof(fb::DrawCommand)) +
           uint64_t(s.commands.batches.size()) * sizeof(fb::Batch) + 4096;
}

// Where a big array's elements will lie in the blob, counted from its end (as the builder
// counts), and how many bytes they take.
struct Payload {
    flatbuffers::uoffset_t from_end = 0;
    size_t bytes = 0;
};

// An uninitialised vector of `count` elements for the builder to lay out; its elements are
// written into the blob itself afterwards (write_blob), never into the builder, whose pages for
// them are never touched.
flatbuffers::uoffset_t reserve_payload(flatbuffers::FlatBufferBuilder& fbb, size_t count,
                                       size_t element_size, Payload& payload) {
    uint8_t* unused = nullptr;
    fbb.ForceVectorAlignment(count, element_size, kPayloadAlignment);
    const flatbuffers::uoffset_t vector =
        fbb.CreateUninitializedVector(count, element_size, &unused);
    // The elements follow the vector's length.
    payload = {static_cast<flatbuffers::uoffset_t>(vector - sizeof(flatbuffers::uoffset_t)),
               count * element_size};
    return vector;
}

// The vertices are written into the blob as orrery::Vertex: the two must be the same bytes.
static_assert(sizeof(fb::Vertex) == sizeof(Vertex) && sizeof(fb::Vec3) == sizeof(glm::vec3) &&
                  offsetof(Vertex, normal) == sizeof(fb::Vec3) &&
                  offsetof(Vertex, uv) == 2 * sizeof(fb::Vec3),
              "fb::Vertex and orrery::Vertex differ");
static_assert(FLATBUFFERS_LITTLEENDIAN, "the blob is little-endian, and so must the host be");

// Builder room to spare past the estimate, so that it never grows: growing would copy all it
// holds, the big arrays' untouched pages included.
constexpr size_t kBuilderSlack = size_t(1) << 16;

} // namespace

std::vector<uint8_t> write_blob(CompiledScene& s, std::string& error) {
    if (estimated_size(s) > kMaxBlobBytes) {
        error = "the scene needs about " + std::to_string(estimated_size(s) >> 20) +
                " MiB, more than the 2 GiB a blob can hold";
        return {};
    }
    flatbuffers::FlatBufferBuilder fbb(static_cast<size_t>(estimated_size(s)) + kBuilderSlack);
    fbb.ForceDefaults(true); // every field present: byte layout does not depend on values

    // The big arrays first, so that they lie at the end of the blob; the builder only lays them
    // out. They are written once, straight into the blob (below): a copy in the builder and
    // another into the blob cost 4x the blob's size in fresh memory, and seconds on these VMs.
    Payload vertex_payload, index_payload, texel_payload;
    const flatbuffers::Offset<flatbuffers::Vector<const fb::Vertex*>> vertices(reserve_payload(
        fbb, static_cast<size_t>(s.geometry.vertex_count), sizeof(fb::Vertex), vertex_payload));
    const flatbuffers::Offset<flatbuffers::Vector<uint32_t>> indices(reserve_payload(
        fbb, static_cast<size_t>(s.geometry.index_count), sizeof(uint32_t), index_payload));
    const flatbuffers::Offset<flatbuffers::Vector<uint8_t>> texel_data(
        reserve_payload(fbb, static_cast<size_t>(texel_bytes(s)), 1, texel_payload));
    auto meshes = create_structs<fb::Mesh>(fbb, s.geometry.meshes, [](const MeshRange& m) {
        return fb::Mesh(m.first_index, m.index_count, m.base_vertex, m.vertex_count,
                        to_fb(m.bounds));
    });
    // Animated nodes' ops go into three tables: the ops, the static matrices they refer to,
    // and the curves' points.
    std::vector<fb::Node> node_table;
    std::vector<fb::AnimOp> ops;
    std::vector<fb::Mat4> matrices;
    std::vector<fb::Vec3> points;
    for (const FlatNode& n : s.flat.nodes) {
        const uint32_t first_op = static_cast<uint32_t>(ops.size());
        for (const AnimOp& op : n.ops) {
            switch (op.kind) {
            case AnimKind::Matrix:
                ops.emplace_back(fb::AnimOpKind::Matrix, false,
                                 static_cast<uint32_t>(matrices.size()), 1, 0.0f, fb::Vec3());
                matrices.push_back(to_fb(op.matrix));
                break;
            case AnimKind::Spin:
                ops.emplace_back(fb::AnimOpKind::Spin, false, 0, 0, op.period, to_fb(op.axis));
                break;
            case AnimKind::Curve:
                ops.emplace_back(fb::AnimOpKind::Curve, op.align,
                                 static_cast<uint32_t>(points.size()),
                                 static_cast<uint32_t>(op.points.size()), op.period, fb::Vec3());
                for (const glm::vec3& p : op.points)
                    points.push_back(to_fb(p));
                break;
            }
        }
        node_table.emplace_back(n.parent, static_cast<uint32_t>(n.line), first_op,
                                static_cast<uint32_t>(n.ops.size()), to_fb(n.world));
    }
    auto nodes = fbb.CreateVectorOfStructs(node_table);
    auto anim_ops = fbb.CreateVectorOfStructs(ops);
    auto anim_matrices = fbb.CreateVectorOfStructs(matrices);
    auto curve_points = fbb.CreateVectorOfStructs(points);
    auto lights = create_structs<fb::Light>(fbb, s.lights, [](const FlatLight& l) {
        return fb::Light(static_cast<fb::LightType>(l.type), l.node, to_fb(l.position),
                         to_fb(l.direction), l.cutoff_degrees, static_cast<uint32_t>(l.line),
                         to_fb(l.diffuse), to_fb(l.specular), to_fb(l.ambient),
                         l.constant_attenuation, l.linear_attenuation, l.quadratic_attenuation);
    });

    std::vector<fb::Texture> textures;
    std::vector<fb::TextureLevel> levels;
    uint32_t texel_offset = 0;
    for (const CookedTexture& t : s.textures) {
        textures.emplace_back(static_cast<uint32_t>(levels.size()),
                              static_cast<uint32_t>(t.levels.size()),
                              static_cast<uint32_t>(t.line));
        for (const MipLevel& l : t.levels) {
            levels.emplace_back(texel_offset, l.width, l.height);
            texel_offset += static_cast<uint32_t>(l.rgba.size());
        }
    }
    auto texture_table = fbb.CreateVectorOfStructs(textures);
    auto level_table = fbb.CreateVectorOfStructs(levels);
    // The sky's faces follow the textures in the texel array, face by face, each face's levels
    // largest first.
    std::vector<fb::TextureLevel> sky_levels;
    if (s.skybox) {
        for (const std::vector<MipLevel>& face : s.skybox->faces) {
            for (const MipLevel& l : face) {
                sky_levels.emplace_back(texel_offset, l.width, l.height);
                texel_offset += static_cast<uint32_t>(l.rgba.size());
            }
        }
    }
    flatbuffers::Offset<fb::Skybox> skybox;
    if (s.skybox) {
        auto sky_level_table = fbb.CreateVectorOfStructs(sky_levels);
        auto sky_sources = fbb.CreateVectorOfStrings(s.skybox->sources);
        skybox = fb::CreateSkybox(fbb, s.skybox->face_size(),
                                  static_cast<uint32_t>(s.skybox->faces[0].size()), sky_level_table,
                                  to_fb(s.skybox->layout), sky_sources,
                                  static_cast<uint32_t>(s.skybox->line));
    }
    auto materials = create_structs<fb::Material>(fbb, s.materials, [](const Material& m) {
        return fb::Material(to_fb(m.diffuse), to_fb(m.ambient), to_fb(m.specular),
                            to_fb(m.emissive), to_fb(m.color), m.shininess, m.texture, 0, 0);
    });
    auto draws = create_structs<fb::Draw>(fbb, s.commands.draws, [](const FlatDraw& d) {
        return fb::Draw(d.node, d.mesh, d.material, static_cast<uint32_t>(d.line));
    });
    auto commands = create_structs<fb::DrawCommand>(
        fbb, s.commands.commands,
        [](const DrawCommand& c) {
            return fb::DrawCommand(c.count, c.instance_count, c.first_index, c.base_vertex,
                                   c.base_instance);
        },
        kPayloadAlignment);
    auto batches = create_structs<fb::Batch>(fbb, s.commands.batches, [](const Batch& b) {
        return fb::Batch(static_cast<fb::Pipeline>(b.pipeline), b.texture, b.first_command,
                         b.command_count);
    });
    auto generator = fbb.CreateString("orreryc " ORRERY_VERSION);
    auto source = fbb.CreateString(s.source);
    auto mesh_sources = fbb.CreateVectorOfStrings(s.mesh_sources);
    auto texture_sources = fbb.CreateVectorOfStrings(s.texture_sources);

    const fb::Window window(static_cast<uint32_t>(s.window.width),
                            static_cast<uint32_t>(s.window.height));
    const fb::Camera camera(to_fb(s.camera.position), to_fb(s.camera.look_at), to_fb(s.camera.up),
                            s.camera.fov_degrees, s.camera.near, s.camera.far);
    const fb::Bounds bounds = to_fb(s.bounds);

    fb::SceneBuilder scene(fbb);
    scene.add_format_version(static_cast<uint32_t>(fb::FormatVersion::Current));
    scene.add_generator(generator);
    scene.add_window(&window);
    scene.add_camera(&camera);
    scene.add_vertices(vertices);
    scene.add_indices(indices);
    scene.add_meshes(meshes);
    scene.add_nodes(nodes);
    scene.add_materials(materials);
    scene.add_draws(draws);
    scene.add_commands(commands);
    scene.add_batches(batches);
    scene.add_scene_bounds(&bounds);
    scene.add_anim_ops(anim_ops);
    scene.add_matrices(anim_matrices);
    scene.add_curve_points(curve_points);
    scene.add_lights(lights);
    scene.add_textures(texture_table);
    scene.add_texture_levels(level_table);
    scene.add_texels(texel_data);
    scene.add_source(source);
    scene.add_mesh_sources(mesh_sources);
    scene.add_texture_sources(texture_sources);
    if (s.skybox) scene.add_skybox(skybox);
    fbb.Finish(scene.Finish(), fb::SceneIdentifier());

    if (fbb.GetSize() > kMaxBlobBytes) {
        error = "the blob would be larger than the 2 GiB FlatBuffers can address";
        return {};
    }

    // What the builder wrote (tables, small arrays, the big arrays' lengths and padding) is
    // copied; the big arrays' elements are written in place.
    const size_t size = fbb.GetSize();
    const uint8_t* built = fbb.GetBufferPointer();
    std::vector<uint8_t> blob;
    resize_fresh(blob, size);
    auto place = [&](const Payload& p) { return blob.data() + (size - p.from_end); };
    size_t copied = 0;
    for (const Payload* p : {&texel_payload, &index_payload, &vertex_payload}) { // front to back
        const size_t start = size - p->from_end;
        std::copy(built + copied, built + start, blob.data() + copied);
        copied = start + p->bytes;
    }
    std::copy(built + copied, built + size, blob.data() + copied);

    Vertex* vertex_out = reinterpret_cast<Vertex*>(place(vertex_payload));
    uint32_t* index_out = reinterpret_cast<uint32_t*>(place(index_payload));
    write_geometry(s.geometry, vertex_out, index_out);
    s.geometry.vertices = {vertex_out, static_cast<size_t>(s.geometry.vertex_count)};
    s.geometry.indices = {index_out, static_cast<size_t>(s.geometry.index_count)};
    uint8_t* texel_out = place(texel_payload);
    for (const CookedTexture& t : s.textures)
        for (const MipLevel& l : t.levels)
            texel_out = std::copy(l.rgba.begin(), l.rgba.end(), texel_out);
    if (s.skybox)
        for (const std::vector<MipLevel>& face : s.skybox->faces)
            for (const MipLevel& l : face)
                texel_out = std::copy(l.rgba.begin(), l.rgba.end(), texel_out);
    return blob;
}

} // namespace orrery
