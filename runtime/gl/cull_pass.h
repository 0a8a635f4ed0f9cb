// Internal to gl/: GPU frustum culling. A compute pass tests every draw's mesh bounds against
// the camera and writes, per batch, the visible commands (in their order) and their count; the
// batch loop then draws them with glMultiDrawElementsIndirectCount. Owns the pass's buffers,
// made the first time culling is asked for.
#pragma once

#include "gl/gl_handles.h"
#include "gl/scene_buffers.h"
#include "gl/shaders.h"

#include <cstdint>

namespace orrery {

class CullPass {
  public:
    // Whether the pass can run: the context has ARB_indirect_parameters and the program
    // builds. The first call makes the buffers, for the blob `buffers` came from.
    bool available(const fb::Scene& scene, ProgramCache& programs);
    // Culls every batch under the uploaded camera, then binds the visible commands as the
    // indirect buffer and the counts as the parameter buffer. Only after available().
    void run(const SceneBuffers& buffers, ProgramCache& programs) const;
    // Draws batch `index`'s visible commands (its program and vertex format bound).
    static void draw_batch(const BatchRange& batch, size_t index);

  private:
    enum class State { Untried, Ready, Absent };
    State state_ = State::Untried;
    gl::Buffer batches_, visible_, counts_;
};

} // namespace orrery
