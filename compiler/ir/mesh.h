// Geometry: indexed triangle meshes with unit normals and UVs, and the primitives that make them.
//
// Every function here takes its parameters and returns a Mesh by value: no file access beyond
// the .3d reader and writer, no global state, nothing about XML or the blob. Front faces are
// counter-clockwise; UVs follow GL's convention (v = 0 at the bottom of an image).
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
