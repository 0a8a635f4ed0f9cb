#include "ir/diagnostics.h"

#include "cli.h"

namespace orrery {

std::string format_diagnostic(const Diagnostic& d) {
    if (d.severity == Severity::Error) return error_message(d.file, d.line, d.message);
    // Warnings and notes take the same shape as errors, with their own word.
    std::string out = d.file;
    if (d.line > 0) out += ":" + std::to_string(d.line);
    out += d.severity == Severity::Warning ? ": warning: " : ": note: ";
    return out + d.message;
}

bool Diagnostics::has_errors() const {
    for (const Diagnostic& d : items)
        if (d.severity == Severity::Error) return true;
    return false;
}

std::string Diagnostics::to_string() const {
    std::string out;
    for (const Diagnostic& d : items)
        out += format_diagnostic(d) + "\n";
    return out;
}

} // namespace orrery
