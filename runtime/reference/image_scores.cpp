// The scores: line F1 within a pixel tolerance, and 8×8 block error against an all-black frame.
#include "reference/image_scores.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace orrery::conformance {
namespace {

// The pixels of `mask` (restricted to width × height) grown by a disk of `radius`.
std::vector<uint8_t> grow(const Mask& mask, int width, int height, int radius) {
    std::vector<std::pair<int, int>> disk;
    for (int dy = -radius; dy <= radius; ++dy)
        for (int dx = -radius; dx <= radius; ++dx)
            if (dx * dx + dy * dy <= radius * radius) disk.emplace_back(dx, dy);
    std::vector<uint8_t> out(size_t(width) * height, 0);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            if (!mask.at(x, y)) continue;
            for (const auto& [dx, dy] : disk) {
                const int nx = x + dx, ny = y + dy;
                if (nx >= 0 && ny >= 0 && nx < width && ny < height)
                    out[size_t(ny) * width + nx] = 1;
            }
        }
    }
    return out;
}

// How many pixels of `mask` inside width × height fall on `near`, and how many there are.
std::pair<size_t, size_t> matched(const Mask& mask, const std::vector<uint8_t>& near, int width,
                                  int height) {
    size_t hit = 0, total = 0;
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            if (!mask.at(x, y)) continue;
            ++total;
            hit += near[size_t(y) * width + x];
        }
    }
    return {hit, total};
}

} // namespace

bool is_geometry_pixel(const uint8_t* p) {
    const int lo = std::min({p[0], p[1], p[2]}), hi = std::max({p[0], p[1], p[2]});
    return lo > 90 && hi - lo < 60;
}

bool is_axis_pixel(const uint8_t* p) {
    for (int c = 0; c < 3; ++c)
        if (p[c] > 90 && p[(c + 1) % 3] < 80 && p[(c + 2) % 3] < 80) return true;
    return false;
}

bool is_silhouette_pixel(const uint8_t* p) {
    return (p[0] > 24 || p[1] > 24 || p[2] > 24) && !is_axis_pixel(p);
}

Mask make_mask(const Image& image, PixelClass which) {
    Mask mask;
    mask.width = image.width;
    mask.height = image.height;
    mask.on.resize(size_t(image.width) * image.height);
    bool (*test)(const uint8_t*) = which == PixelClass::Geometry ? is_geometry_pixel
                                   : which == PixelClass::Axes   ? is_axis_pixel
                                                                 : is_silhouette_pixel;
    for (size_t i = 0; i < mask.on.size(); ++i)
        mask.on[i] = test(&image.rgba[i * 4]) ? 1 : 0;
    return mask;
}

LineScore line_f1(const Mask& ours, const Mask& reference, int tolerance) {
    const int w = std::min(ours.width, reference.width);
    const int h = std::min(ours.height, reference.height);
    LineScore s;
    if (w <= 0 || h <= 0) return s;
    const auto [our_hit, our_total] = matched(ours, grow(reference, w, h, tolerance), w, h);
    const auto [ref_hit, ref_total] = matched(reference, grow(ours, w, h, tolerance), w, h);
    if (our_total == 0 && ref_total == 0) return {1.0, 1.0, 1.0};
    s.precision = our_total ? double(our_hit) / our_total : 0.0;
    s.recall = ref_total ? double(ref_hit) / ref_total : 0.0;
    s.f1 = s.precision + s.recall > 0.0 ? 2.0 * s.precision * s.recall / (s.precision + s.recall)
                                        : 0.0;
    return s;
}

BlockScore block_score(const Image& ours, const Image& reference, int block) {
    const int w = std::min(ours.width, reference.width);
    const int h = std::min(ours.height, reference.height);
    BlockScore s;
    if (w <= 0 || h <= 0 || block <= 0) return s;
    double sum = 0.0, black_sum = 0.0;
    size_t samples = 0;
    for (int by = 0; by < h; by += block) {
        for (int bx = 0; bx < w; bx += block) {
            const int x1 = std::min(bx + block, w), y1 = std::min(by + block, h);
            const double n = double(x1 - bx) * (y1 - by);
            for (int c = 0; c < 3; ++c) {
                double a = 0.0, b = 0.0;
                for (int y = by; y < y1; ++y) {
                    for (int x = bx; x < x1; ++x) {
                        a += ours.pixel(x, y)[c];
                        b += reference.pixel(x, y)[c];
                    }
                }
                sum += std::abs(a - b) / n;
                black_sum += b / n;
                ++samples;
            }
        }
    }
    s.error = sum / samples;
    s.black_error = black_sum / samples;
    if (s.black_error > 0.0)
        s.score = std::max(0.0, 1.0 - s.error / s.black_error);
    else
        s.score = s.error == 0.0 ? 1.0 : 0.0;
    return s;
}

} // namespace orrery::conformance
