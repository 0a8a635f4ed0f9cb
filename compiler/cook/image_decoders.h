// The image decoders behind decode_image (cook.h), one per library: PNG through libpng, JPEG
// through libjpeg-turbo (both fuzzed upstream), BMP and TGA through stb_image, which is built
// for those two formats only. Each gives RGBA8 with its rows top first, as the file stores
// them, and checks the size its header states (check_image_size) before it allocates a pixel.
// A library's own error (libpng's and libjpeg's longjmp) ends as an Error, never as exit() or
// a crash. Internal to cook/: nothing outside it decodes with these directly.
#pragma once

#include "cook/cook.h"
#include "result.h"

#include <cstddef>
#include <cstdint>

namespace orrery {

// An Error when a width×height image has no pixel, is more than kMaxImageSize a side
// (ir/limits.h) or has more than `max_pixels`: what every decoder checks from the header alone.
Result<void> check_image_size(uint64_t width, uint64_t height, uint64_t max_pixels);

// "cannot decode the image: REASON", the one form of a decoder's refusal.
Error decode_error(const std::string& reason);

Result<MipLevel> decode_png(const uint8_t* bytes, size_t size, uint64_t max_pixels);
Result<MipLevel> decode_jpeg(const uint8_t* bytes, size_t size, uint64_t max_pixels);
Result<MipLevel> decode_bmp_tga(const uint8_t* bytes, size_t size, uint64_t max_pixels);

} // namespace orrery
