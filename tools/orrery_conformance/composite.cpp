// The images people look at: differences, side-by-side triptychs and the contact sheet.
#include "conformance.h"

#include <algorithm>
#include <cstdlib>

namespace orrery::conformance {
namespace {

constexpr int kGap = 4;
constexpr uint8_t kBackground = 40;

Image blank(int width, int height) {
    Image image;
    image.width = width;
    image.height = height;
    image.rgba.resize(size_t(width) * height * 4);
    for (size_t i = 0; i < image.rgba.size(); i += 4) {
        image.rgba[i] = image.rgba[i + 1] = image.rgba[i + 2] = kBackground;
        image.rgba[i + 3] = 255;
    }
    return image;
}

// Copies `source` into `target` with its top-left corner at (x, y), made opaque.
void paste(Image& target, const Image& source, int x, int y) {
    for (int sy = 0; sy < source.height; ++sy) {
        const int ty = y + sy;
        if (ty < 0 || ty >= target.height) continue;
        for (int sx = 0; sx < source.width; ++sx) {
            const int tx = x + sx;
            if (tx < 0 || tx >= target.width) continue;
            uint8_t* out = &target.rgba[(size_t(ty) * target.width + tx) * 4];
            std::copy_n(source.pixel(sx, sy), 3, out);
            out[3] = 255;
        }
    }
}

} // namespace

Image difference_image(const Image& a, const Image& b) {
    Image out = blank(std::min(a.width, b.width), std::min(a.height, b.height));
    for (int y = 0; y < out.height; ++y) {
        for (int x = 0; x < out.width; ++x) {
            uint8_t* p = &out.rgba[(size_t(y) * out.width + x) * 4];
            for (int c = 0; c < 3; ++c)
                p[c] = static_cast<uint8_t>(
                    std::min(255, 2 * std::abs(int(a.pixel(x, y)[c]) - int(b.pixel(x, y)[c]))));
        }
    }
    return out;
}

Image side_by_side(const Image& reference, const Image& ours) {
    const Image diff = difference_image(reference, ours);
    const int width = reference.width + ours.width + diff.width + 2 * kGap;
    const int height = std::max({reference.height, ours.height, diff.height});
    Image out = blank(width, height);
    paste(out, reference, 0, 0);
    paste(out, ours, reference.width + kGap, 0);
    paste(out, diff, reference.width + ours.width + 2 * kGap, 0);
    return out;
}

Image downscale(const Image& image, int factor) {
    if (factor <= 1) return image;
    Image out = blank(std::max(1, image.width / factor), std::max(1, image.height / factor));
    for (int y = 0; y < out.height; ++y) {
        for (int x = 0; x < out.width; ++x) {
            int sum[4] = {0, 0, 0, 0}, n = 0;
            for (int sy = y * factor; sy < std::min(image.height, (y + 1) * factor); ++sy) {
                for (int sx = x * factor; sx < std::min(image.width, (x + 1) * factor); ++sx) {
                    for (int c = 0; c < 4; ++c)
                        sum[c] += image.pixel(sx, sy)[c];
                    ++n;
                }
            }
            uint8_t* p = &out.rgba[(size_t(y) * out.width + x) * 4];
            for (int c = 0; c < 4 && n > 0; ++c)
                p[c] = static_cast<uint8_t>((sum[c] + n / 2) / n);
        }
    }
    return out;
}

Image contact_sheet(const std::vector<Image>& images, int columns) {
    if (images.empty() || columns <= 0) return blank(1, 1);
    int cell_w = 1, cell_h = 1;
    for (const Image& i : images) {
        cell_w = std::max(cell_w, i.width);
        cell_h = std::max(cell_h, i.height);
    }
    const int cols = std::min(columns, int(images.size()));
    const int rows = (int(images.size()) + columns - 1) / columns;
    Image out = blank(cols * cell_w + (cols + 1) * kGap, rows * cell_h + (rows + 1) * kGap);
    for (size_t i = 0; i < images.size(); ++i) {
        const int col = int(i) % columns, row = int(i) / columns;
        paste(out, images[i], kGap + col * (cell_w + kGap), kGap + row * (cell_h + kGap));
    }
    return out;
}

} // namespace orrery::conformance
