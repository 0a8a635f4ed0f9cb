// Bezier patches (the course's .patch format and its tessellation) and the generator's newer
// primitives: torus, cylinder, ring and disc, through the library and through the binary.
#include "ir/mesh.h"
#include "mesh_checks.h"
#include "model_files/model_file.h"
#include "tessellate/bezier_patch.h"
#include "tessellate/primitives.h"
#include "test_util.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <meshoptimizer.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace orrery {
namespace {

using test::bin_path;
using test::corner;
using test::face_normal;
using test::file_exists;
using test::indices_valid;
using test::key_of;
using test::Position;
using test::read_text;
using test::tmp_path;
using test::triangle_set_digest;
using test::uvs_in_unit_square;
using test::watertight;
using test::weld;
using test::write_text;

const std::string kTeapotPath = ORRERY_SHARED_DIR "/uminho/2022-23/teapot.patch";

// The example of the course's statement of the .patch format, without its "<- ..." annotations.
// The statement announces 28 control points but prints 27: the teapot's point 27,
// "-1.5, 0, 2.4", is missing at the end. It is restored here.
const char* const kExample = "2\n"
                             "0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15\n"
                             "3, 16, 17, 18, 7, 19, 20, 21, 11, 22, 23, 24, 15, 25, 26, 27\n"
                             "28\n"
                             "1.4, 0, 2.4\n"
                             "1.4, -0.784, 2.4\n"
                             "0.784, -1.4, 2.4\n"
                             "0, -1.4, 2.4\n"
                             "1.3375, 0, 2.53125\n"
                             "1.3375, -0.749, 2.53125\n"
                             "0.749, -1.3375, 2.53125\n"
                             "0, -1.3375, 2.53125\n"
                             "1.4375, 0, 2.53125\n"
                             "1.4375, -0.805, 2.53125\n"
                             "0.805, -1.4375, 2.53125\n"
                             "0, -1.4375, 2.53125\n"
                             "1.5, 0, 2.4\n"
                             "1.5, -0.84, 2.4\n"
                             "0.84, -1.5, 2.4\n"
                             "0, -1.5, 2.4\n"
                             "-0.784, -1.4, 2.4\n"
                             "-1.4, -0.784, 2.4\n"
                             "-1.4, 0, 2.4\n"
                             "-0.749, -1.3375, 2.53125\n"
                             "-1.3375, -0.749, 2.53125\n"
                             "-1.3375, 0, 2.53125\n"
                             "-0.805, -1.4375, 2.53125\n"
                             "-1.4375, -0.805, 2.53125\n"
                             "-1.4375, 0, 2.53125\n"
                             "-0.84, -1.5, 2.4\n"
                             "-1.5, -0.84, 2.4\n"
                             "-1.5, 0, 2.4\n";

struct ParseOutcome {
    std::optional<PatchSet> set;
    int line = -1;
    std::string error;
};

ParseOutcome parse(const std::string& text) {
    ParseOutcome out;
    Result<PatchSet> set = parse_patch_file(text);
    if (set) {
        out.set = std::move(set).value();
    } else {
        out.line = set.error().line;
        out.error = set.error().what;
    }
    return out;
}

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
    for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
        text.replace(at, from.size(), to);
    return text;
}

bool same_set(const PatchSet& a, const PatchSet& b) {
    return a.patches == b.patches && a.points == b.points;
}

std::optional<PatchSet> load_teapot() {
    if (!file_exists(kTeapotPath)) return std::nullopt;
    ParseOutcome parsed = parse(read_text(kTeapotPath));
    EXPECT_TRUE(parsed.set) << kTeapotPath << ":" << parsed.line << ": " << parsed.error;
    return parsed.set;
}

#define SKIP_WITHOUT_TEAPOT(set)                                                                   \
    std::optional<PatchSet> set = load_teapot();                                                   \
    if (!set) GTEST_SKIP() << kTeapotPath << " is not here"

// ---- mesh checks ----------------------------------------------------------------------------

// Every normal finite (no NaN) and of unit length; every position finite.
::testing::AssertionResult normals_finite_and_unit(const Mesh& mesh) {
    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
        const Vertex& v = mesh.vertices[i];
        const glm::vec3 n = v.normal;
        if (!std::isfinite(n.x) || !std::isfinite(n.y) || !std::isfinite(n.z))
            return ::testing::AssertionFailure() << "vertex " << i << " normal is not finite";
        if (!std::isfinite(v.position.x) || !std::isfinite(v.position.y) ||
            !std::isfinite(v.position.z))
            return ::testing::AssertionFailure() << "vertex " << i << " position is not finite";
        const float length = glm::length(n);
        if (!(std::fabs(length - 1.0f) < 1e-5f))
            return ::testing::AssertionFailure() << "vertex " << i << " normal length " << length;
    }
    return ::testing::AssertionSuccess();
}

// The geometric normal of every triangle agrees with the normal of each of its corners
// (counter-clockwise seen from the side the normals face).
//
// With `curved`, for a tessellated curved surface: each triangle is held to the mean of its
// corners' normals, and slivers (area below 1e-3 of the longest edge squared) are left out: at a
// collapsed row of control points the samples of one point differ in their last bits, and the
// slivers between them have no meaningful direction.
::testing::AssertionResult winding_agrees_with_normals(const Mesh& mesh, bool curved = false) {
    size_t checked = 0;
    for (size_t t = 0; t < mesh.indices.size() / 3; ++t) {
        const glm::vec3 f = face_normal(mesh, t);
        const float longest = std::max({glm::length(corner(mesh, t, 1) - corner(mesh, t, 0)),
                                        glm::length(corner(mesh, t, 2) - corner(mesh, t, 1)),
                                        glm::length(corner(mesh, t, 0) - corner(mesh, t, 2))});
        if (curved && !(glm::length(f) > 1e-3f * longest * longest)) continue;
        ++checked;
        const glm::vec3 n = glm::normalize(f);
        glm::vec3 mean(0.0f);
        for (int k = 0; k < 3; ++k)
            mean += mesh.vertices[mesh.indices[t * 3 + k]].normal;
        for (int k = 0; k < 3; ++k) {
            const glm::vec3 vn = curved ? mean : mesh.vertices[mesh.indices[t * 3 + k]].normal;
            if (!(glm::dot(n, vn) > 0.0f))
                return ::testing::AssertionFailure()
                       << "triangle " << t << " corner " << k << ": face normal (" << n.x << ", "
                       << n.y << ", " << n.z << ") against vertex normal (" << vn.x << ", " << vn.y
                       << ", " << vn.z << ")";
        }
    }
    if (checked < mesh.indices.size() / 6)
        return ::testing::AssertionFailure() << "only " << checked << " triangles checked";
    return ::testing::AssertionSuccess();
}

Bounds bounds_of(const Mesh& mesh) {
    Bounds b{mesh.vertices.at(0).position, mesh.vertices.at(0).position};
    for (const Vertex& v : mesh.vertices) {
        b.min = glm::min(b.min, v.position);
        b.max = glm::max(b.max, v.position);
    }
    return b;
}

void expect_bounds(const Mesh& mesh, glm::vec3 min, glm::vec3 max, float tolerance = 1e-5f) {
    const Bounds b = bounds_of(mesh);
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(b.min[k], min[k], tolerance) << "axis " << k;
        EXPECT_NEAR(b.max[k], max[k], tolerance) << "axis " << k;
    }
}

// ---- parsing --------------------------------------------------------------------------------

TEST(PatchParse, FormatExample) {
    ParseOutcome parsed = parse(kExample);
    ASSERT_TRUE(parsed.set) << parsed.line << ": " << parsed.error;
    const PatchSet& set = *parsed.set;
    ASSERT_EQ(set.patches.size(), 2u);
    ASSERT_EQ(set.points.size(), 28u);
    const std::array<uint32_t, 16> first = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15};
    const std::array<uint32_t, 16> second = {3,  16, 17, 18, 7,  19, 20, 21,
                                             11, 22, 23, 24, 15, 25, 26, 27};
    EXPECT_EQ(set.patches[0], first);
    EXPECT_EQ(set.patches[1], second);
    EXPECT_EQ(set.points[0], glm::vec3(1.4f, 0.0f, 2.4f));
    EXPECT_EQ(set.points[1], glm::vec3(1.4f, -0.784f, 2.4f));
    EXPECT_EQ(set.points[4], glm::vec3(1.3375f, 0.0f, 2.53125f));
    EXPECT_EQ(set.points[26], glm::vec3(-1.5f, -0.84f, 2.4f));
    EXPECT_EQ(set.points[27], glm::vec3(-1.5f, 0.0f, 2.4f));
}

TEST(PatchParse, TheStatementsPrintedExampleLacksAPoint) {
    // As printed: 28 announced, 27 given. The error is at the last line, where the file ends.
    std::string printed = kExample;
    printed.erase(printed.rfind("-1.5, 0, 2.4"));
    ParseOutcome parsed = parse(printed);
    EXPECT_FALSE(parsed.set);
    EXPECT_EQ(parsed.line, 31);
    EXPECT_NE(parsed.error.find("ends"), std::string::npos) << parsed.error;
}

TEST(PatchParse, TabsCrlfBlankLinesAndNoFinalNewline) {
    const PatchSet reference = parse(kExample).set.value();
    std::string text = replace_all(kExample, ", ", ",\t");    // commas followed by tabs
    text = replace_all(text, "\n", "\r\n");                   // CRLF
    text = replace_all(text, "28\r\n", "\r\n  \t\r\n28\r\n"); // blank lines, one of blanks
    text = "\r\n" + text;                                     // a blank first line
    text.erase(text.size() - 2);                              // no final newline
    ParseOutcome parsed = parse(text);
    ASSERT_TRUE(parsed.set) << parsed.line << ": " << parsed.error;
    EXPECT_TRUE(same_set(*parsed.set, reference));

    // Tabs alone, or spaces alone, separate as well as commas do.
    ParseOutcome tabs = parse(replace_all(kExample, ", ", "\t"));
    ASSERT_TRUE(tabs.set) << tabs.line << ": " << tabs.error;
    EXPECT_TRUE(same_set(*tabs.set, reference));
    ParseOutcome spaces = parse(replace_all(kExample, ", ", "  "));
    ASSERT_TRUE(spaces.set) << spaces.line << ": " << spaces.error;
    EXPECT_TRUE(same_set(*spaces.set, reference));
    // A final newline missing from plain LF text.
    ParseOutcome no_newline = parse(std::string(kExample, std::string(kExample).size() - 1));
    ASSERT_TRUE(no_newline.set) << no_newline.line << ": " << no_newline.error;
    EXPECT_TRUE(same_set(*no_newline.set, reference));
}

TEST(PatchParse, RepeatedIndicesAreKept) {
    // A patch may name one control point many times (the teapot's lid and bottom do).
    ParseOutcome parsed = parse("1\n"
                                "0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 0, 1, 2, 0\n"
                                "3\n"
                                "0, 0, 0\n"
                                "1, 0, 0\n"
                                "0, 1, 0\n");
    ASSERT_TRUE(parsed.set) << parsed.line << ": " << parsed.error;
    const std::array<uint32_t, 16> expected = {0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 0, 1, 2, 0};
    EXPECT_EQ(parsed.set->patches.at(0), expected);
    EXPECT_EQ(parsed.set->points.size(), 3u);
}

struct ParseErrorCase {
    const char* what;
    std::string text;
    int line;
};

TEST(PatchParseError, ReportsTheOneBasedLine) {
    const std::string indices = "0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15\n";
    std::string points = "16\n";
    for (int i = 0; i < 16; ++i)
        points += std::to_string(i) + ", 0, 0\n";
    // Line numbers: the count is line 1, the patch line 2, the point count line 3, point k on
    // line 4 + k.
    const std::vector<ParseErrorCase> cases = {
        {"a count that is a word", "two\n" + indices + points, 1},
        {"a negative count", "-1\n" + indices + points, 1},
        {"a fractional count", "1.5\n" + indices + points, 1},
        {"two numbers for the count", "1 2\n" + indices + points, 1},
        {"15 indices", "1\n0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14\n" + points, 2},
        {"17 indices", "1\n0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 0\n" + points, 2},
        {"a word among the indices",
         "1\n0, 1, 2, 3, 4, 5, x, 7, 8, 9, 10, 11, 12, 13, 14, 15\n" + points, 2},
        {"a point with 2 coordinates", "1\n" + indices + replace_all(points, "5, 0, 0\n", "5, 0\n"),
         9},
        {"a point with 4 coordinates",
         "1\n" + indices + replace_all(points, "15, 0, 0\n", "15, 0, 0, 0\n"), 19},
        {"an index out of range",
         "1\n0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 16\n" + points, 2},
        {"trailing text", "1\n" + indices + points + "extra\n", 20},
        {"a trailing number", "1\n" + indices + points + "1, 2, 3\n", 20},
        {"too few points", "1\n" + indices + replace_all(points, "15, 0, 0\n", ""), 18},
        {"a bad point count", "1\n" + indices + "many\n", 3},
        {"the index of the second patch out of range",
         "2\n" + indices + "0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 99\n" + points, 3},
        // Blank lines count: the bad line is the fourth of the file.
        {"15 indices after blank lines",
         "1\n\n  \n0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14\n" + points, 4},
        {"a 2-coordinate point after CRLF lines",
         replace_all("1\n" + indices + replace_all(points, "5, 0, 0\n", "5, 0\n"), "\n", "\r\n"),
         9},
    };
    for (const ParseErrorCase& c : cases) {
        ParseOutcome parsed = parse(c.text);
        EXPECT_FALSE(parsed.set) << c.what << " parsed";
        EXPECT_EQ(parsed.line, c.line) << c.what << ": " << parsed.error;
        EXPECT_FALSE(parsed.error.empty()) << c.what;
    }
    // The base text itself is fine, so each case fails for its own reason.
    ParseOutcome good = parse("1\n" + indices + points);
    EXPECT_TRUE(good.set) << good.line << ": " << good.error;
}

TEST(PatchParseError, MessagesSayWhatIsWrong) {
    EXPECT_NE(parse("x\n").error.find("number of patches"), std::string::npos);
    EXPECT_NE(parse("1\n0 1 2\n").error.find("16"), std::string::npos);
    ParseOutcome out_of_range = parse("1\n0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 7\n1\n0 0 0\n");
    EXPECT_NE(out_of_range.error.find("7"), std::string::npos) << out_of_range.error;
    EXPECT_EQ(out_of_range.line, 2);
    EXPECT_NE(parse("1\n0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0\n1\n0 0\n").error.find("3 coordinates"),
              std::string::npos);
}

// Runs `parse` of `text` in a child whose address space may grow by only `budget` bytes, and
// returns the child's error message, or "" when it ran out of memory or crashed.
std::string parse_error_within(const std::string& text, size_t budget) {
    int pipe_fds[2];
    if (pipe(pipe_fds) != 0) return "";
    const pid_t child = fork();
    if (child == 0) {
        close(pipe_fds[0]);
        long pages = 0;
        if (FILE* statm = std::fopen("/proc/self/statm", "r")) {
            if (std::fscanf(statm, "%ld", &pages) != 1) pages = 0;
            std::fclose(statm);
        }
        const rlim_t limit = rlim_t(pages) * rlim_t(sysconf(_SC_PAGESIZE)) + budget;
        const rlimit address_space{limit, limit};
        setrlimit(RLIMIT_AS, &address_space);
        std::string error;
        try {
            error = parse(text).error;
        } catch (...) { // std::bad_alloc: never back into the test runner from the child
            _exit(1);
        }
        if (write(pipe_fds[1], error.data(), error.size()) < 0) _exit(1);
        _exit(0);
    }
    close(pipe_fds[1]);
    std::string error;
    char buffer[256];
    for (ssize_t n; (n = read(pipe_fds[0], buffer, sizeof buffer)) > 0;)
        error.append(buffer, size_t(n));
    close(pipe_fds[0]);
    int status = 0;
    waitpid(child, &status, 0);
    return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? error : "";
}

TEST(PatchParseError, CountsFarPastTheFileAllocateNothingFirst) {
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "AddressSanitizer's shadow memory rules out an address-space limit";
#endif
    // A few lines claiming 2^20 patches, or 2^24 control points, must not size the arrays by
    // the count before the file is found short: within 32 MB of address space they fail with
    // their messages.
    const std::string indices = "0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0\n";
    EXPECT_EQ(parse_error_within("1048576\n" + indices, 32 << 20),
              "the file ends before every patch is given");
    EXPECT_EQ(parse_error_within("1\n" + indices + "16777216\n0, 0, 0\n", 32 << 20),
              "the file ends before every control point is given");
}

// ---- tessellation ---------------------------------------------------------------------------

// A flat patch in the XY plane, a 3×3 grid of unit cells; u runs down the rows (i), v along
// them (j). `swap` puts u along X instead of Y, which mirrors the patch.
PatchSet flat_patch(bool swap) {
    PatchSet set;
    std::array<uint32_t, 16> indices;
    for (uint32_t i = 0; i < 4; ++i)
        for (uint32_t j = 0; j < 4; ++j) {
            indices[i * 4 + j] = i * 4 + j;
            const float a = static_cast<float>(i), b = static_cast<float>(j);
            set.points.push_back(swap ? glm::vec3(a, b, 0.0f) : glm::vec3(b, a, 0.0f));
        }
    set.patches.push_back(indices);
    return set;
}

void expect_counts(const PatchSet& set, int t) {
    const Mesh mesh = tessellate_patches(set, t);
    const uint64_t patches = set.patches.size();
    const uint64_t tt = static_cast<uint64_t>(t) * static_cast<uint64_t>(t);
    EXPECT_EQ(mesh.indices.size(), 3 * patches * 2 * tt) << "tessellation " << t;
    EXPECT_EQ(patch_triangle_count(set, t), patches * 2 * tt) << "tessellation " << t;
    EXPECT_LE(mesh.vertices.size(), patches * (t + 1) * (t + 1)) << "tessellation " << t;
    EXPECT_GT(mesh.vertices.size(), 0u);
    EXPECT_TRUE(indices_valid(mesh)) << "tessellation " << t;
    EXPECT_TRUE(normals_finite_and_unit(mesh)) << "tessellation " << t;
}

TEST(PatchTessellate, CountsAndNormalsOnTheExample) {
    const PatchSet set = parse(kExample).set.value();
    for (int t : {1, 2, 3, 4, 7, 10})
        expect_counts(set, t);
}

TEST(PatchTessellate, TeapotCountsAndFiniteUnitNormals) {
    SKIP_WITHOUT_TEAPOT(teapot);
    ASSERT_EQ(teapot->patches.size(), 32u);
    for (int t : {1, 2, 5, 10, 16})
        expect_counts(*teapot, t);
}

TEST(PatchTessellate, TeapotDegeneratePatchesHaveUnitNormals) {
    SKIP_WITHOUT_TEAPOT(teapot);
    // Each degenerate patch alone (a row of one repeated control point: lid top, bottom).
    int degenerate = 0;
    for (const auto& indices : teapot->patches) {
        const bool collapsed_row =
            indices[0] == indices[1] && indices[1] == indices[2] && indices[2] == indices[3];
        if (!collapsed_row) continue;
        ++degenerate;
        PatchSet one{{indices}, teapot->points};
        for (int t : {1, 3, 10}) {
            const Mesh mesh = tessellate_patches(one, t);
            EXPECT_TRUE(normals_finite_and_unit(mesh)) << "tessellation " << t;
            EXPECT_TRUE(winding_agrees_with_normals(mesh, true)) << "tessellation " << t;
        }
    }
    EXPECT_EQ(degenerate, 8) << "the teapot's lid and bottom have 4 degenerate patches each";
}

TEST(PatchTessellate, TeapotCollapsedRowNormalsFollowTheSurface) {
    SKIP_WITHOUT_TEAPOT(teapot);
    // Where a row of control points collapses to one point (the lid's top, the bottom's centre,
    // both on the teapot's Z axis), the surface is still smooth: its normal there is the limit
    // of the normals around it, along the axis, and close to those of the next row of samples.
    const int t = 10;
    const float step = 1.0f / static_cast<float>(t);
    const float next_row_uv = 1.0f - 1.0f * step; // UV y of the samples at u = 1/t
    for (size_t k = 0; k < teapot->patches.size(); ++k) {
        const auto& idx = teapot->patches[k];
        if (!(idx[0] == idx[1] && idx[1] == idx[2] && idx[2] == idx[3])) continue;
        const Mesh mesh = tessellate_patches(PatchSet{{idx}, teapot->points}, t);
        int compared = 0, sideways = 0;
        std::string first;
        for (const Vertex& pole : mesh.vertices) {
            if (pole.uv.y != 1.0f) continue; // u = 0: the collapsed row
            for (const Vertex& next : mesh.vertices) {
                if (next.uv.x != pole.uv.x || next.uv.y != next_row_uv) continue;
                ++compared;
                if (std::fabs(pole.normal.z) > 0.99f && glm::dot(pole.normal, next.normal) > 0.9f)
                    continue;
                if (sideways++ == 0)
                    first = "at v = " + std::to_string(pole.uv.x) + " the normal is (" +
                            std::to_string(pole.normal.x) + ", " + std::to_string(pole.normal.y) +
                            ", " + std::to_string(pole.normal.z) + "), the next row's (" +
                            std::to_string(next.normal.x) + ", " + std::to_string(next.normal.y) +
                            ", " + std::to_string(next.normal.z) + ")";
            }
        }
        EXPECT_EQ(sideways, 0) << "patch " << k << " (collapsed to (" << teapot->points[idx[0]].x
                               << ", " << teapot->points[idx[0]].y << ", "
                               << teapot->points[idx[0]].z << ")): " << sideways << " of " << t + 1
                               << " normals there are off the axis; first " << first;
        EXPECT_EQ(compared, t + 1) << "patch " << k;
    }
}

TEST(PatchTessellate, TeapotWindingAgreesWithNormals) {
    SKIP_WITHOUT_TEAPOT(teapot);
    for (int t : {10, 16})
        EXPECT_TRUE(winding_agrees_with_normals(tessellate_patches(*teapot, t), true))
            << "tessellation " << t;
}

TEST(PatchTessellate, FlatPatchNormalsAndWinding) {
    for (bool swap : {false, true}) {
        const Mesh mesh = tessellate_patches(flat_patch(swap), 4);
        ASSERT_EQ(mesh.indices.size(), 3u * 2 * 16);
        EXPECT_EQ(mesh.vertices.size(), 25u);
        // One consistent side: all +Z or all −Z, and which one follows the orientation.
        const float side = mesh.vertices[0].normal.z;
        EXPECT_EQ(std::fabs(side), 1.0f);
        for (const Vertex& v : mesh.vertices) {
            EXPECT_EQ(v.normal, glm::vec3(0.0f, 0.0f, side)) << "swap " << swap;
            EXPECT_EQ(v.position.z, 0.0f);
        }
        // ∂B/∂v × ∂B/∂u: v along +X and u along +Y give +Z; the mirror gives −Z.
        EXPECT_EQ(side, swap ? -1.0f : 1.0f);
        // Every triangle is counter-clockwise seen from where the normals point.
        for (size_t t = 0; t < mesh.indices.size() / 3; ++t) {
            const glm::vec3 f = face_normal(mesh, t);
            EXPECT_GT(f.z * side, 0.0f) << "triangle " << t << " swap " << swap;
            EXPECT_EQ(f.x, 0.0f);
            EXPECT_EQ(f.y, 0.0f);
        }
        EXPECT_TRUE(winding_agrees_with_normals(mesh));
        EXPECT_TRUE(uvs_in_unit_square(mesh));
        expect_bounds(mesh, {0, 0, 0}, {3, 3, 0}, 0.0f);
    }
}

TEST(PatchTessellate, FlatPatchIsTheBilinearGrid) {
    // Control points evenly spaced make B(u, v) = (3v, 3u, 0): the samples lie on a regular grid.
    const Mesh mesh = tessellate_patches(flat_patch(false), 3);
    std::set<Position> expected, got;
    for (int a = 0; a <= 3; ++a)
        for (int b = 0; b <= 3; ++b)
            expected.insert({float(b), float(a), 0.0f});
    for (const Vertex& v : mesh.vertices) {
        got.insert({std::round(v.position.x * 1e4f) / 1e4f, std::round(v.position.y * 1e4f) / 1e4f,
                    v.position.z});
        // UV is (v, 1 - u): x grows with v, y falls with u.
        EXPECT_NEAR(v.uv.x, v.position.x / 3.0f, 1e-6f);
        EXPECT_NEAR(v.uv.y, 1.0f - v.position.y / 3.0f, 1e-6f);
    }
    EXPECT_EQ(got, expected);
}

// ---- crack-free shared edges ----------------------------------------------------------------

// The border of patch `patch`: which row or column of its control points, the points' positions
// in the order the patch runs them, and the tessellated samples along it in the same order.
struct Border {
    int patch = 0;
    const char* side = "";
    std::array<Position, 4> control;
    std::vector<glm::vec3> samples;
    bool degenerate() const {
        return control[0] == control[1] && control[1] == control[2] && control[2] == control[3];
    }
};

// Tessellates each patch alone and finds its four borders' samples through their UVs, which
// are (v, 1 − u) with the borders exactly 0 or 1.
std::vector<Border> patch_borders(const PatchSet& set, int t) {
    std::vector<Border> borders;
    for (size_t k = 0; k < set.patches.size(); ++k) {
        const auto& idx = set.patches[k];
        const Mesh mesh = tessellate_patches(PatchSet{{idx}, set.points}, t);
        auto point = [&](int i, int j) { return key_of(set.points[idx[i * 4 + j]]); };
        struct Side {
            const char* name;
            bool on_u;      // the border runs along v at fixed u
            float fixed_uv; // the UV component that is constant on it
        };
        for (const Side side : {Side{"u=0", true, 1.0f}, Side{"u=1", true, 0.0f},
                                Side{"v=0", false, 0.0f}, Side{"v=1", false, 1.0f}}) {
            Border b;
            b.patch = static_cast<int>(k);
            b.side = side.name;
            for (int n = 0; n < 4; ++n) {
                const bool first = side.fixed_uv == (side.on_u ? 1.0f : 0.0f);
                const int edge = first ? 0 : 3;
                b.control[n] = side.on_u ? point(edge, n) : point(n, edge);
            }
            // (parameter along the border, position)
            std::vector<std::pair<float, glm::vec3>> found;
            for (const Vertex& v : mesh.vertices) {
                if (side.on_u && v.uv.y == side.fixed_uv) found.push_back({v.uv.x, v.position});
                if (!side.on_u && v.uv.x == side.fixed_uv)
                    found.push_back({1.0f - v.uv.y, v.position});
            }
            std::sort(found.begin(), found.end(),
                      [](const auto& x, const auto& y) { return x.first < y.first; });
            for (const auto& f : found)
                b.samples.push_back(f.second);
            borders.push_back(b);
        }
    }
    return borders;
}

TEST(PatchCrackFree, SharedTeapotBordersAreBitIdentical) {
    SKIP_WITHOUT_TEAPOT(teapot);
    for (int t : {3, 10}) {
        const std::vector<Border> borders = patch_borders(*teapot, t);
        int same = 0, reversed = 0;
        for (size_t a = 0; a < borders.size(); ++a) {
            const Border& A = borders[a];
            ASSERT_EQ(A.samples.size(), size_t(t + 1)) << "patch " << A.patch << " " << A.side;
            if (A.degenerate()) continue;
            for (size_t b = a + 1; b < borders.size(); ++b) {
                const Border& B = borders[b];
                if (B.patch == A.patch) continue;
                std::array<Position, 4> flipped = B.control;
                std::reverse(flipped.begin(), flipped.end());
                const bool forwards = B.control == A.control, backwards = flipped == A.control;
                if (!forwards && !backwards) continue;
                (forwards ? same : reversed)++;
                int differ = 0;
                for (int n = 0; n <= t; ++n) {
                    const glm::vec3 p = A.samples[n];
                    const glm::vec3 q = B.samples[forwards ? n : t - n];
                    if (key_of(p) == key_of(q) || differ++ > 0) continue;
                    ADD_FAILURE() << "tessellation " << t << ": patch " << A.patch << " " << A.side
                                  << " sample " << n << " (" << p.x << ", " << p.y << ", " << p.z
                                  << ") differs from patch " << B.patch << " " << B.side
                                  << (forwards ? "" : " (run the other way)") << " by ("
                                  << q.x - p.x << ", " << q.y - p.y << ", " << q.z - p.z << ")";
                }
                EXPECT_EQ(differ, 0) << "tessellation " << t << ": " << differ << " of " << t + 1
                                     << " samples differ between patch " << A.patch << " " << A.side
                                     << " and patch " << B.patch << " " << B.side;
            }
        }
        // The teapot's 32 patches share 48 borders in the same direction and 4 (body against
        // bottom) run the opposite way.
        EXPECT_EQ(same, 48) << "tessellation " << t;
        EXPECT_EQ(reversed, 4) << "tessellation " << t;
    }
}

TEST(PatchCrackFree, WeldedTeapotIsOpenOnlyWhereTheTeapotIs) {
    SKIP_WITHOUT_TEAPOT(teapot);
    // The points that whole rows of control points collapse to (the lid's top, the bottom's
    // centre): the samples there may differ in their last bits and meet in slivers.
    std::vector<glm::vec3> poles;
    for (const auto& idx : teapot->patches)
        if (idx[0] == idx[1] && idx[1] == idx[2] && idx[2] == idx[3])
            poles.push_back(teapot->points[idx[0]]);
    auto near_pole = [&](const Position& p) {
        return std::any_of(poles.begin(), poles.end(), [&](glm::vec3 q) {
            return glm::length(glm::vec3(p[0], p[1], p[2]) - q) < 1e-5f;
        });
    };
    for (int t : {8, 10}) {
        SCOPED_TRACE("tessellation " + std::to_string(t));
        // The borders no other patch shares: the rim's top, the lid's edge, the ends of the
        // handle and the spout.
        const std::vector<Border> borders = patch_borders(*teapot, t);
        std::set<Position> open_samples;
        int open = 0;
        for (const Border& A : borders) {
            if (A.degenerate()) continue;
            bool shared = false;
            for (const Border& B : borders) {
                if (B.patch == A.patch) continue;
                std::array<Position, 4> flipped = B.control;
                std::reverse(flipped.begin(), flipped.end());
                shared = shared || B.control == A.control || flipped == A.control;
            }
            if (shared) continue;
            ++open;
            for (const glm::vec3& p : A.samples)
                open_samples.insert(key_of(p));
        }
        EXPECT_EQ(open, 16);

        const Mesh mesh = tessellate_patches(*teapot, t);
        const std::vector<uint32_t> welded = weld(mesh);
        std::map<Position, uint32_t> ids;
        std::vector<Position> position_of;
        for (const Vertex& v : mesh.vertices)
            if (ids.insert({key_of(v.position), static_cast<uint32_t>(ids.size())}).second)
                position_of.push_back(key_of(v.position));
        std::map<std::pair<uint32_t, uint32_t>, int> edges;
        for (size_t k = 0; k + 2 < welded.size(); k += 3) {
            const uint32_t c[3] = {welded[k], welded[k + 1], welded[k + 2]};
            if (c[0] == c[1] || c[1] == c[2] || c[0] == c[2]) continue; // collapsed to an edge
            for (int e = 0; e < 3; ++e)
                ++edges[std::minmax(c[e], c[(e + 1) % 3])];
        }
        int boundary = 0, stray = 0;
        for (const auto& [edge, count] : edges) {
            const Position& p = position_of[edge.first];
            const Position& q = position_of[edge.second];
            if (count > 2 && !(near_pole(p) && near_pole(q)))
                ADD_FAILURE() << "an edge shared by " << count << " triangles, from (" << p[0]
                              << ", " << p[1] << ", " << p[2] << ")";
            if (count != 1) continue;
            ++boundary;
            const bool on_open = open_samples.count(p) && open_samples.count(q);
            if (!on_open && ++stray <= 5)
                ADD_FAILURE() << "a crack: the boundary edge from (" << p[0] << ", " << p[1] << ", "
                              << p[2] << ") to (" << q[0] << ", " << q[1] << ", " << q[2]
                              << ") is on no open border of the teapot";
        }
        EXPECT_EQ(stray, 0);
        EXPECT_EQ(boundary, 16 * t) << "the open borders have " << 16 * t << " edges";
    }
}

// ---- parse_primitive -----------------------------------------------------------------------

TEST(PatchPrimitive, PatchAndBezierReadTheFile) {
    const std::string path = tmp_path("patch_example.patch");
    write_text(path, kExample);
    const PatchSet reference = parse(kExample).set.value();
    std::string keys[2];
    for (int k = 0; k < 2; ++k) {
        const std::string name = k == 0 ? "patch" : "bezier";
        Result<PrimitiveSpec> spec = parse_primitive(name, {path, "10"});
        ASSERT_TRUE(spec) << name << ": " << spec.error().what;
        EXPECT_EQ(spec->kind, PrimitiveKind::Patch);
        EXPECT_EQ(spec->file, path);
        EXPECT_EQ(spec->params, std::vector<double>{10.0});
        EXPECT_TRUE(same_set(spec->patches, reference));
        EXPECT_EQ(primitive_triangle_count(*spec), 2u * 2 * 100);
        const Mesh mesh = tessellate(*spec);
        EXPECT_EQ(mesh.indices.size(), 3u * 2 * 2 * 100);
        const Mesh direct = tessellate_patches(reference, 10);
        EXPECT_EQ(mesh.indices, direct.indices);
        EXPECT_EQ(mesh.vertices.size(), direct.vertices.size());
        keys[k] = primitive_key(*spec);
    }
    // The two spellings are one shape.
    EXPECT_EQ(keys[0], keys[1]);
    EXPECT_EQ(primitive_parameters("patch"), (std::vector<std::string>{"file", "tessellation"}));
    EXPECT_EQ(primitive_parameters("bezier"), primitive_parameters("patch"));
}

TEST(PatchPrimitive, Errors) {
    const std::string good = tmp_path("patch_good.patch");
    write_text(good, kExample);
    const std::string bad = tmp_path("patch_bad.patch");
    write_text(bad, "1\n0 1 2\n");
    // The message of a parse that must fail ("" if it did not).
    auto error_of = [](const std::string& name, const std::vector<std::string>& args) {
        Result<PrimitiveSpec> spec = parse_primitive(name, args);
        EXPECT_FALSE(spec) << name << " parsed";
        return spec ? std::string() : spec.error().what;
    };
    std::string error = error_of("patch", {tmp_path("patch_missing.patch"), "10"});
    EXPECT_NE(error.find("patch_missing.patch"), std::string::npos) << error;
    error = error_of("bezier", {bad, "10"});
    EXPECT_NE(error.find(bad + ":2:"), std::string::npos) << error;
    error = error_of("patch", {good, "0"});
    EXPECT_NE(error.find("tessellation"), std::string::npos) << error;
    error = error_of("patch", {good, "2.5"});
    EXPECT_NE(error.find("tessellation"), std::string::npos) << error;
    EXPECT_FALSE(error_of("patch", {good}).empty());
}

// ---- the generator binary -------------------------------------------------------------------

std::optional<Mesh> run_generator(const std::string& args, const std::string& out) {
    std::remove(out.c_str());
    const test::CommandResult r = test::run(bin_path("generator") + " " + args + " " + out);
    EXPECT_EQ(r.status, 0) << args << ": " << r.output;
    if (r.status != 0) return std::nullopt;
    Result<Mesh> mesh = parse_3d(read_text(out));
    EXPECT_TRUE(mesh) << out << ":" << mesh.error().line << ": " << mesh.error().what;
    if (!mesh) return std::nullopt;
    return std::move(mesh).value();
}

TEST(PatchGenerator, PatchAndBezierWriteTheSameFile) {
    std::string patch_file = kTeapotPath;
    uint64_t patches = 32;
    if (!file_exists(patch_file)) {
        patch_file = tmp_path("patch_generator.patch");
        write_text(patch_file, kExample);
        patches = 2;
    }
    const std::string a = tmp_path("patch_generator_patch.3d");
    const std::string b = tmp_path("patch_generator_bezier.3d");
    std::optional<Mesh> from_patch = run_generator("patch " + patch_file + " 10", a);
    std::optional<Mesh> from_bezier = run_generator("bezier " + patch_file + " 10", b);
    ASSERT_TRUE(from_patch && from_bezier);
    EXPECT_FALSE(read_text(a).empty());
    EXPECT_EQ(read_text(a), read_text(b));
    EXPECT_EQ(from_patch->indices.size(), 3 * patches * 2 * 100);
    EXPECT_LE(from_patch->vertices.size(), patches * 121);
    EXPECT_TRUE(normals_finite_and_unit(*from_patch));
}

TEST(PatchGenerator, BadPatchFileFailsWithTheLine) {
    const std::string bad = tmp_path("patch_generator_bad.patch");
    write_text(bad, "1\n0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14\n");
    const std::string out = tmp_path("patch_generator_bad.3d");
    std::remove(out.c_str());
    const test::CommandResult r = test::run(bin_path("generator") + " patch " + bad + " 4 " + out);
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.output.find(":2:"), std::string::npos) << r.output;
    EXPECT_FALSE(file_exists(out));
}

// ---- torus, cylinder, ring, disc ------------------------------------------------------------

TEST(PatchGeneratorTorus, CountsBoundsNormalsUvs) {
    const std::vector<std::tuple<float, float, int, int>> params = {
        {1.0f, 0.25f, 8, 8}, {2.0f, 0.5f, 16, 12}, {3.0f, 1.0f, 4, 4}, {1.0f, 0.5f, 3, 3}};
    for (const auto& [R, r, slices, stacks] : params) {
        const Mesh mesh = make_torus(R, r, slices, stacks);
        SCOPED_TRACE("torus " + std::to_string(R) + " " + std::to_string(r) + " " +
                     std::to_string(slices) + " " + std::to_string(stacks));
        EXPECT_EQ(mesh.vertices.size(), size_t(slices + 1) * (stacks + 1));
        EXPECT_EQ(mesh.indices.size(), 3u * 2 * slices * stacks);
        EXPECT_TRUE(indices_valid(mesh));
        EXPECT_TRUE(normals_finite_and_unit(mesh));
        EXPECT_TRUE(uvs_in_unit_square(mesh));
        EXPECT_TRUE(watertight(mesh));
        EXPECT_TRUE(winding_agrees_with_normals(mesh));
        for (const Vertex& v : mesh.vertices) {
            // On the tube: r from the centre circle, the normal pointing away from it.
            const glm::vec2 flat(v.position.x, v.position.z);
            const float along = glm::length(flat);
            const glm::vec3 centre(v.position.x * R / along, 0.0f, v.position.z * R / along);
            EXPECT_NEAR(glm::length(v.position - centre), r, 1e-5f);
            EXPECT_NEAR(glm::dot(v.normal, (v.position - centre) / r), 1.0f, 1e-5f);
        }
        const Bounds b = bounds_of(mesh);
        if (stacks % 4 == 0) {
            EXPECT_NEAR(b.max.y, r, 1e-5f);
        }
        EXPECT_LE(b.max.y, r + 1e-6f);
        EXPECT_GE(b.min.y, -r - 1e-6f);
        EXPECT_LE(b.max.x, R + r + 1e-5f);
        EXPECT_LE(b.max.z, R + r + 1e-5f);
        EXPECT_NEAR(b.max.z, R + r, 1e-5f); // slice 0 on the outer equator is at +Z
    }
    // A torus with divisible counts reaches every extreme.
    expect_bounds(make_torus(2.0f, 0.5f, 8, 8), {-2.5f, -0.5f, -2.5f}, {2.5f, 0.5f, 2.5f});
}

TEST(PatchGeneratorCylinder, CountsBoundsNormalsUvs) {
    const std::vector<std::tuple<float, float, int, int>> params = {
        {1.0f, 2.0f, 8, 1}, {0.5f, 3.0f, 12, 4}, {2.0f, 1.0f, 3, 2}};
    for (const auto& [radius, height, slices, stacks] : params) {
        SCOPED_TRACE("cylinder " + std::to_string(radius) + " " + std::to_string(height) + " " +
                     std::to_string(slices) + " " + std::to_string(stacks));
        const Mesh mesh = make_cylinder(radius, height, slices, stacks);
        EXPECT_EQ(mesh.vertices.size(), size_t(2 + 2 * slices + (slices + 1) * (stacks + 1)));
        EXPECT_EQ(mesh.indices.size(), 3u * 2 * slices * (stacks + 1));
        EXPECT_TRUE(indices_valid(mesh));
        EXPECT_TRUE(normals_finite_and_unit(mesh));
        EXPECT_TRUE(uvs_in_unit_square(mesh));
        EXPECT_TRUE(watertight(mesh));
        EXPECT_TRUE(winding_agrees_with_normals(mesh));
        const Bounds b = bounds_of(mesh);
        EXPECT_FLOAT_EQ(b.min.y, -0.5f * height);
        EXPECT_FLOAT_EQ(b.max.y, 0.5f * height);
        int up = 0, down = 0;
        for (const Vertex& v : mesh.vertices) {
            EXPECT_LE(glm::length(glm::vec2(v.position.x, v.position.z)), radius + 1e-5f);
            // Side normals horizontal and outward; caps ±Y at their own height.
            if (v.normal.y == 0.0f) {
                EXPECT_NEAR(glm::length(glm::vec2(v.position.x, v.position.z)), radius, 1e-5f);
                EXPECT_NEAR(glm::dot(v.normal, v.position / radius), 1.0f, 1e-5f);
            } else {
                EXPECT_EQ(std::fabs(v.normal.y), 1.0f);
                EXPECT_FLOAT_EQ(v.position.y, 0.5f * height * v.normal.y);
                (v.normal.y > 0 ? up : down)++;
            }
        }
        EXPECT_EQ(up, slices + 1);
        EXPECT_EQ(down, slices + 1);
    }
    expect_bounds(make_cylinder(1.0f, 2.0f, 8, 3), {-1, -1, -1}, {1, 1, 1});
}

void expect_two_sided_flat(const Mesh& mesh, float inner, float outer) {
    EXPECT_TRUE(indices_valid(mesh));
    EXPECT_TRUE(normals_finite_and_unit(mesh));
    EXPECT_TRUE(uvs_in_unit_square(mesh));
    int up = 0, down = 0;
    for (const Vertex& v : mesh.vertices) {
        EXPECT_EQ(v.position.y, 0.0f);
        EXPECT_EQ(std::fabs(v.normal.y), 1.0f) << "normals are ±Y";
        const float radius = glm::length(glm::vec2(v.position.x, v.position.z));
        EXPECT_GE(radius, inner - 1e-5f);
        EXPECT_LE(radius, outer + 1e-5f);
        // u runs across the ring from inner (0) to outer (1).
        if (outer > inner) {
            EXPECT_NEAR(v.uv.x, (radius - inner) / (outer - inner), 1e-5f);
        }
    }
    // Every triangle faces the way its corners' normals say: seen from above, the upper face is
    // counter-clockwise, seen from below the lower one is.
    for (size_t t = 0; t < mesh.indices.size() / 3; ++t) {
        const glm::vec3 f = face_normal(mesh, t);
        ASSERT_NE(f.y, 0.0f) << "triangle " << t << " is degenerate";
        const float side = f.y > 0 ? 1.0f : -1.0f;
        (side > 0 ? up : down)++;
        for (int k = 0; k < 3; ++k)
            EXPECT_EQ(mesh.vertices[mesh.indices[t * 3 + k]].normal.y, side) << "triangle " << t;
    }
    EXPECT_GT(up, 0) << "not visible from above";
    EXPECT_EQ(up, down) << "both faces have the same triangles";
    const Bounds b = bounds_of(mesh);
    EXPECT_NEAR(b.max.z, outer, 1e-5f) << "slice 0 points along +Z";
    EXPECT_GE(b.min.x, -outer - 1e-5f);
    EXPECT_LE(b.max.x, outer + 1e-5f);
    EXPECT_GE(b.min.z, -outer - 1e-5f);
}

TEST(PatchGeneratorRing, CountsAndTwoSided) {
    const std::vector<std::tuple<float, float, int>> params = {{0.5f, 1.0f, 8}, {1.5f, 3.0f, 32}};
    for (const auto& [inner, outer, slices] : params) {
        SCOPED_TRACE("ring " + std::to_string(inner) + " " + std::to_string(outer) + " " +
                     std::to_string(slices));
        const Mesh mesh = make_ring(inner, outer, slices);
        EXPECT_EQ(mesh.vertices.size(), size_t(4 * (slices + 1)));
        EXPECT_EQ(mesh.indices.size(), 3u * 4 * slices);
        expect_two_sided_flat(mesh, inner, outer);
        expect_bounds(mesh, {-outer, 0.0f, -outer}, {outer, 0.0f, outer});
        // No hole in the ring's surface: each face alone, welded, has only the two rims as
        // boundary (2·slices edges per face).
        Mesh upper;
        upper.vertices = mesh.vertices;
        for (size_t t = 0; t < mesh.indices.size() / 3; ++t)
            if (face_normal(mesh, t).y > 0)
                upper.indices.insert(upper.indices.end(), mesh.indices.begin() + 3 * t,
                                     mesh.indices.begin() + 3 * t + 3);
        std::map<std::pair<uint32_t, uint32_t>, int> edges;
        const std::vector<uint32_t> welded = weld(upper);
        for (size_t k = 0; k < welded.size(); k += 3)
            for (int e = 0; e < 3; ++e)
                ++edges[std::minmax(welded[k + e], welded[k + (e + 1) % 3])];
        int boundary = 0;
        for (const auto& edge : edges)
            boundary += edge.second == 1;
        EXPECT_EQ(boundary, 2 * slices);
    }
}

TEST(PatchGeneratorDisc, CountsAndTwoSided) {
    for (int slices : {3, 8, 20}) {
        const Mesh mesh = make_ring(0.0f, 2.0f, slices);
        EXPECT_EQ(mesh.indices.size(), 3u * 2 * slices);
        EXPECT_EQ(mesh.vertices.size(), size_t(4 * (slices + 1)));
        expect_two_sided_flat(mesh, 0.0f, 2.0f);
        if (slices % 4 == 0) expect_bounds(mesh, {-2.0f, 0.0f, -2.0f}, {2.0f, 0.0f, 2.0f});
    }
    // "disc radius slices" is make_ring(0, radius, slices).
    Result<PrimitiveSpec> spec = parse_primitive("disc", {"2", "8"});
    ASSERT_TRUE(spec) << spec.error().what;
    EXPECT_EQ(tessellate(*spec).indices, make_ring(0.0f, 2.0f, 8).indices);
    EXPECT_EQ(primitive_triangle_count(*spec), 16u);
}

struct GeneratorCase {
    std::string args;
    Mesh expected;
};

TEST(PatchGenerator, NewPrimitivesThroughTheBinary) {
    const std::vector<GeneratorCase> cases = {
        {"torus 2 0.5 16 8", make_torus(2.0f, 0.5f, 16, 8)},
        {"cylinder 1 3 10 2", make_cylinder(1.0f, 3.0f, 10, 2)},
        {"ring 1.5 3 24", make_ring(1.5f, 3.0f, 24)},
        {"disc 2 12", make_ring(0.0f, 2.0f, 12)},
    };
    for (const GeneratorCase& c : cases) {
        SCOPED_TRACE(c.args);
        const std::string out = tmp_path("patch_generator_" + c.args.substr(0, 4) + ".3d");
        std::optional<Mesh> mesh = run_generator(c.args, out);
        ASSERT_TRUE(mesh);
        EXPECT_EQ(mesh->vertices.size(), c.expected.vertices.size());
        EXPECT_EQ(mesh->indices.size(), c.expected.indices.size());
        EXPECT_TRUE(normals_finite_and_unit(*mesh));
        EXPECT_TRUE(uvs_in_unit_square(*mesh));
        EXPECT_TRUE(winding_agrees_with_normals(*mesh));
        const Bounds got = bounds_of(*mesh), want = bounds_of(c.expected);
        for (int k = 0; k < 3; ++k) {
            EXPECT_NEAR(got.min[k], want.min[k], 1e-5f);
            EXPECT_NEAR(got.max[k], want.max[k], 1e-5f);
        }
        if (c.args.rfind("torus", 0) == 0 || c.args.rfind("cylinder", 0) == 0) {
            EXPECT_TRUE(watertight(*mesh)) << "after the round trip through the .3d file";
        }
    }
    // Bad parameters name the parameter and exit non-zero.
    const test::CommandResult r =
        test::run(bin_path("generator") + " ring 3 1 24 " + tmp_path("patch_bad_ring.3d"));
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.output.find("outer"), std::string::npos) << r.output;
}

// ---- comments and annotations ---------------------------------------------------------------

// One flat patch over a 4×4 grid of points, written plainly; the annotated versions below must
// read the same.
std::string plain_grid_patch() {
    std::string text = "1\n0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15\n16\n";
    for (int i = 0; i < 16; ++i)
        text += std::to_string(i % 4) + ", " + std::to_string(i / 4) + ", 0\n";
    return text;
}

TEST(PatchParse, CommentsAndTrailingTextAreIgnored) {
    const PatchSet reference = parse(plain_grid_patch()).set.value();
    std::string annotated =
        "// a flat patch, written by hand\n"
        "# made for this test\n"
        "1 <- number of patches\n"
        "0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15 // the only patch\n"
        "   // the points\n"
        "16 # points\n";
    for (int i = 0; i < 16; ++i)
        annotated += std::to_string(i % 4) + ", " + std::to_string(i / 4) + ", 0" +
                     (i == 0   ? " <- control point 0"
                      : i == 5 ? "  // inside"
                               : "") +
                     "\n";
    annotated += "// end\n";
    ParseOutcome parsed = parse(annotated);
    ASSERT_TRUE(parsed.set) << parsed.line << ": " << parsed.error;
    EXPECT_TRUE(same_set(*parsed.set, reference));

    // Any words after a patch line's 16 indices, with or without a comment marker.
    for (const char* after : {" first patch", "\tpatch #0", " (rim) 1 2", "; lid", "x"}) {
        std::string text = plain_grid_patch();
        text.replace(text.find("15\n"), 3, std::string("15") + after + "\n");
        ParseOutcome with_words = parse(text);
        ASSERT_TRUE(with_words.set) << after << ": " << with_words.line << ": " << with_words.error;
        EXPECT_TRUE(same_set(*with_words.set, reference)) << after;
    }
    // CRLF comment lines.
    ParseOutcome crlf = parse(replace_all(annotated, "\n", "\r\n"));
    ASSERT_TRUE(crlf.set) << crlf.line << ": " << crlf.error;
    EXPECT_TRUE(same_set(*crlf.set, reference));
}

TEST(PatchParseError, CommentsDoNotHideBrokenLines) {
    const std::string good = plain_grid_patch();
    // A 17th index is still a 17th index, comment or not; so are 15.
    std::string text = good;
    text.replace(text.find("15\n"), 3, "15, 3 // one too many\n");
    ParseOutcome seventeen = parse(text);
    EXPECT_FALSE(seventeen.set);
    EXPECT_EQ(seventeen.line, 2);
    EXPECT_NE(seventeen.error.find("16"), std::string::npos) << seventeen.error;
    text = good;
    text.replace(text.find(", 15\n"), 5, " // 15 is missing\n");
    ParseOutcome fifteen = parse(text);
    EXPECT_FALSE(fifteen.set);
    EXPECT_EQ(fifteen.line, 2);
    // Words are not allowed on count or point lines, only comments.
    ParseOutcome count_words = parse(replace_all(good, "16\n0, 0", "16 points\n0, 0"));
    EXPECT_FALSE(count_words.set);
    EXPECT_EQ(count_words.line, 3);
    ParseOutcome point_words = parse(replace_all(good, "1, 1, 0\n", "1, 1, 0 centre\n"));
    EXPECT_FALSE(point_words.set);
    EXPECT_EQ(point_words.line, 9);
    // Comment lines count in the line numbers of errors after them.
    ParseOutcome after_comments = parse("// one\n# two\n1\n0 1 2\n");
    EXPECT_FALSE(after_comments.set);
    EXPECT_EQ(after_comments.line, 4);
    // A file of nothing but comments has no patch count.
    ParseOutcome only_comments = parse("// nothing\n# here\n");
    EXPECT_FALSE(only_comments.set);
    EXPECT_NE(only_comments.error.find("number of patches"), std::string::npos);
}

// ---- the emitted order (dense geometry) -------------------------------------------------------
// Patches come out in the vertex cache's order (each a strip grid, tessellate/grid_strips.h),
// welded as they are made and written straight into the blob; meshoptimizer no longer reorders
// them. The order may change; the triangles and the cache's efficiency may not.

PatchSet example_set() {
    ParseOutcome parsed = parse(kExample);
    EXPECT_TRUE(parsed.set) << parsed.error;
    return parsed.set ? *parsed.set : PatchSet{};
}

// The example with its first patch listed again at the end.
PatchSet example_twice() {
    PatchSet set = example_set();
    set.patches.push_back(set.patches[0]);
    return set;
}

struct PatchBefore {
    int tessellation;
    size_t vertices, triangles;
    uint64_t digest;
};

// Recorded from the tessellation before the order changed (rows one after another, welded by
// meshoptimizer, then reordered by it): same counts, same triangles.
constexpr PatchBefore kExampleBefore[] = {{1, 8, 4, 0xdc2a4f1d5c70d6cfull},
                                          {3, 32, 36, 0xab95381d41eba85bull},
                                          {8, 162, 256, 0xc6bdd94e959bb13bull}};
constexpr PatchBefore kTwiceBefore[] = {{2, 18, 24, 0xca83156ca5e13f9cull},
                                        {5, 72, 150, 0x0ccd23b9a26483d3ull}};
constexpr PatchBefore kTeapotBefore[] = {{1, 124, 64, 0xf9ba189090862b8full},
                                         {4, 794, 1024, 0xd93274355553f77aull},
                                         {10, 3866, 6400, 0xcf54d70986193380ull},
                                         {17, 10364, 18496, 0xb976e01cd3b5a681ull},
                                         {64, 135194, 262144, 0x98f21850447eefb7ull}};

void expect_before(const PatchSet& set, const PatchBefore& before, const char* name) {
    const Mesh mesh = tessellate_patches(set, before.tessellation);
    EXPECT_EQ(mesh.vertices.size(), before.vertices) << name << " " << before.tessellation;
    EXPECT_EQ(mesh.indices.size(), 3 * before.triangles) << name << " " << before.tessellation;
    EXPECT_EQ(triangle_set_digest(mesh), before.digest) << name << " " << before.tessellation;
}

TEST(PatchOrder, SameTrianglesAsBefore) {
    for (const PatchBefore& before : kExampleBefore)
        expect_before(example_set(), before, "example");
    for (const PatchBefore& before : kTwiceBefore)
        expect_before(example_twice(), before, "example with a patch twice");
}

TEST(PatchOrder, TeapotSameTrianglesAsBefore) {
    SKIP_WITHOUT_TEAPOT(teapot);
    for (const PatchBefore& before : kTeapotBefore)
        expect_before(*teapot, before, "teapot");
}

TEST(PatchOrder, APatchListedTwiceSharesItsTwinsVertices) {
    const PatchSet set = example_twice();
    const Mesh mesh = tessellate_patches(set, 4);
    const size_t per_patch = 6 * 4 * 4;
    ASSERT_EQ(mesh.indices.size(), 3 * per_patch);
    EXPECT_TRUE(std::equal(mesh.indices.begin(), mesh.indices.begin() + per_patch,
                           mesh.indices.begin() + 2 * per_patch));
    EXPECT_EQ(mesh.vertices.size(), tessellate_patches(example_set(), 4).vertices.size());
}

float cache_acmr(const std::vector<uint32_t>& indices, size_t vertex_count) {
    return meshopt_analyzeVertexCache(indices.data(), indices.size(), vertex_count, 16, 0, 0).acmr;
}

void expect_cache_order(const PatchSet& set, int tessellation, const char* name) {
    const Mesh mesh = tessellate_patches(set, tessellation);
    std::vector<uint32_t> optimised(mesh.indices.size());
    meshopt_optimizeVertexCache(optimised.data(), mesh.indices.data(), mesh.indices.size(),
                                mesh.vertices.size());
    const float emitted = cache_acmr(mesh.indices, mesh.vertices.size());
    const float best = cache_acmr(optimised, mesh.vertices.size());
    EXPECT_LE(emitted, 1.05f * best)
        << name << " " << tessellation << ": " << emitted << " against meshoptimizer's " << best;
}

TEST(PatchOrder, VertexCacheWithinFivePercentOfMeshoptimizer) {
    for (int t = 1; t <= 16; ++t)
        expect_cache_order(example_set(), t, "example");
    expect_cache_order(example_set(), 64, "example");
}

TEST(PatchOrder, TeapotVertexCacheWithinFivePercentOfMeshoptimizer) {
    SKIP_WITHOUT_TEAPOT(teapot);
    for (int t : {1, 2, 3, 4, 7, 8, 10, 16, 64})
        expect_cache_order(*teapot, t, "teapot");
}

void expect_plan_and_in_place(const PatchSet& set, int tessellation, const char* name) {
    const Mesh mesh = tessellate_patches(set, tessellation);
    const PatchPlan plan = plan_patches(set, tessellation);
    ASSERT_EQ(plan.vertex_count, mesh.vertices.size()) << name << " " << tessellation;
    const Bounds bounds = mesh_bounds(mesh);
    EXPECT_EQ(std::memcmp(&plan.bounds, &bounds, sizeof bounds), 0) << name << " " << tessellation;
    std::vector<Vertex> vertices(mesh.vertices.size());
    std::vector<uint32_t> indices(mesh.indices.size());
    tessellate_patches_into(set, tessellation, vertices.data(), indices.data());
    EXPECT_EQ(std::memcmp(vertices.data(), mesh.vertices.data(), vertices.size() * sizeof(Vertex)),
              0)
        << name << " " << tessellation;
    EXPECT_EQ(indices, mesh.indices) << name << " " << tessellation;
}

TEST(PatchOrder, PlanAndInPlaceTessellationMatchTessellate) {
    for (int t : {1, 2, 3, 4, 5, 9})
        expect_plan_and_in_place(example_twice(), t, "example with a patch twice");
}

TEST(PatchOrder, TeapotPlanAndInPlaceTessellationMatchTessellate) {
    SKIP_WITHOUT_TEAPOT(teapot);
    for (int t : {1, 2, 3, 4, 5, 6, 7, 8, 13, 64})
        expect_plan_and_in_place(*teapot, t, "teapot");
}

} // namespace
} // namespace orrery
