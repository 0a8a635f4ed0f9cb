// Fuzz target `patch`: .patch text through parse_patch_file, then tessellate_patches (and the
// plan made before it) at tessellations 1 and 3, small enough to stay fast.
#include "fuzz_input.h"

#include "tessellate/bezier_patch.h"

#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    const orrery::Result<orrery::PatchSet> set = orrery::parse_patch_file(text);
    if (!set) return 0;
    for (int tessellation : {1, 3}) {
        const orrery::PatchPlan plan = orrery::plan_patches(*set, tessellation);
        const orrery::Mesh mesh = orrery::tessellate_patches(*set, tessellation);
        // The plan is what the blob's arrays are sized by: it must match the mesh.
        if (plan.vertex_count != mesh.vertices.size()) __builtin_trap();
        if (orrery::patch_triangle_count(*set, tessellation) * 3 != mesh.indices.size())
            __builtin_trap();
    }
    return 0;
}
