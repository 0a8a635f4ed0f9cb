#include "flatten/camera_framing.h"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>

namespace orrery {

Camera frame_camera(const Camera& camera, const Bounds& bounds, bool has_bounds) {
    if (camera.has_position && camera.has_look_at) return camera;
    Camera out = camera;
    const glm::vec3 centre = has_bounds ? 0.5f * (bounds.min + bounds.max) : glm::vec3(0.0f);
    const float radius =
        has_bounds ? std::max(0.5f * glm::length(bounds.max - bounds.min), 1e-3f) : 1.0f;
    if (!camera.has_look_at) out.look_at = centre;
    if (!camera.has_position) {
        // 10% margin so the silhouette does not touch the frame's edge.
        const float half_fov = glm::radians(0.5f * out.fov_degrees);
        // A lookAt away from the bounds' centre needs the sphere around it to hold them all.
        const float reach = radius + glm::length(centre - out.look_at);
        const float distance = 1.1f * reach / std::sin(half_fov);
        out.position = out.look_at + distance * glm::normalize(glm::vec3(1.0f));
        // Keep the whole scene between the clip planes.
        out.far = std::max(out.far, distance + 2.0f * reach);
    }
    out.has_position = out.has_look_at = true;
    return out;
}

} // namespace orrery
