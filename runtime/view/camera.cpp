#include "view/camera.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtx/quaternion.hpp>

#include <algorithm>
#include <cmath>

namespace orrery {
namespace {

// Pitch stays this far from straight up or down, where yaw would lose its meaning.
constexpr float kPitchLimit = 1.55f;

// Rotation from the Y-up frame that yaw and pitch are measured in to the scene's frame.
glm::quat frame_of(const glm::vec3& up) {
    return glm::rotation(glm::vec3(0.0f, 1.0f, 0.0f), glm::normalize(up));
}

glm::vec3 direction(const glm::vec3& up, float yaw, float pitch) {
    const glm::vec3 local(std::cos(pitch) * std::sin(yaw), std::sin(pitch),
                          std::cos(pitch) * std::cos(yaw));
    return frame_of(up) * local;
}

void angles_of(const glm::vec3& up, const glm::vec3& dir, float& yaw, float& pitch) {
    const glm::vec3 local = glm::inverse(frame_of(up)) * glm::normalize(dir);
    // atan2 keeps its precision near the poles, where asin loses it.
    pitch = std::atan2(local.y, std::hypot(local.x, local.z));
    yaw = std::atan2(local.x, local.z);
}

glm::vec3 safe_direction(const glm::vec3& from, const glm::vec3& to) {
    const glm::vec3 d = to - from;
    return glm::length(d) > 1e-6f ? glm::normalize(d) : glm::vec3(0.0f, 0.0f, -1.0f);
}

} // namespace

CameraPose scene_camera_pose(const fb::Camera& c) {
    return {{c.position().x(), c.position().y(), c.position().z()},
            {c.look_at().x(), c.look_at().y(), c.look_at().z()},
            {c.up().x(), c.up().y(), c.up().z()}};
}

glm::mat4 view_matrix(const CameraPose& pose) {
    return glm::lookAt(pose.position, pose.target, pose.up);
}

glm::mat4 projection_matrix(const fb::Camera& camera, int width, int height) {
    const float aspect = static_cast<float>(std::max(width, 1)) / std::max(height, 1);
    return glm::perspective(glm::radians(camera.fov_y_degrees()), aspect, camera.near(),
                            camera.far());
}

FpsCamera FpsCamera::from_pose(const CameraPose& pose) {
    FpsCamera c;
    c.position = pose.position;
    c.up = glm::normalize(pose.up);
    angles_of(c.up, safe_direction(pose.position, pose.target), c.yaw, c.pitch);
    return c;
}

glm::vec3 FpsCamera::forward() const {
    return direction(up, yaw, pitch);
}

void FpsCamera::move(float forward_amount, float right_amount, float upward_amount) {
    const glm::vec3 f = forward();
    const glm::vec3 right = glm::normalize(glm::cross(f, up));
    position += forward_amount * f + right_amount * right + upward_amount * up;
}

void FpsCamera::turn(float yaw_delta, float pitch_delta) {
    yaw += yaw_delta;
    pitch = std::clamp(pitch + pitch_delta, -kPitchLimit, kPitchLimit);
}

CameraPose FpsCamera::pose() const {
    return {position, position + forward(), up};
}

OrbitCamera OrbitCamera::from_pose(const CameraPose& pose) {
    OrbitCamera c;
    c.target = pose.target;
    c.up = glm::normalize(pose.up);
    c.distance = std::max(glm::length(pose.position - pose.target), 1e-3f);
    angles_of(c.up, safe_direction(pose.target, pose.position), c.yaw, c.pitch);
    return c;
}

void OrbitCamera::orbit(float yaw_delta, float pitch_delta) {
    yaw += yaw_delta;
    pitch = std::clamp(pitch + pitch_delta, -kPitchLimit, kPitchLimit);
}

void OrbitCamera::zoom(float steps) {
    distance = std::max(distance * std::pow(0.9f, steps), 1e-3f);
}

CameraPose OrbitCamera::pose() const {
    return {target + distance * direction(up, yaw, pitch), target, up};
}

} // namespace orrery
