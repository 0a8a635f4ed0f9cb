// PNG through libpng: every colour type and bit depth (palettes, grey, grey + alpha, 16-bit,
// a tRNS colour key, Adam7 interlacing) expanded to 8-bit RGBA as stb_image did: 16-bit
// samples keep their high byte, low bit depths scale to 0..255, no gamma is applied.
#include "cook/image_decoders.h"
#include "ir/limits.h"

#include <png.h>

#include <cstdio>
#include <cstring>
#include <vector>

namespace orrery {
namespace {

// What libpng's callbacks share with the decoder: the bytes, how far they are read, and the
// message of the error that ended the decode.
struct PngInput {
    const uint8_t* bytes = nullptr;
    size_t size = 0;
    size_t at = 0;
    char message[200] = {};
};

void read_bytes(png_structp png, png_bytep out, size_t count) {
    auto* in = static_cast<PngInput*>(png_get_io_ptr(png));
    if (count > in->size - in->at) png_error(png, "the file ends early");
    std::memcpy(out, in->bytes + in->at, count);
    in->at += count;
}

// libpng must not return from its error callback: the message is kept and the decode
// longjmps back to the setjmp of the step that called it.
[[noreturn]] void on_error(png_structp png, png_const_charp message) {
    auto* in = static_cast<PngInput*>(png_get_error_ptr(png));
    std::snprintf(in->message, sizeof in->message, "%s", message);
    png_longjmp(png, 1);
}

void on_warning(png_structp, png_const_charp) {} // a benign problem: the image still decodes

// The transforms that give RGBA8 from any PNG (libpng applies them as it reads rows).
void ask_for_rgba8(png_structp png, png_infop info) {
    png_set_expand(png); // palette to RGB, grey below 8 bits to 8, tRNS to alpha
    png_set_strip_16(png);
    png_set_gray_to_rgb(png);
    png_set_add_alpha(png, 0xFF, PNG_FILLER_AFTER); // only where no alpha came from the file
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
}

// The steps below each run between a setjmp and libpng's longjmp. They call libpng only and
// create no C++ object (a longjmp would skip its destructor, and a compiler may keep such an
// object's locals in registers that the longjmp clobbers); every allocation happens between
// them, in decode_png. Each returns false when libpng failed (PngInput::message).

bool read_header(png_structp png, png_infop info, png_uint_32& width, png_uint_32& height) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_read_info(png, info);
    width = png_get_image_width(png, info);
    height = png_get_image_height(png, info);
    ask_for_rgba8(png, info);
    if (png_get_rowbytes(png, info) != size_t(width) * 4) png_error(png, "not 4 bytes a pixel");
    return true;
}

bool read_pixels(png_structp png, png_bytep* rows) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_read_image(png, rows);
    return true;
}

// libpng's read and info structs, destroyed together.
struct PngReader {
    png_structp png = nullptr;
    png_infop info = nullptr;
    ~PngReader() { png_destroy_read_struct(&png, info ? &info : nullptr, nullptr); }
};

} // namespace

Result<MipLevel> decode_png(const uint8_t* bytes, size_t size, uint64_t max_pixels) {
    PngInput in{bytes, size};
    PngReader reader;
    reader.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &in, on_error, on_warning);
    if (!reader.png) return decode_error("out of memory");
    reader.info = png_create_info_struct(reader.png);
    if (!reader.info) return decode_error("out of memory");
    png_set_read_fn(reader.png, &in, read_bytes);
    png_uint_32 width = 0, height = 0;
    if (!read_header(reader.png, reader.info, width, height)) return decode_error(in.message);
    if (Result<void> allowed = check_image_size(width, height, max_pixels); !allowed)
        return allowed.error();
    MipLevel image;
    image.width = width;
    image.height = height;
    image.rgba.resize(size_t(width) * height * 4);
    std::vector<png_bytep> rows(height);
    for (png_uint_32 y = 0; y < height; ++y)
        rows[y] = image.rgba.data() + size_t(y) * width * 4;
    if (!read_pixels(reader.png, rows.data())) return decode_error(in.message);
    return image;
}

} // namespace orrery
