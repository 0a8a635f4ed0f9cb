// Internal to gl/: the frames debug view. Every animated node (one with time-dependent ops), or
// with a selection those that move it, gets its local axes at its world origin, X red, Y green, Z
// blue; and along every curve it runs, the curve's align frame (X the tangent, Y up, Z the side) at
// kCurveFrames points, as <translate align="true"> would turn a model there.
#pragma once

#include "anim/node_animator.h"
#include "blob/blob.h"
#include "gl/debug_lines.h"
#include "orrery_generated.h"

#include <cstdint>
#include <vector>

namespace orrery {

// Align frames drawn along each curve.
inline constexpr int kCurveFrames = 16;
// Each axis's length, as a fraction of the scene's extent (scene_extent).
inline constexpr float kFrameAxisFraction = 0.08f;

class FramesView {
  public:
    explicit FramesView(const fb::Scene& scene);
    // Appends the axes of every animated node and the frames along its curves at `time`
    // (the animator evaluated at it); with a `selection` (draw indices), only those of the
    // animated groups that move the selected models (each one's nearest animated ancestor).
    void add_lines(const fb::Scene& scene, const NodeAnimator& animator, double time,
                   BlobSpan<uint32_t> selection, DebugLines& lines) const;

  private:
    void add_node(const fb::Scene& scene, const NodeAnimator& animator, double time, uint32_t n,
                  DebugLines& lines) const;
    float length_ = kFrameAxisFraction;  // each axis's length, in world units
    std::vector<int32_t> course_frames_; // per anim op, course_frames_by_op's entry
};

} // namespace orrery
