// JPEG through libjpeg-turbo: baseline and progressive, colour, grey and CMYK/YCCK, to RGBA8.
// CMYK is turned to RGB as stb_image did (Adobe's inverted CMYK: each channel times K).
#include "cook/image_decoders.h"

#include <csetjmp>
#include <cstdio> // jpeglib.h needs FILE and size_t declared first
#include <jpeglib.h>

#include <vector>

namespace orrery {
namespace {

// libjpeg's error manager, with where to longjmp and the message of the error that ended the
// decode.
struct JpegErrors {
    jpeg_error_mgr manager;
    std::jmp_buf jump;
    char message[JMSG_LENGTH_MAX] = {};
};

// libjpeg must not return from error_exit: the message is kept and the decode longjmps back
// to the setjmp of the step that called it.
[[noreturn]] void on_error(j_common_ptr cinfo) {
    auto* errors = reinterpret_cast<JpegErrors*>(cinfo->err);
    errors->manager.format_message(cinfo, errors->message);
    std::longjmp(errors->jump, 1);
}

// Corrupt entropy-coded data is a warning to libjpeg, which decodes on (as stb_image did).
void on_message(j_common_ptr, int) {}

// x·y/255, rounded (stb_image's stbi__blinn_8x8).
uint8_t times(unsigned x, unsigned y) {
    const unsigned t = x * y + 128;
    return static_cast<uint8_t>((t + (t >> 8)) >> 8);
}

// CMYK rows as libjpeg gives them (Adobe's, stored inverted) made RGBA in place.
void cmyk_to_rgba(std::vector<uint8_t>& rgba) {
    for (size_t i = 0; i + 3 < rgba.size(); i += 4) {
        const unsigned k = rgba[i + 3];
        rgba[i] = times(rgba[i], k);
        rgba[i + 1] = times(rgba[i + 1], k);
        rgba[i + 2] = times(rgba[i + 2], k);
        rgba[i + 3] = 255;
    }
}

// The steps below each run between a setjmp and libjpeg's longjmp. They call libjpeg only and
// create no C++ object (a longjmp would skip its destructor, and a compiler may keep such an
// object's locals in registers that the longjmp clobbers); every allocation happens between
// them, in decode_jpeg. Each returns false when libjpeg failed (JpegErrors::message).

bool read_header(jpeg_decompress_struct& cinfo, JpegErrors& errors, const uint8_t* bytes,
                 size_t size) {
    if (setjmp(errors.jump)) return false;
    jpeg_create_decompress(&cinfo);
    jpeg_mem_src(&cinfo, bytes, static_cast<unsigned long>(size));
    jpeg_read_header(&cinfo, TRUE);
    return true;
}

bool start_decompress(jpeg_decompress_struct& cinfo, JpegErrors& errors, bool cmyk) {
    if (setjmp(errors.jump)) return false;
    cinfo.out_color_space = cmyk ? JCS_CMYK : JCS_EXT_RGBA;
    cinfo.do_block_smoothing = FALSE; // a progressive JPEG's pixels are its baseline twin's
    jpeg_start_decompress(&cinfo);
    return true;
}

bool read_scanlines(jpeg_decompress_struct& cinfo, JpegErrors& errors, uint8_t* rgba) {
    if (setjmp(errors.jump)) return false;
    while (cinfo.output_scanline < cinfo.output_height) {
        JSAMPROW row = rgba + size_t(cinfo.output_scanline) * cinfo.output_width * 4;
        jpeg_read_scanlines(&cinfo, &row, 1);
    }
    return true;
}

// The decompressor with its error manager; destroyed whatever step it stopped at
// (jpeg_destroy_decompress frees what exists: nothing, if creating it failed).
struct JpegReader {
    jpeg_decompress_struct cinfo{};
    JpegErrors errors;
    JpegReader() {
        cinfo.err = jpeg_std_error(&errors.manager);
        errors.manager.error_exit = on_error;
        errors.manager.emit_message = on_message;
    }
    ~JpegReader() { jpeg_destroy_decompress(&cinfo); }
    JpegReader(const JpegReader&) = delete;
    JpegReader& operator=(const JpegReader&) = delete;
};

} // namespace

Result<MipLevel> decode_jpeg(const uint8_t* bytes, size_t size, uint64_t max_pixels) {
    JpegReader reader;
    jpeg_decompress_struct& cinfo = reader.cinfo;
    if (!read_header(cinfo, reader.errors, bytes, size)) return decode_error(reader.errors.message);
    if (Result<void> allowed = check_image_size(cinfo.image_width, cinfo.image_height, max_pixels);
        !allowed)
        return allowed.error();
    const bool cmyk = cinfo.jpeg_color_space == JCS_CMYK || cinfo.jpeg_color_space == JCS_YCCK;
    if (!start_decompress(cinfo, reader.errors, cmyk)) return decode_error(reader.errors.message);
    MipLevel image;
    image.width = cinfo.output_width;
    image.height = cinfo.output_height;
    image.rgba.resize(size_t(image.width) * image.height * 4);
    if (!read_scanlines(cinfo, reader.errors, image.rgba.data()))
        return decode_error(reader.errors.message);
    if (cmyk) cmyk_to_rgba(image.rgba);
    return image;
}

} // namespace orrery
