// The blob targets' input as a mapping would hold it: a mapping is page aligned and a blob's
// sections are 64-byte aligned from the start of the file, so a blob is verified in a copy
// that starts on a 64-byte boundary, exactly `size` bytes long so that AddressSanitizer sees
// any read past the end.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <new>

struct AlignedFree {
    void operator()(uint8_t* p) const { ::operator delete(p, std::align_val_t(64)); }
};

inline std::unique_ptr<uint8_t, AlignedFree> aligned_copy(const uint8_t* data, size_t size) {
    std::unique_ptr<uint8_t, AlignedFree> copy(
        static_cast<uint8_t*>(::operator new(size ? size : 1, std::align_val_t(64))));
    if (size) std::memcpy(copy.get(), data, size);
    return copy;
}
