#include "resolve/file_search.h"

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <filesystem>
#include <strings.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace orrery {
namespace fs = std::filesystem;
namespace {

bool is_file(const fs::path& p) {
    std::error_code ec;
    return fs::is_regular_file(p, ec);
}

// `relative` below `base`, each component matched in any letter case; empty when none is.
fs::path match_ignoring_case(const fs::path& base, const fs::path& relative) {
    fs::path at = base;
    for (const fs::path& part : relative) {
        std::error_code ec;
        const fs::path exact = at / part;
        if (part == "." || part == ".." || fs::exists(exact, ec)) {
            at = exact;
            continue;
        }
        std::vector<fs::path> matches;
        for (const auto& entry : fs::directory_iterator(at.empty() ? "." : at, ec))
            if (strcasecmp(entry.path().filename().c_str(), part.c_str()) == 0)
                matches.push_back(entry.path().filename());
        if (matches.empty()) return {};
        at /= *std::min_element(matches.begin(), matches.end());
    }
    return is_file(at) ? at : fs::path();
}

} // namespace

std::string folder_of(const std::string& file) {
    const fs::path folder = fs::path(file).parent_path();
    return folder.empty() ? "." : folder.string();
}

std::vector<std::string> search_folders(const std::string& referencing_file,
                                        const SearchPaths& paths) {
    std::vector<std::string> candidates{folder_of(referencing_file)};
    candidates.insert(candidates.end(), paths.include_dirs.begin(), paths.include_dirs.end());
    candidates.push_back(".");
    // One folder reached twice (the scene's folder is the current one) is looked in once.
    std::vector<std::string> out, seen;
    for (const std::string& c : candidates) {
        std::error_code ec;
        const std::string key = fs::weakly_canonical(fs::absolute(c, ec), ec).string();
        bool repeat = false;
        for (const std::string& s : seen)
            repeat = repeat || s == key;
        if (repeat) continue;
        seen.push_back(key);
        out.push_back(c);
    }
    return out;
}

FoundFile find_file(const std::string& name, const std::string& referencing_file,
                    const SearchPaths& paths, bool by_name) {
    FoundFile out;
    std::string slashed = name;
    std::replace(slashed.begin(), slashed.end(), '\\', '/');
    const fs::path written(slashed);
    std::vector<std::string> folders;
    if (!written.is_absolute()) folders = search_folders(referencing_file, paths);
    if (written.is_absolute()) folders.push_back("");
    for (const std::string& folder : folders) {
        const fs::path candidate = folder.empty() || folder == "." ? written : folder / written;
        out.tried.push_back(candidate.string());
        out.place = static_cast<int>(out.tried.size()) - 1;
        if (is_file(candidate)) {
            out.path = candidate.string();
            if (slashed != name) out.differs = "written with backslashes";
            return out;
        }
        const fs::path folded = match_ignoring_case(folder == "." ? "" : folder, written);
        if (!folded.empty()) {
            out.path = folded.string();
            out.differs = "the name on disk differs in letter case, which Windows ignores";
            return out;
        }
    }
    out.place = 0;
    return by_name ? find_by_name(name, referencing_file, out) : out;
}

namespace {

constexpr int kProjectLevels = 3;
constexpr int kNameSearchDepth = 6;
constexpr size_t kNameSearchEntries = 20000;

fs::path project_root(const std::string& referencing_file) {
    std::error_code ec;
    fs::path folder = fs::weakly_canonical(fs::absolute(folder_of(referencing_file), ec), ec);
    fs::path highest = folder;
    for (int level = 0; level <= kProjectLevels; ++level) {
        if (fs::exists(folder / ".git", ec)) return folder;
        highest = folder;
        const fs::path up = folder.parent_path();
        if (up == folder || up == folder.root_path()) break; // never the whole file system
        folder = up;
    }
    return highest;
}

} // namespace

FoundFile find_by_name(const std::string& name, const std::string& referencing_file,
                       const FoundFile& not_found) {
    FoundFile out = not_found;
    std::string slashed = name;
    std::replace(slashed.begin(), slashed.end(), '\\', '/');
    const std::string wanted = fs::path(slashed).filename().string();
    if (wanted.empty() || wanted == "." || wanted == "..") return out;
    const fs::path root = project_root(referencing_file);
    std::vector<fs::path> level{root};
    size_t entries = 0;
    for (int depth = 0; depth <= kNameSearchDepth && !level.empty(); ++depth) {
        std::vector<fs::path> matches, next;
        for (const fs::path& folder : level) {
            std::error_code ec;
            std::vector<fs::path> children;
            for (const auto& entry : fs::directory_iterator(folder, ec)) {
                if (++entries > kNameSearchEntries) break;
                children.push_back(entry.path());
            }
            std::sort(children.begin(), children.end());
            for (const fs::path& child : children) {
                const std::string leaf = child.filename().string();
                if (leaf.empty() || leaf[0] == '.') continue;
                if (fs::is_directory(child, ec))
                    next.push_back(child);
                else if (strcasecmp(leaf.c_str(), wanted.c_str()) == 0 && is_file(child))
                    matches.push_back(child);
            }
        }
        if (!matches.empty()) {
            std::error_code ec;
            const fs::path shown = fs::relative(matches.front(), ec);
            out.path = ec || shown.empty() ? matches.front().string() : shown.string();
            out.by_name = true;
            out.place = static_cast<int>(out.tried.size());
            if (matches.size() > 1)
                out.differs = std::to_string(matches.size()) +
                              " files of that name are as near; the first in sorted order";
            return out;
        }
        if (entries > kNameSearchEntries) break;
        level = std::move(next);
    }
    return out;
}

void report_found(Diagnostics& diagnostics, const std::string& referencing_file, int line,
                  const std::string& what, const std::string& name, const FoundFile& f) {
    if (!f.by_name) {
        const std::string note = found_elsewhere_note(name, referencing_file, f);
        if (!note.empty()) diagnostics.note(referencing_file, line, what + " " + note);
        return;
    }
    std::error_code ec;
    const std::string folder = fs::path(f.path).parent_path().string();
    diagnostics.warning(referencing_file, line,
                        what + " '" + name + "' is not where the scene says (looked for " +
                            list_tried(f) + "); using " + f.path + ", found by its name" +
                            (f.differs.empty() ? "" : " (" + f.differs + ")") +
                            "; write its path relative to " + referencing_file + ", or add -I " +
                            (folder.empty() ? "." : folder));
}

std::string found_elsewhere_note(const std::string& name, const std::string& referencing_file,
                                 const FoundFile& f) {
    if (!f.found() || (f.place == 0 && f.differs.empty())) return "";
    std::string note = "'" + name + "' found as " + f.path;
    if (f.place > 0) note += " (not beside " + referencing_file + ")";
    if (!f.differs.empty()) note += " (" + f.differs + ")";
    return note;
}

bool read_whole_file(const std::string& path, std::string& bytes) {
    uint64_t size = 0;
    return read_file_within(path, UINT64_MAX, bytes, size) == FileRead::Ok;
}

FileRead read_file_within(const std::string& path, uint64_t max_bytes, std::string& bytes,
                          uint64_t& size) {
    // One read into a string sized from the file, not a stream into a growing buffer that is
    // copied again (and takes several times the file's size in fresh memory while it grows).
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return FileRead::Unreadable;
    struct stat info {};
    size = ::fstat(fd, &info) == 0 && S_ISREG(info.st_mode) ? uint64_t(info.st_size) : 0;
    if (size > max_bytes) { // before a byte of it is allocated
        ::close(fd);
        return FileRead::TooLarge;
    }
    bytes.resize(size + 1); // one byte more: a file that grew, or one with no size, reads on
    size_t have = 0;
    while (true) {
        if (have > max_bytes) { // it grew past the bound while it was read
            ::close(fd);
            size = have;
            bytes.clear();
            return FileRead::TooLarge;
        }
        if (have == bytes.size()) bytes.resize(bytes.size() * 2 + 4096);
        const ssize_t got = ::read(fd, bytes.data() + have, bytes.size() - have);
        if (got < 0 && errno == EINTR) continue;
        if (got <= 0) break; // the end, or unreadable (a folder): what was read, as streams do
        have += size_t(got);
    }
    bytes.resize(have);
    ::close(fd);
    size = have;
    return FileRead::Ok;
}

std::string too_large_text(const char* what, uint64_t size, uint64_t max_bytes) {
    return std::string(what) + " is " + std::to_string(size) + " bytes, more than the " +
           byte_size_text(max_bytes) + " orreryc allows";
}

std::string list_tried(const FoundFile& f) {
    std::string out;
    for (size_t i = 0; i < f.tried.size(); ++i) {
        if (i > 0) out += i + 1 == f.tried.size() ? " and " : ", ";
        out += f.tried[i];
    }
    return out;
}

} // namespace orrery
