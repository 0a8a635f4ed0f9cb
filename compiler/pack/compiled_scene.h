// Packing: the last compiler stage. Lays every mesh into one vertex and one index buffer,
// turns the draws into the command list, and serialises it all as the .orb blob.
//
// CompiledScene is the plain-data mirror of schema/orrery.fbs that the earlier stages fill in;
// only blob_writer.cpp knows FlatBuffers. Nothing here reads files or touches GL.
#pragma once

#include "cook/cook.h"
#include "flatten/flatten.h"
#include "geometry/mesh.h"
#include "ir/scene.h"

#include <glm/vec4.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace orrery {

struct MeshRange {
    uint32_t first_index = 0;
    uint32_t index_count = 0;
    uint32_t base_vertex = 0;
    uint32_t vertex_count = 0;
    Bounds bounds;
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
    int texture = -1;
    uint32_t first_command = 0;
    uint32_t command_count = 0;
};

struct PackedGeometry {
    std::vector<Vertex> vertices;
    std::vector<uint32_t> indices;
    std::vector<MeshRange> meshes;
};

struct CommandList {
    std::vector<FlatDraw> draws; // sorted by render state; draws[i] goes with commands[i]
    std::vector<DrawCommand> commands;
    std::vector<Batch> batches;
};

struct CompiledScene {
    std::string source;                    // the scene file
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

// Optimises each mesh for the vertex cache and vertex fetch (meshoptimizer) and appends it to
// the shared buffers. Mesh i of the input is range i of the output.
PackedGeometry pack_geometry(const std::vector<Mesh>& meshes);

// Sorts the draws by render state and mesh and cuts them into batches. `scene_pipeline` is the
// scene's: Wireframe (no lights) for every draw, or Lit (lights), which a draw with `lines`
// turns into LitLines.
CommandList build_command_list(std::vector<FlatDraw> draws, const std::vector<MeshRange>& meshes,
                               const std::vector<Material>& materials, Pipeline scene_pipeline);

// The blob's bytes. Fails (returns empty, sets `error`) when it would pass FlatBuffers' 2 GiB.
std::vector<uint8_t> write_blob(const CompiledScene& scene, std::string& error);

// Writes to a temporary file beside `path` and renames it over `path`, so readers see the old
// file or the new one, never half of one.
bool write_file_atomically(const std::string& path, const std::vector<uint8_t>& bytes,
                           std::string& error);

} // namespace orrery
