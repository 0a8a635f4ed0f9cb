// The reference overlay of `orrery view --reference`: a screenshot laid over the frame on the
// GPU, in the same whole-level arithmetic as reference_overlay.cpp's overlay_image (`orrery
// render --overlay`), so that the viewer's picture is the headless one. One triangle over the
// screen reads a copy of the frame and the screenshot; nothing is decoded here (the caller
// hands in RGBA8 pixels). Owns its textures and program; destroy it while its context is
// current.
#pragma once

#include "gl/gl_handles.h"
#include "reference/overlay_mode.h"
#include "result.h"

#include <cstdint>

namespace orrery {

class ReferencePass {
  public:
    // Uploads `rgba` (width × height RGBA8, top row first) once and builds the program; the
    // error says why the program did not build.
    static Result<ReferencePass> create(const uint8_t* rgba, int width, int height);

    // Lays the reference over the frame in the bound framebuffer (width × height, read from
    // the bound read framebuffer): `mode` Flicker draws the reference alone. A frame of another
    // size than the reference gets it scaled. Leaves depth testing and culling off and the
    // polygon mode filled, as a pass after the scene may expect nothing of them.
    void draw(OverlayMode mode, float opacity, int width, int height);

  private:
    ReferencePass() = default;
    gl::Program program_;
    gl::Texture reference_;
    gl::Texture frame_; // the frame copied before the overlay, remade when the size changes
    int frame_width_ = 0, frame_height_ = 0;
    gl::VertexArray empty_;
};

} // namespace orrery
