// A blob's Curve op at a time, with the frame it asks for: the course's carried frame when the
// blob bakes one for the op (course_frames), the time's own frame otherwise.
#pragma once

#include "orrery_generated.h"

#include <glm/mat4x4.hpp>

#include <cstdint>
#include <vector>

namespace orrery {

// Per anim op: its entry in the scene's course_frames, or -1 (all -1 without the table).
std::vector<int32_t> course_frames_by_op(const fb::Scene& scene);

// Op number `op`'s entry in the scene's course_frames, or -1: a search, for callers that do
// not keep course_frames_by_op's table.
int32_t course_frames_of(const fb::Scene& scene, uint32_t op);

// The Curve op `op` at `time`; `frames` is its course_frames_by_op entry.
glm::mat4 curve_op_matrix(const fb::Scene& scene, const fb::AnimOp& op, int32_t frames,
                          double time);

} // namespace orrery
