// Per primitive: how well the order orreryc emits uses the GPU's vertex cache, next to what
// meshopt_optimizeVertexCache (and meshopt_optimizeVertexFetch) make of the same mesh.
//
//   build/bin/orrery_geometry_quality [FILE.patch]
//
// With a Bezier patch file (docs/BENCHMARKS.md uses the course's teapot) its tessellations at
// 4, 16 and 64 are rows too; without one the table has the built-in primitives only.
// ACMR: vertices transformed per triangle with a FIFO cache of 16 (meshopt_analyzeVertexCache);
// overfetch: vertex bytes read per vertex byte (meshopt_analyzeVertexFetch). bench/dense_geometry
// prints this table beside its timings; tests/geometry_test.cpp asserts the 5% bound.
#include "tessellate/primitives.h"
#include "tessellate/vertex_cache.h"

#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

int main(int argc, char** argv) {
    const std::string patch = argc > 1 ? argv[1] : "";
    std::vector<std::string> specs = {
        "plane 2 16",        "plane 2 1024",        "box 2 16",          "box 2 256",
        "sphere 1 10 10",    "sphere 1 64 32",      "sphere 1 256 256",  "sphere 1 1024 1024",
        "cone 1 2 16 4",     "cone 1 2 256 256",    "torus 2 0.5 16 12", "torus 2 0.5 512 256",
        "cylinder 1 2 16 4", "cylinder 1 2 256 64", "ring 0.5 1 64",     "disc 1 64"};
    for (const char* t : {"4", "16", "64"})
        if (!patch.empty()) specs.push_back("patch " + patch + " " + t);

    std::printf("%-28s %9s %8s %8s %7s %9s %9s\n", "primitive", "triangles", "ACMR", "meshopt",
                "ratio", "overfetch", "meshopt");
    int worst = 0;
    for (const std::string& text : specs) {
        std::istringstream in(text);
        std::string name, word;
        std::vector<std::string> args;
        in >> name;
        while (in >> word)
            args.push_back(word);
        const orrery::Result<orrery::PrimitiveSpec> spec = orrery::parse_primitive(name, args);
        if (!spec) {
            std::printf("%-28s skipped: %s\n", text.c_str(), spec.error().what.c_str());
            continue;
        }
        const orrery::Mesh emitted = orrery::tessellate(*spec);
        orrery::Mesh optimized = emitted;
        orrery::optimize_vertex_order(optimized);
        const float acmr = orrery::vertex_cache_acmr(emitted);
        const float best = orrery::vertex_cache_acmr(optimized);
        const bool over = acmr > 1.05f * best;
        worst += over;
        // The patch file by its name alone: the path is the reader's own.
        std::string label = name;
        for (const std::string& arg : args)
            label += " " + arg.substr(arg.find_last_of('/') + 1);
        std::printf("%-28s %9zu %8.4f %8.4f %7.3f %9.4f %9.4f%s\n", label.c_str(),
                    emitted.indices.size() / 3, acmr, best, acmr / best,
                    orrery::vertex_fetch_overfetch(emitted),
                    orrery::vertex_fetch_overfetch(optimized), over ? "  over 5%" : "");
    }
    return worst == 0 ? 0 : 1;
}
