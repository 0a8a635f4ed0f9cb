// The readers behind read_model_text (model_formats.h), one per model file format and each in
// its own source file; parse_3d (model_file.h) is the fifth.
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

} // namespace orrery
