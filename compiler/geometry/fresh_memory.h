// Large buffers in fresh memory, mapped before they are written.
//
// On the project's VMs the first touch of each fresh 4 KiB page costs 11-19 µs (PLATFORM.md):
// writing a 60 MB blob into new memory page by page took 170 ms, longer than computing what goes
// in it. Backed by transparent huge pages and mapped by the kernel in one call, the same memory is
// ready in about 8 ms. Only the cost changes: the contents are what std::vector::resize leaves.
#pragma once

#include <cstddef>
#include <vector>

namespace orrery {

// Below this, page faults cost less than the rounding up to whole huge pages wastes.
constexpr size_t kFreshMemoryThreshold = size_t(1) << 20;

// The capacity in bytes to allocate so that a buffer of `bytes` lies in whole 2 MiB huge pages
// when glibc maps it on its own (a large block, unless the heap's top has room for it): with a
// header in front of it, and the kernel places a mapping whose length is a multiple of 2 MiB on
// a 2 MiB boundary. From the heap, only its ends may be in small pages.
size_t fresh_capacity(size_t bytes);

// Asks the kernel to back the pages inside [data, data + capacity) with huge pages and to map
// the first `bytes` of them now (mapping the rest would only clear pages nobody writes). Advice
// only: where the kernel cannot (no transparent huge pages, a kernel before 5.14), the memory is
// as it was.
void map_fresh(void* data, size_t bytes, size_t capacity);

// Reserves room for n elements in an empty `v`, in memory mapped as above when large.
template <typename T> void reserve_fresh(std::vector<T>& v, size_t n) {
    if (v.capacity() == 0 && n * sizeof(T) >= kFreshMemoryThreshold) {
        v.reserve(fresh_capacity(n * sizeof(T)) / sizeof(T));
        map_fresh(v.data(), n * sizeof(T), v.capacity() * sizeof(T));
    } else {
        v.reserve(n);
    }
}

// Resizes an empty `v` to n value-initialised elements, in memory mapped as above when large.
template <typename T> void resize_fresh(std::vector<T>& v, size_t n) {
    reserve_fresh(v, n);
    v.resize(n);
}

} // namespace orrery
