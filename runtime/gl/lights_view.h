// Internal to gl/: the lights debug view. Each light that is on, in its diffuse colour: a
// point or spot light as a small three-axis cross at its position, a spot also with an arrow
// along its axis and its cone at the cutoff (eight edges and the rim; a soft edge's outer cone
// too, in half the colour), and a directional light as an arrow that ends at the scene's
// centre, pointing the way its light travels.
#pragma once

#include "blob/blob.h"
#include "gl/debug_lines.h"
#include "orrery_generated.h"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace orrery {

// The sizes of a light's lines, as fractions of the scene's extent (scene_extent): the cross's
// half size, and an arrow's and a cone's length (the farthest any line reaches from the light).
inline constexpr float kLightMarkerFraction = 0.04f;
inline constexpr float kLightArrowFraction = 0.2f;

class LightsView {
  public:
    explicit LightsView(const fb::Scene& scene);
    // Appends the lines of every light in `light_mask` (bit i: light i), placed under
    // `worlds` (the nodes' world matrices at the frame's time).
    void add_lines(const fb::Scene& scene, const std::vector<glm::mat4>& worlds,
                   uint32_t light_mask, DebugLines& lines) const;

  private:
    float marker_ = kLightMarkerFraction;
    float arrow_ = kLightArrowFraction;
    glm::vec3 centre_{0.0f};
};

} // namespace orrery
