#include "gl/gl_debug.h"

#include <epoxy/gl.h>

#include <ostream>

namespace orrery {
namespace {

const char* source_name(uint32_t source) {
    switch (source) {
    case GL_DEBUG_SOURCE_API:
        return "api";
    case GL_DEBUG_SOURCE_WINDOW_SYSTEM:
        return "window system";
    case GL_DEBUG_SOURCE_SHADER_COMPILER:
        return "shader compiler";
    case GL_DEBUG_SOURCE_THIRD_PARTY:
        return "third party";
    case GL_DEBUG_SOURCE_APPLICATION:
        return "application";
    default:
        return "other";
    }
}

const char* type_name(uint32_t type) {
    switch (type) {
    case GL_DEBUG_TYPE_ERROR:
        return "error";
    case GL_DEBUG_TYPE_DEPRECATED_BEHAVIOR:
        return "deprecated";
    case GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR:
        return "undefined behaviour";
    case GL_DEBUG_TYPE_PORTABILITY:
        return "portability";
    case GL_DEBUG_TYPE_PERFORMANCE:
        return "performance";
    case GL_DEBUG_TYPE_MARKER:
        return "marker";
    case GL_DEBUG_TYPE_PUSH_GROUP:
        return "push group";
    case GL_DEBUG_TYPE_POP_GROUP:
        return "pop group";
    default:
        return "other";
    }
}

const char* severity_name(uint32_t severity) {
    switch (severity) {
    case GL_DEBUG_SEVERITY_HIGH:
        return "high";
    case GL_DEBUG_SEVERITY_MEDIUM:
        return "medium";
    case GL_DEBUG_SEVERITY_LOW:
        return "low";
    default:
        return "notification";
    }
}

void GLAPIENTRY on_message(GLenum source, GLenum type, GLuint id, GLenum severity, GLsizei length,
                           const GLchar* text, const void* user) {
    GlDebugMessage message{source, type, severity, id,
                           length >= 0 ? std::string(text, size_t(length)) : std::string(text)};
    static_cast<GlDebugLog*>(const_cast<void*>(user))->receive(std::move(message));
}

} // namespace

bool GlDebugMessage::is_error() const {
    return type == GL_DEBUG_TYPE_ERROR;
}

std::string GlDebugMessage::describe() const {
    return std::string("GL debug: ") + type_name(type) + ", " + severity_name(severity) + ", " +
           source_name(source) + ": " + text;
}

GlDebugLog::GlDebugLog(std::ostream* echo) : echo_(echo) {
    GLint flags = 0;
    glGetIntegerv(GL_CONTEXT_FLAGS, &flags);
    if (!(flags & GL_CONTEXT_FLAG_DEBUG_BIT)) return;
    if (epoxy_gl_version() < 43 && !epoxy_has_gl_extension("GL_KHR_debug")) return;
    glEnable(GL_DEBUG_OUTPUT);
    // Synchronous: the message arrives inside the call that caused it, on this thread.
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    glDebugMessageCallback(on_message, this);
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_TRUE);
    active_ = true;
}

GlDebugLog::~GlDebugLog() {
    if (!active_) return;
    glDebugMessageCallback(nullptr, nullptr);
    glDisable(GL_DEBUG_OUTPUT);
}

std::vector<GlDebugMessage> GlDebugLog::take_errors() {
    std::vector<GlDebugMessage> errors;
    errors.swap(errors_);
    return errors;
}

void GlDebugLog::receive(GlDebugMessage message) {
    if (echo_) {
        *echo_ << message.describe() << "\n" << std::flush;
        return;
    }
    if (message.is_error())
        errors_.push_back(std::move(message));
    else
        ++other_messages_;
}

} // namespace orrery
