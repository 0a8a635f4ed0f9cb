#include "tessellate/vertex_welder.h"

#include <cstring>

namespace orrery {
namespace {

// Neighbouring samples differ in their low bits only, and a multiplication's low bits depend on
// its inputs' low bits only: each word is folded in through the high half of a 64-bit product.
uint32_t hash_vertex(const Vertex& v) {
    uint32_t words[sizeof(Vertex) / 4];
    std::memcpy(words, &v, sizeof words);
    uint64_t h = 0;
    for (uint32_t w : words) {
        h = (h ^ w) * 0x9e3779b97f4a7c15ull;
        h ^= h >> 32;
    }
    return static_cast<uint32_t>(h);
}

} // namespace

VertexWelder::VertexWelder(Vertex* out, size_t most_shared) : out_(out) {
    // At most half full, so that a probe rarely passes more than a slot or two.
    size_t slots = 64;
    while (slots < 2 * most_shared)
        slots *= 2;
    slots_.resize(slots);
    mask_ = static_cast<uint32_t>(slots - 1);
}

uint32_t VertexWelder::add(const Vertex& v) {
    for (uint32_t slot = hash_vertex(v) & mask_;; slot = (slot + 1) & mask_) {
        const uint32_t held = slots_[slot];
        if (held == 0) {
            slots_[slot] = append(v) + 1;
            return slots_[slot] - 1;
        }
        if (std::memcmp(&out_[held - 1], &v, sizeof(Vertex)) == 0) return held - 1;
    }
}

} // namespace orrery
