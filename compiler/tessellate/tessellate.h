// Tessellation: the compiler stage after resolution. Every resolved model source becomes a mesh
// in the order it is drawn: a mesh read from a model file is reordered for the vertex cache and
// vertex fetch (vertex_cache.h); a primitive, whose grids are written in that order already
// (grid_strips.h), is planned (its counts and bounds, without storing it) and tessellated by
// write_blob straight into the blob's arrays. That one fused step is kept because it pays: a
// dense primitive is most of its blob, and writing it once, in place, makes such a compile
// about twice as fast (docs/BENCHMARKS.md, "Tessellating into the blob").
//
// The folder holds the course's primitives (one file each, primitives.h), the Bezier patches,
// the grids they are written in and the welder the patches share vertices with. Must not: read
// files (a patch's control points were read when its spec was parsed), know of XML, transforms,
// GL or the blob's layout.
#pragma once

#include "ir/mesh.h"
#include "tessellate/primitives.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace orrery {

// A mesh as packing takes it: made, or a primitive's plan.
struct PreparedMesh {
    Mesh mesh;                              // a model file's, in draw order; empty for a primitive
    std::optional<PrimitiveSpec> primitive; // tessellated when it is written (tessellate_into)
    uint64_t vertex_count = 0;              // of either
    uint64_t index_count = 0;
    // Of every position it has: a model file's vertices that no triangle uses count (reordering
    // drops them), as they did when the file was read.
    Bounds bounds;
};

// One mesh per source, in the sources' order.
std::vector<PreparedMesh> tessellate_meshes(std::vector<MeshSource> sources);

// The mesh's vertices and indices: the made one, or the primitive tessellated now.
Mesh drawn_mesh(const PreparedMesh& mesh);

} // namespace orrery
