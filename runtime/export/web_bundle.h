// The web page's script (three.js and Orrery's viewer, bundled by esbuild at build time) and
// its style sheet, built into the `orrery` program by cmake/OrreryWebBundle.cmake.
//
// Must not: be read from files at run time (the program carries them); depend on GL.
#pragma once

#include <optional>
#include <string_view>

namespace orrery {

struct WebBundle {
    std::string_view script; // one minified IIFE, ASCII, without "</script"
    std::string_view style;  // CSS
};

// The bundle built in, or nothing when orrery was built with -DORRERY_WEB=OFF.
std::optional<WebBundle> built_in_web_bundle();

} // namespace orrery
