#include "gl/model_axes_view.h"

namespace orrery {

void add_model_axes(const fb::Scene& scene, const std::vector<glm::mat4>& worlds,
                    DebugLines& lines) {
    if (!scene.draw_axes()) return;
    for (uint32_t d = 0; d < scene.draw_axes()->size(); ++d) {
        const float length = scene.draw_axes()->Get(d);
        const uint32_t node = scene.draws()->Get(d)->node();
        if (length == 0.0f || node >= worlds.size()) continue;
        // Under the world matrix, so that the axes scale and turn with the model.
        const glm::mat4& world = worlds[node];
        const glm::vec3 origin(world[3]);
        for (int axis = 0; axis < 3; ++axis) {
            glm::vec3 color(0.0f);
            color[axis] = 1.0f;
            lines.add(origin, origin + length * glm::vec3(world[axis]), color);
        }
    }
}

} // namespace orrery
