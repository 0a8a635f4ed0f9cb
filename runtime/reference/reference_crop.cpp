// Where the 512×512 client area sits inside a window capture.
#include "reference/reference_crop.h"

#include <algorithm>

namespace orrery::conformance {
namespace {

// The title bar is about 30 rows; the frame around the other three sides is 1 px, sometimes
// 2 with a transparent shadow column. Scanning stops at these depths whatever the pixels say,
// so that a light scene cannot eat into its own picture.
constexpr int kMaxTitleRows = 64;
constexpr int kMaxTopEdgeRows = 4;
constexpr int kMaxBorder = 4;

bool is_light(const uint8_t* p) {
    return p[3] >= 128 && p[0] > 200 && p[1] > 200 && p[2] > 200;
}

// The frame: transparent (outside the window), or an even grey no darker than 30 (the black
// client area is darker, the coloured axes are not grey).
bool is_frame(const uint8_t* p) {
    if (p[3] < 128) return true;
    const int lo = std::min({p[0], p[1], p[2]}), hi = std::max({p[0], p[1], p[2]});
    return lo >= 30 && hi - lo <= 16;
}

template <typename Test> double row_fraction(const Image& image, int y, int x0, int x1, Test test) {
    if (x1 <= x0) return 0.0;
    int n = 0;
    for (int x = x0; x < x1; ++x)
        n += test(image.pixel(x, y)) ? 1 : 0;
    return double(n) / (x1 - x0);
}

template <typename Test>
double column_fraction(const Image& image, int x, int y0, int y1, Test test) {
    if (y1 <= y0) return 0.0;
    int n = 0;
    for (int y = y0; y < y1; ++y)
        n += test(image.pixel(x, y)) ? 1 : 0;
    return double(n) / (y1 - y0);
}

} // namespace

Rect find_client_area(const Image& capture) {
    const int w = capture.width, h = capture.height;
    if (w <= 0 || h <= 0) return {};

    // Top: an optional dark edge line, then the light title bar (its text and icons are dark,
    // so "mostly" is half the row).
    int top = 0;
    for (int y = 0; y < std::min(kMaxTopEdgeRows, h); ++y) {
        if (row_fraction(capture, y, 0, w, is_light) > 0.5) {
            top = y;
            while (top < std::min(kMaxTitleRows, h) &&
                   row_fraction(capture, top, 0, w, is_light) > 0.5)
                ++top;
            break;
        }
    }

    // Left and right over the rows below the title; bottom over the columns left between.
    constexpr double kMostly = 0.75;
    int left = 0, right = w;
    while (left < std::min(kMaxBorder, w) &&
           column_fraction(capture, left, top, h, is_frame) >= kMostly)
        ++left;
    while (right > std::max(left, w - kMaxBorder) &&
           column_fraction(capture, right - 1, top, h, is_frame) >= kMostly)
        --right;
    int bottom = h;
    while (bottom > std::max(top, h - kMaxBorder) &&
           row_fraction(capture, bottom - 1, left, right, is_frame) >= kMostly)
        --bottom;
    return {left, top, right - left, bottom - top};
}

Image crop(const Image& image, const Rect& rect) {
    Image out;
    const int x0 = std::clamp(rect.x, 0, image.width), y0 = std::clamp(rect.y, 0, image.height);
    const int x1 = std::clamp(rect.x + rect.width, x0, image.width);
    const int y1 = std::clamp(rect.y + rect.height, y0, image.height);
    out.width = x1 - x0;
    out.height = y1 - y0;
    out.rgba.resize(size_t(out.width) * out.height * 4);
    for (int y = 0; y < out.height; ++y)
        std::copy_n(image.pixel(x0, y0 + y), size_t(out.width) * 4,
                    &out.rgba[size_t(y) * out.width * 4]);
    return out;
}

} // namespace orrery::conformance
