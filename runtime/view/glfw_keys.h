// GLFW's key codes as the viewer controls' keys (view/viewer_controls.h). Part of orrery_viewer,
// the one library that links GLFW, so that orrery_runtime needs no windowing library.
//
// Must not: hold state, or be linked into orrery_runtime.
#pragma once

#include "view/viewer_controls.h"

namespace orrery {

// The Key for a GLFW_KEY_* code; Key::Unknown for every code the controls do not name.
Key key_from_glfw(int glfw_key);

} // namespace orrery
