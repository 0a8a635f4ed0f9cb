// The interactive viewer: a GLFW window that draws a blob with FPS and orbit cameras, the
// controls of viewer_controls.h (printed at start, F1 shows them on screen), stats in an
// overlay and the title, optional live reload of the blob when it changes on disk, and the
// inspector (I): a panel of what the blob holds, and picking — a click selects the model
// under the cursor, outlines it and prints its file:line. With a reference screenshot, F3 lays
// it over the frame and the conformance score is shown live (view/reference_view.h).
#pragma once

#include "blob/blob.h"
#include "headless/headless.h"
#include "reference/overlay_mode.h"
#include "stage_clock.h"
#include "view/viewer_controls.h"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace orrery {

struct ViewerOptions {
    bool axes = false;
    bool watch = false;           // reload the blob when the file changes, keeping the camera
    double watch_interval = 0.25; // seconds between checks of the file's modification time
    double start_time = 0.0;      // scene time at the first frame
    bool paused = false;          // start with the clock stopped
    int screenshot_after = -1;    // take a screenshot after this many frames and quit (tests)
    std::string screenshot_path;  // where screenshots go; empty: orrery-N.png in the cwd
    bool cull = false;            // frustum-cull on the GPU
    bool inspector = false;       // open the inspector panel at start
    // Scripted left clicks at window pixels (x, y from the top-left), one per frame after the
    // first: the same path as a real click (tests, and showing a selection in a screenshot).
    std::vector<std::pair<int, int>> clicks;
    // Scripted key presses, one per frame after the first, after that frame's click: the
    // same path as a pressed key (tests: F2's <camera> on stdout).
    std::vector<Key> keys;
    bool debug_gl = false; // a debug context, each GL debug message printed to stderr
    // --reference: the screenshot (as read_reference read it, at the window's size) and its
    // file, the overlay to start with (none: off) and the blend's weight of the reference.
    std::string reference_path;
    std::optional<Image> reference;
    std::optional<OverlayMode> overlay;
    float overlay_opacity = 0.5f;
};

// Runs until the window closes. Returns a process exit status; prints errors to stderr.
// With `stages` (-v), marks "context", "upload", "first frame" (and "readback" and "encode"
// when the first frame is screenshot) and "present" on it, then prints them after the first
// frame is on screen; later screenshots print their own readback and encode times.
int run_viewer(const std::string& path, Blob blob, const ViewerOptions& options,
               StageClock* stages = nullptr);

} // namespace orrery
