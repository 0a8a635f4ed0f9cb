#include "blob/blob.h"

#include "memory/huge_pages.h"

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace orrery {
namespace {

// Opens a non-empty regular file for reading; returns -1 with `error` set otherwise.
int open_blob_file(const std::string& path, size_t& size, std::string& error) {
    int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        error = std::string("cannot open: ") + std::strerror(errno);
        return -1;
    }
    struct stat st {};
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        error = "not a regular file";
        ::close(fd);
        return -1;
    }
    if (st.st_size == 0) {
        error = "the file is empty, not a blob";
        ::close(fd);
        return -1;
    }
    size = static_cast<size_t>(st.st_size);
    return fd;
}

constexpr size_t kHugePage = size_t(2) << 20;

// Reads the whole of `fd` (`size` bytes) into fresh private memory, on 2 MiB pages when
// `huge`. Returns false with `error` set; on success the caller owns [mapping, mapping_size).
bool read_into_memory(int fd, size_t size, bool huge, const uint8_t*& data, void*& mapping,
                      size_t& mapping_size, std::string& error) {
    // A huge page must be aligned: ask for one more than needed and start at the boundary.
    const size_t length = huge ? (size + 2 * kHugePage - 1) / kHugePage * kHugePage : size;
    void* p = mmap(nullptr, length, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) {
        error = std::string("cannot allocate: ") + std::strerror(errno);
        return false;
    }
    uint8_t* start = static_cast<uint8_t*>(p);
    if (huge) {
        start = reinterpret_cast<uint8_t*>((reinterpret_cast<uintptr_t>(p) + kHugePage - 1) &
                                           ~uintptr_t(kHugePage - 1));
        // Advice only: without it the copy still works, on 4 KiB pages.
        madvise(start, length - size_t(start - static_cast<uint8_t*>(p)), MADV_HUGEPAGE);
    }
    size_t done = 0;
    while (done < size) {
        const ssize_t n = ::read(fd, start + done, size - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        done += static_cast<size_t>(n);
    }
    if (done != size) {
        munmap(p, length);
        error = "the file changed while it was read";
        return false;
    }
    mprotect(p, length, PROT_READ); // the runtime only reads it
    data = start;
    mapping = p;
    mapping_size = length;
    return true;
}

} // namespace

std::optional<MappedFile> MappedFile::open(const std::string& path, std::string& error) {
    size_t size = 0;
    const int fd = open_blob_file(path, size, error);
    if (fd < 0) return std::nullopt;
    if (size >= kHugePage && huge_pages_enabled()) {
        const uint8_t* data = nullptr;
        void* mapping = nullptr;
        size_t mapping_size = 0;
        const bool ok = read_into_memory(fd, size, true, data, mapping, mapping_size, error);
        ::close(fd);
        if (!ok) return std::nullopt;
        return MappedFile(data, size, mapping, mapping_size);
    }
    void* p = mmap(nullptr, size, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
    ::close(fd); // the mapping keeps the file alive
    if (p == MAP_FAILED) {
        error = std::string("cannot map: ") + std::strerror(errno);
        return std::nullopt;
    }
    return MappedFile(static_cast<const uint8_t*>(p), size, p, size);
}

std::optional<MappedFile> MappedFile::read_copy(const std::string& path, std::string& error) {
    size_t size = 0;
    const int fd = open_blob_file(path, size, error);
    if (fd < 0) return std::nullopt;
    const uint8_t* data = nullptr;
    void* mapping = nullptr;
    size_t mapping_size = 0;
    const bool huge = size >= kHugePage && huge_pages_enabled();
    const bool ok = read_into_memory(fd, size, huge, data, mapping, mapping_size, error);
    ::close(fd);
    if (!ok) return std::nullopt;
    return MappedFile(data, size, mapping, mapping_size);
}

MappedFile::MappedFile(MappedFile&& other) noexcept
    : data_(other.data_), size_(other.size_), mapping_(other.mapping_),
      mapping_size_(other.mapping_size_) {
    other.data_ = nullptr;
    other.size_ = 0;
    other.mapping_ = nullptr;
    other.mapping_size_ = 0;
}

MappedFile& MappedFile::operator=(MappedFile&& other) noexcept {
    if (this != &other) {
        release();
        data_ = other.data_;
        size_ = other.size_;
        mapping_ = other.mapping_;
        mapping_size_ = other.mapping_size_;
        other.data_ = nullptr;
        other.size_ = 0;
        other.mapping_ = nullptr;
        other.mapping_size_ = 0;
    }
    return *this;
}

MappedFile::~MappedFile() {
    release();
}

void MappedFile::release() {
    if (mapping_) munmap(mapping_, mapping_size_);
    mapping_ = nullptr;
}

} // namespace orrery
