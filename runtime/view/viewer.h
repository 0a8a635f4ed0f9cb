// The interactive viewer: a GLFW window that draws a blob with FPS and orbit cameras.
//
// Controls (printed at start): C switches FPS / orbit, left-drag looks or orbits, WASD moves,
// Space / Shift rise and sink, wheel zooms (orbit) or changes speed (FPS), R resets the
// camera to the scene's, X toggles the axes, Esc quits.
#pragma once

#include "blob/blob.h"

#include <string>

namespace orrery {

struct ViewerOptions {
    bool axes = false;
};

// Runs until the window closes. Returns a process exit status; prints errors to stderr.
int run_viewer(const Blob& blob, const std::string& title, const ViewerOptions& options);

} // namespace orrery
