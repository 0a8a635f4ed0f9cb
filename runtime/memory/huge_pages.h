// Memory on 2 MiB pages, where the machine allows it.
//
// On the project's VMs every fresh 4 KiB page costs 12-19 us at its first touch and every page
// of a file mapping 1.2-1.9 us, so a process that copies tens of megabytes into the GL driver
// (whose allocations we cannot place) spends most of its start in page faults. Transparent huge
// pages cut the number of faults 512-fold: docs/BENCHMARKS.md has the measurements.
#pragma once

namespace orrery {

// Whether anonymous memory advised with MADV_HUGEPAGE gets 2 MiB pages (THP "always" or
// "madvise" in /sys/kernel/mm/transparent_hugepage/enabled).
bool huge_pages_enabled();

// Sets up glibc's malloc for a process that hands large arrays to a software GL driver; call it
// first thing in main, before any thread starts. Freed memory is kept rather than trimmed and
// re-faulted every frame (llvmpipe frees and reallocates its bins per scene), blocks up to
// 32 MiB come from the heap, and, where THP is "madvise", the program re-executes itself once
// with GLIBC_TUNABLES=glibc.malloc.hugetlb=1 (the only way to ask glibc for huge pages; it is
// read at start), so that the driver's copies land on huge pages too. Setting
// glibc.malloc.hugetlb yourself (=0 opts out) skips the re-execution, as does running under
// valgrind. Returns only when no re-execution happened.
void tune_malloc_for_large_buffers(char** argv);

} // namespace orrery
