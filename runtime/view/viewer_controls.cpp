#include "view/viewer_controls.h"

#include <cctype>
#include <cstdio>
#include <utility>

namespace orrery {

const std::vector<KeyBinding>& key_bindings() {
    static const std::vector<KeyBinding> bindings = [] {
        std::vector<KeyBinding> b = {
            {Key::F1, Action::ToggleHelp, 0, "F1, H", "help overlay"},
            {Key::H, Action::ToggleHelp, 0, "", ""},
            {Key::C, Action::SwitchCamera, 0, "C, Tab", "orbit / FPS camera"},
            {Key::Tab, Action::SwitchCamera, 0, "", ""},
            {Key::R, Action::ResetCamera, 0, "R", "reset the camera to the scene's"},
            {Key::F2, Action::PrintCamera, 0, "F2", "print the view as a <camera> element"},
            {Key::F3, Action::CycleOverlay, 0, "F3",
             "reference overlay: off / blend / difference / flicker (--reference)"},
            {Key::Equal, Action::CameraFaster, 0, "+ / -", "camera speed up / down"},
            {Key::KeypadAdd, Action::CameraFaster, 0, "", ""},
            {Key::Minus, Action::CameraSlower, 0, "", ""},
            {Key::KeypadSubtract, Action::CameraSlower, 0, "", ""},
            {Key::Z, Action::ToggleWireframe, 0, "Z", "wireframe / filled"},
            {Key::X, Action::ToggleAxes, 0, "X", "axes"},
            {Key::N, Action::ToggleNormals, 0, "N", "normals"},
            {Key::K, Action::TogglePaths, 0, "K", "Catmull-Rom paths"},
            {Key::J, Action::ToggleLightsView, 0, "J", "lights: position, direction, spot cone"},
            {Key::F, Action::ToggleFacesView, 0, "F", "faces: front blue, back red, no culling"},
            {Key::U, Action::ToggleUvView, 0, "U", "UV checker instead of textures"},
            {Key::Y, Action::ToggleFramesView, 0, "Y", "frames: animated groups' axes"},
            {Key::M, Action::TogglePoints, 0, "M", "points (polygon point mode)"},
            {Key::L, Action::ToggleLighting, 0, "L", "lighting on / off"},
        };
        for (int i = 0; i < 8; ++i)
            b.push_back({Key::Num1 + i, Action::ToggleLight, i, i == 0 ? "1 .. 8" : "",
                         i == 0 ? "light 1 .. 8 on / off" : ""});
        const std::vector<KeyBinding> rest = {
            {Key::G, Action::ToggleShading, 0, "G", "shading per vertex / per fragment"},
            {Key::P, Action::TogglePause, 0, "P", "pause / resume"},
            {Key::Period, Action::TimeFaster, 0, ". / ,", "time x2 / /2"},
            {Key::Comma, Action::TimeSlower, 0, "", ""},
            {Key::B, Action::TimeReverse, 0, "B", "run time backwards / forwards"},
            {Key::T, Action::TimeReset, 0, "T", "time back to 0"},
            {Key::I, Action::ToggleInspector, 0, "I",
             "inspector panel (click a model to select it)"},
            {Key::O, Action::ToggleIsolate, 0, "O", "draw only the selected model"},
            {Key::F12, Action::Screenshot, 0, "F12", "screenshot to PNG"},
            {Key::V, Action::ToggleVsync, 0, "V", "vsync on / off"},
            {Key::F11, Action::ToggleFullscreen, 0, "F11", "fullscreen"},
            {Key::Escape, Action::Quit, 0, "Esc", "quit"},
        };
        b.insert(b.end(), rest.begin(), rest.end());
        return b;
    }();
    return bindings;
}

KeyBinding binding_for_key(Key key) {
    for (const KeyBinding& b : key_bindings())
        if (b.key == key) return b;
    return {key, Action::None, 0, "", ""};
}

Key key_from_name(std::string_view name) {
    if (name.size() == 1 && std::isalpha(static_cast<unsigned char>(name[0])))
        return Key::A + (std::toupper(static_cast<unsigned char>(name[0])) - 'A');
    if (name.size() == 1 && name[0] >= '0' && name[0] <= '9') return Key::Num0 + (name[0] - '0');
    for (int i = 0; i < 12; ++i)
        if (name == "F" + std::to_string(i + 1)) return Key::F1 + i;
    static const std::pair<const char*, Key> kNamed[] = {
        {"Space", Key::Space}, {"Tab", Key::Tab},  {"Esc", Key::Escape}, {"+", Key::Equal},
        {"-", Key::Minus},     {".", Key::Period}, {",", Key::Comma},    {"Shift", Key::LeftShift},
    };
    for (const auto& [text, key] : kNamed)
        if (name == text) return key;
    return Key::Unknown;
}

std::string controls_help() {
    std::string out = "mouse: left-drag looks (FPS) or orbits; wheel zooms (orbit)\n"
                      "WASD move, Space / Shift up / down (FPS camera)\n";
    char line[128];
    for (const KeyBinding& b : key_bindings()) {
        if (!*b.help) continue;
        std::snprintf(line, sizeof line, "%-8s %s\n", b.keys, b.help);
        out += line;
    }
    return out;
}

std::optional<OverlayMode> next_overlay(std::optional<OverlayMode> mode) {
    if (!mode) return OverlayMode::Blend;
    switch (*mode) {
    case OverlayMode::Blend:
        return OverlayMode::Difference;
    case OverlayMode::Difference:
        return OverlayMode::Flicker;
    case OverlayMode::Flicker:
        return std::nullopt;
    }
    return std::nullopt;
}

bool apply_action(const KeyBinding& binding, ViewToggles& t, TimeControl& time) {
    switch (binding.action) {
    case Action::ToggleHelp:
        t.help = !t.help;
        return true;
    case Action::ToggleWireframe:
        t.wireframe = !t.wireframe;
        return true;
    case Action::ToggleAxes:
        t.axes = !t.axes;
        return true;
    case Action::ToggleNormals:
        t.normals = !t.normals;
        return true;
    case Action::TogglePaths:
        t.paths = !t.paths;
        return true;
    case Action::ToggleLightsView:
        t.lights = !t.lights;
        return true;
    case Action::ToggleFacesView:
        t.faces = !t.faces;
        return true;
    case Action::ToggleUvView:
        t.uv = !t.uv;
        return true;
    case Action::ToggleFramesView:
        t.frames = !t.frames;
        return true;
    case Action::TogglePoints:
        t.points = !t.points;
        return true;
    case Action::ToggleLighting:
        t.lighting = !t.lighting;
        return true;
    case Action::ToggleLight:
        t.light_mask ^= 1u << binding.light;
        return true;
    case Action::ToggleShading:
        t.fragment_shading = !t.fragment_shading;
        return true;
    case Action::TogglePause:
        time.paused = !time.paused;
        return true;
    case Action::TimeFaster:
        time.rate *= 2.0;
        return true;
    case Action::TimeSlower:
        time.rate /= 2.0;
        return true;
    case Action::TimeReverse:
        time.rate = -time.rate;
        return true;
    case Action::TimeReset:
        time.time = 0.0;
        return true;
    case Action::ToggleVsync:
        t.vsync = !t.vsync;
        return true;
    case Action::ToggleFullscreen:
        t.fullscreen = !t.fullscreen;
        return true;
    case Action::ToggleInspector:
        t.inspector = !t.inspector;
        return true;
    case Action::ToggleIsolate:
        t.isolate = !t.isolate;
        return true;
    default:
        return false;
    }
}

} // namespace orrery
