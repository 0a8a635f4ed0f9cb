// A reference screenshot laid over a rendered frame (`orrery render --reference`), and the score
// the conformance tool gives the frame against it.
//
// The reference is the one image the `orrery` binary decodes: a user's screenshot for a person to
// look at, never part of a scene (scenes' textures are decoded at compile time). It lives in its
// own library, orrery_reference, which orrery_runtime does not link.
#pragma once

#include "headless/headless.h"
#include "orrery_generated.h"
#include "reference/overlay_mode.h"
#include "result.h"

#include <optional>
#include <string>

namespace orrery {

// "blend", "difference" or "flicker"; nothing for any other name.
std::optional<OverlayMode> overlay_mode(const std::string& name);

// Decodes the PNG at `path` as RGBA8, top row first, and crops a course window capture to its
// client area as the conformance tool does. An error when it cannot be read or when, cropped, it
// is not `width`×`height` (an overlay is never resized: a scaled screenshot would score as a
// different picture).
Result<Image> read_reference(const std::string& path, int width, int height);

// `frame` and `reference` of the same size; opaque.
Image overlay_image(const Image& frame, const Image& reference, OverlayMode mode,
                    double opacity = 0.5);

// The score the conformance tool gives `frame` against `reference` (same size): the line F1 of
// the white geometry for a wireframe scene, the block score for a lit one.
double reference_score(const Image& frame, const Image& reference, bool wireframe);

// A scene the conformance tool scores as wireframe: no batch is drawn lit.
bool is_wireframe_scene(const fb::Scene& scene);

} // namespace orrery
