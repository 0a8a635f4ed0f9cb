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
// to decode_scanlines' setjmp.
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

// The decode between libjpeg's setjmp and its longjmp: no object with a destructor lives in
// this frame, so a longjmp out of libjpeg skips none; `image` and `status` are the caller's.
// 0: decoded; 1: libjpeg failed (JpegErrors::message); 2: the header's size is refused.
int decode_scanlines(jpeg_decompress_struct& cinfo, JpegErrors& errors, const uint8_t* bytes,
                     size_t size, uint64_t max_pixels, MipLevel& image, Result<void>& status) {
    if (setjmp(errors.jump)) return 1;
    jpeg_create_decompress(&cinfo);
    jpeg_mem_src(&cinfo, bytes, static_cast<unsigned long>(size));
    jpeg_read_header(&cinfo, TRUE);
    status = check_image_size(cinfo.image_width, cinfo.image_height, max_pixels);
    if (!status) return 2;
    const bool cmyk = cinfo.jpeg_color_space == JCS_CMYK || cinfo.jpeg_color_space == JCS_YCCK;
    cinfo.out_color_space = cmyk ? JCS_CMYK : JCS_EXT_RGBA;
    cinfo.do_block_smoothing = FALSE; // a progressive JPEG's pixels are its baseline twin's
    jpeg_start_decompress(&cinfo);
    image.width = cinfo.output_width;
    image.height = cinfo.output_height;
    image.rgba.resize(size_t(image.width) * image.height * 4);
    while (cinfo.output_scanline < cinfo.output_height) {
        JSAMPROW row = image.rgba.data() + size_t(cinfo.output_scanline) * image.width * 4;
        jpeg_read_scanlines(&cinfo, &row, 1);
    }
    if (cmyk) cmyk_to_rgba(image.rgba);
    return 0;
}

} // namespace

Result<MipLevel> decode_jpeg(const uint8_t* bytes, size_t size, uint64_t max_pixels) {
    jpeg_decompress_struct cinfo{};
    JpegErrors errors;
    cinfo.err = jpeg_std_error(&errors.manager);
    errors.manager.error_exit = on_error;
    errors.manager.emit_message = on_message;
    MipLevel image;
    Result<void> status;
    const int outcome = decode_scanlines(cinfo, errors, bytes, size, max_pixels, image, status);
    jpeg_destroy_decompress(&cinfo);
    if (outcome == 1) return decode_error(errors.message);
    if (outcome == 2) return status.error();
    return image;
}

} // namespace orrery
