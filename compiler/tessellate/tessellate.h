// Tessellation: the compiler stage after resolution. Every resolved model source becomes the
// triangle mesh that is drawn: a primitive is tessellated from its parameters (already in the
// vertex cache's order, grid_strips.h), and a mesh read from a model file is reordered for the
// vertex cache and vertex fetch (vertex_cache.h).
//
// The folder holds the course's primitives (one file each, primitives.h), the Bezier patches,
// the grids they are written in and the welder the patches share vertices with. Must not: read
// files (a patch's control points were read when its spec was parsed), know of XML, transforms,
// GL or the blob's layout.
#pragma once

#include "ir/mesh.h"
#include "tessellate/primitives.h"

#include <vector>

namespace orrery {

struct TessellatedMesh {
    Mesh mesh; // in the order it is drawn in
    // Of every position the source had: a model file's vertices that no triangle uses count
    // (reordering drops them), as they did when the file was read.
    Bounds bounds;
};

// One mesh per source, in the sources' order.
std::vector<TessellatedMesh> tessellate_meshes(std::vector<MeshSource> sources);

} // namespace orrery
