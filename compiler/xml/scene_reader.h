// XML front-end: reads a scene file in the course's XML language into the scene IR.
//
// Recognises the dialect from the root element (`<world>`, 2021 onwards) and reports every
// problem it finds as a diagnostic with the line it is on, carrying on where it can so one run
// shows several. Must not resolve models, touch the file system beyond the scene and the scene
// files it includes, or know about the blob.
#pragma once

#include "ir/diagnostics.h"
#include "ir/scene.h"
#include "resolve/file_search.h"

#include <string>

namespace orrery {

struct ReadOptions {
    SearchPaths search;  // for files included with <group file="...">
    bool strict = false; // the statements' rules: leniencies become errors
    // Where given, the milliseconds spent inside tinyxml2's Parse are added to it (orreryc -v:
    // how much of reading the XML is tinyxml2's and how much is ours).
    double* parse_milliseconds = nullptr;
};

// Reads `path`. On failure the returned scene is incomplete and `diagnostics` has errors.
Scene read_scene_file(const std::string& path, Diagnostics& diagnostics,
                      const ReadOptions& options = {});

// Reads scene text already in memory; `path` names it in diagnostics and anchors relative
// model names.
Scene read_scene_text(const std::string& text, const std::string& path, Diagnostics& diagnostics,
                      const ReadOptions& options = {});

} // namespace orrery
