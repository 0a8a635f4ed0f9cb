// Blob loading: maps an .orb file and proves it safe to read before anything else touches it.
//
// A blob is untrusted input. load_blob runs the FlatBuffers Verifier over the size-prefixed
// FlatBuffer, checks that every section lies inside the file (schema/blob_layout.h), and then
// checks every offset, count and index against the array it points into, so that the GL upload
// and the per-frame replay can read the mapping without another check. Must not call GL.
#pragma once

#include "orrery_generated.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace orrery {

// A whole file's bytes in read-only memory, page aligned. Move-only; unmaps on destruction.
class MappedFile {
  public:
    // The fastest way to the bytes on this machine. A file of 2 MiB or more is read into
    // private memory on 2 MiB pages where transparent huge pages are enabled: on the project's
    // VMs the first touch of every 4 KiB page of a file mapping costs 1.2-1.9 us even after
    // MAP_POPULATE (scans of a fresh mapping run at 2.5 GB/s), while read() into huge pages
    // runs at about 4 GB/s and every later pass over the copy (verification, the driver's
    // upload) at 25 GB/s. Smaller files, and any file where huge pages are off (fresh 4 KiB
    // pages cost 12-19 us each), are mapped with MAP_POPULATE instead.
    static std::optional<MappedFile> open(const std::string& path, std::string& error);
    // The file's bytes copied into private, page-aligned memory: for a file that may be
    // rewritten in place while it is in use (a watched blob), which would change or cut short
    // a mapping of it under the reader.
    static std::optional<MappedFile> read_copy(const std::string& path, std::string& error);
    MappedFile(MappedFile&& other) noexcept;
    MappedFile& operator=(MappedFile&& other) noexcept;
    MappedFile(const MappedFile&) = delete;
    MappedFile& operator=(const MappedFile&) = delete;
    ~MappedFile();

    const uint8_t* data() const { return data_; }
    size_t size() const { return size_; }

  private:
    MappedFile(const uint8_t* data, size_t size, void* mapping, size_t mapping_size)
        : data_(data), size_(size), mapping_(mapping), mapping_size_(mapping_size) {}
    void release();
    const uint8_t* data_ = nullptr;
    size_t size_ = 0;
    void* mapping_ = nullptr; // what munmap takes: data_ may start inside it (2 MiB aligned)
    size_t mapping_size_ = 0;
};

// A read-only run of a blob's elements.
template <typename T> struct BlobSpan {
    const T* data = nullptr;
    size_t size = 0; // elements
    const T& operator[](size_t i) const { return data[i]; }
    const T* begin() const { return data; }
    const T* end() const { return data + size; }
    size_t bytes() const { return size * sizeof(T); }
};

// A verified blob's parts, pointing into the bytes it was verified from.
struct BlobView {
    const fb::Scene* scene = nullptr;
    BlobSpan<fb::Vertex> vertices;
    BlobSpan<uint32_t> indices;
    BlobSpan<fb::QuantizedVertex> quantized_vertices;
    BlobSpan<uint16_t> indices16;
    BlobSpan<uint8_t> texels;
    size_t flatbuffer_bytes = 0; // the size prefix and the FlatBuffer
};

// Checks that `size` bytes at `data` are a complete, consistent blob this runtime can draw.
// Returns an empty string when they are, otherwise what is wrong, in one sentence. `data`
// must be aligned to at least 16 bytes (a mapping is page aligned; so is a large
// std::vector's storage).
std::string verify_blob(const uint8_t* data, size_t size);

// verify_blob, returning the blob's parts when it passes.
std::optional<BlobView> view_blob(const uint8_t* data, size_t size, std::string& error);

struct Blob {
    MappedFile file;
    const fb::Scene* scene = nullptr; // points into `file`; valid while the Blob lives
    BlobView view;                    // the same
};

enum class LoadMode {
    Map, // mmap the file: no copy (the file must not be rewritten in place while in use)
    Copy // read it into memory: safe against in-place rewrites (live reload)
};

// Maps (or copies) and verifies `path`. On failure sets `error` to what is wrong (without
// the path).
std::optional<Blob> load_blob(const std::string& path, std::string& error,
                              LoadMode mode = LoadMode::Map);

// The second half of load_blob, for callers that time the two halves apart (`orrery -v`):
// verifies `file` and returns it as a Blob, or nothing with `error` set.
std::optional<Blob> verify_file(MappedFile file, std::string& error);

} // namespace orrery
