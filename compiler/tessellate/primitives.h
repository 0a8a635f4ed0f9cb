// Primitives: the course's shapes, tessellated as indexed meshes with shared vertices.
//
// Each make_* lives in a file of its own and documents its vertex and triangle counts, its UV
// mapping and its normals. A PrimitiveSpec is a primitive plus its parameters, parsed and
// checked the same way whether it came from the generator's command line or from a course file
// name such as sphere_1_10_10.3d.
#pragma once

#include "ir/mesh.h"
#include "tessellate/bezier_patch.h"

#include "result.h"

#include <optional>
#include <string>
#include <vector>

namespace orrery {

// A square of side `length` in the XZ plane, centred on the origin, `divisions` cells per side.
Mesh make_plane(float length, int divisions);
// A cube of side `length` centred on the origin, each face a grid of `divisions`² cells.
Mesh make_box(float length, int divisions);
// A sphere of `radius` centred on the origin: `slices` around Y, `stacks` from pole to pole.
Mesh make_sphere(float radius, int slices, int stacks);
// A cone with its base of `radius` on the XZ plane and its apex at (0, height, 0).
Mesh make_cone(float radius, float height, int slices, int stacks);
// A torus around the Y axis (torus.cpp).
Mesh make_torus(float radius, float tube_radius, int slices, int stacks);
// A closed cylinder around the Y axis, centred on the origin (cylinder.cpp).
Mesh make_cylinder(float radius, float height, int slices, int stacks);
// A flat two-sided ring in the XZ plane; inner 0 makes a disc (ring.cpp).
Mesh make_ring(float inner, float outer, int slices);

enum class PrimitiveKind { Plane, Box, Sphere, Cone, Torus, Cylinder, Ring, Disc, Patch };

struct PrimitiveSpec {
    PrimitiveKind kind = PrimitiveKind::Plane;
    std::vector<double> params; // the numbers, in the order the generator takes them
    std::string file;           // a patch's .patch file, as given
    PatchSet patches;           // its contents, read when the spec is parsed
};

// The primitive's name as the generator spells it ("plane", "box", ...).
const char* primitive_name(PrimitiveKind kind);
// "sphere radius slices stacks": the usage line for one primitive.
std::string primitive_usage(PrimitiveKind kind);
// Every primitive's usage, one per line.
std::string primitive_usage_all();

// The parameter names of primitive `name` ("radius", "slices", ...), in order; empty when
// there is no such primitive. `patch` takes "file" then "tessellation".
std::vector<std::string> primitive_parameters(const std::string& name);

// Parses `name` and its parameters as the generator takes them (a patch's file is read here,
// so that tessellate needs no file access). An error is a sentence naming the parameter at
// fault (or, for a patch file, the file and its line).
Result<PrimitiveSpec> parse_primitive(const std::string& name,
                                      const std::vector<std::string>& args);

// Triangles the spec will produce, computed without tessellating (for limits).
uint64_t primitive_triangle_count(const PrimitiveSpec& spec);

// The mesh, in the order the GPU's vertex cache wants it (every primitive is a grid of cells,
// written in strips: grid_strips.h), which needs no reordering afterwards. Reordering triangles
// and vertices keeps which diagonal splits each quad and every triangle's winding.
Mesh tessellate(const PrimitiveSpec& spec);

// What tessellate will make, found without storing it: its counts and the bounds of its
// positions (mesh_bounds), from the same arithmetic. A patch set's vertex count is the one left
// once identical vertices are welded.
struct TessellationPlan {
    uint64_t vertices = 0;
    uint64_t triangles = 0;
    Bounds bounds;
};
TessellationPlan plan_tessellation(const PrimitiveSpec& spec);

// Writes what tessellate returns into vertices[0 .. plan.vertices) and
// indices[0 .. 3 · plan.triangles): write_blob hands it the blob's own arrays, so that a dense
// mesh is written once, where it stays.
void tessellate_into(const PrimitiveSpec& spec, Vertex* vertices, uint32_t* indices);

// A model as resolution hands it to tessellation: a mesh read from a model file, or a primitive
// to tessellate.
struct MeshSource {
    Mesh mesh;                              // when `primitive` is empty
    std::optional<PrimitiveSpec> primitive; // not tessellated yet
};

// A canonical text for the spec, equal for equal shapes ("sphere 1 10 10").
std::string primitive_key(const PrimitiveSpec& spec);

} // namespace orrery
