// Huge-page advice for one large array, where a benchmark shows that it pays.
//
// Does: asks the kernel (madvise MADV_HUGEPAGE) to back the whole 2 MiB pages inside a range
// with transparent huge pages, so that first touches fault once per 2 MiB instead of once per
// 4 KiB. It is advice: where the kernel has no transparent huge pages, or says no, nothing
// changes and nothing fails.
//
// Must not: allocate, tune malloc, know how the allocator lays out its blocks, or be called on
// memory already touched (advice applies to pages faulted in after it). Call it between
// reserving an array and writing it. docs/BENCHMARKS.md has the figure that justifies each
// caller.
#pragma once

#include <cstddef>

namespace orrery {

// The size of one transparent huge page on the platforms Orrery runs on (x86-64, arm64 with
// 4 KiB base pages).
inline constexpr size_t kHugePageBytes = size_t(2) << 20;

// Advises the whole huge pages inside [data, data + bytes); a range that holds none is left
// alone.
void advise_huge_pages(void* data, size_t bytes);

} // namespace orrery
