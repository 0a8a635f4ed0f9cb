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

#include "ir/diagnostics.h"
#include "ir/limits.h"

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
    // Found by its file name alone, in the project around the scene (find_by_name): a guess,
    // worth a warning.
    bool by_name = false;
    bool found() const { return !path.empty(); }
};

// The folder of `file` as a usable path: "." for a bare name such as "scene.xml", so that a
// scene given from its own folder resolves like one given from elsewhere.
std::string folder_of(const std::string& file);

// The candidate folders for names written in `referencing_file`, in search order, without
// repeats (the scene's folder may be the current directory or an -I folder).
std::vector<std::string> search_folders(const std::string& referencing_file,
                                        const SearchPaths& paths);

// Looks for `name` as written in `referencing_file`; when it is nowhere it should be and
// `by_name` is set, by its file name alone in the project around the scene (find_by_name).
FoundFile find_file(const std::string& name, const std::string& referencing_file,
                    const SearchPaths& paths, bool by_name = true);

// The last resort for engines that added a folder of their own to every name (the scene says
// "sphere.3d", the engine opened "../models/sphere.3d"): the file named like `name`'s last
// component, in any letter case, in the folder tree around `referencing_file`: the nearest of its
// folder and up to 3 folders above that holds .git, else the one 3 above (never the file system's
// root), searched breadth first in sorted order, skipping hidden folders, at most 6 deep and
// 20,000 entries, so the nearest match wins and the result does not depend on the file system.
// `not_found` is what the ordinary search tried; it is kept in `tried`.
FoundFile find_by_name(const std::string& name, const std::string& referencing_file,
                       const FoundFile& not_found);

// Reports where a found file was found when it is not exactly where it was written: a note, or
// for a file found by its name alone a warning that says how to make it exact.
void report_found(Diagnostics& diagnostics, const std::string& referencing_file, int line,
                  const std::string& what, const std::string& name, const FoundFile& f);

// A note for a file found anywhere but exactly where it was written ("" when it was): where it
// was found and how its name differs.
std::string found_elsewhere_note(const std::string& name, const std::string& referencing_file,
                                 const FoundFile& f);

// The whole file's bytes into `bytes`; false when it cannot be opened.
bool read_whole_file(const std::string& path, std::string& bytes);

// The same, refusing a file larger than `max_bytes` (an ir/limits.h bound) before reading it
// or allocating for it; `size` is its size.
enum class FileRead { Ok, Unreadable, TooLarge };
FileRead read_file_within(const std::string& path, uint64_t max_bytes, std::string& bytes,
                          uint64_t& size);
// "WHAT is SIZE bytes, more than the MAX orreryc allows", for FileRead::TooLarge.
std::string too_large_text(const char* what, uint64_t size, uint64_t max_bytes);

// "a, b or c": the places looked at, for an error message.
std::string list_tried(const FoundFile& f);

} // namespace orrery
