#include "atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

namespace orrery {
namespace {

// The temporary file is OUTPUT.orreryc-tmp-PID-XXXXXX, beside the output (a rename within one
// folder is atomic), named after the process that writes it, so that a later compile can tell
// one left by a killed compile (its process is gone) from one being written now by another.
constexpr const char* kTempMarker = ".orreryc-tmp-";

void split_path(const std::string& path, std::string& folder, std::string& name) {
    const size_t slash = path.rfind('/');
    folder = slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
    name = slash == std::string::npos ? path : path.substr(slash + 1);
}

// Removes OUTPUT.orreryc-tmp-PID-* files whose process no longer runs: what a compile killed
// between creating its temporary file and renaming it left behind.
void remove_stale_temps(const std::string& folder, const std::string& name) {
    DIR* dir = ::opendir(folder.c_str());
    if (!dir) return;
    const std::string prefix = name + kTempMarker;
    while (const dirent* entry = ::readdir(dir)) {
        const std::string entry_name = entry->d_name;
        if (entry_name.compare(0, prefix.size(), prefix) != 0) continue;
        char* end = nullptr;
        const long pid = std::strtol(entry_name.c_str() + prefix.size(), &end, 10);
        if (pid <= 0 || *end != '-') continue;
        if (pid != long(::getpid()) && ::kill(pid_t(pid), 0) != 0 && errno == ESRCH)
            ::unlink((folder + "/" + entry_name).c_str());
    }
    ::closedir(dir);
}

// Makes a rename in `folder` durable.
void sync_folder(const std::string& folder) {
    const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return;
    ::fsync(fd);
    ::close(fd);
}

// Writes all of [data, data + size) to `fd`; false with errno set otherwise.
bool write_all(int fd, const uint8_t* data, size_t size) {
    size_t written = 0;
    while (written < size) {
        const ssize_t n = ::write(fd, data + written, size - written);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) return false;
        if (n == 0) {
            errno = EIO;
            return false;
        }
        written += static_cast<size_t>(n);
    }
    return true;
}

} // namespace

Result<void> write_file_atomically(const std::string& path, const uint8_t* data, size_t size,
                                   const WriteOptions& options) {
    std::string folder, name;
    split_path(path, folder, name);
    remove_stale_temps(folder, name);
    std::string temp = path + kTempMarker + std::to_string(::getpid()) + "-XXXXXX";
    const int fd = mkstemp(temp.data());
    if (fd < 0)
        return Error{std::string("cannot create a temporary file beside it: ") +
                     std::strerror(errno)};
    // mkstemp makes the file 0600; a compiled asset is as readable as any other output. With
    // fsync, the bytes reach the disk before the rename makes them the output's, so that a
    // power cut cannot leave the new name on an empty or partial file.
    bool ok =
        write_all(fd, data, size) && fchmod(fd, 0644) == 0 && (!options.fsync || ::fsync(fd) == 0);
    const int saved = errno;
    ok = ::close(fd) == 0 && ok;
    if (ok && std::rename(temp.c_str(), path.c_str()) == 0) {
        if (options.fsync) sync_folder(folder);
        return {};
    }
    const int why = ok ? errno : saved ? saved : EIO;
    std::remove(temp.c_str());
    return Error{std::string("cannot write it: ") + std::strerror(why)};
}

} // namespace orrery
