#include "resolve/file_search.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <strings.h>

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
                    const SearchPaths& paths) {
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
    return out;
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
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    std::ostringstream buffer;
    buffer << in.rdbuf();
    bytes = buffer.str();
    return true;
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
