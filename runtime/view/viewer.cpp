#include "view/viewer.h"

#include "gl/gl_debug.h"
#include "gl/gpu_timer.h"
#include "gl/renderer.h"
#include "headless/headless.h"
#include "view/blob_watcher.h"
#include "view/camera.h"
#include "view/camera_xml.h"
#include "view/glfw_keys.h"
#include "view/inspector_model.h"
#include "view/inspector_panel.h"
#include "view/reference_view.h"
#include "view/text_overlay.h"
#include "view/viewer_controls.h"

#include "cli.h"

#include <epoxy/gl.h>
// epoxy provides the GL declarations; GLFW must not include its own.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

namespace orrery {
namespace {

namespace fs = std::filesystem;

constexpr float kMouseRadiansPerPixel = 0.005f;
constexpr double kStatsInterval = 0.5;
constexpr double kClickSlopPixels = 3.0; // a press and release closer than this is a click

enum class CameraMode { Orbit, Fps };

// Everything the callbacks touch, reached through the window's user pointer.
struct ViewerState {
    std::string path;
    ViewerOptions options;
    std::unique_ptr<Blob> blob;
    std::unique_ptr<Renderer> renderer;
    std::unique_ptr<TextOverlay> overlay;
    GLFWwindow* window = nullptr;
    std::unique_ptr<ReferenceView> reference; // null without --reference
    uint64_t generation = 0;                  // blobs reloaded
    bool said_no_reference = false;           // F3 without --reference said so once

    CameraPose home;
    // Until the camera is moved the view is `home` to the bit, not the orbit camera's
    // rebuilding of it from angles: the first frame is `orrery render`'s, and F2 prints the
    // scene's own <camera>.
    bool at_home = true;
    CameraMode mode = CameraMode::Orbit;
    FpsCamera fps;
    OrbitCamera orbit;
    float speed = 1.0f; // FPS units per second
    bool dragging = false;
    double last_x = 0.0, last_y = 0.0;

    ViewToggles toggles;
    TimeControl clock;
    bool screenshot_requested = false;
    int screenshots = 0;
    std::string message; // the last reload error, shown until the next good reload

    std::unique_ptr<BlobWatcher> watcher; // null unless --watch
    StageClock* startup = nullptr;        // -v until the first frame is shown, then null
    bool verbose = false;
    int frames = 0;
    double stats_start = 0.0;
    int stats_frames = 0;
    std::string stats_line;
    FrameStats frame_stats;
    // The inspector: the blob's data (rebuilt on reload), the selection, the panel (made on
    // first use), the frame timings, and the last frame's parameters (what a click picks in).
    InspectorScene inspector;
    InspectorSelection selection;
    std::vector<uint32_t> selected_draws;
    std::unique_ptr<InspectorPanel> panel;
    std::unique_ptr<GpuTimer> gpu_timer;
    FrameHistory history;
    FrameParams last_params;
    bool have_frame = false;
    double press_x = 0.0, press_y = 0.0;
    size_t next_click = 0; // in options.clicks
    size_t next_key = 0;   // in options.keys
    // Windowed placement, restored when leaving fullscreen.
    int windowed[4] = {0, 0, 0, 0};

    void reset_camera() {
        fps = FpsCamera::from_pose(home);
        orbit = OrbitCamera::from_pose(home);
        // A walking speed that crosses the view distance in about five seconds.
        speed = std::max(glm::length(home.position - home.target) / 5.0f, 0.1f);
        at_home = true;
    }
    CameraPose pose() const {
        if (at_home) return home;
        return mode == CameraMode::Fps ? fps.pose() : orbit.pose();
    }
};

ViewerState& state_of(GLFWwindow* window) {
    return *static_cast<ViewerState*>(glfwGetWindowUserPointer(window));
}

void switch_camera(ViewerState& s) {
    // Switch without a jump: the new camera starts where the old one is.
    s.at_home = false;
    if (s.mode == CameraMode::Fps) {
        // Orbit what the FPS camera looks at, as far ahead as the orbit camera last was.
        const glm::vec3 target = s.fps.position + s.orbit.distance * s.fps.forward();
        s.orbit = OrbitCamera::from_pose({s.fps.position, target, s.fps.up});
        s.mode = CameraMode::Orbit;
    } else {
        s.fps = FpsCamera::from_pose(s.orbit.pose());
        s.mode = CameraMode::Fps;
    }
    std::cout << (s.mode == CameraMode::Fps ? "camera: FPS\n" : "camera: orbit\n");
}

void zoom(ViewerState& s, float steps) {
    s.orbit.zoom(steps);
    s.at_home = false;
}

// Returns false when there is no monitor to go fullscreen on.
bool set_fullscreen(ViewerState& s, bool on) {
    GLFWmonitor* monitor = glfwGetPrimaryMonitor();
    if (on && !monitor) return false;
    if (on) {
        glfwGetWindowPos(s.window, &s.windowed[0], &s.windowed[1]);
        glfwGetWindowSize(s.window, &s.windowed[2], &s.windowed[3]);
        const GLFWvidmode* mode = glfwGetVideoMode(monitor);
        glfwSetWindowMonitor(s.window, monitor, 0, 0, mode->width, mode->height, mode->refreshRate);
    } else if (!on) {
        glfwSetWindowMonitor(s.window, nullptr, s.windowed[0], s.windowed[1],
                             std::max(s.windowed[2], 64), std::max(s.windowed[3], 64), 0);
    }
    return true;
}

// Makes model `model` (or none) the selection: the draws to outline, the tree to reveal.
void select_model(ViewerState& s, std::optional<uint32_t> model) {
    s.selection.model = model;
    s.selected_draws.clear();
    if (model) s.selected_draws = s.inspector.models[*model].draws;
    if (!model) s.toggles.isolate = false;
}

void print_selection(const ViewerState& s) {
    if (!s.selection.model) {
        std::cout << "picked: nothing\n";
    } else {
        std::cout << "picked: " << s.inspector.picked_text(*s.selection.model) << "\n";
    }
    std::cout.flush();
}

// A click at window coordinates (x, y): the draw under it from the renderer's ID pass.
void click(ViewerState& s, double x, double y) {
    if (!s.have_frame) return;
    int window_width = 0, window_height = 0;
    glfwGetWindowSize(s.window, &window_width, &window_height);
    // The framebuffer may have more pixels than the window has screen coordinates.
    const double sx = window_width ? double(s.last_params.width) / window_width : 1.0;
    const double sy = window_height ? double(s.last_params.height) / window_height : 1.0;
    const std::optional<uint32_t> draw =
        s.renderer->pick(s.last_params, static_cast<int>(x * sx), static_cast<int>(y * sy));
    select_model(s, draw ? s.inspector.model_of_draw(*draw) : std::nullopt);
    s.selection.reveal = true;
    print_selection(s);
}

// F3: the next overlay, or (once) why there is none.
void cycle_overlay(ViewerState& s) {
    if (s.reference) {
        s.toggles.overlay = next_overlay(s.toggles.overlay);
        std::cout << "overlay: "
                  << (s.toggles.overlay ? overlay_mode_name(*s.toggles.overlay) : "off") << "\n";
        return;
    }
    if (!s.said_no_reference)
        std::cerr << error_message("orrery", "F3 lays a screenshot over the view: start the "
                                             "viewer with --reference shot.png")
                  << "\n";
    s.said_no_reference = true;
}

// A key pressed, from the window or scripted (--key).
void press_key(ViewerState& s, Key key) {
    const KeyBinding binding = binding_for_key(key);
    const bool vsync = s.toggles.vsync, fullscreen = s.toggles.fullscreen;
    if (apply_action(binding, s.toggles, s.clock)) {
        if (s.toggles.vsync != vsync) glfwSwapInterval(s.toggles.vsync ? 1 : 0);
        if (s.toggles.fullscreen != fullscreen && !set_fullscreen(s, s.toggles.fullscreen))
            s.toggles.fullscreen = fullscreen;
        return;
    }
    switch (binding.action) {
    case Action::Quit:
        glfwSetWindowShouldClose(s.window, GLFW_TRUE);
        break;
    case Action::SwitchCamera:
        switch_camera(s);
        break;
    case Action::ResetCamera:
        s.reset_camera();
        break;
    case Action::PrintCamera:
        std::cout << camera_xml(s.pose(), *s.blob->scene->camera()) << std::flush;
        break;
    case Action::CameraFaster:
        if (s.mode == CameraMode::Orbit) zoom(s, 1.0f);
        s.speed *= 1.5f;
        break;
    case Action::CameraSlower:
        if (s.mode == CameraMode::Orbit) zoom(s, -1.0f);
        s.speed /= 1.5f;
        break;
    case Action::Screenshot:
        s.screenshot_requested = true;
        break;
    case Action::CycleOverlay:
        cycle_overlay(s);
        break;
    default:
        break;
    }
}

void on_key(GLFWwindow* window, int key, int, int action, int) {
    if (action != GLFW_PRESS) return;
    ViewerState& s = state_of(window);
    if (s.panel && s.toggles.inspector && s.panel->wants_keyboard()) return;
    press_key(s, key_from_glfw(key));
}

void on_mouse_button(GLFWwindow* window, int button, int action, int) {
    ViewerState& s = state_of(window);
    if (button != GLFW_MOUSE_BUTTON_LEFT) return;
    const bool on_panel = s.panel && s.toggles.inspector && s.panel->wants_mouse();
    if (action == GLFW_PRESS && on_panel) return;
    const bool was_dragging = s.dragging;
    s.dragging = action == GLFW_PRESS;
    glfwGetCursorPos(window, &s.last_x, &s.last_y);
    if (action == GLFW_PRESS) {
        s.press_x = s.last_x;
        s.press_y = s.last_y;
    } else if (was_dragging && std::abs(s.last_x - s.press_x) < kClickSlopPixels &&
               std::abs(s.last_y - s.press_y) < kClickSlopPixels) {
        click(s, s.last_x, s.last_y);
    }
}

void on_cursor(GLFWwindow* window, double x, double y) {
    ViewerState& s = state_of(window);
    if (!s.dragging) return;
    const float dx = static_cast<float>(x - s.last_x) * kMouseRadiansPerPixel;
    const float dy = static_cast<float>(y - s.last_y) * kMouseRadiansPerPixel;
    s.last_x = x;
    s.last_y = y;
    s.at_home = false;
    if (s.mode == CameraMode::Fps)
        s.fps.turn(-dx, -dy);
    else
        s.orbit.orbit(-dx, dy);
}

void on_scroll(GLFWwindow* window, double, double dy) {
    ViewerState& s = state_of(window);
    if (s.panel && s.toggles.inspector && s.panel->wants_mouse()) return;
    if (s.mode == CameraMode::Orbit)
        zoom(s, static_cast<float>(dy));
    else
        s.speed *= dy > 0 ? 1.25f : 0.8f;
}

void move_fps(GLFWwindow* window, ViewerState& s, float dt) {
    auto held = [&](int key) { return glfwGetKey(window, key) == GLFW_PRESS ? 1.0f : 0.0f; };
    const float step = s.speed * dt;
    const float forward = held(GLFW_KEY_W) - held(GLFW_KEY_S);
    const float right = held(GLFW_KEY_D) - held(GLFW_KEY_A);
    const float upward = held(GLFW_KEY_SPACE) - held(GLFW_KEY_LEFT_SHIFT);
    if (forward == 0.0f && right == 0.0f && upward == 0.0f) return;
    s.at_home = false;
    s.fps.move(step * forward, step * right, step * upward);
}

// A reload that failed: said on stderr and on screen until the next good one.
void reload_failed(ViewerState& s, const Error& error) {
    s.message =
        error_message(s.path, error.line, error.what) + " (still showing the previous version)";
    std::cerr << s.message << "\n";
}

// Reloads the blob if it changed. A bad new blob keeps the old one on screen and says why.
void watch_blob(ViewerState& s, double now) {
    if (!s.watcher) return;
    std::optional<Result<Blob>> polled = s.watcher->poll(now);
    if (!polled) return;
    if (!*polled) return reload_failed(s, polled->error());
    auto blob = std::make_unique<Blob>(std::move(*polled).value());
    Result<std::unique_ptr<Renderer>> made = Renderer::create(blob->view);
    if (!made) return reload_failed(s, made.error());
    std::unique_ptr<Renderer> renderer = std::move(made).value();
    // The old renderer refers to the old blob: drop it first.
    s.renderer = std::move(renderer);
    s.blob = std::move(blob);
    s.inspector = build_inspector_scene(s.blob->view);
    ++s.generation;
    select_model(s, std::nullopt);
    s.message.clear();
    std::cout << "reloaded " << s.path << "\n";
}

std::string next_screenshot_path(ViewerState& s) {
    if (!s.options.screenshot_path.empty()) return s.options.screenshot_path;
    std::string path;
    do {
        path = "orrery-" + std::to_string(++s.screenshots) + ".png";
    } while (fs::exists(path));
    return path;
}

// Reads the frame just drawn (before the swap) and writes it as a PNG. With -v, the two halves
// are timed: on the start-up clock for the first frame, on their own clock after it.
void take_screenshot(ViewerState& s, int width, int height) {
    StageClock own;
    StageClock* clock = s.startup ? s.startup : s.verbose ? &own : nullptr;
    glReadBuffer(GL_BACK);
    const Image image = read_pixels(width, height);
    if (clock) clock->mark("readback");
    const std::string path = next_screenshot_path(s);
    const Result<void> written = write_png(path, image);
    if (clock) clock->mark("encode");
    if (written) std::cout << "screenshot: " << path << "\n";
    if (written && s.reference) std::cout << s.reference->score_line() << "\n";
    if (written && s.reference && s.verbose)
        std::printf("score: readback %.2f ms, scoring %.2f ms (%d frames scored)\n",
                    s.reference->readback_ms(), s.reference->score_ms(), s.reference->scores());
    if (!written) std::cerr << error_message(path, written.error().what) << "\n";
    if (clock == &own) own.print(stdout);
}

void update_stats(ViewerState& s, double now) {
    ++s.stats_frames;
    if (now - s.stats_start < kStatsInterval) return;
    const double seconds = now - s.stats_start;
    char line[256];
    std::snprintf(
        line, sizeof line, "%.0f fps  %.2f ms  %u draw calls  %llu triangles  t %.2f s x%g%s",
        s.stats_frames / seconds, 1000.0 * seconds / s.stats_frames, s.frame_stats.draw_calls,
        static_cast<unsigned long long>(s.frame_stats.triangles), s.clock.time, s.clock.rate,
        s.clock.paused ? " (paused)" : "");
    s.stats_line = line;
    if (s.reference) s.stats_line += "  " + s.reference->score_text();
    glfwSetWindowTitle(s.window, ("orrery - " + s.path + " | " + s.stats_line).c_str());
    s.stats_start = now;
    s.stats_frames = 0;
}

void draw_frame(ViewerState& s, int width, int height) {
    FrameParams params;
    params.width = width;
    params.height = height;
    params.view = view_matrix(s.pose());
    // The projection follows the framebuffer, so resizing keeps the aspect right.
    params.projection = projection_matrix(*s.blob->scene->camera(), width, height);
    params.time = s.clock.time;
    params.axes = s.toggles.axes;
    params.shading = s.toggles.fragment_shading ? Shading::Fragment : Shading::Vertex;
    const bool lit_scene = s.blob->scene->lights()->size() > 0;
    params.polygon = s.toggles.points       ? PolygonOverride::Point
                     : !s.toggles.wireframe ? PolygonOverride::Scene
                     : lit_scene            ? PolygonOverride::Line
                                            : PolygonOverride::Fill;
    params.lighting = s.toggles.lighting;
    params.light_mask = s.toggles.light_mask;
    params.normals = s.toggles.normals;
    params.paths = s.toggles.paths;
    params.lights = s.toggles.lights;
    params.faces = s.toggles.faces;
    params.uv = s.toggles.uv;
    params.frames = s.toggles.frames;
    params.cull = s.options.cull;
    params.selection = {s.selected_draws.data(), s.selected_draws.size()};
    params.isolate = s.toggles.isolate && !s.selected_draws.empty();
    const double cpu_start = glfwGetTime();
    s.gpu_timer->begin();
    s.frame_stats = s.renderer->draw_frame(params);
    s.last_params = params;
    s.last_params.selection = {};
    s.have_frame = true;
    if (s.startup) {
        glFinish(); // so that the frame's time is the frame's, not the swap's
        s.startup->mark("first frame");
    }
    if (s.reference)
        s.reference->draw(
            {s.blob->scene, params, s.generation, glfwGetTime(), s.screenshot_requested},
            s.toggles.overlay, s.toggles.overlay_opacity);
    // Screenshots show the scene (and the reference over it), not the text; with the inspector
    // open, the whole window.
    if (s.screenshot_requested && !s.toggles.inspector) take_screenshot(s, width, height);

    if (s.toggles.inspector) {
        if (!s.panel) s.panel = std::make_unique<InspectorPanel>(s.window);
        const std::string view = camera_xml(s.pose(), *s.blob->scene->camera());
        InspectorReference reference;
        if (s.reference)
            reference = {s.reference->path(), s.reference->score_text(), s.reference->readback_ms(),
                         s.reference->score_ms()};
        s.panel->draw(s.inspector, s.history, s.clock, s.toggles, s.selection, view, reference,
                      width, height);
        if (s.selection.changed) {
            select_model(s, s.selection.model);
            s.selection.changed = false;
            print_selection(s);
        }
    } else {
        std::string text = s.stats_line;
        if (!s.message.empty()) text += "\n" + s.message;
        if (s.toggles.help) text += "\n\n" + controls_help();
        s.overlay->set_text(text, 8.0f, 8.0f, 1.5f);
        s.overlay->draw(width, height);
    }
    s.gpu_timer->end();
    s.history.add_cpu(1000.0 * (glfwGetTime() - cpu_start), s.frame_stats.draw_calls,
                      s.frame_stats.triangles);
    if (const std::optional<double> gpu = s.gpu_timer->poll()) s.history.add_gpu(*gpu);
    if (s.screenshot_requested && s.toggles.inspector) take_screenshot(s, width, height);
    s.screenshot_requested = false;
}

// The next scripted click (--click), one per frame once a frame is on screen.
void scripted_click(ViewerState& s) {
    if (!s.have_frame || s.next_click >= s.options.clicks.size()) return;
    if (s.panel && s.panel->clicking()) return; // its release comes first
    const auto [x, y] = s.options.clicks[s.next_click++];
    // On the panel: a press for ImGui, as the mouse would give it; elsewhere a pick.
    if (s.panel && s.toggles.inspector && s.panel->covers(x, y))
        s.panel->press_next_frame(x, y);
    else
        click(s, x, y);
}

// One pass of the main loop: input, reload, the frame, the swap, the clock.
void run_frame(ViewerState& s, double& last) {
    glfwPollEvents();
    const double now = glfwGetTime();
    const double dt = now - last;
    last = now;
    if (s.mode == CameraMode::Fps) move_fps(s.window, s, static_cast<float>(dt));
    watch_blob(s, now);
    int width = 0, height = 0;
    glfwGetFramebufferSize(s.window, &width, &height);
    if (width > 0 && height > 0) {
        if (++s.frames == s.options.screenshot_after) {
            s.screenshot_requested = true;
            glfwSetWindowShouldClose(s.window, GLFW_TRUE);
        }
        draw_frame(s, width, height);
    }
    glfwSwapBuffers(s.window);
    scripted_click(s);
    if (s.have_frame && s.next_key < s.options.keys.size())
        press_key(s, s.options.keys[s.next_key++]);
    if (s.startup) {
        s.startup->mark("present");
        s.startup->print(stdout);
        std::fflush(stdout);
        s.startup = nullptr;
    }
    s.clock.advance(dt);
    update_stats(s, now);
}

// Shows the blob in `window` until it closes; 1 when the blob cannot be drawn.
int show(GLFWwindow* window, const std::string& path, Blob blob, const ViewerOptions& options,
         StageClock* stages) {
    ViewerState s;
    s.path = path;
    s.options = options;
    s.window = window;
    s.blob = std::make_unique<Blob>(std::move(blob));
    if (options.watch) s.watcher = std::make_unique<BlobWatcher>(path, options.watch_interval);
    Result<std::unique_ptr<Renderer>> made = Renderer::create(s.blob->view);
    if (made) s.renderer = std::move(made).value();
    s.overlay = std::make_unique<TextOverlay>();
    if (stages) {
        glFinish();
        stages->mark("upload");
    }
    s.startup = stages;
    s.verbose = stages != nullptr;
    if (!s.renderer) {
        // As `orrery render` says it: the blob is what cannot be drawn.
        std::cerr << error_message(path, made.error().what) << "\n";
        return 1;
    }
    if (options.reference) {
        Result<std::unique_ptr<ReferenceView>> reference =
            ReferenceView::create(options.reference_path, *options.reference);
        if (!reference) {
            std::cerr << error_message("orrery", reference.error().what) << "\n";
            return 1;
        }
        s.reference = std::move(reference).value();
        s.toggles.overlay = options.overlay;
        s.toggles.overlay_opacity = options.overlay_opacity;
    }
    s.home = scene_camera_pose(*s.blob->scene->camera());
    s.inspector = build_inspector_scene(s.blob->view);
    s.gpu_timer = std::make_unique<GpuTimer>();
    s.toggles.inspector = options.inspector;
    // A scene may ask for the axes itself (<window axis="true">); X still turns them off.
    s.toggles.axes = options.axes || s.blob->scene->show_axes();
    s.clock.time = options.start_time;
    s.clock.paused = options.paused;
    s.reset_camera();
    glfwSetWindowUserPointer(window, &s);
    glfwSetKeyCallback(window, on_key);
    glfwSetMouseButtonCallback(window, on_mouse_button);
    glfwSetCursorPosCallback(window, on_cursor);
    glfwSetScrollCallback(window, on_scroll);
    // After the callbacks: the ImGui backend chains to them.
    if (options.inspector) s.panel = std::make_unique<InspectorPanel>(window);
    std::cout << "controls (F1 shows them on screen):\n" << controls_help();

    double last = glfwGetTime();
    s.stats_start = last;
    while (!glfwWindowShouldClose(window))
        run_frame(s, last);
    return 0;
}

} // namespace

int run_viewer(const std::string& path, Blob blob, const ViewerOptions& options,
               StageClock* stages) {
    if (!glfwInit()) {
        std::cerr << error_message("orrery", "cannot open a window (no display?); use `orrery "
                                             "render` to draw headless")
                  << "\n";
        return 1;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, options.debug_gl ? GLFW_TRUE : GLFW_FALSE);
    const fb::Window& size = *blob.scene->window();
    GLFWwindow* window =
        glfwCreateWindow(static_cast<int>(size.width()), static_cast<int>(size.height()),
                         ("orrery - " + path).c_str(), nullptr, nullptr);
    if (!window) {
        std::cerr << error_message("orrery", "cannot create an OpenGL 4.5 core window") << "\n";
        glfwTerminate();
        return 1;
    }
    glfwMakeContextCurrent(window);
    glfwSwapInterval(1);
    if (stages) stages->mark("context");
    // The viewer's GL objects (in show's state) and the debug log go before the window and its
    // context.
    std::unique_ptr<GlDebugLog> debug_log;
    if (options.debug_gl) {
        debug_log = std::make_unique<GlDebugLog>(&std::cerr);
        if (!debug_log->active())
            std::cerr << error_message("orrery", "this GL gives no debug output (KHR_debug)")
                      << "\n";
    }
    const int status = show(window, path, std::move(blob), options, stages);
    debug_log.reset();
    glfwDestroyWindow(window);
    glfwTerminate();
    return status;
}

} // namespace orrery
