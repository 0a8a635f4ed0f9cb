// Cameras: the scene's camera as the blob gives it, and the two interactive cameras of the
// viewer (FPS and orbit). Pure maths on plain values: no GL, no window, testable alone.
//
// Both interactive cameras start exactly at the scene's view and keep the scene's up vector
// as "up"; yaw turns about it and pitch stops short of it so the view never flips.
#pragma once

#include "orrery_generated.h"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace orrery {

struct CameraPose {
    glm::vec3 position{0.0f, 0.0f, 5.0f};
    glm::vec3 target{0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
};

CameraPose scene_camera_pose(const fb::Camera& camera);
glm::mat4 view_matrix(const CameraPose& pose);
// gluPerspective with the camera's vertical fov, near and far, for a viewport of width×height.
glm::mat4 projection_matrix(const fb::Camera& camera, int width, int height);

// Walks: moves along where it looks, turns with the mouse.
struct FpsCamera {
    glm::vec3 position{0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float yaw = 0.0f;   // radians about `up`
    float pitch = 0.0f; // radians above the plane perpendicular to `up`

    static FpsCamera from_pose(const CameraPose& pose);
    glm::vec3 forward() const;
    // Moves by `forward`, `right` and `upward` units in the camera's frame (up is world up).
    void move(float forward_amount, float right_amount, float upward_amount);
    void turn(float yaw_delta, float pitch_delta);
    CameraPose pose() const;
};

// Circles a target: drag to orbit, wheel to zoom.
struct OrbitCamera {
    glm::vec3 target{0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float distance = 5.0f;
    float yaw = 0.0f;
    float pitch = 0.0f;

    static OrbitCamera from_pose(const CameraPose& pose);
    void orbit(float yaw_delta, float pitch_delta);
    // Positive steps move closer; each step is 10% of the distance.
    void zoom(float steps);
    CameraPose pose() const;
};

} // namespace orrery
