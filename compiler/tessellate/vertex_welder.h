// Internal to tessellate/: stores vertices as they are made, each distinct one (position, normal
// and uv bit for bit) once. It is what weld_identical_vertices does to a finished mesh, without a
// copy of the mesh to weld and a remapping pass: profiled on the teapot at tessellation 64,
// meshoptimizer's weld (its hash table comparing through memcmp calls) took a third of orreryc's
// time, more than evaluating the patches.
#pragma once

#include "ir/mesh.h"

#include <cstdint>
#include <vector>

namespace orrery {

class VertexWelder {
  public:
    // Vertices are written to out[0], out[1], ...; `most_shared` of them at most through add.
    VertexWelder(Vertex* out, size_t most_shared);

    // The index of a vertex equal to v (one given to add before), writing v when there is none.
    uint32_t add(const Vertex& v);
    // Writes v, which the caller knows is equal to no other vertex: looking it up would only
    // cost a cache miss in the table.
    uint32_t append(const Vertex& v) {
        out_[size_] = v;
        return size_++;
    }
    // Vertices written.
    uint32_t size() const { return size_; }

  private:
    Vertex* out_;
    uint32_t size_ = 0;
    std::vector<uint32_t> slots_; // index + 1 of a vertex, 0 for none; open addressing
    uint32_t mask_ = 0;
};

} // namespace orrery
