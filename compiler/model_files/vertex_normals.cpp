#include "model_files/vertex_normals.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <meshoptimizer.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace orrery {
namespace {

// Groups of triangle corners (3 t + k) that will share a normal. The smallest corner of a group
// is its root, so the result does not depend on the order in which groups were joined.
struct CornerGroups {
    std::vector<uint32_t> parent;

    explicit CornerGroups(size_t count) : parent(count) {
        for (size_t i = 0; i < count; ++i)
            parent[i] = static_cast<uint32_t>(i);
    }
    uint32_t find(uint32_t c) {
        while (parent[c] != c) {
            parent[c] = parent[parent[c]];
            c = parent[c];
        }
        return c;
    }
    void join(uint32_t a, uint32_t b) {
        a = find(a);
        b = find(b);
        if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
};

// One triangle's use of an edge, filed under the edge's smaller position id: `other` is the
// larger one.
struct EdgeUse {
    uint32_t other;
    uint32_t triangle;
    bool operator<(const EdgeUse& o) const {
        return other != o.other ? other < o.other : triangle < o.triangle;
    }
};

// What makes an output vertex, compared as bytes.
struct OutputKey {
    uint32_t group;
    uint32_t u, v; // UV bits
};

uint32_t bits_of(float f) {
    f += 0.0f; // -0 and +0 are one value
    uint32_t bits;
    std::memcpy(&bits, &f, sizeof bits);
    return bits;
}

// The triangles as the steps below see them: each corner's position (equal coordinates are one
// position whatever their index) and each triangle's unit normal.
struct Corners {
    const std::vector<glm::vec3>& positions;
    const std::vector<uint32_t>& indices;
    size_t triangle_count = 0;
    size_t corner_count = 0;
    std::vector<uint32_t> position_id; // per input vertex
    size_t position_count = 0;
    std::vector<glm::dvec3> unit; // per triangle; zero when degenerate
    std::vector<char> degenerate;

    uint32_t position_of(size_t corner) const { return position_id[indices[corner]]; }
};

Corners make_corners(const std::vector<glm::vec3>& positions,
                     const std::vector<uint32_t>& indices) {
    Corners c{positions, indices, 0, 0, {}, 0, {}, {}};
    c.triangle_count = indices.size() / 3;
    c.corner_count = c.triangle_count * 3;
    // Corners are smoothed by position: equal coordinates are one position whatever their index.
    std::vector<glm::vec3> canonical(positions.size());
    for (size_t i = 0; i < positions.size(); ++i)
        canonical[i] = positions[i] + glm::vec3(0.0f); // -0 and +0 are one position
    c.position_id.resize(positions.size());
    c.position_count =
        meshopt_generateVertexRemap(c.position_id.data(), nullptr, positions.size(),
                                    canonical.data(), positions.size(), sizeof(glm::vec3));
    // Face normals in double: a cross product of float coordinates near FLT_MAX would overflow
    // a float. A triangle whose area is negligible against its longest edge squared has no
    // direction to speak of (rounding decides it) and is "degenerate".
    c.unit.resize(c.triangle_count);
    c.degenerate.resize(c.triangle_count);
    for (size_t t = 0; t < c.triangle_count; ++t) {
        const glm::dvec3 a(positions[indices[3 * t]]), b(positions[indices[3 * t + 1]]),
            d(positions[indices[3 * t + 2]]);
        const glm::dvec3 n = glm::cross(b - a, d - a);
        const double length = glm::length(n);
        const double longest =
            std::max({glm::dot(b - a, b - a), glm::dot(d - b, d - b), glm::dot(a - d, a - d)});
        c.degenerate[t] = !(length > 1e-10 * longest) || !std::isfinite(length);
        c.unit[t] = c.degenerate[t] ? glm::dvec3(0.0) : n / length;
    }
    return c;
}

// Joins corners across each edge whose two faces are within the crease angle. An edge used by
// many triangles (non-manifold) is compared with a few neighbours only, to stay linear. The
// uses are bucketed by their smaller position (a counting sort, linear) and only each bucket,
// as small as a vertex's valence, is sorted.
void join_across_edges(const Corners& c, float crease_degrees, CornerGroups& groups) {
    std::vector<uint32_t> bucket(c.position_count + 1, 0);
    for (size_t t = 0; t < c.triangle_count; ++t)
        if (!c.degenerate[t])
            for (int k = 0; k < 3; ++k)
                ++bucket[std::min(c.position_of(3 * t + k), c.position_of(3 * t + (k + 1) % 3)) +
                         1];
    for (size_t p = 0; p < c.position_count; ++p)
        bucket[p + 1] += bucket[p];
    std::vector<EdgeUse> uses(bucket[c.position_count]);
    std::vector<uint32_t> fill(bucket.begin(), bucket.end() - 1);
    for (size_t t = 0; t < c.triangle_count; ++t) {
        if (c.degenerate[t]) continue;
        for (int k = 0; k < 3; ++k) {
            const uint32_t p = c.position_of(3 * t + k), q = c.position_of(3 * t + (k + 1) % 3);
            uses[fill[std::min(p, q)]++] = {std::max(p, q), static_cast<uint32_t>(t)};
        }
    }
    const double cos_crease = std::cos(double(crease_degrees) * 3.14159265358979323846 / 180.0);
    auto corner_at = [&](uint32_t t, uint32_t position) {
        for (uint32_t k = 0; k < 3; ++k)
            if (c.position_of(3 * t + k) == position) return 3 * t + k;
        return 3 * t; // not reached: the edge is the triangle's own
    };
    constexpr size_t kWindow = 8;
    for (uint32_t p = 0; p < c.position_count; ++p) {
        std::sort(uses.begin() + bucket[p], uses.begin() + bucket[p + 1]);
        for (size_t begin = bucket[p], end = begin; begin < bucket[p + 1]; begin = end) {
            while (end < bucket[p + 1] && uses[end].other == uses[begin].other)
                ++end;
            const uint32_t q = uses[begin].other;
            for (size_t m = begin + 1; m < end; ++m)
                for (size_t n = m - std::min(m - begin, kWindow); n < m; ++n) {
                    const uint32_t s = uses[m].triangle, t = uses[n].triangle;
                    if (!(glm::dot(c.unit[s], c.unit[t]) > cos_crease)) continue;
                    groups.join(corner_at(s, p), corner_at(t, p));
                    groups.join(corner_at(s, q), corner_at(t, q));
                }
        }
    }
}

// The corners of zero-area triangles at one position form one group of their own.
void join_degenerate_corners(const Corners& c, CornerGroups& groups) {
    std::vector<uint32_t> degenerate_group(c.position_count, UINT32_MAX);
    for (size_t t = 0; t < c.triangle_count; ++t) {
        if (!c.degenerate[t]) continue;
        for (uint32_t corner = static_cast<uint32_t>(3 * t); corner < 3 * t + 3; ++corner) {
            uint32_t& first = degenerate_group[c.position_of(corner)];
            if (first == UINT32_MAX) first = corner;
            groups.join(first, corner);
        }
    }
}

// The groups numbered 0, 1, ... in order of first use: each corner's, and each group's first
// corner.
struct Numbering {
    std::vector<uint32_t> group_of;    // per corner
    std::vector<uint32_t> group_first; // per group
};

Numbering number_groups(CornerGroups& groups, size_t corner_count) {
    // A group's root is its smallest corner, so it is numbered before any other corner of the
    // group is met.
    Numbering out;
    out.group_of.resize(corner_count);
    for (uint32_t c = 0; c < corner_count; ++c) {
        const uint32_t root = groups.find(c);
        if (root == c) {
            out.group_of[c] = static_cast<uint32_t>(out.group_first.size());
            out.group_first.push_back(c);
        } else {
            out.group_of[c] = out.group_of[root];
        }
    }
    return out;
}

glm::dvec3 unit_or_zero(const glm::dvec3& v) {
    const double length = glm::length(v);
    return length > 0.0 && std::isfinite(length) ? v / length : glm::dvec3(0.0);
}

// Each group's normal: the sum of its faces' normals, each weighted by the face's angle at the
// corner, so that how a quad was split into two triangles does not tilt it (an area weight would
// favour the side whose quad gives the corner two triangles). Zero-area corners fall back to
// their position's sum.
std::vector<glm::vec3> group_normals(const Corners& c, const Numbering& numbering) {
    std::vector<glm::dvec3> group_sum(numbering.group_first.size(), glm::dvec3(0.0));
    std::vector<glm::dvec3> position_sum(c.position_count, glm::dvec3(0.0));
    for (uint32_t corner = 0; corner < c.corner_count; ++corner) {
        const uint32_t t = corner / 3, k = corner % 3;
        if (c.degenerate[t]) continue;
        const glm::dvec3 p(c.positions[c.indices[corner]]);
        const glm::dvec3 e1 = glm::dvec3(c.positions[c.indices[3 * t + (k + 1) % 3]]) - p;
        const glm::dvec3 e2 = glm::dvec3(c.positions[c.indices[3 * t + (k + 2) % 3]]) - p;
        const double angle = std::atan2(glm::length(glm::cross(e1, e2)), glm::dot(e1, e2));
        group_sum[numbering.group_of[corner]] += angle * c.unit[t];
        position_sum[c.position_of(corner)] += angle * c.unit[t];
    }
    std::vector<glm::vec3> normals(group_sum.size());
    for (size_t group = 0; group < normals.size(); ++group) {
        const uint32_t first = numbering.group_first[group];
        glm::dvec3 n = unit_or_zero(group_sum[group]);
        // Faces whose normals cancel (possible only in contrived fans): the first one's own.
        if (n == glm::dvec3(0.0)) n = c.unit[first / 3];
        if (n == glm::dvec3(0.0)) n = unit_or_zero(position_sum[c.position_of(first)]);
        if (n == glm::dvec3(0.0)) n = glm::dvec3(0.0, 1.0, 0.0); // no face here has an area
        normals[group] = glm::vec3(n);
    }
    return normals;
}

// One output vertex per (group, UV), in order of first use; triangles and corners keep their
// order.
Mesh vertices_by_group_and_uv(const Corners& c, const std::vector<glm::vec2>& uvs,
                              Numbering numbering, const std::vector<glm::vec3>& normals) {
    Mesh mesh;
    mesh.indices = std::move(numbering.group_of);
    std::vector<OutputKey> keys(c.corner_count);
    for (uint32_t corner = 0; corner < c.corner_count; ++corner) {
        const glm::vec2 uv = uvs[c.indices[corner]];
        keys[corner] = {mesh.indices[corner], bits_of(uv.x), bits_of(uv.y)};
    }
    const size_t vertex_count =
        meshopt_generateVertexRemap(mesh.indices.data(), nullptr, c.corner_count, keys.data(),
                                    c.corner_count, sizeof(OutputKey));
    // The remap replaced group numbers by vertex numbers; each vertex's group is in keys.
    mesh.vertices.resize(vertex_count);
    std::vector<char> done(vertex_count, 0);
    for (uint32_t corner = 0; corner < c.corner_count; ++corner) {
        const uint32_t out = mesh.indices[corner];
        if (done[out]) continue;
        done[out] = 1;
        mesh.vertices[out] = {c.positions[c.indices[corner]], normals[keys[corner].group],
                              uvs[c.indices[corner]]};
    }
    return mesh;
}

} // namespace

Mesh compute_vertex_normals(const std::vector<glm::vec3>& positions,
                            const std::vector<glm::vec2>& uvs, const std::vector<uint32_t>& indices,
                            float crease_degrees) {
    if (positions.empty() || indices.size() < 3) return {};
    const Corners corners = make_corners(positions, indices);
    Numbering numbering;
    {
        CornerGroups groups(corners.corner_count);
        join_across_edges(corners, crease_degrees, groups);
        join_degenerate_corners(corners, groups);
        numbering = number_groups(groups, corners.corner_count);
    } // the groups' memory goes back before the vertices take theirs
    const std::vector<glm::vec3> normals = group_normals(corners, numbering);
    if (!uvs.empty()) return vertices_by_group_and_uv(corners, uvs, std::move(numbering), normals);
    // Without UVs a group is a vertex.
    Mesh mesh;
    mesh.vertices.resize(numbering.group_first.size());
    for (uint32_t g = 0; g < mesh.vertices.size(); ++g)
        mesh.vertices[g] = {positions[indices[numbering.group_first[g]]], normals[g],
                            glm::vec2(0.0f)};
    mesh.indices = std::move(numbering.group_of);
    return mesh;
}

} // namespace orrery
