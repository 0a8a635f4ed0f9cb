#include "compile.h"

#include "cook/cook.h"
#include "flatten/camera_framing.h"
#include "flatten/flatten.h"
#include "resolve/model_resolver.h"
#include "xml/scene_reader.h"

namespace orrery {

CompileResult compile_scene(const std::string& scene_path, Diagnostics& diagnostics) {
    CompileResult result;
    result.inputs.push_back(scene_path);
    const Scene scene = read_scene_file(scene_path, diagnostics);
    if (diagnostics.has_errors()) return result;

    ResolvedModels models = resolve_models(scene, diagnostics);
    result.inputs.insert(result.inputs.end(), models.inputs.begin(), models.inputs.end());
    if (diagnostics.has_errors()) return result;

    CookedAppearance appearance = cook_appearance(scene, diagnostics);
    result.inputs.insert(result.inputs.end(), appearance.inputs.begin(), appearance.inputs.end());
    if (diagnostics.has_errors()) return result;

    CompiledScene& out = result.scene;
    out.source = scene_path;
    out.mesh_sources = models.keys;
    out.texture_sources = appearance.texture_sources;
    out.window = scene.window;
    out.flat = flatten_groups(scene.groups);
    out.lights = flatten_lights(scene.lights, out.flat);
    out.materials = std::move(appearance.materials);
    out.textures = std::move(appearance.textures);
    out.geometry = pack_geometry(models.meshes);

    std::vector<Bounds> bounds;
    for (const MeshRange& m : out.geometry.meshes)
        bounds.push_back(m.bounds);
    std::vector<FlatDraw> draws =
        make_draws(scene.models, out.flat, models.model_mesh, appearance.model_material);
    const SceneBounds world = scene_bounds(out.flat, draws, bounds);
    out.bounds = world.bounds;
    out.camera = frame_camera(scene.camera, world.bounds, world.valid);
    const Pipeline pipeline = scene.lights.empty() ? Pipeline::Wireframe : Pipeline::Lit;
    out.commands =
        build_command_list(std::move(draws), out.geometry.meshes, out.materials, pipeline);

    std::string error;
    result.blob = write_blob(out, error);
    if (result.blob.empty()) diagnostics.error(scene_path, 0, error);
    return result;
}

} // namespace orrery
