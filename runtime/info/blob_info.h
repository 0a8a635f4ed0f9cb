// Blob inspection: what is inside a verified blob, as text for people or JSON for tools
// (`orrery info`; the JSON through nlohmann-json, file names as UTF-8). Reads the blob only;
// no GL.
#pragma once

#include "orrery_generated.h"

#include <cstddef>
#include <string>

namespace orrery {

// `file_size` is the blob's size in bytes (the mapping's), for the section table.
std::string describe_blob_text(const fb::Scene& scene, size_t file_size);
std::string describe_blob_json(const fb::Scene& scene, size_t file_size);

// Entry i of an optional string table (mesh or texture sources, source files), or "" where it
// is absent (`orrery info`, the inspector).
std::string string_at(const flatbuffers::Vector<flatbuffers::Offset<flatbuffers::String>>* table,
                      size_t i);

// The name= of node i's group or of draw i's model, or "" where it has none or the blob has no
// names (the inspector, `orrery info`, picking, the glTF export).
std::string node_name(const fb::Scene& scene, size_t node);
std::string draw_name(const fb::Scene& scene, size_t draw);

// "RGBA8", "BC1" or "BC3" (`orrery info`, the inspector).
const char* texture_format_name(fb::TextureFormat format);

} // namespace orrery
