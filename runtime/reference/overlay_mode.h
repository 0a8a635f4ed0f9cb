// How a reference screenshot is laid over a frame: the one list that the CPU overlay
// (reference/reference_overlay.h, `orrery render --overlay`), the viewer's GL pass
// (gl/reference_pass.h) and its key and inspector (view/viewer_controls.h) name. Header only:
// orrery_runtime includes it without linking orrery_reference.
#pragma once

namespace orrery {

enum class OverlayMode {
    Blend,      // (1 − opacity) · frame + opacity · reference
    Difference, // |frame − reference| × 2 per channel, as the conformance tool's composite
    Flicker,    // the reference alone (a viewer alternates it with the frame)
};

// As --overlay names it.
constexpr const char* overlay_mode_name(OverlayMode mode) {
    switch (mode) {
    case OverlayMode::Blend:
        return "blend";
    case OverlayMode::Difference:
        return "difference";
    case OverlayMode::Flicker:
        return "flicker";
    }
    return "";
}

} // namespace orrery
