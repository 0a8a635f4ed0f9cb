// Fuzz target `image`: an image file's bytes decoded as the cook stage decodes a <texture>
// (cook_texture_from_memory: stb_image's JPEG, PNG, BMP and TGA, the size check, the mip
// chain).
#include "fuzz_input.h"

#include "cook/cook.h"
#include "cook/stb_image_guard.h"

#include <stb_image.h>

#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    // The harness's own bound, not the compiler's: an image of more than 2^16 pixels (a 256²
    // texture) is legal up to 16384² but costs tens of milliseconds to decode and mip under the
    // sanitizers (a first 10-minute run with a 2^22 bound made 33 inputs a second), and one
    // that size reaches no decoder path a smaller one does not.
    if (size > (size_t(1) << 24)) return 0;
    const char* reason = nullptr;
    int width = 0, height = 0, channels = 0;
    if (orrery::stb_image_can_read(data, size, reason) && // else stbi_info would overrun too
        stbi_info_from_memory(data, static_cast<int>(size), &width, &height, &channels) &&
        uint64_t(width) * uint64_t(height) > (uint64_t(1) << 16))
        return 0;
    std::string error;
    const orrery::CookedTexture texture = orrery::cook_texture_from_memory(data, size, error);
    if (texture.levels.empty() == error.empty()) __builtin_trap(); // one or the other
    return 0;
}
