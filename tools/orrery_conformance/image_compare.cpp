// One frame scored against one reference (orrery_conformance --compare): what the browser tests
// use to hold the page's screenshot against `orrery render`.
#include "conformance.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace orrery::conformance {
namespace {

using Json = nlohmann::ordered_json; // keys in the order written

// Rounded as the conformance reports round, so that the text and the JSON agree.
double rounded(double value) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4f", value);
    return std::strtod(buf, nullptr);
}

Json line_json(const LineScore& s) {
    return Json{
        {"f1", rounded(s.f1)}, {"precision", rounded(s.precision)}, {"recall", rounded(s.recall)}};
}

std::string size_text(const Image& image) {
    return std::to_string(image.width) + "x" + std::to_string(image.height);
}

} // namespace

Result<Comparison> compare_images(const Image& ours, const Image& reference) {
    if (ours.width != reference.width || ours.height != reference.height)
        return Error{"the images differ in size: " + size_text(ours) + " against the reference's " +
                     size_text(reference)};
    Comparison c;
    c.width = ours.width;
    c.height = ours.height;
    c.block = block_score(ours, reference);
    c.geometry =
        line_f1(make_mask(ours, PixelClass::Geometry), make_mask(reference, PixelClass::Geometry));
    c.silhouette = line_f1(make_mask(ours, PixelClass::Silhouette),
                           make_mask(reference, PixelClass::Silhouette));
    return c;
}

std::string comparison_json(const Comparison& c) {
    const Json out{{"width", c.width},
                   {"height", c.height},
                   {"block_score", rounded(c.block.score)},
                   {"block_error", rounded(c.block.error)},
                   {"block_black_error", rounded(c.block.black_error)},
                   {"geometry", line_json(c.geometry)},
                   {"silhouette", line_json(c.silhouette)}};
    return out.dump() + "\n";
}

std::string comparison_text(const Comparison& c) {
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "size %dx%d\nblock_score %.4f\nblock_error %.4f\nblock_black_error %.4f\n"
                  "geometry_f1 %.4f\nsilhouette_f1 %.4f\n",
                  c.width, c.height, c.block.score, c.block.error, c.block.black_error,
                  c.geometry.f1, c.silhouette.f1);
    return buf;
}

} // namespace orrery::conformance
