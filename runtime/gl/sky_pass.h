// Internal to gl/: the skybox pass. One triangle over the whole screen, drawn first and
// writing no depth, so everything after it draws over it. Owns the cube map.
#pragma once

#include "blob/blob.h"
#include "gl/gl_handles.h"
#include "gl/shaders.h"

#include <cstdint>

namespace orrery {

class SkyPass {
  public:
    // The blob's skybox as a cube map; a pass that draws nothing when the blob has none.
    static SkyPass upload(const BlobView& blob);
    // Draws the sky, if there is one, with the scene's buffers bound; returns the draw calls.
    uint32_t draw(ProgramCache& programs) const;

  private:
    gl::Texture cube_; // none: the blob has no skybox
    gl::VertexArray empty_;
};

} // namespace orrery
