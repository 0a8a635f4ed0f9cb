#include "conformance.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace orrery::conformance {
namespace {

// Whether `value` is a whole multiple of `period`, to the precision periods are written in.
bool whole_multiple(double value, double period) {
    const double q = value / period;
    return std::fabs(q - std::round(q)) < 1e-6 * std::max(1.0, q);
}

// The best of `candidates` (time, score) pairs that are local maxima among them, best first,
// at most `keep`; the samples are in time order and the sampled range wraps when `wraps`.
std::vector<std::pair<double, double>> local_best(const std::vector<std::pair<double, double>>& s,
                                                  size_t keep, bool wraps) {
    std::vector<std::pair<double, double>> peaks;
    const size_t n = s.size();
    for (size_t i = 0; i < n; ++i) {
        const bool has_left = wraps || i > 0, has_right = wraps || i + 1 < n;
        const double left = has_left ? s[(i + n - 1) % n].second : -1.0;
        const double right = has_right ? s[(i + 1) % n].second : -1.0;
        if (s[i].second >= left && s[i].second >= right) peaks.push_back(s[i]);
    }
    // Ties keep the earlier time, so the search is repeatable.
    std::stable_sort(peaks.begin(), peaks.end(),
                     [](const auto& a, const auto& b) { return a.second > b.second; });
    if (peaks.size() > keep) peaks.resize(keep);
    return peaks;
}

} // namespace

double scene_period(const fb::Scene& scene, double longest) {
    std::vector<double> periods;
    if (const auto* ops = scene.anim_ops())
        for (const fb::AnimOp* op : *ops)
            if (op->kind() != fb::AnimOpKind::Matrix) periods.push_back(op->period());
    if (periods.empty()) return 0.0;
    const double base = *std::max_element(periods.begin(), periods.end());
    for (double t = base; t <= longest; t += base) {
        const bool common = std::all_of(periods.begin(), periods.end(),
                                        [&](double p) { return whole_multiple(t, p); });
        if (common) return t;
    }
    return std::max(base, longest);
}

TimeFit search_time(double period, const std::function<double(double, int)>& fitness,
                    const TimeSearch& search) {
    // Stage 0: the whole period, which wraps; later stages: a window around each survivor.
    std::vector<std::pair<double, double>> survivors{{0.0, 0.0}};
    double step = period / std::max(1, static_cast<int>(std::ceil(period / search.coarse_step)));
    for (int stage = 0; stage < search.stages; ++stage) {
        std::vector<std::pair<double, double>> next;
        const double fine = stage == 0 ? step : step / search.refine;
        for (const auto& survivor : survivors) {
            const double centre = survivor.first;
            std::vector<std::pair<double, double>> samples;
            const int count =
                stage == 0 ? static_cast<int>(std::round(period / step)) : 2 * search.refine + 1;
            const double first = stage == 0 ? 0.0 : centre - step;
            for (int k = 0; k < count; ++k) {
                const double t = first + k * fine;
                samples.emplace_back(t, fitness(t, stage));
            }
            const auto best = local_best(samples, search.keep, stage == 0);
            next.insert(next.end(), best.begin(), best.end());
        }
        std::stable_sort(next.begin(), next.end(),
                         [](const auto& a, const auto& b) { return a.second > b.second; });
        if (next.size() > search.keep) next.resize(search.keep);
        survivors = std::move(next);
        step = fine;
    }
    TimeFit fit;
    fit.time = std::fmod(std::fmod(survivors.front().first, period) + period, period);
    fit.score = survivors.front().second;
    return fit;
}

double fitness(TestKind kind, const Image& ours, const Image& reference, int tolerance) {
    if (kind == TestKind::Lit) return block_score(ours, reference).score;
    return line_f1(make_mask(ours, PixelClass::Geometry),
                   make_mask(reference, PixelClass::Geometry), tolerance)
        .f1;
}

// The coarse stages match lines within 8 and 4 px, so that a frame near the right time
// already scores; the last uses the report's 2 px.
std::optional<double> fit_reference_time(TestKind kind, const BlobView& blob,
                                         const RenderRequest& request, const Image& reference) {
    const double period = scene_period(*blob.scene);
    if (period <= 0.0 || reference.width == 0) return std::nullopt;
    const int tolerance[] = {8, 4, 2};
    Result<TimedFrames> frames = TimedFrames::create(blob, request);
    if (!frames) return std::nullopt;
    auto fit = [&](double time, int stage) {
        return fitness(kind, frames->at(time), reference, tolerance[stage]);
    };
    return search_time(period, fit).time;
}

} // namespace orrery::conformance
