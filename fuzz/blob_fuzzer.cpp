// Fuzz target `blob`: bytes through view_blob (the FlatBuffers Verifier and every check after
// it); a blob that verifies is then described as `orrery info` does, as text and as JSON, and
// its animated nodes evaluated at a few times. No GL.
#include "aligned_copy.h"
#include "fuzz_input.h"

#include "anim/node_animator.h"
#include "blob/blob.h"
#include "info/blob_info.h"

#include <memory>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::unique_ptr<uint8_t, AlignedFree> copy = aligned_copy(data, size);
    const orrery::Result<orrery::BlobView> view = orrery::view_blob(copy.get(), size);
    if (!view) {
        if (view.error().what.empty()) __builtin_trap(); // a refusal says why
        return 0;
    }
    (void)orrery::describe_blob_text(*view->scene, size);
    (void)orrery::describe_blob_json(*view->scene, size);
    orrery::NodeAnimator animator(*view->scene);
    for (double time : {0.0, 1.5, 1e6})
        animator.evaluate(time);
    return 0;
}
