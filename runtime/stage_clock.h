// Stage timings for `orrery render -v` and `orrery view -v`: where the time from start to the
// first frame goes (map, verify, context, upload, first frame, readback, encode), printed as
// `orreryc -v` prints its own stages. Plain data on a steady clock; no GL, no globals.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

namespace orrery {

class StageClock {
  public:
    using Clock = std::chrono::steady_clock;
    struct Entry {
        std::string stage;
        double milliseconds = 0.0;
    };

    StageClock() : last_(Clock::now()) {}

    // Records the time since the previous mark (or since the clock was made) as `stage`.
    void mark(const std::string& stage) {
        const Clock::time_point now = Clock::now();
        stages_.push_back({stage, std::chrono::duration<double, std::milli>(now - last_).count()});
        last_ = now;
    }
    // Restarts the current stage without recording what went before (time spent waiting).
    void skip() { last_ = Clock::now(); }

    const std::vector<Entry>& stages() const { return stages_; }
    double milliseconds(const std::string& stage) const {
        for (const Entry& t : stages_)
            if (t.stage == stage) return t.milliseconds;
        return 0.0;
    }
    double total_milliseconds() const {
        double total = 0.0;
        for (const Entry& t : stages_)
            total += t.milliseconds;
        return total;
    }

    // One line a stage, then the total, in orreryc -v's layout.
    void print(std::FILE* out) const {
        for (const Entry& t : stages_)
            std::fprintf(out, "  %-32s %8.2f ms\n", t.stage.c_str(), t.milliseconds);
        std::fprintf(out, "  %-32s %8.2f ms\n", "total", total_milliseconds());
    }

  private:
    Clock::time_point last_;
    std::vector<Entry> stages_;
};

} // namespace orrery
