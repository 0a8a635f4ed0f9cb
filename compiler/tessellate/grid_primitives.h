// Internal to tessellate/: every primitive but the Bezier patch, as a grid whose size is known
// before it is tessellated, so that it can be tessellated straight into its final place (the
// blob's arrays) and its bounds found without storing it. Each is implemented in the primitive's
// own file; make_* (primitives.h) tessellates one into a Mesh.
//
// Cells are written in strips (grid_strips.h), which is the vertex-cache order the GPU wants;
// which diagonal splits each quad and each triangle's winding are those the course's reference
// images show (docs/3d-format.md), whatever the order.
#pragma once

#include "tessellate/grid_target.h"

#include <cstdint>

namespace orrery {

struct PlaneGrid {
    float length;
    int divisions;
    uint64_t vertex_count() const;
    uint64_t triangle_count() const;
    void tessellate(const GridTarget& target) const;
};

struct BoxGrid {
    float length;
    int divisions;
    uint64_t vertex_count() const;
    uint64_t triangle_count() const;
    void tessellate(const GridTarget& target) const;
};

struct SphereGrid {
    float radius;
    int slices, stacks;
    uint64_t vertex_count() const;
    uint64_t triangle_count() const;
    void tessellate(const GridTarget& target) const;
};

struct ConeGrid {
    float radius, height;
    int slices, stacks;
    uint64_t vertex_count() const;
    uint64_t triangle_count() const;
    void tessellate(const GridTarget& target) const;
};

struct TorusGrid {
    float radius, tube_radius;
    int slices, stacks;
    uint64_t vertex_count() const;
    uint64_t triangle_count() const;
    void tessellate(const GridTarget& target) const;
};

struct CylinderGrid {
    float radius, height;
    int slices, stacks;
    uint64_t vertex_count() const;
    uint64_t triangle_count() const;
    void tessellate(const GridTarget& target) const;
};

// A ring, or a disc when inner is 0.
struct RingGrid {
    float inner, outer;
    int slices;
    uint64_t vertex_count() const;
    uint64_t triangle_count() const;
    void tessellate(const GridTarget& target) const;
};

// The grid tessellated into a new Mesh.
template <typename Grid> Mesh make_grid_mesh(const Grid& grid) {
    Mesh mesh;
    mesh.vertices.resize(grid.vertex_count());
    mesh.indices.resize(3 * grid.triangle_count());
    grid.tessellate({mesh.vertices.data(), mesh.indices.data(), nullptr});
    return mesh;
}

template <typename Grid> Bounds grid_bounds(const Grid& grid) {
    Bounds bounds;
    grid.tessellate({nullptr, nullptr, &bounds});
    return bounds;
}

} // namespace orrery
