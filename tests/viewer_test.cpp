// The interactive side of the runtime: the viewer's cameras, key map and clock as plain data,
// live reload (BlobWatcher), `orrery info`, the compiler's --deps / -v / --watch, and the GLFW
// window itself under Xvfb, compared with a headless render of the same frame.
#include "blob/blob.h"
#include "compile.h"
#include "cook/cook.h"
#include "model_files/model_file.h"
#include "tessellate/primitives.h"
#include "test_util.h"
#include "view/blob_watcher.h"
#include "view/camera.h"
#include "view/camera_xml.h"
#include "view/glfw_keys.h"
#include "view/viewer_controls.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <stb/stb_image_write.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <sys/types.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <utility>
#include <vector>

namespace orrery {
namespace {

namespace fs = std::filesystem;
using test::bin_path;
using test::contains;
using test::file_exists;
using test::read_text;
using test::run;
using test::sh_quote;
using test::tmp_path;
using test::write_text;

bool on_path(const std::string& tool) {
    return run("command -v " + tool + " >/dev/null").status == 0;
}

// A fresh directory for one test, named after it.
std::string test_dir() {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const std::string dir =
        tmp_path(std::string("viewer_") + info->test_suite_name() + "_" + info->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

// Writes `bytes` to `path` through a rename, so that a reader that has the old file mapped
// keeps a valid mapping (as orreryc does), with the modification time `stamp`.
void replace_file(const std::string& path, const std::string& bytes, fs::file_time_type stamp) {
    const std::string temporary = path + ".new";
    write_text(temporary, bytes);
    fs::last_write_time(temporary, stamp);
    fs::rename(temporary, path);
}

// Compiles `xml` (written as `scene_path`) in process; the blob's bytes, or "" on errors.
std::string compile_xml(const std::string& scene_path, const std::string& xml) {
    write_text(scene_path, xml);
    Diagnostics diagnostics;
    const CompileResult result = compile_scene(scene_path, diagnostics);
    EXPECT_FALSE(diagnostics.has_errors()) << diagnostics.to_string();
    return std::string(result.blob.begin(), result.blob.end());
}

std::string window_scene(int width, int height) {
    return "<world>\n<window width=\"" + std::to_string(width) + "\" height=\"" +
           std::to_string(height) +
           "\" />\n<camera><position x=\"3\" y=\"2\" z=\"4\" /><lookAt x=\"0\" y=\"0\" z=\"0\" "
           "/></camera>\n<group>\n<models><model file=\"sphere_1_8_8.3d\" /></models>\n"
           "</group>\n</world>\n";
}

// Polls `condition` every 20 ms for up to `seconds`.
bool wait_for(const std::function<bool()>& condition, double seconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    for (;;) {
        if (condition()) return true;
        if (std::chrono::steady_clock::now() > end) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
}

// A command run in the background, in a process group of its own, stdout and stderr to a
// file. The destructor ends the group (only the processes this started).
class Background {
  public:
    Background(const std::string& command, const std::string& log) : log_(log) {
        pid_ = fork();
        if (pid_ == 0) {
            setpgid(0, 0);
            const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
            if (fd >= 0) {
                dup2(fd, 1);
                dup2(fd, 2);
                close(fd);
            }
            execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
            _exit(127);
        }
        if (pid_ > 0) setpgid(pid_, pid_);
    }
    ~Background() { stop(); }
    Background(const Background&) = delete;
    Background& operator=(const Background&) = delete;

    bool started() const { return pid_ > 0; }
    std::string output() const { return read_text(log_); }
    // Still running (not exited)?
    bool running() {
        if (pid_ <= 0) return false;
        int raw = 0;
        const pid_t r = waitpid(pid_, &raw, WNOHANG);
        if (r == 0) return true;
        pid_ = -1;
        return false;
    }
    void stop() {
        if (pid_ <= 0) return;
        kill(-pid_, SIGTERM);
        int raw = 0;
        const bool ended = wait_for([&] { return waitpid(pid_, &raw, WNOHANG) == pid_; }, 3.0);
        if (!ended) {
            kill(-pid_, SIGKILL);
            waitpid(pid_, &raw, 0);
        }
        pid_ = -1;
    }

  private:
    std::string log_;
    pid_t pid_ = -1;
};

// =============================================================================================
// 1. Camera maths

void expect_near_matrix(const glm::mat4& actual, const glm::mat4& expected, float tolerance) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            EXPECT_NEAR(actual[c][r], expected[c][r], tolerance)
                << "element [" << c << "][" << r << "]";
}

bool finite(const glm::mat4& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r])) return false;
    return true;
}

// Poses a few units from their targets, where float rounding stays well under 1e-5.
std::vector<CameraPose> test_poses() {
    return {
        {{3.0f, 3.0f, 3.0f}, {0.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}},
        {{4.0f, -1.0f, 2.5f}, {1.0f, 0.5f, 0.5f}, {0.0f, 1.0f, 0.0f}},
        // Up not perpendicular to the view and not unit length.
        {{-3.0f, 1.0f, 2.0f}, {1.0f, 0.5f, -1.0f}, {0.3f, 2.0f, 0.1f}},
        // Z up, as some course scenes have.
        {{3.0f, 3.0f, 1.5f}, {0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 1.0f}},
        // X up, looking down -Z.
        {{0.0f, 0.0f, 4.0f}, {0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}},
        // Upside down.
        {{2.0f, 1.0f, 3.0f}, {0.0f, 0.0f, 0.0f}, {0.0f, -1.0f, 0.0f}},
        // A steep look-down (85 degrees).
        {{0.0f, 4.0f, 0.35f}, {0.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}},
        // A steep look-up, off-centre target.
        {{0.5f, -3.5f, 0.6f}, {0.3f, 0.5f, 0.0f}, {0.0f, 1.0f, 0.0f}},
    };
}

std::string describe(const CameraPose& p) {
    char text[256];
    std::snprintf(text, sizeof text, "pos (%g %g %g) target (%g %g %g) up (%g %g %g)", p.position.x,
                  p.position.y, p.position.z, p.target.x, p.target.y, p.target.z, p.up.x, p.up.y,
                  p.up.z);
    return text;
}

TEST(ViewerCamera, FpsFromPoseReproducesTheSceneView) {
    for (const CameraPose& pose : test_poses()) {
        SCOPED_TRACE(describe(pose));
        const FpsCamera camera = FpsCamera::from_pose(pose);
        expect_near_matrix(view_matrix(camera.pose()),
                           glm::lookAt(pose.position, pose.target, pose.up), 1e-5f);
        EXPECT_NEAR(glm::length(camera.forward()), 1.0f, 1e-5f);
    }
}

TEST(ViewerCamera, OrbitFromPoseReproducesTheSceneView) {
    for (const CameraPose& pose : test_poses()) {
        SCOPED_TRACE(describe(pose));
        const OrbitCamera camera = OrbitCamera::from_pose(pose);
        expect_near_matrix(view_matrix(camera.pose()),
                           glm::lookAt(pose.position, pose.target, pose.up), 1e-5f);
        EXPECT_NEAR(camera.distance, glm::length(pose.position - pose.target), 1e-5f);
        EXPECT_EQ(camera.pose().target, pose.target);
    }
}

TEST(ViewerCamera, SceneCameraPoseAndViewMatrix) {
    const fb::Camera camera(fb::Vec3(1, 2, 3), fb::Vec3(4, 5, 6), fb::Vec3(0, 0, 1), 60.0f, 0.5f,
                            200.0f);
    const CameraPose pose = scene_camera_pose(camera);
    EXPECT_EQ(pose.position, glm::vec3(1, 2, 3));
    EXPECT_EQ(pose.target, glm::vec3(4, 5, 6));
    EXPECT_EQ(pose.up, glm::vec3(0, 0, 1));
    expect_near_matrix(view_matrix(pose),
                       glm::lookAt(glm::vec3(1, 2, 3), glm::vec3(4, 5, 6), glm::vec3(0, 0, 1)),
                       1e-6f);
}

TEST(ViewerCamera, OrbitKeepsTheDistanceToTheTarget) {
    for (const CameraPose& pose : test_poses()) {
        SCOPED_TRACE(describe(pose));
        OrbitCamera camera = OrbitCamera::from_pose(pose);
        const float distance = glm::length(pose.position - pose.target);
        const glm::vec3 before = camera.pose().position;
        camera.orbit(0.7f, 0.2f);
        const CameraPose after = camera.pose();
        EXPECT_EQ(after.target, pose.target) << "orbiting does not move the target";
        EXPECT_NEAR(glm::length(after.position - pose.target), distance, 1e-4f * distance);
        EXPECT_GT(glm::length(after.position - before), 0.05f * distance) << "it did move";
        camera.orbit(-2.5f, -0.4f);
        EXPECT_NEAR(glm::length(camera.pose().position - pose.target), distance, 1e-4f * distance);
        // Still looking at the target.
        const glm::mat4 view = view_matrix(camera.pose());
        const glm::vec4 target_in_view = view * glm::vec4(pose.target, 1.0f);
        EXPECT_NEAR(target_in_view.x, 0.0f, 1e-4f * distance);
        EXPECT_NEAR(target_in_view.y, 0.0f, 1e-4f * distance);
        EXPECT_NEAR(target_in_view.z, -distance, 1e-4f * distance);
    }
}

TEST(ViewerCamera, YawTurnsAboutTheSceneUp) {
    // Orbiting by yaw alone keeps the height along `up` the same.
    const CameraPose pose{{5.0f, 5.0f, 2.0f}, {0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 1.0f}};
    OrbitCamera camera = OrbitCamera::from_pose(pose);
    camera.orbit(1.0f, 0.0f);
    EXPECT_NEAR(camera.pose().position.z, 2.0f, 1e-4f);
    FpsCamera fps = FpsCamera::from_pose(pose);
    const float along_up = glm::dot(fps.forward(), glm::vec3(0, 0, 1));
    fps.turn(0.8f, 0.0f);
    EXPECT_NEAR(glm::dot(fps.forward(), glm::vec3(0, 0, 1)), along_up, 1e-5f);
}

TEST(ViewerCamera, ZoomStepsAreTenPercent) {
    const CameraPose pose{{0.0f, 0.0f, 10.0f}, {0.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}};
    OrbitCamera camera = OrbitCamera::from_pose(pose);
    camera.zoom(1.0f);
    EXPECT_NEAR(camera.distance, 9.0f, 1e-5f);
    EXPECT_NEAR(glm::length(camera.pose().position), 9.0f, 1e-5f);
    camera.zoom(1.0f);
    EXPECT_NEAR(camera.distance, 8.1f, 1e-5f);
    camera.zoom(-2.0f);
    EXPECT_NEAR(camera.distance, 10.0f, 1e-4f);
    // The direction stays.
    expect_near_matrix(view_matrix(camera.pose()), view_matrix(pose), 1e-4f);
    // Never through the target.
    camera.zoom(1000.0f);
    EXPECT_GT(camera.distance, 0.0f);
    EXPECT_TRUE(finite(view_matrix(camera.pose())));
}

TEST(ViewerCamera, PitchStopsShortOfThePoles) {
    for (const float step : {0.1f, -0.1f, 1.0f}) {
        SCOPED_TRACE(step);
        const CameraPose pose{{3.0f, 1.0f, 4.0f}, {0.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}};
        OrbitCamera orbit = OrbitCamera::from_pose(pose);
        FpsCamera fps = FpsCamera::from_pose(pose);
        for (int i = 0; i < 1000; ++i) {
            orbit.orbit(0.0f, step);
            fps.turn(0.0f, step);
        }
        EXPECT_LT(std::abs(orbit.pitch), 1.5707963f);
        EXPECT_LT(std::abs(fps.pitch), 1.5707963f);
        EXPECT_GT(std::abs(orbit.pitch), 1.4f) << "it went most of the way";
        EXPECT_TRUE(finite(view_matrix(orbit.pose())));
        EXPECT_TRUE(finite(view_matrix(fps.pose())));
        // The view direction is not parallel to up, so lookAt stays well defined.
        const glm::vec3 orbit_dir = glm::normalize(orbit.pose().target - orbit.pose().position);
        EXPECT_GT(glm::length(glm::cross(orbit_dir, glm::vec3(0, 1, 0))), 0.01f);
        EXPECT_GT(glm::length(glm::cross(fps.forward(), glm::vec3(0, 1, 0))), 0.01f);
        // Turning back comes back.
        orbit.orbit(0.0f, -orbit.pitch);
        EXPECT_NEAR(orbit.pitch, 0.0f, 1e-6f);
    }
}

TEST(ViewerCamera, FpsMovesAlongForwardRightAndUp) {
    for (const CameraPose& pose : test_poses()) {
        SCOPED_TRACE(describe(pose));
        const glm::mat4 view = glm::lookAt(pose.position, pose.target, pose.up);
        // The view matrix's rows: right, true up, -forward.
        const glm::vec3 right(view[0][0], view[1][0], view[2][0]);
        const glm::vec3 forward = glm::normalize(pose.target - pose.position);
        const glm::vec3 up = glm::normalize(pose.up);

        FpsCamera camera = FpsCamera::from_pose(pose);
        camera.move(2.0f, 0.0f, 0.0f);
        const glm::vec3 moved_forward = camera.position - pose.position;
        EXPECT_NEAR(glm::length(moved_forward - 2.0f * forward), 0.0f, 1e-4f);

        camera = FpsCamera::from_pose(pose);
        camera.move(0.0f, 3.0f, 0.0f);
        EXPECT_NEAR(glm::length(camera.position - pose.position - 3.0f * right), 0.0f, 1e-4f);

        camera = FpsCamera::from_pose(pose);
        camera.move(0.0f, 0.0f, 1.5f);
        EXPECT_NEAR(glm::length(camera.position - pose.position - 1.5f * up), 0.0f, 1e-4f);

        // Moving does not turn.
        camera = FpsCamera::from_pose(pose);
        const glm::vec3 look = camera.forward();
        camera.move(1.0f, -2.0f, 0.5f);
        EXPECT_NEAR(glm::length(camera.forward() - look), 0.0f, 1e-6f);
    }
    // The obvious case spelled out: looking down -Z with Y up, right is +X.
    FpsCamera camera = FpsCamera::from_pose({{0, 0, 5}, {0, 0, 0}, {0, 1, 0}});
    camera.move(0.0f, 1.0f, 0.0f);
    EXPECT_NEAR(camera.position.x, 1.0f, 1e-5f);
    EXPECT_NEAR(camera.position.y, 0.0f, 1e-5f);
    EXPECT_NEAR(camera.position.z, 5.0f, 1e-5f);
    camera.move(1.0f, 0.0f, 0.0f);
    EXPECT_NEAR(camera.position.z, 4.0f, 1e-5f);
}

TEST(ViewerCamera, ProjectionFollowsTheAspect) {
    const fb::Camera camera(fb::Vec3(0, 0, 5), fb::Vec3(0, 0, 0), fb::Vec3(0, 1, 0), 60.0f, 1.0f,
                            1000.0f);
    const glm::mat4 square = projection_matrix(camera, 400, 400);
    const glm::mat4 wide = projection_matrix(camera, 800, 400);
    EXPECT_NEAR(wide[0][0], 0.5f * square[0][0], 1e-6f);
    EXPECT_NEAR(wide[1][1], square[1][1], 1e-6f);
    const float f = 1.0f / std::tan(glm::radians(60.0f) / 2.0f);
    EXPECT_NEAR(square[1][1], f, 1e-5f);
    EXPECT_NEAR(square[0][0], f, 1e-5f);
    expect_near_matrix(projection_matrix(camera, 640, 480),
                       glm::perspective(glm::radians(60.0f), 640.0f / 480.0f, 1.0f, 1000.0f),
                       1e-6f);
    // A minimised window (0 high) gives no NaN.
    EXPECT_TRUE(finite(projection_matrix(camera, 640, 0)));
    EXPECT_TRUE(finite(projection_matrix(camera, 0, 0)));
}

// =============================================================================================
// 2. Key map

TEST(ViewerKeys, DocumentedKeysGiveTheirActions) {
    const std::vector<std::pair<int, Action>> expected = {
        {GLFW_KEY_F1, Action::ToggleHelp},        {GLFW_KEY_H, Action::ToggleHelp},
        {GLFW_KEY_C, Action::SwitchCamera},       {GLFW_KEY_TAB, Action::SwitchCamera},
        {GLFW_KEY_R, Action::ResetCamera},        {GLFW_KEY_Z, Action::ToggleWireframe},
        {GLFW_KEY_X, Action::ToggleAxes},         {GLFW_KEY_N, Action::ToggleNormals},
        {GLFW_KEY_K, Action::TogglePaths},        {GLFW_KEY_L, Action::ToggleLighting},
        {GLFW_KEY_G, Action::ToggleShading},      {GLFW_KEY_P, Action::TogglePause},
        {GLFW_KEY_PERIOD, Action::TimeFaster},    {GLFW_KEY_COMMA, Action::TimeSlower},
        {GLFW_KEY_B, Action::TimeReverse},        {GLFW_KEY_T, Action::TimeReset},
        {GLFW_KEY_F12, Action::Screenshot},       {GLFW_KEY_V, Action::ToggleVsync},
        {GLFW_KEY_F11, Action::ToggleFullscreen}, {GLFW_KEY_ESCAPE, Action::Quit},
        {GLFW_KEY_EQUAL, Action::CameraFaster},   {GLFW_KEY_KP_ADD, Action::CameraFaster},
        {GLFW_KEY_MINUS, Action::CameraSlower},   {GLFW_KEY_KP_SUBTRACT, Action::CameraSlower},
        {GLFW_KEY_F2, Action::PrintCamera},       {GLFW_KEY_F3, Action::CycleOverlay},
    };
    for (const auto& [key, action] : expected) {
        SCOPED_TRACE("key " + std::to_string(key));
        const KeyBinding b = binding_for_key(key_from_glfw(key));
        EXPECT_EQ(b.key, key_from_glfw(key));
        EXPECT_NE(b.key, Key::Unknown);
        EXPECT_EQ(static_cast<int>(b.action), static_cast<int>(action));
    }
    for (int i = 0; i < 8; ++i) {
        SCOPED_TRACE("light key " + std::to_string(i + 1));
        const KeyBinding b = binding_for_key(key_from_glfw(GLFW_KEY_1 + i));
        EXPECT_EQ(static_cast<int>(b.action), static_cast<int>(Action::ToggleLight));
        EXPECT_EQ(b.light, i);
    }
    // Keys with no binding, WASD and Space (held, not pressed) among them.
    for (const int key : {GLFW_KEY_9, GLFW_KEY_0, GLFW_KEY_Q, GLFW_KEY_W, GLFW_KEY_A, GLFW_KEY_S,
                          GLFW_KEY_D, GLFW_KEY_SPACE, GLFW_KEY_F4, GLFW_KEY_UNKNOWN}) {
        SCOPED_TRACE("key " + std::to_string(key));
        EXPECT_EQ(static_cast<int>(binding_for_key(key_from_glfw(key)).action),
                  static_cast<int>(Action::None));
    }
}

TEST(ViewerKeys, GlfwKeyCodesTranslateOneToOne) {
    for (int i = 0; i < 26; ++i)
        EXPECT_EQ(key_from_glfw(GLFW_KEY_A + i), Key::A + i) << char('A' + i);
    for (int i = 0; i < 10; ++i)
        EXPECT_EQ(key_from_glfw(GLFW_KEY_0 + i), Key::Num0 + i) << i;
    for (int i = 0; i < 12; ++i)
        EXPECT_EQ(key_from_glfw(GLFW_KEY_F1 + i), Key::F1 + i) << "F" << i + 1;
    const std::vector<std::pair<int, Key>> named = {
        {GLFW_KEY_SPACE, Key::Space},
        {GLFW_KEY_TAB, Key::Tab},
        {GLFW_KEY_ESCAPE, Key::Escape},
        {GLFW_KEY_EQUAL, Key::Equal},
        {GLFW_KEY_MINUS, Key::Minus},
        {GLFW_KEY_PERIOD, Key::Period},
        {GLFW_KEY_COMMA, Key::Comma},
        {GLFW_KEY_KP_ADD, Key::KeypadAdd},
        {GLFW_KEY_KP_SUBTRACT, Key::KeypadSubtract},
        {GLFW_KEY_LEFT_SHIFT, Key::LeftShift},
    };
    for (const auto& [code, key] : named)
        EXPECT_EQ(key_from_glfw(code), key) << code;
    // Codes the controls do not name: never mistaken for one they do.
    for (const int code : {GLFW_KEY_UNKNOWN, GLFW_KEY_F13, GLFW_KEY_RIGHT_SHIFT, GLFW_KEY_ENTER,
                           GLFW_KEY_KP_1, GLFW_KEY_SLASH, GLFW_KEY_LAST})
        EXPECT_EQ(key_from_glfw(code), Key::Unknown) << code;
}

TEST(ViewerKeys, NoTwoBindingsShareAKey) {
    std::map<Key, int> seen;
    for (const KeyBinding& b : key_bindings())
        ++seen[b.key];
    for (const auto& [key, n] : seen)
        EXPECT_EQ(n, 1) << "key " << static_cast<int>(key) << " bound " << n << " times";
    for (const KeyBinding& b : key_bindings())
        EXPECT_NE(static_cast<int>(b.action), static_cast<int>(Action::None))
            << "key " << static_cast<int>(b.key);
}

// How the help shows a key.
std::string key_label(Key key) {
    if (key >= Key::Num1 && key <= Key::Num8) return "1 .. 8";
    if (key >= Key::A && key <= Key::Z)
        return std::string(1, char('A' + static_cast<int>(key) - static_cast<int>(Key::A)));
    switch (key) {
    case Key::F1:
        return "F1";
    case Key::F2:
        return "F2";
    case Key::F3:
        return "F3";
    case Key::F11:
        return "F11";
    case Key::F12:
        return "F12";
    case Key::Tab:
        return "Tab";
    case Key::Escape:
        return "Esc";
    case Key::Equal:
    case Key::KeypadAdd:
        return "+";
    case Key::Minus:
    case Key::KeypadSubtract:
        return "-";
    case Key::Period:
        return ".";
    case Key::Comma:
        return ",";
    default:
        return "?";
    }
}

// The keys column of a help line, split into what it names: "F1, H" → {F1, H}.
std::set<std::string> key_names(const std::string& keys) {
    if (keys == "1 .. 8") return {keys};
    std::set<std::string> names;
    std::string name;
    for (const char c : keys + " ") {
        if (c == ' ' || (c == ',' && !name.empty()) || (c == '/' && !name.empty())) {
            if (!name.empty()) names.insert(name);
            name.clear();
        } else if (c != '/' || !name.empty()) {
            name += c;
        }
    }
    names.erase("/");
    return names;
}

// `orrery view --key NAME` names keys as the help shows them.
TEST(ViewerKeys, KeyNamesAreTheHelpsLabels) {
    for (const KeyBinding& b : key_bindings()) {
        if (b.key == Key::KeypadAdd || b.key == Key::KeypadSubtract) continue; // "+", "-"
        if (b.key >= Key::Num1 && b.key <= Key::Num8) continue;                // "1 .. 8"
        EXPECT_EQ(key_from_name(key_label(b.key)), b.key) << key_label(b.key);
    }
    EXPECT_EQ(key_from_name("+"), Key::Equal);
    EXPECT_EQ(key_from_name("r"), Key::R);
    EXPECT_EQ(key_from_name("3"), Key::Num3);
    EXPECT_EQ(key_from_name("F2"), Key::F2);
    for (const char* name : {"", "F13", "F0", "RR", "esc", "Enter", "?"})
        EXPECT_EQ(key_from_name(name), Key::Unknown) << name;
}

TEST(ViewerKeys, EveryActionHasAHelpLine) {
    const std::string help = controls_help();
    // A binding without help text shares the line of the one before it ("F1, H").
    std::map<int, std::vector<const KeyBinding*>> lines_of; // action → the lines showing it
    const KeyBinding* line = nullptr;
    for (const KeyBinding& b : key_bindings()) {
        if (*b.help) line = &b;
        ASSERT_NE(line, nullptr) << "the first binding has no help";
        lines_of[static_cast<int>(b.action)].push_back(line);
        SCOPED_TRACE(b.help);
        // Its line shows this key.
        EXPECT_TRUE(key_names(line->keys).count(key_label(b.key)))
            << "key " << static_cast<int>(b.key) << " (" << key_label(b.key) << ") is not in '"
            << line->keys << "'";
    }
    for (int a = static_cast<int>(Action::Quit); a <= static_cast<int>(Action::CycleOverlay); ++a) {
        SCOPED_TRACE("action " + std::to_string(a));
        ASSERT_TRUE(lines_of.count(a)) << "no key for action " << a;
        for (const KeyBinding* l : lines_of[a]) {
            char text[128];
            std::snprintf(text, sizeof text, "\n%-8s %s\n", l->keys, l->help);
            EXPECT_TRUE(contains(help, text)) << text << "\n" << help;
        }
    }
    // One line per binding with help, after the two about the mouse and WASD.
    size_t lines = 0;
    for (const KeyBinding& b : key_bindings())
        lines += *b.help ? 1 : 0;
    EXPECT_EQ(static_cast<size_t>(std::count(help.begin(), help.end(), '\n')), lines + 2) << help;
    for (const char* shown : {"F1, H", "C, Tab", "1 .. 8", ". / ,", "+ / -", "Esc", "WASD"})
        EXPECT_TRUE(contains(help, shown)) << shown << "\n" << help;
}

// Every field of the toggles and the clock, named, for comparing before and after.
std::map<std::string, double> fields(const ViewToggles& t, const TimeControl& c) {
    return {{"help", t.help},
            {"wireframe", t.wireframe},
            {"axes", t.axes},
            {"normals", t.normals},
            {"paths", t.paths},
            {"lights", t.lights},
            {"faces", t.faces},
            {"uv", t.uv},
            {"frames", t.frames},
            {"points", t.points},
            {"lighting", t.lighting},
            {"light_mask", t.light_mask},
            {"fragment_shading", t.fragment_shading},
            {"vsync", t.vsync},
            {"fullscreen", t.fullscreen},
            {"inspector", t.inspector},
            {"isolate", t.isolate},
            {"overlay", t.overlay ? 1.0 + static_cast<int>(*t.overlay) : 0.0},
            {"overlay_opacity", t.overlay_opacity},
            {"time", c.time},
            {"rate", c.rate},
            {"paused", c.paused}};
}

TEST(ViewerKeys, ApplyActionFlipsExactlyTheNamedToggle) {
    // What each action changes, from the defaults with time 3.5 and rate 1.
    const std::map<Action, std::vector<std::string>> changes = {
        {Action::ToggleHelp, {"help"}},
        {Action::ToggleWireframe, {"wireframe"}},
        {Action::ToggleAxes, {"axes"}},
        {Action::ToggleNormals, {"normals"}},
        {Action::TogglePaths, {"paths"}},
        {Action::ToggleLightsView, {"lights"}},
        {Action::ToggleFacesView, {"faces"}},
        {Action::ToggleUvView, {"uv"}},
        {Action::ToggleFramesView, {"frames"}},
        {Action::TogglePoints, {"points"}},
        {Action::ToggleLighting, {"lighting"}},
        {Action::ToggleLight, {"light_mask"}},
        {Action::ToggleShading, {"fragment_shading"}},
        {Action::TogglePause, {"paused"}},
        {Action::TimeFaster, {"rate"}},
        {Action::TimeSlower, {"rate"}},
        {Action::TimeReverse, {"rate"}},
        {Action::TimeReset, {"time"}},
        {Action::ToggleVsync, {"vsync"}},
        {Action::ToggleFullscreen, {"fullscreen"}},
        {Action::ToggleInspector, {"inspector"}},
        {Action::ToggleIsolate, {"isolate"}},
    };
    const std::set<Action> viewer_only = {
        Action::Quit,       Action::SwitchCamera, Action::ResetCamera,  Action::PrintCamera,
        Action::Screenshot, Action::CameraFaster, Action::CameraSlower, Action::CycleOverlay};
    std::vector<KeyBinding> all = key_bindings();
    all.push_back(binding_for_key(Key::Q)); // Action::None
    for (const KeyBinding& b : all) {
        SCOPED_TRACE("key " + std::to_string(static_cast<int>(b.key)));
        ViewToggles toggles;
        TimeControl clock;
        clock.time = 3.5;
        const std::map<std::string, double> before = fields(toggles, clock);
        const bool handled = apply_action(b, toggles, clock);
        const std::map<std::string, double> after = fields(toggles, clock);
        std::set<std::string> changed;
        for (const auto& [name, value] : before)
            if (after.at(name) != value) changed.insert(name);
        const auto it = changes.find(b.action);
        if (it == changes.end()) {
            EXPECT_FALSE(handled);
            EXPECT_TRUE(changed.empty()) << *changed.begin() << " changed";
            EXPECT_TRUE(viewer_only.count(b.action) || b.action == Action::None);
            continue;
        }
        EXPECT_TRUE(handled);
        EXPECT_EQ(changed, std::set<std::string>(it->second.begin(), it->second.end()));
        // Applying it twice (or, for the clock, its opposite) restores the defaults.
        if (b.action == Action::ToggleLight) {
            EXPECT_EQ(toggles.light_mask, 0xFFu ^ (1u << b.light));
        }
        if (b.action != Action::TimeFaster && b.action != Action::TimeSlower &&
            b.action != Action::TimeReset) {
            apply_action(b, toggles, clock);
            EXPECT_EQ(fields(toggles, clock), before);
        }
    }
    // The viewer-only ones are really bound.
    for (const Action a : viewer_only) {
        const bool bound = std::any_of(key_bindings().begin(), key_bindings().end(),
                                       [&](const KeyBinding& b) { return b.action == a; });
        EXPECT_TRUE(bound) << static_cast<int>(a);
    }
}

// F3 cycles the reference overlay off → blend → difference → flicker → off (the viewer does it,
// and only with a reference: apply_action leaves it alone).
TEST(ViewerKeys, F3CyclesTheOverlay) {
    EXPECT_EQ(static_cast<int>(binding_for_key(Key::F3).action),
              static_cast<int>(Action::CycleOverlay));
    EXPECT_EQ(key_from_name("F3"), Key::F3);
    std::optional<OverlayMode> mode;
    std::vector<std::string> seen;
    for (int i = 0; i < 5; ++i) {
        mode = next_overlay(mode);
        seen.push_back(mode ? overlay_mode_name(*mode) : "off");
    }
    EXPECT_EQ(seen, (std::vector<std::string>{"blend", "difference", "flicker", "off", "blend"}));
    EXPECT_TRUE(contains(controls_help(), "\nF3       reference overlay: off / blend / difference "
                                          "/ flicker (--reference)\n"))
        << controls_help();
}

TEST(ViewerKeys, LightKeysAreIndependent) {
    ViewToggles toggles;
    TimeControl clock;
    apply_action(binding_for_key(Key::Num3), toggles, clock);
    apply_action(binding_for_key(Key::Num8), toggles, clock);
    EXPECT_EQ(toggles.light_mask, 0xFFu & ~(1u << 2) & ~(1u << 7));
    apply_action(binding_for_key(Key::Num3), toggles, clock);
    EXPECT_EQ(toggles.light_mask, 0xFFu & ~(1u << 7));
    EXPECT_TRUE(toggles.lighting) << "a single light is not all lighting";
}

// =============================================================================================
// 3. Time control

// A key pressed in the window: its GLFW code, as the viewer translates it.
void press(int glfw_key, ViewToggles& toggles, TimeControl& clock) {
    ASSERT_TRUE(apply_action(binding_for_key(key_from_glfw(glfw_key)), toggles, clock)) << glfw_key;
}

TEST(ViewerTime, AdvanceFollowsPauseRateAndDirection) {
    ViewToggles toggles;
    TimeControl clock;
    clock.advance(0.5);
    EXPECT_DOUBLE_EQ(clock.time, 0.5);

    press(GLFW_KEY_P, toggles, clock);
    EXPECT_TRUE(clock.paused);
    clock.advance(10.0);
    EXPECT_DOUBLE_EQ(clock.time, 0.5) << "paused";
    press(GLFW_KEY_P, toggles, clock);
    EXPECT_FALSE(clock.paused);

    press(GLFW_KEY_PERIOD, toggles, clock);
    EXPECT_DOUBLE_EQ(clock.rate, 2.0);
    clock.advance(1.0);
    EXPECT_DOUBLE_EQ(clock.time, 2.5);

    press(GLFW_KEY_B, toggles, clock);
    EXPECT_DOUBLE_EQ(clock.rate, -2.0);
    clock.advance(0.5);
    EXPECT_DOUBLE_EQ(clock.time, 1.5) << "backwards";
    press(GLFW_KEY_B, toggles, clock);
    EXPECT_DOUBLE_EQ(clock.rate, 2.0);

    press(GLFW_KEY_T, toggles, clock);
    EXPECT_EQ(clock.time, 0.0);
    EXPECT_DOUBLE_EQ(clock.rate, 2.0) << "reset keeps the rate";
    // Pausing, reversing or resetting while paused: time stays put until resumed.
    press(GLFW_KEY_P, toggles, clock);
    press(GLFW_KEY_B, toggles, clock);
    clock.advance(3.0);
    EXPECT_EQ(clock.time, 0.0);
    press(GLFW_KEY_P, toggles, clock);
    clock.advance(1.0);
    EXPECT_DOUBLE_EQ(clock.time, -2.0);
}

TEST(ViewerTime, HalvingAndDoublingRestoreTheRateExactly) {
    ViewToggles toggles;
    TimeControl clock;
    press(GLFW_KEY_COMMA, toggles, clock);
    press(GLFW_KEY_COMMA, toggles, clock);
    EXPECT_EQ(clock.rate, 0.25);
    clock.advance(2.0);
    EXPECT_EQ(clock.time, 0.5);
    press(GLFW_KEY_PERIOD, toggles, clock);
    press(GLFW_KEY_PERIOD, toggles, clock);
    EXPECT_EQ(clock.rate, 1.0);
    // Even after many steps each way.
    for (int i = 0; i < 30; ++i)
        press(GLFW_KEY_COMMA, toggles, clock);
    for (int i = 0; i < 30; ++i)
        press(GLFW_KEY_PERIOD, toggles, clock);
    EXPECT_EQ(clock.rate, 1.0);
}

// =============================================================================================
// 4. BlobWatcher

enum class Polled { None, Reloaded, Failed };

// One poll of `watcher`: a new version replaces `blob`, as the viewer swaps it in; a bad one
// leaves `blob` as it was and sets `error` to what is wrong with it.
Polled poll(BlobWatcher& watcher, double now, std::unique_ptr<Blob>& blob, std::string& error) {
    std::optional<Result<Blob>> polled = watcher.poll(now);
    if (!polled) return Polled::None;
    if (!*polled) {
        error = polled->error().what;
        return Polled::Failed;
    }
    blob = std::make_unique<Blob>(std::move(*polled).value());
    return Polled::Reloaded;
}

class Watcher : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = test_dir();
        blob_path_ = dir_ + "/scene.orb";
        first_ = compile_xml(dir_ + "/first.xml", window_scene(320, 240));
        second_ = compile_xml(dir_ + "/second.xml", window_scene(640, 200));
        ASSERT_FALSE(first_.empty());
        ASSERT_FALSE(second_.empty());
        stamp_ = fs::file_time_type::clock::now() - std::chrono::hours(1);
        replace_file(blob_path_, first_, stamp_);
        Result<Blob> loaded = load_blob(blob_path_, LoadMode::Copy); // as the viewer does
        ASSERT_TRUE(loaded) << loaded.error().what;
        blob_ = std::make_unique<Blob>(std::move(*loaded));
    }
    // Replaces the blob's file with `bytes`, a second later than the last version.
    void rewrite(const std::string& bytes) {
        stamp_ += std::chrono::seconds(1);
        replace_file(blob_path_, bytes, stamp_);
    }
    uint32_t width() const { return blob_->scene->window()->width(); }

    std::string dir_, blob_path_, first_, second_;
    fs::file_time_type stamp_;
    std::unique_ptr<Blob> blob_;
};

TEST_F(Watcher, NothingChangedIsNone) {
    BlobWatcher watcher(blob_path_, 0.0);
    std::string error;
    Blob* const original = blob_.get();
    for (double now : {0.0, 0.1, 5.0, 100.0})
        EXPECT_EQ(poll(watcher, now, blob_, error), Polled::None) << now;
    EXPECT_EQ(blob_.get(), original);
    EXPECT_EQ(error, "");
}

TEST_F(Watcher, ChangedFileIsReloaded) {
    BlobWatcher watcher(blob_path_, 0.0);
    std::string error;
    EXPECT_EQ(poll(watcher, 0.0, blob_, error), Polled::None);
    ASSERT_EQ(width(), 320u);
    rewrite(second_);
    ASSERT_EQ(poll(watcher, 1.0, blob_, error), Polled::Reloaded) << error;
    ASSERT_TRUE(blob_);
    EXPECT_EQ(blob_->scene->window()->width(), 640u);
    EXPECT_EQ(blob_->scene->window()->height(), 200u);
    EXPECT_EQ(blob_->file.size(), second_.size());
    // Once: the next poll sees no change.
    EXPECT_EQ(poll(watcher, 2.0, blob_, error), Polled::None);
    // And back again.
    rewrite(first_);
    ASSERT_EQ(poll(watcher, 3.0, blob_, error), Polled::Reloaded) << error;
    EXPECT_EQ(width(), 320u);
}

TEST_F(Watcher, BadNewBlobFailsAndKeepsTheOldOne) {
    BlobWatcher watcher(blob_path_, 0.0);
    std::string error;
    rewrite(second_);
    ASSERT_EQ(poll(watcher, 1.0, blob_, error), Polled::Reloaded) << error;
    Blob* const good = blob_.get();

    rewrite("this is not a blob at all, just some garbage bytes in a file\n");
    ASSERT_EQ(poll(watcher, 2.0, blob_, error), Polled::Failed);
    EXPECT_TRUE(contains(error, "not an Orrery blob")) << error;
    EXPECT_FALSE(contains(error, blob_path_)) << "the caller names the path: " << error;
    EXPECT_EQ(blob_.get(), good) << "the caller's blob was replaced";
    EXPECT_EQ(width(), 640u) << "the old blob is still readable";

    // It reports a bad version once, not every poll.
    error.clear();
    EXPECT_EQ(poll(watcher, 3.0, blob_, error), Polled::None) << error;

    // A truncated real blob fails the same way.
    rewrite(second_.substr(0, second_.size() / 2));
    EXPECT_EQ(poll(watcher, 4.0, blob_, error), Polled::Failed);
    EXPECT_EQ(blob_.get(), good);

    // A good version afterwards is picked up.
    rewrite(first_);
    ASSERT_EQ(poll(watcher, 5.0, blob_, error), Polled::Reloaded) << error;
    EXPECT_EQ(width(), 320u);
}

// `cp new.orb scene.orb` and `tool > scene.orb` rewrite the watched file in place rather than
// replacing it. The watcher's promise holds all the same: a bad new version is reported and the
// caller's blob, the previous version, stays readable (the viewer reads it every frame).
TEST_F(Watcher, InPlaceOverwriteKeepsTheOldBlobReadable) {
    EXPECT_EXIT(
        {
            BlobWatcher watcher(blob_path_, 0.0);
            std::string error;
            write_text(blob_path_, "garbage written in place, as cp or a shell redirection does\n");
            fs::last_write_time(blob_path_, stamp_ + std::chrono::seconds(1));
            const bool failed = poll(watcher, 1.0, blob_, error) == Polled::Failed;
            // Read all of the old blob, as the renderer does frame after frame.
            const Result<void> verified = verify_blob(blob_->file.data(), blob_->file.size());
            const bool intact = verified && blob_->scene->window()->width() == 320;
            std::fprintf(stderr, "failed %d, old blob: %s\n", failed,
                         intact     ? "intact"
                         : verified ? "another blob"
                                    : verified.error().what.c_str());
            std::exit(failed && intact ? 0 : 3);
        },
        ::testing::ExitedWithCode(0), "failed 1, old blob: intact");
}

TEST_F(Watcher, DeletedFileFailsThenRecovers) {
    BlobWatcher watcher(blob_path_, 0.0);
    std::string error;
    Blob* const original = blob_.get();
    fs::remove(blob_path_);
    ASSERT_EQ(poll(watcher, 1.0, blob_, error), Polled::Failed);
    EXPECT_FALSE(error.empty());
    EXPECT_EQ(blob_.get(), original);
    EXPECT_EQ(width(), 320u);
    rewrite(second_);
    ASSERT_EQ(poll(watcher, 2.0, blob_, error), Polled::Reloaded) << error;
    EXPECT_EQ(width(), 640u);
}

TEST_F(Watcher, IntervalIsRespected) {
    BlobWatcher watcher(blob_path_, 10.0);
    std::string error;
    EXPECT_EQ(poll(watcher, 100.0, blob_, error), Polled::None);
    rewrite(second_);
    EXPECT_EQ(poll(watcher, 101.0, blob_, error), Polled::None) << "within 10 s";
    EXPECT_EQ(poll(watcher, 109.9, blob_, error), Polled::None) << "within 10 s";
    EXPECT_EQ(width(), 320u);
    ASSERT_EQ(poll(watcher, 110.0, blob_, error), Polled::Reloaded) << error;
    EXPECT_EQ(width(), 640u);
    // The interval counts from the last check, not the last change.
    rewrite(first_);
    EXPECT_EQ(poll(watcher, 115.0, blob_, error), Polled::None);
    EXPECT_EQ(poll(watcher, 120.5, blob_, error), Polled::Reloaded) << error;
    EXPECT_EQ(width(), 320u);
}

TEST_F(Watcher, FirstPollChecksAtOnce) {
    // A change made between loading and the first poll is not missed.
    BlobWatcher watcher(blob_path_, 0.25);
    rewrite(second_);
    std::string error;
    EXPECT_EQ(poll(watcher, 0.0, blob_, error), Polled::Reloaded) << error;
    EXPECT_EQ(width(), 640u);
}

// =============================================================================================
// 5. orrery info

// A tiny JSON reader: enough to check `orrery info --json` is JSON and to read its values.
struct Json {
    enum class Type { Null, Bool, Number, String, Array, Object } type = Type::Null;
    bool boolean = false;
    double number = 0.0;
    std::string text;
    std::vector<Json> items;
    std::vector<std::pair<std::string, Json>> members;

    bool has(const std::string& key) const {
        for (const auto& m : members)
            if (m.first == key) return true;
        return false;
    }
    const Json& operator[](const std::string& key) const {
        static const Json none;
        for (const auto& m : members)
            if (m.first == key) return m.second;
        ADD_FAILURE() << "no key '" << key << "'";
        return none;
    }
    const Json& operator[](size_t i) const {
        static const Json none;
        if (i < items.size()) return items[i];
        ADD_FAILURE() << "no item " << i;
        return none;
    }
    size_t size() const { return type == Type::Array ? items.size() : members.size(); }
    long long integer() const { return static_cast<long long>(number); }
};

class JsonParser {
  public:
    explicit JsonParser(const std::string& text) : s_(text) {}
    std::optional<Json> parse() {
        Json value;
        if (!parse_value(value)) return std::nullopt;
        skip();
        if (i_ != s_.size()) {
            fail("trailing text");
            return std::nullopt;
        }
        return value;
    }
    std::string error;

  private:
    bool fail(const std::string& why) {
        if (error.empty()) error = why + " at offset " + std::to_string(i_);
        return false;
    }
    void skip() {
        while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_])))
            ++i_;
    }
    bool literal(const char* word) {
        const size_t n = std::strlen(word);
        if (s_.compare(i_, n, word) != 0) return false;
        i_ += n;
        return true;
    }
    bool parse_string(std::string& out) {
        if (i_ >= s_.size() || s_[i_] != '"') return fail("expected a string");
        ++i_;
        while (i_ < s_.size() && s_[i_] != '"') {
            const char c = s_[i_++];
            if (static_cast<unsigned char>(c) < 0x20) return fail("control character in a string");
            if (c != '\\') {
                out += c;
                continue;
            }
            if (i_ >= s_.size()) break;
            const char e = s_[i_++];
            switch (e) {
            case '"':
                out += '"';
                break;
            case '\\':
                out += '\\';
                break;
            case '/':
                out += '/';
                break;
            case 'n':
                out += '\n';
                break;
            case 't':
                out += '\t';
                break;
            case 'r':
                out += '\r';
                break;
            case 'b':
                out += '\b';
                break;
            case 'f':
                out += '\f';
                break;
            case 'u': {
                if (i_ + 4 > s_.size()) return fail("short \\u escape");
                const unsigned long code = std::stoul(s_.substr(i_, 4), nullptr, 16);
                i_ += 4;
                if (code > 0x7f) return fail("non-ASCII \\u (not needed here)");
                out += static_cast<char>(code);
                break;
            }
            default:
                return fail("bad escape");
            }
        }
        if (i_ >= s_.size()) return fail("unterminated string");
        ++i_;
        return true;
    }
    bool parse_value(Json& v) {
        skip();
        if (i_ >= s_.size()) return fail("unexpected end");
        const char c = s_[i_];
        if (c == '{') {
            v.type = Json::Type::Object;
            ++i_;
            skip();
            if (i_ < s_.size() && s_[i_] == '}') return ++i_, true;
            for (;;) {
                skip();
                std::string key;
                if (!parse_string(key)) return false;
                skip();
                if (i_ >= s_.size() || s_[i_++] != ':') return fail("no ':'");
                Json member;
                if (!parse_value(member)) return false;
                v.members.emplace_back(std::move(key), std::move(member));
                skip();
                if (i_ < s_.size() && s_[i_] == ',') {
                    ++i_;
                    continue;
                }
                if (i_ < s_.size() && s_[i_] == '}') return ++i_, true;
                return fail("expected ',' or '}'");
            }
        }
        if (c == '[') {
            v.type = Json::Type::Array;
            ++i_;
            skip();
            if (i_ < s_.size() && s_[i_] == ']') return ++i_, true;
            for (;;) {
                Json item;
                if (!parse_value(item)) return false;
                v.items.push_back(std::move(item));
                skip();
                if (i_ < s_.size() && s_[i_] == ',') {
                    ++i_;
                    continue;
                }
                if (i_ < s_.size() && s_[i_] == ']') return ++i_, true;
                return fail("expected ',' or ']'");
            }
        }
        if (c == '"') {
            v.type = Json::Type::String;
            return parse_string(v.text);
        }
        if (literal("true")) {
            v.type = Json::Type::Bool;
            v.boolean = true;
            return true;
        }
        if (literal("false")) {
            v.type = Json::Type::Bool;
            return true;
        }
        if (literal("null")) return true;
        const char* start = s_.c_str() + i_;
        char* end = nullptr;
        v.number = std::strtod(start, &end);
        if (end == start || !(c == '-' || std::isdigit(static_cast<unsigned char>(c))))
            return fail("bad value");
        v.type = Json::Type::Number;
        i_ += static_cast<size_t>(end - start);
        return true;
    }

    const std::string s_;
    size_t i_ = 0;
};

TEST(ViewerJsonParser, ReadsWhatItShould) {
    JsonParser p(R"({"a": [1, -2.5, true, null], "b": {"c": "x\"y\u0041"}, "d": false})");
    std::optional<Json> j = p.parse();
    ASSERT_TRUE(j) << p.error;
    EXPECT_EQ(j->size(), 3u);
    EXPECT_EQ((*j)["a"].size(), 4u);
    EXPECT_EQ((*j)["a"][1].number, -2.5);
    EXPECT_EQ((*j)["b"]["c"].text, "x\"yA");
    for (const char* bad : {"{", "[1,]", "{\"a\" 1}", "{} x", "\"a\nb\"", "[01x]"}) {
        JsonParser q(bad);
        EXPECT_FALSE(q.parse()) << bad;
    }
}

// Writes an 8×4 RGB gradient PNG.
void write_png_texture(const std::string& path, int width, int height) {
    std::vector<unsigned char> rgb(size_t(width) * height * 3);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            unsigned char* p = &rgb[(size_t(y) * width + x) * 3];
            p[0] = static_cast<unsigned char>(255 * x / std::max(width - 1, 1));
            p[1] = static_cast<unsigned char>(255 * y / std::max(height - 1, 1));
            p[2] = 128;
        }
    ASSERT_TRUE(stbi_write_png(path.c_str(), width, height, 3, rgb.data(), width * 3)) << path;
}

// Two models sharing one mesh (one textured), a light and an animated child group.
const char* const kInfoScene = R"(<world>
<window width="320" height="240" />
<camera><position x="6" y="4" z="8" /><lookAt x="0" y="0" z="0" /></camera>
<lights><light type="point" posX="5" posY="10" posZ="5" /></lights>
<group>
<models>
<model file="sphere_1_8_8.3d"><texture file="tex.png" /></model>
</models>
<group>
<transform><rotate time="10" x="0" y="1" z="0" /><translate x="3" y="0" z="0" /></transform>
<models>
<model file="sphere_1_8_8.3d" />
</models>
</group>
</group>
</world>
)";

class Info : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = test_dir();
        write_png_texture(dir_ + "/tex.png", 8, 4);
        write_text(dir_ + "/scene.xml", kInfoScene);
        blob_path_ = dir_ + "/scene.orb";
        const test::CommandResult r =
            run(sh_quote(bin_path("orreryc")) + " " + sh_quote(dir_ + "/scene.xml") + " -o " +
                sh_quote(blob_path_));
        ASSERT_EQ(r.status, 0) << r.output;
        Result<Blob> blob = load_blob(blob_path_);
        ASSERT_TRUE(blob) << blob.error().what;
        blob_ = std::move(*blob);
    }
    std::string dir_, blob_path_;
    std::optional<Blob> blob_;
};

TEST_F(Info, JsonMatchesTheBlob) {
    // stdout alone: the JSON must be all that is printed there.
    const test::CommandResult r =
        run(sh_quote(bin_path("orrery")) + " info --json " + sh_quote(blob_path_) + " 2>/dev/null");
    ASSERT_EQ(r.status, 0) << r.output;
    JsonParser parser(r.output);
    const std::optional<Json> parsed = parser.parse();
    ASSERT_TRUE(parsed) << parser.error << "\n" << r.output;
    const Json& j = *parsed;
    const fb::Scene& s = *blob_->scene;

    EXPECT_EQ(j["format_version"].integer(), static_cast<long long>(s.format_version()));
    EXPECT_EQ(j["generator"].text, s.generator()->str());
    EXPECT_TRUE(contains(j["source"].text, "scene.xml")) << j["source"].text;
    EXPECT_EQ(j["bytes"].integer(), static_cast<long long>(blob_->file.size()));
    EXPECT_EQ(j["window"]["width"].integer(), 320);
    EXPECT_EQ(j["window"]["height"].integer(), 240);

    // Meshes: one, shared by both models.
    ASSERT_EQ(s.meshes()->size(), 1u);
    ASSERT_EQ(j["meshes"].size(), 1u);
    EXPECT_EQ(j["meshes"][0]["source"].text, "sphere 1 8 8");
    EXPECT_EQ(j["meshes"][0]["vertices"].integer(), s.meshes()->Get(0)->vertex_count());
    EXPECT_EQ(j["meshes"][0]["triangles"].integer(), s.meshes()->Get(0)->index_count() / 3);
    EXPECT_EQ(j["meshes"][0]["triangles"].integer(), 2 * 8 * (8 - 1)) << "8 slices, 8 stacks";
    EXPECT_EQ(j["sections"]["meshes"]["count"].integer(), 1);
    EXPECT_EQ(j["sections"]["vertices"]["count"].integer(), blob_->view.vertices.size);
    EXPECT_EQ(j["sections"]["vertices"]["bytes"].integer(),
              static_cast<long long>(s.vertices()->size()));
    EXPECT_EQ(j["sections"]["vertices"]["bytes"].integer(),
              static_cast<long long>(blob_->view.vertices.size * sizeof(fb::Vertex)));

    // The texture: 8×4, with levels 8×4, 4×2, 2×1, 1×1.
    ASSERT_EQ(j["textures"].size(), 1u);
    EXPECT_TRUE(contains(j["textures"][0]["source"].text, "tex.png"))
        << j["textures"][0]["source"].text;
    EXPECT_EQ(j["textures"][0]["width"].integer(), 8);
    EXPECT_EQ(j["textures"][0]["height"].integer(), 4);
    EXPECT_EQ(j["textures"][0]["levels"].integer(), 4);
    EXPECT_EQ(j["textures"][0]["levels"].integer(), s.textures()->Get(0)->level_count());
    EXPECT_EQ(j["sections"]["texels"]["count"].integer(), (8 * 4 + 4 * 2 + 2 * 1 + 1) * 4);

    // The light.
    ASSERT_EQ(j["lights"].size(), 1u);
    ASSERT_EQ(s.lights()->size(), 1u);
    EXPECT_EQ(j["lights"][0]["type"].text, "point");
    EXPECT_EQ(j["lights"][0]["node"].integer(), s.lights()->Get(0)->node());
    EXPECT_EQ(j["lights"][0]["line"].integer(), 4);

    // Nodes and their parents, as in the blob; the animated one is a child.
    ASSERT_EQ(j["nodes"].size(), s.nodes()->size());
    int animated = 0;
    for (uint32_t i = 0; i < s.nodes()->size(); ++i) {
        SCOPED_TRACE("node " + std::to_string(i));
        const fb::Node& n = *s.nodes()->Get(i);
        EXPECT_EQ(j["nodes"][i]["parent"].integer(), n.parent());
        EXPECT_EQ(j["nodes"][i]["line"].integer(), n.source_line());
        EXPECT_EQ(j["nodes"][i]["animated"].boolean, n.op_count() > 0);
        if (j["nodes"][i]["animated"].boolean) {
            ++animated;
            EXPECT_GE(j["nodes"][i]["parent"].integer(), 0) << "the animated group is nested";
        }
    }
    EXPECT_EQ(animated, 1);

    // Draws: two models, one mesh.
    ASSERT_EQ(j["draws"].size(), 2u);
    ASSERT_EQ(s.draws()->size(), 2u);
    std::set<long long> lines;
    for (uint32_t i = 0; i < 2; ++i) {
        const fb::Draw& d = *s.draws()->Get(i);
        EXPECT_EQ(j["draws"][i]["mesh"].integer(), 0);
        EXPECT_EQ(j["draws"][i]["node"].integer(), d.node());
        EXPECT_EQ(j["draws"][i]["material"].integer(), d.material());
        EXPECT_EQ(j["draws"][i]["line"].integer(), d.source_line());
        lines.insert(j["draws"][i]["line"].integer());
    }
    EXPECT_EQ(lines, (std::set<long long>{7, 12}));

    // Batches: lit (the scene has a light), as in the blob.
    ASSERT_EQ(j["batches"].size(), s.batches()->size());
    ASSERT_GE(j["batches"].size(), 1u);
    long long commands = 0;
    for (uint32_t i = 0; i < s.batches()->size(); ++i) {
        const fb::Batch& b = *s.batches()->Get(i);
        EXPECT_EQ(j["batches"][i]["pipeline"].text, "lit");
        EXPECT_EQ(j["batches"][i]["texture"].integer(), b.texture());
        EXPECT_EQ(j["batches"][i]["first_command"].integer(), b.first_command());
        EXPECT_EQ(j["batches"][i]["command_count"].integer(), b.command_count());
        commands += b.command_count();
    }
    EXPECT_EQ(commands, static_cast<long long>(s.commands()->size()));
    EXPECT_EQ(j["triangles"].integer(), 2 * 2 * 8 * 7) << "two spheres drawn";
}

TEST_F(Info, JsonEscapesTheSourcePath) {
    const std::string odd = dir_ + "/a \"quoted\" back\\slash.xml";
    fs::copy_file(dir_ + "/scene.xml", odd);
    const std::string out = dir_ + "/odd.orb";
    test::CommandResult r =
        run(sh_quote(bin_path("orreryc")) + " " + sh_quote(odd) + " -o " + sh_quote(out));
    ASSERT_EQ(r.status, 0) << r.output;
    r = run(sh_quote(bin_path("orrery")) + " info --json " + sh_quote(out) + " 2>/dev/null");
    ASSERT_EQ(r.status, 0) << r.output;
    JsonParser parser(r.output);
    const std::optional<Json> j = parser.parse();
    ASSERT_TRUE(j) << parser.error << "\n" << r.output;
    EXPECT_EQ((*j)["source"].text, odd);
    EXPECT_TRUE(contains((*j)["textures"][0]["source"].text, "tex.png"));
}

TEST_F(Info, TextMentionsTheModels) {
    const test::CommandResult r =
        run(sh_quote(bin_path("orrery")) + " info " + sh_quote(blob_path_));
    ASSERT_EQ(r.status, 0) << r.output;
    const fb::Scene& s = *blob_->scene;
    EXPECT_TRUE(contains(r.output, "format version " + std::to_string(s.format_version())))
        << r.output;
    EXPECT_TRUE(contains(r.output, "window 320x240")) << r.output;
    EXPECT_TRUE(contains(r.output, std::to_string(blob_->file.size()) + " bytes")) << r.output;
    EXPECT_TRUE(contains(r.output, "0: sphere 1 8 8, ")) << r.output;
    EXPECT_TRUE(contains(r.output, "tex.png, 8x4, 4 levels")) << r.output;
    EXPECT_TRUE(contains(r.output, "point at (5, 10, 5)")) << r.output;
    for (uint32_t i = 0; i < s.draws()->size(); ++i) {
        const fb::Draw& d = *s.draws()->Get(i);
        const std::string line = "model (line " + std::to_string(d.source_line()) +
                                 "): mesh 0 sphere 1 8 8, material " + std::to_string(d.material());
        EXPECT_TRUE(contains(r.output, line)) << line << "\n" << r.output;
    }
    EXPECT_TRUE(contains(r.output, "spin 10 s")) << r.output;
}

TEST_F(Info, BadFileExitsOne) {
    write_text(dir_ + "/bad.orb", "definitely not a blob, but long enough to have a header");
    test::CommandResult r =
        run(sh_quote(bin_path("orrery")) + " info " + sh_quote(dir_ + "/bad.orb"));
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_TRUE(contains(r.output, "not an Orrery blob")) << r.output;
    EXPECT_TRUE(contains(r.output, dir_ + "/bad.orb")) << r.output;
    r = run(sh_quote(bin_path("orrery")) + " info --json " + sh_quote(dir_ + "/bad.orb"));
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_TRUE(contains(r.output, "not an Orrery blob")) << r.output;
    r = run(sh_quote(bin_path("orrery")) + " info " + sh_quote(dir_ + "/nowhere.orb"));
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_TRUE(contains(r.output, "nowhere.orb")) << r.output;
}

// =============================================================================================
// 6. orreryc --deps, -v, --watch

// The words of a Make rule, continuation lines joined and escapes undone.
std::vector<std::string> make_words(const std::string& text) {
    std::vector<std::string> words;
    std::string word;
    bool in_word = false;
    for (size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (c == '\\' && i + 1 < text.size() && text[i + 1] == '\n') {
            ++i;
            if (in_word) words.push_back(word), word.clear(), in_word = false;
            continue;
        }
        if (c == '\\' && i + 1 < text.size() && (text[i + 1] == ' ' || text[i + 1] == '#')) {
            word += text[++i];
            in_word = true;
            continue;
        }
        if (c == '$' && i + 1 < text.size() && text[i + 1] == '$') {
            word += text[++i];
            in_word = true;
            continue;
        }
        if (c == ' ' || c == '\t' || c == '\n') {
            if (in_word) words.push_back(word), word.clear(), in_word = false;
            continue;
        }
        word += c;
        in_word = true;
    }
    if (in_word) words.push_back(word);
    return words;
}

std::string canonical(const std::string& path) {
    std::error_code ec;
    return fs::weakly_canonical(path, ec).string();
}

class Orreryc : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = test_dir();
        // A model file of our own, its name with a space, and a texture.
        write_text(dir_ + "/my model.3d", format_3d(make_box(1.0f, 2), "a box"));
        write_png_texture(dir_ + "/tex #1.png", 4, 4);
        scene_ = dir_ + "/scene.xml";
        write_text(scene_, scene_xml(320));
    }
    static std::string scene_xml(int width) {
        return "<world>\n<window width=\"" + std::to_string(width) +
               "\" height=\"200\" />\n"
               "<lights><light type=\"directional\" dirX=\"1\" dirY=\"1\" dirZ=\"1\" /></lights>\n"
               "<group>\n<models>\n"
               "<model file=\"my model.3d\"><texture file=\"tex #1.png\" /></model>\n"
               "<model file=\"sphere_1_8_8.3d\" />\n"
               "<model file=\"my model.3d\" />\n"
               "</models>\n</group>\n</world>\n";
    }
    std::string orreryc(const std::string& args) const {
        return sh_quote(bin_path("orreryc")) + " " + args;
    }
    std::string dir_, scene_;
};

TEST_F(Orreryc, DepsListEveryInput) {
    const std::string out = dir_ + "/out.orb", deps = dir_ + "/out.d";
    const test::CommandResult r =
        run(orreryc(sh_quote(scene_) + " -o " + sh_quote(out) + " --deps " + sh_quote(deps)));
    ASSERT_EQ(r.status, 0) << r.output;
    ASSERT_TRUE(file_exists(deps));
    const std::string text = read_text(deps);
    EXPECT_EQ(text.rfind(out + ":", 0), 0u) << text;
    EXPECT_TRUE(contains(text, "my\\ model.3d")) << "a space escaped\n" << text;
    EXPECT_TRUE(contains(text, "tex\\ \\#1.png")) << "a space and a '#' escaped\n" << text;
    const std::vector<std::string> words = make_words(text);
    ASSERT_FALSE(words.empty()) << text;
    EXPECT_EQ(words[0], out + ":");
    std::set<std::string> inputs;
    for (size_t i = 1; i < words.size(); ++i)
        inputs.insert(canonical(words[i]));
    EXPECT_EQ(words.size(), 4u) << "the scene, the model (once) and the texture\n" << text;
    const std::set<std::string> expected = {canonical(scene_), canonical(dir_ + "/my model.3d"),
                                            canonical(dir_ + "/tex #1.png")};
    EXPECT_EQ(inputs, expected) << text;

    // Make reads it as meant: each input, the space and the '#' in its name intact, is a
    // prerequisite that exists (a name cut at the space or the '#' would not) and whose change
    // makes the blob out of date.
    if (!on_path("make")) GTEST_SKIP() << "make is not on PATH";
    write_text(dir_ + "/Makefile", "include out.d\n" + out + ":\n\t@echo remade\n");
    const std::string make = "make -C " + sh_quote(dir_) + " -f Makefile " + sh_quote(out);
    test::CommandResult m = run(make);
    EXPECT_EQ(m.status, 0) << m.output;
    EXPECT_FALSE(contains(m.output, "remade")) << "up to date\n" << m.output;
    for (const std::string& input : {scene_, dir_ + "/my model.3d", dir_ + "/tex #1.png"}) {
        SCOPED_TRACE(input);
        fs::last_write_time(input, fs::last_write_time(out) + std::chrono::seconds(5));
        m = run(make);
        EXPECT_EQ(m.status, 0) << m.output;
        EXPECT_TRUE(contains(m.output, "remade")) << m.output;
        fs::last_write_time(out, fs::last_write_time(input) + std::chrono::seconds(5));
        EXPECT_FALSE(contains(run(make).output, "remade"));
    }
}

TEST_F(Orreryc, DepsNotWrittenOnFailure) {
    write_text(scene_, "<world><group><models><model file=\"nowhere.3d\" /></models></group>"
                       "</world>\n");
    const test::CommandResult r =
        run(orreryc(sh_quote(scene_) + " -o " + sh_quote(dir_ + "/o.orb") + " --deps " +
                    sh_quote(dir_ + "/o.d")));
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_FALSE(file_exists(dir_ + "/o.d"));
}

TEST_F(Orreryc, VerbosePrintsStagesAndCounts) {
    const std::string out = dir_ + "/out.orb";
    const test::CommandResult r = run(orreryc("-v " + sh_quote(scene_) + " -o " + sh_quote(out)));
    ASSERT_EQ(r.status, 0) << r.output;
    const size_t size = static_cast<size_t>(fs::file_size(out));
    EXPECT_TRUE(contains(r.output, out + ": " + std::to_string(size) + " bytes")) << r.output;
    size_t last = 0;
    for (const char* stage :
         {"read XML", "resolve models", "tessellate", "cook textures and materials",
          "flatten and frame camera", "pack geometry", "build command list", "serialise blob"}) {
        const size_t at = r.output.find(stage);
        EXPECT_NE(at, std::string::npos) << stage << "\n" << r.output;
        if (at == std::string::npos) continue;
        EXPECT_GE(at, last) << stage << " out of order\n" << r.output;
        last = at;
    }
    EXPECT_TRUE(contains(r.output, " ms")) << r.output;
    EXPECT_TRUE(contains(r.output, "nodes 1 (0 animated), meshes 2")) << r.output;
    EXPECT_TRUE(contains(r.output, "draws 3")) << r.output;
    EXPECT_TRUE(contains(r.output, "textures 1, lights 1")) << r.output;
    EXPECT_TRUE(contains(r.output, "texels " + std::to_string((16 + 4 + 1) * 4) + " B"))
        << r.output;
    // Without -v, nothing.
    const test::CommandResult quiet = run(orreryc(sh_quote(scene_) + " -o " + sh_quote(out)));
    EXPECT_EQ(quiet.status, 0);
    EXPECT_EQ(quiet.output, "");
}

// The blob's window width, or 0 when there is no valid blob.
uint32_t blob_width(const std::string& path) {
    Result<Blob> blob = load_blob(path);
    return blob ? blob->scene->window()->width() : 0;
}

uint32_t blob_vertices(const std::string& path) {
    Result<Blob> blob = load_blob(path);
    return blob ? blob->scene->vertices()->size() : 0;
}

// Rewrites `path` with `text` and moves its modification time a second past the old one.
void touch_with(const std::string& path, const std::string& text) {
    const fs::file_time_type before = fs::last_write_time(path);
    write_text(path, text);
    fs::last_write_time(path,
                        std::max(before + std::chrono::seconds(1), fs::last_write_time(path)));
}

TEST_F(Orreryc, WatchRecompilesOnChange) {
    const std::string out = dir_ + "/out.orb";
    Background watch(orreryc("--watch " + sh_quote(scene_) + " -o " + sh_quote(out)),
                     dir_ + "/watch.log");
    ASSERT_TRUE(watch.started());
    ASSERT_TRUE(wait_for([&] { return blob_width(out) == 320; }, 10.0)) << watch.output();
    const uint32_t vertices = blob_vertices(out);

    // The scene changes.
    touch_with(scene_, scene_xml(400));
    EXPECT_TRUE(wait_for([&] { return blob_width(out) == 400; }, 5.0))
        << "width " << blob_width(out) << "\n"
        << watch.output();

    // A model it uses changes.
    touch_with(dir_ + "/my model.3d", format_3d(make_box(1.0f, 5), "a finer box"));
    EXPECT_TRUE(wait_for([&] { return blob_vertices(out) > vertices; }, 5.0))
        << "vertices " << blob_vertices(out) << "\n"
        << watch.output();

    // A broken scene: the blob goes, the watch goes on; fixed, the blob comes back.
    touch_with(scene_, "<world><group>\n");
    EXPECT_TRUE(wait_for([&] { return !file_exists(out); }, 5.0)) << watch.output();
    EXPECT_TRUE(watch.running()) << watch.output();
    touch_with(scene_, scene_xml(500));
    EXPECT_TRUE(wait_for([&] { return blob_width(out) == 500; }, 5.0)) << watch.output();
    EXPECT_TRUE(watch.running()) << watch.output();
    watch.stop();
    const std::string log = read_text(dir_ + "/watch.log");
    EXPECT_TRUE(contains(log, "compiled " + scene_)) << log;
    EXPECT_TRUE(contains(log, "failed " + scene_)) << log;
}

// =============================================================================================
// 7. The window, under Xvfb

struct Picture {
    int width = 0, height = 0;
    std::vector<unsigned char> rgba;
};

std::optional<Picture> decode(const std::string& path) {
    const std::string bytes = test::read_text(path);
    Result<MipLevel> image =
        decode_image(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
    if (!image) return std::nullopt;
    Picture p;
    p.width = int(image->width);
    p.height = int(image->height);
    p.rgba = std::move(image->rgba);
    return p;
}

// The start of a command line that runs the rest under a fresh Xvfb with Mesa's GLX (llvmpipe),
// for at most 60 s. Each call starts looking for a free display at another number, so that
// tests (or test runs) side by side do not race for the same one.
std::string xvfb(int seconds = 60) {
    static int calls = 0;
    const int first = 100 + static_cast<int>((getpid() * 37 + 11 * calls++) % 4000);
    return "__GLX_VENDOR_LIBRARY_NAME=mesa timeout --foreground " + std::to_string(seconds) +
           " xvfb-run -a -n " + std::to_string(first) + " -s \"-screen 0 1280x1024x24\" ";
}

const char* const kLitScene = R"(<world>
<window width="320" height="240" />
<camera><position x="4" y="3" z="5" /><lookAt x="0" y="0" z="0" /></camera>
<lights><light type="point" posX="5" posY="8" posZ="4" /></lights>
<group>
<models>
<model file="sphere_1_16_12.3d"><texture file="tex.png" /></model>
</models>
<group>
<transform><rotate time="4" x="0" y="1" z="0" /><translate x="2" y="0" z="0" /></transform>
<models><model file="box_1_1.3d"><color><diffuse R="200" G="60" B="40" /></color></model></models>
</group>
</group>
</world>
)";

const char* const kWireScene = R"(<world>
<window width="300" height="200" />
<camera><position x="3" y="4" z="6" /><lookAt x="0" y="0" z="0" /></camera>
<group>
<models><model file="sphere_1_12_8.3d" /><model file="box_2_1.3d" /></models>
</group>
</world>
)";

// Pixels of `a` and `b` (the same size) that differ by more than 2 in some channel.
struct Difference {
    size_t pixels = 0, differing = 0;
    int worst = 0;
};

Difference compare(const Picture& a, const Picture& b) {
    Difference d;
    d.pixels = a.rgba.size() / 4;
    for (size_t i = 0; i < a.rgba.size(); i += 4) {
        int most = 0;
        for (size_t k = 0; k < 4; ++k)
            most = std::max(most, std::abs(a.rgba[i + k] - b.rgba[i + k]));
        d.worst = std::max(d.worst, most);
        d.differing += most > 2;
    }
    return d;
}

// Pixels the same colour as the top-left one.
size_t background_pixels(const Picture& p) {
    size_t n = 0;
    for (size_t i = 0; i < p.rgba.size(); i += 4)
        n += std::equal(p.rgba.begin() + i, p.rgba.begin() + i + 3, p.rgba.begin());
    return n;
}

class Window : public ::testing::Test {
  protected:
    void SetUp() override {
        if (!on_path("xvfb-run")) GTEST_SKIP() << "xvfb-run is not on PATH";
        dir_ = test_dir();
    }
    std::string compile(const std::string& name, const std::string& xml) {
        write_text(dir_ + "/" + name + ".xml", xml);
        const std::string blob = dir_ + "/" + name + ".orb";
        const test::CommandResult r =
            run(sh_quote(bin_path("orreryc")) + " " + sh_quote(dir_ + "/" + name + ".xml") +
                " -o " + sh_quote(blob));
        EXPECT_EQ(r.status, 0) << r.output;
        return blob;
    }
    // The viewer's third frame, through its screenshot.
    std::optional<Picture> view(const std::string& blob, const std::string& options,
                                const std::string& shot) {
        const test::CommandResult v =
            run(xvfb() + sh_quote(bin_path("orrery")) + " view --debug-gl " + sh_quote(blob) +
                " --screenshot " + sh_quote(shot) + " --screenshot-after 3 " + options);
        EXPECT_EQ(v.status, 0) << v.output;
        EXPECT_FALSE(contains(v.output, "GL debug: error")) << v.output;
        EXPECT_FALSE(contains(v.output, "no debug output")) << v.output;
        EXPECT_TRUE(contains(v.output, "screenshot: " + shot)) << v.output;
        EXPECT_TRUE(contains(v.output, "controls")) << v.output;
        return decode(shot);
    }
    std::optional<Picture> render(const std::string& blob, const std::string& options,
                                  const std::string& png) {
        const test::CommandResult h = run(sh_quote(bin_path("orrery")) + " render --debug-gl " +
                                          sh_quote(blob) + " -o " + sh_quote(png) + " " + options);
        EXPECT_EQ(h.status, 0) << h.output;
        EXPECT_FALSE(contains(h.output, "GL debug: error")) << h.output;
        return decode(png);
    }
    void expect_same(const Picture& a, const Picture& b) {
        ASSERT_EQ(a.width, b.width);
        ASSERT_EQ(a.height, b.height);
        const Difference d = compare(a, b);
        EXPECT_LE(d.differing, d.pixels / 1000)
            << d.differing << " of " << d.pixels << " pixels differ by more than 2 (worst "
            << d.worst << ")";
    }
    void screenshot_matches_render(const std::string& blob) {
        const std::optional<Picture> shot = view(blob, "--axes --paused", blob + ".shot.png");
        const std::optional<Picture> ref = render(blob, "--axes", blob + ".ref.png");
        ASSERT_TRUE(shot);
        ASSERT_TRUE(ref);
        expect_same(*shot, *ref);
        EXPECT_LT(background_pixels(*shot), shot->rgba.size() / 4 * 98 / 100)
            << "the screenshot is nearly all background";
        // The comparison can tell frames apart: without the axes is another picture.
        const std::optional<Picture> no_axes = render(blob, "", blob + ".noaxes.png");
        ASSERT_TRUE(no_axes);
        EXPECT_GT(compare(*shot, *no_axes).differing, shot->rgba.size() / 4 / 1000);
    }
    std::string dir_;
};

TEST_F(Window, LitTexturedScreenshotMatchesHeadlessRender) {
    write_png_texture(dir_ + "/tex.png", 16, 16);
    const std::string blob = compile("lit", kLitScene);
    screenshot_matches_render(blob);
    // The window had the scene's size.
    const std::optional<Picture> shot = decode(blob + ".shot.png");
    ASSERT_TRUE(shot);
    EXPECT_EQ(shot->width, 320);
    EXPECT_EQ(shot->height, 240);
}

TEST_F(Window, WireframeScreenshotMatchesHeadlessRender) {
    const std::string blob = compile("wire", kWireScene);
    screenshot_matches_render(blob);
    const std::optional<Picture> shot = decode(blob + ".shot.png");
    ASSERT_TRUE(shot);
    EXPECT_EQ(shot->width, 300);
    EXPECT_EQ(shot->height, 200);
}

// Two lit spheres left of the inspector panel (which docks at the right 380 pixels of 640):
// A at x = -5 (about pixel 112), B at x = -2.5 (about pixel 216), both on row 240.
const char* const kPickScene = R"(<world>
<window width="640" height="480" />
<camera><position x="0" y="0" z="10" /><lookAt x="0" y="0" z="0" /></camera>
<lights><light type="directional" dirX="0" dirY="0" dirZ="1" /></lights>
<group>
<group><transform><translate x="-5" y="0" z="0" /></transform>
<models><model file="sphere_1_24_16.3d" /></models>
</group>
<group><transform><translate x="-2.5" y="0" z="0" /></transform>
<models><model file="box_1.6_1.3d" /></models>
</group>
</group>
</world>
)";

// The inspector under Xvfb: scripted clicks (--click, the same path as the mouse's) pick the
// model under the cursor, print its file:line, and the screenshot shows the panel and the
// orange outline around the last one picked only.
TEST_F(Window, InspectorClickPicksTheModelUnderTheCursor) {
    const std::string blob = compile("pick", kPickScene);
    const std::string xml = dir_ + "/pick.xml", shot = dir_ + "/pick.png";
    const test::CommandResult v =
        run(xvfb() + sh_quote(bin_path("orrery")) + " view " + sh_quote(blob) +
            " --inspector --paused --click 216,240 --click 20,20 --click 112,240 --screenshot " +
            sh_quote(shot) + " --screenshot-after 8");
    ASSERT_EQ(v.status, 0) << v.output;
    const size_t b = v.output.find("picked: " + xml + ":10 (");
    const size_t nothing = v.output.find("picked: nothing");
    const size_t a = v.output.find("picked: " + xml + ":7 (");
    ASSERT_NE(b, std::string::npos) << v.output;
    ASSERT_NE(nothing, std::string::npos) << v.output;
    ASSERT_NE(a, std::string::npos) << v.output;
    EXPECT_LT(b, nothing);
    EXPECT_LT(nothing, a);
    EXPECT_TRUE(contains(v.output, ", sphere 1 24 16)\n")) << v.output;
    EXPECT_TRUE(contains(v.output, "I        inspector panel")) << v.output;

    const std::optional<Picture> p = decode(shot);
    ASSERT_TRUE(p);
    ASSERT_EQ(p->width, 640);
    size_t orange_a = 0, orange_elsewhere = 0, panel = 0;
    for (int y = 0; y < p->height; ++y) {
        for (int x = 0; x < p->width; ++x) {
            const unsigned char* c = &p->rgba[(size_t(y) * p->width + x) * 4];
            const bool orange = c[0] == 255 && c[1] == 140 && c[2] == 0;
            const bool near_a = x >= 50 && x < 175 && y >= 175 && y < 305;
            (orange && near_a ? orange_a : orange_elsewhere) += orange;
            panel += x >= 260 && (c[0] || c[1] || c[2]);
        }
    }
    EXPECT_GT(orange_a, 150u) << "an outline around sphere A";
    EXPECT_EQ(orange_elsewhere, 0u) << "no outline anywhere else (B was deselected)";
    EXPECT_GT(panel, size_t(380 * 480 / 2)) << "the panel covers the right of the window";
}

// name= on the groups and models: a pick prints the model's name and its group's. Under
// --debug-gl, with the panel drawn, GL reports no error.
TEST_F(Window, APickPrintsTheNames) {
    std::string xml = kPickScene;
    const auto name = [&](const std::string& what, const std::string& with) {
        const size_t at = xml.find(what);
        ASSERT_NE(at, std::string::npos) << what;
        xml.replace(at, what.size(), with);
    };
    name("<group><transform><translate x=\"-5\"",
         "<group name=\"Left\"><transform><translate x=\"-5\"");
    name("<model file=\"sphere_1_24_16.3d\" />",
         "<model file=\"sphere_1_24_16.3d\" name=\"Ball A\" />");
    const std::string blob = compile("named_pick", xml);
    const std::string source = dir_ + "/named_pick.xml";
    const test::CommandResult v = run(
        xvfb() + sh_quote(bin_path("orrery")) + " view --debug-gl " + sh_quote(blob) +
        " --inspector --paused --click 112,240 --click 216,240 --screenshot-after 4 --screenshot " +
        sh_quote(dir_ + "/named_pick.png"));
    ASSERT_EQ(v.status, 0) << v.output;
    EXPECT_TRUE(contains(v.output, "picked: " + source + ":7 (model ")) << v.output;
    EXPECT_TRUE(contains(v.output, " \"Ball A\" in \"Left\", sphere 1 24 16)\n")) << v.output;
    // B has no name and neither has its group nor the one above it.
    EXPECT_TRUE(contains(v.output, "picked: " + source + ":10 (model ")) << v.output;
    EXPECT_FALSE(contains(v.output, "in \"Left\", box")) << v.output;
    EXPECT_FALSE(contains(v.output, "GL debug: error")) << v.output;
    EXPECT_FALSE(contains(v.output, "no debug output")) << v.output;
}

// Scripted clicks over the panel go to ImGui as the mouse's would: after A is picked in the
// view (the tree opens at it), a click opens B's group (row 190 of ImGui's default 17-pixel
// rows), one selects B's model row in the tree (printed like a pick, outlined), and one ticks
// "isolate selection": the screenshot shows B alone, outlined, and A is gone.
TEST_F(Window, InspectorTreeSelectsAndIsolates) {
    const std::string blob = compile("tree", kPickScene);
    const std::string xml = dir_ + "/tree.xml", shot = dir_ + "/tree.png";
    const test::CommandResult v =
        run(xvfb() + sh_quote(bin_path("orrery")) + " view " + sh_quote(blob) +
            " --inspector --paused --click 112,240 --click 420,190 --click 440,241 --click 336,36"
            " --screenshot " +
            sh_quote(shot) + " --screenshot-after 14");
    ASSERT_EQ(v.status, 0) << v.output;
    const size_t a = v.output.find("picked: " + xml + ":7 (");
    const size_t b = v.output.find("picked: " + xml + ":10 (");
    ASSERT_NE(a, std::string::npos) << v.output;
    ASSERT_NE(b, std::string::npos) << "B selected in the tree\n" << v.output;
    EXPECT_LT(a, b);
    const std::optional<Picture> p = decode(shot);
    ASSERT_TRUE(p);
    size_t a_lit = 0, b_lit = 0, orange_b = 0;
    for (int y = 150; y < 330; ++y) {
        for (int x = 0; x < 300; ++x) {
            const unsigned char* c = &p->rgba[(size_t(y) * p->width + x) * 4];
            const bool lit = c[0] || c[1] || c[2];
            const bool orange = c[0] == 255 && c[1] == 140 && c[2] == 0;
            (x < 160 ? a_lit : b_lit) += lit;
            orange_b += orange && x >= 160;
        }
    }
    EXPECT_EQ(a_lit, 0u) << "A is not drawn when B is isolated";
    EXPECT_GT(b_lit, 2000u) << "B is drawn";
    EXPECT_GT(orange_b, 100u) << "B is outlined";
}

TEST_F(Window, StartTimeIsTheFrameTime) {
    write_png_texture(dir_ + "/tex.png", 16, 16);
    const std::string blob = compile("lit", kLitScene);
    const std::optional<Picture> shot = view(blob, "--time 1.5 --paused", dir_ + "/shot.png");
    const std::optional<Picture> ref = render(blob, "--time 1.5", dir_ + "/ref.png");
    const std::optional<Picture> at_zero = render(blob, "--time 0", dir_ + "/zero.png");
    ASSERT_TRUE(shot && ref && at_zero);
    expect_same(*shot, *ref);
    // The box has gone a third of the way round: another picture.
    EXPECT_GT(compare(*shot, *at_zero).differing, shot->rgba.size() / 4 / 1000);
}

// The reference overlay (--reference): kLitScene at time 0 under a synthetic "screenshot", the
// same scene at time 1.5 (the box a third of the way round). What the window shows is `orrery
// render --overlay`'s picture, and it prints render's score.
class Overlay : public Window {
  protected:
    void SetUp() override {
        Window::SetUp();
        if (IsSkipped()) return;
        write_png_texture(dir_ + "/tex.png", 16, 16);
        blob_ = compile("lit", kLitScene);
        reference_ = dir_ + "/reference.png";
        ASSERT_TRUE(render(blob_, "--time 1.5", reference_));
    }
    // The viewer's output at the third frame, its screenshot in `shot`.
    test::CommandResult view_overlay(const std::string& options, const std::string& shot,
                                     int frames = 3) {
        return run(xvfb() + sh_quote(bin_path("orrery")) + " view --debug-gl --paused " +
                   sh_quote(blob_) + " --screenshot " + sh_quote(shot) + " --screenshot-after " +
                   std::to_string(frames) + " " + options);
    }
    std::string with_reference(const std::string& overlay) const {
        return "--reference " + sh_quote(reference_) + (overlay.empty() ? "" : " --overlay ") +
               overlay;
    }
    // The line `PATH: block score 0.xxxx` in `output`; "" when there is none.
    std::string score_line(const std::string& output) const {
        const size_t at = output.find(reference_ + ": ");
        if (at == std::string::npos) return "";
        return output.substr(at, output.find('\n', at) - at);
    }
    void expect_identical(const Picture& a, const Picture& b) {
        ASSERT_EQ(a.width, b.width);
        ASSERT_EQ(a.height, b.height);
        size_t differing = 0;
        for (size_t i = 0; i < a.rgba.size(); ++i)
            differing += i % 4 != 3 && a.rgba[i] != b.rgba[i];
        EXPECT_EQ(differing, 0u) << "colour bytes that differ";
    }
    std::string blob_, reference_;
};

TEST_F(Overlay, TheWindowShowsRendersOverlayAndPrintsItsScore) {
    for (const std::string overlay : {"difference", "blend --overlay-opacity 0.5"}) {
        SCOPED_TRACE(overlay);
        const std::string shot = dir_ + "/shot.png", out = dir_ + "/out.png";
        const test::CommandResult v = view_overlay(with_reference(overlay), shot);
        ASSERT_EQ(v.status, 0) << v.output;
        EXPECT_FALSE(contains(v.output, "GL debug: error")) << v.output;
        const test::CommandResult r =
            run(sh_quote(bin_path("orrery")) + " render " + sh_quote(blob_) + " -o " +
                sh_quote(out) + " " + with_reference(overlay));
        ASSERT_EQ(r.status, 0) << r.output;
        const std::optional<Picture> viewed = decode(shot), rendered = decode(out);
        const std::optional<Picture> plain = render(blob_, "", dir_ + "/plain.png");
        ASSERT_TRUE(viewed && rendered && plain);
        expect_identical(*viewed, *rendered);
        EXPECT_GT(compare(*viewed, *plain).differing, viewed->rgba.size() / 4 / 100)
            << "the overlay changed the picture";
        const std::string line = score_line(r.output);
        EXPECT_TRUE(contains(line, ": block score 0.")) << r.output;
        EXPECT_EQ(score_line(v.output), line) << v.output;
    }
}

// F3 (scripted with --key, one press after each frame) steps blend → difference and flicker →
// off; flicker shows the reference for 30 frames, then the frame.
TEST_F(Overlay, F3CyclesTheModes) {
    const std::optional<Picture> difference =
        render(blob_, with_reference("difference"), dir_ + "/difference.png");
    const std::optional<Picture> plain = render(blob_, "", dir_ + "/plain.png");
    const std::optional<Picture> reference = decode(reference_);
    ASSERT_TRUE(difference && plain && reference);
    const std::string shot = dir_ + "/shot.png";
    test::CommandResult v = view_overlay(with_reference("") + " --key F3", shot);
    ASSERT_EQ(v.status, 0) << v.output;
    EXPECT_TRUE(contains(v.output, "overlay: difference\n")) << v.output;
    std::optional<Picture> p = decode(shot);
    ASSERT_TRUE(p);
    expect_identical(*p, *difference);

    v = view_overlay(with_reference("flicker"), shot);
    ASSERT_EQ(v.status, 0) << v.output;
    p = decode(shot);
    ASSERT_TRUE(p);
    expect_identical(*p, *reference);

    // Frames 31 to 60 show the frame.
    v = view_overlay(with_reference("flicker"), shot, 35);
    ASSERT_EQ(v.status, 0) << v.output;
    p = decode(shot);
    ASSERT_TRUE(p);
    expect_identical(*p, *plain);

    v = view_overlay(with_reference("flicker") + " --key F3", shot);
    ASSERT_EQ(v.status, 0) << v.output;
    EXPECT_TRUE(contains(v.output, "overlay: off\n")) << v.output;
    p = decode(shot);
    ASSERT_TRUE(p);
    expect_identical(*p, *plain);
    // Off still scores the frame.
    EXPECT_TRUE(contains(score_line(v.output), ": block score 0.")) << v.output;
}

// The score reads the frame back only when the picture changed: a paused, still view scores
// its first frame and never again; one key that changes the picture (X, the axes) scores once
// more, by the screenshot at the latest. -v prints the count with the screenshot.
TEST_F(Overlay, AStillViewIsScoredOnce) {
    const std::string shot = dir_ + "/shot.png";
    test::CommandResult v = view_overlay("-v " + with_reference(""), shot, 12);
    ASSERT_EQ(v.status, 0) << v.output;
    EXPECT_TRUE(contains(v.output, "(1 frames scored)")) << v.output;
    v = view_overlay("-v --key X " + with_reference(""), shot, 12);
    ASSERT_EQ(v.status, 0) << v.output;
    EXPECT_TRUE(contains(v.output, "(2 frames scored)")) << v.output;
    const std::optional<Picture> p = decode(shot);
    const std::optional<Picture> axes =
        render(blob_, "--axes " + with_reference("blend"), dir_ + "/axes.png");
    ASSERT_TRUE(p && axes);
    expect_identical(*p, *axes);
    const test::CommandResult r =
        run(sh_quote(bin_path("orrery")) + " render --axes " + sh_quote(blob_) + " -o " +
            sh_quote(dir_ + "/axes.png") + " " + with_reference(""));
    EXPECT_EQ(score_line(v.output), score_line(r.output)) << v.output << r.output;
}

// With the inspector open (its Reference section drawn, under --debug-gl), the overlay is under
// the panel: left of it, the screenshot is render's difference.
TEST_F(Overlay, TheInspectorDrawsOverTheOverlay) {
    const std::string shot = dir_ + "/shot.png";
    const test::CommandResult v = view_overlay("--inspector " + with_reference("difference"), shot);
    ASSERT_EQ(v.status, 0) << v.output;
    EXPECT_FALSE(contains(v.output, "GL debug: error")) << v.output;
    const std::optional<Picture> p = decode(shot);
    const std::optional<Picture> difference =
        render(blob_, with_reference("difference"), dir_ + "/difference.png");
    ASSERT_TRUE(p && difference);
    ASSERT_EQ(p->width, 320);
    size_t differing = 0, panel = 0;
    for (int y = 0; y < p->height; ++y)
        for (int x = 0; x < p->width; ++x)
            for (int c = 0; c < 3; ++c) {
                const size_t i = (size_t(y) * p->width + x) * 4 + c;
                (x < 160 ? differing : panel) += p->rgba[i] != difference->rgba[i];
            }
    EXPECT_EQ(differing, 0u) << "left of the panel";
    EXPECT_GT(panel, 160u * 240u) << "the panel is drawn over the right half";
}

TEST_F(Overlay, F3WithoutAReferenceSaysSoOnceAndChangesNothing) {
    const std::string shot = dir_ + "/shot.png";
    const test::CommandResult v = view_overlay("--key F3 --key F3", shot, 4);
    ASSERT_EQ(v.status, 0) << v.output;
    const std::string said = "start the viewer with --reference";
    const size_t at = v.output.find(said);
    EXPECT_NE(at, std::string::npos) << v.output;
    EXPECT_EQ(v.output.find(said, at + 1), std::string::npos) << "said once\n" << v.output;
    EXPECT_FALSE(contains(v.output, "\noverlay: ")) << v.output;
    const std::optional<Picture> p = decode(shot), plain = render(blob_, "", dir_ + "/plain.png");
    ASSERT_TRUE(p && plain);
    expect_identical(*p, *plain);
}

TEST_F(Overlay, AnUnusableReferenceIsRefusedBeforeAWindowOpens) {
    std::vector<uint8_t> black(size_t(50) * 40 * 4, 0);
    for (size_t i = 3; i < black.size(); i += 4)
        black[i] = 255; // opaque: a transparent edge would be taken for a window frame
    const std::string small = dir_ + "/small.png";
    ASSERT_TRUE(stbi_write_png(small.c_str(), 50, 40, 4, black.data(), 50 * 4));
    test::CommandResult v = view_overlay("--reference " + sh_quote(small), dir_ + "/shot.png");
    EXPECT_EQ(v.status, 1) << v.output;
    EXPECT_TRUE(contains(v.output, small + ": error: the reference is 50x40 (its client area), "
                                           "the frame 320x240"))
        << v.output;
    EXPECT_FALSE(contains(v.output, "controls")) << "no window was opened\n" << v.output;
    write_text(dir_ + "/not_a.png", "not a PNG");
    v = view_overlay("--reference " + sh_quote(dir_ + "/not_a.png"), dir_ + "/shot.png");
    EXPECT_EQ(v.status, 1) << v.output;
    EXPECT_TRUE(contains(v.output, "not_a.png: error: cannot read the reference")) << v.output;
    v = view_overlay("--overlay difference", dir_ + "/shot.png");
    EXPECT_EQ(v.status, 2) << "--overlay needs --reference\n" << v.output;
}

// F2 prints the view through the same function as the tests' round trips: at first the scene's
// camera to the bit (the orbit camera rebuilt from its angles would say y="29.9999962"), after
// a zoom step the orbit camera's, as OrbitCamera computes it.
TEST_F(Window, F2PrintsTheViewAsACameraElement) {
    const std::string blob = compile("f2", R"(<world>
<window width="160" height="120" />
<camera><position x="0" y="30" z="46" /><lookAt x="0" y="-5" z="0" />
<projection fov="50" near="0.3" far="500" /></camera>
<group><models><model file="box_1_2.3d" /></models></group>
</world>)");
    Result<Blob> loaded = load_blob(blob);
    ASSERT_TRUE(loaded) << loaded.error().what;
    const fb::Camera camera = *loaded->scene->camera();
    const CameraPose home = scene_camera_pose(camera);
    OrbitCamera orbit = OrbitCamera::from_pose(home);
    orbit.zoom(1.0f);
    const std::string shot = dir_ + "/f2.png";
    const test::CommandResult v =
        run(xvfb() + sh_quote(bin_path("orrery")) + " view " + sh_quote(blob) +
            " --key F2 --key + --key F2 --screenshot " + sh_quote(shot) + " --screenshot-after 6");
    ASSERT_EQ(v.status, 0) << v.output;
    const std::string first = camera_xml(home, camera), zoomed = camera_xml(orbit.pose(), camera);
    ASSERT_NE(first, zoomed);
    const size_t at = v.output.find(first);
    EXPECT_NE(at, std::string::npos) << v.output;
    EXPECT_NE(v.output.find(zoomed, at + first.size()), std::string::npos) << v.output;
    const test::CommandResult bad =
        run(sh_quote(bin_path("orrery")) + " view " + sh_quote(blob) + " --key F99");
    EXPECT_EQ(bad.status, 2) << bad.output;
}

TEST_F(Window, BadBlobIsRefusedBeforeOpeningAWindow) {
    write_text(dir_ + "/bad.orb", "garbage, not a blob, long enough to have a header");
    const test::CommandResult r =
        run(xvfb() + sh_quote(bin_path("orrery")) + " view " + sh_quote(dir_ + "/bad.orb"));
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_TRUE(contains(r.output, "not an Orrery blob")) << r.output;
}

TEST_F(Window, WatchReloadsAndSurvivesABadBlob) {
    if (!on_path("stdbuf")) GTEST_SKIP() << "stdbuf is not on PATH";
    const std::string blob = compile("watched", window_scene(320, 240));
    const std::string second = compile_xml(dir_ + "/second.xml", window_scene(200, 100));
    ASSERT_FALSE(second.empty());
    // stdbuf: the viewer's stdout goes to a file, line by line, so it can be read while it runs.
    Background viewer(xvfb() + "stdbuf -oL " + sh_quote(bin_path("orrery")) + " view " +
                          sh_quote(blob) + " --watch --paused --screenshot-after 100000000",
                      dir_ + "/viewer.log");
    ASSERT_TRUE(viewer.started());
    ASSERT_TRUE(wait_for([&] { return contains(viewer.output(), "controls"); }, 30.0))
        << viewer.output();

    replace_file(blob, second, fs::last_write_time(blob) + std::chrono::seconds(1));
    EXPECT_TRUE(wait_for([&] { return contains(viewer.output(), "reloaded " + blob); }, 5.0))
        << viewer.output();

    replace_file(blob, "not a blob at all, and long enough to have a header",
                 fs::last_write_time(blob) + std::chrono::seconds(1));
    EXPECT_TRUE(wait_for(
        [&] { return contains(viewer.output(), "still showing the previous version"); }, 5.0))
        << viewer.output();
    const std::string log = viewer.output();
    EXPECT_TRUE(contains(log, blob + ": error: not an Orrery blob")) << log;
    // Still running, on the old blob.
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    EXPECT_TRUE(viewer.running()) << viewer.output();
    viewer.stop();
}

// The same in the viewer: a bad blob written over the watched file in place is reported and
// the viewer goes on drawing the previous version.
TEST_F(Window, WatchSurvivesABadBlobWrittenInPlace) {
    if (!on_path("stdbuf")) GTEST_SKIP() << "stdbuf is not on PATH";
    const std::string blob =
        compile("inplace", "<world>\n<window width=\"200\" height=\"150\" />\n<group>\n"
                           "<models><model file=\"sphere_1_32_32.3d\" /></models>\n"
                           "</group>\n</world>\n");
    Background viewer(xvfb() + "stdbuf -oL " + sh_quote(bin_path("orrery")) + " view " +
                          sh_quote(blob) + " --watch --screenshot-after 100000000",
                      dir_ + "/viewer.log");
    ASSERT_TRUE(viewer.started());
    ASSERT_TRUE(wait_for([&] { return contains(viewer.output(), "controls"); }, 30.0))
        << viewer.output();
    const fs::file_time_type stamp = fs::last_write_time(blob);
    write_text(blob, "garbage written in place, as cp or a shell redirection does\n");
    fs::last_write_time(blob, stamp + std::chrono::seconds(1));
    const auto reported = [&] {
        return contains(viewer.output(), "still showing the previous version");
    };
    wait_for([&] { return reported() || !viewer.running(); }, 5.0);
    EXPECT_TRUE(reported()) << viewer.output();
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    EXPECT_TRUE(viewer.running()) << "the viewer died\n" << viewer.output();
    viewer.stop();
}

// The resident set of the process whose command line starts with `program` and names `arg`
// (the viewer under xvfb-run's shell), in bytes; 0 if there is none.
uint64_t resident_bytes_of(const std::string& program, const std::string& arg) {
    for (const fs::directory_entry& entry : fs::directory_iterator("/proc")) {
        const std::string name = entry.path().filename().string();
        if (name.find_first_not_of("0123456789") != std::string::npos) continue;
        const std::string cmdline = read_text(entry.path().string() + "/cmdline");
        const std::string first = cmdline.substr(0, cmdline.find('\0'));
        if (first != program || cmdline.find(arg) == std::string::npos) continue;
        std::ifstream statm(entry.path().string() + "/statm");
        uint64_t pages = 0, resident = 0;
        statm >> pages >> resident;
        return resident * uint64_t(sysconf(_SC_PAGESIZE));
    }
    return 0;
}

size_t count_of(const std::string& text, const std::string& part) {
    size_t n = 0;
    for (size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1))
        ++n;
    return n;
}

// The window's own reload path (tests/reload_test.cpp has the headless one): 1,000 reloads of
// a watched blob, good ones replaced whole and rewritten in place, bad ones cut short in place
// or garbage, each waited for in the viewer's output. The viewer keeps running, and its resident
// set after the first 100 reloads and at the end agree within 5%.
TEST_F(Window, WatchSurvivesAThousandReloadsWithFlatMemory) {
    if (!on_path("stdbuf")) GTEST_SKIP() << "stdbuf is not on PATH";
#if defined(__SANITIZE_ADDRESS__)
    // The sanitizers' run keeps the reloads (fewer: each is several times slower) but not the
    // memory comparison: AddressSanitizer's quarantine holds freed memory by design.
    const int reloads = 200;
#else
    const int reloads = 1000;
#endif
    // Two good blobs of about 250 KB, so that keeping one per reload would show.
    const std::string blob = compile(
        "thousand", "<world>\n<window width=\"96\" height=\"64\" />\n<group>\n"
                    "<models><model file=\"sphere_1_64_64.3d\" /></models>\n</group>\n</world>\n");
    const std::string second =
        compile_xml(dir_ + "/second.xml",
                    "<world>\n<window width=\"96\" height=\"64\" />\n<group>\n"
                    "<rotate time=\"4\" axisY=\"1\" /><models>"
                    "<model file=\"torus_1_0.3_64_64.3d\" /></models>\n</group>\n</world>\n");
    const std::string first = read_text(blob);
    ASSERT_GT(first.size(), 200000u);
    ASSERT_GT(second.size(), 200000u);
    Background viewer(xvfb(600) + "stdbuf -oL " + sh_quote(bin_path("orrery")) + " view " +
                          sh_quote(blob) + " --watch --watch-interval 0.005",
                      dir_ + "/viewer.log");
    ASSERT_TRUE(viewer.started());
    ASSERT_TRUE(wait_for([&] { return contains(viewer.output(), "controls"); }, 30.0))
        << viewer.output();
    const std::string reloaded = "reloaded " + blob;
    const std::string refused = "still showing the previous version";
    fs::file_time_type stamp = fs::last_write_time(blob);
    uint64_t after_100 = 0;
    for (int i = 0; i < reloads; ++i) {
        stamp += std::chrono::seconds(1);
        const std::string& bytes = (i / 4) % 2 ? second : first;
        // A write in place may be seen half done (refused) before its last stamp is: each
        // step waits for one more outcome of its own kind than the log had before the write.
        const bool expect_good = i % 4 < 2;
        const std::string& outcome = expect_good ? reloaded : refused;
        const size_t wanted = count_of(viewer.output(), outcome) + 1;
        switch (i % 4) {
        case 0:
            replace_file(blob, bytes, stamp);
            break;
        case 1: // in place, as cp does
            write_text(blob, bytes);
            fs::last_write_time(blob, stamp);
            break;
        case 2: // cut short
            write_text(blob, bytes.substr(0, bytes.size() / 3));
            fs::last_write_time(blob, stamp);
            break;
        default:
            replace_file(blob, "garbage, not a blob, but long enough for a header", stamp);
        }
        ASSERT_TRUE(wait_for(
            [&] { return count_of(viewer.output(), outcome) >= wanted || !viewer.running(); },
            20.0))
            << "reload " << i << "\n"
            << viewer.output().substr(0, 2000);
        ASSERT_TRUE(viewer.running()) << "the viewer died at reload " << i;
        if (i == 99) after_100 = resident_bytes_of(bin_path("orrery"), blob);
    }
    const uint64_t at_end = resident_bytes_of(bin_path("orrery"), blob);
    viewer.stop();
    const std::string log = viewer.output();
    EXPECT_GE(count_of(log, reloaded), size_t(reloads / 2));
    EXPECT_GE(count_of(log, refused), size_t(reloads / 2));
    ASSERT_GT(after_100, 0u);
    ASSERT_GT(at_end, 0u);
    const double growth = double(at_end) / double(after_100) - 1.0;
    std::printf("viewer resident set: %.1f MB after 100 reloads, %.1f MB after %d (%+.2f%%)\n",
                double(after_100) / 1e6, double(at_end) / 1e6, reloads, 100.0 * growth);
#if !defined(__SANITIZE_ADDRESS__)
    EXPECT_LT(std::abs(growth), 0.05);
#endif
}

// =============================================================================================
// 8. Where the start goes (-v) and what a frame costs (orrery bench)

// The "  NAME   12.34 ms" lines of a -v report, in order: name and milliseconds.
std::vector<std::pair<std::string, double>> stage_lines(const std::string& output) {
    std::vector<std::pair<std::string, double>> stages;
    std::istringstream in(output);
    std::string line;
    while (std::getline(in, line)) {
        if (line.size() < 8 || line.compare(0, 2, "  ") != 0 ||
            line.compare(line.size() - 3, 3, " ms") != 0)
            continue;
        const std::string body = line.substr(2, line.size() - 5);
        const size_t cut = body.find_last_of(' ');
        std::string name = body.substr(0, cut);
        name.erase(name.find_last_not_of(' ') + 1);
        stages.emplace_back(name, std::atof(body.c_str() + cut + 1));
    }
    return stages;
}

std::vector<std::string> names_of(const std::vector<std::pair<std::string, double>>& stages) {
    std::vector<std::string> names;
    for (const auto& s : stages)
        names.push_back(s.first);
    return names;
}

// Every stage took a time that is a number, at least 0, and the total is their sum.
void expect_sane_times(const std::vector<std::pair<std::string, double>>& stages) {
    ASSERT_FALSE(stages.empty());
    double sum = 0.0;
    for (size_t i = 0; i + 1 < stages.size(); ++i) {
        EXPECT_TRUE(std::isfinite(stages[i].second) && stages[i].second >= 0.0) << stages[i].first;
        sum += stages[i].second;
    }
    EXPECT_EQ(stages.back().first, "total");
    EXPECT_NEAR(stages.back().second, sum, 0.05 * stages.size());
}

// An animated wireframe scene: one static group, one spinning, one on a curve.
const char* const kAnimatedScene = R"(<world>
<window width="160" height="120" />
<camera><position x="6" y="4" z="8" /><lookAt x="0" y="0" z="0" /></camera>
<group>
<models><model file="sphere_1_16_12.3d" /></models>
<group>
<transform><rotate time="4" x="0" y="1" z="0" /><translate x="2" y="0" z="0" /></transform>
<models><model file="box_1_2.3d" /><model file="sphere_1_8_8.3d" /></models>
</group>
<group>
<transform><translate time="5"><point x="3" y="0" z="0" /><point x="0" y="0" z="3" />
<point x="-3" y="0" z="0" /><point x="0" y="0" z="-3" /></translate></transform>
<models><model file="cone_1_2_8_2.3d" /></models>
</group>
</group>
</world>
)";

class Stages : public ::testing::Test {
  protected:
    void SetUp() override { dir_ = test_dir(); }
    std::string compile(const std::string& name, const std::string& xml) {
        write_text(dir_ + "/" + name + ".xml", xml);
        const std::string blob = dir_ + "/" + name + ".orb";
        const test::CommandResult r =
            run(sh_quote(bin_path("orreryc")) + " " + sh_quote(dir_ + "/" + name + ".xml") +
                " -o " + sh_quote(blob));
        EXPECT_EQ(r.status, 0) << r.output;
        return blob;
    }
    std::string dir_;
};

TEST_F(Stages, RenderVerboseListsEveryStageInOrder) {
    const std::string blob = compile("animated", kAnimatedScene);
    const std::string png = dir_ + "/frame.png";
    const test::CommandResult r = run(sh_quote(bin_path("orrery")) + " render -v " +
                                      sh_quote(blob) + " -o " + sh_quote(png) + " --size 64x48");
    ASSERT_EQ(r.status, 0) << r.output;
    const auto stages = stage_lines(r.output);
    const std::vector<std::string> expected = {"map",         "verify",   "context", "upload",
                                               "first frame", "readback", "encode",  "total"};
    EXPECT_EQ(names_of(stages), expected) << r.output;
    expect_sane_times(stages);
    // The frame it describes: its size, draw calls and triangles.
    EXPECT_TRUE(contains(r.output, png + ": 64x48, ")) << r.output;
    EXPECT_TRUE(file_exists(png));
    // Without -v, nothing of it.
    const test::CommandResult quiet =
        run(sh_quote(bin_path("orrery")) + " render " + sh_quote(blob) + " -o " + sh_quote(png));
    EXPECT_EQ(quiet.status, 0) << quiet.output;
    EXPECT_TRUE(stage_lines(quiet.output).empty()) << quiet.output;
}

// A large blob, mapped or read into memory: either way the bytes are the file's, page aligned,
// and it verifies.
TEST_F(Stages, LargeBlobReadsBackByteForByte) {
    const std::string blob = compile(
        "large", "<world><group><models><model file=\"sphere_1_300_300.3d\" /></models></group>"
                 "</world>");
    const std::string bytes = read_text(blob);
    ASSERT_GT(bytes.size(), size_t(2) << 20);
    for (const bool copy : {false, true}) {
        Result<MappedFile> file = copy ? MappedFile::read_copy(blob) : MappedFile::open(blob);
        ASSERT_TRUE(file) << file.error().what;
        ASSERT_EQ(file->size(), bytes.size());
        EXPECT_EQ(reinterpret_cast<uintptr_t>(file->data()) % 4096, 0u);
        EXPECT_EQ(std::memcmp(file->data(), bytes.data(), bytes.size()), 0) << copy;
        Result<Blob> loaded = verify_file(std::move(*file));
        EXPECT_TRUE(loaded) << loaded.error().what;
    }
}

TEST_F(Window, ViewVerboseListsEveryStageInOrder) {
    const std::string blob = compile("wire", kWireScene);
    const std::string shot = dir_ + "/shot.png";
    const test::CommandResult r =
        run(xvfb() + sh_quote(bin_path("orrery")) + " view -v " + sh_quote(blob) +
            " --screenshot " + sh_quote(shot) + " --screenshot-after 1");
    ASSERT_EQ(r.status, 0) << r.output;
    const auto stages = stage_lines(r.output);
    const std::vector<std::string> expected = {"map",    "verify",      "context",
                                               "upload", "first frame", "readback",
                                               "encode", "present",     "total"};
    EXPECT_EQ(names_of(stages), expected) << r.output;
    expect_sane_times(stages);
    EXPECT_TRUE(contains(r.output, "screenshot: " + shot)) << r.output;
}

TEST_F(Window, ViewVerboseTimesALaterScreenshotOnItsOwn) {
    const std::string blob = compile("wire", kWireScene);
    const std::string shot = dir_ + "/shot.png";
    const test::CommandResult r =
        run(xvfb() + sh_quote(bin_path("orrery")) + " view -v " + sh_quote(blob) +
            " --screenshot " + sh_quote(shot) + " --screenshot-after 3");
    ASSERT_EQ(r.status, 0) << r.output;
    const std::vector<std::string> expected = {"map",         "verify",  "context", "upload",
                                               "first frame", "present", "total",   "readback",
                                               "encode",      "total"};
    EXPECT_EQ(names_of(stage_lines(r.output)), expected) << r.output;
}

// What the blob holds, read in process, to compare orrery bench's counts with.
struct BlobCounts {
    uint64_t triangles = 0;
    uint32_t nodes = 0, animated = 0, models = 0, batches = 0;
};

BlobCounts counts_of(const std::string& path) {
    BlobCounts c;
    Result<Blob> blob = load_blob(path);
    EXPECT_TRUE(blob) << blob.error().what;
    if (!blob) return c;
    for (const fb::DrawCommand* command : *blob->scene->commands())
        c.triangles += command->count() / 3;
    c.nodes = blob->scene->nodes()->size();
    for (const fb::Node* n : *blob->scene->nodes())
        c.animated += n->op_count() > 0;
    c.models = blob->scene->draws()->size();
    c.batches = blob->scene->batches()->size();
    return c;
}

TEST_F(Stages, BenchJsonHasEveryFieldWithSaneValues) {
    const std::string blob = compile("animated", kAnimatedScene);
    const test::CommandResult r = run(sh_quote(bin_path("orrery")) + " bench " + sh_quote(blob) +
                                      " --frames 7 --size 96x64 --json 2>/dev/null");
    ASSERT_EQ(r.status, 0) << r.output;
    JsonParser parser(r.output);
    const std::optional<Json> json = parser.parse();
    ASSERT_TRUE(json) << parser.error << "\n" << r.output;
    const Json& j = *json;
    const BlobCounts c = counts_of(blob);
    ASSERT_GT(c.triangles, 0u);
    EXPECT_EQ(j["frames"].integer(), 7);
    EXPECT_EQ(j["width"].integer(), 96);
    EXPECT_EQ(j["height"].integer(), 64);
    EXPECT_EQ(j["triangles"].integer(), static_cast<long long>(c.triangles));
    // Without culling every triangle is drawn, as the GPU counted them.
    EXPECT_EQ(j["triangles_drawn"].integer(), static_cast<long long>(c.triangles));
    EXPECT_EQ(j["nodes"].integer(), c.nodes);
    EXPECT_EQ(j["animated_nodes"].integer(), c.animated);
    EXPECT_EQ(c.animated, 2u);
    EXPECT_EQ(j["models"].integer(), c.models);
    EXPECT_EQ(j["batches"].integer(), c.batches);
    // One multi-draw per batch.
    EXPECT_EQ(j["draw_calls"].integer(), c.batches);
    const Json& cpu = j["cpu_ms"];
    double sum = 0.0;
    for (const char* part : {"animate", "upload", "submit"}) {
        ASSERT_EQ(cpu[part].type, Json::Type::Number) << part;
        EXPECT_TRUE(std::isfinite(cpu[part].number) && cpu[part].number >= 0.0) << part;
        sum += cpu[part].number;
    }
    EXPECT_NEAR(cpu["total"].number, sum, 1e-5);
    EXPECT_GT(cpu["submit"].number, 0.0);
    EXPECT_EQ(j["gpu_timer"].type, Json::Type::Bool);
    EXPECT_GE(j["gpu_ms"].number, 0.0);
    if (j["gpu_timer"].boolean) {
        EXPECT_GT(j["gpu_ms"].number, 0.0);
    }
    EXPECT_GT(j["frame_ms"].number, 0.0);
    EXPECT_GT(j["upload_ms"].number, 0.0);
    EXPECT_GT(j["first_frame_ms"].number, 0.0);
}

TEST_F(Stages, BenchTextAndUsage) {
    const std::string blob = compile("animated", kAnimatedScene);
    const test::CommandResult r =
        run(sh_quote(bin_path("orrery")) + " bench " + sh_quote(blob) + " --frames 3");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(contains(r.output, "3 frames at 160x120")) << r.output;
    for (const char* line : {"draw calls per frame", "triangles", "CPU per frame", "animate",
                             "upload", "submit", "GPU per frame", "wall per frame"})
        EXPECT_TRUE(contains(r.output, line)) << line << "\n" << r.output;
    EXPECT_EQ(run(sh_quote(bin_path("orrery")) + " bench " + sh_quote(blob) + " --frames 0").status,
              2);
    EXPECT_EQ(run(sh_quote(bin_path("orrery")) + " bench " + sh_quote(blob) + " --size 0x5").status,
              2);
    write_text(dir_ + "/bad.orb", "garbage, not a blob, long enough to have a header");
    const test::CommandResult bad =
        run(sh_quote(bin_path("orrery")) + " bench " + sh_quote(dir_ + "/bad.orb"));
    EXPECT_EQ(bad.status, 1) << bad.output;
    EXPECT_TRUE(contains(bad.output, "not an Orrery blob")) << bad.output;
}

} // namespace
} // namespace orrery
