// Internal to tessellate/: where a grid primitive is tessellated to.
#pragma once

#include "ir/mesh.h"

#include <glm/common.hpp>

#include <initializer_list>

namespace orrery {

// A grid primitive writes its vertices and indices in place (write_blob hands it the blob's own
// arrays, so that each vertex is written once, where it stays) or, with `vertices` null, only
// finds the bounds of its positions: the same arithmetic in the same order, so they are exactly
// the bounds of what it will write, found before there is anywhere to write it.
struct GridTarget {
    Vertex* vertices = nullptr;
    uint32_t* indices = nullptr; // with `vertices`
    Bounds* bounds = nullptr;
};

// What a primitive's vertex loop hands each vertex to, in index order.
struct VertexWriter {
    Vertex* next;
    void operator()(const Vertex& v) { *next++ = v; }
};

// mesh_bounds of the positions it is given, in their order.
struct BoundsFinder {
    Bounds bounds;
    bool empty = true;
    void add(const glm::vec3& p) {
        if (empty) {
            bounds = {p, p};
            empty = false;
            return;
        }
        bounds.min = glm::min(bounds.min, p);
        bounds.max = glm::max(bounds.max, p);
    }
    void operator()(const Vertex& v) { add(v.position); }
};

// Runs emit_vertices(put) with a writer or a bounds finder (a generic lambda, instantiated for
// each, so the bounds pass computes positions only), and emit_indices(out) when writing.
template <typename Vertices, typename Indices>
void fill_grid(const GridTarget& target, Vertices&& emit_vertices, Indices&& emit_indices) {
    if (target.vertices) {
        VertexWriter writer{target.vertices};
        emit_vertices(writer);
        emit_indices(target.indices);
    }
    if (target.bounds) {
        BoundsFinder finder;
        emit_vertices(finder);
        *target.bounds = finder.bounds;
    }
}

inline uint32_t* put_indices(uint32_t* out, std::initializer_list<uint32_t> indices) {
    for (uint32_t i : indices)
        *out++ = i;
    return out;
}

} // namespace orrery
