// The .3d model file: what `generator` writes and the compiler reads back (docs/3d-format.md).
//
// A small text format, so students can read and diff it: a header line, the vertex count, one
// vertex per line (position, normal, uv), the triangle count, one triangle per line.
#pragma once

#include "ir/mesh.h"

#include "result.h"

#include <string>

namespace orrery {

inline constexpr const char* k3dMagic = "3d";
inline constexpr int k3dVersion = 1;

// The file's text; `comment` (may be empty) becomes a leading `# ...` line.
std::string format_3d(const Mesh& mesh, const std::string& comment);

// Parses .3d text; an error names what is wrong and its line (1-based, 0 for the file as a
// whole).
Result<Mesh> parse_3d(const std::string& text);

} // namespace orrery
