#include "tessellate/bezier_patch.h"

#include "ir/limits.h"
#include "tessellate/grid_strips.h"
#include "tessellate/grid_target.h"
#include "tessellate/vertex_welder.h"

#include <algorithm>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec4.hpp>
#include <glm/vector_relational.hpp>
#if defined(__SSE__)
#include <xmmintrin.h>
#endif

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <sstream>

namespace orrery {
namespace {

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

Result<PatchSet> parse_patch_file(const std::string& text) {
    const Lines lines = split_lines(text);
    size_t at = 0;
    std::vector<double> numbers;
    auto fail = [&](std::string message) -> Result<PatchSet> {
        const int line = at < lines.number.size()
                             ? lines.number[at]
                             : (lines.number.empty() ? 1 : lines.number.back());
        return Error{std::move(message), line};
    };
    std::string count_error; // a count past its limit; empty: no count at all
    auto read_count = [&](const char* what, uint64_t limit, uint64_t& count) {
        if (at >= lines.text.size()) return false;
        if (!read_numbers(lines.text[at], numbers) || numbers.size() != 1 || numbers[0] < 0 ||
            numbers[0] != std::floor(numbers[0])) {
            return false;
        }
        if (numbers[0] > double(limit)) {
            char written[32];
            std::snprintf(written, sizeof written, "%.0f", numbers[0]);
            count_error = std::string("the file has ") + written + " " + what + ", more than the " +
                          std::to_string(limit) + " orreryc allows";
            return false;
        }
        count = static_cast<uint64_t>(numbers[0]);
        ++at;
        return true;
    };

    PatchSet set;
    uint64_t patch_count = 0;
    if (!read_count("patches", kMaxPatches, patch_count))
        return fail(count_error.empty() ? "expected the number of patches on the first line"
                                        : count_error);
    // Sized by the lines left, not by the count alone: a line of a few bytes claiming a million
    // patches must not allocate for them before the file is found short.
    set.patches.resize(std::min<uint64_t>(patch_count, lines.text.size() - at));
    for (auto& patch : set.patches) {
        if (!read_numbers(lines.text[at], numbers, true) || numbers.size() != 16)
            return fail("a patch needs 16 control point indices");
        for (int k = 0; k < 16; ++k) {
            if (numbers[k] < 0 || numbers[k] != std::floor(numbers[k]) || numbers[k] > 4e9)
                return fail("a control point index must be a whole number >= 0");
            patch[k] = static_cast<uint32_t>(numbers[k]);
        }
        ++at;
    }
    if (set.patches.size() < patch_count) return fail("the file ends before every patch is given");
    uint64_t point_count = 0;
    if (!read_count("control points", kMaxPatchPoints, point_count))
        return fail(count_error.empty() ? "expected the number of control points after the patches"
                                        : count_error);
    set.points.resize(std::min<uint64_t>(point_count, lines.text.size() - at));
    for (glm::vec3& point : set.points) {
        if (!read_numbers(lines.text[at], numbers) || numbers.size() != 3)
            return fail("a control point needs 3 coordinates: x, y, z");
        point = {static_cast<float>(numbers[0]), static_cast<float>(numbers[1]),
                 static_cast<float>(numbers[2])};
        ++at;
    }
    if (set.points.size() < point_count)
        return fail("the file ends before every control point is given");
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

namespace {

// What every sample of one column of a patch's grid (one v) shares: combine(p, a, b) sums
// a_i · (Σ_j b_j P_ij), and these are its inner sums for b = B(v) (the point and ∂B/∂u) and for
// b = B'(v) (∂B/∂v), computed once per column by the same arithmetic in the same order, so every
// sample has the bits combine would give it.
struct PatchColumn {
    std::array<glm::vec3, 4> rows;
    std::array<glm::vec3, 4> derivative_rows;
};

std::array<glm::vec3, 4> inner_sums(const std::array<glm::vec3, 16>& p, const glm::vec4& b) {
    std::array<glm::vec3, 4> rows;
    for (int i = 0; i < 4; ++i) {
        glm::vec3 row(0.0f);
        for (int j = 0; j < 4; ++j)
            row += b[j] * p[i * 4 + j];
        rows[i] = row;
    }
    return rows;
}

glm::vec3 outer_sum(const std::array<glm::vec3, 4>& rows, const glm::vec4& a) {
    glm::vec3 sum(0.0f);
    for (int i = 0; i < 4; ++i)
        sum += a[i] * rows[i];
    return sum;
}

// unit_normal(p, u, v, scale) from the column's sums: its first try (at (u, v) itself) is
// patch_normal's arithmetic; only where that vanishes does it take unit_normal's slower way.
glm::vec3 column_normal(const std::array<glm::vec3, 16>& p, const PatchColumn& column,
                        const glm::vec4& bu, const glm::vec4& dbu, float u, float v, float scale) {
    const glm::vec3 du = outer_sum(column.rows, dbu);
    const glm::vec3 dv = outer_sum(column.derivative_rows, bu);
    const float tiny = 1e-5f * scale;
    if (!(glm::length(du) < tiny || glm::length(dv) < tiny)) {
        const glm::vec3 n = glm::cross(dv, du);
        const float length = glm::length(n);
        if (length > 1e-12f * scale * scale && std::isfinite(length)) return n / length;
    }
    return unit_normal(p, u, v, scale);
}

// Four lanes of floats: GCC's and Clang's vector extension. Its +, −, × and ÷ are IEEE's lane by
// lane, as sqrt is (SSE's sqrtps, or std::sqrt per lane), so four samples computed at once have
// the bits each would have alone: the same operations in the same order.
using Float4 = float __attribute__((vector_size(16)));

Float4 splat(float x) {
    return Float4{x, x, x, x};
}

Float4 sqrt4(Float4 x) {
#if defined(__SSE__)
    return reinterpret_cast<Float4>(_mm_sqrt_ps(reinterpret_cast<__m128>(x)));
#else
    return Float4{std::sqrt(x[0]), std::sqrt(x[1]), std::sqrt(x[2]), std::sqrt(x[3])};
#endif
}

struct Vec3x4 {
    Float4 x, y, z;
};

// glm::length(v): sqrt(dot(v, v)), dot summing (x·x + y·y) + z·z.
Float4 length4(const Vec3x4& v) {
    return sqrt4(v.x * v.x + v.y * v.y + v.z * v.z);
}

// outer_sum for four columns.
Vec3x4 outer_sum4(const std::array<Vec3x4, 4>& rows, const glm::vec4& a) {
    Vec3x4 sum{splat(0.0f), splat(0.0f), splat(0.0f)};
    for (int i = 0; i < 4; ++i) {
        const Float4 w = splat(a[i]);
        sum.x = sum.x + w * rows[i].x;
        sum.y = sum.y + w * rows[i].y;
        sum.z = sum.z + w * rows[i].z;
    }
    return sum;
}

// The PatchColumn sums of four neighbouring columns, lane by lane.
struct ColumnQuad {
    std::array<Vec3x4, 4> rows;
    std::array<Vec3x4, 4> derivative_rows;
};

// The samples of one tessellation: each patch a strip grid (grid_strips.h) of v across and u
// down, so that the mesh comes out in the vertex cache's order and needs no reordering.
// Evaluating a patch is most of tessellating it, so its columns' sums are found once and its
// rows are evaluated four samples at a time.
class PatchSampler {
  public:
    PatchSampler(int tessellation)
        : tessellation_(tessellation), row_(static_cast<uint32_t>(tessellation) + 1),
          grid_(strip_grid(static_cast<uint32_t>(tessellation), row_)), at_(row_), weight_(row_),
          weight_derivative_(row_), columns_(row_), quads_((row_ + 3) / 4) {
        // The parameters of sample k (the last exactly 1, so that edges match their
        // neighbours'), and the Bernstein weights there.
        const float step = 1.0f / static_cast<float>(tessellation);
        for (uint32_t k = 0; k < row_; ++k) {
            at_[k] = k == row_ - 1 ? 1.0f : static_cast<float>(k) * step;
            weight_[k] = bernstein(at_[k]);
            weight_derivative_[k] = bernstein_derivative(at_[k]);
        }
    }

    const StripGrid& grid() const { return grid_; }

    void load(const PatchSet& set, const std::array<uint32_t, 16>& indices) {
        for (int k = 0; k < 16; ++k)
            p_[k] = set.points[indices[k]];
        scale_ = patch_scale(p_);
        for (uint32_t b = 0; b < row_; ++b)
            columns_[b] = {inner_sums(p_, weight_[b]), inner_sums(p_, weight_derivative_[b])};
        // Lanes past the last column repeat it; what they compute is not used.
        for (uint32_t q = 0; q < quads_.size(); ++q)
            for (uint32_t lane = 0; lane < 4; ++lane) {
                const PatchColumn& column = columns_[std::min(4 * q + lane, row_ - 1)];
                for (int i = 0; i < 4; ++i) {
                    quads_[q].rows[i].x[lane] = column.rows[i].x;
                    quads_[q].rows[i].y[lane] = column.rows[i].y;
                    quads_[q].rows[i].z[lane] = column.rows[i].z;
                    quads_[q].derivative_rows[i].x[lane] = column.derivative_rows[i].x;
                    quads_[q].derivative_rows[i].y[lane] = column.derivative_rows[i].y;
                    quads_[q].derivative_rows[i].z[lane] = column.derivative_rows[i].z;
                }
            }
    }

    bool border(uint32_t a, uint32_t b) const {
        return a == 0 || a == row_ - 1 || b == 0 || b == row_ - 1;
    }

    // Sample (a, b) of the loaded patch, u = at[a] down the rows of control points and v = at[b]:
    // what vertex() computes, for every sample of the patch at once. Returns them row by row.
    const std::vector<Vertex>& samples() {
        samples_.resize(grid_.vertex_count()); // only tessellating needs them (not planning)
        for (uint32_t a = 0; a < row_; ++a) {
            const float u = at_[a];
            const glm::vec4 &bu = weight_[a], &dbu = weight_derivative_[a];
            // column_normal's first try and the inner samples' positions.
            const Float4 tiny = splat(1e-5f * scale_), least = splat(1e-12f * scale_ * scale_);
            for (uint32_t q = 0; q < quads_.size(); ++q) {
                const Vec3x4 position = outer_sum4(quads_[q].rows, bu);
                const Vec3x4 du = outer_sum4(quads_[q].rows, dbu);
                const Vec3x4 dv = outer_sum4(quads_[q].derivative_rows, bu);
                const Float4 du_length = length4(du), dv_length = length4(dv);
                const Vec3x4 n{dv.y * du.z - du.y * dv.z, dv.z * du.x - du.z * dv.x,
                               dv.x * du.y - du.x * dv.y};
                const Float4 length = length4(n);
                const Vec3x4 unit{n.x / length, n.y / length, n.z / length};
                for (uint32_t lane = 0; lane < 4 && 4 * q + lane < row_; ++lane) {
                    const uint32_t b = 4 * q + lane;
                    const float v = at_[b];
                    Vertex& out = samples_[a * row_ + b];
                    out.position =
                        border(a, b)
                            ? sample_position(p_, static_cast<int>(a), static_cast<int>(b),
                                              tessellation_, u, v)
                            : glm::vec3(position.x[lane], position.y[lane], position.z[lane]);
                    const bool fast =
                        !(du_length[lane] < tiny[lane] || dv_length[lane] < tiny[lane]) &&
                        length[lane] > least[lane] && std::isfinite(length[lane]);
                    out.normal = fast ? glm::vec3(unit.x[lane], unit.y[lane], unit.z[lane])
                                      : unit_normal(p_, u, v, scale_);
                    out.uv = {v, 1.0f - u};
                }
            }
        }
        return samples_;
    }

    // What plan_patches needs of the loaded patch: its border samples (which may be welded) as
    // whole vertices, to `border_sample`, and the bounds of its inner samples' positions, four
    // at a time, added to `bounds`. In no particular order: a weld's count does not depend on
    // it, and neither do the bounds (patch positions are never −0: every sum starts from +0).
    template <typename Border> void plan(Border&& border_sample, BoundsFinder& bounds) const {
        for (uint32_t b = 0; b < row_; ++b) {
            border_sample(vertex(0, b));
            border_sample(vertex(row_ - 1, b));
        }
        for (uint32_t a = 1; a + 1 < row_; ++a) {
            border_sample(vertex(a, 0));
            border_sample(vertex(a, row_ - 1));
        }
        if (row_ < 3) return;
        using Int4 = int __attribute__((vector_size(16)));
        Vec3x4 lo{splat(INFINITY), splat(INFINITY), splat(INFINITY)};
        Vec3x4 hi{splat(-INFINITY), splat(-INFINITY), splat(-INFINITY)};
        for (uint32_t q = 0; q < quads_.size(); ++q) {
            Int4 inner; // lanes of inner columns
            for (uint32_t lane = 0; lane < 4; ++lane) {
                const uint32_t b = 4 * q + lane;
                inner[lane] = b > 0 && b + 1 < row_ ? -1 : 0;
            }
            for (uint32_t a = 1; a + 1 < row_; ++a) {
                const Vec3x4 p = outer_sum4(quads_[q].rows, weight_[a]);
                lo.x = (inner & (p.x < lo.x)) ? p.x : lo.x;
                lo.y = (inner & (p.y < lo.y)) ? p.y : lo.y;
                lo.z = (inner & (p.z < lo.z)) ? p.z : lo.z;
                hi.x = (inner & (p.x > hi.x)) ? p.x : hi.x;
                hi.y = (inner & (p.y > hi.y)) ? p.y : hi.y;
                hi.z = (inner & (p.z > hi.z)) ? p.z : hi.z;
            }
        }
        for (uint32_t lane = 0; lane < 4; ++lane) {
            if (!(lo.x[lane] <= hi.x[lane])) continue; // a lane no inner column came to
            bounds.add({lo.x[lane], lo.y[lane], lo.z[lane]});
            bounds.add({hi.x[lane], hi.y[lane], hi.z[lane]});
        }
    }

  private:
    Vertex vertex(uint32_t a, uint32_t b) const {
        const float u = at_[a], v = at_[b];
        return {sample_position(p_, static_cast<int>(a), static_cast<int>(b), tessellation_, u, v),
                column_normal(p_, columns_[b], weight_[a], weight_derivative_[a], u, v, scale_),
                {v, 1.0f - u}};
    }

    int tessellation_;
    uint32_t row_;
    StripGrid grid_;
    std::vector<float> at_;
    std::vector<glm::vec4> weight_, weight_derivative_;
    std::array<glm::vec3, 16> p_;
    float scale_ = 1.0f;
    std::vector<PatchColumn> columns_;
    std::vector<ColumnQuad> quads_;
    std::vector<Vertex> samples_;
};

// For each patch, the earlier patch whose control points have the same bits, or -1: its
// vertices are that twin's, whole.
std::vector<int64_t> patch_twins(const PatchSet& set) {
    using Key = std::array<uint32_t, 16 * 3>;
    std::map<Key, int64_t> first_of;
    std::vector<int64_t> twins(set.patches.size(), -1);
    for (size_t i = 0; i < set.patches.size(); ++i) {
        Key key;
        for (int k = 0; k < 16; ++k)
            std::memcpy(&key[3 * k], &set.points[set.patches[i][k]], 3 * sizeof(float));
        const auto [first, added] = first_of.emplace(key, static_cast<int64_t>(i));
        if (!added) twins[i] = first->second;
    }
    return twins;
}

// Border samples, the only ones that may be welded: 4·t per patch.
size_t most_shared(const PatchSet& set, int tessellation) {
    return set.patches.size() * 4 * static_cast<size_t>(tessellation);
}

} // namespace

PatchPlan plan_patches(const PatchSet& set, int tessellation) {
    PatchSampler sampler(tessellation);
    const std::vector<int64_t> twins = patch_twins(set);
    // Only the borders are welded, so only their vertices need making here; inside, the
    // positions are enough for the bounds.
    std::vector<Vertex> shared(most_shared(set, tessellation));
    VertexWelder welder(shared.data(), shared.size());
    BoundsFinder bounds;
    uint64_t vertices = 0, border_samples = 0;
    for (size_t i = 0; i < set.patches.size(); ++i) {
        if (twins[i] >= 0) continue;
        sampler.load(set, set.patches[i]);
        sampler.plan(
            [&](const Vertex& v) {
                bounds.add(v.position);
                welder.add(v);
                ++border_samples;
            },
            bounds);
        vertices += sampler.grid().vertex_count();
    }
    return {vertices - border_samples + welder.size(), bounds.bounds};
}

// Vertices are stored once as they are made (VertexWelder), in the order they are first used.
// Only a patch's border can meet another patch's vertex: inside, UV is (v, 1 − u) with neither
// 0 nor 1, so an inner vertex can equal only another patch's inner vertex at the same (u, v),
// and for that the two patches would have to pass through the same point with the same normal
// bits there. A patch listed twice is the one case of it that happens (patch_twins).
void tessellate_patches_into(const PatchSet& set, int tessellation, Vertex* vertices,
                             uint32_t* indices) {
    PatchSampler sampler(tessellation);
    const std::vector<int64_t> twins = patch_twins(set);
    VertexWelder welder(vertices, most_shared(set, tessellation));
    std::vector<uint32_t> stored(sampler.grid().vertex_count()); // the patch's, in the mesh
    const size_t per_patch = 6 * static_cast<size_t>(tessellation) * tessellation;
    const uint32_t row = static_cast<uint32_t>(tessellation) + 1;
    uint32_t* out = indices;
    for (size_t i = 0; i < set.patches.size(); ++i) {
        if (twins[i] >= 0) {
            const uint32_t* twin = indices + static_cast<size_t>(twins[i]) * per_patch;
            out = std::copy(twin, twin + per_patch, out);
            continue;
        }
        sampler.load(set, set.patches[i]);
        const std::vector<Vertex>& samples = sampler.samples();
        uint32_t* next = stored.data();
        for_each_strip_vertex(sampler.grid(), [&](uint32_t b, uint32_t a) {
            const Vertex& v = samples[a * row + b];
            *next++ = sampler.border(a, b) ? welder.add(v) : welder.append(v);
        });
        // Corners q00 (u, v), q10 (u+1, v), q11, q01: counter-clockwise about ∂v × ∂u, which
        // points out of the course's patch files (the teapot's control points run that way).
        for_each_strip_cell(sampler.grid(), [&](uint32_t, uint32_t, uint32_t q00, uint32_t q01,
                                                uint32_t q11, uint32_t q10) {
            out = put_indices(out, {stored[q00], stored[q01], stored[q10], stored[q01], stored[q11],
                                    stored[q10]});
        });
    }
}

Mesh tessellate_patches(const PatchSet& set, int tessellation) {
    const PatchPlan plan = plan_patches(set, tessellation);
    Mesh mesh;
    mesh.vertices.resize(static_cast<size_t>(plan.vertex_count));
    mesh.indices.resize(static_cast<size_t>(patch_triangle_count(set, tessellation)) * 3);
    tessellate_patches_into(set, tessellation, mesh.vertices.data(), mesh.indices.data());
    return mesh;
}

} // namespace orrery
