#include "model_files/model_formats.h"

#include "model_files/model_file.h"
#include "model_files/model_readers.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <exception>
#include <new>

namespace orrery {
namespace {

constexpr ModelFormat kFormats[] = {ModelFormat::Orrery3d,         ModelFormat::Obj,
                                    ModelFormat::TriangleSoup,     ModelFormat::VertexesFaces,
                                    ModelFormat::SectionedIndexed, ModelFormat::IndexLine,
                                    ModelFormat::CommaTriples,     ModelFormat::XmlModel,
                                    ModelFormat::FloatDump,        ModelFormat::VertexRecords};

// What each format's first meaningful line looks like, for the error about a file that is none.
const char* format_start(ModelFormat format) {
    switch (format) {
    case ModelFormat::Orrery3d:
        return "'3d 1'";
    case ModelFormat::Obj:
        return "v, vn, vt, f, o, g, mtllib ... lines";
    case ModelFormat::TriangleSoup:
        return "lines of numbers, an optional count first";
    case ModelFormat::VertexesFaces:
        return "a '# Vertexes' line, then v lines of 8 numbers";
    case ModelFormat::SectionedIndexed:
        return "'Vertices: N'";
    case ModelFormat::IndexLine:
        return "'0,1,2,' then a count line";
    case ModelFormat::CommaTriples:
        return "'x,y,z x,y,z x,y,z' or 't:', 'n:', 'v:' lines";
    case ModelFormat::XmlModel:
        return "'<model type=\"4\" size=\"N\">'";
    case ModelFormat::FloatDump:
        return "an int32 count N, the size exactly 4 + 32 N or 4 + 12 N bytes";
    case ModelFormat::VertexRecords:
        return "40-byte records, w 1.0 and id 0 in each, the size a multiple of 120";
    }
    return "";
}

bool is_obj_statement(std::string_view word) {
    for (const char* s : {"v", "vn", "vt", "vp", "f", "l", "p", "o", "g", "s", "usemtl", "mtllib"})
        if (word == s) return true;
    return false;
}

// 'v' and 8 numbers: a vertex of the '# Vertexes' format (an OBJ vertex has 3, 4, 6 or 7).
bool is_eight_number_vertex(std::string_view line) {
    const std::vector<std::string_view> words = split_words(line, true);
    if (words.size() != 9 || words[0] != "v") return false;
    double value = 0.0;
    for (size_t i = 1; i < words.size(); ++i)
        if (!parse_number(words[i], value)) return false;
    return true;
}

// "<model" as an element's start: the XML model format.
bool is_xml_model_start(std::string_view line) {
    constexpr std::string_view kStart = "<model";
    if (line.substr(0, kStart.size()) != kStart) return false;
    return line.size() == kStart.size() || line[kStart.size()] == ' ' ||
           line[kStart.size()] == '\t' || line[kStart.size()] == '>';
}

// The meaningful line after the one `lines` read last is one whole number (the index line
// format's count of positions).
bool next_is_count(const LineReader& lines) {
    LineReader peek(lines.rest, true);
    TextLine next;
    uint64_t count = 0;
    return peek.next(next) && parse_whole(next.text, UINT64_MAX, count);
}

// Detection as documented in model_formats.h. `first` is set to the line that decided, or to
// nothing (number 0) for a file with no meaningful line.
std::optional<ModelFormat> detect(const std::string& text, TextLine& first) {
    first = {};
    LineReader lines(text, false);
    TextLine line;
    while (lines.next(line)) {
        if (line.text[0] == '#') {
            if (is_vertexes_faces_marker(line.text, false)) {
                LineReader peek(lines.rest, true);
                TextLine next;
                if (peek.next(next) && is_eight_number_vertex(next.text))
                    return ModelFormat::VertexesFaces;
            }
            continue;
        }
        first = line;
        if (is_xml_model_start(line.text)) return ModelFormat::XmlModel;
        const std::vector<std::string_view> words = split_words(line.text, false);
        if (words[0] == "3d") return ModelFormat::Orrery3d;
        if (is_obj_statement(words[0])) return ModelFormat::Obj;
        if (is_section_header(line.text)) return ModelFormat::SectionedIndexed;
        if (is_index_line(line.text) && next_is_count(lines)) return ModelFormat::IndexLine;
        if (is_comma_triples_line(line.text)) return ModelFormat::CommaTriples;
        std::vector<double> numbers;
        std::string_view bad;
        if (parse_number_line(line.text, numbers, bad)) return ModelFormat::TriangleSoup;
        return std::nullopt;
    }
    return std::nullopt;
}

std::string formats_tried() {
    std::string out;
    for (ModelFormat format : kFormats) {
        out += out.empty() ? "" : "; ";
        out += std::string(model_format_name(format)) + ", starting with " + format_start(format);
    }
    return out;
}

// What every reader promises, checked once more here so that no reader's slip reaches the
// blob: whole triangles, indices in range, finite positions, unit normals.
bool mesh_is_valid(const Mesh& mesh) {
    if (mesh.indices.size() % 3 != 0) return false;
    for (uint32_t i : mesh.indices)
        if (i >= mesh.vertices.size()) return false;
    for (const Vertex& v : mesh.vertices) {
        for (int k = 0; k < 3; ++k)
            if (!std::isfinite(v.position[k]) || !std::isfinite(v.normal[k])) return false;
        if (!std::isfinite(v.uv.x) || !std::isfinite(v.uv.y)) return false;
        if (std::fabs(glm::length(v.normal) - 1.0f) > 1e-4f) return false;
    }
    return true;
}

Result<Mesh> read_as(const std::string& text, ModelFormat format, ReadNotes& notes) {
    switch (format) {
    case ModelFormat::IndexLine:
        return read_index_line(text, notes);
    case ModelFormat::CommaTriples:
        return read_comma_triples(text, notes);
    case ModelFormat::XmlModel:
        return read_xml_model(text, notes);
    case ModelFormat::FloatDump:
        return read_float_dump(text, FloatDumpKind::Counted, notes);
    case ModelFormat::VertexRecords:
        return read_float_dump(text, FloatDumpKind::Records, notes);
    case ModelFormat::Orrery3d:
        return parse_3d(text);
    case ModelFormat::Obj:
        return read_obj(text, notes);
    case ModelFormat::TriangleSoup:
        return read_triangle_soup(text, notes);
    case ModelFormat::VertexesFaces:
        return read_vertexes_faces(text, notes);
    case ModelFormat::SectionedIndexed:
        return read_sectioned(text, notes);
    }
    return Error{"cannot be read"};
}

Result<ModelFile> read_detected(const std::string& text, ModelFormat format) {
    ReadNotes notes;
    Result<Mesh> mesh = read_as(text, format, notes);
    if (mesh && !mesh_is_valid(*mesh))
        mesh = Error{"the reader made an invalid mesh (an index out of range or a normal that is "
                     "not unit length)"};
    if (!mesh) {
        Error error = mesh.error();
        // The format is named, since it was judged from the content and may surprise.
        if (format != ModelFormat::Orrery3d)
            error.what += std::string(" (read as ") + model_format_name(format) + ")";
        return error;
    }
    return ModelFile{std::move(mesh).value(), format, std::move(notes.text),
                     std::move(notes.warnings)};
}

} // namespace

const char* model_format_name(ModelFormat format) {
    switch (format) {
    case ModelFormat::Orrery3d:
        return "Orrery .3d";
    case ModelFormat::Obj:
        return "Wavefront OBJ";
    case ModelFormat::TriangleSoup:
        return "triangle soup (x y z per line)";
    case ModelFormat::VertexesFaces:
        return "'# Vertexes'/'# Faces' sections";
    case ModelFormat::SectionedIndexed:
        return "sectioned indexed text (Vertices:/Normals:/TexCoords:/Indices:)";
    case ModelFormat::IndexLine:
        return "index line and counted sections (0,1,2, then points, normals, UVs)";
    case ModelFormat::CommaTriples:
        return "comma triples (x,y,z x,y,z x,y,z; t:/n:/v: lines)";
    case ModelFormat::XmlModel:
        return "XML model (<model type size><point x y z/>)";
    case ModelFormat::FloatDump:
        return "float dump with a count header";
    case ModelFormat::VertexRecords:
        return "float dump of 40-byte vertex records";
    }
    return "unknown";
}

namespace {

// The binary formats, judged from the whole file's size before any line is looked at.
std::optional<ModelFormat> binary_format(std::string_view bytes) {
    switch (float_dump_format(bytes)) {
    case FloatDumpKind::Counted:
        return ModelFormat::FloatDump;
    case FloatDumpKind::Records:
        return ModelFormat::VertexRecords;
    case FloatDumpKind::None:
        break;
    }
    return std::nullopt;
}

} // namespace

std::optional<ModelFormat> detect_model_format(const std::string& text) {
    if (std::optional<ModelFormat> binary = binary_format(text)) return binary;
    TextLine first;
    return detect(text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? text.substr(3) : text, first);
}

Result<ModelFile> read_model_text(const std::string& file_text) {
    try {
        // Windows editors start UTF-8 files with a byte order mark; it is no part of line 1.
        const bool bom = file_text.compare(0, 3, "\xEF\xBB\xBF") == 0;
        const std::string without_bom = bom ? file_text.substr(3) : std::string();
        const std::string& text = bom ? without_bom : file_text;
        if (std::optional<ModelFormat> binary = binary_format(file_text))
            return read_detected(file_text, *binary);
        TextLine first;
        const std::optional<ModelFormat> format = detect(text, first);
        if (format) return read_detected(text, *format);
        if (const std::string hint = float_dump_near_miss(file_text); !hint.empty())
            return Error{"not a model file Orrery reads: " + hint};
        if (first.number == 0)
            return Error{"not a model file: it has nothing but blank lines and comments "
                         "(formats tried: " +
                         formats_tried() + ")"};
        return Error{"not a model file Orrery reads: its first line " + quote_line(first.text) +
                         " starts none of the formats tried: " + formats_tried(),
                     first.number};
    } catch (const std::bad_alloc&) {
        return Error{"not enough memory to read the model"};
    } catch (const std::exception& e) {
        return Error{std::string("cannot be read: ") + e.what()};
    }
}

} // namespace orrery
