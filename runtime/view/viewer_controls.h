// Viewer controls as plain data: the key map, the toggles they flip and the animation clock.
// No window and no GL, so every control can be tested without a display; viewer.cpp only
// feeds keys in and reads the state out.
//
// Must not: include or link a windowing library. Keys are Orrery's own (Key below); the viewer
// translates its window system's key codes to them.
#pragma once

#include "reference/overlay_mode.h"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace orrery {

// The keys the viewer knows: the letters, digits and function keys in order (so that A + n and
// Num0 + n name the nth), and the few others the controls use. Unknown stands for every key
// that is not listed.
// clang-format off
enum class Key {
    Unknown,
    A, B, C, D, E, F, G, H, I, J, K, L, M, N, O, P, Q, R, S, T, U, V, W, X, Y, Z,
    Num0, Num1, Num2, Num3, Num4, Num5, Num6, Num7, Num8, Num9,
    F1, F2, F3, F4, F5, F6, F7, F8, F9, F10, F11, F12,
    Space, Tab, Escape, Equal, Minus, Period, Comma, KeypadAdd, KeypadSubtract, LeftShift,
};
// clang-format on

// The nth key after `first` (Key::A + 2 is C, Key::Num0 + 3 is 3).
constexpr Key operator+(Key first, int n) {
    return static_cast<Key>(static_cast<int>(first) + n);
}

enum class Action {
    None,
    Quit,
    ToggleHelp,
    SwitchCamera,
    ResetCamera,
    PrintCamera, // the view as a <camera> element, on stdout
    ToggleWireframe,
    ToggleAxes,
    ToggleNormals,
    TogglePaths,
    ToggleLightsView,
    ToggleFacesView,
    ToggleUvView,
    ToggleFramesView,
    TogglePoints,
    ToggleLighting,
    ToggleLight, // with a light index 0..7
    ToggleShading,
    TogglePause,
    TimeFaster,
    TimeSlower,
    TimeReverse,
    TimeReset,
    Screenshot,
    ToggleVsync,
    ToggleFullscreen,
    CameraFaster,
    CameraSlower,
    ToggleInspector,
    ToggleIsolate,
    CycleOverlay, // the reference overlay: off, blend, difference, flicker (viewer-only)
};

struct KeyBinding {
    Key key;
    Action action;
    int light;        // ToggleLight: which light
    const char* keys; // as the help shows them
    const char* help;
};

// Every binding, in the order the help lists them.
const std::vector<KeyBinding>& key_bindings();
// The binding for a pressed key, or one with Action::None.
KeyBinding binding_for_key(Key key);
// The help text, one binding per line.
std::string controls_help();
// A key as the help names it ("F2", "R", "1", "Tab", "Esc", "Space", "+", "-", ".", ","), a
// letter in either case; Key::Unknown for any other name. For `orrery view --key`.
Key key_from_name(std::string_view name);

// The animation clock: scene time advances by real time × rate unless paused.
struct TimeControl {
    double time = 0.0;
    double rate = 1.0; // negative runs backwards
    bool paused = false;

    void advance(double real_seconds) {
        if (!paused) time += real_seconds * rate;
    }
};

struct ViewToggles {
    bool help = false;
    bool wireframe = false; // flips the scene's own look (lines ↔ filled)
    bool axes = false;
    bool normals = false;
    bool paths = false;
    bool lights = false; // the debug views of those names (gl/frame.h's FrameParams)
    bool faces = false;
    bool uv = false;
    bool frames = false;
    bool points = false; // point polygon mode, over the scene's look and the wireframe
    bool lighting = true;
    uint32_t light_mask = 0xFF; // bit i: light i on
    bool fragment_shading = false;
    bool vsync = true;
    bool fullscreen = false;
    bool inspector = false; // the inspector panel (view/inspector_panel.h)
    bool isolate = false;   // draw only the inspector's selection
    // The reference overlay (orrery view --reference): none for off, and the blend's weight
    // of the reference.
    std::optional<OverlayMode> overlay;
    float overlay_opacity = 0.5f;
};

// The overlay after `mode` in F3's cycle: off → blend → difference → flicker → off.
std::optional<OverlayMode> next_overlay(std::optional<OverlayMode> mode);

// Applies an action that changes only toggles or time; returns false for the ones the
// viewer itself must carry out (quit, camera, screenshot).
bool apply_action(const KeyBinding& binding, ViewToggles& toggles, TimeControl& time);

} // namespace orrery
