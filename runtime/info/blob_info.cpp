#include "info/blob_info.h"

#include "text/utf8_text.h"

#include <cstdio>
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

std::string json_quote(const std::string& text) {
    std::string out = "\"";
    for (char c : utf8_text(text)) { // JSON is UTF-8; a Latin-1 file name is not
        if (c == '"' || c == '\\') {
            out += '\\';
            out += c;
        } else if (static_cast<unsigned char>(c) < 0x20) {
            char buffer[8];
            std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
            out += buffer;
        } else {
            out += c;
        }
    }
    return out + "\"";
}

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
    for (const fb::Light* l : *s.lights())
        out << "  " << light_name(l->type()) << " at (" << l->position().x() << ", "
            << l->position().y() << ", " << l->position().z() << ") direction ("
            << l->direction().x() << ", " << l->direction().y() << ", " << l->direction().z() << ")"
            << (l->node() >= 0 ? ", on node " + std::to_string(l->node()) : "") << ", diffuse "
            << rgb(l->diffuse()) << ", specular " << rgb(l->specular()) << ", ambient "
            << rgb(l->ambient()) << ", attenuation " << l->constant_attenuation() << " "
            << l->linear_attenuation() << " " << l->quadratic_attenuation() << " (line "
            << l->source_line() << ")\n";

    out << "\nnodes:\n";
    const std::vector<int> depth = node_depths(s);
    std::vector<std::vector<uint32_t>> draws_of(s.nodes()->size());
    for (uint32_t i = 0; i < s.draws()->size(); ++i)
        draws_of[s.draws()->Get(i)->node()].push_back(i);
    for (uint32_t i = 0; i < s.nodes()->size(); ++i) {
        const fb::Node& n = *s.nodes()->Get(i);
        const std::string indent(2 + 2 * depth[i], ' ');
        out << indent << "group " << i << " (line " << n.source_line()
            << included_file(s, s.node_files(), i) << ")";
        for (uint32_t k = 0; k < n.op_count(); ++k) {
            const fb::AnimOp& op = *s.anim_ops()->Get(n.first_op() + k);
            out << (k ? ", " : ": ") << op_name(op.kind());
            if (op.kind() != fb::AnimOpKind::Matrix) out << " " << op.period() << " s";
        }
        out << "\n";
        for (uint32_t d : draws_of[i]) {
            const fb::Draw& draw = *s.draws()->Get(d);
            out << indent << "  model (line " << draw.source_line()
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
    return out.str();
}

std::string describe_blob_json(const fb::Scene& s, size_t file_size) {
    std::ostringstream out;
    out << "{\n  \"format_version\": " << s.format_version()
        << ",\n  \"generator\": " << json_quote(s.generator() ? s.generator()->str() : "")
        << ",\n  \"source\": " << json_quote(s.source() ? s.source()->str() : "")
        << ",\n  \"bytes\": " << file_size << ",\n  \"window\": {\"width\": " << s.window()->width()
        << ", \"height\": " << s.window()->height() << "},\n  \"triangles\": " << triangle_count(s)
        << ",\n  \"sections\": {";
    const std::vector<Section> list = sections(s);
    for (size_t i = 0; i < list.size(); ++i)
        out << (i ? ", " : "") << "\"" << list[i].name << "\": {\"count\": " << list[i].count
            << ", \"bytes\": " << list[i].bytes << "}";
    out << "},\n  \"meshes\": [";
    for (uint32_t i = 0; i < s.meshes()->size(); ++i) {
        const fb::Mesh& m = *s.meshes()->Get(i);
        out << (i ? ", " : "") << "{\"source\": " << json_quote(string_at(s.mesh_sources(), i))
            << ", \"vertices\": " << m.vertex_count() << ", \"triangles\": " << m.index_count() / 3
            << ", \"format\": \""
            << (m.format() == fb::VertexFormat::Quantized16 ? "quantized16" : "float32")
            << "\", \"chunks\": " << m.chunk_count() << "}";
    }
    out << "],\n  \"textures\": [";
    for (uint32_t i = 0; i < s.textures()->size(); ++i) {
        const fb::Texture& t = *s.textures()->Get(i);
        const fb::TextureLevel& base = *s.texture_levels()->Get(t.first_level());
        out << (i ? ", " : "") << "{\"source\": " << json_quote(string_at(s.texture_sources(), i))
            << ", \"width\": " << base.width() << ", \"height\": " << base.height()
            << ", \"levels\": " << t.level_count() << ", \"format\": \""
            << texture_format_name(t.format()) << "\", \"bytes\": "
            << level_bytes(s.texture_levels(), t.first_level(), t.level_count()) << "}";
    }
    out << "],\n  \"skybox\": ";
    if (const fb::Skybox* sky = s.skybox()) {
        out << "{\"layout\": \"" << layout_name(sky->layout())
            << "\", \"face_size\": " << sky->face_size() << ", \"levels\": " << sky->level_count()
            << ", \"sources\": [";
        if (sky->sources())
            for (uint32_t i = 0; i < sky->sources()->size(); ++i)
                out << (i ? ", " : "") << json_quote(sky->sources()->Get(i)->str());
        out << "], \"line\": " << sky->source_line() << ", \"format\": \""
            << texture_format_name(sky->format()) << "\", \"bytes\": "
            << level_bytes(sky->levels(), 0, sky->levels() ? sky->levels()->size() : 0) << "}";
    } else {
        out << "null";
    }
    out << ",\n  \"lights\": [";
    auto json_rgb = [](const fb::Vec3& v) {
        std::ostringstream text;
        text << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
        return text.str();
    };
    for (uint32_t i = 0; i < s.lights()->size(); ++i) {
        const fb::Light& l = *s.lights()->Get(i);
        out << (i ? ", " : "") << "{\"type\": \"" << light_name(l.type())
            << "\", \"node\": " << l.node() << ", \"diffuse\": " << json_rgb(l.diffuse())
            << ", \"specular\": " << json_rgb(l.specular())
            << ", \"ambient\": " << json_rgb(l.ambient()) << ", \"attenuation\": ["
            << l.constant_attenuation() << ", " << l.linear_attenuation() << ", "
            << l.quadratic_attenuation() << "], \"line\": " << l.source_line() << "}";
    }
    out << "],\n  \"nodes\": [";
    for (uint32_t i = 0; i < s.nodes()->size(); ++i) {
        const fb::Node& n = *s.nodes()->Get(i);
        out << (i ? ",\n    " : "\n    ") << "{\"parent\": " << n.parent()
            << ", \"line\": " << n.source_line()
            << ", \"animated\": " << (n.op_count() ? "true" : "false") << "}";
    }
    out << "],\n  \"draws\": [";
    for (uint32_t i = 0; i < s.draws()->size(); ++i) {
        const fb::Draw& d = *s.draws()->Get(i);
        out << (i ? ", " : "") << "{\"node\": " << d.node() << ", \"mesh\": " << d.mesh()
            << ", \"material\": " << d.material() << ", \"line\": " << d.source_line() << "}";
    }
    out << "],\n  \"batches\": [";
    for (uint32_t i = 0; i < s.batches()->size(); ++i) {
        const fb::Batch& b = *s.batches()->Get(i);
        out << (i ? ", " : "") << "{\"pipeline\": \"" << pipeline_name(b.pipeline())
            << "\", \"texture\": " << b.texture() << ", \"first_command\": " << b.first_command()
            << ", \"command_count\": " << b.command_count() << "}";
    }
    out << "]\n}\n";
    return out.str();
}

} // namespace orrery
