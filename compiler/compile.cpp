#include "compile.h"

#include "cook/cook.h"
#include "cook/texture_compression.h"
#include "flatten/camera_framing.h"
#include "flatten/flatten.h"
#include "resolve/model_resolver.h"
#include "tessellate/tessellate.h"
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

// The inputs a stage read and the files it looked for in vain, added to the compile's.
template <typename Stage> void add_files(CompileResult& result, const Stage& stage) {
    result.inputs.insert(result.inputs.end(), stage.inputs.begin(), stage.inputs.end());
    result.missing.insert(result.missing.end(), stage.missing.begin(), stage.missing.end());
}

void compress_appearance(CookedAppearance& appearance, CompressionQuality quality) {
    for (CookedTexture& texture : appearance.textures)
        compress_texture(texture, quality);
    if (appearance.skybox) compress_skybox(*appearance.skybox, quality);
}

// Flattening: the group tree and lights in world terms, the draws, and the camera framed on
// what they draw.
struct Flattened {
    FlatScene flat;
    std::vector<FlatLight> lights;
    std::vector<FlatDraw> draws;
    Bounds bounds;
    Camera camera;
};

Flattened flatten_scene(const Scene& scene, const ResolvedModels& models,
                        const CookedAppearance& appearance,
                        const std::vector<PreparedMesh>& meshes) {
    Flattened out;
    out.flat = flatten_groups(scene.groups);
    out.lights = flatten_lights(scene.lights, out.flat);
    out.draws = make_draws(scene.models, out.flat, models.model_mesh, appearance.model_material);
    std::vector<Bounds> bounds;
    bounds.reserve(meshes.size());
    for (const PreparedMesh& m : meshes)
        bounds.push_back(m.bounds);
    const SceneBounds world = scene_bounds(out.flat, out.draws, bounds);
    out.bounds = world.bounds;
    out.camera = frame_camera(scene.camera, world.bounds, world.valid);
    return out;
}

void warn_if_empty(const Scene& scene, const std::vector<FlatDraw>& draws,
                   const std::string& scene_path, Diagnostics& diagnostics) {
    if (!draws.empty()) return;
    diagnostics.warning(scene_path, 0,
                        scene.models.empty()
                            ? "the scene draws nothing: it has no <model> (models belong in "
                              "<group><models><model file=\"...\"/></models></group>)"
                            : "the scene draws nothing: none of its models has triangles");
}

// `orreryc --align course`: every align="true" curve gets the course's carried frame.
void use_course_align(Scene& scene) {
    for (Group& group : scene.groups)
        for (TransformOp& op : group.transforms)
            op.course_align = op.course_align || op.align;
}

} // namespace

CompileResult compile_scene(const std::string& scene_path, Diagnostics& diagnostics,
                            const CompileOptions& options) {
    CompileResult result;
    Stopwatch clock{result.stages};
    ReadOptions read_options{options.search, options.strict};
    double parse_milliseconds = 0.0;
    read_options.parse_milliseconds = &parse_milliseconds;
    Scene scene = read_scene_file(scene_path, diagnostics, read_options);
    if (options.course_align) use_course_align(scene);
    clock.mark("read XML");
    // Not a stage of its own: the part of "read XML" inside tinyxml2's Parse.
    result.stages.push_back({"read XML: tinyxml2 Parse", parse_milliseconds});
    result.inputs = scene.files;
    result.missing = scene.missing_files;
    if (diagnostics.has_errors()) return result;

    ResolvedModels models = resolve_models(scene, options.search, diagnostics);
    clock.mark("resolve models");
    add_files(result, models);
    if (diagnostics.has_errors()) return result;

    std::vector<PreparedMesh> meshes = tessellate_meshes(std::move(models.meshes));
    clock.mark("tessellate: plan primitives, order meshes");

    CookedAppearance appearance = cook_appearance(scene, options.search, diagnostics);
    clock.mark("cook textures and materials");
    add_files(result, appearance);
    if (diagnostics.has_errors()) return result;
    if (options.compress_textures) {
        compress_appearance(appearance, options.texture_quality);
        clock.mark("compress textures");
    }

    Flattened flat = flatten_scene(scene, models, appearance, meshes);
    warn_if_empty(scene, flat.draws, scene_path, diagnostics);
    clock.mark("flatten and frame camera");

    CompiledScene& out = result.scene;
    out.source = scene_path;
    out.source_files = scene.files;
    if (out.source_files.empty()) out.source_files.push_back(scene_path);
    out.mesh_sources = std::move(models.keys);
    result.mesh_formats = std::move(models.formats);
    out.texture_sources = std::move(appearance.texture_sources);
    out.window = scene.window;
    out.flat = std::move(flat.flat);
    out.lights = std::move(flat.lights);
    out.bounds = flat.bounds;
    out.camera = flat.camera;
    out.materials = std::move(appearance.materials);
    out.textures = std::move(appearance.textures);
    out.skybox = std::move(appearance.skybox);
    out.geometry = pack_geometry(std::move(meshes));
    clock.mark("pack geometry");
    if (options.quantize) {
        const QuantizeView view{out.flat, out.camera, out.bounds,
                                static_cast<float>(out.window.height)};
        quantize_geometry(out.geometry, flat.draws, view);
        clock.mark("quantise geometry");
    }
    const Pipeline pipeline = scene.lights.empty() ? Pipeline::Wireframe : Pipeline::Lit;
    out.commands = build_command_list(std::move(flat.draws), out.geometry.meshes,
                                      out.geometry.chunks, out.materials, pipeline);
    clock.mark("build command list");

    Result<std::vector<uint8_t>> blob = write_blob(out);
    clock.mark("serialise blob, tessellating primitives");
    if (blob)
        result.blob = std::move(blob).value();
    else
        diagnostics.error(scene_path, 0, blob.error().what);
    return result;
}

} // namespace orrery
