// The reference overlay's image and score. PNGs are read through libpng's simplified API, which
// converts any PNG (palette, grey, 16-bit) to RGBA8 and reports failures without a longjmp.
#include "reference/reference_overlay.h"

#include "reference/image_scores.h"
#include "reference/reference_crop.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace orrery {

std::optional<OverlayMode> overlay_mode(const std::string& name) {
    for (const OverlayMode mode :
         {OverlayMode::Blend, OverlayMode::Difference, OverlayMode::Flicker})
        if (name == overlay_mode_name(mode)) return mode;
    return std::nullopt;
}

namespace {

Result<Image> decode_png(const std::string& path) {
    png_image png{};
    png.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&png, path.c_str()))
        return Error{std::string("cannot read the reference: ") + png.message};
    png.format = PNG_FORMAT_RGBA;
    Image image;
    image.width = int(png.width);
    image.height = int(png.height);
    image.rgba.resize(PNG_IMAGE_SIZE(png));
    if (!png_image_finish_read(&png, nullptr, image.rgba.data(), 0, nullptr)) {
        const std::string why = png.message;
        png_image_free(&png);
        return Error{"cannot decode the reference: " + why};
    }
    return image;
}

} // namespace

Result<Image> read_reference(const std::string& path, int width, int height) {
    Result<Image> decoded = decode_png(path);
    if (!decoded) return decoded.error();
    const Image cropped = conformance::crop(*decoded, conformance::find_client_area(*decoded));
    if (cropped.width != width || cropped.height != height)
        return Error{"the reference is " + std::to_string(cropped.width) + "x" +
                     std::to_string(cropped.height) + " (its client area), the frame " +
                     std::to_string(width) + "x" + std::to_string(height) +
                     ": render at the reference's size (--size)"};
    return cropped;
}

Image overlay_image(const Image& frame, const Image& reference, OverlayMode mode, double opacity) {
    Image out = frame;
    for (size_t i = 0; i < out.rgba.size(); i += 4) {
        for (size_t c = 0; c < 3; ++c) {
            const int f = frame.rgba[i + c], r = reference.rgba[i + c];
            if (mode == OverlayMode::Flicker) out.rgba[i + c] = uint8_t(r);
            if (mode == OverlayMode::Difference)
                out.rgba[i + c] = uint8_t(std::min(255, std::abs(f - r) * 2));
            if (mode == OverlayMode::Blend)
                out.rgba[i + c] = uint8_t(std::lround(f + (r - f) * opacity));
        }
        out.rgba[i + 3] = 255;
    }
    return out;
}

double reference_score(const Image& frame, const Image& reference, bool wireframe) {
    using namespace conformance;
    if (!wireframe) return block_score(frame, reference).score;
    return line_f1(make_mask(frame, PixelClass::Geometry),
                   make_mask(reference, PixelClass::Geometry))
        .f1;
}

bool is_wireframe_scene(const fb::Scene& scene) {
    if (const auto* batches = scene.batches())
        for (const fb::Batch* b : *batches)
            if (b->pipeline() != fb::Pipeline::Wireframe) return false;
    return true;
}

} // namespace orrery
