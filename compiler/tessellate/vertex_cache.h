// The order of a mesh's triangles and vertices for the GPU: meshoptimizer's reordering for the
// post-transform vertex cache and for vertex fetch, and the measures of how well an order does.
#pragma once

#include "ir/mesh.h"

namespace orrery {

// Reorders the triangles for the vertex cache (meshopt_optimizeVertexCache) and the vertices in
// the order the triangles first use them (meshopt_optimizeVertexFetch). Every triangle keeps its
// corners and winding, so what is drawn, and which diagonal splits each quad, does not change.
void optimize_vertex_order(Mesh& mesh);

// Vertices transformed per triangle drawn with a FIFO cache of 16 entries (ACMR, as
// meshopt_analyzeVertexCache counts it): 0.5 at best for a large grid, 3 at worst.
float vertex_cache_acmr(const Mesh& mesh);

// Bytes of vertex data fetched per byte of vertex data (meshopt_analyzeVertexFetch): 1 when the
// triangles read the vertex buffer front to back.
float vertex_fetch_overfetch(const Mesh& mesh);

} // namespace orrery
