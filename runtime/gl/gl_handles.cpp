#include "gl/gl_handles.h"

#include <epoxy/gl.h>

namespace orrery::gl {

void BufferKind::destroy(uint32_t name) {
    glDeleteBuffers(1, &name);
}
void VertexArrayKind::destroy(uint32_t name) {
    glDeleteVertexArrays(1, &name);
}
void TextureKind::destroy(uint32_t name) {
    glDeleteTextures(1, &name);
}
void ShaderKind::destroy(uint32_t name) {
    glDeleteShader(name);
}
void ProgramKind::destroy(uint32_t name) {
    glDeleteProgram(name);
}
void FramebufferKind::destroy(uint32_t name) {
    glDeleteFramebuffers(1, &name);
}
void RenderbufferKind::destroy(uint32_t name) {
    glDeleteRenderbuffers(1, &name);
}
void QueryKind::destroy(uint32_t name) {
    glDeleteQueries(1, &name);
}

Buffer make_buffer(const void* data, size_t size, uint32_t flags) {
    static const uint8_t zeros[64] = {};
    GLuint buffer = 0;
    glCreateBuffers(1, &buffer);
    if (size == 0)
        glNamedBufferStorage(buffer, sizeof zeros, zeros, flags);
    else
        glNamedBufferStorage(buffer, static_cast<GLsizeiptr>(size), data, flags);
    return Buffer(buffer);
}

VertexArray make_vertex_array() {
    GLuint name = 0;
    glCreateVertexArrays(1, &name);
    return VertexArray(name);
}

Texture make_texture(uint32_t target) {
    GLuint name = 0;
    glCreateTextures(target, 1, &name);
    return Texture(name);
}

Framebuffer make_framebuffer() {
    GLuint name = 0;
    glCreateFramebuffers(1, &name);
    return Framebuffer(name);
}

Renderbuffer make_renderbuffer() {
    GLuint name = 0;
    glCreateRenderbuffers(1, &name);
    return Renderbuffer(name);
}

Query make_query() {
    GLuint name = 0;
    glGenQueries(1, &name);
    return Query(name);
}

} // namespace orrery::gl
