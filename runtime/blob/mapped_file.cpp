#include "blob/blob.h"

#include <cerrno>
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

} // namespace

std::optional<MappedFile> MappedFile::open(const std::string& path, std::string& error) {
    size_t size = 0;
    const int fd = open_blob_file(path, size, error);
    if (fd < 0) return std::nullopt;
    void* p = mmap(nullptr, size, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
    ::close(fd); // the mapping keeps the file alive
    if (p == MAP_FAILED) {
        error = std::string("cannot map: ") + std::strerror(errno);
        return std::nullopt;
    }
    return MappedFile(static_cast<const uint8_t*>(p), size);
}

std::optional<MappedFile> MappedFile::read_copy(const std::string& path, std::string& error) {
    size_t size = 0;
    const int fd = open_blob_file(path, size, error);
    if (fd < 0) return std::nullopt;
    void* p = mmap(nullptr, size, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) {
        ::close(fd);
        error = std::string("cannot allocate: ") + std::strerror(errno);
        return std::nullopt;
    }
    size_t done = 0;
    while (done < size) {
        const ssize_t n = ::read(fd, static_cast<uint8_t*>(p) + done, size - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        done += static_cast<size_t>(n);
    }
    ::close(fd);
    if (done != size) {
        munmap(p, size);
        error = "the file changed while it was read";
        return std::nullopt;
    }
    return MappedFile(static_cast<const uint8_t*>(p), size);
}

MappedFile::MappedFile(MappedFile&& other) noexcept : data_(other.data_), size_(other.size_) {
    other.data_ = nullptr;
    other.size_ = 0;
}

MappedFile& MappedFile::operator=(MappedFile&& other) noexcept {
    if (this != &other) {
        if (data_) munmap(const_cast<uint8_t*>(data_), size_);
        data_ = other.data_;
        size_ = other.size_;
        other.data_ = nullptr;
        other.size_ = 0;
    }
    return *this;
}

MappedFile::~MappedFile() {
    if (data_) munmap(const_cast<uint8_t*>(data_), size_);
}

} // namespace orrery
