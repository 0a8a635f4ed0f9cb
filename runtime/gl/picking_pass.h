// Internal to gl/: the ID pass and the selection's outline.
//
// The ID pass draws every draw's index + 1 (0: nothing) into an offscreen R32UI target, filled,
// depth-tested and back faces culled, so a wireframe model is picked by its triangles too.
// Picking reads it back; the outline draws the selected draws alone into it (all of them,
// hidden parts too) and then, over the frame, every pixel just outside that mask. Owns the
// target, remade when the size changes. Leaves the caller's framebuffer bound.
#pragma once

#include "gl/frame.h"
#include "gl/gl_handles.h"
#include "gl/scene_buffers.h"
#include "gl/shaders.h"

#include <cstdint>
#include <vector>

namespace orrery {

class PickingPass {
  public:
    // The ID image of `params` (row 0 at the top), with the scene's buffers uploaded for it
    // and bound; empty when the target or the program cannot be had.
    std::vector<uint32_t> ids(const SceneBuffers& buffers, ProgramCache& programs,
                              const FrameParams& params);
    // The ID at pixel (x, y), counted from the top-left, inside the viewport; 0 for none.
    uint32_t id_at(const SceneBuffers& buffers, ProgramCache& programs, const FrameParams& params,
                   int x, int y);
    // Outlines params.selection over the bound framebuffer; returns the draw calls.
    uint32_t draw_outline(const SceneBuffers& buffers, ProgramCache& programs,
                          const FrameParams& params);

  private:
    // The target at width x height, (re)made when the size changes; false if incomplete.
    bool bind_target(int width, int height);
    // Draws `params`'s draws (or only its selection) with the ID program into the bound target.
    void draw_ids(const SceneBuffers& buffers, ProgramCache& programs, const FrameParams& params,
                  bool selection_only) const;

    gl::Texture ids_;
    gl::Renderbuffer depth_;
    gl::Framebuffer framebuffer_;
    int width_ = 0, height_ = 0;
    gl::VertexArray empty_; // the outline's
};

} // namespace orrery
