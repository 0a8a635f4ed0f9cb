// Writing an output file so that no reader ever sees half of it: orreryc's blobs and depfiles,
// generator's .3d files, orrery export's glTF files.
//
// Does: write bytes to a temporary file beside the output, fsync, rename over it, fsync the
// folder. Must not: know about any format; keep state.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace orrery {

// Writes to a temporary file beside `path` (PATH.orreryc-tmp-PID-XXXXXX), fsyncs it, renames
// it over `path` and fsyncs the folder, so readers, and a compile killed at any moment, see the
// old file or the new one, never half of one. Temporary files left by compiles that were
// killed (their process is gone) are removed first.
bool write_file_atomically(const std::string& path, const std::vector<uint8_t>& bytes,
                           std::string& error);

} // namespace orrery
