// The command-line conventions orreryc, orrery and generator share (header-only, CLI11 only).
//
// Does: the exit statuses, parsing argv with CLI11 into those statuses, and the one form every
// message about a problem takes:
//
//     path[:line]: error: what is wrong
//
// where path is the file at fault (a scene, model, patch, blob or output file) or, when no file
// is (an unknown option, a missing display), the program's name.
//
// Exit statuses: 0 success, 1 bad input (a scene, model, patch or blob that is wrong, a file
// that cannot be read or written), 2 bad usage (an unknown option, a missing or malformed
// argument: what the command line alone shows to be wrong). --help and --version print and
// exit 0.
//
// Must not: include compiler or runtime code (both stages use it; it depends on CLI11 and the
// standard library only), read or write files, or keep state.
#pragma once

#include <CLI/CLI.hpp>

#include <iostream>
#include <string>

namespace orrery {

inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 1;
inline constexpr int kExitBadUsage = 2;

// "path:line: error: what" (no ":line" when line is 0 or less).
inline std::string error_message(const std::string& path, int line, const std::string& what) {
    std::string out = path;
    if (line > 0) out += ":" + std::to_string(line);
    return out + ": error: " + what;
}

inline std::string error_message(const std::string& path, const std::string& what) {
    return error_message(path, 0, what);
}

// Parses argv into `app`. Returns -1 when the program should go on, otherwise the status it
// should exit with (help and version printed, or a usage error reported on stderr).
inline int parse_command_line(CLI::App& app, int argc, char** argv) {
    try {
        app.parse(argc, argv);
        return -1;
    } catch (const CLI::CallForHelp&) {
        std::cout << app.help();
        return kExitOk;
    } catch (const CLI::CallForAllHelp&) {
        std::cout << app.help("", CLI::AppFormatMode::All);
        return kExitOk;
    } catch (const CLI::CallForVersion& e) {
        std::cout << e.what() << "\n";
        return kExitOk;
    } catch (const CLI::ParseError& e) {
        // The program as it is called ("orreryc"), not the path it was run by.
        const std::string name = app.get_name();
        std::cerr << error_message(name.substr(name.find_last_of('/') + 1), e.what()) << "\n"
                  << "Run with --help for more information.\n";
        return kExitBadUsage;
    }
}

} // namespace orrery
