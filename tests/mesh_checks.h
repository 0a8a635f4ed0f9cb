// Mesh checks shared by the geometry and patch tests: triangle corners and face normals, index
// and UV validity, and watertightness of a mesh welded by exact position.
#pragma once

#include "ir/mesh.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <map>
#include <utility>
#include <vector>

namespace orrery::test {

inline glm::vec3 corner(const Mesh& mesh, size_t triangle, int k) {
    return mesh.vertices[mesh.indices[triangle * 3 + k]].position;
}

// Twice the triangle's area, along its geometric normal.
inline glm::vec3 face_normal(const Mesh& mesh, size_t t) {
    return glm::cross(corner(mesh, t, 1) - corner(mesh, t, 0),
                      corner(mesh, t, 2) - corner(mesh, t, 0));
}

// Indices in range and a whole number of triangles.
inline ::testing::AssertionResult indices_valid(const Mesh& mesh) {
    if (mesh.indices.size() % 3 != 0)
        return ::testing::AssertionFailure() << mesh.indices.size() << " indices";
    for (size_t i = 0; i < mesh.indices.size(); ++i)
        if (mesh.indices[i] >= mesh.vertices.size())
            return ::testing::AssertionFailure() << "index " << i << " is " << mesh.indices[i]
                                                 << " of " << mesh.vertices.size() << " vertices";
    return ::testing::AssertionSuccess();
}

inline ::testing::AssertionResult uvs_in_unit_square(const Mesh& mesh) {
    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
        const glm::vec2 uv = mesh.vertices[i].uv;
        if (!(uv.x >= 0.0f && uv.x <= 1.0f && uv.y >= 0.0f && uv.y <= 1.0f))
            return ::testing::AssertionFailure()
                   << "vertex " << i << " uv (" << uv.x << ", " << uv.y << ")";
    }
    return ::testing::AssertionSuccess();
}

using Position = std::array<float, 3>;

inline Position key_of(glm::vec3 p) {
    p += glm::vec3(0.0f); // -0 and +0 are one position
    return {p.x, p.y, p.z};
}

// The mesh's indices with vertices welded by exact position value (so -0 and +0 are one).
inline std::vector<uint32_t> weld(const Mesh& mesh) {
    std::map<Position, uint32_t> ids;
    std::vector<uint32_t> remap(mesh.vertices.size());
    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
        auto inserted =
            ids.insert({key_of(mesh.vertices[i].position), static_cast<uint32_t>(ids.size())});
        remap[i] = inserted.first->second;
    }
    std::vector<uint32_t> welded;
    for (uint32_t index : mesh.indices)
        welded.push_back(remap[index]);
    return welded;
}

// Every directed edge (a, b) of welded vertex ids appears once and its reverse (b, a) once:
// each undirected edge is shared by exactly two triangles that run it in opposite directions.
inline ::testing::AssertionResult edges_manifold(const std::vector<uint32_t>& welded) {
    std::map<std::pair<uint32_t, uint32_t>, int> directed;
    for (size_t t = 0; t + 2 < welded.size(); t += 3) {
        for (int k = 0; k < 3; ++k) {
            const uint32_t a = welded[t + k], b = welded[t + (k + 1) % 3];
            if (a == b)
                return ::testing::AssertionFailure()
                       << "triangle " << t / 3 << " has two corners at one position";
            ++directed[{a, b}];
        }
    }
    for (const auto& [edge, count] : directed) {
        if (count != 1)
            return ::testing::AssertionFailure()
                   << "edge " << edge.first << "-" << edge.second << " is run " << count
                   << " times in one direction";
        if (!directed.count({edge.second, edge.first}))
            return ::testing::AssertionFailure()
                   << "edge " << edge.first << "-" << edge.second
                   << " has no triangle running it the other way (a hole)";
    }
    return ::testing::AssertionSuccess();
}

// Welded by exact position, closed and with consistent winding.
inline ::testing::AssertionResult watertight(const Mesh& mesh) {
    return edges_manifold(weld(mesh));
}

// A mesh's triangles as a set, by content: each triangle's three corners (position, normal and
// uv, bit for bit) turned so that the smallest comes first, which keeps its winding; the
// triangles sorted; FNV-1a of it all. Equal for two orders of the same triangles.
inline uint64_t triangle_set_digest(const Mesh& mesh) {
    using Corner = std::array<uint32_t, 8>;
    using Triangle = std::array<Corner, 3>;
    std::vector<Triangle> triangles;
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        Triangle triangle;
        for (int k = 0; k < 3; ++k)
            std::memcpy(triangle[k].data(), &mesh.vertices[mesh.indices[t + k]], sizeof(Vertex));
        std::rotate(triangle.begin(), std::min_element(triangle.begin(), triangle.end()),
                    triangle.end());
        triangles.push_back(triangle);
    }
    std::sort(triangles.begin(), triangles.end());
    uint64_t hash = 1469598103934665603ull;
    for (const Triangle& triangle : triangles)
        for (const Corner& corner : triangle)
            for (uint32_t word : corner)
                for (int byte = 0; byte < 4; ++byte) {
                    hash ^= (word >> (8 * byte)) & 0xffu;
                    hash *= 1099511628211ull;
                }
    return hash;
}

} // namespace orrery::test
