// Model resolution: turns each <model file="..."> of a scene into a mesh, made once per source.
//
// A name resolves to (a) an existing model file, found where file_search.h looks (beside the
// file that names it, then each -I folder, then the current directory) and read by its content
// whatever its extension (.3d, OBJ and the formats students' generators write); else (b) a
// course name such as sphere_1_10_10.3d, tessellated from the parameters in the name; else it
// is an error at the model's line, listing every place looked. A <model primitive="..."> is
// tessellated from its attributes. Equal sources (the same file, or the same primitive and
// parameters) share one mesh, and each distinct name is resolved, and reported, once. Reads
// files; knows nothing of transforms, GL or the blob.
#pragma once

#include "ir/diagnostics.h"
#include "ir/mesh.h"
#include "ir/scene.h"
#include "resolve/file_search.h"
#include "tessellate/primitives.h"

#include "result.h"

#include <optional>
#include <string>
#include <vector>

namespace orrery {

struct ResolvedModels {
    std::vector<MeshSource> meshes;   // one per distinct source; primitives not yet tessellated
    std::vector<std::string> keys;    // what each mesh was made from, e.g. "sphere 1 10 10"
    std::vector<std::string> formats; // per mesh: how it was made ("Wavefront OBJ, ...")
    std::vector<int> model_mesh;      // per Scene::models entry; -1 where it failed
    std::vector<std::string> inputs;  // every file read, for dependency tracking
    std::vector<std::string> missing; // files looked for and not found (a watch waits for them)
};

// Parses a course model name written in `referencing_file`: "cone_1_2_4_3.3d" (any primitive
// and its parameters), "bezier_10.3d" (the one .patch file in the first of these folders that
// has any: the model's own folder, the folder above it, then each -I folder and the current
// directory) or "teapot_10.3d" (teapot.patch looked for the same way). Returns nothing when the
// name is not in the course convention at all, and an error when it is but its parameters are
// wrong.
Result<std::optional<PrimitiveSpec>> parse_course_model_name(const std::string& file_name,
                                                             const std::string& referencing_file,
                                                             const SearchPaths& search);

ResolvedModels resolve_models(const Scene& scene, const SearchPaths& search,
                              Diagnostics& diagnostics);

} // namespace orrery
