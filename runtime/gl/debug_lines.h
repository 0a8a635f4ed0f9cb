// Internal to gl/: coloured world-space lines that a debug view (lights, frames) lays over the
// frame. The views append their lines each frame; draw() uploads them into one buffer that
// grows as needed (kept between frames) and draws them in one call, over everything.
#pragma once

#include "gl/gl_handles.h"
#include "gl/shaders.h"
#include "orrery_generated.h"

#include <glm/vec3.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace orrery {

// The length of the scene's bounds' diagonal (at least 1e-3): what the views scale their
// markers by, so that they read the same in a scene of any size.
float scene_extent(const fb::Scene& scene);

class DebugLines {
  public:
    static DebugLines make();
    void clear() { vertices_.clear(); }
    void add(const glm::vec3& from, const glm::vec3& to, const glm::vec3& color);
    // Lines added since clear(), two vertices each.
    size_t count() const { return vertices_.size() / 2; }
    // Uploads and draws the lines without the depth test (a light or a node's origin is often
    // inside a model); returns the draw calls.
    uint32_t draw(ProgramCache& programs);

  private:
    struct Vertex {
        glm::vec3 position;
        glm::vec3 color;
    };
    std::vector<Vertex> vertices_;
    gl::Buffer buffer_;
    size_t capacity_ = 0; // vertices buffer_ holds
    gl::VertexArray array_;
};

} // namespace orrery
