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

} // namespace

Mesh compute_vertex_normals(const std::vector<glm::vec3>& positions,
                            const std::vector<glm::vec2>& uvs, const std::vector<uint32_t>& indices,
                            float crease_degrees) {
    const size_t triangle_count = indices.size() / 3;
    const size_t corner_count = triangle_count * 3;
    Mesh mesh;
    if (positions.empty() || triangle_count == 0) return mesh;

    // Corners are smoothed by position: equal coordinates are one position whatever their index.
    std::vector<glm::vec3> canonical(positions.size());
    for (size_t i = 0; i < positions.size(); ++i)
        canonical[i] = positions[i] + glm::vec3(0.0f); // -0 and +0 are one position
    std::vector<uint32_t> position_id(positions.size());
    const size_t position_count =
        meshopt_generateVertexRemap(position_id.data(), nullptr, positions.size(), canonical.data(),
                                    positions.size(), sizeof(glm::vec3));
    auto position_of = [&](size_t corner) { return position_id[indices[corner]]; };

    // Face normals in double: a cross product of float coordinates near FLT_MAX would overflow
    // a float. A triangle whose area is negligible against its longest edge squared has no
    // direction to speak of (rounding decides it) and is "degenerate".
    std::vector<glm::dvec3> unit(triangle_count);
    std::vector<char> degenerate(triangle_count);
    for (size_t t = 0; t < triangle_count; ++t) {
        const glm::dvec3 a(positions[indices[3 * t]]), b(positions[indices[3 * t + 1]]),
            c(positions[indices[3 * t + 2]]);
        const glm::dvec3 n = glm::cross(b - a, c - a);
        const double length = glm::length(n);
        const double longest =
            std::max({glm::dot(b - a, b - a), glm::dot(c - b, c - b), glm::dot(a - c, a - c)});
        degenerate[t] = !(length > 1e-10 * longest) || !std::isfinite(length);
        unit[t] = degenerate[t] ? glm::dvec3(0.0) : n / length;
    }

    // Join corners across each edge whose two faces are within the crease angle. An edge used by
    // many triangles (non-manifold) is compared with a few neighbours only, to stay linear.
    // The uses are bucketed by their smaller position (a counting sort, linear) and only each
    // bucket, as small as a vertex's valence, is sorted.
    CornerGroups groups(corner_count);
    std::vector<uint32_t> bucket(position_count + 1, 0);
    for (size_t t = 0; t < triangle_count; ++t)
        if (!degenerate[t])
            for (int k = 0; k < 3; ++k)
                ++bucket[std::min(position_of(3 * t + k), position_of(3 * t + (k + 1) % 3)) + 1];
    for (size_t p = 0; p < position_count; ++p)
        bucket[p + 1] += bucket[p];
    std::vector<EdgeUse> uses(bucket[position_count]);
    std::vector<uint32_t> fill(bucket.begin(), bucket.end() - 1);
    for (size_t t = 0; t < triangle_count; ++t) {
        if (degenerate[t]) continue;
        for (int k = 0; k < 3; ++k) {
            const uint32_t p = position_of(3 * t + k), q = position_of(3 * t + (k + 1) % 3);
            uses[fill[std::min(p, q)]++] = {std::max(p, q), static_cast<uint32_t>(t)};
        }
    }
    const double cos_crease = std::cos(double(crease_degrees) * 3.14159265358979323846 / 180.0);
    auto corner_at = [&](uint32_t t, uint32_t position) {
        for (uint32_t k = 0; k < 3; ++k)
            if (position_of(3 * t + k) == position) return 3 * t + k;
        return 3 * t; // not reached: the edge is the triangle's own
    };
    constexpr size_t kWindow = 8;
    for (uint32_t p = 0; p < position_count; ++p) {
        std::sort(uses.begin() + bucket[p], uses.begin() + bucket[p + 1]);
        for (size_t begin = bucket[p], end = begin; begin < bucket[p + 1]; begin = end) {
            while (end < bucket[p + 1] && uses[end].other == uses[begin].other)
                ++end;
            const uint32_t q = uses[begin].other;
            for (size_t m = begin + 1; m < end; ++m)
                for (size_t n = m - std::min(m - begin, kWindow); n < m; ++n) {
                    const uint32_t s = uses[m].triangle, t = uses[n].triangle;
                    if (!(glm::dot(unit[s], unit[t]) > cos_crease)) continue;
                    groups.join(corner_at(s, p), corner_at(t, p));
                    groups.join(corner_at(s, q), corner_at(t, q));
                }
        }
    }
    // The corners of zero-area triangles at one position form one group of their own.
    std::vector<uint32_t> degenerate_group(position_count, UINT32_MAX);
    for (size_t t = 0; t < triangle_count; ++t) {
        if (!degenerate[t]) continue;
        for (uint32_t c = static_cast<uint32_t>(3 * t); c < 3 * t + 3; ++c) {
            uint32_t& first = degenerate_group[position_of(c)];
            if (first == UINT32_MAX) first = c;
            groups.join(first, c);
        }
    }

    // Number the groups 0, 1, ... in order of first use. A group's root is its smallest corner,
    // so it is numbered before any other corner of the group is met.
    std::vector<uint32_t> group_of(corner_count);
    std::vector<uint32_t> group_first; // each group's first corner
    for (uint32_t c = 0; c < corner_count; ++c) {
        const uint32_t root = groups.find(c);
        if (root == c) {
            group_of[c] = static_cast<uint32_t>(group_first.size());
            group_first.push_back(c);
        } else {
            group_of[c] = group_of[root];
        }
    }
    groups.parent = std::vector<uint32_t>(); // no longer needed: free it for what follows

    // Sums per group and, for zero-area corners, per position, each face weighted by its angle
    // at the corner: then how a quad was split into two triangles does not tilt the normal (an
    // area weight would favour the side whose quad gives the corner two triangles).
    std::vector<glm::dvec3> group_sum(group_first.size(), glm::dvec3(0.0));
    std::vector<glm::dvec3> position_sum(position_count, glm::dvec3(0.0));
    for (uint32_t c = 0; c < corner_count; ++c) {
        const uint32_t t = c / 3, k = c % 3;
        if (degenerate[t]) continue;
        const glm::dvec3 p(positions[indices[c]]);
        const glm::dvec3 e1 = glm::dvec3(positions[indices[3 * t + (k + 1) % 3]]) - p;
        const glm::dvec3 e2 = glm::dvec3(positions[indices[3 * t + (k + 2) % 3]]) - p;
        const double angle = std::atan2(glm::length(glm::cross(e1, e2)), glm::dot(e1, e2));
        group_sum[group_of[c]] += angle * unit[t];
        position_sum[position_of(c)] += angle * unit[t];
    }
    auto unit_or_zero = [](const glm::dvec3& v) {
        const double length = glm::length(v);
        return length > 0.0 && std::isfinite(length) ? v / length : glm::dvec3(0.0);
    };
    auto group_normal = [&](uint32_t group) {
        const uint32_t first = group_first[group];
        glm::dvec3 n = unit_or_zero(group_sum[group]);
        // Faces whose normals cancel (possible only in contrived fans): the first one's own.
        if (n == glm::dvec3(0.0)) n = unit[first / 3];
        if (n == glm::dvec3(0.0)) n = unit_or_zero(position_sum[position_of(first)]);
        if (n == glm::dvec3(0.0)) n = glm::dvec3(0.0, 1.0, 0.0); // no face here has an area
        return glm::vec3(n);
    };

    // One output vertex per (group, UV), in order of first use; triangles and corners keep
    // their order. Without UVs a group is a vertex.
    mesh.indices = std::move(group_of);
    size_t vertex_count = group_first.size();
    if (!uvs.empty()) {
        std::vector<OutputKey> keys(corner_count);
        for (uint32_t c = 0; c < corner_count; ++c) {
            const glm::vec2 uv = uvs[indices[c]];
            keys[c] = {mesh.indices[c], bits_of(uv.x), bits_of(uv.y)};
        }
        vertex_count = meshopt_generateVertexRemap(mesh.indices.data(), nullptr, corner_count,
                                                   keys.data(), corner_count, sizeof(OutputKey));
        // The remap replaced group numbers by vertex numbers; each vertex's group is in keys.
        mesh.vertices.resize(vertex_count);
        std::vector<char> done(vertex_count, 0);
        for (uint32_t c = 0; c < corner_count; ++c) {
            const uint32_t out = mesh.indices[c];
            if (done[out]) continue;
            done[out] = 1;
            mesh.vertices[out] = {positions[indices[c]], group_normal(keys[c].group),
                                  uvs[indices[c]]};
        }
        return mesh;
    }
    mesh.vertices.resize(vertex_count);
    for (uint32_t g = 0; g < vertex_count; ++g)
        mesh.vertices[g] = {positions[indices[group_first[g]]], group_normal(g), glm::vec2(0.0f)};
    return mesh;
}

} // namespace orrery
