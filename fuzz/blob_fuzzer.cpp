// Fuzz target `blob`: bytes through view_blob (the FlatBuffers Verifier and every check after
// it); a blob that verifies is then described as `orrery info` does, as text and as JSON, and
// its animated nodes evaluated at a few times. No GL.
#include "fuzz_input.h"

#include "anim/node_animator.h"
#include "blob/blob.h"
#include "info/blob_info.h"

#include <cstring>
#include <memory>
#include <new>
#include <string>

namespace {

struct AlignedFree {
    void operator()(uint8_t* p) const { ::operator delete(p, std::align_val_t(64)); }
};

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    // A mapping is page aligned and the sections are 64-byte aligned from the start of the
    // file: verify a copy that starts on a 64-byte boundary, exactly `size` bytes long so that
    // AddressSanitizer sees any read past the end.
    std::unique_ptr<uint8_t, AlignedFree> copy(
        static_cast<uint8_t*>(::operator new(size ? size : 1, std::align_val_t(64))));
    if (size) std::memcpy(copy.get(), data, size);
    std::string error;
    const std::optional<orrery::BlobView> view = orrery::view_blob(copy.get(), size, error);
    if (!view) {
        if (error.empty()) __builtin_trap(); // a refusal says why
        return 0;
    }
    (void)orrery::describe_blob_text(*view->scene, size);
    (void)orrery::describe_blob_json(*view->scene, size);
    orrery::NodeAnimator animator(*view->scene);
    for (double time : {0.0, 1.5, 1e6})
        animator.evaluate(time);
    return 0;
}
