// BC1/BC3 compression of whole mip chains, range fit against cluster fit: for each image named
// on the command line (decoded and mipmapped as orreryc does), the format chosen, the RGBA8
// and compressed bytes, and per quality the wall time (median of --runs) and the PSNR of the
// base level. docs/BENCHMARKS.md, "Compact blobs: textures".
//
//   orrery_texture_bench [--runs N] IMAGE...
#include "cli.h"
#include "cook/cook.h"
#include "cook/texture_compression.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

using namespace orrery;

namespace {

double median_ms(const std::vector<MipLevel>& levels, CompressionQuality quality, int runs,
                 CompressedChain& out) {
    std::vector<double> times;
    for (int r = 0; r < runs; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        out = compress_chain(levels, quality);
        const auto t1 = std::chrono::steady_clock::now();
        times.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    }
    std::sort(times.begin(), times.end());
    return times[times.size() / 2];
}

} // namespace

int main(int argc, char** argv) {
    int runs = 5;
    std::vector<std::string> images;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--runs") == 0 && i + 1 < argc)
            runs = std::max(1, std::atoi(argv[++i]));
        else
            images.emplace_back(argv[i]);
    }
    if (images.empty()) {
        std::fprintf(stderr, "usage: orrery_texture_bench [--runs N] IMAGE...\n");
        return 2;
    }
    std::printf("%-28s %-10s %-4s %10s %10s %10s %9s %10s %9s\n", "image", "size", "fmt", "RGBA8 B",
                "BCn B", "range ms", "range dB", "cluster ms", "clust dB");
    double total_range = 0, total_cluster = 0;
    for (const std::string& path : images) {
        const Result<CookedTexture> cooked = cook_texture(path);
        if (!cooked) {
            std::fprintf(stderr, "%s\n",
                         error_message(path, cooked.error().line, cooked.error().what).c_str());
            return 1;
        }
        const CookedTexture& texture = *cooked;
        size_t raw = 0;
        for (const MipLevel& level : texture.levels)
            raw += level.rgba.size();
        CompressedChain range, cluster;
        const double range_ms = median_ms(texture.levels, CompressionQuality::Range, runs, range);
        const double cluster_ms =
            median_ms(texture.levels, CompressionQuality::Cluster, runs, cluster);
        total_range += range_ms;
        total_cluster += cluster_ms;
        size_t packed = 0;
        for (const CompressedLevel& level : range.levels)
            packed += level.bytes.size();
        const MipLevel& base = texture.levels[0];
        const std::string name = path.substr(path.find_last_of('/') + 1);
        const std::string size = std::to_string(base.width) + "x" + std::to_string(base.height);
        std::printf("%-28s %-10s %-4s %10zu %10zu %10.1f %9.2f %10.1f %9.2f\n", name.c_str(),
                    size.c_str(), texture_format_name(range.format), raw, packed, range_ms,
                    compressed_psnr(base, range.format, range.levels[0].bytes.data()), cluster_ms,
                    compressed_psnr(base, cluster.format, cluster.levels[0].bytes.data()));
    }
    std::printf("total: range %.1f ms, cluster %.1f ms (%.1fx)\n", total_range, total_cluster,
                total_cluster / total_range);
    return 0;
}
