#include "info/blob_info.h"

#include "anim/curve_op.h"
#include "blob/blob.h"
#include "text/utf8_text.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <vector>

namespace orrery {
namespace {

struct Section {
    const char* name;
    size_t count;
    size_t bytes;
};

template <typename T> size_t count_of(const flatbuffers::Vector<T>* v) {
    return v ? v->size() : 0;
}

// The big arrays, beside the FlatBuffer, and the tables inside it.
std::vector<Section> sections(const fb::Scene& s) {
    auto structs = [](const char* name, auto* v, size_t item) {
        return Section{name, count_of(v), count_of(v) * item};
    };
    auto beside = [](const char* name, const fb::Section* v, size_t item) {
        const size_t bytes = v ? static_cast<size_t>(v->size()) : 0;
        return Section{name, bytes / item, bytes};
    };
    return {
        beside("vertices", s.vertices(), sizeof(fb::Vertex)),
        beside("indices", s.indices(), sizeof(uint32_t)),
        beside("quantized_vertices", s.quantized_vertices(), sizeof(fb::QuantizedVertex)),
        beside("indices16", s.indices16(), sizeof(uint16_t)),
        beside("texels", s.texels(), 1),
        structs("meshes", s.meshes(), sizeof(fb::Mesh)),
        structs("mesh_chunks", s.mesh_chunks(), sizeof(fb::MeshChunk)),
        structs("nodes", s.nodes(), sizeof(fb::Node)),
        structs("anim_ops", s.anim_ops(), sizeof(fb::AnimOp)),
        structs("matrices", s.matrices(), sizeof(fb::Mat4)),
        structs("curve_points", s.curve_points(), sizeof(fb::Vec3)),
        structs("materials", s.materials(), sizeof(fb::Material)),
        structs("draws", s.draws(), sizeof(fb::Draw)),
        structs("commands", s.commands(), sizeof(fb::DrawCommand)),
        structs("batches", s.batches(), sizeof(fb::Batch)),
        structs("lights", s.lights(), sizeof(fb::Light)),
        structs("textures", s.textures(), sizeof(fb::Texture)),
        structs("texture_levels", s.texture_levels(), sizeof(fb::TextureLevel)),
        structs("skybox_levels", s.skybox() ? s.skybox()->levels() : nullptr,
                sizeof(fb::TextureLevel)),
    };
}

const char* pipeline_name(fb::Pipeline pipeline) {
    switch (pipeline) {
    case fb::Pipeline::Wireframe:
        return "wireframe";
    case fb::Pipeline::Lit:
        return "lit";
    case fb::Pipeline::LitLines:
        return "lit lines";
    }
    return "?";
}

const char* layout_name(fb::SkyboxLayout layout) {
    switch (layout) {
    case fb::SkyboxLayout::Faces:
        return "faces";
    case fb::SkyboxLayout::Equirectangular:
        return "equirectangular";
    case fb::SkyboxLayout::HorizontalCross:
        return "horizontal cross";
    case fb::SkyboxLayout::VerticalCross:
        return "vertical cross";
    }
    return "?";
}

// The bytes of levels[first .. first + count).
uint64_t level_bytes(const flatbuffers::Vector<const fb::TextureLevel*>* levels, uint32_t first,
                     uint32_t count) {
    uint64_t bytes = 0;
    for (uint32_t k = 0; levels && k < count; ++k)
        bytes += levels->Get(first + k)->size();
    return bytes;
}

// The skybox's image files, as written, joined by ", ".
std::string skybox_sources(const fb::Skybox& sky) {
    std::string out;
    if (sky.sources())
        for (uint32_t i = 0; i < sky.sources()->size(); ++i)
            out += (i ? ", " : "") + sky.sources()->Get(i)->str();
    return out;
}

std::string rgb(const fb::Vec3& v) {
    std::ostringstream out;
    out << v.x() << " " << v.y() << " " << v.z();
    return out.str();
}

const char* op_name(fb::AnimOpKind kind) {
    switch (kind) {
    case fb::AnimOpKind::Matrix:
        return "matrix";
    case fb::AnimOpKind::Spin:
        return "spin";
    case fb::AnimOpKind::Curve:
        return "curve";
    }
    return "?";
}

// ", cutoff 30, exponent 10, outer cutoff 40" for a spot (its exponent and outer cutoff only
// when it has them), nothing for another light.
std::string spot_text(const fb::Scene& s, uint32_t light) {
    const fb::Light& l = *s.lights()->Get(light);
    if (l.type() != fb::LightType::Spot) return "";
    std::ostringstream out;
    out << ", cutoff " << l.cutoff_degrees();
    const fb::LightSpot spot = light_spot(s, light);
    if (spot.exponent() != 0.0f) out << ", exponent " << spot.exponent();
    if (spot.outer_cutoff_degrees() != l.cutoff_degrees())
        out << ", outer cutoff " << spot.outer_cutoff_degrees();
    return out.str();
}

const char* light_name(fb::LightType type) {
    switch (type) {
    case fb::LightType::Point:
        return "point";
    case fb::LightType::Directional:
        return "directional";
    case fb::LightType::Spot:
        return "spot";
    }
    return "?";
}

uint64_t triangle_count(const fb::Scene& s) {
    uint64_t total = 0;
    for (const fb::DrawCommand* c : *s.commands())
        total += c->count() / 3;
    return total;
}

// Depth of every node, from its parent's (parents come first).
std::vector<int> node_depths(const fb::Scene& s) {
    std::vector<int> depth(s.nodes()->size(), 0);
    for (uint32_t i = 0; i < depth.size(); ++i) {
        const int parent = s.nodes()->Get(i)->parent();
        depth[i] = parent >= 0 ? depth[parent] + 1 : 0;
    }
    return depth;
}

// " of FILE" when a node or draw was written in an included scene file, else "".
std::string included_file(const fb::Scene& s, const flatbuffers::Vector<uint32_t>* files,
                          uint32_t i) {
    if (!files || i >= files->size() || files->Get(i) == 0 || !s.source_files()) return {};
    return " of " + string_at(s.source_files(), files->Get(i));
}

} // namespace

std::string string_at(const flatbuffers::Vector<flatbuffers::Offset<flatbuffers::String>>* table,
                      size_t i) {
    return table && i < table->size() && table->Get(static_cast<uint32_t>(i))
               ? table->Get(static_cast<uint32_t>(i))->str()
               : std::string();
}

namespace {

std::string name_at(const fb::Scene& s, const flatbuffers::Vector<int32_t>* table, size_t i) {
    if (!table || i >= table->size()) return {};
    const int32_t name = table->Get(static_cast<uint32_t>(i));
    return name < 0 ? std::string() : string_at(s.names(), static_cast<size_t>(name));
}

} // namespace

std::string node_name(const fb::Scene& scene, size_t node) {
    return name_at(scene, scene.node_names(), node);
}

std::string draw_name(const fb::Scene& scene, size_t draw) {
    return name_at(scene, scene.draw_names(), draw);
}

const char* texture_format_name(fb::TextureFormat format) {
    switch (format) {
    case fb::TextureFormat::RGBA8:
        return "RGBA8";
    case fb::TextureFormat::BC1:
        return "BC1";
    case fb::TextureFormat::BC3:
        return "BC3";
    }
    return "unknown";
}

namespace {

// Meshes, materials, textures, the skybox and the lights, as describe_blob_text lists them.
void text_assets(const fb::Scene& s, std::ostringstream& out) {
    out << "\nmeshes:\n";
    for (uint32_t i = 0; i < s.meshes()->size(); ++i) {
        const fb::Mesh& m = *s.meshes()->Get(i);
        out << "  " << i << ": " << string_at(s.mesh_sources(), i) << ", " << m.vertex_count()
            << " vertices, " << m.index_count() / 3 << " triangles, "
            << (m.format() == fb::VertexFormat::Quantized16 ? "quantized16" : "float32");
        if (m.chunk_count() > 1) out << " in " << m.chunk_count() << " chunks";
        out << "\n";
    }
    out << "\nmaterials:\n";
    for (uint32_t i = 0; i < s.materials()->size(); ++i) {
        const fb::Material& m = *s.materials()->Get(i);
        out << "  " << i << ": diffuse " << m.diffuse().x() << " " << m.diffuse().y() << " "
            << m.diffuse().z() << ", emissive " << m.emissive().x() << " " << m.emissive().y()
            << " " << m.emissive().z() << ", shininess " << m.shininess() << ", texture "
            << m.texture() << ", colour " << m.color().x() << " " << m.color().y() << " "
            << m.color().z() << "\n";
    }
    out << "\ntextures:\n";
    for (uint32_t i = 0; i < s.textures()->size(); ++i) {
        const fb::Texture& t = *s.textures()->Get(i);
        const fb::TextureLevel& base = *s.texture_levels()->Get(t.first_level());
        out << "  " << i << ": " << string_at(s.texture_sources(), i) << ", " << base.width() << "x"
            << base.height() << ", " << t.level_count() << " levels (line " << t.source_line()
            << "), " << texture_format_name(t.format()) << ", "
            << level_bytes(s.texture_levels(), t.first_level(), t.level_count()) << " B\n";
    }
    out << "\nskybox: ";
    if (const fb::Skybox* sky = s.skybox())
        out << layout_name(sky->layout()) << " " << skybox_sources(*sky) << ", 6 faces of "
            << sky->face_size() << "x" << sky->face_size() << ", " << sky->level_count()
            << " levels (line " << sky->source_line() << "), " << texture_format_name(sky->format())
            << ", " << level_bytes(sky->levels(), 0, sky->levels() ? sky->levels()->size() : 0)
            << " B\n";
    else
        out << "none\n";
    out << "\nlights:\n";
    for (uint32_t i = 0; i < s.lights()->size(); ++i) {
        const fb::Light* l = s.lights()->Get(i);
        out << "  " << light_name(l->type()) << " at (" << l->position().x() << ", "
            << l->position().y() << ", " << l->position().z() << ") direction ("
            << l->direction().x() << ", " << l->direction().y() << ", " << l->direction().z() << ")"
            << (l->node() >= 0 ? ", on node " + std::to_string(l->node()) : "") << spot_text(s, i)
            << ", diffuse " << rgb(l->diffuse()) << ", specular " << rgb(l->specular())
            << ", ambient " << rgb(l->ambient()) << ", attenuation " << l->constant_attenuation()
            << " " << l->linear_attenuation() << " " << l->quadratic_attenuation() << " (line "
            << l->source_line() << ")\n";
    }
}

// ' "Earth"' after a group or a model that has a name, nothing otherwise.
std::string quoted(const std::string& name) {
    return name.empty() ? std::string() : " \"" + name + "\"";
}

// The node tree with its models, and the batches.
void text_graph(const fb::Scene& s, std::ostringstream& out) {
    out << "\nnodes:\n";
    const std::vector<int> depth = node_depths(s);
    std::vector<std::vector<uint32_t>> draws_of(s.nodes()->size());
    for (uint32_t i = 0; i < s.draws()->size(); ++i)
        draws_of[s.draws()->Get(i)->node()].push_back(i);
    for (uint32_t i = 0; i < s.nodes()->size(); ++i) {
        const fb::Node& n = *s.nodes()->Get(i);
        const std::string indent(2 + 2 * depth[i], ' ');
        out << indent << "group " << i << quoted(node_name(s, i)) << " (line " << n.source_line()
            << included_file(s, s.node_files(), i) << ")";
        for (uint32_t k = 0; k < n.op_count(); ++k) {
            const fb::AnimOp& op = *s.anim_ops()->Get(n.first_op() + k);
            out << (k ? ", " : ": ") << op_name(op.kind());
            if (op.kind() != fb::AnimOpKind::Matrix) out << " " << op.period() << " s";
            if (op.kind() == fb::AnimOpKind::Curve && op.align())
                out << (course_frames_of(s, n.first_op() + k) >= 0 ? " aligned as the course"
                                                                   : " aligned");
        }
        out << "\n";
        for (uint32_t d : draws_of[i]) {
            const fb::Draw& draw = *s.draws()->Get(d);
            out << indent << "  model" << quoted(draw_name(s, d)) << " (line " << draw.source_line()
                << included_file(s, s.draw_files(), d) << "): mesh " << draw.mesh() << " "
                << string_at(s.mesh_sources(), draw.mesh()) << ", material " << draw.material()
                << "\n";
        }
    }
    out << "\nbatches:\n";
    for (uint32_t i = 0; i < s.batches()->size(); ++i) {
        const fb::Batch& b = *s.batches()->Get(i);
        out << "  " << i << ": " << pipeline_name(b.pipeline()) << ", texture " << b.texture()
            << ", commands " << b.first_command() << ".." << b.first_command() + b.command_count()
            << "\n";
    }
}

} // namespace

std::string describe_blob_text(const fb::Scene& s, size_t file_size) {
    std::ostringstream out;
    out << "format version " << s.format_version() << ", written by "
        << (s.generator() ? s.generator()->str() : "?") << " from "
        << (s.source() ? s.source()->str() : "?") << "\n";
    out << "window " << s.window()->width() << "x" << s.window()->height() << ", camera at ("
        << s.camera()->position().x() << ", " << s.camera()->position().y() << ", "
        << s.camera()->position().z() << ") looking at (" << s.camera()->look_at().x() << ", "
        << s.camera()->look_at().y() << ", " << s.camera()->look_at().z() << "), fov "
        << s.camera()->fov_y_degrees() << "\n";
    out << file_size << " bytes, " << triangle_count(s) << " triangles drawn in "
        << s.batches()->size() << " batches\n\nsections:\n";
    for (const Section& section : sections(s))
        out << "  " << section.name << ": " << section.count << " (" << section.bytes
            << " bytes)\n";

    text_assets(s, out);
    text_graph(s, out);
    return out.str();
}

namespace {

using Json = nlohmann::ordered_json; // keys in the order written, as tools read them

// A float as the text output shows it (six significant digits), so that JSON and text agree.
double shown(float value) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", double(value));
    return std::strtod(text, nullptr);
}

Json json_rgb(const fb::Vec3& v) {
    return Json::array({shown(v.x()), shown(v.y()), shown(v.z())});
}

// A blob string as JSON text: JSON is UTF-8, and a Latin-1 file name is not.
std::string json_text(const std::string& bytes) {
    return utf8_text(bytes);
}

Json json_meshes(const fb::Scene& s) {
    Json meshes = Json::array();
    for (uint32_t i = 0; i < s.meshes()->size(); ++i) {
        const fb::Mesh& m = *s.meshes()->Get(i);
        meshes.push_back(
            {{"source", json_text(string_at(s.mesh_sources(), i))},
             {"vertices", m.vertex_count()},
             {"triangles", m.index_count() / 3},
             {"format", m.format() == fb::VertexFormat::Quantized16 ? "quantized16" : "float32"},
             {"chunks", m.chunk_count()}});
    }
    return meshes;
}

Json json_textures(const fb::Scene& s) {
    Json textures = Json::array();
    for (uint32_t i = 0; i < s.textures()->size(); ++i) {
        const fb::Texture& t = *s.textures()->Get(i);
        const fb::TextureLevel& base = *s.texture_levels()->Get(t.first_level());
        textures.push_back(
            {{"source", json_text(string_at(s.texture_sources(), i))},
             {"width", base.width()},
             {"height", base.height()},
             {"levels", t.level_count()},
             {"format", texture_format_name(t.format())},
             {"bytes", level_bytes(s.texture_levels(), t.first_level(), t.level_count())}});
    }
    return textures;
}

Json json_skybox(const fb::Scene& s) {
    const fb::Skybox* sky = s.skybox();
    if (!sky) return nullptr;
    Json sources = Json::array();
    if (sky->sources())
        for (uint32_t i = 0; i < sky->sources()->size(); ++i)
            sources.push_back(json_text(sky->sources()->Get(i)->str()));
    return {{"layout", layout_name(sky->layout())},
            {"face_size", sky->face_size()},
            {"levels", sky->level_count()},
            {"sources", sources},
            {"line", sky->source_line()},
            {"format", texture_format_name(sky->format())},
            {"bytes", level_bytes(sky->levels(), 0, sky->levels() ? sky->levels()->size() : 0)}};
}

Json json_lights(const fb::Scene& s) {
    Json lights = Json::array();
    for (uint32_t i = 0; i < s.lights()->size(); ++i) {
        const fb::Light* l = s.lights()->Get(i);
        lights.push_back({{"type", light_name(l->type())},
                          {"node", l->node()},
                          {"diffuse", json_rgb(l->diffuse())},
                          {"specular", json_rgb(l->specular())},
                          {"ambient", json_rgb(l->ambient())},
                          {"attenuation", Json::array({shown(l->constant_attenuation()),
                                                       shown(l->linear_attenuation()),
                                                       shown(l->quadratic_attenuation())})},
                          {"line", l->source_line()}});
        if (l->type() != fb::LightType::Spot) continue;
        const fb::LightSpot spot = light_spot(s, i);
        lights.back()["cutoff"] = shown(l->cutoff_degrees());
        lights.back()["exponent"] = shown(spot.exponent());
        lights.back()["outer_cutoff"] = shown(spot.outer_cutoff_degrees());
    }
    return lights;
}

// Nodes, draws and batches: the scene graph and what is drawn.
void add_graph(const fb::Scene& s, Json& out) {
    Json nodes = Json::array(), draws = Json::array(), batches = Json::array();
    // "name" only on what has one: the output of a scene without names stays as it was.
    for (uint32_t i = 0; i < s.nodes()->size(); ++i) {
        const fb::Node* n = s.nodes()->Get(i);
        nodes.push_back({{"parent", n->parent()},
                         {"line", n->source_line()},
                         {"animated", n->op_count() != 0}});
        if (const std::string name = node_name(s, i); !name.empty())
            nodes.back()["name"] = json_text(name);
    }
    for (uint32_t i = 0; i < s.draws()->size(); ++i) {
        const fb::Draw* d = s.draws()->Get(i);
        draws.push_back({{"node", d->node()},
                         {"mesh", d->mesh()},
                         {"material", d->material()},
                         {"line", d->source_line()}});
        if (const std::string name = draw_name(s, i); !name.empty())
            draws.back()["name"] = json_text(name);
    }
    for (const fb::Batch* b : *s.batches())
        batches.push_back({{"pipeline", pipeline_name(b->pipeline())},
                           {"texture", b->texture()},
                           {"first_command", b->first_command()},
                           {"command_count", b->command_count()}});
    out["nodes"] = std::move(nodes);
    out["draws"] = std::move(draws);
    out["batches"] = std::move(batches);
}

} // namespace

std::string describe_blob_json(const fb::Scene& s, size_t file_size) {
    Json out;
    out["format_version"] = s.format_version();
    out["generator"] = json_text(s.generator() ? s.generator()->str() : "");
    out["source"] = json_text(s.source() ? s.source()->str() : "");
    out["bytes"] = file_size;
    out["window"] = {{"width", s.window()->width()}, {"height", s.window()->height()}};
    out["triangles"] = triangle_count(s);
    Json sections_json = Json::object();
    for (const Section& section : sections(s))
        sections_json[section.name] = {{"count", section.count}, {"bytes", section.bytes}};
    out["sections"] = std::move(sections_json);
    out["meshes"] = json_meshes(s);
    out["textures"] = json_textures(s);
    out["skybox"] = json_skybox(s);
    out["lights"] = json_lights(s);
    add_graph(s, out);
    return out.dump(2) + "\n";
}

} // namespace orrery
