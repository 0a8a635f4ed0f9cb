// Live reload: notices when a blob file changes and loads the new version, verified, without
// touching GL. A bad new blob is reported and the caller keeps drawing the old one. Blobs are
// read into memory rather than mapped, so a file rewritten in place cannot change or cut short
// the version on screen.
//
// Must not: call GL, print, or replace the caller's blob itself (the caller swaps it in after
// whatever else must change with it, such as the renderer, has been made).
#pragma once

#include "blob/blob.h"
#include "result.h"

#include <filesystem>
#include <optional>
#include <string>

namespace orrery {

class BlobWatcher {
  public:
    // Watches `path`, whose current version the caller has already loaded.
    BlobWatcher(std::string path, double interval_seconds);

    // At most once per interval (by `now`, in seconds), checks the file's modification time;
    // when it changed, loads it. Nothing when there is nothing new; otherwise the new version,
    // or what is wrong with it (the caller names the path). A bad version is reported once,
    // not at every poll until the file changes again.
    std::optional<Result<Blob>> poll(double now);

  private:
    std::string path_;
    double interval_;
    double last_check_ = -1e300;
    std::filesystem::file_time_type stamp_;
};

} // namespace orrery
