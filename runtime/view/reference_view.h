// The viewer's reference overlay (`orrery view --reference`): the screenshot laid over each
// frame (gl/reference_pass.h) as the toggles ask, and the score the conformance tool gives the
// frame as drawn, before the overlay, against it (reference/reference_overlay.h's
// reference_score, the number `orrery render --reference` prints).
//
// Scoring reads the frame back, so it is done only when the picture can have changed (the
// frame's parameters or the blob differ from the last scored frame's) and at most every
// kScoreInterval seconds, except for a screenshot, which always gets the current frame's
// score: a paused, still view reads nothing back. Needs the window's current GL context.
#pragma once

#include "gl/frame.h"
#include "gl/reference_pass.h"
#include "headless/headless.h"
#include "reference/overlay_mode.h"
#include "result.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace orrery {

// Seconds between two scores of a changing picture.
constexpr double kScoreInterval = 0.25;
// Flicker shows the reference for this many frames, then the frame as many (half a second at
// 60 Hz): frames, not seconds, so that a scripted screenshot always sees the same phase.
constexpr int kFlickerFrames = 30;

// What one frame of the viewer is: its parameters and which blob it drew.
struct ViewedFrame {
    const fb::Scene* scene = nullptr;
    FrameParams params;      // its selection is read during the call only
    uint64_t generation = 0; // counts the blob's reloads
    double now = 0.0;        // wall-clock seconds
    bool screenshot = false; // this frame is screenshot: score it whatever the interval
};

class ReferenceView {
  public:
    // `reference` is `path`'s screenshot as read_reference read it; the error is the GL
    // program's.
    static Result<std::unique_ptr<ReferenceView>> create(std::string path, Image reference);

    // After the scene is drawn into the bound framebuffer and before any text or panel: scores
    // the frame when due, then lays the reference over it in `mode` (none: nothing).
    void draw(const ViewedFrame& frame, std::optional<OverlayMode> mode, float opacity);

    const std::string& path() const { return path_; }
    // "block score 0.9731" or "line F1 0.5120", as `orrery render` prints it; why there is
    // none when the window is not the reference's size; "" before the first frame.
    const std::string& score_text() const { return score_text_; }
    // `path: score_text`, `orrery render --reference`'s line.
    std::string score_line() const { return path_ + ": " + score_text_; }
    // Milliseconds the last score's readback (glReadPixels of the finished frame) and scoring
    // (on the CPU) took.
    double readback_ms() const { return readback_ms_; }
    double score_ms() const { return score_ms_; }
    int scores() const { return scores_; } // how many frames were scored

  private:
    ReferenceView(std::string path, Image reference, ReferencePass pass);
    bool score_due(const ViewedFrame& frame) const;
    void score(const ViewedFrame& frame);

    std::string path_;
    Image reference_;
    ReferencePass pass_;
    // The last scored frame: its parameters (selection copied out), blob and time.
    std::optional<FrameParams> scored_params_;
    std::vector<uint32_t> scored_selection_;
    uint64_t scored_generation_ = 0;
    double scored_at_ = 0.0;
    std::string score_text_;
    double readback_ms_ = 0.0, score_ms_ = 0.0;
    int scores_ = 0;
    std::optional<OverlayMode> last_mode_;
    int flicker_frame_ = 0; // frames since flicker was chosen
};

} // namespace orrery
