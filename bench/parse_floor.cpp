// The floor of any reader built on tinyxml2: XMLDocument::Parse of a whole file, nothing of
// Orrery's. The file is read once; each run parses it into a fresh XMLDocument, so that every
// run builds its tree from scratch as a reader's one Parse does. Prints the median of the runs
// and its rate; tools/bench and bench/many_groups divide orreryc's compile by it.
//
//   orrery_parse_floor FILE [RUNS]
#include <tinyxml2.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace {

double parse_ms(const std::string& text) {
    tinyxml2::XMLDocument document;
    const auto start = std::chrono::steady_clock::now();
    const tinyxml2::XMLError status = document.Parse(text.data(), text.size());
    const auto end = std::chrono::steady_clock::now();
    if (status != tinyxml2::XML_SUCCESS) {
        std::fprintf(stderr, "orrery_parse_floor: %s\n", document.ErrorStr());
        std::exit(1);
    }
    return std::chrono::duration<double, std::milli>(end - start).count();
}

} // namespace

int main(int argc, char** argv) {
    if (argc < 2 || argc > 3) {
        std::fprintf(stderr, "usage: orrery_parse_floor FILE [RUNS]\n");
        return 2;
    }
    const int runs = argc == 3 ? std::atoi(argv[2]) : 5;
    if (runs < 1) {
        std::fprintf(stderr, "orrery_parse_floor: RUNS must be at least 1\n");
        return 2;
    }
    std::ifstream in(argv[1], std::ios::binary);
    if (!in) {
        std::fprintf(stderr, "%s: cannot be read\n", argv[1]);
        return 1;
    }
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::vector<double> times;
    for (int i = 0; i < runs; ++i)
        times.push_back(parse_ms(text));
    // The first run's tree lands in memory the process has never touched; later runs may
    // reuse what the previous document freed. Both are printed; the median is the floor.
    const double first = times.front();
    std::sort(times.begin(), times.end());
    const double median = runs % 2 ? times[runs / 2] : (times[runs / 2 - 1] + times[runs / 2]) / 2;
    std::printf(
        "tinyxml2 Parse, fresh XMLDocument: median %.2f ms of %d, first %.2f ms, %.1f MB/s, "
        "%zu bytes\n",
        median, runs, first, text.size() / 1e3 / median, text.size());
    return 0;
}
