// Model files by content, the public face of model_files/: whatever a student's generator (or
// Blender) wrote, recognised from its first meaningful lines, never from its name, and read into
// a Mesh. Resolution calls it; the folder also holds the readers behind it (model_readers.h),
// the .3d format that `generator` writes (model_file.h) and the normals computed for a file
// that has none (vertex_normals.h).
//
// Takes the file's text and returns a mesh or a located error (Result); must not read files
// (the caller does), let an exception escape, or know about XML, scenes, primitives or the
// blob. The formats and the detection rule are in docs/3d-format.md ("Other model files the
// compiler reads").
#pragma once

#include "ir/mesh.h"
#include "model_files/model_text.h"

#include "result.h"

#include <optional>
#include <string>
#include <vector>

namespace orrery {

enum class ModelFormat {
    Orrery3d,
    Obj,
    TriangleSoup,
    VertexesFaces,
    SectionedIndexed,
    IndexLine,
    CommaTriples,
    XmlModel,
    FloatDump,
    VertexRecords,
};

// "Orrery .3d", "Wavefront OBJ", ...: for messages.
const char* model_format_name(ModelFormat format);

// A model file read: its mesh, the format its content was recognised as, what the reader
// assumed or computed, worth a note to the user (e.g. "normals computed, smooth within 60
// degrees"; empty when nothing was), and what it repaired, worth a warning (each with its line).
struct ModelFile {
    Mesh mesh;
    ModelFormat format{};
    std::string note;
    std::vector<ReadWarning> warnings;
};

// The format of the text, from its first meaningful lines (cheap: it reads a line or two, or a
// binary dump's header and record markers); nothing when none matches.
//
// First the binary float dumps, which have no lines: a little-endian int32 N then exactly
// N x 32 bytes (position, normal, UV floats) or N x 12 (positions), or else, with no header,
// 40-byte vertex records, the size a multiple of 120, every record's w 1.0 and id 0. Only an
// exact size makes either (model_readers.h, float_dump_format).
//
// Then a UTF-8 byte order mark is passed over, and so are blank lines and lines starting with
// '#', except that a '#' line reading "Vertexes" or "Vertices" (any case, an optional ':') whose
// next meaningful line is 'v' and 8 numbers starts the '# Vertexes'/'# Faces' format. Then the
// first other line decides, tried in this order:
//   "<model" (an XML element)                                         XML model file
//   first word "3d"                                                   Orrery .3d
//   first word an OBJ statement (v vn vt vp f l p o g s usemtl mtllib) Wavefront OBJ
//   "Vertices:", "Normals:", "TexCoords:" or "Indices:" (any case; also "Vertexes:", "UVs:")
//                                                                     sectioned indexed text
//   whole numbers each followed by a comma, and the next line one whole number
//                                                                     index line and sections
//   "t:", "n:" or "v:" first, or three words, each x,y,z              comma triples
//   nothing but numbers (separated by spaces, tabs or commas)         triangle soup
// Anything else is none of them.
std::optional<ModelFormat> detect_model_format(const std::string& text);

// Detects the format and reads the text with that format's reader. To be called with the whole
// file's bytes, as read (binary mode): CRLF and a byte order mark are fine. An error says what
// is wrong and where (its line, 0 for the file as a whole); for a file in none of the formats,
// it lists every format tried and quotes the first line, or for binary bytes that look like a
// float dump cut short, says so.
Result<ModelFile> read_model_text(const std::string& text);

} // namespace orrery
