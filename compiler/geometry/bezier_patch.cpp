#include "geometry/bezier_patch.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec4.hpp>
#include <glm/vector_relational.hpp>
#include <meshoptimizer.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace orrery {
namespace {

constexpr uint64_t kMaxPatchCount = 1u << 20;

// The text's non-blank lines with their 1-based numbers, comments removed.
struct Lines {
    std::vector<std::string> text;
    std::vector<int> number;
};

// Students annotate their files: "// ..." and "# ..." comments, and the statement's own
// "<- number of patches" arrows. None of those can be part of a number, so each starts a comment
// wherever it appears; a line that is nothing but a comment is skipped like a blank one.
void strip_comment(std::string& line) {
    size_t cut = line.size();
    for (const char* marker : {"//", "#", "<-"})
        cut = std::min(cut, line.find(marker));
    line.erase(cut);
}

Lines split_lines(const std::string& text) {
    Lines lines;
    std::istringstream in(text);
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
        strip_comment(line);
        if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
        lines.text.push_back(line);
        lines.number.push_back(n);
    }
    return lines;
}

// Whether s starts a number ("1", "-2", "+.5", ".5") rather than a word.
bool starts_number(const char* s) {
    if (*s == '+' || *s == '-') ++s;
    if (*s == '.') ++s;
    return *s >= '0' && *s <= '9';
}

// Reads every number on a line; commas count as spaces. With `text_may_follow`, a word after
// the numbers ends them and it and the rest of the line are ignored (a patch line's 16 indices
// followed by a note); without, any word is an error.
bool read_numbers(std::string line, std::vector<double>& out, bool text_may_follow = false) {
    out.clear();
    for (char& c : line)
        if (c == ',' || c == '\t' || c == '\r') c = ' ';
    const char* s = line.c_str();
    while (true) {
        while (*s == ' ')
            ++s;
        if (!*s) return true;
        if (text_may_follow && !starts_number(s)) return true;
        char* end = nullptr;
        errno = 0;
        double v = std::strtod(s, &end);
        if (end == s || errno == ERANGE || !std::isfinite(v)) return false;
        out.push_back(v);
        s = end;
    }
}

glm::vec4 bernstein(float t) {
    const float s = 1.0f - t;
    return {s * s * s, 3.0f * s * s * t, 3.0f * s * t * t, t * t * t};
}

glm::vec4 bernstein_derivative(float t) {
    const float s = 1.0f - t;
    return {-3.0f * s * s, 3.0f * s * s - 6.0f * s * t, 6.0f * s * t - 3.0f * t * t, 3.0f * t * t};
}

// Σ_i Σ_j a_i b_j P_ij, always summed in the same order so that shared edges agree bit for bit.
glm::vec3 combine(const std::array<glm::vec3, 16>& p, const glm::vec4& a, const glm::vec4& b) {
    glm::vec3 sum(0.0f);
    for (int i = 0; i < 4; ++i) {
        glm::vec3 row(0.0f);
        for (int j = 0; j < 4; ++j)
            row += b[j] * p[i * 4 + j];
        sum += a[i] * row;
    }
    return sum;
}

// ∂B/∂v × ∂B/∂u at (u, v), or zero where either derivative vanishes. "Vanishes" is relative
// to the patch's size: at a collapsed row of control points rounding leaves a derivative of
// about 1e-8 pointing anywhere, and its cross product would be a normal in a random direction.
glm::vec3 patch_normal(const std::array<glm::vec3, 16>& p, float u, float v, float scale) {
    const glm::vec3 du = combine(p, bernstein_derivative(u), bernstein(v));
    const glm::vec3 dv = combine(p, bernstein(u), bernstein_derivative(v));
    const float tiny = 1e-5f * scale;
    if (glm::length(du) < tiny || glm::length(dv) < tiny) return glm::vec3(0.0f);
    return glm::cross(dv, du);
}

float patch_scale(const std::array<glm::vec3, 16>& p) {
    glm::vec3 lo = p[0], hi = p[0];
    for (const glm::vec3& q : p) {
        lo = glm::min(lo, q);
        hi = glm::max(hi, q);
    }
    return std::max(glm::length(hi - lo), 1e-20f);
}

// A unit normal at (u, v). At a degenerate point the derivatives' cross product vanishes;
// stepping towards the patch's centre finds the surface's direction next to it.
glm::vec3 unit_normal(const std::array<glm::vec3, 16>& p, float u, float v, float scale) {
    for (float step : {0.0f, 1e-3f, 1e-2f, 1e-1f}) {
        const glm::vec3 n = patch_normal(p, u + (0.5f - u) * step, v + (0.5f - v) * step, scale);
        const float length = glm::length(n);
        if (length > 1e-12f * scale * scale && std::isfinite(length)) return n / length;
    }
    return {0.0f, 0.0f, 1.0f}; // a patch collapsed to a point or a line has no direction
}

// A point on a patch's border: sample k of t along border control points q. Two patches that
// share a border may run it in opposite directions; evaluating it always in one canonical
// direction (the lexicographically smaller of q and q reversed) makes both compute the same
// sums in the same order, so their samples are bit-identical and the surface has no cracks.
glm::vec3 border_point(std::array<glm::vec3, 4> q, int k, int t) {
    const std::array<glm::vec3, 4> reversed = {q[3], q[2], q[1], q[0]};
    auto less = [](const glm::vec3& a, const glm::vec3& b) {
        return a.x != b.x ? a.x < b.x : a.y != b.y ? a.y < b.y : a.z < b.z;
    };
    if (std::lexicographical_compare(reversed.begin(), reversed.end(), q.begin(), q.end(), less)) {
        q = reversed;
        k = t - k;
    }
    const glm::vec4 w = bernstein(static_cast<float>(k) / static_cast<float>(t));
    glm::vec3 sum(0.0f);
    for (int i = 0; i < 4; ++i)
        sum += w[i] * q[i];
    return sum;
}

// The sample at grid (a, b) of a patch tessellated t times: on a border through
// border_point, inside through the full tensor-product sum.
glm::vec3 sample_position(const std::array<glm::vec3, 16>& p, int a, int b, int t, float u,
                          float v) {
    if (a == 0 || a == t) {
        const int row = a == 0 ? 0 : 3;
        return border_point({p[row * 4], p[row * 4 + 1], p[row * 4 + 2], p[row * 4 + 3]}, b, t);
    }
    if (b == 0 || b == t) {
        const int column = b == 0 ? 0 : 3;
        return border_point({p[column], p[4 + column], p[8 + column], p[12 + column]}, a, t);
    }
    return combine(p, bernstein(u), bernstein(v));
}

} // namespace

std::optional<PatchSet> parse_patch_file(const std::string& text, int& error_line,
                                         std::string& error) {
    const Lines lines = split_lines(text);
    size_t at = 0;
    std::vector<double> numbers;
    auto fail = [&](const std::string& message) {
        error_line = at < lines.number.size() ? lines.number[at]
                                              : (lines.number.empty() ? 1 : lines.number.back());
        error = message;
        return std::nullopt;
    };
    auto read_count = [&](const char* what, uint64_t limit, uint64_t& count) {
        if (at >= lines.text.size()) return false;
        if (!read_numbers(lines.text[at], numbers) || numbers.size() != 1 || numbers[0] < 0 ||
            numbers[0] != std::floor(numbers[0]) || numbers[0] > double(limit)) {
            error = std::string("expected the number of ") + what;
            return false;
        }
        count = static_cast<uint64_t>(numbers[0]);
        ++at;
        return true;
    };

    PatchSet set;
    uint64_t patch_count = 0;
    if (!read_count("patches", kMaxPatchCount, patch_count))
        return fail("expected the number of patches on the first line");
    set.patches.resize(patch_count);
    for (auto& patch : set.patches) {
        if (at >= lines.text.size()) return fail("the file ends before every patch is given");
        if (!read_numbers(lines.text[at], numbers, true) || numbers.size() != 16)
            return fail("a patch needs 16 control point indices");
        for (int k = 0; k < 16; ++k) {
            if (numbers[k] < 0 || numbers[k] != std::floor(numbers[k]) || numbers[k] > 4e9)
                return fail("a control point index must be a whole number >= 0");
            patch[k] = static_cast<uint32_t>(numbers[k]);
        }
        ++at;
    }
    uint64_t point_count = 0;
    if (!read_count("control points", kMaxPatchCount * 16, point_count))
        return fail("expected the number of control points after the patches");
    set.points.resize(point_count);
    for (glm::vec3& point : set.points) {
        if (at >= lines.text.size())
            return fail("the file ends before every control point is given");
        if (!read_numbers(lines.text[at], numbers) || numbers.size() != 3)
            return fail("a control point needs 3 coordinates: x, y, z");
        point = {static_cast<float>(numbers[0]), static_cast<float>(numbers[1]),
                 static_cast<float>(numbers[2])};
        ++at;
    }
    if (at < lines.text.size()) return fail("unexpected text after the last control point");
    for (size_t i = 0; i < set.patches.size(); ++i)
        for (uint32_t index : set.patches[i])
            if (index >= point_count) {
                at = 1 + i;
                return fail("patch " + std::to_string(i) + " refers to control point " +
                            std::to_string(index) + ", but there are only " +
                            std::to_string(point_count));
            }
    return set;
}

uint64_t patch_triangle_count(const PatchSet& set, int tessellation) {
    return uint64_t(set.patches.size()) * 2 * uint64_t(tessellation) * uint64_t(tessellation);
}

Mesh tessellate_patches(const PatchSet& set, int tessellation) {
    Mesh mesh;
    const uint32_t row = static_cast<uint32_t>(tessellation) + 1;
    const float step = 1.0f / static_cast<float>(tessellation);
    for (const auto& indices : set.patches) {
        std::array<glm::vec3, 16> p;
        for (int k = 0; k < 16; ++k)
            p[k] = set.points[indices[k]];
        const float scale = patch_scale(p);
        const uint32_t base = static_cast<uint32_t>(mesh.vertices.size());
        for (uint32_t a = 0; a < row; ++a) {
            // The last sample is exactly 1 so that edges match their neighbours'.
            const float u = a == row - 1 ? 1.0f : static_cast<float>(a) * step;
            for (uint32_t b = 0; b < row; ++b) {
                const float v = b == row - 1 ? 1.0f : static_cast<float>(b) * step;
                mesh.vertices.push_back({sample_position(p, static_cast<int>(a),
                                                         static_cast<int>(b), tessellation, u, v),
                                         unit_normal(p, u, v, scale),
                                         {v, 1.0f - u}});
            }
        }
        // Corners q00 (u, v), q10 (u+1, v), q11, q01: counter-clockwise about ∂v × ∂u, which
        // points out of the course's patch files (the teapot's control points run that way).
        for (uint32_t a = 0; a + 1 < row; ++a) {
            for (uint32_t b = 0; b + 1 < row; ++b) {
                const uint32_t q00 = base + a * row + b, q01 = q00 + 1, q10 = q00 + row,
                               q11 = q10 + 1;
                mesh.indices.insert(mesh.indices.end(), {q00, q01, q10, q01, q11, q10});
            }
        }
    }

    // Store each distinct vertex once.
    weld_identical_vertices(mesh);
    return mesh;
}

} // namespace orrery
