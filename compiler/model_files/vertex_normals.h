// Vertex normals for a model file that gives none: smooth across an edge whose two faces differ
// by less than a crease angle, split where they differ more.
//
// Takes positions, UVs and triangles and returns a Mesh; reads no file and knows no format.
// Triangles keep their order and their corners' order (counter-clockwise front faces, the
// course's convention): nothing is flipped or reordered.
#pragma once

#include "ir/mesh.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace orrery {

// Faces meeting at less than this are smoothed together; sharper creases stay sharp (a cube's
// faces are 90 degrees apart, a 16-sided cylinder's facets 22.5).
inline constexpr float kCreaseAngleDegrees = 60.0f;

// `positions` and `uvs` (empty: all zero) per input vertex; three indices per triangle, all in
// range. Corners are smoothed by position, not by index, so a vertex written twice (a triangle
// soup, or a UV seam) is still smooth across: at each position, the faces around it that are
// joined through edges within the crease angle share one normal: the mean of their normals,
// each weighted by the face's angle at that corner (so that how a quad was split into two
// triangles does not tilt it). Each output vertex is a position, one such normal and a UV; a
// position with faces on both sides of a crease gets a vertex on each side (so a cube from a
// soup keeps its flat faces). A zero-area triangle adds no weight; its corners
// take the mean of the other faces at their position, or +Y where every face there has no area,
// so every normal is finite and of unit length.
Mesh compute_vertex_normals(const std::vector<glm::vec3>& positions,
                            const std::vector<glm::vec2>& uvs, const std::vector<uint32_t>& indices,
                            float crease_degrees = kCreaseAngleDegrees);

} // namespace orrery
