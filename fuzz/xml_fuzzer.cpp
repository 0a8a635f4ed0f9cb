// Fuzz target `xml`: scene text of either dialect (<world>, <scene>) through the front-end to
// the IR, then through the stages after it that need no files: flattening, lights and the
// animated matrices at a few times. Models are not resolved (that reads files and
// tessellates), so no mesh is made here.
#include "fuzz_input.h"

#include "flatten/flatten.h"
#include "xml/scene_reader.h"

#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    // A folder that does not exist: <group file="..."> names relative to it are not found.
    const std::string path = "/nonexistent-orrery-fuzz/scene.xml";
    for (int pass = 0; pass < 2; ++pass) {
        orrery::ReadOptions options;
        // The second pass reads with the statements' rules, so --strict is reached too.
        options.strict = pass == 1;
        orrery::Diagnostics diagnostics;
        const orrery::Scene scene = orrery::read_scene_text(text, path, diagnostics, options);
        (void)diagnostics.to_string();
        if (diagnostics.has_errors()) continue;
        const orrery::FlatScene flat = orrery::flatten_groups(scene.groups);
        (void)orrery::flatten_lights(scene.lights, flat);
        std::vector<glm::mat4> worlds;
        worlds.reserve(flat.nodes.size());
        for (double time : {0.0, 1.5, 1e6}) {
            worlds.clear();
            for (const orrery::FlatNode& node : flat.nodes)
                worlds.push_back(orrery::evaluate_node(node, worlds, time));
        }
    }
    return 0;
}
