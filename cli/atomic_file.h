// Writing an output file so that no reader ever sees half of it: orreryc's blobs and depfiles,
// generator's .3d files, orrery export's glTF files.
//
// Does: write bytes to a temporary file beside the output and rename it over the output, so
// that readers, and a writer killed at any moment, see the old file or the new one. With
// WriteOptions::fsync it also makes the new file survive a power cut (fsync of the file before
// the rename and of its folder after), which costs a wait for the disk; build tools leave that
// to the build system, so it is off by default.
// Must not: know about any format; keep state.
#pragma once

#include "result.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace orrery {

struct WriteOptions {
    bool fsync = false; // wait until the file and its name are on the disk
};

// Writes to a temporary file beside `path` (PATH.orreryc-tmp-PID-XXXXXX) and renames it over
// `path`. Temporary files left by writers that were killed (their process is gone) are removed
// first. The error says what went wrong, not the path, which the caller's message names.
Result<void> write_file_atomically(const std::string& path, const uint8_t* data, size_t size,
                                   const WriteOptions& options = {});

inline Result<void> write_file_atomically(const std::string& path,
                                          const std::vector<uint8_t>& bytes,
                                          const WriteOptions& options = {}) {
    return write_file_atomically(path, bytes.data(), bytes.size(), options);
}

} // namespace orrery
