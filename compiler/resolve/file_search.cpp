#include "resolve/file_search.h"

#include <filesystem>

namespace orrery {
namespace fs = std::filesystem;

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
    const fs::path written(name);
    std::vector<std::string> candidates;
    if (written.is_absolute()) {
        candidates.push_back(name);
    } else {
        for (const std::string& folder : search_folders(referencing_file, paths))
            candidates.push_back(folder == "." ? name : (fs::path(folder) / written).string());
    }
    for (const std::string& c : candidates) {
        out.tried.push_back(c);
        std::error_code ec;
        if (fs::is_regular_file(c, ec)) {
            out.path = c;
            out.place = static_cast<int>(out.tried.size()) - 1;
            return out;
        }
    }
    return out;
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
