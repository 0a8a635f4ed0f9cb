#include "headless/headless.h"

#include <epoxy/egl.h>
#include <epoxy/gl.h>

namespace orrery {

Result<std::unique_ptr<HeadlessContext>> HeadlessContext::create(const HeadlessOptions& options) {
    // The surfaceless platform needs no X server and no DRM device: it is what CI has.
    // eglGetDisplay(EGL_DEFAULT_DISPLAY) would pick X11 and fail without a DISPLAY.
    EGLDisplay display = EGL_NO_DISPLAY;
    if (epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_MESA_platform_surfaceless"))
        display =
            eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display == EGL_NO_DISPLAY)
        return Error{"no EGL surfaceless platform (install libegl-mesa0 and libgl1-mesa-dri)"};
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display, &major, &minor)) return Error{"eglInitialize failed"};
    std::unique_ptr<HeadlessContext> out(new HeadlessContext());
    out->display_ = display;
    if (!eglBindAPI(EGL_OPENGL_API)) return Error{"EGL cannot bind the desktop OpenGL API"};
    const EGLint config_attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                     EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    // Surfaceless contexts render into FBOs; a config is still needed to create one.
    if (!eglChooseConfig(display, config_attribs, &config, 1, &count) || count < 1) {
        const EGLint any[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
        if (!eglChooseConfig(display, any, &config, 1, &count) || count < 1) config = nullptr;
    }
    // EGL_CONTEXT_OPENGL_DEBUG is EGL 1.5's; Mesa's surfaceless platform has it.
    const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                      4,
                                      EGL_CONTEXT_MINOR_VERSION,
                                      5,
                                      EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                      EGL_CONTEXT_OPENGL_DEBUG,
                                      options.debug ? EGL_TRUE : EGL_FALSE,
                                      EGL_NONE};
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attribs);
    if (context == EGL_NO_CONTEXT)
        return Error{"cannot create an OpenGL 4.5 core context through EGL"};
    out->context_ = context;
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context))
        return Error{"cannot make the EGL context current without a surface"};
    if (options.debug) out->debug_ = std::make_unique<GlDebugLog>(options.debug_echo);
    return out;
}

HeadlessContext::~HeadlessContext() {
    debug_.reset(); // while its context is still current
    if (!display_) return;
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_) eglDestroyContext(display_, context_);
    eglTerminate(display_);
}

std::string HeadlessContext::renderer_name() const {
    const GLubyte* name = glGetString(GL_RENDERER);
    return name ? reinterpret_cast<const char*>(name) : "";
}

} // namespace orrery
