#include "view/text_overlay.h"

#include <epoxy/gl.h>

#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#endif
#include <stb_easy_font.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

#include <string>

namespace orrery {
namespace {

constexpr uint32_t kMaxQuads = 16384;

const char* const kVertex = R"(#version 450 core
layout(location = 0) in vec2 a_position;
layout(location = 0) uniform vec4 u_transform; // scale xy, offset xy, pixels → NDC
void main() { gl_Position = vec4(a_position * u_transform.xy + u_transform.zw, 0.0, 1.0); }
)";

const char* const kFragment = R"(#version 450 core
out vec4 f_color;
void main() { f_color = vec4(1.0, 1.0, 0.6, 1.0); }
)";

GLuint compile(GLenum type, const char* source) {
    GLuint shader = glCreateShader(type);
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        glDeleteShader(shader);
        return 0;
    }
    return shader;
}

} // namespace

TextOverlay::TextOverlay() {
    GLuint vs = compile(GL_VERTEX_SHADER, kVertex), fs = compile(GL_FRAGMENT_SHADER, kFragment);
    if (vs && fs) {
        program_ = glCreateProgram();
        glAttachShader(program_, vs);
        glAttachShader(program_, fs);
        glLinkProgram(program_);
        GLint ok = GL_FALSE;
        glGetProgramiv(program_, GL_LINK_STATUS, &ok);
        if (!ok) {
            glDeleteProgram(program_);
            program_ = 0;
        }
    }
    glDeleteShader(vs);
    glDeleteShader(fs);

    // Quads as two triangles each: core GL has no GL_QUADS.
    capacity_ = kMaxQuads;
    indices_.reserve(size_t(capacity_) * 6);
    for (uint32_t q = 0; q < capacity_; ++q)
        for (uint32_t k : {0u, 1u, 2u, 0u, 2u, 3u})
            indices_.push_back(q * 4 + k);
    glCreateBuffers(1, &index_buffer_);
    glNamedBufferStorage(index_buffer_, GLsizeiptr(indices_.size() * 4), indices_.data(), 0);
    glCreateBuffers(1, &vertex_buffer_);
    glNamedBufferStorage(vertex_buffer_, GLsizeiptr(capacity_) * 4 * 16, nullptr,
                         GL_DYNAMIC_STORAGE_BIT);
    glCreateVertexArrays(1, &vao_);
    glVertexArrayVertexBuffer(vao_, 0, vertex_buffer_, 0, 16);
    glEnableVertexArrayAttrib(vao_, 0);
    glVertexArrayAttribFormat(vao_, 0, 2, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribBinding(vao_, 0, 0);
    glVertexArrayElementBuffer(vao_, index_buffer_);
    quads_.resize(size_t(capacity_) * 4 * 16);
}

TextOverlay::~TextOverlay() {
    glDeleteProgram(program_);
    glDeleteVertexArrays(1, &vao_);
    const GLuint buffers[] = {vertex_buffer_, index_buffer_};
    glDeleteBuffers(2, buffers);
}

void TextOverlay::set_text(const std::string& text, float x, float y, float scale) {
    x_ = x;
    y_ = y;
    scale_ = scale;
    if (text == text_) return;
    text_ = text;
    quad_count_ = 0;
    float line_y = 0.0f;
    size_t start = 0;
    // stb_easy_font handles '\n' itself, but one line at a time keeps each call's output small.
    while (start <= text.size()) {
        size_t end = text.find('\n', start);
        if (end == std::string::npos) end = text.size();
        std::string line = text.substr(start, end - start);
        const size_t free_bytes = quads_.size() - size_t(quad_count_) * 64;
        quad_count_ += static_cast<uint32_t>(stb_easy_font_print(
            0.0f, line_y, line.data(), nullptr, quads_.data() + size_t(quad_count_) * 64,
            static_cast<int>(free_bytes)));
        line_y += 12.0f;
        start = end + 1;
    }
    glNamedBufferSubData(vertex_buffer_, 0, GLsizeiptr(quad_count_) * 64, quads_.data());
}

void TextOverlay::draw(int width, int height) {
    if (!program_ || quad_count_ == 0) return;
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glUseProgram(program_);
    // Pixels (y down) to NDC (y up).
    glUniform4f(0, 2.0f * scale_ / width, -2.0f * scale_ / height, -1.0f + 2.0f * x_ / width,
                1.0f - 2.0f * y_ / height);
    glBindVertexArray(vao_);
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(quad_count_ * 6), GL_UNSIGNED_INT, nullptr);
    glBindVertexArray(0);
    glEnable(GL_DEPTH_TEST);
}

} // namespace orrery
