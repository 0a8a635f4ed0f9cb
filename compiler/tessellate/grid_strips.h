// Internal to tessellate/: the order in which grid primitives write their cells and vertices,
// so that they come out ready for the GPU's post-transform vertex cache and need no reordering.
//
// Reordering every generated mesh with meshopt_optimizeVertexCache afterwards would take longer
// than the rest of compiling a dense primitive. A grid has a good order by construction: its cells
// visited in strips kStripWidth cells wide, each strip one line of cells after another. Drawing a
// line of a strip fetches the kStripWidth + 1 vertices of its far side and reuses those of its
// near side, fetched by the line before, so about (kStripWidth + 1) / (2 · kStripWidth) vertices
// are transformed per triangle: 0.58 for 6, against 0.63 for meshoptimizer's order of a large
// grid (ACMR with a FIFO cache of 16 entries, as meshopt_analyzeVertexCache models it). Strips
// run down the grid's columns, or along its rows when it has few of them (a cone of 16 slices
// and 4 stacks), whichever reloads fewer vertices where strips meet.
//
// Vertices are numbered in the order the strips first use them: strip by strip, each strip's
// new vertices line by line. So the vertex buffer is read front to back as the triangles are
// drawn, as meshopt_optimizeVertexFetch would have arranged it.
#pragma once

#include <algorithm>
#include <cstdint>

namespace orrery {

// Two lines of a strip, kStripWidth + 1 vertices each, and the vertex a cap adds beside them (a
// sphere's pole, a cone's apex) must fit in a cache of 16: 6 is the widest that does. (At 7 a
// strip along a sphere's rows misses every vertex it should reuse: 1.1 per triangle.)
constexpr uint32_t kStripWidth = 6;

// A grid of `columns` cells across (columns + 1 vertices) and `vertex_rows` vertices down; vertex
// (column, row). Its strips go across lanes (columns, or rows when `along_rows`) and down depth.
struct StripGrid {
    uint32_t columns = 0;
    uint32_t vertex_rows = 0;
    bool along_rows = false;

    uint32_t vertex_count() const { return (columns + 1) * vertex_rows; }
    // Lanes are the cells a strip is kStripWidth of; depth, the vertices along each lane.
    uint32_t lane_cells() const { return along_rows ? vertex_rows - 1 : columns; }
    uint32_t depth() const { return along_rows ? columns + 1 : vertex_rows; }
    uint32_t strip_count() const { return (lane_cells() + kStripWidth - 1) / kStripWidth; }
};

// The grid, with its strips the way that loads fewer vertices: every strip after the first loads
// its first lane again.
inline StripGrid strip_grid(uint32_t columns, uint32_t vertex_rows) {
    StripGrid grid{columns, vertex_rows, false};
    const uint64_t rows = vertex_rows - 1;
    const uint64_t down =
        uint64_t(vertex_rows) * (columns + (columns + kStripWidth - 1) / kStripWidth);
    const uint64_t along = uint64_t(columns + 1) * (rows + (rows + kStripWidth - 1) / kStripWidth);
    grid.along_rows = rows > 0 && along < down;
    return grid;
}

// The first lane of vertices that strip s numbers, and how many it numbers.
inline uint32_t strip_first_lane(uint32_t s) {
    return s == 0 ? 0 : s * kStripWidth + 1;
}
inline uint32_t strip_new_lanes(const StripGrid& grid, uint32_t s) {
    return std::min((s + 1) * kStripWidth, grid.lane_cells()) + 1 - strip_first_lane(s);
}

// The index of vertex (lane, depth).
inline uint32_t strip_vertex_index(const StripGrid& grid, uint32_t lane, uint32_t depth) {
    const uint32_t s = lane == 0 ? 0 : (lane - 1) / kStripWidth;
    const uint32_t first = strip_first_lane(s);
    return first * grid.depth() + depth * strip_new_lanes(grid, s) + (lane - first);
}

// The index of vertex (column, row).
inline uint32_t grid_vertex(const StripGrid& grid, uint32_t column, uint32_t row) {
    return grid.along_rows ? strip_vertex_index(grid, row, column)
                           : strip_vertex_index(grid, column, row);
}

// Calls vertex(column, row) for every vertex of the grid, in the order they are numbered.
template <typename F> void for_each_strip_vertex(const StripGrid& grid, F&& vertex) {
    for (uint32_t s = 0; s < grid.strip_count(); ++s) {
        const uint32_t first = strip_first_lane(s), width = strip_new_lanes(grid, s);
        for (uint32_t depth = 0; depth < grid.depth(); ++depth)
            for (uint32_t lane = first; lane < first + width; ++lane)
                grid.along_rows ? vertex(depth, lane) : vertex(lane, depth);
    }
}

// Calls cell(column, row, a, b, c, d) for every cell, strip by strip, with its corners' indices:
// a (column, row), b (column + 1, row), c (column + 1, row + 1), d (column, row + 1). A sphere's
// poles and a cone's apex close the grid with a triangle per column below row 0 and above the
// last row: south(column, a, b) and north(column, d, c) are called for those with the corners on
// the grid, where they keep the cache warm: as a line of their own at the start and end of each
// strip down the columns, or with their column's cells in a strip along the rows.
template <typename Cell, typename South, typename North>
void for_each_strip_cell(const StripGrid& grid, Cell&& cell, South&& south, North&& north) {
    if (grid.vertex_rows == 1) { // no cells: only the caps, both beside each column
        for (uint32_t column = 0; column < grid.columns; ++column) {
            south(column, column, column + 1);
            north(column, column, column + 1);
        }
        return;
    }
    const uint32_t strips = grid.strip_count(), depth = grid.depth();
    for (uint32_t s = 0; s < strips; ++s) {
        // Corner lane k of the strip is vertex base[k] + depth · stride[k]: lane 0 belongs to
        // the strip before (its last lane), the others were numbered with this strip.
        const uint32_t first_cell = s * kStripWidth;
        const uint32_t cells = std::min(kStripWidth, grid.lane_cells() - first_cell);
        uint32_t base[kStripWidth + 1], stride[kStripWidth + 1];
        for (uint32_t k = 0; k <= cells; ++k) {
            const uint32_t lane = first_cell + k;
            const uint32_t owner = lane < strip_first_lane(s) ? s - 1 : s;
            base[k] = strip_first_lane(owner) * depth + (lane - strip_first_lane(owner));
            stride[k] = strip_new_lanes(grid, owner);
        }
        auto at = [&](uint32_t k, uint32_t d) { return base[k] + d * stride[k]; };
        if (grid.along_rows) { // lanes are rows, depth is columns
            for (uint32_t d = 0; d + 1 < depth; ++d) {
                if (s == 0) south(d, at(0, d), at(0, d + 1));
                for (uint32_t k = 0; k < cells; ++k)
                    cell(d, first_cell + k, at(k, d), at(k, d + 1), at(k + 1, d + 1), at(k + 1, d));
                if (s + 1 == strips) north(d, at(cells, d), at(cells, d + 1));
            }
        } else { // lanes are columns, depth is rows
            for (uint32_t k = 0; k < cells; ++k)
                south(first_cell + k, at(k, 0), at(k + 1, 0));
            for (uint32_t d = 0; d + 1 < depth; ++d)
                for (uint32_t k = 0; k < cells; ++k)
                    cell(first_cell + k, d, at(k, d), at(k + 1, d), at(k + 1, d + 1), at(k, d + 1));
            for (uint32_t k = 0; k < cells; ++k)
                north(first_cell + k, at(k, depth - 1), at(k + 1, depth - 1));
        }
    }
}

template <typename Cell> void for_each_strip_cell(const StripGrid& grid, Cell&& cell) {
    auto none = [](uint32_t, uint32_t, uint32_t) {};
    for_each_strip_cell(grid, cell, none, none);
}

} // namespace orrery
