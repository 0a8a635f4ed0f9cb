// read_model_text (compiler/model_files/model_formats.h) as the model format tests call it: the
// format detected, the mesh or the error with its line, and the checks every mesh read must
// pass. Shared by model_formats_test and student_model_formats_test.
#pragma once

#include "mesh_checks.h"
#include "model_files/model_formats.h"
#include "test_util.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace orrery {

// read_model_text's answer, flattened for the checks below: the format is the one detection
// finds, kept on failure too, so that a test can say which reader refused the file.
struct ReadOutcome {
    std::optional<Mesh> mesh;
    bool recognised = false;
    ModelFormat format{};
    int error_line = 0;
    std::string error;
    std::string note;
    std::vector<ReadWarning> warnings;
};

inline ReadOutcome read(const std::string& text) {
    ReadOutcome out;
    const std::optional<ModelFormat> detected = detect_model_format(text);
    out.recognised = detected.has_value();
    if (detected) out.format = *detected;
    Result<ModelFile> r = read_model_text(text);
    if (!r) {
        out.error_line = r.error().line;
        out.error = r.error().what;
        return out;
    }
    EXPECT_TRUE(out.recognised) << "read without being detected";
    EXPECT_EQ(r->format, out.format) << model_format_name(r->format);
    out.format = r->format;
    out.note = r->note;
    out.warnings = r->warnings;
    out.mesh = std::move(r->mesh);
    return out;
}

// Every normal finite and of unit length, every position finite, indices in range.
inline ::testing::AssertionResult valid_mesh(const Mesh& mesh) {
    if (::testing::AssertionResult r = test::indices_valid(mesh); !r) return r;
    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
        const Vertex& v = mesh.vertices[i];
        for (int k = 0; k < 3; ++k)
            if (!std::isfinite(v.position[k]) || !std::isfinite(v.normal[k]))
                return ::testing::AssertionFailure() << "vertex " << i << " is not finite";
        if (std::fabs(glm::length(v.normal) - 1.0f) > 1e-5f)
            return ::testing::AssertionFailure()
                   << "vertex " << i << " normal length " << glm::length(v.normal);
    }
    return ::testing::AssertionSuccess();
}

// Reads `text`, expecting a mesh in `format`.
inline Mesh read_ok(const std::string& text, ModelFormat format) {
    const ReadOutcome r = read(text);
    EXPECT_TRUE(r.recognised) << r.error;
    EXPECT_EQ(r.format, format) << model_format_name(r.format);
    EXPECT_TRUE(r.mesh) << "line " << r.error_line << ": " << r.error;
    if (!r.mesh) return {};
    EXPECT_TRUE(valid_mesh(*r.mesh));
    return *r.mesh;
}

// Reads `text`, expecting it to be recognised as `format` and to fail on `line` with a message
// containing `message`.
inline void expect_error(const std::string& text, ModelFormat format, int line,
                         const std::string& message) {
    SCOPED_TRACE(text.substr(0, 200));
    const ReadOutcome r = read(text);
    EXPECT_FALSE(r.mesh);
    EXPECT_TRUE(r.recognised);
    EXPECT_EQ(r.format, format) << model_format_name(r.format);
    EXPECT_EQ(r.error_line, line) << r.error;
    EXPECT_TRUE(test::contains(r.error, message)) << r.error;
}

// Every sample, cut short anywhere or with any one byte replaced: a valid mesh or an error
// with a message, never a crash, an exception or an invalid mesh. Counts both outcomes.
inline void expect_cut_or_garbled_never_crash(const std::vector<std::string>& samples) {
    size_t meshes = 0, errors = 0;
    auto check = [&](const std::string& text) {
        const ReadOutcome r = read(text);
        if (r.mesh) {
            ++meshes;
            EXPECT_TRUE(valid_mesh(*r.mesh)) << text;
        } else {
            ++errors;
            EXPECT_FALSE(r.error.empty()) << text;
        }
    };
    for (const std::string& sample : samples) {
        for (size_t cut = 0; cut <= sample.size(); ++cut)
            check(sample.substr(0, cut));
        for (size_t at = 0; at < sample.size(); ++at)
            for (char c : {'0', '9', '-', '/', ' ', '\n', 'x', '#', ',', ':', '\0'}) {
                std::string garbled = sample;
                garbled[at] = c;
                check(garbled);
            }
    }
    EXPECT_GT(meshes, 0u);
    EXPECT_GT(errors, 0u);
}

} // namespace orrery
