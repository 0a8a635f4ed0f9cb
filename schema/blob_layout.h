// Blob layout: where a blob's size-prefixed FlatBuffer ends and its sections begin, and how the
// sections are laid out after it. Pure arithmetic shared by the writer (compiler/pack) and the
// reader (runtime/blob), so that the two cannot disagree; no I/O, no FlatBuffers types.
//
// A blob is: a 4-byte little-endian length L, the FlatBuffer's L bytes, zero padding to the
// next multiple of kSectionAlignment (the sections' base), then the sections, each at an offset
// from the base that is a multiple of kSectionAlignment, in the order the writer lays them out.
// Every quantity is 64-bit: only the FlatBuffer is limited to 2 GiB, the file is not.
#pragma once

#include <cstddef>
#include <cstdint>

namespace orrery::blob_layout {

constexpr uint64_t kSectionAlignment = 64;
constexpr uint64_t kPrefixBytes = 4;
// FlatBuffers' own limit (signed 32-bit offsets) applies to the FlatBuffer alone.
constexpr uint64_t kMaxFlatBufferBytes = (uint64_t(1) << 31) - 1;

constexpr uint64_t align_up(uint64_t value, uint64_t alignment) {
    return (value + alignment - 1) / alignment * alignment;
}

// Where the sections start, given the FlatBuffer's length L (the prefix's value).
constexpr uint64_t section_base(uint64_t flatbuffer_bytes) {
    return align_up(kPrefixBytes + flatbuffer_bytes, kSectionAlignment);
}

// Offsets of `count` sections of the given byte sizes placed one after another from the base,
// each aligned (an empty one at 0: it takes no room); returns the bytes they span (the last
// one's end, unpadded).
inline uint64_t lay_out_sections(const uint64_t* sizes, size_t count, uint64_t* offsets) {
    uint64_t end = 0;
    for (size_t i = 0; i < count; ++i) {
        offsets[i] = sizes[i] ? align_up(end, kSectionAlignment) : 0;
        if (sizes[i]) end = offsets[i] + sizes[i];
    }
    return end;
}

// Whether a section of `size` bytes at `offset` from the base lies inside a file of
// `file_size` bytes whose sections start at `base`, aligned, with nothing wrapping around.
constexpr bool section_fits(uint64_t offset, uint64_t size, uint64_t base, uint64_t file_size) {
    if (base > file_size || offset % kSectionAlignment) return false;
    const uint64_t available = file_size - base;
    return offset <= available && size <= available - offset;
}

// Whether two sections overlap (empty ones never do).
constexpr bool sections_overlap(uint64_t offset_a, uint64_t size_a, uint64_t offset_b,
                                uint64_t size_b) {
    return size_a && size_b && offset_a < offset_b + size_b && offset_b < offset_a + size_a;
}

} // namespace orrery::blob_layout
