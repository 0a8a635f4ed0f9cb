// Fuzz target `image`: an image file's bytes decoded as the cook stage decodes a <texture>
// (cook_texture_from_memory: libpng's PNG, libjpeg-turbo's JPEG, stb_image's BMP and TGA, the
// size check, the mip chain).
#include "fuzz_input.h"

#include "cook/cook.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    // The harness's own bounds, not the compiler's: an image of more than 2^16 pixels (a 256²
    // texture) is legal up to 16384² but costs tens of milliseconds to decode and mip under the
    // sanitizers, and one that size reaches no decoder path a smaller one does not. The pixel
    // bound is checked from the header, before the decoders allocate.
    if (size > (size_t(1) << 24)) return 0;
    const orrery::Result<orrery::CookedTexture> texture =
        orrery::cook_texture_from_memory(data, size, uint64_t(1) << 16);
    if (texture && texture->levels.empty()) __builtin_trap();       // a texture has its levels
    if (!texture && texture.error().what.empty()) __builtin_trap(); // an error says what
    return 0;
}
