#include "huge_pages.h"

#include <cstdint>
#include <sys/mman.h>

namespace orrery {

void advise_huge_pages(void* data, size_t bytes) {
    const uintptr_t begin = reinterpret_cast<uintptr_t>(data);
    const uintptr_t first = (begin + kHugePageBytes - 1) & ~uintptr_t(kHugePageBytes - 1);
    const uintptr_t last = (begin + bytes) & ~uintptr_t(kHugePageBytes - 1);
    if (last <= first) return;
#ifdef MADV_HUGEPAGE
    // Advice only: an error (no THP in this kernel) leaves the memory as it was.
    (void)madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#endif
}

} // namespace orrery
