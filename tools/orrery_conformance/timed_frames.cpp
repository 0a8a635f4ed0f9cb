#include "conformance.h"

#include "gl/renderer.h"
#include "view/camera.h"

namespace orrery::conformance {

Result<TimedFrames> TimedFrames::create(const BlobView& blob, const RenderRequest& request) {
    const fb::Scene& scene = *blob.scene;
    TimedFrames out;
    out.width_ = request.width > 0 ? request.width : static_cast<int>(scene.window()->width());
    out.height_ = request.height > 0 ? request.height : static_cast<int>(scene.window()->height());
    Result<std::unique_ptr<Renderer>> made = Renderer::create(blob);
    if (!made) return made.error();
    out.renderer_ = std::move(made).value();
    out.target_ = std::make_unique<OffscreenTarget>(out.width_, out.height_);
    if (!out.target_->complete())
        return Error{"cannot create a " + std::to_string(out.width_) + "x" +
                     std::to_string(out.height_) + " offscreen framebuffer"};
    // The frame render_image draws for `request`, the time aside.
    const CameraPose pose = scene_camera_pose(*scene.camera());
    out.params_.view = view_matrix(pose);
    out.params_.projection = projection_matrix(*scene.camera(), out.width_, out.height_);
    out.params_.width = out.width_;
    out.params_.height = out.height_;
    out.params_.axes = request.axes;
    out.params_.shading = request.shading;
    out.params_.polygon = request.polygon;
    out.params_.paths = request.paths;
    out.params_.normals = request.normals;
    out.params_.cull = request.cull;
    return out;
}

TimedFrames::TimedFrames() = default;
TimedFrames::TimedFrames(TimedFrames&&) noexcept = default;
TimedFrames& TimedFrames::operator=(TimedFrames&&) noexcept = default;
TimedFrames::~TimedFrames() = default;

Image TimedFrames::at(double time) {
    target_->bind();
    params_.time = time;
    renderer_->draw_frame(params_);
    // Left bound: deleting the framebuffer with the object unbinds it.
    return read_pixels(width_, height_);
}

} // namespace orrery::conformance
