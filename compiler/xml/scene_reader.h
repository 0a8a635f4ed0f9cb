// XML front-end: reads a scene file in the course's XML language into the scene IR.
//
// Recognises the dialect from the root element (`<world>`, 2021 onwards) and reports every
// problem it finds as a diagnostic with the line it is on, carrying on where it can so one run
// shows several. Must not resolve models, touch the file system beyond the scene itself, or
// know about the blob.
#pragma once

#include "ir/diagnostics.h"
#include "ir/scene.h"

#include <string>

namespace orrery {

// Reads `path`. On failure the returned scene is incomplete and `diagnostics` has errors.
Scene read_scene_file(const std::string& path, Diagnostics& diagnostics);

// Reads scene text already in memory; `path` names it in diagnostics and anchors relative
// model names.
Scene read_scene_text(const std::string& text, const std::string& path, Diagnostics& diagnostics);

} // namespace orrery
