#include "ir/diagnostics.h"

namespace orrery {

std::string format_diagnostic(const Diagnostic& d) {
    std::string out = d.file;
    if (d.line > 0) out += ":" + std::to_string(d.line);
    out += d.severity == Severity::Error     ? ": error: "
           : d.severity == Severity::Warning ? ": warning: "
                                             : ": note: ";
    out += d.message;
    return out;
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
