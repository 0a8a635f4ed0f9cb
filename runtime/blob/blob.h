// Blob loading: maps an .orb file and proves it safe to read before anything else touches it.
//
// A blob is untrusted input. load_blob runs the FlatBuffers Verifier over the size-prefixed
// FlatBuffer, checks that every section lies inside the file (schema/blob_layout.h), and then
// checks every offset, count and index against the array it points into, so that the GL upload
// and the per-frame replay can read the mapping without another check. Must not call GL.
#pragma once

#include "orrery_generated.h"
#include "result.h"

#include <cstddef>
#include <cstdint>
#include <string>

namespace orrery {

// A whole file's bytes in read-only memory, page aligned. Move-only; unmaps on destruction.
class MappedFile {
  public:
    // The file mapped read-only, its pages read in at once (MAP_POPULATE), so that verification
    // and the upload do not stop on a fault per page. The file must not be rewritten in place
    // while the mapping lives (orreryc renames a new blob over the old one, which is safe).
    static Result<MappedFile> open(const std::string& path);
    // The file's bytes read into private, page-aligned memory: for a file that may be
    // rewritten in place while it is in use (a watched blob), which would change or cut short
    // a mapping of it under the reader.
    static Result<MappedFile> read_copy(const std::string& path);
    MappedFile(MappedFile&& other) noexcept;
    MappedFile& operator=(MappedFile&& other) noexcept;
    MappedFile(const MappedFile&) = delete;
    MappedFile& operator=(const MappedFile&) = delete;
    ~MappedFile();

    const uint8_t* data() const { return data_; }
    size_t size() const { return size_; }

  private:
    MappedFile(const uint8_t* data, size_t size) : data_(data), size_(size) {}
    void release();
    const uint8_t* data_ = nullptr; // what munmap takes, with size_
    size_t size_ = 0;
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

// Light `light`'s spot falloff in a verified blob: its light_spots entry, or, in a blob without
// that table, exponent 0 and a hard edge at its cutoff.
inline fb::LightSpot light_spot(const fb::Scene& scene, uint32_t light) {
    if (const auto* spots = scene.light_spots()) return *spots->Get(light);
    return fb::LightSpot(0.0f, scene.lights()->Get(light)->cutoff_degrees());
}

// Checks that `size` bytes at `data` are a complete, consistent blob this runtime can draw,
// and returns its parts, which point into `data`; otherwise says what is wrong, in one
// sentence. `data` must be aligned to at least 16 bytes (a mapping is page aligned; so is a
// large std::vector's storage).
Result<BlobView> view_blob(const uint8_t* data, size_t size);

// view_blob without the parts: whether the bytes are a blob this runtime can draw.
Result<void> verify_blob(const uint8_t* data, size_t size);

struct Blob {
    MappedFile file;
    const fb::Scene* scene = nullptr; // points into `file`; valid while the Blob lives
    BlobView view;                    // the same
};

enum class LoadMode {
    Map, // mmap the file: no copy (the file must not be rewritten in place while in use)
    Copy // read it into memory: safe against in-place rewrites (live reload)
};

// Maps (or copies) and verifies `path`; the error says what is wrong, without the path.
Result<Blob> load_blob(const std::string& path, LoadMode mode = LoadMode::Map);

// The second half of load_blob, for callers that time the two halves apart (`orrery -v`):
// verifies `file` and returns it as a Blob.
Result<Blob> verify_file(MappedFile file);

} // namespace orrery
