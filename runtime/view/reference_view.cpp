#include "view/reference_view.h"

#include "reference/reference_overlay.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <utility>

namespace orrery {
namespace {

bool same_matrix(const glm::mat4& a, const glm::mat4& b) {
    for (int c = 0; c < 4; ++c)
        if (a[c] != b[c]) return false;
    return true;
}

// Whether frames `a` and `b` draw the same picture: every parameter that shows, the selection
// aside (compared by the caller). Culling is left out: it draws the same picture.
bool same_picture(const FrameParams& a, const FrameParams& b) {
    return same_matrix(a.view, b.view) && same_matrix(a.projection, b.projection) &&
           a.width == b.width && a.height == b.height && a.time == b.time && a.axes == b.axes &&
           a.shading == b.shading && a.polygon == b.polygon && a.lighting == b.lighting &&
           a.light_mask == b.light_mask && a.normals == b.normals && a.paths == b.paths &&
           a.lights == b.lights && a.faces == b.faces && a.uv == b.uv && a.frames == b.frames &&
           a.isolate == b.isolate;
}

} // namespace

Result<std::unique_ptr<ReferenceView>> ReferenceView::create(std::string path, Image reference) {
    Result<ReferencePass> pass =
        ReferencePass::create(reference.rgba.data(), reference.width, reference.height);
    if (!pass) return pass.error();
    return std::unique_ptr<ReferenceView>(
        new ReferenceView(std::move(path), std::move(reference), std::move(*pass)));
}

ReferenceView::ReferenceView(std::string path, Image reference, ReferencePass pass)
    : path_(std::move(path)), reference_(std::move(reference)), pass_(std::move(pass)) {}

bool ReferenceView::score_due(const ViewedFrame& frame) const {
    const FrameParams& p = frame.params;
    const bool same = scored_params_ && frame.generation == scored_generation_ &&
                      same_picture(*scored_params_, p) &&
                      std::equal(scored_selection_.begin(), scored_selection_.end(),
                                 p.selection.begin(), p.selection.end());
    if (same) return false;
    return frame.screenshot || !scored_params_ || frame.now - scored_at_ >= kScoreInterval;
}

void ReferenceView::score(const ViewedFrame& frame) {
    const FrameParams& p = frame.params;
    scored_params_ = p;
    scored_params_->selection = {};
    scored_selection_.assign(p.selection.begin(), p.selection.end());
    scored_generation_ = frame.generation;
    scored_at_ = frame.now;
    if (p.width != reference_.width || p.height != reference_.height) {
        score_text_ = "no score: the window is " + std::to_string(p.width) + "x" +
                      std::to_string(p.height) + ", the reference " +
                      std::to_string(reference_.width) + "x" + std::to_string(reference_.height);
        return;
    }
    using Clock = std::chrono::steady_clock;
    const auto ms = [](Clock::time_point a, Clock::time_point b) {
        return std::chrono::duration<double, std::milli>(b - a).count();
    };
    // The frame's own drawing is finished first, so that the readback's time is the copy's.
    glFinish();
    const Clock::time_point start = Clock::now();
    const Image drawn = read_pixels(p.width, p.height);
    const Clock::time_point read = Clock::now();
    const bool wireframe = is_wireframe_scene(*frame.scene);
    const double value = reference_score(drawn, reference_, wireframe);
    readback_ms_ = ms(start, read);
    score_ms_ = ms(read, Clock::now());
    ++scores_;
    char text[64];
    std::snprintf(text, sizeof text, "%s %.4f", wireframe ? "line F1" : "block score", value);
    score_text_ = text;
}

void ReferenceView::draw(const ViewedFrame& frame, std::optional<OverlayMode> mode, float opacity) {
    if (score_due(frame)) score(frame);
    if (mode != last_mode_) flicker_frame_ = 0;
    last_mode_ = mode;
    if (!mode) return;
    // Flicker: the reference first, then the frame, kFlickerFrames each.
    const bool frame_phase =
        *mode == OverlayMode::Flicker && (flicker_frame_++ / kFlickerFrames) % 2 == 1;
    if (frame_phase) return;
    pass_.draw(*mode, opacity, frame.params.width, frame.params.height);
}

} // namespace orrery
