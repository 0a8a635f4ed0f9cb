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

BlobWatcher::Event BlobWatcher::poll(double now, std::unique_ptr<Blob>& blob, std::string& error) {
    if (now - last_check_ < interval_) return Event::None;
    last_check_ = now;
    const std::filesystem::file_time_type t = modified(path_);
    if (t == stamp_) return Event::None;
    stamp_ = t;
    Result<Blob> loaded = load_blob(path_, LoadMode::Copy);
    if (!loaded) {
        error = path_ + ": error: " + loaded.error().what + " (still showing the previous version)";
        return Event::Failed;
    }
    blob = std::make_unique<Blob>(std::move(*loaded));
    return Event::Reloaded;
}

} // namespace orrery
