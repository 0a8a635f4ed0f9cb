// Model files by content: whatever a student's generator (or Blender) wrote, recognised from its
// first meaningful lines, never from its name, and read into a Mesh.
//
// Takes the file's text and returns a mesh or a located error; no file access (the caller reads
// the file), no exception escapes, nothing about XML, scenes or the blob. The formats and the
// detection rule are in docs/3d-format.md ("Other model files the compiler reads").
#pragma once

#include "ir/mesh.h"

#include <optional>
#include <string>

namespace orrery {

enum class ModelFormat { Orrery3d, Obj, TriangleSoup, VertexesFaces, SectionedIndexed };

// "Orrery .3d", "Wavefront OBJ", ...: for messages.
const char* model_format_name(ModelFormat format);

struct ModelFileResult {
    std::optional<Mesh> mesh; // empty on failure
    ModelFormat format{};     // the format recognised (when `recognised`)
    bool recognised = false;  // false: none of the formats matched
    int error_line = 0;       // 1-based; 0: the file as a whole
    std::string error;        // what is wrong; for an unrecognised file, every format tried and
                              // the first line quoted
    std::string note; // what was assumed or computed, e.g. "normals computed, smooth within 60
                      // degrees"; may be set with a mesh (worth a note to the user) or without
};

// The format of the text, from its first meaningful lines (cheap: it reads a line or two);
// nothing when none matches.
//
// A UTF-8 byte order mark is passed over. Then so are blank lines and lines starting with '#',
// except that a '#' line reading "Vertexes" or "Vertices" (any case, an optional ':') whose next
// meaningful line is 'v' and 8 numbers starts the '# Vertexes'/'# Faces' format. Then the first
// other line decides:
//   first word "3d"                                                   Orrery .3d
//   first word an OBJ statement (v vn vt vp f l p o g s usemtl mtllib) Wavefront OBJ
//   "Vertices:", "Normals:", "TexCoords:" or "Indices:" (any case; also "Vertexes:", "UVs:")
//                                                                     sectioned indexed text
//   nothing but numbers (separated by spaces, tabs or commas)         triangle soup
// Anything else is none of them.
std::optional<ModelFormat> detect_model_format(const std::string& text);

// Detects the format and reads the text with that format's reader. To be called with the whole
// file's bytes, as read (binary mode): CRLF and a byte order mark are fine.
ModelFileResult read_model_text(const std::string& text);

} // namespace orrery
