// The inspector panel of `orrery view`: draws an InspectorScene (view/inspector_model.h) with
// Dear ImGui over the frame, docked at the window's right edge — the node tree, the selected
// model's mesh, material and texture, the lights, the camera, the clock (time slider, pause,
// speed), the frame stats and the reference overlay (mode, opacity, live score) — and reports what
// the user changed.
//
// Only the drawing lives here: the data comes ready from the model, the picking from the
// renderer. This is the one module that uses ImGui; it is linked into the viewer only, never
// into the headless path or the runtime library. Needs the window's current GL context.
#pragma once

#include "view/inspector_model.h"
#include "view/viewer_controls.h"

#include <optional>
#include <string>

struct GLFWwindow;

namespace orrery {

// The reference overlay's section: the screenshot's file (empty: there is none, no
// --reference) and its live score (view/reference_view.h). The mode and the opacity are the
// toggles'.
struct InspectorReference {
    std::string path;
    std::string score;
    double readback_ms = 0.0, score_ms = 0.0; // what the last score's two halves took
};

// What the panel shows selected and what it asks the viewer to do.
struct InspectorSelection {
    std::optional<uint32_t> model; // index into InspectorScene::models
    bool changed = false;          // set by the panel when the user picked in the tree
    bool reveal = false;           // set by the viewer: open the tree at the model once
};

class InspectorPanel {
  public:
    // Creates the ImGui context and its GLFW and OpenGL 3 backends for `window`. The backend
    // chains to the callbacks the window already has, so install those first.
    explicit InspectorPanel(GLFWwindow* window);
    ~InspectorPanel();
    InspectorPanel(const InspectorPanel&) = delete;
    InspectorPanel& operator=(const InspectorPanel&) = delete;

    // One frame of the panel, drawn into the bound framebuffer of width x height pixels.
    // `view_camera` is the current view as a <camera> element (view/camera_xml.h), shown
    // under the scene's camera with a button that copies it to the clipboard.
    void draw(const InspectorScene& scene, const FrameHistory& history, TimeControl& clock,
              ViewToggles& toggles, InspectorSelection& selection, const std::string& view_camera,
              const InspectorReference& reference, int width, int height);
    // Whether window point (x, y) was on the panel in the last frame drawn.
    bool covers(double x, double y) const;
    // A scripted click of the left button at (x, y): pressed on the next frame, released there
    // on the one after (widgets act on the release): the viewer's --click over the panel.
    void press_next_frame(double x, double y);
    bool clicking() const { return press_frames_ > 0; } // a scripted click not yet released
    // Whether the last frame's panel has the mouse or the keyboard (the view must not act).
    bool wants_mouse() const;
    bool wants_keyboard() const;

  private:
    float left_ = 0.0f, bottom_ = 0.0f; // the panel's last rectangle: x >= left_, y < bottom_
    int press_frames_ = 0; // 2: press on the next frame, 1: release there on the one after
    float press_x_ = 0.0f, press_y_ = 0.0f;
};

} // namespace orrery
