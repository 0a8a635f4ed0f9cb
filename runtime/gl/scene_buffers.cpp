#include "gl/scene_buffers.h"

#include "gl/textures.h"

#include "gpu_contract.h"

#include <epoxy/gl.h>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace orrery {
namespace {

// Vertex buffer bindings of the scene's vertex arrays.
constexpr GLuint kVertexBinding = 0;
constexpr GLuint kDrawIdBinding = 1;

// The Lights uniform block, std140.
struct GpuLight {
    glm::vec4 position; // eye space; w = 0: directional
    glm::vec4 spot;     // eye-space axis, w = cos(the outer cutoff); -2: not a spot
    glm::vec4 diffuse;
    glm::vec4 specular;
    glm::vec4 ambient;
    glm::vec4 attenuation; // constant, linear, quadratic; w = 1: attenuate
    glm::vec4 falloff;     // exponent, cos(cutoff), 1: a soft edge, 1: either applies
};
struct LightBlock {
    GpuLight lights[gpu::kMaxLights];
    int32_t count;
    int32_t lighting;
    int32_t padding[2];
};
static_assert(sizeof(GpuLight) == 112 && sizeof(LightBlock) == gpu::kMaxLights * 112 + 16,
              "std140 layout");
// std430 Material in gl/shaders.cpp: five vec4, then four 32-bit scalars.
static_assert(sizeof(fb::Material) == 96, "the shaders read materials with a 96-byte stride");
// Mesh is 13 32-bit words (its format a byte and padding), which std430 lays out alike.
static_assert(sizeof(fb::Mesh) == 52);

glm::vec3 to_glm(const fb::Vec3& v) {
    return {v.x(), v.y(), v.z()};
}

// A vertex array for one vertex format: its attributes from `vertices`, the draw index from
// `draw_ids`, its indices from `indices`.
gl::VertexArray make_scene_vertex_array(fb::VertexFormat format, GLuint vertices, GLuint indices,
                                        GLuint draw_ids) {
    gl::VertexArray array = gl::make_vertex_array();
    const GLuint vao = array.get();
    struct Attribute {
        GLuint index;
        GLint size;
        GLenum type;
        GLboolean normalized;
        GLuint offset;
    };
    // Float32: position, normal, uv as floats. Quantized16: position as the unsigned step
    // counts themselves (exact as floats), the octahedral normal as signed fractions, uv as
    // unsigned fractions; the vertex shader places and decodes them.
    const Attribute float32[3] = {{gpu::kPositionAttribute, 3, GL_FLOAT, GL_FALSE, 0},
                                  {gpu::kNormalAttribute, 3, GL_FLOAT, GL_FALSE, 12},
                                  {gpu::kUvAttribute, 2, GL_FLOAT, GL_FALSE, 24}};
    const Attribute quantized16[3] = {{gpu::kPositionAttribute, 3, GL_UNSIGNED_SHORT, GL_FALSE, 0},
                                      {gpu::kNormalAttribute, 2, GL_SHORT, GL_TRUE, 8},
                                      {gpu::kUvAttribute, 2, GL_UNSIGNED_SHORT, GL_TRUE, 12}};
    const bool quantized = format == fb::VertexFormat::Quantized16;
    glVertexArrayVertexBuffer(vao, kVertexBinding, vertices, 0,
                              quantized ? sizeof(fb::QuantizedVertex) : sizeof(fb::Vertex));
    for (const Attribute& a : quantized ? quantized16 : float32) {
        glEnableVertexArrayAttrib(vao, a.index);
        glVertexArrayAttribFormat(vao, a.index, a.size, a.type, a.normalized, a.offset);
        glVertexArrayAttribBinding(vao, a.index, kVertexBinding);
    }
    glVertexArrayVertexBuffer(vao, kDrawIdBinding, draw_ids, 0, sizeof(uint32_t));
    glVertexArrayBindingDivisor(vao, kDrawIdBinding, 1);
    glEnableVertexArrayAttrib(vao, gpu::kDrawAttribute);
    glVertexArrayAttribIFormat(vao, gpu::kDrawAttribute, 1, GL_UNSIGNED_INT, 0);
    glVertexArrayAttribBinding(vao, gpu::kDrawAttribute, kDrawIdBinding);
    glVertexArrayElementBuffer(vao, indices);
    return array;
}

// The vertex and index arrays, and a vertex array per format over them.
void upload_geometry(const BlobView& blob, SceneBuffers& b) {
    const size_t f32 = size_t(fb::VertexFormat::Float32),
                 q16 = size_t(fb::VertexFormat::Quantized16);
    b.vertices[f32] = gl::make_buffer(blob.vertices.data, blob.vertices.bytes());
    b.indices[f32] = gl::make_buffer(blob.indices.data, blob.indices.bytes());
    b.vertices[q16] =
        gl::make_buffer(blob.quantized_vertices.data, blob.quantized_vertices.bytes());
    b.indices[q16] = gl::make_buffer(blob.indices16.data, blob.indices16.bytes());
    // draw ids 0..n−1: an instanced attribute offset by each command's base_instance.
    std::vector<uint32_t> ids(blob.scene->draws()->size());
    std::iota(ids.begin(), ids.end(), 0u);
    b.draw_ids = gl::make_buffer(ids.data(), ids.size() * sizeof(uint32_t));
    for (fb::VertexFormat format : {fb::VertexFormat::Float32, fb::VertexFormat::Quantized16}) {
        const size_t f = size_t(format);
        b.vertex_arrays[f] = make_scene_vertex_array(format, b.vertices[f].get(),
                                                     b.indices[f].get(), b.draw_ids.get());
    }
}

// The blob's batches, and each command's batch.
void list_batches(const fb::Scene& scene, SceneBuffers& b) {
    b.command_batch.resize(scene.commands()->size());
    for (const fb::Batch* batch : *scene.batches()) {
        // Verified: the batches cover the commands, in order.
        std::fill_n(b.command_batch.begin() + batch->first_command(), batch->command_count(),
                    static_cast<uint32_t>(b.batches.size()));
        b.batches.push_back({batch->pipeline(), batch->format(), batch->texture(),
                             batch->first_command(), batch->command_count()});
    }
    for (const fb::DrawCommand* c : *scene.commands())
        b.triangles += c->count() / 3;
}

} // namespace

SceneBuffers upload_scene(const BlobView& blob, const std::vector<glm::mat4>& worlds) {
    const fb::Scene& scene = *blob.scene;
    SceneBuffers b;
    upload_geometry(blob, b);
    b.meshes = gl::make_buffer(scene.meshes()->Data(), scene.meshes()->size() * sizeof(fb::Mesh));
    b.commands = gl::make_buffer(scene.commands()->Data(),
                                 scene.commands()->size() * sizeof(fb::DrawCommand));
    b.draws = gl::make_buffer(scene.draws()->Data(), scene.draws()->size() * sizeof(fb::Draw));
    b.materials = gl::make_buffer(scene.materials()->Data(),
                                  scene.materials()->size() * sizeof(fb::Material));
    // World matrices: the animator holds them densely packed, as the shaders index them.
    b.worlds =
        gl::make_buffer(worlds.data(), worlds.size() * sizeof(glm::mat4), GL_DYNAMIC_STORAGE_BIT);
    b.frame = gl::make_buffer(nullptr, 2 * sizeof(glm::mat4), GL_DYNAMIC_STORAGE_BIT);
    b.lights = gl::make_buffer(nullptr, sizeof(LightBlock), GL_DYNAMIC_STORAGE_BIT);
    for (const fb::Texture* t : *scene.textures())
        b.textures.push_back(upload_texture(blob, *t));
    list_batches(scene, b);
    return b;
}

void upload_worlds_and_camera(const SceneBuffers& buffers, const NodeAnimator& animator,
                              const FrameParams& params) {
    // Only what time changes: the animated tail of the world matrices, in one upload.
    const std::vector<glm::mat4>& worlds = animator.worlds();
    const uint32_t first = animator.first_animated();
    if (first < worlds.size())
        glNamedBufferSubData(buffers.worlds.get(), GLintptr(first) * sizeof(glm::mat4),
                             GLsizeiptr(worlds.size() - first) * sizeof(glm::mat4), &worlds[first]);
    const glm::mat4 frame[2] = {params.view, params.projection};
    glNamedBufferSubData(buffers.frame.get(), 0, sizeof frame, frame);
}

// Lights as fixed-function GL sees them after glLightfv under the camera: in eye space.
void upload_lights(const SceneBuffers& buffers, const fb::Scene& scene,
                   const std::vector<glm::mat4>& worlds, const FrameParams& params) {
    LightBlock block{};
    const glm::mat4& view = params.view;
    block.lighting = params.lighting;
    const auto& lights = *scene.lights();
    for (uint32_t light = 0; light < lights.size(); ++light) {
        if (!(params.light_mask & (1u << light))) continue;
        GpuLight& g = block.lights[block.count++];
        const fb::Light& l = *lights.Get(light);
        g.diffuse = glm::vec4(to_glm(l.diffuse()), 1.0f);
        g.specular = glm::vec4(to_glm(l.specular()), 1.0f);
        g.ambient = glm::vec4(to_glm(l.ambient()), 1.0f);
        const glm::vec3 attenuation(l.constant_attenuation(), l.linear_attenuation(),
                                    l.quadratic_attenuation());
        const glm::mat4 to_eye = l.node() >= 0 ? view * worlds[l.node()] : view;
        const glm::vec3 direction = glm::normalize(glm::mat3(to_eye) * to_glm(l.direction()));
        if (l.type() == fb::LightType::Directional) {
            // As in GL: a light at infinity is never attenuated.
            g.position = glm::vec4(direction, 0.0f);
            g.spot = glm::vec4(0.0f, 0.0f, 0.0f, -2.0f);
            g.attenuation = glm::vec4(attenuation, 0.0f);
            continue;
        }
        g.position = to_eye * glm::vec4(to_glm(l.position()), 1.0f);
        const bool spot = l.type() == fb::LightType::Spot;
        const fb::LightSpot falloff = light_spot(scene, light);
        const float cos_cutoff = std::cos(glm::radians(l.cutoff_degrees()));
        const float cos_edge = std::cos(glm::radians(falloff.outer_cutoff_degrees()));
        // An edge too thin for a float's cosines is hard, so the shader never divides by 0;
        // then the cone is the cutoff's, computed as it always was.
        const bool soft = cos_edge < cos_cutoff;
        const float cos_outer = soft ? cos_edge : cos_cutoff;
        g.spot = glm::vec4(direction, spot ? cos_outer : -2.0f);
        const bool applies = spot && (soft || falloff.exponent() != 0.0f);
        g.falloff =
            glm::vec4(falloff.exponent(), cos_cutoff, soft ? 1.0f : 0.0f, applies ? 1.0f : 0.0f);
        // GL's default (1, 0, 0) skips the division: it would be 1, and skipping it keeps the
        // course scenes' pixels what fixed-function GL gives.
        const bool attenuated = attenuation != glm::vec3(1.0f, 0.0f, 0.0f);
        g.attenuation = glm::vec4(attenuation, attenuated ? 1.0f : 0.0f);
    }
    glNamedBufferSubData(buffers.lights.get(), 0, sizeof block, &block);
}

void bind_scene_buffers(const SceneBuffers& b) {
    glBindBufferBase(GL_UNIFORM_BUFFER, gpu::kFrameUniforms, b.frame.get());
    glBindBufferBase(GL_UNIFORM_BUFFER, gpu::kLightUniforms, b.lights.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kWorldStorage, b.worlds.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kDrawStorage, b.draws.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kMaterialStorage, b.materials.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kMeshStorage, b.meshes.get());
}

void bind_vertex_format(const SceneBuffers& buffers, fb::VertexFormat format) {
    glBindVertexArray(buffers.vertex_arrays[size_t(format)].get());
    glUniform1i(gpu::kQuantizedUniform, format == fb::VertexFormat::Quantized16);
}

uint32_t index_type(fb::VertexFormat format) {
    return format == fb::VertexFormat::Quantized16 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_INT;
}

void draw_commands(uint32_t first, uint32_t count, fb::VertexFormat format) {
    const uintptr_t offset = uintptr_t(first) * sizeof(fb::DrawCommand);
    glMultiDrawElementsIndirect(GL_TRIANGLES, index_type(format),
                                reinterpret_cast<const void*>(offset), static_cast<GLsizei>(count),
                                0);
}

} // namespace orrery
