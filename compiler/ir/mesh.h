// The mesh every compiler stage passes on: indexed triangles with unit normals and UVs, and the
// bounds of its positions. Part of ir/, the values between the stages.
//
// Plain data and two functions on it; no file access, no global state, nothing about XML or the
// blob. Front faces are counter-clockwise; UVs follow GL's convention (v = 0 at the bottom of an
// image).
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace orrery {

struct Vertex {
    glm::vec3 position{0.0f};
    glm::vec3 normal{0.0f, 1.0f, 0.0f};
    glm::vec2 uv{0.0f};
};

struct Mesh {
    std::vector<Vertex> vertices;
    std::vector<uint32_t> indices; // three per triangle
};

struct Bounds {
    glm::vec3 min{0.0f};
    glm::vec3 max{0.0f};
};

// Bounds of the vertex positions; all zero for an empty mesh.
Bounds mesh_bounds(const Mesh& mesh);

// Stores each distinct vertex (position, normal and uv bit for bit) once, keeping the triangles
// as they are (meshoptimizer's remap).
void weld_identical_vertices(Mesh& mesh);

} // namespace orrery
