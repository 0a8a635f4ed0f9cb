// File search: where a name written in a scene is looked for.
//
// A name is looked up relative to the folder of the file that wrote it (the scene, or a file it
// includes), then in each `-I DIR` in order, then in the current directory: students name paths
// relative to wherever their engine ran. An absolute name is only itself. Every place looked is
// kept so an error can list them, and a file found anywhere but the first place is reported with
// where it was found. Names written on Windows are found as Windows finds them: backslashes
// separate folders, and a name that matches no file exactly matches one that differs only in
// letter case (the first in sorted order, if several do). Touches the file system only to ask
// whether a path is a regular file and to list folders for the letter-case match.
#pragma once

#include <string>
#include <vector>

namespace orrery {

struct SearchPaths {
    std::vector<std::string> include_dirs; // -I DIR, in the order given
};

struct FoundFile {
    std::string path;               // where the file is; empty: not found
    std::vector<std::string> tried; // every path looked at, in order
    int place = 0;                  // index of `path` in `tried`: 0 is beside the referencing file
    std::string differs;            // how the name on disk differs from the one written, or empty
    bool found() const { return !path.empty(); }
};

// The folder of `file` as a usable path: "." for a bare name such as "scene.xml", so that a
// scene given from its own folder resolves like one given from elsewhere.
std::string folder_of(const std::string& file);

// The candidate folders for names written in `referencing_file`, in search order, without
// repeats (the scene's folder may be the current directory or an -I folder).
std::vector<std::string> search_folders(const std::string& referencing_file,
                                        const SearchPaths& paths);

// Looks for `name` as written in `referencing_file`.
FoundFile find_file(const std::string& name, const std::string& referencing_file,
                    const SearchPaths& paths);

// A note for a file found anywhere but exactly where it was written ("" when it was): where it
// was found and how its name differs.
std::string found_elsewhere_note(const std::string& name, const std::string& referencing_file,
                                 const FoundFile& f);

// The whole file's bytes into `bytes`; false when it cannot be opened.
bool read_whole_file(const std::string& path, std::string& bytes);

// "a, b or c": the places looked at, for an error message.
std::string list_tried(const FoundFile& f);

} // namespace orrery
