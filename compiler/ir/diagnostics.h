// Diagnostics: the problems a compile finds, as `file:line: error: message`.
//
// Every stage reports into one Diagnostics value that the caller owns and passes down; no
// stage prints or exits by itself. Must not depend on tinyxml2, GL or the blob format.
#pragma once

#include <string>
#include <vector>

namespace orrery {

// A note says something the user may want to know (where a file was found) and is never an
// error, not even under --werror.
enum class Severity { Note, Warning, Error };

struct Diagnostic {
    Severity severity = Severity::Error;
    std::string file;
    int line = 0; // 0: the problem belongs to the file as a whole
    std::string message;
};

// "file:line: error: message" (the line is left out when it is 0): an error through cli.h's
// error_message, the one form every program prints; a warning or a note in the same shape.
std::string format_diagnostic(const Diagnostic& d);

struct Diagnostics {
    std::vector<Diagnostic> items;

    void error(const std::string& file, int line, std::string message) {
        items.push_back({Severity::Error, file, line, std::move(message)});
    }
    void warning(const std::string& file, int line, std::string message) {
        items.push_back({Severity::Warning, file, line, std::move(message)});
    }
    void note(const std::string& file, int line, std::string message) {
        items.push_back({Severity::Note, file, line, std::move(message)});
    }
    bool has_errors() const;
    std::string to_string() const; // every item formatted, one per line
};

} // namespace orrery
