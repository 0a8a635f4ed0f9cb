// The conformance scores of a frame against a reference screenshot: shared by the conformance
// tool and `orrery render|view --reference`, so that both print the same numbers.
#pragma once

#include "headless/headless.h"

#include <cstdint>
#include <vector>

namespace orrery::conformance {

// One bit per pixel.
struct Mask {
    int width = 0, height = 0;
    std::vector<uint8_t> on;
    bool at(int x, int y) const { return on[size_t(y) * width + x] != 0; }
};

bool is_geometry_pixel(const uint8_t* rgba);   // white lines: all channels > 90, max−min < 60
bool is_axis_pixel(const uint8_t* rgba);       // one channel > 90, the other two < 80
bool is_silhouette_pixel(const uint8_t* rgba); // any channel > 24 and not an axis colour

enum class PixelClass { Geometry, Axes, Silhouette };
Mask make_mask(const Image& image, PixelClass which);

struct LineScore {
    double precision = 0.0; // our pixels within `tolerance` of a reference pixel
    double recall = 0.0;    // reference pixels within `tolerance` of one of ours
    double f1 = 0.0;        // 1 when both masks are empty, 0 when only one is
};

// Compares the overlapping area of the two masks, aligned top-left; a pixel matches when the
// other mask has a pixel within a Euclidean distance of `tolerance`.
LineScore line_f1(const Mask& ours, const Mask& reference, int tolerance = 2);

struct BlockScore {
    double error = 0.0; // mean |ours − reference| per RGB channel of block averages, 0–255
    double black_error = 0.0; // the same for an all-black frame
    double score = 0.0;       // 1 − error / black_error, clamped at 0
};

// Compares the overlapping area aligned top-left in `block`×`block` averages (edge blocks
// average what they cover).
BlockScore block_score(const Image& ours, const Image& reference, int block = 8);

} // namespace orrery::conformance
