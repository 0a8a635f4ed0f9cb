#include "headless/headless.h"

#include "gl/renderer.h"
#include "view/camera.h"

#include <epoxy/gl.h>

#include <cstring>

namespace orrery {

OffscreenTarget::OffscreenTarget(int width, int height) {
    glCreateRenderbuffers(1, &color_);
    glNamedRenderbufferStorage(color_, GL_RGBA8, width, height);
    glCreateRenderbuffers(1, &depth_);
    glNamedRenderbufferStorage(depth_, GL_DEPTH_COMPONENT24, width, height);
    glCreateFramebuffers(1, &fbo_);
    glNamedFramebufferRenderbuffer(fbo_, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
    glNamedFramebufferRenderbuffer(fbo_, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
}

OffscreenTarget::~OffscreenTarget() {
    glDeleteFramebuffers(1, &fbo_);
    glDeleteRenderbuffers(1, &color_);
    glDeleteRenderbuffers(1, &depth_);
}

bool OffscreenTarget::complete() const {
    return glCheckNamedFramebufferStatus(fbo_, GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
}

void OffscreenTarget::bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
}

Image read_pixels(int width, int height) {
    Image image;
    image.width = width;
    image.height = height;
    image.rgba.resize(size_t(width) * height * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
    // GL's rows run bottom-up; images run top-down.
    const size_t row = size_t(width) * 4;
    std::vector<uint8_t> swap(row);
    for (int y = 0; y < height / 2; ++y) {
        uint8_t* top = &image.rgba[size_t(y) * row];
        uint8_t* bottom = &image.rgba[size_t(height - 1 - y) * row];
        std::memcpy(swap.data(), top, row);
        std::memcpy(top, bottom, row);
        std::memcpy(bottom, swap.data(), row);
    }
    return image;
}

Result<RenderResult> render_image(const BlobView& blob, const RenderRequest& request,
                                  StageClock* stages) {
    const fb::Scene& scene = *blob.scene;
    const int width = request.width > 0 ? request.width : static_cast<int>(scene.window()->width());
    const int height =
        request.height > 0 ? request.height : static_cast<int>(scene.window()->height());
    Result<std::unique_ptr<Renderer>> made = Renderer::create(blob);
    if (!made) return made.error();
    std::unique_ptr<Renderer> renderer = std::move(made).value();
    // glFinish only when timing: the readback waits for everything anyway.
    if (stages) {
        glFinish();
        stages->mark("upload");
    }

    OffscreenTarget target(width, height);
    if (!target.complete())
        return Error{"cannot create a " + std::to_string(width) + "x" + std::to_string(height) +
                     " offscreen framebuffer"};
    target.bind();

    const fb::Camera& camera = request.camera ? *request.camera : *scene.camera();
    FrameParams params;
    params.view = view_matrix(scene_camera_pose(camera));
    params.projection = projection_matrix(camera, width, height);
    params.width = width;
    params.height = height;
    // A scene may ask for the axes itself (<window axis="true">).
    params.axes = request.axes || scene.show_axes();
    params.time = request.time;
    params.shading = request.shading;
    params.polygon = request.polygon;
    params.paths = request.paths;
    params.normals = request.normals;
    params.lights = request.lights;
    params.faces = request.faces;
    params.uv = request.uv;
    params.frames = request.frames;
    params.cull = request.cull;
    const FrameStats stats = renderer->draw_frame(params);
    if (stages) {
        glFinish();
        stages->mark("first frame");
    }

    RenderResult result;
    result.draw_calls = stats.draw_calls;
    result.triangles = stats.triangles;
    result.image = read_pixels(width, height);
    if (stages) stages->mark("readback");
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return result;
}

} // namespace orrery
