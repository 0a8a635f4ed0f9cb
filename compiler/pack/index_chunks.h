// Index chunks: a mesh cut, in its own triangle order, into pieces that 16-bit indices can
// address (at most 65536 vertices each), repeating the vertices on the seams.
//
// The order is kept, so a mesh already in vertex-cache order stays in it and a grid in strip
// order repeats only one row of vertices per seam. Plain arrays in, plain arrays out; no I/O.
#pragma once

#include "gpu_contract.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace orrery {

using gpu::kMaxChunkVertices;

struct IndexChunk {
    uint32_t first_index = 0;  // into IndexChunks::indices
    uint32_t index_count = 0;  // whole triangles
    uint32_t first_vertex = 0; // into IndexChunks::vertices
    uint32_t vertex_count = 0;
};

struct IndexChunks {
    std::vector<IndexChunk> chunks;
    std::vector<uint32_t> vertices; // per chunk, the source vertex of each of its vertices
    std::vector<uint16_t> indices;  // per chunk, relative to its first vertex
};

// Cuts the triangles of `indices` (into `vertex_count` vertices) into chunks of at most
// `max_vertices` vertices each (3 or more), each vertex in the order its first triangle uses it.
IndexChunks chunk_indices(const uint32_t* indices, size_t index_count, uint32_t vertex_count,
                          uint32_t max_vertices = kMaxChunkVertices);

} // namespace orrery
