// glTF 2.0 export (`orrery export BLOB -o scene.glb | scene.gltf`): a verified blob as a glTF
// asset that Blender, three.js and other tools open.
//
// Does: meshes (quantised ones decoded to float), materials (fixed-function colours mapped to
// metallic-roughness, KHR_materials_unlit for scenes without lights, the exact colours in
// `extras`, emissive past 1 as KHR_materials_emissive_strength), textures as PNG (S3TC levels
// decoded), the node hierarchy as TRS nodes, lights as KHR_lights_punctual, the camera, and the
// animation sampled into glTF channels within a tolerance of the scene's size (docs/gltf-export.md
// says how each part maps). With `compress_mesh`, the same asset with its vertices, indices and
// keys quantised (KHR_mesh_quantization) and encoded by meshoptimizer (EXT_meshopt_compression,
// both required, no uncompressed copy) and its JSON numbers as short as float32 allows
// (docs/gltf-export.md, "Compression", gives the formats and their errors).
//
// Must not: read anything but the verified BlobView; call GL; write a partial file (the output
// is written whole, through a temporary file, or not at all); depend on the time or the machine
// (the same blob gives byte-identical output). Linked by the `orrery` program only: the runtime
// library does not depend on tinygltf.
#pragma once

#include "blob/blob.h"
#include "result.h"

#include <cstdint>
#include <string>
#include <vector>

namespace orrery {

struct GltfExportOptions {
    // Seconds of animation written; 0: the scene's loop (the least common multiple of the
    // periods when that is at most 10 times the longest, else the longest period).
    double duration = 0.0;
    // The largest error the sampled animation may have at any time, as a fraction of the
    // diagonal of the scene's bounds, measured on the points drawn (each draw's mesh bounds).
    double tolerance = 1e-3;
    // Keyframes per Catmull-Rom segment and per spin period; 0: the fewest (a power of two)
    // that keep the error under `tolerance`.
    uint32_t samples_per_segment = 0;
    // Geometry and animation keys quantised (KHR_mesh_quantization) and meshopt-encoded
    // (EXT_meshopt_compression), numbers in the JSON as short as float32 allows.
    bool compress_mesh = false;
};

struct GltfExportStats {
    size_t nodes = 0; // glTF nodes
    size_t meshes = 0;
    size_t materials = 0;
    size_t textures = 0;
    size_t lights = 0;
    size_t channels = 0;            // animation channels
    size_t keyframes = 0;           // keyframes over all channels
    double duration = 0.0;          // seconds of animation written
    uint32_t min_samples = 0;       // fewest keyframes per Catmull-Rom segment or spin period used
    uint32_t max_samples = 0;       // most
    double max_error = 0.0;         // the largest sampling error found (scene units)
    double tolerance = 0.0;         // the bound it was held to (scene units)
    std::vector<std::string> notes; // what could not be carried over (a skybox, line models)
};

enum class GltfContainer {
    Binary,  // .glb: JSON and buffer in one file
    Separate // .gltf + .bin beside it
};

struct GltfExport {
    std::vector<uint8_t> json_or_glb; // the .glb, or the .gltf's JSON text
    std::vector<uint8_t> bin;         // the .bin (Separate only)
    GltfExportStats stats;
};

// The glTF asset of `blob`. `bin_name` is the .bin's file name the JSON refers to (Separate).
// An error says what in the blob glTF cannot hold, or what in `options` is out of range; the
// caller names the blob.
Result<GltfExport> export_gltf(const BlobView& blob, const GltfExportOptions& options,
                               GltfContainer container, const std::string& bin_name);

// The container an output path asks for: .glb Binary, .gltf Separate; an error for any other
// ending (the caller names `path`).
Result<GltfContainer> gltf_container_of(const std::string& path);

// The file name of the .bin written beside a .gltf at `path`, as its JSON refers to it.
std::string gltf_bin_name(const std::string& path);

// Writes an export to `path`: the .glb, or the .gltf with its .bin beside it, the .bin first so
// that a .gltf never names a .bin that is not there whole; each through a temporary file and a
// rename. An error says what could not be written (the caller names `path`; a failed .bin is
// named in the message).
Result<void> write_gltf(const std::string& path, const GltfExport& out);

} // namespace orrery
