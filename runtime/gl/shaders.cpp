#include "gl/shaders.h"

#include <epoxy/gl.h>

namespace orrery {

// Bindings shared with renderer.cpp. The draw index arrives as an instanced attribute whose
// value is the indirect command's base_instance, so per-draw data needs no uniform updates
// and no GL 4.6 or extension.
const char* const kSceneVertexShader = R"(#version 450 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;
layout(location = 3) in uint a_draw;

layout(std140, binding = 0) uniform Frame {
    mat4 view;
    mat4 projection;
};
layout(std430, binding = 0) readonly buffer Worlds { mat4 worlds[]; };
layout(std430, binding = 1) readonly buffer Draws { uvec4 draws[]; }; // node, mesh, material, line

out vec3 v_normal;
out vec2 v_uv;

void main() {
    mat4 world = worlds[draws[a_draw].x];
    v_normal = mat3(world) * a_normal;
    v_uv = a_uv;
    gl_Position = projection * view * world * vec4(a_position, 1.0);
}
)";

const char* const kWireframeFragmentShader = R"(#version 450 core
out vec4 f_color;
void main() { f_color = vec4(1.0); }
)";

const char* const kAxesVertexShader = R"(#version 450 core
layout(std140, binding = 0) uniform Frame {
    mat4 view;
    mat4 projection;
};
out vec3 v_color;
void main() {
    int axis = gl_VertexID / 2;
    vec3 direction = vec3(axis == 0, axis == 1, axis == 2);
    float end = (gl_VertexID % 2 == 0) ? -100.0 : 100.0;
    v_color = direction;
    gl_Position = projection * view * vec4(direction * end, 1.0);
}
)";

const char* const kAxesFragmentShader = R"(#version 450 core
in vec3 v_color;
out vec4 f_color;
void main() { f_color = vec4(v_color, 1.0); }
)";

namespace {

uint32_t compile_shader(GLenum type, const char* source, std::string& error) {
    GLuint shader = glCreateShader(type);
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok) return shader;
    char log[2048] = {};
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    error = std::string("shader compile failed: ") + log;
    glDeleteShader(shader);
    return 0;
}

} // namespace

uint32_t build_program(const char* vertex, const char* fragment, std::string& error) {
    GLuint vs = compile_shader(GL_VERTEX_SHADER, vertex, error);
    if (!vs) return 0;
    GLuint fs = compile_shader(GL_FRAGMENT_SHADER, fragment, error);
    if (!fs) {
        glDeleteShader(vs);
        return 0;
    }
    GLuint program = glCreateProgram();
    glAttachShader(program, vs);
    glAttachShader(program, fs);
    glLinkProgram(program);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = GL_FALSE;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (ok) return program;
    char log[2048] = {};
    glGetProgramInfoLog(program, sizeof log, nullptr, log);
    error = std::string("program link failed: ") + log;
    glDeleteProgram(program);
    return 0;
}

} // namespace orrery
