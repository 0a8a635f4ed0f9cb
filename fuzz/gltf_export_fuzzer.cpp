// Fuzz target `gltf_export`: a blob that verifies (seeded with the `blob` target's corpus)
// exported to glTF as `orrery export` does, into memory. The exporter reads only the verified
// BlobView, but more of it than anything else does: every mesh's vertices (quantised ones
// decoded), texture levels (S3TC ones decoded), the animation sampled at many times. An
// export either succeeds or says why; the bounds below keep a mutated period from asking for
// millions of keyframes, which the exporter refuses past 20 M but only after seconds.
#include "aligned_copy.h"
#include "fuzz_input.h"

#include "blob/blob.h"
#include "export/gltf_export.h"

#include <memory>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::unique_ptr<uint8_t, AlignedFree> copy = aligned_copy(data, size);
    const orrery::Result<orrery::BlobView> view = orrery::view_blob(copy.get(), size);
    if (!view) return 0;
    orrery::GltfExportOptions options;
    options.duration = 2.0;
    options.samples_per_segment = 4;
    for (orrery::GltfContainer container :
         {orrery::GltfContainer::Binary, orrery::GltfContainer::Separate}) {
        const orrery::Result<orrery::GltfExport> out =
            orrery::export_gltf(*view, options, container, "scene.bin");
        if (!out && out.error().what.empty()) __builtin_trap(); // an error says what is wrong
        if (out && out->json_or_glb.empty()) __builtin_trap();
    }
    return 0;
}
