#include "pack/compiled_scene.h"

#include "blob_layout.h"
#include "gpu_contract.h"
#include "ir/limits.h"
#include "orrery_generated.h"

#include "huge_pages.h"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <string>
#include <unordered_map>

namespace orrery {
namespace {

// The command list is read as structs straight from the mapping.
using gpu::kCommandAlignment;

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

// The inspector's tables: source files, per node its file and transform text, per draw its file.
uint64_t inspector_bytes(const CompiledScene& s) {
    uint64_t total = string_bytes(s.source_files) + 4 * uint64_t(s.commands.draws.size());
    for (const FlatNode& node : s.flat.nodes)
        total += 4 + 12 + node.transforms.size() + 4 + 12 + node.name.size();
    for (const FlatDraw& d : s.commands.draws)
        total += 4 + 12 + d.name.size();
    return total;
}

// An upper bound of the FlatBuffer's size (everything but the sections), so that the 2 GiB
// check happens before the builder allocates.
uint64_t estimated_table_size(const CompiledScene& s) {
    return uint64_t(s.textures.size()) * 16 * sizeof(fb::TextureLevel) + s.source.size() +
           string_bytes(s.mesh_sources) + string_bytes(s.texture_sources) +
           (s.skybox ? string_bytes(s.skybox->sources) + 6 * 16 * sizeof(fb::TextureLevel) : 0) +
           uint64_t(s.geometry.meshes.size()) * sizeof(fb::Mesh) +
           uint64_t(s.geometry.chunks.size()) * sizeof(fb::MeshChunk) +
           uint64_t(s.flat.nodes.size()) * (sizeof(fb::Node) + 4 * sizeof(fb::Mat4)) +
           uint64_t(s.materials.size()) * sizeof(fb::Material) +
           uint64_t(s.commands.draws.size()) * (sizeof(fb::Draw) + sizeof(fb::DrawCommand)) +
           uint64_t(s.commands.batches.size()) * sizeof(fb::Batch) + inspector_bytes(s) + 4096;
}

// What does not fit the blob's 32-bit counts or FlatBuffers' 2 GiB, in one sentence; "" if all do.
std::string too_large(const CompiledScene& s) {
    const PackedGeometry& g = s.geometry;
    const uint64_t mib = estimated_table_size(s) >> 20;
    if (estimated_table_size(s) > blob_layout::kMaxFlatBufferBytes)
        return "the scene's tables (nodes, draws, materials) need about " + std::to_string(mib) +
               " MiB, more than the 2 GiB FlatBuffers can address";
    if (g.vertex_count > kMaxBlobVertices || g.quantized_vertices.size() > kMaxBlobVertices)
        return "the scene has " + std::to_string(g.vertex_count) +
               " vertices, more than the 2^31 - 1 that GL's draw commands can address";
    if (g.index_count > kMaxBlobIndices || g.indices16.size() > kMaxBlobIndices)
        return "the scene has " + std::to_string(g.index_count / 3) +
               " triangles, more than the 2^32 - 1 indices that GL's draw commands can address";
    return {};
}

// The vertices are written into the blob as orrery::Vertex and QuantizedVertex: the pairs must
// be the same bytes.
static_assert(sizeof(fb::Vertex) == sizeof(Vertex) && sizeof(fb::Vec3) == sizeof(glm::vec3) &&
                  offsetof(Vertex, normal) == sizeof(fb::Vec3) &&
                  offsetof(Vertex, uv) == 2 * sizeof(fb::Vec3),
              "fb::Vertex and orrery::Vertex differ");
static_assert(sizeof(fb::QuantizedVertex) == sizeof(QuantizedVertex) &&
                  offsetof(QuantizedVertex, normal) == 8 && offsetof(QuantizedVertex, uv) == 12,
              "fb::QuantizedVertex and orrery::QuantizedVertex differ");
static_assert(FLATBUFFERS_LITTLEENDIAN, "the blob is little-endian, and so must the host be");

// The sections, in file order.
enum SectionIndex { kVertices, kIndices, kQuantizedVertices, kIndices16, kTexels, kSectionCount };

// Where each section lies after the FlatBuffer: their places are known before anything is
// written, because their sizes are.
struct SectionPlan {
    uint64_t size[kSectionCount] = {};
    uint64_t offset[kSectionCount] = {};
    uint64_t end = 0;
    fb::Section section(SectionIndex i) const { return fb::Section(offset[i], size[i]); }
};

SectionPlan plan_sections(const CompiledScene& s) {
    const PackedGeometry& g = s.geometry;
    SectionPlan plan;
    plan.size[kVertices] = g.vertex_count * sizeof(fb::Vertex);
    plan.size[kIndices] = g.index_count * sizeof(uint32_t);
    plan.size[kQuantizedVertices] = g.quantized_vertices.size() * sizeof(fb::QuantizedVertex);
    plan.size[kIndices16] = g.indices16.size() * sizeof(uint16_t);
    plan.size[kTexels] = texel_bytes(s);
    plan.end = blob_layout::lay_out_sections(plan.size, kSectionCount, plan.offset);
    return plan;
}

template <typename T> using Structs = flatbuffers::Offset<flatbuffers::Vector<const T*>>;
using Strings = flatbuffers::Offset<flatbuffers::Vector<flatbuffers::Offset<flatbuffers::String>>>;

// Animated nodes' ops go into three tables beside the nodes: the ops, the static matrices they
// refer to, and the curves' points; curves with the course's align also into two more, made
// only when one is there so that a blob without them keeps its bytes.
struct NodeTables {
    Structs<fb::Node> nodes;
    Structs<fb::AnimOp> ops;
    Structs<fb::Mat4> matrices;
    Structs<fb::Vec3> points;
    Structs<fb::CourseFrames> course_frames;
    Structs<fb::Vec3> course_up;
    flatbuffers::Offset<flatbuffers::Vector<uint32_t>> path_segments; // null: no op asks
};

NodeTables add_nodes(flatbuffers::FlatBufferBuilder& fbb, const FlatScene& flat) {
    std::vector<fb::Node> node_table;
    std::vector<fb::AnimOp> ops;
    std::vector<fb::Mat4> matrices;
    std::vector<fb::Vec3> points;
    std::vector<fb::CourseFrames> course_frames;
    std::vector<fb::Vec3> course_up;
    std::vector<uint32_t> path_segments;
    bool any_path = false;
    for (const FlatNode& n : flat.nodes) {
        const uint32_t first_op = static_cast<uint32_t>(ops.size());
        for (const AnimOp& op : n.ops) {
            path_segments.push_back(op.path_segments);
            any_path = any_path || op.path_segments != 0;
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
                if (op.course_up.empty()) break;
                course_frames.emplace_back(static_cast<uint32_t>(ops.size() - 1),
                                           static_cast<uint32_t>(course_up.size()),
                                           static_cast<uint32_t>(op.course_up.size()));
                for (const glm::vec3& up : op.course_up)
                    course_up.push_back(to_fb(up));
                break;
            }
        }
        node_table.emplace_back(n.parent, static_cast<uint32_t>(n.line), first_op,
                                static_cast<uint32_t>(n.ops.size()), to_fb(n.world));
    }
    NodeTables out;
    out.nodes = fbb.CreateVectorOfStructs(node_table);
    out.ops = fbb.CreateVectorOfStructs(ops);
    out.matrices = fbb.CreateVectorOfStructs(matrices);
    out.points = fbb.CreateVectorOfStructs(points);
    if (any_path) out.path_segments = fbb.CreateVector(path_segments);
    if (course_frames.empty()) return out;
    out.course_frames = fbb.CreateVectorOfStructs(course_frames);
    out.course_up = fbb.CreateVectorOfStructs(course_up);
    return out;
}

struct TextureTables {
    Structs<fb::Texture> textures;
    Structs<fb::TextureLevel> levels;
    flatbuffers::Offset<fb::Skybox> skybox; // null without a sky
};

// The textures' levels, then the sky's faces, lie one after another in the texel section:
// face by face, each face's levels largest first.
TextureTables add_textures(flatbuffers::FlatBufferBuilder& fbb, const CompiledScene& s) {
    std::vector<fb::Texture> textures;
    std::vector<fb::TextureLevel> levels;
    uint64_t texel_offset = 0;
    for (const CookedTexture& t : s.textures) {
        textures.emplace_back(static_cast<uint32_t>(levels.size()),
                              static_cast<uint32_t>(t.levels.size()), static_cast<uint32_t>(t.line),
                              static_cast<fb::TextureFormat>(t.format));
        for (const MipLevel& l : t.levels) {
            levels.emplace_back(texel_offset, l.rgba.size(), l.width, l.height);
            texel_offset += l.rgba.size();
        }
    }
    TextureTables out;
    out.textures = fbb.CreateVectorOfStructs(textures);
    out.levels = fbb.CreateVectorOfStructs(levels);
    if (!s.skybox) return out;
    std::vector<fb::TextureLevel> sky_levels;
    for (const std::vector<MipLevel>& face : s.skybox->faces) {
        for (const MipLevel& l : face) {
            sky_levels.emplace_back(texel_offset, l.rgba.size(), l.width, l.height);
            texel_offset += l.rgba.size();
        }
    }
    auto sky_level_table = fbb.CreateVectorOfStructs(sky_levels);
    auto sky_sources = fbb.CreateVectorOfStrings(s.skybox->sources);
    out.skybox = fb::CreateSkybox(
        fbb, s.skybox->face_size(), static_cast<uint32_t>(s.skybox->faces[0].size()),
        sky_level_table, to_fb(s.skybox->layout), sky_sources,
        static_cast<uint32_t>(s.skybox->line), static_cast<fb::TextureFormat>(s.skybox->format));
    return out;
}

struct CommandTables {
    Structs<fb::Material> materials;
    Structs<fb::Draw> draws;
    Structs<fb::DrawCommand> commands;
    Structs<fb::Batch> batches;
};

CommandTables add_commands(flatbuffers::FlatBufferBuilder& fbb, const CompiledScene& s) {
    CommandTables out;
    out.materials = create_structs<fb::Material>(fbb, s.materials, [](const Material& m) {
        return fb::Material(to_fb(m.diffuse), to_fb(m.ambient), to_fb(m.specular),
                            to_fb(m.emissive), to_fb(m.color), m.shininess, m.texture, 0, 0);
    });
    out.draws = create_structs<fb::Draw>(fbb, s.commands.draws, [](const FlatDraw& d) {
        return fb::Draw(d.node, d.mesh, d.material, static_cast<uint32_t>(d.line));
    });
    out.commands = create_structs<fb::DrawCommand>(
        fbb, s.commands.commands,
        [](const DrawCommand& c) {
            return fb::DrawCommand(c.count, c.instance_count, c.first_index, c.base_vertex,
                                   c.base_instance);
        },
        kCommandAlignment);
    out.batches = create_structs<fb::Batch>(fbb, s.commands.batches, [](const Batch& b) {
        return fb::Batch(static_cast<fb::Pipeline>(b.pipeline),
                         static_cast<fb::VertexFormat>(b.format), b.texture, b.first_command,
                         b.command_count);
    });
    return out;
}

// What the inspector and messages name: the generator, the files read and, per node and per
// draw, where it was written.
struct SourceTables {
    flatbuffers::Offset<flatbuffers::String> generator, source;
    Strings mesh_sources, texture_sources, source_files;
    flatbuffers::Offset<flatbuffers::Vector<uint32_t>> node_files, draw_files;
    Strings node_transforms;
    Strings names; // all three unset when the scene names nothing
    flatbuffers::Offset<flatbuffers::Vector<int32_t>> node_names, draw_names;
    flatbuffers::Offset<flatbuffers::Vector<float>> draw_axes; // null when no model asks
};

// Each distinct name once, in order of first use, and per node and per draw its index (-1:
// none). Unset when nothing is named, so that a scene without names writes the bytes it always
// has.
// Each draw's axis= length (0: none), or nothing when no model asks.
void add_draw_axes(flatbuffers::FlatBufferBuilder& fbb, const CompiledScene& s, SourceTables& out) {
    std::vector<float> axes;
    axes.reserve(s.commands.draws.size());
    bool any = false;
    for (const FlatDraw& d : s.commands.draws) {
        axes.push_back(d.axis);
        any = any || d.axis != 0.0f;
    }
    if (any) out.draw_axes = fbb.CreateVector(axes);
}

void add_names(flatbuffers::FlatBufferBuilder& fbb, const CompiledScene& s, SourceTables& out) {
    std::vector<std::string> names;
    std::unordered_map<std::string, int32_t> index_of;
    const auto index = [&](const std::string& name) -> int32_t {
        if (name.empty()) return -1;
        const auto [it, added] = index_of.emplace(name, static_cast<int32_t>(names.size()));
        if (added) names.push_back(name);
        return it->second;
    };
    std::vector<int32_t> node_names, draw_names;
    node_names.reserve(s.flat.nodes.size());
    for (const FlatNode& node : s.flat.nodes)
        node_names.push_back(index(node.name));
    draw_names.reserve(s.commands.draws.size());
    for (const FlatDraw& d : s.commands.draws)
        draw_names.push_back(index(d.name));
    add_draw_axes(fbb, s, out);
    if (names.empty()) return;
    out.names = fbb.CreateVectorOfStrings(names);
    out.node_names = fbb.CreateVector(node_names);
    out.draw_names = fbb.CreateVector(draw_names);
}

SourceTables add_sources(flatbuffers::FlatBufferBuilder& fbb, const CompiledScene& s) {
    SourceTables out;
    out.generator = fbb.CreateString("orreryc " ORRERY_VERSION);
    out.source = fbb.CreateString(s.source);
    out.mesh_sources = fbb.CreateVectorOfStrings(s.mesh_sources);
    out.texture_sources = fbb.CreateVectorOfStrings(s.texture_sources);
    out.source_files = fbb.CreateVectorOfStrings(s.source_files);
    std::vector<uint32_t> node_file_table, draw_file_table;
    std::vector<flatbuffers::Offset<flatbuffers::String>> transform_texts;
    node_file_table.reserve(s.flat.nodes.size());
    transform_texts.reserve(s.flat.nodes.size());
    for (const FlatNode& node : s.flat.nodes) {
        node_file_table.push_back(static_cast<uint32_t>(node.source_file));
        // Shared: most groups' texts repeat (empty, or the same few transforms).
        transform_texts.push_back(fbb.CreateSharedString(node.transforms));
    }
    draw_file_table.reserve(s.commands.draws.size());
    for (const FlatDraw& d : s.commands.draws)
        draw_file_table.push_back(static_cast<uint32_t>(d.source_file));
    out.node_files = fbb.CreateVector(node_file_table);
    out.draw_files = fbb.CreateVector(draw_file_table);
    out.node_transforms = fbb.CreateVector(transform_texts);
    add_names(fbb, s, out);
    return out;
}

// Each light's spot falloff, or null when no light has one: a scene without them keeps the
// bytes it had before they existed.
flatbuffers::Offset<flatbuffers::Vector<const fb::LightSpot*>>
add_light_spots(flatbuffers::FlatBufferBuilder& fbb, const std::vector<FlatLight>& lights) {
    const bool any = std::any_of(lights.begin(), lights.end(), [](const FlatLight& l) {
        return l.spot_exponent != 0.0f || l.outer_cutoff_degrees > 0.0f;
    });
    if (!any) return {};
    return create_structs<fb::LightSpot>(fbb, lights, [](const FlatLight& l) {
        const float outer =
            l.outer_cutoff_degrees > 0.0f ? l.outer_cutoff_degrees : l.cutoff_degrees;
        return fb::LightSpot(l.spot_exponent, outer);
    });
}

// The tables, in the order they have always been written: the bytes depend on it.
void add_scene(flatbuffers::FlatBufferBuilder& fbb, const CompiledScene& s,
               const SectionPlan& plan) {
    auto meshes = create_structs<fb::Mesh>(fbb, s.geometry.meshes, [](const MeshRange& m) {
        return fb::Mesh(m.first_index, m.index_count, m.base_vertex, m.vertex_count,
                        to_fb(m.bounds), static_cast<fb::VertexFormat>(m.format), m.first_chunk,
                        m.chunk_count);
    });
    auto chunks = create_structs<fb::MeshChunk>(fbb, s.geometry.chunks, [](const MeshChunk& c) {
        return fb::MeshChunk(c.first_index, c.index_count, c.base_vertex, c.vertex_count);
    });
    const NodeTables nodes = add_nodes(fbb, s.flat);
    auto lights = create_structs<fb::Light>(fbb, s.lights, [](const FlatLight& l) {
        return fb::Light(static_cast<fb::LightType>(l.type), l.node, to_fb(l.position),
                         to_fb(l.direction), l.cutoff_degrees, static_cast<uint32_t>(l.line),
                         to_fb(l.diffuse), to_fb(l.specular), to_fb(l.ambient),
                         l.constant_attenuation, l.linear_attenuation, l.quadratic_attenuation);
    });
    const TextureTables textures = add_textures(fbb, s);
    const CommandTables commands = add_commands(fbb, s);
    const SourceTables sources = add_sources(fbb, s);
    const auto light_spots = add_light_spots(fbb, s.lights);

    const fb::Window window(static_cast<uint32_t>(s.window.width),
                            static_cast<uint32_t>(s.window.height));
    const fb::Camera camera(to_fb(s.camera.position), to_fb(s.camera.look_at), to_fb(s.camera.up),
                            s.camera.fov_degrees, s.camera.near, s.camera.far);
    const fb::Bounds bounds = to_fb(s.bounds);
    const fb::Section vertex_section = plan.section(kVertices),
                      index_section = plan.section(kIndices),
                      quantized_section = plan.section(kQuantizedVertices),
                      index16_section = plan.section(kIndices16),
                      texel_section = plan.section(kTexels);

    fb::SceneBuilder scene(fbb);
    scene.add_format_version(static_cast<uint32_t>(fb::FormatVersion::Current));
    scene.add_generator(sources.generator);
    scene.add_window(&window);
    scene.add_camera(&camera);
    scene.add_vertices(&vertex_section);
    scene.add_indices(&index_section);
    scene.add_quantized_vertices(&quantized_section);
    scene.add_indices16(&index16_section);
    scene.add_texels(&texel_section);
    scene.add_meshes(meshes);
    scene.add_mesh_chunks(chunks);
    scene.add_nodes(nodes.nodes);
    scene.add_materials(commands.materials);
    scene.add_draws(commands.draws);
    scene.add_commands(commands.commands);
    scene.add_batches(commands.batches);
    scene.add_scene_bounds(&bounds);
    scene.add_anim_ops(nodes.ops);
    scene.add_matrices(nodes.matrices);
    scene.add_curve_points(nodes.points);
    scene.add_lights(lights);
    scene.add_textures(textures.textures);
    scene.add_texture_levels(textures.levels);
    scene.add_source(sources.source);
    scene.add_mesh_sources(sources.mesh_sources);
    scene.add_texture_sources(sources.texture_sources);
    if (s.skybox) scene.add_skybox(textures.skybox);
    scene.add_source_files(sources.source_files);
    scene.add_node_files(sources.node_files);
    scene.add_draw_files(sources.draw_files);
    scene.add_node_transforms(sources.node_transforms);
    if (!sources.names.IsNull()) {
        scene.add_names(sources.names);
        scene.add_node_names(sources.node_names);
        scene.add_draw_names(sources.draw_names);
    }
    if (!nodes.course_frames.IsNull()) {
        scene.add_course_frames(nodes.course_frames);
        scene.add_course_up(nodes.course_up);
    }
    // Written only when asked for, so that a scene without them keeps its bytes.
    if (s.window.axes) scene.add_show_axes(true);
    if (!nodes.path_segments.IsNull()) scene.add_path_segments(nodes.path_segments);
    if (!sources.draw_axes.IsNull()) scene.add_draw_axes(sources.draw_axes);
    if (!light_spots.IsNull()) scene.add_light_spots(light_spots);
    fbb.FinishSizePrefixed(scene.Finish(), fb::SceneIdentifier());
}

// Each section written once, in place; the padding between them stays as `blob` has it (zero).
void write_sections(const CompiledScene& s, const SectionPlan& plan, uint8_t* sections) {
    const PackedGeometry& g = s.geometry;
    Vertex* vertices = reinterpret_cast<Vertex*>(sections + plan.offset[kVertices]);
    uint32_t* indices = reinterpret_cast<uint32_t*>(sections + plan.offset[kIndices]);
    for (size_t i = 0; i < g.meshes.size(); ++i) {
        const MeshRange& range = g.meshes[i];
        if (range.format != VertexFormat::Float32) continue;
        const PreparedMesh& m = g.float_meshes[i];
        if (m.primitive) {
            tessellate_into(*m.primitive, vertices + range.base_vertex,
                            indices + range.first_index);
            continue;
        }
        std::copy(m.mesh.vertices.begin(), m.mesh.vertices.end(), vertices + range.base_vertex);
        std::copy(m.mesh.indices.begin(), m.mesh.indices.end(), indices + range.first_index);
    }
    std::copy(g.quantized_vertices.begin(), g.quantized_vertices.end(),
              reinterpret_cast<QuantizedVertex*>(sections + plan.offset[kQuantizedVertices]));
    std::copy(g.indices16.begin(), g.indices16.end(),
              reinterpret_cast<uint16_t*>(sections + plan.offset[kIndices16]));
    uint8_t* texel_out = sections + plan.offset[kTexels];
    for (const CookedTexture& t : s.textures)
        for (const MipLevel& l : t.levels)
            texel_out = std::copy(l.rgba.begin(), l.rgba.end(), texel_out);
    if (s.skybox)
        for (const std::vector<MipLevel>& face : s.skybox->faces)
            for (const MipLevel& l : face)
                texel_out = std::copy(l.rgba.begin(), l.rgba.end(), texel_out);
}

} // namespace

Result<std::vector<uint8_t>> write_blob(const CompiledScene& s) {
    const std::string too_big = too_large(s);
    if (!too_big.empty()) return Error{too_big};
    flatbuffers::FlatBufferBuilder fbb(static_cast<size_t>(estimated_table_size(s)));
    fbb.ForceDefaults(true); // every field present: byte layout does not depend on values
    const SectionPlan plan = plan_sections(s);
    add_scene(fbb, s, plan);
    if (fbb.GetSize() - blob_layout::kPrefixBytes > blob_layout::kMaxFlatBufferBytes)
        return Error{"the scene's tables would be larger than the 2 GiB FlatBuffers can address"};

    // The FlatBuffer, zero padding, then the sections.
    const uint64_t base = blob_layout::section_base(fbb.GetSize() - blob_layout::kPrefixBytes);
    const size_t size = static_cast<size_t>(base + plan.end);
    std::vector<uint8_t> blob;
    blob.reserve(size);
    advise_huge_pages(blob.data(), size);
    blob.resize(size);
    std::memcpy(blob.data(), fbb.GetBufferPointer(), fbb.GetSize());
    write_sections(s, plan, blob.data() + base);
    return blob;
}

} // namespace orrery
