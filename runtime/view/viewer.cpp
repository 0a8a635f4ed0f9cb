#include "view/viewer.h"

#include "gl/renderer.h"
#include "view/camera.h"

#include <epoxy/gl.h>
// epoxy provides the GL declarations; GLFW must not include its own.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <glm/geometric.hpp>

#include <cstdio>
#include <iostream>

namespace orrery {
namespace {

constexpr float kMouseRadiansPerPixel = 0.005f;

enum class CameraMode { Fps, Orbit };

// Everything the callbacks touch, reached through the window's user pointer.
struct ViewerState {
    const fb::Scene* scene = nullptr;
    CameraPose home;
    CameraMode mode = CameraMode::Orbit;
    FpsCamera fps;
    OrbitCamera orbit;
    float speed = 1.0f; // FPS units per second
    bool axes = false;
    bool dragging = false;
    double last_x = 0.0, last_y = 0.0;

    void reset() {
        fps = FpsCamera::from_pose(home);
        orbit = OrbitCamera::from_pose(home);
        // A walking speed that crosses the view distance in about five seconds.
        speed = std::max(glm::length(home.position - home.target) / 5.0f, 0.1f);
    }
    CameraPose pose() const { return mode == CameraMode::Fps ? fps.pose() : orbit.pose(); }
};

ViewerState& state_of(GLFWwindow* window) {
    return *static_cast<ViewerState*>(glfwGetWindowUserPointer(window));
}

void on_key(GLFWwindow* window, int key, int, int action, int) {
    if (action != GLFW_PRESS) return;
    ViewerState& s = state_of(window);
    switch (key) {
    case GLFW_KEY_ESCAPE:
        glfwSetWindowShouldClose(window, GLFW_TRUE);
        break;
    case GLFW_KEY_C:
        // Switch without a jump: the new camera starts where the old one is.
        if (s.mode == CameraMode::Fps) {
            s.orbit = OrbitCamera::from_pose({s.fps.position, s.orbit.target, s.fps.up});
            s.mode = CameraMode::Orbit;
        } else {
            s.fps = FpsCamera::from_pose(s.orbit.pose());
            s.mode = CameraMode::Fps;
        }
        std::cout << (s.mode == CameraMode::Fps ? "camera: FPS\n" : "camera: orbit\n");
        break;
    case GLFW_KEY_R:
        s.reset();
        break;
    case GLFW_KEY_X:
        s.axes = !s.axes;
        break;
    default:
        break;
    }
}

void on_mouse_button(GLFWwindow* window, int button, int action, int) {
    ViewerState& s = state_of(window);
    if (button != GLFW_MOUSE_BUTTON_LEFT) return;
    s.dragging = action == GLFW_PRESS;
    glfwGetCursorPos(window, &s.last_x, &s.last_y);
}

void on_cursor(GLFWwindow* window, double x, double y) {
    ViewerState& s = state_of(window);
    if (!s.dragging) return;
    const float dx = static_cast<float>(x - s.last_x) * kMouseRadiansPerPixel;
    const float dy = static_cast<float>(y - s.last_y) * kMouseRadiansPerPixel;
    s.last_x = x;
    s.last_y = y;
    if (s.mode == CameraMode::Fps)
        s.fps.turn(-dx, -dy);
    else
        s.orbit.orbit(-dx, dy);
}

void on_scroll(GLFWwindow* window, double, double dy) {
    ViewerState& s = state_of(window);
    if (s.mode == CameraMode::Orbit)
        s.orbit.zoom(static_cast<float>(dy));
    else
        s.speed *= dy > 0 ? 1.25f : 0.8f;
}

void move_fps(GLFWwindow* window, ViewerState& s, float dt) {
    auto held = [&](int key) { return glfwGetKey(window, key) == GLFW_PRESS ? 1.0f : 0.0f; };
    const float step = s.speed * dt;
    s.fps.move(step * (held(GLFW_KEY_W) - held(GLFW_KEY_S)),
               step * (held(GLFW_KEY_D) - held(GLFW_KEY_A)),
               step * (held(GLFW_KEY_SPACE) - held(GLFW_KEY_LEFT_SHIFT)));
}

void print_controls() {
    std::cout << "controls: C camera FPS/orbit, left-drag look/orbit, WASD move, Space/Shift "
                 "up/down,\n          wheel zoom (orbit) or speed (FPS), R reset, X axes, Esc "
                 "quit\n";
}

} // namespace

int run_viewer(const Blob& blob, const std::string& title, const ViewerOptions& options) {
    if (!glfwInit()) {
        std::cerr << "orrery: error: cannot open a window (no display?); use `orrery render` "
                     "to draw headless\n";
        return 1;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    const fb::Scene& scene = *blob.scene;
    GLFWwindow* window = glfwCreateWindow(static_cast<int>(scene.window()->width()),
                                          static_cast<int>(scene.window()->height()), title.c_str(),
                                          nullptr, nullptr);
    if (!window) {
        std::cerr << "orrery: error: cannot create an OpenGL 4.5 core window\n";
        glfwTerminate();
        return 1;
    }
    glfwMakeContextCurrent(window);
    glfwSwapInterval(1);

    std::string error;
    int status = 0;
    {
        std::unique_ptr<Renderer> renderer = Renderer::create(scene, error);
        if (!renderer) {
            std::cerr << "orrery: error: " << error << "\n";
            status = 1;
        } else {
            ViewerState s;
            s.scene = &scene;
            s.home = scene_camera_pose(*scene.camera());
            s.axes = options.axes;
            s.reset();
            glfwSetWindowUserPointer(window, &s);
            glfwSetKeyCallback(window, on_key);
            glfwSetMouseButtonCallback(window, on_mouse_button);
            glfwSetCursorPosCallback(window, on_cursor);
            glfwSetScrollCallback(window, on_scroll);
            print_controls();

            const double start = glfwGetTime();
            double last = start;
            while (!glfwWindowShouldClose(window)) {
                glfwPollEvents();
                const double now = glfwGetTime();
                if (s.mode == CameraMode::Fps) move_fps(window, s, static_cast<float>(now - last));
                last = now;

                FrameParams params;
                // The projection follows the framebuffer, so resizing keeps the aspect right.
                glfwGetFramebufferSize(window, &params.width, &params.height);
                params.view = view_matrix(s.pose());
                params.projection = projection_matrix(*scene.camera(), params.width, params.height);
                params.axes = s.axes;
                params.time = now - start;
                renderer->draw_frame(params);
                glfwSwapBuffers(window);
            }
        }
    }
    glfwDestroyWindow(window);
    glfwTerminate();
    return status;
}

} // namespace orrery
