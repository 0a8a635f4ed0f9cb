#include "blob/blob.h"

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#include <utility>

namespace orrery {
namespace {

// Closes a file descriptor when it goes out of scope.
struct FileDescriptor {
    int fd = -1;
    ~FileDescriptor() {
        if (fd >= 0) ::close(fd);
    }
};

// Opens a non-empty regular file for reading and returns its size.
Result<size_t> open_blob_file(const std::string& path, FileDescriptor& file) {
    file.fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (file.fd < 0) return Error{std::string("cannot open: ") + std::strerror(errno)};
    struct stat st {};
    if (fstat(file.fd, &st) != 0 || !S_ISREG(st.st_mode)) return Error{"not a regular file"};
    if (st.st_size == 0) return Error{"the file is empty, not a blob"};
    return static_cast<size_t>(st.st_size);
}

// Reads all `size` bytes of `fd` into `out`.
Result<void> read_all(int fd, uint8_t* out, size_t size) {
    size_t done = 0;
    while (done < size) {
        const ssize_t n = ::read(fd, out + done, size - done);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) return Error{std::string("cannot read: ") + std::strerror(errno)};
        if (n == 0) return Error{"the file changed while it was read"};
        done += static_cast<size_t>(n);
    }
    return {};
}

} // namespace

Result<MappedFile> MappedFile::open(const std::string& path) {
    FileDescriptor file;
    const Result<size_t> size = open_blob_file(path, file);
    if (!size) return size.error();
    void* p = mmap(nullptr, *size, PROT_READ, MAP_PRIVATE | MAP_POPULATE, file.fd, 0);
    if (p == MAP_FAILED) return Error{std::string("cannot map: ") + std::strerror(errno)};
    return MappedFile(static_cast<const uint8_t*>(p), *size); // the mapping keeps the file
}

Result<MappedFile> MappedFile::read_copy(const std::string& path) {
    FileDescriptor file;
    const Result<size_t> size = open_blob_file(path, file);
    if (!size) return size.error();
    // Anonymous memory rather than a std::vector: page aligned, as a mapping is, and released
    // the same way.
    void* p = mmap(nullptr, *size, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) return Error{std::string("cannot allocate: ") + std::strerror(errno)};
    MappedFile copy(static_cast<const uint8_t*>(p), *size);
    if (Result<void> read = read_all(file.fd, static_cast<uint8_t*>(p), *size); !read)
        return read.error();
    mprotect(p, *size, PROT_READ); // the runtime only reads it
    return copy;
}

MappedFile::MappedFile(MappedFile&& other) noexcept : data_(other.data_), size_(other.size_) {
    other.data_ = nullptr;
    other.size_ = 0;
}

MappedFile& MappedFile::operator=(MappedFile&& other) noexcept {
    if (this != &other) {
        release();
        data_ = other.data_;
        size_ = other.size_;
        other.data_ = nullptr;
        other.size_ = 0;
    }
    return *this;
}

MappedFile::~MappedFile() {
    release();
}

void MappedFile::release() {
    if (data_) munmap(const_cast<uint8_t*>(data_), size_);
    data_ = nullptr;
    size_ = 0;
}

} // namespace orrery
