#include "view/blob_watcher.h"

namespace orrery {
namespace {

std::filesystem::file_time_type modified(const std::string& path) {
    std::error_code ec;
    const std::filesystem::file_time_type t = std::filesystem::last_write_time(path, ec);
    return ec ? std::filesystem::file_time_type::min() : t;
}

} // namespace

BlobWatcher::BlobWatcher(std::string path, double interval_seconds)
    : path_(std::move(path)), interval_(interval_seconds), stamp_(modified(path_)) {}

std::optional<Result<Blob>> BlobWatcher::poll(double now) {
    if (now - last_check_ < interval_) return std::nullopt;
    last_check_ = now;
    const std::filesystem::file_time_type t = modified(path_);
    if (t == stamp_) return std::nullopt;
    stamp_ = t;
    return std::optional<Result<Blob>>(load_blob(path_, LoadMode::Copy));
}

} // namespace orrery
