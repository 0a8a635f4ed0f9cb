#include "gl/renderer.h"

#include "gl/model_axes_view.h"
#include "gl/textures.h"

#include "gpu_contract.h"

#include <epoxy/gl.h>

#include <chrono>
#include <utility>

namespace orrery {
namespace {

// Pixels across each vertex in point mode: big enough to see on a high-density screen.
constexpr float kPointSize = 3.0f;

double milliseconds_between(std::chrono::steady_clock::time_point from,
                            std::chrono::steady_clock::time_point to) {
    return std::chrono::duration<double, std::milli>(to - from).count();
}

// What the renderer needs of the context to draw `blob`.
Result<void> check_context(const BlobView& blob) {
    if (epoxy_gl_version() < 45)
        return Error{"OpenGL 4.5 is required, the context offers " +
                     std::to_string(epoxy_gl_version() / 10) + "." +
                     std::to_string(epoxy_gl_version() % 10)};
    if (uses_s3tc(*blob.scene) && !epoxy_has_gl_extension("GL_EXT_texture_compression_s3tc"))
        return Error{"the blob's textures are S3TC compressed (orreryc --compress) and this "
                     "OpenGL context lacks GL_EXT_texture_compression_s3tc; compile the scene "
                     "without --compress"};
    const GLubyte* name = glGetString(GL_RENDERER);
    const std::string renderer_name = name ? reinterpret_cast<const char*>(name) : "";
    if (!vertex_array_drawable(renderer_name, blob.vertices.size, sizeof(fb::Vertex)) ||
        !vertex_array_drawable(renderer_name, blob.quantized_vertices.size,
                               sizeof(fb::QuantizedVertex)))
        return Error{"the blob's vertex array (" +
                     std::to_string(blob.vertices.bytes() + blob.quantized_vertices.bytes()) +
                     " bytes) is larger than the 2 GiB that " + renderer_name +
                     " can fetch vertices from (signed 32-bit offsets)"};
    return {};
}

// The programs the blob's batches and sky draw with, which must build before the first frame;
// the debug views may never be asked for, so theirs are built on first use.
Result<void> build_needed_programs(const fb::Scene& scene, ProgramCache& programs) {
    bool wireframe = false, lit = false;
    for (const fb::Batch* b : *scene.batches())
        (b->pipeline() == fb::Pipeline::Wireframe ? wireframe : lit) = true;
    const std::pair<bool, ShaderProgram> needed[] = {{wireframe, ShaderProgram::Wireframe},
                                                     {lit, ShaderProgram::LitVertex},
                                                     {scene.skybox(), ShaderProgram::Sky}};
    for (const auto& [wanted, program] : needed) {
        if (!wanted) continue;
        if (Result<void> built = programs.build(program); !built) return built.error();
    }
    return {};
}

// The program batch `b` draws with under `params`.
ShaderProgram batch_program(const BatchRange& b, const FrameParams& params) {
    // The faces and uv views replace every batch's look, lit or not; faces wins over uv.
    if (params.faces) return ShaderProgram::Faces;
    if (params.uv) return ShaderProgram::Uv;
    if (b.pipeline == fb::Pipeline::Wireframe) return ShaderProgram::Wireframe;
    return params.shading == Shading::Vertex ? ShaderProgram::LitVertex
                                             : ShaderProgram::LitFragment;
}

} // namespace

bool vertex_array_drawable(const std::string& gl_renderer, uint64_t count, uint64_t stride) {
    const bool software = gl_renderer.find("llvmpipe") != std::string::npos ||
                          gl_renderer.find("softpipe") != std::string::npos;
    return !software || (stride && count <= kSoftwareVertexFetchBytes / stride);
}

Renderer::Renderer(const BlobView& blob)
    : scene_(*blob.scene), animator_(*blob.scene), buffers_(upload_scene(blob, animator_.worlds())),
      sky_(SkyPass::upload(blob)), axes_(AxesView::make()), normals_(*blob.scene),
      paths_(PathsView::upload(*blob.scene)), lights_(*blob.scene), frames_(*blob.scene),
      lines_(DebugLines::make()) {}

Result<std::unique_ptr<Renderer>> Renderer::create(const BlobView& blob) {
    if (Result<void> usable = check_context(blob); !usable) return usable.error();
    std::unique_ptr<Renderer> r(new Renderer(blob));
    if (Result<void> built = build_needed_programs(*blob.scene, r->programs_); !built)
        return built.error();
    return {std::move(r)};
}

bool Renderer::can_cull() {
    return cull_.available(scene_, programs_);
}

void Renderer::prepare_scene(const FrameParams& params) {
    animator_.evaluate(params.time);
    upload_worlds_and_camera(buffers_, animator_, params);
    bind_scene_buffers(buffers_);
}

FrameStats Renderer::draw_frame(const FrameParams& params) {
    using Clock = std::chrono::steady_clock;
    FrameStats stats;
    const Clock::time_point start = Clock::now();
    animator_.evaluate(params.time);
    const Clock::time_point animated = Clock::now();
    stats.animate_ms = milliseconds_between(start, animated);
    upload_worlds_and_camera(buffers_, animator_, params);
    upload_lights(buffers_, scene_, animator_.worlds(), params);
    const Clock::time_point uploaded = Clock::now();
    stats.upload_ms = milliseconds_between(animated, uploaded);

    glViewport(0, 0, params.width, params.height);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClearDepth(1.0);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    bind_scene_buffers(buffers_);

    // The sky first, behind everything: it writes no depth, so all that follows (the axes
    // too) draws over it.
    stats.draw_calls += sky_.draw(programs_);
    if (params.axes) stats.draw_calls += axes_.draw(programs_);
    stats.draw_calls += draw_batches(params);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    // The debug views draw every command: they are for looking at the whole scene.
    glBindBuffer(GL_DRAW_INDIRECT_BUFFER, buffers_.commands.get());
    if (params.normals) stats.draw_calls += normals_.draw(buffers_, programs_);
    stats.draw_calls += paths_.draw(programs_, animator_, params.time, params.paths);
    stats.draw_calls += draw_lines(params);
    stats.draw_calls += picking_.draw_outline(buffers_, programs_, params);
    glBindVertexArray(0);
    stats.triangles = buffers_.triangles;
    stats.submit_ms = milliseconds_between(uploaded, Clock::now());
    return stats;
}

uint32_t Renderer::draw_lines(const FrameParams& params) {
    if (!params.lights && !params.frames && !scene_.draw_axes()) return 0;
    lines_.clear();
    add_model_axes(scene_, animator_.worlds(), lines_);
    if (params.lights) lights_.add_lines(scene_, animator_.worlds(), params.light_mask, lines_);
    if (params.frames) frames_.add_lines(scene_, animator_, params.time, params.selection, lines_);
    return lines_.draw(programs_);
}

uint32_t Renderer::draw_batches(const FrameParams& params) {
    // With culling, the batches draw the commands the pass kept, as many as it counted.
    const bool culled = params.cull && !buffers_.batches.empty() && can_cull();
    if (culled)
        cull_.run(buffers_, programs_);
    else
        glBindBuffer(GL_DRAW_INDIRECT_BUFFER, buffers_.commands.get());
    // The faces view shows the back faces culling would hide.
    if (params.faces)
        glDisable(GL_CULL_FACE);
    else
        glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    glPointSize(params.polygon == PolygonOverride::Point ? kPointSize : 1.0f);
    if (params.isolate) return draw_selection_only(params);
    uint32_t calls = 0;
    for (size_t i = 0; i < buffers_.batches.size(); ++i) {
        const BatchRange& b = buffers_.batches[i];
        if (!bind_batch(b, params)) continue; // a program that did not build (error())
        if (culled)
            CullPass::draw_batch(b, i);
        else
            draw_commands(b.first_command, b.command_count, b.format);
        ++calls;
    }
    return calls;
}

bool Renderer::bind_batch(const BatchRange& b, const FrameParams& params) {
    // The course's look: edges without lights, filled and lit with them; a model that asks
    // for lines is lit and drawn as edges.
    const bool lit = b.pipeline != fb::Pipeline::Wireframe;
    const bool lines = params.polygon == PolygonOverride::Scene
                           ? b.pipeline != fb::Pipeline::Lit
                           : params.polygon == PolygonOverride::Line;
    const GLuint id = programs_.get(batch_program(b, params));
    if (!id) return false;
    glUseProgram(id);
    bind_vertex_format(buffers_, b.format);
    glPolygonMode(GL_FRONT_AND_BACK, params.polygon == PolygonOverride::Point ? GL_POINT
                                     : lines                                  ? GL_LINE
                                                                              : GL_FILL);
    if (lit && !params.faces && !params.uv) {
        glUniform1i(gpu::kTexturedUniform, b.texture >= 0);
        if (b.texture >= 0)
            glBindTextureUnit(gpu::kSceneTextureUnit, buffers_.textures[b.texture].get());
    }
    return true;
}

uint32_t Renderer::draw_selection_only(const FrameParams& params) {
    glBindBuffer(GL_DRAW_INDIRECT_BUFFER, buffers_.commands.get());
    for (uint32_t command : params.selection) {
        if (command >= buffers_.command_batch.size()) continue;
        const BatchRange& b = buffers_.batches[buffers_.command_batch[command]];
        if (bind_batch(b, params)) draw_commands(command, 1, b.format);
    }
    return static_cast<uint32_t>(params.selection.size);
}

std::vector<uint32_t> Renderer::draw_ids(const FrameParams& params) {
    if (!programs_.get(ShaderProgram::Id) || params.width <= 0 || params.height <= 0) return {};
    // The same matrices the frame used, as the scene's vertex shader reads them.
    prepare_scene(params);
    return picking_.ids(buffers_, programs_, params);
}

std::optional<uint32_t> Renderer::pick(const FrameParams& params, int x, int y) {
    if (x < 0 || y < 0 || x >= params.width || y >= params.height) return std::nullopt;
    if (!programs_.get(ShaderProgram::Id)) return std::nullopt;
    prepare_scene(params);
    const uint32_t id = picking_.id_at(buffers_, programs_, params, x, y);
    if (id == 0 || id > buffers_.command_batch.size()) return std::nullopt;
    return id - 1;
}

} // namespace orrery
