#include "memory/huge_pages.h"

#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <malloc.h>
#include <string>
#include <unistd.h>

namespace orrery {
namespace {

// The selected mode in /sys/kernel/mm/transparent_hugepage/enabled ("always", "madvise",
// "never"), or "" where the file is absent (no THP in the kernel).
std::string thp_mode() {
    const int fd = ::open("/sys/kernel/mm/transparent_hugepage/enabled", O_RDONLY | O_CLOEXEC);
    if (fd < 0) return {};
    char text[128] = {};
    const ssize_t n = ::read(fd, text, sizeof text - 1);
    ::close(fd);
    if (n <= 0) return {};
    const char* open = std::strchr(text, '[');
    const char* close = open ? std::strchr(open, ']') : nullptr;
    return close ? std::string(open + 1, close) : std::string();
}

} // namespace

bool huge_pages_enabled() {
    const std::string mode = thp_mode();
    return mode == "always" || mode == "madvise";
}

void tune_malloc_for_large_buffers(char** argv) {
    // Set by the re-execution below, so that it happens once even where a glibc would drop a
    // tunable it does not know from the environment; taken out again at once.
    constexpr const char* kReexecuted = "ORRERY_REEXECUTED_FOR_HUGE_PAGES";
    const bool reexecuted = std::getenv(kReexecuted) != nullptr;
    if (reexecuted) unsetenv(kReexecuted);
    const char* tunables = std::getenv("GLIBC_TUNABLES");
    const std::string before = tunables ? tunables : "";
    // Under valgrind a program it sees exec'd runs natively unless --trace-children=yes: stay,
    // so that the tool sees the whole run.
    const char* preload = std::getenv("LD_PRELOAD");
    const bool valgrind = preload && std::strstr(preload, "vgpreload");
    char self[4096] = {};
    if (!reexecuted && !valgrind && before.find("glibc.malloc.hugetlb") == std::string::npos &&
        thp_mode() == "madvise" && readlink("/proc/self/exe", self, sizeof self - 1) > 0) {
        // In "always" mode large blocks get huge pages anyway; in "never" none are to be had.
        // The program by its path, not /proc/self/exe: under a tool that is the tool.
        const std::string after = (before.empty() ? "" : before + ":") + "glibc.malloc.hugetlb=1";
        if (setenv("GLIBC_TUNABLES", after.c_str(), 1) == 0 && setenv(kReexecuted, "1", 1) == 0)
            execv(self, argv);
        // No /proc, or the binary moved: go on with 4 KiB pages, as if never asked.
        unsetenv(kReexecuted);
        if (tunables)
            setenv("GLIBC_TUNABLES", before.c_str(), 1);
        else
            unsetenv("GLIBC_TUNABLES");
    }
    // These three can be set in the running process. Trimming freed memory off the heap top
    // would give back pages that the next frame's allocations fault in again.
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    mallopt(M_TOP_PAD, 64 << 20);
    // Setting the trim threshold stops glibc raising the mmap threshold by itself: raise it
    // to its maximum so that blocks below 32 MiB are reused from the heap, not mapped afresh.
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
}

} // namespace orrery
