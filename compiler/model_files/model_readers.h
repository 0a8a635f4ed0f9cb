// The readers behind read_model_text (model_formats.h), one per model file format and each in
// its own source file; parse_3d (model_file.h) is the .3d one.
//
// Each takes the whole file's text, already known (by model_formats.cpp's detection) to be in its
// format, and returns the mesh (adding what it assumed to `notes`) or what is wrong and on which
// line. They do no detection, read no file, and never throw on bad input.
#pragma once

#include "ir/mesh.h"
#include "model_files/model_text.h"

#include "result.h"

#include <string>
#include <string_view>

namespace orrery {

// Wavefront OBJ, through tinyobjloader (obj_reader.cpp).
Result<Mesh> read_obj(const std::string& text, ReadNotes& notes);

// One vertex per line (x y z, x y z nx ny nz or x y z nx ny nz u v), three lines a triangle, an
// optional count first (triangle_soup_reader.cpp).
Result<Mesh> read_triangle_soup(const std::string& text, ReadNotes& notes);

// "# Vertexes" then "v x y z nx ny nz u v" lines, "# Faces" then "f i j k" lines
// (vertexes_faces_reader.cpp).
Result<Mesh> read_vertexes_faces(const std::string& text, ReadNotes& notes);

// A '#' line that names a section of that format: "# Vertexes" or "# Vertices" (and with
// `faces`, "# Faces"), any case, an optional ':'.
bool is_vertexes_faces_marker(std::string_view line, bool faces);

// "Vertices: N", "Normals: N", "TexCoords: N", "Indices: N" sections (sectioned_reader.cpp).
Result<Mesh> read_sectioned(const std::string& text, ReadNotes& notes);

// A line that starts one of those sections ("Vertices:" and so on, any case).
bool is_section_header(std::string_view line);

// A line of 0-based indices, each followed by a comma, then a count and that many positions,
// normals and UVs (index_line_reader.cpp).
Result<Mesh> read_index_line(const std::string& text, ReadNotes& notes);

// Whole numbers each followed by a comma ("0,1,2,"): the index line that starts that format.
bool is_index_line(std::string_view line);

// Three corners a line, each "x,y,z"; or "t:", "n:" and "v:" lines of positions, normals and
// UVs, paired by order (comma_triples_reader.cpp).
Result<Mesh> read_comma_triples(const std::string& text, ReadNotes& notes);

// A line of that format: "t:", "n:" or "v:" first, or exactly three words, each three numbers
// joined by two commas.
bool is_comma_triples_line(std::string_view line);

// <model type="4" size="N"> with <point x y z/> children, then optional <normals> and
// <texture> lists of as many points (xml_model_reader.cpp).
Result<Mesh> read_xml_model(const std::string& text, ReadNotes& notes);

// Raw little-endian float dumps (float_dump_reader.cpp). FloatDump: int32 N, then N positions,
// N normals and N UVs (4 + 32 N bytes) or N positions alone (4 + 12 N). VertexRecords: no
// header, 40 bytes a vertex (x y z w=1, normal, UV, int32 id 0), three a triangle.
// float_dump_format recognises either only from the exact size (and, without a header, every
// record's w and id); no text file can have such a size and header.
enum class FloatDumpKind { None, Counted, Records };
FloatDumpKind float_dump_format(std::string_view bytes);
Result<Mesh> read_float_dump(std::string_view bytes, FloatDumpKind kind, ReadNotes& notes);

// For bytes that are no format: why they look like a float dump cut short or padded ("its
// first 4 bytes count 3 vertices, which take 100 bytes, but the file has 96"); empty when they
// do not look like one.
std::string float_dump_near_miss(std::string_view bytes);

} // namespace orrery
