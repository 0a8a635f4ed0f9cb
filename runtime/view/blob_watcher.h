// Live reload: notices when a blob file changes and loads the new version, verified, without
// touching GL. A bad new blob is reported and the caller keeps drawing the old one. Blobs are
// read into memory rather than mapped, so a file rewritten in place cannot change or cut short
// the version on screen.
#pragma once

#include "blob/blob.h"

#include <filesystem>
#include <memory>
#include <string>

namespace orrery {

class BlobWatcher {
  public:
    // Watches `path`, whose current version the caller has already loaded.
    BlobWatcher(std::string path, double interval_seconds);

    enum class Event { None, Reloaded, Failed };

    // At most once per interval (by `now`, in seconds), checks the file's modification time;
    // when it changed, loads it. Reloaded: `blob` holds the new version. Failed: `error` says
    // why (with the path) and `blob` is untouched.
    Event poll(double now, std::unique_ptr<Blob>& blob, std::string& error);

  private:
    std::string path_;
    double interval_;
    double last_check_ = -1e300;
    std::filesystem::file_time_type stamp_;
};

} // namespace orrery
