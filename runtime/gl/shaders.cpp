#include "gl/shaders.h"

#include "gpu_contract.h"

#include <epoxy/gl.h>

#include <cassert>
#include <iterator>
#include <utility>
#include <vector>

namespace orrery {
namespace {

// What every stage shares: the buffers' and blocks' layouts at the contract's binding points
// (the #defines before it), and the lighting equation. The draw index arrives as an instanced
// attribute whose value is the indirect command's base_instance, so per-draw data needs no uniform
// updates and no GL 4.6 or extension.
const char* const kCommon = R"(
layout(std140, binding = FRAME_UNIFORMS) uniform Frame {
    mat4 view;
    mat4 projection;
};
struct Light {
    vec4 position;       // eye space; w = 0: a direction towards the light
    vec4 spot;           // eye-space axis, w = cos(the outer cutoff); w <= -1: not a spot
    vec4 diffuse;
    vec4 specular;
    vec4 ambient;
    vec4 attenuation;    // constant, linear, quadratic; w = 0: none (GL's default 1, 0, 0)
    vec4 falloff;        // GL_SPOT_EXPONENT, cos(cutoff), z = 1: a soft edge, w = 0: neither
};
layout(std140, binding = LIGHT_UNIFORMS) uniform Lights {
    Light lights[MAX_LIGHTS];
    int light_count;
    int lighting;  // 0: lighting off, the material's own colours
};
struct Material {
    vec4 diffuse;
    vec4 ambient;
    vec4 specular;
    vec4 emissive;
    vec4 color;    // unlit: what the wireframe draws
    float shininess;
    int texture;
    uint reserved0;
    uint reserved1;
};
layout(std430, binding = WORLD_STORAGE) readonly buffer Worlds { mat4 worlds[]; };
// Per draw: node, mesh, material, source line.
layout(std430, binding = DRAW_STORAGE) readonly buffer Draws { uvec4 draws[]; };
layout(std430, binding = MATERIAL_STORAGE) readonly buffer Materials { Material materials[]; };
// The blob's Mesh, 13 32-bit words: ranges, model-space bounds, format (a byte), chunks.
struct MeshRange {
    uint first_index, index_count, base_vertex, vertex_count;
    float min_x, min_y, min_z, max_x, max_y, max_z;
    uint format, first_chunk, chunk_count;
};
layout(std430, binding = MESH_STORAGE) readonly buffer Meshes { MeshRange meshes[]; };

// A spot's falloff at cos_angle (the cosine of the angle off its axis, inside its outer cone):
// GL's cos^exponent (x^0 is 1, as GL defines it and GLSL's pow does not), times the soft edge
// falling linearly in the cosine from 1 at the cutoff to 0 at the outer cutoff.
float spot_falloff(Light light, float cos_angle) {
    float factor = light.falloff.x > 0.0 ? pow(max(cos_angle, 0.0), light.falloff.x) : 1.0;
    if (light.falloff.z != 0.0)
        factor *= clamp((cos_angle - light.spot.w) / (light.falloff.y - light.spot.w), 0.0, 1.0);
    return factor;
}

// The fixed-function lighting equation: emissive + global ambient (1, 1, 1) x the material's
// ambient + for each light, attenuation x spot x (its ambient x the material's + its diffuse
// x max(N.L, 0) x the material's + its specular x max(N.H, 0)^shininess x the material's),
// with an infinite viewer (half vector L + (0, 0, 1)), a hard spot cut-off (or our soft one and
// GL's spot exponent: spot_falloff), and the sum
// clamped to [0, 1]: the only clamp, since material colours may pass 1. Each term is added on
// its own and in this order, which fixes the rounding the pixel tests' references hold, so
// that GL_LIGHT0's defaults (white, no ambient, no attenuation) give bit-identical results.
vec4 shade(vec3 P, vec3 N, Material m) {
    if (lighting == 0) return vec4(clamp(m.diffuse.rgb + m.emissive.rgb, 0.0, 1.0), m.diffuse.a);
    vec3 color = m.emissive.rgb + m.ambient.rgb;
    for (int i = 0; i < light_count; ++i) {
        vec3 to_light = lights[i].position.w == 0.0 ? lights[i].position.xyz
                                                    : lights[i].position.xyz - P;
        vec3 L = normalize(to_light);
        float cos_angle = dot(-L, lights[i].spot.xyz);
        if (lights[i].spot.w > -1.0 && cos_angle < lights[i].spot.w) continue;
        // Directional lights carry w = 0 here, so only positional ones are attenuated.
        float attenuation = 1.0;
        if (lights[i].attenuation.w != 0.0) {
            float d = length(to_light);
            attenuation = 1.0 / max(dot(lights[i].attenuation.xyz, vec3(1.0, d, d * d)), 1e-30);
        }
        // Skipped when neither is asked for, which keeps a hard spot's pixels what they were.
        if (lights[i].falloff.w != 0.0) attenuation *= spot_falloff(lights[i], cos_angle);
        color += (attenuation * lights[i].ambient.rgb) * m.ambient.rgb;
        float diffuse = max(dot(N, L), 0.0);
        color += ((attenuation * diffuse) * lights[i].diffuse.rgb) * m.diffuse.rgb;
        if (diffuse > 0.0) {
            float nh = max(dot(N, normalize(L + vec3(0.0, 0.0, 1.0))), 0.0);
            // GL defines x^0 as 1, GLSL leaves pow(0, 0) undefined.
            float highlight = m.shininess > 0.0 ? pow(nh, m.shininess) : 1.0;
            color += ((attenuation * highlight) * lights[i].specular.rgb) * m.specular.rgb;
        }
    }
    return vec4(clamp(color, 0.0, 1.0), m.diffuse.a);
}
)";

const char* const kSceneVertex = R"(
layout(location = POSITION_ATTRIBUTE) in vec3 a_position;
layout(location = NORMAL_ATTRIBUTE) in vec3 a_normal;
layout(location = UV_ATTRIBUTE) in vec2 a_uv;
layout(location = DRAW_ATTRIBUTE) in uint a_draw;
// The batch's meshes are Quantized16: a_position counts steps of 1/QUANTIZED_STEPS of the mesh's
// bounds (a power of two: the product and the sum are exact) and a_normal.xy is the
// octahedral encoding of the normal.
layout(location = QUANTIZED_UNIFORM) uniform bool u_quantized;

out vec3 v_eye_position;
out vec3 v_eye_normal;
out vec2 v_uv;
out vec4 v_color;
flat out uint v_material;
flat out uint v_draw;

vec3 octahedral_normal(vec2 e) {
    vec3 n = vec3(e, 1.0 - abs(e.x) - abs(e.y));
    float fold = max(-n.z, 0.0);
    n.xy += vec2(n.x >= 0.0 ? -fold : fold, n.y >= 0.0 ? -fold : fold);
    return n;
}

void main() {
    uvec4 draw = draws[a_draw];
    vec3 position = a_position, model_normal = a_normal;
    if (u_quantized) {
        MeshRange m = meshes[draw.y];
        vec3 low = vec3(m.min_x, m.min_y, m.min_z), high = vec3(m.max_x, m.max_y, m.max_z);
        position = low + a_position * ((high - low) / float(QUANTIZED_STEPS));
        model_normal = octahedral_normal(a_normal.xy);
    }
    mat4 model_view = view * worlds[draw.x];
    vec4 eye = model_view * vec4(position, 1.0);
    // The inverse transpose keeps normals perpendicular under non-uniform scales; normalising
    // is what GL_NORMALIZE does.
    vec3 normal = normalize(transpose(inverse(mat3(model_view))) * model_normal);
    v_eye_position = eye.xyz;
    v_eye_normal = normal;
    v_uv = a_uv;
    v_material = draw.z;
    v_draw = a_draw;
#ifdef SHADE_PER_VERTEX
    v_color = shade(eye.xyz, normal, materials[draw.z]);
#else
    v_color = vec4(1.0);
#endif
    gl_Position = projection * eye;
}
)";

// The model's unlit colour, as glColor would draw it: white unless the scene set one.
const char* const kWireframeFragment = R"(
flat in uint v_material;
out vec4 f_color;
void main() { f_color = vec4(materials[v_material].color.rgb, 1.0); }
)";

// Picking: the draw's index + 1 (0 is the cleared "nothing").
const char* const kIdFragment = R"(
flat in uint v_draw;
layout(location = 0) out uint f_id;
void main() { f_id = v_draw + 1u; }
)";

// The selection's outline: one triangle over the screen; a pixel outside the selection's mask
// (the Id pass of the selected draws alone) within 2 pixels of it is drawn in orange.
const char* const kOutlineVertex = R"(
void main() {
    vec2 corner = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
    gl_Position = vec4(corner, 0.0, 1.0);
}
)";

const char* const kOutlineFragment = R"(
layout(binding = MASK_TEXTURE_UNIT) uniform usampler2D u_mask;
out vec4 f_color;
void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    if (texelFetch(u_mask, p, 0).r != 0u) discard;
    ivec2 last = textureSize(u_mask, 0) - 1;
    for (int dy = -2; dy <= 2; ++dy)
        for (int dx = -2; dx <= 2; ++dx)
            if (texelFetch(u_mask, clamp(p + ivec2(dx, dy), ivec2(0), last), 0).r != 0u) {
                f_color = vec4(1.0, 0.55, 0.0, 1.0);
                return;
            }
    discard;
}
)";

// The reference overlay (gl/reference_pass.h), over the same screen triangle. Each channel in
// whole 0-255 levels, as reference_overlay.cpp's overlay_image computes it on the CPU, so that
// the viewer's picture is `orrery render --overlay`'s byte for byte. The reference's rows run
// top-down and it is scaled when the window is not its size.
const char* const kOverlayFragment = R"(
layout(binding = OVERLAY_FRAME_TEXTURE_UNIT) uniform sampler2D u_frame;
layout(binding = OVERLAY_REFERENCE_TEXTURE_UNIT) uniform sampler2D u_reference;
layout(location = OVERLAY_MODE_UNIFORM) uniform int u_mode; // 0 blend, 1 difference, 2 reference
layout(location = OVERLAY_OPACITY_UNIFORM) uniform float u_opacity;
out vec4 f_color;
void main() {
    ivec2 p = ivec2(gl_FragCoord.xy), frame_size = textureSize(u_frame, 0);
    ivec2 size = textureSize(u_reference, 0);
    ivec2 q = ivec2((vec2(p) + 0.5) * vec2(size) / vec2(max(frame_size, ivec2(1))));
    q = clamp(ivec2(q.x, size.y - 1 - q.y), ivec2(0), size - 1);
    vec3 r = round(texelFetch(u_reference, q, 0).rgb * 255.0);
    vec3 f = round(texelFetch(u_frame, p, 0).rgb * 255.0);
    vec3 out_level = r;
    if (u_mode == 0) out_level = floor(f + (r - f) * u_opacity + 0.5);
    if (u_mode == 1) out_level = min(abs(f - r) * 2.0, vec3(255.0));
    f_color = vec4(out_level / 255.0, 1.0);
}
)";

const char* const kPathFragment = R"(
out vec4 f_color;
void main() { f_color = vec4(1.0); }
)";

// The sky: one triangle over the whole screen, each pixel looking up the cube map along its
// view ray turned into world space by the camera's rotation alone (no translation: the sky
// stays centred on the camera, at any distance). Unlit.
const char* const kSkyVertex = R"(
out vec3 v_direction;
void main() {
    vec2 corner = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
    // The far plane's point under this corner, in eye space: its w is the same at every
    // corner, so the direction interpolates linearly across the screen.
    vec4 eye = inverse(projection) * vec4(corner, 1.0, 1.0);
    v_direction = inverse(mat3(view)) * (eye.xyz / eye.w);
    gl_Position = vec4(corner, 1.0, 1.0);
}
)";

const char* const kSkyFragment = R"(
in vec3 v_direction;
layout(binding = SKY_TEXTURE_UNIT) uniform samplerCube u_sky;
out vec4 f_color;
void main() { f_color = vec4(texture(u_sky, v_direction).rgb, 1.0); }
)";

const char* const kLitFragment = R"(
in vec3 v_eye_position;
in vec3 v_eye_normal;
in vec2 v_uv;
in vec4 v_color;
flat in uint v_material;
layout(location = TEXTURED_UNIFORM) uniform bool u_textured;
layout(binding = SCENE_TEXTURE_UNIT) uniform sampler2D u_texture;
out vec4 f_color;
void main() {
#ifdef SHADE_PER_VERTEX
    vec4 color = v_color;
#else
    vec4 color = shade(v_eye_position, normalize(v_eye_normal), materials[v_material]);
#endif
    // GL_MODULATE: the texture scales the lit colour.
    f_color = u_textured ? color * texture(u_texture, v_uv) : color;
}
)";

const char* const kAxesVertex = R"(
out vec3 v_color;
void main() {
    int axis = gl_VertexID / 2;
    vec3 direction = vec3(axis == 0, axis == 1, axis == 2);
    float end = (gl_VertexID % 2 == 0) ? -100.0 : 100.0;
    v_color = direction;
    gl_Position = projection * view * vec4(direction * end, 1.0);
}
)";

// Normals: one short line per vertex of every drawn triangle, in eye space.
const char* const kNormalsGeometry = R"(
layout(triangles) in;
layout(line_strip, max_vertices = 6) out;
in vec3 v_eye_position[];
in vec3 v_eye_normal[];
layout(location = NORMAL_LENGTH_UNIFORM) uniform float u_normal_length;
void main() {
    for (int i = 0; i < 3; ++i) {
        gl_Position = projection * vec4(v_eye_position[i], 1.0);
        EmitVertex();
        gl_Position = projection * vec4(v_eye_position[i] + u_normal_length * v_eye_normal[i], 1.0);
        EmitVertex();
        EndPrimitive();
    }
}
)";

const char* const kPathVertex = R"(
layout(location = POSITION_ATTRIBUTE) in vec3 a_position;
layout(location = MODEL_UNIFORM) uniform mat4 u_model;
void main() { gl_Position = projection * view * u_model * vec4(a_position, 1.0); }
)";

const char* const kNormalsFragment = R"(
out vec4 f_color;
void main() { f_color = vec4(1.0, 0.8, 0.1, 1.0); }
)";

// Front faces (counter-clockwise on screen, as GL_CCW says) blue, back faces red.
const char* const kFacesFragment = R"(
out vec4 f_color;
void main() { f_color = gl_FrontFacing ? vec4(0.0, 0.0, 1.0, 1.0) : vec4(1.0, 0.0, 0.0, 1.0); }
)";

// An 8 x 8 checker per unit of UV (blue full in the cells whose corner is (0, 0), half in the
// others) times a ramp, red along u and green along v: a seam breaks the ramp, stretching
// stretches the cells, and a flipped V turns the green ramp upside down.
const char* const kUvFragment = R"(
in vec2 v_uv;
out vec4 f_color;
void main() {
    vec2 cell = floor(v_uv * 8.0);
    float checker = mod(cell.x + cell.y, 2.0) == 0.0 ? 1.0 : 0.5;
    f_color = vec4(checker * vec3(fract(v_uv), 1.0), 1.0);
}
)";

// Debug lines: world-space points, each with its own colour.
const char* const kLinesVertex = R"(
layout(location = POSITION_ATTRIBUTE) in vec3 a_position;
layout(location = LINE_COLOR_ATTRIBUTE) in vec3 a_color;
out vec3 v_color;
void main() {
    v_color = a_color;
    gl_Position = projection * view * vec4(a_position, 1.0);
}
)";

const char* const kAxesFragment = R"(
in vec3 v_color;
out vec4 f_color;
void main() { f_color = vec4(v_color, 1.0); }
)";

// Frustum culling on the GPU: one workgroup per batch walks its commands CULL_GROUP_SIZE at a time,
// tests each draw's mesh bounds (model space, straight from the blob) against the clip volume under
// the same matrices the vertex shader uses, and writes the visible commands, in their order,
// to the front of the batch's range, with their count for glMultiDrawElementsIndirectCount.
// The order is kept by a prefix sum, not atomics, so that the draws that remain are drawn in
// the same order and the picture is byte-identical. A draw is culled only when all eight
// corners of its box are outside one clip plane, by a margin, so that no draw with a pixel on
// screen is lost to rounding; NaN bounds fail every test and are drawn.
const char* const kCullCompute = R"(
layout(local_size_x = CULL_GROUP_SIZE) in;
const uint group_size = CULL_GROUP_SIZE;
struct Command { uint count, instance_count, first_index; int base_vertex; uint base_instance; };
layout(std430, binding = CULL_COMMAND_STORAGE) readonly buffer Commands { Command commands[]; };
layout(std430, binding = CULL_VISIBLE_STORAGE) writeonly buffer Visible { Command visible[]; };
layout(std430, binding = CULL_COUNT_STORAGE) writeonly buffer Counts { uint counts[]; };
// Per batch: z its first command, w its command count.
layout(std430, binding = CULL_BATCH_STORAGE) readonly buffer Batches { uvec4 batches[]; };

shared uint scan[CULL_GROUP_SIZE];

bool on_screen(uint d) {
    uvec4 draw = draws[d];
    MeshRange m = meshes[draw.y];
    mat4 clip = projection * (view * worlds[draw.x]);
    // Per clip plane, 1 while every corner so far is outside it.
    vec3 low = vec3(1.0), high = vec3(1.0);
    for (int k = 0; k < 8; ++k) {
        vec3 corner = vec3((k & 1) != 0 ? m.max_x : m.min_x, (k & 2) != 0 ? m.max_y : m.min_y,
                           (k & 4) != 0 ? m.max_z : m.min_z);
        vec4 p = clip * vec4(corner, 1.0);
        float margin = 1e-4 * (abs(p.x) + abs(p.y) + abs(p.z) + abs(p.w));
        low = min(low, vec3(lessThan(p.xyz, vec3(-p.w - margin))));
        high = min(high, vec3(greaterThan(p.xyz, vec3(p.w + margin))));
    }
    return max(max(low.x, max(low.y, low.z)), max(high.x, max(high.y, high.z))) == 0.0;
}

void main() {
    uint batch = gl_WorkGroupID.x, lane = gl_LocalInvocationID.x;
    uint first = batches[batch].z, n = batches[batch].w, written = 0u;
    for (uint base = 0u; base < n; base += group_size) {
        uint i = base + lane;
        bool keep = i < n && on_screen(first + i);
        scan[lane] = keep ? 1u : 0u;
        barrier();
        // Inclusive prefix sum (Hillis-Steele): scan[lane] = kept draws up to this lane.
        for (uint step = 1u; step < group_size; step <<= 1) {
            uint add = lane >= step ? scan[lane - step] : 0u;
            barrier();
            scan[lane] += add;
            barrier();
        }
        if (keep) visible[first + written + scan[lane] - 1u] = commands[first + i];
        written += scan[group_size - 1u];
        barrier(); // every lane has read the last scan before the next round writes it
    }
    if (lane == 0u) counts[batch] = written;
}
)";

// The contract's numbers (schema/gpu_contract.h) as #defines, so that the GLSL names them.
std::string contract_prelude() {
    struct Define {
        const char* name;
        uint32_t value;
    };
    const Define defines[] = {
        {"MAX_LIGHTS", gpu::kMaxLights},
        {"QUANTIZED_STEPS", gpu::kQuantizedSteps},
        {"FRAME_UNIFORMS", gpu::kFrameUniforms},
        {"LIGHT_UNIFORMS", gpu::kLightUniforms},
        {"WORLD_STORAGE", gpu::kWorldStorage},
        {"DRAW_STORAGE", gpu::kDrawStorage},
        {"MATERIAL_STORAGE", gpu::kMaterialStorage},
        {"MESH_STORAGE", gpu::kMeshStorage},
        {"CULL_COMMAND_STORAGE", gpu::kCullCommandStorage},
        {"CULL_VISIBLE_STORAGE", gpu::kCullVisibleStorage},
        {"CULL_COUNT_STORAGE", gpu::kCullCountStorage},
        {"CULL_BATCH_STORAGE", gpu::kCullBatchStorage},
        {"SCENE_TEXTURE_UNIT", gpu::kSceneTextureUnit},
        {"SKY_TEXTURE_UNIT", gpu::kSkyTextureUnit},
        {"MASK_TEXTURE_UNIT", gpu::kMaskTextureUnit},
        {"OVERLAY_FRAME_TEXTURE_UNIT", gpu::kOverlayFrameTextureUnit},
        {"OVERLAY_REFERENCE_TEXTURE_UNIT", gpu::kOverlayReferenceTextureUnit},
        {"POSITION_ATTRIBUTE", gpu::kPositionAttribute},
        {"NORMAL_ATTRIBUTE", gpu::kNormalAttribute},
        {"UV_ATTRIBUTE", gpu::kUvAttribute},
        {"DRAW_ATTRIBUTE", gpu::kDrawAttribute},
        {"LINE_COLOR_ATTRIBUTE", gpu::kLineColorAttribute},
        {"TEXTURED_UNIFORM", gpu::kTexturedUniform},
        {"NORMAL_LENGTH_UNIFORM", gpu::kNormalLengthUniform},
        {"MODEL_UNIFORM", gpu::kModelUniform},
        {"QUANTIZED_UNIFORM", gpu::kQuantizedUniform},
        {"OVERLAY_MODE_UNIFORM", gpu::kOverlayModeUniform},
        {"OVERLAY_OPACITY_UNIFORM", gpu::kOverlayOpacityUniform},
        {"CULL_GROUP_SIZE", gpu::kCullGroupSize},
    };
    std::string prelude;
    for (const Define& d : defines)
        prelude += std::string("#define ") + d.name + " " + std::to_string(d.value) + "\n";
    return prelude;
}

Result<gl::Shader> compile_shader(GLenum type, const char* defines, const char* body) {
    const std::string contract = contract_prelude();
    const char* sources[] = {"#version 450 core\n", defines, contract.c_str(), kCommon, body};
    gl::Shader shader(glCreateShader(type));
    glShaderSource(shader.get(), static_cast<GLsizei>(std::size(sources)), sources, nullptr);
    glCompileShader(shader.get());
    GLint ok = GL_FALSE;
    glGetShaderiv(shader.get(), GL_COMPILE_STATUS, &ok);
    if (ok) return {std::move(shader)};
    char log[2048] = {};
    glGetShaderInfoLog(shader.get(), sizeof log, nullptr, log);
    return Error{std::string("shader compile failed: ") + log};
}

// A program's stages: its shaders' sources by type, null for a stage it lacks.
struct Stages {
    const char* vertex = nullptr;
    const char* geometry = nullptr;
    const char* fragment = nullptr;
    const char* compute = nullptr;
};

Stages stages(ShaderProgram program) {
    switch (program) {
    case ShaderProgram::Wireframe:
        return {kSceneVertex, nullptr, kWireframeFragment};
    case ShaderProgram::LitVertex:
    case ShaderProgram::LitFragment:
        return {kSceneVertex, nullptr, kLitFragment};
    case ShaderProgram::Axes:
        return {kAxesVertex, nullptr, kAxesFragment};
    case ShaderProgram::Normals:
        return {kSceneVertex, kNormalsGeometry, kNormalsFragment};
    case ShaderProgram::Path:
        return {kPathVertex, nullptr, kPathFragment};
    case ShaderProgram::Sky:
        return {kSkyVertex, nullptr, kSkyFragment};
    case ShaderProgram::Id:
        return {kSceneVertex, nullptr, kIdFragment};
    case ShaderProgram::Outline:
        return {kOutlineVertex, nullptr, kOutlineFragment};
    case ShaderProgram::Cull:
        return {nullptr, nullptr, nullptr, kCullCompute};
    case ShaderProgram::Faces:
        return {kSceneVertex, nullptr, kFacesFragment};
    case ShaderProgram::Uv:
        return {kSceneVertex, nullptr, kUvFragment};
    case ShaderProgram::Lines:
        return {kLinesVertex, nullptr, kAxesFragment};
    case ShaderProgram::Overlay:
        return {kOutlineVertex, nullptr, kOverlayFragment};
    case ShaderProgram::Count:
        break;
    }
    assert(false && "ShaderProgram::Count is not a program");
    return {};
}

} // namespace

Result<gl::Program> build_program(ShaderProgram program) {
    const char* defines = program == ShaderProgram::LitVertex ? "#define SHADE_PER_VERTEX\n" : "";
    const Stages s = stages(program);
    const std::pair<GLenum, const char*> sources[] = {{GL_VERTEX_SHADER, s.vertex},
                                                      {GL_GEOMETRY_SHADER, s.geometry},
                                                      {GL_FRAGMENT_SHADER, s.fragment},
                                                      {GL_COMPUTE_SHADER, s.compute}};
    std::vector<gl::Shader> shaders;
    for (const auto& [type, source] : sources) {
        if (!source) continue;
        Result<gl::Shader> shader = compile_shader(type, defines, source);
        if (!shader) return shader.error();
        shaders.push_back(std::move(*shader));
    }
    gl::Program linked(glCreateProgram());
    for (const gl::Shader& shader : shaders)
        glAttachShader(linked.get(), shader.get());
    glLinkProgram(linked.get());
    GLint ok = GL_FALSE;
    glGetProgramiv(linked.get(), GL_LINK_STATUS, &ok);
    if (ok) return {std::move(linked)};
    char log[2048] = {};
    glGetProgramInfoLog(linked.get(), sizeof log, nullptr, log);
    return Error{std::string("program link failed: ") + log};
}

uint32_t ProgramCache::get(ShaderProgram which) {
    const size_t i = size_t(which);
    if (!programs_[i] && !failed_[i]) {
        Result<gl::Program> built = build_program(which);
        failed_[i] = !built;
        if (built)
            programs_[i] = std::move(*built);
        else
            error_ = built.error().what;
    }
    return programs_[i].get();
}

Result<void> ProgramCache::build(ShaderProgram which) {
    if (get(which)) return {};
    return Error{error_};
}

} // namespace orrery
