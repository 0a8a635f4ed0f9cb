// Bezier patches: the course's .patch file (a patch count, the patches' control point indices,
// a point count, the points) and its tessellation into an indexed mesh.
#pragma once

#include "ir/mesh.h"

#include "result.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace orrery {

struct PatchSet {
    std::vector<std::array<uint32_t, 16>> patches; // control point indices, row by row
    std::vector<glm::vec3> points;
};

// Parses .patch text: a patch count, one line of 16 comma- or space-separated indices per
// patch, a point count, one "x, y, z" line per point. Tolerates tabs, blank lines, CRLF and a
// missing final newline; "//", "#" and "<-" start a comment anywhere on a line (a line that is
// only a comment counts as blank), and a patch line's 16 indices may be followed by any words.
// An error says what is wrong and on which line (1-based).
Result<PatchSet> parse_patch_file(const std::string& text);

// Each patch becomes a (tessellation + 1)² grid of samples over (u, v) ∈ [0,1]², u running
// down the rows of control points and v along them. Normals are ∂B/∂v × ∂B/∂u normalised (outwards
// for the course's patch files); where that vanishes (a row of repeated control points, as at the
// teapot's lid and bottom) the normal is taken a little inside the patch instead, so every normal
// is finite and unit. UV is (v, 1 − u), the patch's own parameters. Vertices equal in position,
// normal and UV are stored once; positions along an edge two patches share are computed from the
// same control points in the same order and are bit-identical, so the surface has no cracks.
Mesh tessellate_patches(const PatchSet& set, int tessellation);

// What tessellate_patches will make, found without storing it: its vertex count once identical
// vertices are welded, and the bounds of its positions.
struct PatchPlan {
    uint64_t vertex_count = 0;
    Bounds bounds;
};
PatchPlan plan_patches(const PatchSet& set, int tessellation);

// Writes tessellate_patches' mesh into vertices[0 .. plan_patches().vertex_count) and
// indices[0 .. 3 · patch_triangle_count()): write_blob hands it the blob's own arrays.
void tessellate_patches_into(const PatchSet& set, int tessellation, Vertex* vertices,
                             uint32_t* indices);

// Triangles tessellate_patches will make.
uint64_t patch_triangle_count(const PatchSet& set, int tessellation);

} // namespace orrery
