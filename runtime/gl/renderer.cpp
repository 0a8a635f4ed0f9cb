#include "gl/renderer.h"

#include "gl/shaders.h"

#include "animation.h"

#include <epoxy/gl.h>
#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <chrono>
#include <numeric>

namespace orrery {
namespace {

// Binding points, matching gl/shaders.cpp.
constexpr GLuint kFrameUniforms = 0;
constexpr GLuint kLightUniforms = 1;
constexpr GLuint kWorldStorage = 0;
constexpr GLuint kDrawStorage = 1;
constexpr GLuint kMaterialStorage = 2;
constexpr GLuint kMeshStorage = 3;
constexpr GLuint kVertexBinding = 0;
constexpr GLuint kDrawIdBinding = 1;
constexpr GLint kTexturedUniform = 0;
constexpr GLint kQuantizedUniform = 3;
constexpr GLuint kSkyTextureUnit = 1;
constexpr int kMaxLights = 8;

// The Lights uniform block, std140.
struct GpuLight {
    glm::vec4 position; // eye space; w = 0: directional
    glm::vec4 spot;     // eye-space axis, w = cos(cutoff); -2: not a spot
    glm::vec4 diffuse;
    glm::vec4 specular;
    glm::vec4 ambient;
    glm::vec4 attenuation; // constant, linear, quadratic; w = 1: attenuate
};
struct LightBlock {
    GpuLight lights[kMaxLights];
    int32_t count;
    int32_t lighting;
    int32_t padding[2];
};
static_assert(sizeof(GpuLight) == 96 && sizeof(LightBlock) == 8 * 96 + 16, "std140 layout");
// std430 Material in gl/shaders.cpp: five vec4, then four 32-bit scalars.
static_assert(sizeof(fb::Material) == 96, "the shaders read materials with a 96-byte stride");

constexpr int kPathSamples = 128;
constexpr GLint kNormalLengthUniform = 1;
constexpr GLint kModelUniform = 1;

// GL refuses zero-sized buffer storage; an empty scene still gets valid (unused) buffers.
GLuint make_buffer(const void* data, size_t size, GLbitfield flags = 0) {
    static const uint8_t zeros[64] = {};
    GLuint buffer = 0;
    glCreateBuffers(1, &buffer);
    const bool empty = size == 0;
    glNamedBufferStorage(buffer, static_cast<GLsizeiptr>(empty ? sizeof zeros : size),
                         empty || !data ? (empty ? zeros : nullptr) : data, flags);
    return buffer;
}

glm::vec3 to_glm(const fb::Vec3& v) {
    return {v.x(), v.y(), v.z()};
}

// The skybox as a cube map, every face's every level straight from the mapping (verified: six
// square faces of one size, complete chains, inside the texel array).
// GL's internal format for a blob's texture format. BC1 is uploaded as RGB DXT1: the
// compiler writes it only for opaque chains, so no block means "transparent black".
GLenum internal_format(fb::TextureFormat format) {
    switch (format) {
    case fb::TextureFormat::BC1:
        return GL_COMPRESSED_RGB_S3TC_DXT1_EXT;
    case fb::TextureFormat::BC3:
        return GL_COMPRESSED_RGBA_S3TC_DXT5_EXT;
    case fb::TextureFormat::RGBA8:
        break;
    }
    return GL_RGBA8;
}

// One level (of a cube map: one face of it, `layer`), straight from the mapping: RGBA8 texels
// or S3TC blocks of the byte size the verifier checked.
void upload_level(GLuint texture, bool cube, GLint layer, GLint level, fb::TextureFormat format,
                  const fb::TextureLevel& l, const uint8_t* texels) {
    const GLsizei w = static_cast<GLsizei>(l.width()), h = static_cast<GLsizei>(l.height());
    const uint8_t* data = texels + l.offset();
    if (format == fb::TextureFormat::RGBA8) {
        if (cube)
            glTextureSubImage3D(texture, level, 0, 0, layer, w, h, 1, GL_RGBA, GL_UNSIGNED_BYTE,
                                data);
        else
            glTextureSubImage2D(texture, level, 0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, data);
        return;
    }
    const GLenum gl_format = internal_format(format);
    const GLsizei bytes = static_cast<GLsizei>(l.size());
    if (cube)
        glCompressedTextureSubImage3D(texture, level, 0, 0, layer, w, h, 1, gl_format, bytes, data);
    else
        glCompressedTextureSubImage2D(texture, level, 0, 0, w, h, gl_format, bytes, data);
}

// The skybox as a cube map, every face's every level straight from the mapping (verified: six
// square faces of one size and format, complete chains, inside the texel section).
GLuint upload_skybox(const BlobView& blob, const fb::Skybox& sky) {
    GLuint texture = 0;
    glCreateTextures(GL_TEXTURE_CUBE_MAP, 1, &texture);
    const GLsizei size = static_cast<GLsizei>(sky.face_size());
    glTextureStorage2D(texture, static_cast<GLsizei>(sky.level_count()),
                       internal_format(sky.format()), size, size);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (uint32_t face = 0; face < 6; ++face) {
        for (uint32_t k = 0; k < sky.level_count(); ++k) {
            const fb::TextureLevel& l = *sky.levels()->Get(face * sky.level_count() + k);
            // With direct state access a cube map's faces are the layers (z) of its levels.
            upload_level(texture, true, static_cast<GLint>(face), static_cast<GLint>(k),
                         sky.format(), l, blob.texels.data);
        }
    }
    glTextureParameteri(texture, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTextureParameteri(texture, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(texture, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(texture, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTextureParameteri(texture, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
    return texture;
}

GLuint upload_texture(const BlobView& blob, const fb::Texture& t) {
    const fb::Scene& scene = *blob.scene;
    const fb::TextureLevel& base = *scene.texture_levels()->Get(t.first_level());
    GLuint texture = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &texture);
    glTextureStorage2D(texture, static_cast<GLsizei>(t.level_count()), internal_format(t.format()),
                       static_cast<GLsizei>(base.width()), static_cast<GLsizei>(base.height()));
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    // Every level straight from the mapping: the compiler made the whole mip chain.
    for (uint32_t k = 0; k < t.level_count(); ++k)
        upload_level(texture, false, 0, static_cast<GLint>(k), t.format(),
                     *scene.texture_levels()->Get(t.first_level() + k), blob.texels.data);
    glTextureParameteri(texture, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTextureParameteri(texture, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(texture, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTextureParameteri(texture, GL_TEXTURE_WRAP_T, GL_REPEAT);
    return texture;
}

// Whether the blob has S3TC textures (or sky), which the context must be able to sample.
bool uses_s3tc(const fb::Scene& scene) {
    for (const fb::Texture* t : *scene.textures())
        if (t->format() != fb::TextureFormat::RGBA8) return true;
    return scene.skybox() && scene.skybox()->format() != fb::TextureFormat::RGBA8;
}

// A vertex array for one vertex format: its attributes 0-2 from `vertices`, the draw index
// (attribute 3) from `draw_ids`, its indices from `indices`.
GLuint make_vertex_array(fb::VertexFormat format, GLuint vertices, GLuint indices,
                         GLuint draw_ids) {
    GLuint vao = 0;
    glCreateVertexArrays(1, &vao);
    struct Attribute {
        GLint size;
        GLenum type;
        GLboolean normalized;
        GLuint offset;
    };
    // Float32: position, normal, uv as floats. Quantized16: position as the unsigned step
    // counts themselves (exact as floats), the octahedral normal as signed fractions, uv as
    // unsigned fractions; the vertex shader places and decodes them.
    const Attribute float32[3] = {
        {3, GL_FLOAT, GL_FALSE, 0}, {3, GL_FLOAT, GL_FALSE, 12}, {2, GL_FLOAT, GL_FALSE, 24}};
    const Attribute quantized16[3] = {{3, GL_UNSIGNED_SHORT, GL_FALSE, 0},
                                      {2, GL_SHORT, GL_TRUE, 8},
                                      {2, GL_UNSIGNED_SHORT, GL_TRUE, 12}};
    const bool quantized = format == fb::VertexFormat::Quantized16;
    const Attribute* attributes = quantized ? quantized16 : float32;
    glVertexArrayVertexBuffer(vao, kVertexBinding, vertices, 0,
                              quantized ? sizeof(fb::QuantizedVertex) : sizeof(fb::Vertex));
    for (GLuint a = 0; a < 3; ++a) {
        glEnableVertexArrayAttrib(vao, a);
        glVertexArrayAttribFormat(vao, a, attributes[a].size, attributes[a].type,
                                  attributes[a].normalized, attributes[a].offset);
        glVertexArrayAttribBinding(vao, a, kVertexBinding);
    }
    glVertexArrayVertexBuffer(vao, kDrawIdBinding, draw_ids, 0, sizeof(uint32_t));
    glVertexArrayBindingDivisor(vao, kDrawIdBinding, 1);
    glEnableVertexArrayAttrib(vao, 3);
    glVertexArrayAttribIFormat(vao, 3, 1, GL_UNSIGNED_INT, 0);
    glVertexArrayAttribBinding(vao, 3, kDrawIdBinding);
    glVertexArrayElementBuffer(vao, indices);
    return vao;
}

} // namespace

bool vertex_array_drawable(const std::string& gl_renderer, uint64_t count, uint64_t stride) {
    const bool software = gl_renderer.find("llvmpipe") != std::string::npos ||
                          gl_renderer.find("softpipe") != std::string::npos;
    return !software || (stride && count <= kSoftwareVertexFetchBytes / stride);
}

std::unique_ptr<Renderer> Renderer::create(const BlobView& blob, std::string& error) {
    const fb::Scene& scene = *blob.scene;
    if (epoxy_gl_version() < 45) {
        error = "OpenGL 4.5 is required, the context offers " +
                std::to_string(epoxy_gl_version() / 10) + "." +
                std::to_string(epoxy_gl_version() % 10);
        return nullptr;
    }
    if (uses_s3tc(scene) && !epoxy_has_gl_extension("GL_EXT_texture_compression_s3tc")) {
        error = "the blob's textures are S3TC compressed (orreryc --compress) and this OpenGL "
                "context lacks GL_EXT_texture_compression_s3tc; compile the scene without "
                "--compress";
        return nullptr;
    }
    const GLubyte* name = glGetString(GL_RENDERER);
    const std::string renderer_name = name ? reinterpret_cast<const char*>(name) : "";
    if (!vertex_array_drawable(renderer_name, blob.vertices.size, sizeof(fb::Vertex)) ||
        !vertex_array_drawable(renderer_name, blob.quantized_vertices.size,
                               sizeof(fb::QuantizedVertex))) {
        error = "the blob's vertex array (" +
                std::to_string(blob.vertices.bytes() + blob.quantized_vertices.bytes()) +
                " bytes) is larger than the 2 GiB that " + renderer_name +
                " can fetch vertices from (signed 32-bit offsets)";
        return nullptr;
    }
    std::unique_ptr<Renderer> r(new Renderer(scene));
    // Only the programs this blob draws with; the debug views may never be asked for and are
    // built on first use. On the project's VMs the six took 36 ms without Mesa's shader cache
    // (a first run, or the tests) and 7 ms with it, most of that the first program's.
    bool wireframe = false, lit = false;
    for (const fb::Batch* b : *scene.batches())
        (b->pipeline() == fb::Pipeline::Wireframe ? wireframe : lit) = true;
    const std::pair<bool, ShaderProgram> needed[] = {{wireframe, ShaderProgram::Wireframe},
                                                     {lit, ShaderProgram::LitVertex},
                                                     {scene.skybox(), ShaderProgram::Sky}};
    for (const auto& [wanted, program] : needed)
        if (wanted && !(r->programs_[size_t(program)] = build_program(program, error)))
            return nullptr;
    if (const fb::Skybox* sky = scene.skybox()) r->sky_texture_ = upload_skybox(blob, *sky);

    // The big arrays go to GL exactly as they lie in the mapping.
    r->vertex_buffers_[0] = make_buffer(blob.vertices.data, blob.vertices.bytes());
    r->index_buffers_[0] = make_buffer(blob.indices.data, blob.indices.bytes());
    r->vertex_buffers_[1] =
        make_buffer(blob.quantized_vertices.data, blob.quantized_vertices.bytes());
    r->index_buffers_[1] = make_buffer(blob.indices16.data, blob.indices16.bytes());
    // Mesh is 13 32-bit words (its format a byte and padding), which std430 lays out alike.
    static_assert(sizeof(fb::Mesh) == 52);
    r->mesh_buffer_ =
        make_buffer(scene.meshes()->Data(), scene.meshes()->size() * sizeof(fb::Mesh));
    r->command_buffer_ =
        make_buffer(scene.commands()->Data(), scene.commands()->size() * sizeof(fb::DrawCommand));
    r->draw_buffer_ = make_buffer(scene.draws()->Data(), scene.draws()->size() * sizeof(fb::Draw));
    r->material_buffer_ =
        make_buffer(scene.materials()->Data(), scene.materials()->size() * sizeof(fb::Material));
    // World matrices: the animator holds them densely packed, as the shaders index them.
    const std::vector<glm::mat4>& worlds = r->animator_.worlds();
    r->world_buffer_ =
        make_buffer(worlds.data(), worlds.size() * sizeof(glm::mat4), GL_DYNAMIC_STORAGE_BIT);
    r->frame_buffer_ = make_buffer(nullptr, 2 * sizeof(glm::mat4), GL_DYNAMIC_STORAGE_BIT);
    r->light_buffer_ = make_buffer(nullptr, sizeof(LightBlock), GL_DYNAMIC_STORAGE_BIT);

    // draw ids 0..n−1: an instanced attribute offset by each command's base_instance.
    std::vector<uint32_t> ids(scene.draws()->size());
    std::iota(ids.begin(), ids.end(), 0u);
    r->draw_id_buffer_ = make_buffer(ids.data(), ids.size() * sizeof(uint32_t));

    for (fb::VertexFormat format : {fb::VertexFormat::Float32, fb::VertexFormat::Quantized16}) {
        const size_t f = size_t(format);
        r->vaos_[f] = make_vertex_array(format, r->vertex_buffers_[f], r->index_buffers_[f],
                                        r->draw_id_buffer_);
    }
    glCreateVertexArrays(1, &r->empty_vao_);

    for (const fb::Texture* t : *scene.textures())
        r->textures_.push_back(upload_texture(blob, *t));
    r->command_batch_.resize(scene.commands()->size());
    for (const fb::Batch* b : *scene.batches()) {
        // Verified: the batches cover the commands, in order.
        std::fill_n(r->command_batch_.begin() + b->first_command(), b->command_count(),
                    static_cast<uint32_t>(r->batches_.size()));
        r->batches_.push_back(
            {b->pipeline(), b->format(), b->texture(), b->first_command(), b->command_count()});
    }
    for (const fb::DrawCommand* c : *scene.commands())
        r->triangles_ += c->count() / 3;

    // Curves are sampled once here, in the space their op applies in; each frame only their
    // placement matrix changes.
    std::vector<glm::vec3> samples;
    static_assert(sizeof(fb::Vec3) == sizeof(glm::vec3));
    const glm::vec3* points = reinterpret_cast<const glm::vec3*>(scene.curve_points()->data());
    for (uint32_t n = 0; n < scene.nodes()->size(); ++n) {
        const fb::Node& node = *scene.nodes()->Get(n);
        for (uint32_t k = 0; k < node.op_count(); ++k) {
            const fb::AnimOp& op = *scene.anim_ops()->Get(node.first_op() + k);
            if (op.kind() != fb::AnimOpKind::Curve) continue;
            r->paths_.push_back({n, k, static_cast<uint32_t>(samples.size()), kPathSamples});
            for (int i = 0; i < kPathSamples; ++i)
                samples.push_back(anim::catmull_rom_loop(points + op.index(), op.count(),
                                                         double(i) / kPathSamples)
                                      .position);
        }
    }
    r->path_buffer_ = make_buffer(samples.data(), samples.size() * sizeof(glm::vec3));
    glCreateVertexArrays(1, &r->path_vao_);
    glVertexArrayVertexBuffer(r->path_vao_, 0, r->path_buffer_, 0, sizeof(glm::vec3));
    glEnableVertexArrayAttrib(r->path_vao_, 0);
    glVertexArrayAttribFormat(r->path_vao_, 0, 3, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribBinding(r->path_vao_, 0, 0);

    const fb::Bounds* bounds = scene.scene_bounds();
    const glm::vec3 extent(bounds->max().x() - bounds->min().x(),
                           bounds->max().y() - bounds->min().y(),
                           bounds->max().z() - bounds->min().z());
    r->normal_length_ = std::max(0.02f * glm::length(extent), 1e-3f);
    return r;
}

Renderer::~Renderer() {
    const GLuint buffers[] = {vertex_buffers_[0], vertex_buffers_[1], index_buffers_[0],
                              index_buffers_[1],  draw_id_buffer_,    command_buffer_,
                              world_buffer_,      draw_buffer_,       material_buffer_,
                              frame_buffer_,      light_buffer_,      path_buffer_,
                              mesh_buffer_};
    glDeleteBuffers(static_cast<GLsizei>(std::size(buffers)), buffers);
    const GLuint arrays[] = {vaos_[0], vaos_[1], empty_vao_, path_vao_};
    glDeleteVertexArrays(static_cast<GLsizei>(std::size(arrays)), arrays);
    glDeleteTextures(static_cast<GLsizei>(textures_.size()), textures_.data());
    glDeleteTextures(1, &sky_texture_);
    for (GLuint p : programs_)
        glDeleteProgram(p);
    const GLuint cull_buffers[] = {batch_buffer_, visible_buffer_, count_buffer_};
    glDeleteBuffers(3, cull_buffers);
    glDeleteFramebuffers(1, &id_fbo_);
    glDeleteTextures(1, &id_texture_);
    glDeleteRenderbuffers(1, &id_depth_);
}

uint32_t Renderer::program(ShaderProgram which) {
    const size_t i = size_t(which);
    if (!programs_[i] && !program_failed_[i]) {
        std::string why;
        programs_[i] = build_program(which, why);
        program_failed_[i] = programs_[i] == 0;
        if (!programs_[i]) error_ = why;
    }
    return programs_[i];
}

bool Renderer::can_cull() {
    if (cull_state_ != 0) return cull_state_ > 0;
    cull_state_ = -1;
    if (!epoxy_has_gl_extension("GL_ARB_indirect_parameters") || !program(ShaderProgram::Cull))
        return false;
    // Batch is four 32-bit words (pipeline and format two bytes and padding) for the shader.
    static_assert(sizeof(fb::Batch) == 16 && sizeof(fb::DrawCommand) == 20);
    batch_buffer_ =
        make_buffer(scene_.batches()->Data(), scene_.batches()->size() * sizeof(fb::Batch));
    visible_buffer_ = make_buffer(nullptr, scene_.commands()->size() * sizeof(fb::DrawCommand));
    count_buffer_ = make_buffer(nullptr, scene_.batches()->size() * sizeof(uint32_t));
    cull_state_ = 1;
    return true;
}

void Renderer::cull() {
    glUseProgram(programs_[size_t(ShaderProgram::Cull)]);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kCullCommandStorage, command_buffer_);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kCullVisibleStorage, visible_buffer_);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kCullCountStorage, count_buffer_);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kCullBatchStorage, batch_buffer_);
    glDispatchCompute(static_cast<GLuint>(batches_.size()), 1, 1);
    // The draws read what the pass wrote as commands and counts.
    glMemoryBarrier(GL_COMMAND_BARRIER_BIT);
}

// Lights as fixed-function GL sees them after glLightfv under the camera: in eye space.
void Renderer::upload_lights(const FrameParams& params) {
    LightBlock block{};
    const glm::mat4& view = params.view;
    block.lighting = params.lighting;
    const auto& lights = *scene_.lights();
    const std::vector<glm::mat4>& worlds = animator_.worlds();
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
        g.spot = glm::vec4(direction, spot ? std::cos(glm::radians(l.cutoff_degrees())) : -2.0f);
        // GL's default (1, 0, 0) skips the division: it would be 1, and skipping it keeps the
        // course scenes' pixels exactly what they were.
        const bool attenuated = attenuation != glm::vec3(1.0f, 0.0f, 0.0f);
        g.attenuation = glm::vec4(attenuation, attenuated ? 1.0f : 0.0f);
    }
    glNamedBufferSubData(light_buffer_, 0, sizeof block, &block);
}

namespace {

double milliseconds_between(std::chrono::steady_clock::time_point from,
                            std::chrono::steady_clock::time_point to) {
    return std::chrono::duration<double, std::milli>(to - from).count();
}

GLenum index_type(fb::VertexFormat format) {
    return format == fb::VertexFormat::Quantized16 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_INT;
}

// Draws `count` commands from `first` on, from the bound indirect buffer.
void draw_commands(uint32_t first, uint32_t count, fb::VertexFormat format) {
    const uintptr_t offset = uintptr_t(first) * sizeof(fb::DrawCommand);
    glMultiDrawElementsIndirect(GL_TRIANGLES, index_type(format),
                                reinterpret_cast<const void*>(offset), static_cast<GLsizei>(count),
                                0);
}

} // namespace

void Renderer::bind_vertex_format(fb::VertexFormat format) {
    glBindVertexArray(vaos_[size_t(format)]);
    glUniform1i(kQuantizedUniform, format == fb::VertexFormat::Quantized16);
}

FrameStats Renderer::draw_frame(const FrameParams& params) {
    using Clock = std::chrono::steady_clock;
    FrameStats stats;
    const Clock::time_point start = Clock::now();
    // Only what time changes: the animated tail of the world matrices.
    animator_.evaluate(params.time);
    const Clock::time_point animated = Clock::now();
    stats.animate_ms = milliseconds_between(start, animated);

    // The animated matrices in one upload.
    const std::vector<glm::mat4>& worlds = animator_.worlds();
    const uint32_t first = animator_.first_animated();
    if (first < worlds.size())
        glNamedBufferSubData(world_buffer_, GLintptr(first) * sizeof(glm::mat4),
                             GLsizeiptr(worlds.size() - first) * sizeof(glm::mat4), &worlds[first]);
    upload_lights(params);
    const glm::mat4 frame[2] = {params.view, params.projection};
    glNamedBufferSubData(frame_buffer_, 0, sizeof frame, frame);
    const Clock::time_point uploaded = Clock::now();
    stats.upload_ms = milliseconds_between(animated, uploaded);

    glViewport(0, 0, params.width, params.height);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClearDepth(1.0);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    bind_common_buffers();

    // The sky first, behind everything: it writes no depth, so all that follows (the axes
    // too) draws over it.
    if (sky_texture_) {
        glDisable(GL_CULL_FACE);
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
        glDepthMask(GL_FALSE);
        glDisable(GL_DEPTH_TEST);
        glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
        glUseProgram(programs_[size_t(ShaderProgram::Sky)]);
        glBindTextureUnit(kSkyTextureUnit, sky_texture_);
        glBindVertexArray(empty_vao_);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glEnable(GL_DEPTH_TEST);
        glDepthMask(GL_TRUE);
        ++stats.draw_calls;
    }

    if (params.axes && program(ShaderProgram::Axes)) {
        glUseProgram(program(ShaderProgram::Axes));
        glBindVertexArray(empty_vao_);
        glDrawArrays(GL_LINES, 0, 6);
        ++stats.draw_calls;
    }

    // With culling, the batches draw the commands the pass kept, as many as it counted.
    const bool culled = params.cull && !batches_.empty() && can_cull();
    if (culled) cull();
    glBindBuffer(GL_DRAW_INDIRECT_BUFFER, culled ? visible_buffer_ : command_buffer_);
    if (culled) glBindBuffer(GL_PARAMETER_BUFFER_ARB, count_buffer_);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    if (params.isolate) {
        draw_selection_only(params);
        stats.draw_calls += static_cast<uint32_t>(params.selection.size);
    } else {
        for (size_t i = 0; i < batches_.size(); ++i) {
            const BatchRange& b = batches_[i];
            if (!bind_batch(b, params)) continue; // a program that did not build (error())
            const uintptr_t offset = uintptr_t(b.first_command) * sizeof(fb::DrawCommand);
            if (culled)
                glMultiDrawElementsIndirectCountARB(GL_TRIANGLES, index_type(b.format),
                                                    reinterpret_cast<const void*>(offset),
                                                    static_cast<GLintptr>(i * sizeof(uint32_t)),
                                                    static_cast<GLsizei>(b.command_count), 0);
            else
                draw_commands(b.first_command, b.command_count, b.format);
            ++stats.draw_calls;
        }
    }
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    // The debug views draw every command: they are for looking at the whole scene.
    glBindBuffer(GL_DRAW_INDIRECT_BUFFER, command_buffer_);
    if (params.normals && program(ShaderProgram::Normals)) {
        glUseProgram(program(ShaderProgram::Normals));
        glUniform1f(kNormalLengthUniform, normal_length_);
        for (const BatchRange& b : batches_) {
            bind_vertex_format(b.format);
            draw_commands(b.first_command, b.command_count, b.format);
            ++stats.draw_calls;
        }
    }
    if (params.paths && !paths_.empty() && program(ShaderProgram::Path)) {
        draw_paths(params.time);
        stats.draw_calls += static_cast<uint32_t>(paths_.size());
    }
    if (params.selection.size > 0 && program(ShaderProgram::Id) &&
        program(ShaderProgram::Outline)) {
        draw_outline(params);
        stats.draw_calls += static_cast<uint32_t>(params.selection.size) + 1;
    }
    glBindVertexArray(0);
    stats.triangles = triangles_;
    stats.submit_ms = milliseconds_between(uploaded, Clock::now());
    return stats;
}

void Renderer::upload_scene_state(const FrameParams& params) {
    animator_.evaluate(params.time);
    const std::vector<glm::mat4>& worlds = animator_.worlds();
    const uint32_t first = animator_.first_animated();
    if (first < worlds.size())
        glNamedBufferSubData(world_buffer_, GLintptr(first) * sizeof(glm::mat4),
                             GLsizeiptr(worlds.size() - first) * sizeof(glm::mat4), &worlds[first]);
    const glm::mat4 frame[2] = {params.view, params.projection};
    glNamedBufferSubData(frame_buffer_, 0, sizeof frame, frame);
}

void Renderer::bind_common_buffers() {
    glBindBufferBase(GL_UNIFORM_BUFFER, kFrameUniforms, frame_buffer_);
    glBindBufferBase(GL_UNIFORM_BUFFER, kLightUniforms, light_buffer_);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kWorldStorage, world_buffer_);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kDrawStorage, draw_buffer_);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kMaterialStorage, material_buffer_);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kMeshStorage, mesh_buffer_);
}

bool Renderer::bind_batch(const BatchRange& b, const FrameParams& params) {
    // The course's look: edges without lights, filled and lit with them; a model that asks
    // for lines is lit and drawn as edges.
    const bool lit = b.pipeline != fb::Pipeline::Wireframe;
    const bool lines = params.polygon == PolygonOverride::Scene
                           ? b.pipeline != fb::Pipeline::Lit
                           : params.polygon == PolygonOverride::Line;
    const GLuint id = lit ? program(params.shading == Shading::Vertex ? ShaderProgram::LitVertex
                                                                      : ShaderProgram::LitFragment)
                          : program(ShaderProgram::Wireframe);
    if (!id) return false;
    glUseProgram(id);
    bind_vertex_format(b.format);
    glPolygonMode(GL_FRONT_AND_BACK, lines ? GL_LINE : GL_FILL);
    if (lit) {
        glUniform1i(kTexturedUniform, b.texture >= 0);
        if (b.texture >= 0) glBindTextureUnit(0, textures_[b.texture]);
    }
    return true;
}

void Renderer::draw_selection_only(const FrameParams& params) {
    glBindBuffer(GL_DRAW_INDIRECT_BUFFER, command_buffer_);
    for (uint32_t command : params.selection) {
        if (command >= command_batch_.size()) continue;
        const BatchRange& b = batches_[command_batch_[command]];
        if (bind_batch(b, params)) draw_commands(command, 1, b.format);
    }
}

bool Renderer::bind_id_target(int width, int height) {
    if (id_fbo_ && (width != id_width_ || height != id_height_)) {
        glDeleteFramebuffers(1, &id_fbo_);
        glDeleteTextures(1, &id_texture_);
        glDeleteRenderbuffers(1, &id_depth_);
        id_fbo_ = id_texture_ = id_depth_ = 0;
    }
    if (!id_fbo_) {
        glCreateTextures(GL_TEXTURE_2D, 1, &id_texture_);
        glTextureStorage2D(id_texture_, 1, GL_R32UI, width, height);
        // An integer texture filtered linearly is incomplete: the outline's texelFetch would
        // read zeros.
        glTextureParameteri(id_texture_, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTextureParameteri(id_texture_, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glCreateRenderbuffers(1, &id_depth_);
        glNamedRenderbufferStorage(id_depth_, GL_DEPTH_COMPONENT24, width, height);
        glCreateFramebuffers(1, &id_fbo_);
        glNamedFramebufferTexture(id_fbo_, GL_COLOR_ATTACHMENT0, id_texture_, 0);
        glNamedFramebufferRenderbuffer(id_fbo_, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, id_depth_);
        id_width_ = width;
        id_height_ = height;
    }
    glBindFramebuffer(GL_FRAMEBUFFER, id_fbo_);
    return glCheckNamedFramebufferStatus(id_fbo_, GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
}

void Renderer::draw_ids_pass(const FrameParams& params, bool selection_only) {
    const GLuint zero[4] = {0, 0, 0, 0};
    glClearBufferuiv(GL_COLOR, 0, zero);
    const GLfloat far_depth = 1.0f;
    glClearBufferfv(GL_DEPTH, 0, &far_depth);
    glDepthMask(GL_TRUE);
    glViewport(0, 0, params.width, params.height);
    glUseProgram(program(ShaderProgram::Id));
    glBindBuffer(GL_DRAW_INDIRECT_BUFFER, command_buffer_);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    // The mask of the selection shows all of it, hidden parts too; picking sees the nearest.
    if (selection_only)
        glDisable(GL_DEPTH_TEST);
    else
        glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    auto draw_command = [&](uint32_t command) {
        if (command >= command_batch_.size()) return;
        const fb::VertexFormat format = batches_[command_batch_[command]].format;
        bind_vertex_format(format);
        draw_commands(command, 1, format);
    };
    if (selection_only || params.isolate) {
        for (uint32_t command : params.selection)
            draw_command(command);
    } else {
        for (const BatchRange& b : batches_) {
            bind_vertex_format(b.format);
            draw_commands(b.first_command, b.command_count, b.format);
        }
    }
    glEnable(GL_DEPTH_TEST);
}

void Renderer::draw_outline(const FrameParams& params) {
    GLint target = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
    if (bind_id_target(params.width, params.height)) draw_ids_pass(params, true);
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(target));
    glViewport(0, 0, params.width, params.height);
    glDisable(GL_DEPTH_TEST);
    glUseProgram(program(ShaderProgram::Outline));
    glBindTextureUnit(2, id_texture_);
    glBindVertexArray(empty_vao_);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glEnable(GL_DEPTH_TEST);
}

std::vector<uint32_t> Renderer::draw_ids(const FrameParams& params) {
    std::vector<uint32_t> ids;
    if (!program(ShaderProgram::Id) || params.width <= 0 || params.height <= 0) return ids;
    GLint target = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
    if (bind_id_target(params.width, params.height)) {
        // The same matrices the frame used, as the scene's vertex shader reads them.
        upload_scene_state(params);
        bind_common_buffers();
        draw_ids_pass(params, false);
        ids.resize(size_t(params.width) * size_t(params.height));
        glPixelStorei(GL_PACK_ALIGNMENT, 4);
        glReadPixels(0, 0, params.width, params.height, GL_RED_INTEGER, GL_UNSIGNED_INT,
                     ids.data());
        // GL's rows run bottom-up.
        for (int y = 0; y < params.height / 2; ++y)
            std::swap_ranges(ids.begin() + ptrdiff_t(y) * params.width,
                             ids.begin() + ptrdiff_t(y + 1) * params.width,
                             ids.begin() + ptrdiff_t(params.height - 1 - y) * params.width);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(target));
    return ids;
}

std::optional<uint32_t> Renderer::pick(const FrameParams& params, int x, int y) {
    if (x < 0 || y < 0 || x >= params.width || y >= params.height) return std::nullopt;
    if (!program(ShaderProgram::Id)) return std::nullopt;
    GLint target = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
    GLuint id = 0;
    if (bind_id_target(params.width, params.height)) {
        upload_scene_state(params);
        bind_common_buffers();
        draw_ids_pass(params, false);
        glReadPixels(x, params.height - 1 - y, 1, 1, GL_RED_INTEGER, GL_UNSIGNED_INT, &id);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(target));
    if (id == 0 || id > command_batch_.size()) return std::nullopt;
    return id - 1;
}

void Renderer::draw_paths(double time) {
    glUseProgram(programs_[size_t(ShaderProgram::Path)]);
    glBindVertexArray(path_vao_);
    for (const Path& p : paths_) {
        const glm::mat4 model = animator_.prefix(p.node, p.op, time);
        glUniformMatrix4fv(kModelUniform, 1, GL_FALSE, glm::value_ptr(model));
        glDrawArrays(GL_LINE_LOOP, static_cast<GLint>(p.first), static_cast<GLsizei>(p.count));
    }
}

} // namespace orrery
