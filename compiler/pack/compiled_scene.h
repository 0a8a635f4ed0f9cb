// Packing: the last compiler stage. Lays every mesh out in one vertex and one index array per
// vertex format, turns the draws into the command list, and serialises it all as the .orb blob.
//
// CompiledScene is the plain-data mirror of schema/orrery.fbs that the earlier stages fill in;
// only blob_writer.cpp knows FlatBuffers. Nothing here reads files or touches GL.
#pragma once

#include "cook/cook.h"
#include "flatten/flatten.h"
#include "ir/mesh.h"
#include "ir/scene.h"
#include "tessellate/tessellate.h"

#include "result.h"

#include <glm/vec4.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace orrery {

enum class VertexFormat : uint8_t { Float32 = 0, Quantized16 = 1 };

// What one draw command draws of a mesh: absolute ranges of its format's arrays.
struct MeshChunk {
    uint32_t first_index = 0;
    uint32_t index_count = 0;
    uint32_t base_vertex = 0;
    uint32_t vertex_count = 0;
};

// The 16-byte vertex of a Quantized16 mesh (schema/orrery.fbs QuantizedVertex): position in
// 1/65535ths of the mesh's bounds, the normal octahedral in signed 1/32767ths, UVs in 1/65535ths.
struct QuantizedVertex {
    uint16_t position[4] = {};
    int16_t normal[2] = {};
    uint16_t uv[2] = {};
};

// A mesh's span of its format's arrays, and the chunks it is drawn in (one for Float32).
struct MeshRange {
    uint32_t first_index = 0;
    uint32_t index_count = 0;
    uint32_t base_vertex = 0;
    uint32_t vertex_count = 0;
    Bounds bounds;
    VertexFormat format = VertexFormat::Float32;
    uint32_t first_chunk = 0;
    uint32_t chunk_count = 0;
};

// GL's DrawElementsIndirectCommand.
struct DrawCommand {
    uint32_t count = 0;
    uint32_t instance_count = 1;
    uint32_t first_index = 0;
    int32_t base_vertex = 0;
    uint32_t base_instance = 0; // = the command's own index: the shaders read draws[] with it
};

// Scenes without lights draw as the course's references do, wireframe (white unless a colour
// is set); scenes with lights are filled and lit, or lit and drawn as lines for a model that
// asks for lines.
enum class Pipeline : uint8_t { Wireframe = 0, Lit = 1, LitLines = 2 };

struct Batch {
    Pipeline pipeline = Pipeline::Wireframe;
    VertexFormat format = VertexFormat::Float32;
    int texture = -1;
    uint32_t first_command = 0;
    uint32_t command_count = 0;
};

// The geometry as pack lays it out: every range's place in its format's arrays, and what goes
// there. Owns all of it; write_blob writes it into the blob.
struct PackedGeometry {
    std::vector<MeshRange> meshes;
    std::vector<MeshChunk> chunks; // every mesh's, in mesh order
    // Per range, what write_blob writes at its base_vertex and first_index while it is Float32:
    // a made mesh, copied, or a primitive, tessellated there. Empty once quantize_geometry has
    // moved the range into the Quantized16 arrays.
    std::vector<PreparedMesh> float_meshes;
    uint64_t vertex_count = 0; // of all the Float32 ranges
    uint64_t index_count = 0;
    // The Quantized16 meshes' arrays, whole (quantize_geometry makes them).
    std::vector<QuantizedVertex> quantized_vertices;
    std::vector<uint16_t> indices16;
};

struct CommandList {
    std::vector<FlatDraw> draws; // sorted by render state; draws[i] goes with commands[i]
    std::vector<DrawCommand> commands;
    std::vector<Batch> batches;
};

struct CompiledScene {
    std::string source;                    // the scene file
    std::vector<std::string> source_files; // every scene file read, `source` first (Scene::files)
    std::vector<std::string> mesh_sources; // per mesh, what it was made from
    std::vector<std::string> texture_sources;
    Window window;
    Camera camera; // complete: defaults and framing already applied
    PackedGeometry geometry;
    FlatScene flat;
    std::vector<Material> materials;
    std::vector<CookedTexture> textures;
    std::optional<CookedSkybox> skybox;
    std::vector<FlatLight> lights;
    CommandList commands;
    Bounds bounds;
};

// Lays the meshes out one after another in the shared arrays (mesh i of the input is range i
// of the output), each drawn whole as one chunk. Past 2^32 vertices or indices the ranges wrap;
// write_blob refuses such a scene from the 64-bit totals.
PackedGeometry pack_geometry(std::vector<PreparedMesh> meshes);

// What quantize_geometry needs to know of the scene: where its camera sees each draw from.
struct QuantizeView {
    const FlatScene& flat;
    Camera camera;       // complete, framing applied
    Bounds scene_bounds; // world space, animation included
    float height_pixels; // the window's
};

struct QuantizeStats {
    size_t quantized_meshes = 0;
    size_t float_meshes = 0;
};

// The box a Quantized16 mesh's positions are fractions of, and the mesh's bounds in the blob:
// per axis 65535 steps of a power of two from a multiple of it, the smallest step that covers
// `bounds`. Every multiple of the step in it (0, 1, 0.5, ... for a unit mesh) is then stored
// exactly, and min + q * step is exact float arithmetic in the vertex shader: edges that lie on
// an axis or on each other in the float mesh still do (depth ties against the axes included).
Bounds quantization_grid(const Bounds& bounds);

// A vertex as a Quantized16 mesh whose grid is `grid` stores it.
QuantizedVertex quantize_vertex(const Vertex& v, const Bounds& grid);

// orreryc --quantize: moves each mesh whose 16-bit positions stay within a quarter of a pixel
// of the float ones at the scene's camera, for every draw of it (stretched by the draw's world
// matrix, at the nearest the draw comes to the camera), and whose texture coordinates lie in
// 0..1, into the Quantized16 arrays, cut into chunks that 16-bit indices reach (tessellating a
// primitive there); lays the other
// meshes out again in the float arrays. Run after framing, before build_command_list.
QuantizeStats quantize_geometry(PackedGeometry& geometry, const std::vector<FlatDraw>& draws,
                                const QuantizeView& view);

// Sorts the draws by render state and mesh, gives each chunk of a draw's mesh its own command
// (and its own copy of the draw), and cuts them into batches. `scene_pipeline` is the
// scene's: Wireframe (no lights) for every draw, or Lit (lights), which a draw with `lines`
// turns into LitLines.
CommandList build_command_list(std::vector<FlatDraw> draws, const std::vector<MeshRange>& meshes,
                               const std::vector<MeshChunk>& chunks,
                               const std::vector<Material>& materials, Pipeline scene_pipeline);

// The blob's bytes (schema/blob_layout.h: the FlatBuffer, then the big arrays in sections), in
// memory of their own. Fails when its tables would pass FlatBuffers' 2 GiB or a count would
// pass what GL's draw commands can address.
Result<std::vector<uint8_t>> write_blob(const CompiledScene& scene);

} // namespace orrery
