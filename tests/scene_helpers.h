// Scene-text helpers shared by the XML reader tests: reading inline scene text as if from a
// given path, with its diagnostics, and picking diagnostics by severity.
#pragma once

#include "xml/scene_reader.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace orrery::test {

struct ReadResult {
    Scene scene;
    Diagnostics diagnostics;
};

inline ReadResult read_scene(const std::string& text, const std::string& path) {
    ReadResult r;
    r.scene = read_scene_text(text, path, r.diagnostics);
    return r;
}

// Reads a scene that must have no diagnostics at all.
inline Scene read_clean_scene(const std::string& text, const std::string& path) {
    ReadResult r = read_scene(text, path);
    EXPECT_TRUE(r.diagnostics.items.empty()) << r.diagnostics.to_string();
    return r.scene;
}

inline std::vector<Diagnostic> of_severity(const Diagnostics& d, Severity severity) {
    std::vector<Diagnostic> out;
    for (const Diagnostic& item : d.items)
        if (item.severity == severity) out.push_back(item);
    return out;
}

} // namespace orrery::test
