// The camera as the scene language writes it: the viewer's current view printed as a
// <camera> element of the <world> dialect (docs/xml-language.md) to paste into a scene, and
// such an element read back for `orrery render --camera`.
//
// One function writes the text, for the viewer's key, its inspector panel and the tests; its
// numbers have nine significant digits, so that every float reads back to the same bits and a
// scene compiled with the printed element renders as `--camera` with it does.
//
// Must not: read files (the caller gives the text), call GL.
#pragma once

#include "orrery_generated.h"
#include "result.h"
#include "view/camera.h"

#include <string>
#include <string_view>

namespace orrery {

// <camera> with <position>, <lookAt>, <up> from `pose` and <projection> from `projection`'s
// fov, near and far; one element a line, indented by four spaces, ending in a newline.
std::string camera_xml(const CameraPose& pose, const fb::Camera& projection);

// The camera that `text` describes: a <camera> element alone, or a whole scene whose root
// holds one. Names match without regard to case, as orreryc reads them. What the element leaves
// out (a child, an attribute) stays as in `fallback`, the blob's camera. The checks are
// orreryc's: <up> not zero, 0 < fov < 180, 0 < near < far. Errors carry the line in `text`.
Result<fb::Camera> read_camera_xml(std::string_view text, const fb::Camera& fallback);

} // namespace orrery
