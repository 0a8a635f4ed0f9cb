// Internal to gl/: the debug views drawn over the frame on request: the axes, every vertex
// normal, and the curves animated nodes run along. Each owns what it draws from and builds
// its program on first use (ProgramCache); a view whose program fails draws nothing.
#pragma once

#include "anim/node_animator.h"
#include "gl/gl_handles.h"
#include "gl/scene_buffers.h"
#include "gl/shaders.h"

#include <cstdint>
#include <vector>

namespace orrery {

// X, Y and Z from −100 to 100 in red, green and blue.
class AxesView {
  public:
    static AxesView make();
    // Returns the draw calls.
    uint32_t draw(ProgramCache& programs) const;

  private:
    gl::VertexArray empty_;
};

// A short line along every vertex normal of every command.
class NormalsView {
  public:
    // The lines' length: a fiftieth of the scene's extent.
    explicit NormalsView(const fb::Scene& scene);
    // With the command buffer bound as the indirect buffer; returns the draw calls.
    uint32_t draw(const SceneBuffers& buffers, ProgramCache& programs) const;

  private:
    float length_ = 0.1f;
};

// The Catmull-Rom curves, each a loop under its node's placement at the frame's time.
class PathsView {
  public:
    // Samples every curve once, in the space its op applies in.
    static PathsView upload(const fb::Scene& scene);
    // Draws every curve with `all` (--paths), else only those the scene asks to see; returns
    // the draw calls.
    uint32_t draw(ProgramCache& programs, const NodeAnimator& animator, double time,
                  bool all) const;

  private:
    // A curve: node `node`'s op `op` samples, at samples_[first .. first + count); `always`:
    // the scene asks for it (segments="N"), drawn without --paths too.
    struct Path {
        uint32_t node, op, first, count;
        bool always;
    };
    std::vector<Path> paths_;
    gl::Buffer samples_;
    gl::VertexArray array_;
};

} // namespace orrery
