#include "compile.h"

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

    CompiledScene& out = result.scene;
    out.window = scene.window;
    out.nodes = flatten_groups(scene.groups);
    out.materials = {Material{}}; // the statement's default material until <color> is read
    out.geometry = pack_geometry(models.meshes);

    std::vector<Bounds> bounds;
    for (const MeshRange& m : out.geometry.meshes)
        bounds.push_back(m.bounds);
    std::vector<FlatDraw> draws = make_draws(scene.models, models.model_mesh);
    const SceneBounds world = scene_bounds(out.nodes, draws, bounds);
    out.bounds = world.bounds;
    out.camera = frame_camera(scene.camera, world.bounds, world.valid);
    out.commands = build_command_list(std::move(draws), out.geometry.meshes, out.materials);

    std::string error;
    result.blob = write_blob(out, error);
    if (result.blob.empty()) diagnostics.error(scene_path, 0, error);
    return result;
}

} // namespace orrery
