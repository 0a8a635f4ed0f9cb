// Command-line conventions shared by orreryc, orrery and generator (header-only, CLI11 only).
//
// Exit statuses: 0 success, 1 bad input (a scene, model or blob that is wrong), 2 bad usage
// (an unknown option, a missing argument). --help and --version print and exit 0.
#pragma once

#include <CLI/CLI.hpp>

#include <iostream>

namespace orrery {

inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 1;
inline constexpr int kExitBadUsage = 2;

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
        std::cerr << app.get_name() << ": error: " << e.what() << "\n"
                  << "Run with --help for more information.\n";
        return kExitBadUsage;
    }
}

} // namespace orrery
