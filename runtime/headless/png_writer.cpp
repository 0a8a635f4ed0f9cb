// The runtime encodes PNGs (screenshots, `orrery render`) through libpng but never decodes an
// image. The encoding is deterministic: the same pixels give the same bytes (no time chunk,
// libpng's fixed filter and zlib settings).
#include "headless/headless.h"

#include <png.h>

#include <cstdio>
#include <filesystem>
#include <vector>

namespace orrery {
namespace {

// What libpng's callbacks write to; `failed` once a write fails.
struct PngOutput {
    std::FILE* file = nullptr;
    bool failed = false;
};

void write_bytes(png_structp png, png_bytep data, size_t size) {
    auto* out = static_cast<PngOutput*>(png_get_io_ptr(png));
    if (std::fwrite(data, 1, size, out->file) != size) out->failed = true;
}

void flush_bytes(png_structp) {}

// libpng must not return from its error callback: the encode longjmps back to encode_rows'.
[[noreturn]] void on_error(png_structp png, png_const_charp) {
    png_longjmp(png, 1);
}
void on_warning(png_structp, png_const_charp) {}

// The encode between libpng's setjmp and its longjmp: no object with a destructor lives in
// this frame; `rows` is the caller's. False when libpng failed.
bool encode_rows(png_structp png, png_infop info, const Image& image,
                 std::vector<png_bytep>& rows) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_set_IHDR(png, info, png_uint_32(image.width), png_uint_32(image.height), 8,
                 PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    rows.resize(size_t(image.height));
    for (int y = 0; y < image.height; ++y)
        rows[size_t(y)] = const_cast<png_bytep>(image.rgba.data() + size_t(y) * image.width * 4);
    png_write_image(png, rows.data());
    png_write_end(png, nullptr);
    return true;
}

// `image` as a PNG file at `path`; false when it cannot be written.
bool write_png_file(const std::string& path, const Image& image) {
    if (image.width < 1 || image.height < 1 ||
        image.rgba.size() != size_t(image.width) * image.height * 4)
        return false;
    PngOutput out{std::fopen(path.c_str(), "wb")};
    if (!out.file) return false;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, on_error, on_warning);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    std::vector<png_bytep> rows;
    bool written = false;
    if (info) {
        png_set_write_fn(png, &out, write_bytes, flush_bytes);
        written = encode_rows(png, info, image, rows);
    }
    png_destroy_write_struct(&png, &info);
    const bool closed = std::fclose(out.file) == 0;
    return written && !out.failed && closed;
}

} // namespace

Result<void> write_png(const std::string& path, const Image& image) {
    // Encode beside the target and rename, so a failed write leaves no partial image.
    const std::string temp = path + ".tmp";
    if (!write_png_file(temp, image)) {
        std::remove(temp.c_str());
        return Error{"cannot write the PNG"};
    }
    std::error_code ec;
    std::filesystem::rename(temp, path, ec);
    if (ec) {
        std::remove(temp.c_str());
        return Error{"cannot write the PNG: " + ec.message()};
    }
    return {};
}

} // namespace orrery
