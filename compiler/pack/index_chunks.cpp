#include "pack/index_chunks.h"

#include <algorithm>

namespace orrery {

IndexChunks chunk_indices(const uint32_t* indices, size_t index_count, uint32_t vertex_count,
                          uint32_t max_vertices) {
    IndexChunks out;
    out.indices.reserve(index_count);
    // local[v]: v's index in the open chunk, valid where owner[v] is the open chunk's number;
    // marking by chunk number instead of clearing keeps each cut O(1).
    std::vector<uint32_t> owner(vertex_count, UINT32_MAX), local(vertex_count, 0);
    IndexChunk open;
    uint32_t chunk = 0;
    auto close = [&] {
        if (open.index_count) out.chunks.push_back(open);
        open = {static_cast<uint32_t>(out.indices.size()), 0,
                static_cast<uint32_t>(out.vertices.size()), 0};
        ++chunk;
    };
    for (size_t t = 0; t + 2 < index_count; t += 3) {
        uint32_t fresh = 0;
        for (size_t k = 0; k < 3; ++k) {
            const uint32_t v = indices[t + k];
            // A vertex named twice in one triangle counts once.
            const bool seen_here = (k > 0 && indices[t] == v) || (k > 1 && indices[t + 1] == v);
            fresh += owner[v] != chunk && !seen_here;
        }
        if (open.vertex_count + fresh > max_vertices) close();
        for (size_t k = 0; k < 3; ++k) {
            const uint32_t v = indices[t + k];
            if (owner[v] != chunk) {
                owner[v] = chunk;
                local[v] = open.vertex_count++;
                out.vertices.push_back(v);
            }
            out.indices.push_back(static_cast<uint16_t>(local[v]));
        }
        open.index_count += 3;
    }
    close();
    return out;
}

} // namespace orrery
