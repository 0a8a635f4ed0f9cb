#include "compile.h"

#include "cook/cook.h"
#include "cook/texture_compression.h"
#include "flatten/camera_framing.h"
#include "flatten/flatten.h"
#include "resolve/model_resolver.h"
#include "xml/scene_reader.h"

#include <chrono>

namespace orrery {
namespace {

// Records the time since the previous mark as one stage.
struct Stopwatch {
    std::vector<StageTime>& stages;
    std::chrono::steady_clock::time_point last = std::chrono::steady_clock::now();
    void mark(const char* stage) {
        const auto now = std::chrono::steady_clock::now();
        stages.push_back({stage, std::chrono::duration<double, std::milli>(now - last).count()});
        last = now;
    }
};

} // namespace

CompileResult compile_scene(const std::string& scene_path, Diagnostics& diagnostics,
                            const CompileOptions& options) {
    CompileResult result;
    Stopwatch clock{result.stages};
    ReadOptions read_options{options.search, options.strict};
    double parse_milliseconds = 0.0;
    read_options.parse_milliseconds = &parse_milliseconds;
    const Scene scene = read_scene_file(scene_path, diagnostics, read_options);
    clock.mark("read XML");
    // Not a stage of its own: the part of "read XML" inside tinyxml2's Parse.
    result.stages.push_back({"read XML: tinyxml2 Parse", parse_milliseconds});
    result.inputs = scene.files;
    result.missing = scene.missing_files;
    if (diagnostics.has_errors()) return result;

    ResolvedModels models = resolve_models(scene, options.search, diagnostics);
    clock.mark("resolve and tessellate models");
    result.inputs.insert(result.inputs.end(), models.inputs.begin(), models.inputs.end());
    result.missing.insert(result.missing.end(), models.missing.begin(), models.missing.end());
    if (diagnostics.has_errors()) return result;

    CookedAppearance appearance = cook_appearance(scene, options.search, diagnostics);
    clock.mark("cook textures and materials");
    result.inputs.insert(result.inputs.end(), appearance.inputs.begin(), appearance.inputs.end());
    result.missing.insert(result.missing.end(), appearance.missing.begin(),
                          appearance.missing.end());
    if (diagnostics.has_errors()) return result;
    if (options.compress_textures) {
        for (CookedTexture& texture : appearance.textures)
            compress_texture(texture, options.texture_quality);
        if (appearance.skybox) compress_skybox(*appearance.skybox, options.texture_quality);
        clock.mark("compress textures");
    }

    CompiledScene& out = result.scene;
    out.source = scene_path;
    out.source_files = scene.files;
    if (out.source_files.empty()) out.source_files.push_back(scene_path);
    out.mesh_sources = models.keys;
    result.mesh_formats = models.formats;
    out.texture_sources = appearance.texture_sources;
    out.window = scene.window;
    out.flat = flatten_groups(scene.groups);
    out.lights = flatten_lights(scene.lights, out.flat);
    out.materials = std::move(appearance.materials);
    out.textures = std::move(appearance.textures);
    out.skybox = std::move(appearance.skybox);
    clock.mark("flatten");
    out.geometry = pack_geometry(std::move(models.meshes));
    clock.mark("optimise and pack geometry");

    std::vector<Bounds> bounds;
    for (const MeshRange& m : out.geometry.meshes)
        bounds.push_back(m.bounds);
    std::vector<FlatDraw> draws =
        make_draws(scene.models, out.flat, models.model_mesh, appearance.model_material);
    if (draws.empty())
        diagnostics.warning(scene_path, 0,
                            scene.models.empty()
                                ? "the scene draws nothing: it has no <model> (models belong in "
                                  "<group><models><model file=\"...\"/></models></group>)"
                                : "the scene draws nothing: none of its models has triangles");
    const SceneBounds world = scene_bounds(out.flat, draws, bounds);
    out.bounds = world.bounds;
    out.camera = frame_camera(scene.camera, world.bounds, world.valid);
    if (options.quantize) {
        const QuantizeView view{out.flat, out.camera, out.bounds,
                                static_cast<float>(out.window.height)};
        quantize_geometry(out.geometry, draws, view);
        clock.mark("quantise geometry");
    }
    const Pipeline pipeline = scene.lights.empty() ? Pipeline::Wireframe : Pipeline::Lit;
    out.commands = build_command_list(std::move(draws), out.geometry.meshes, out.geometry.chunks,
                                      out.materials, pipeline);

    clock.mark("frame camera, build command list");
    std::string error;
    result.blob = write_blob(out, error);
    clock.mark("serialise blob");
    if (result.blob.empty()) diagnostics.error(scene_path, 0, error);
    return result;
}

} // namespace orrery
