// Summary statistics of repeated timings: medians and minima, the two figures `sljit --bench`
// reports (the median is robust on a shared machine, the minimum is the best case).
#pragma once

#include <algorithm>
#include <chrono>
#include <vector>

namespace sljit::cli {

struct TimingSummary {
    double median = 0;
    double min = 0;
    size_t samples = 0;
};

inline TimingSummary summarize(std::vector<double> samples) {
    TimingSummary s;
    s.samples = samples.size();
    if (samples.empty()) return s;
    std::sort(samples.begin(), samples.end());
    size_t n = samples.size();
    s.median = n % 2 ? samples[n / 2] : 0.5 * (samples[n / 2 - 1] + samples[n / 2]);
    s.min = samples.front();
    return s;
}

// Seconds since an arbitrary origin, on the monotonic clock.
inline double now_seconds() {
    using namespace std::chrono;
    return duration<double>(steady_clock::now().time_since_epoch()).count();
}

} // namespace sljit::cli
