// Internal to gl/: the local axes a scene asks to see on its models (<model axis="SIZE">), X
// red, Y green, Z blue, each SIZE long in the model's own units, from its origin under its
// node's world matrix. Always drawn: the scene, not a viewer key, asks for them.
#pragma once

#include "gl/debug_lines.h"
#include "orrery_generated.h"

#include <glm/mat4x4.hpp>

#include <vector>

namespace orrery {

// Appends the axes of every draw with a non-zero draw_axes entry (none when the table is absent).
void add_model_axes(const fb::Scene& scene, const std::vector<glm::mat4>& worlds,
                    DebugLines& lines);

} // namespace orrery
