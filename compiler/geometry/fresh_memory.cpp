#include "geometry/fresh_memory.h"

#include <sys/mman.h>

#include <algorithm>
#include <cstdint>

namespace orrery {
namespace {

constexpr size_t kHugePage = size_t(2) << 20;
constexpr size_t kPage = 4096;

} // namespace

size_t fresh_capacity(size_t bytes) {
    // One page less than whole huge pages: glibc's header and rounding take the rest.
    return (bytes + kPage + kHugePage - 1) / kHugePage * kHugePage - kPage;
}

void map_fresh(void* data, size_t bytes, size_t capacity) {
    // Rounded out to whole pages: the advice must cover every 2 MiB page it should apply to, the
    // first one included, which starts with glibc's header (advice on a page the block only
    // shares changes no one's contents).
    const uintptr_t at = reinterpret_cast<uintptr_t>(data);
    const uintptr_t begin = at & ~(kPage - 1);
    const uintptr_t end = (at + capacity + kPage - 1) & ~(kPage - 1);
    const uintptr_t used = std::min(end, (at + bytes + kPage - 1) & ~(kPage - 1));
    if (end <= begin) return;
#ifdef MADV_HUGEPAGE
    madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#endif
#ifdef MADV_POPULATE_WRITE
    if (used > begin) madvise(reinterpret_cast<void*>(begin), used - begin, MADV_POPULATE_WRITE);
#endif
}

} // namespace orrery
