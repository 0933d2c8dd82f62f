// Error statistics and timing of the runtime report (see measure.h).
#include "bench/runtime/measure.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <memory>

#include <time.h>

namespace sljit::bench {
namespace {

// A 64-byte aligned float buffer, the ABI's block alignment.
struct AlignedFloats {
    explicit AlignedFloats(size_t n)
        : data(static_cast<float*>(std::aligned_alloc(64, ((n * sizeof(float) + 63) / 64) * 64))) {}
    ~AlignedFloats() { std::free(data); }
    AlignedFloats(const AlignedFloats&) = delete;
    AlignedFloats& operator=(const AlignedFloats&) = delete;
    float* data;
};

// Blocks of W lanes in the ABI's layout, one after another: block b holds points b·W … .
struct Blocks {
    Blocks(const ReportCase& c, rt::Target t, const Inputs& in)
        : w(size_t(rt::width(t))), count((in.count + w - 1) / w), stride(size_t(c.in) * w),
          storage(count * stride) {
        for (size_t b = 0; b < count; ++b)
            for (size_t lane = 0; lane < w; ++lane) {
                size_t i = std::min(b * w + lane, in.count - 1); // pad with the last point
                for (size_t k = 0; k < size_t(c.in); ++k)
                    storage.data[b * stride + k * w + lane] = in.point(i)[k];
            }
    }
    const float* block(size_t b) const { return storage.data + b * stride; }
    size_t w, count, stride;
    AlignedFloats storage;
};

double ulp_at(double r) {
    const float f = float(r);
    if (!(std::fabs(f) >= std::numeric_limits<float>::min()))
        return std::numeric_limits<float>::denorm_min();
    return std::ldexp(1.0, std::ilogb(f) - 23);
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

// This thread's CPU time in seconds: on a machine shared with other work, time spent
// descheduled does not count against a kernel.
double thread_seconds() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + double(ts.tv_nsec) * 1e-9;
}

// Runs `body(calls)` with enough calls to take about 2 ms (the calibration doubles as the
// warm-up), `repetitions` times; returns the median seconds per call.
template <typename Body> double median_seconds_per_call(Body body, int repetitions) {
    size_t calls = 16;
    for (;;) {
        const double t0 = thread_seconds();
        body(calls);
        if (thread_seconds() - t0 > 2e-3 || calls > (size_t(1) << 30)) break;
        calls *= 2;
    }
    std::vector<double> per_call;
    for (int r = 0; r < repetitions; ++r) {
        const double t0 = thread_seconds();
        body(calls);
        per_call.push_back((thread_seconds() - t0) / double(calls));
    }
    return median(per_call);
}

} // namespace

Inputs sample_inputs(const ReportCase& c, size_t count, uint32_t seed, bool extremes) {
    Inputs in;
    in.in = c.in;
    in.count = count;
    in.values.resize(count * size_t(c.in));
    Sampler s{std::mt19937(seed), extremes};
    for (size_t i = 0; i < count; ++i)
        c.sample(s, in.values.data() + i * size_t(c.in));
    return in;
}

std::vector<double> double_reference(const ReportCase& c, const Inputs& in) {
    std::vector<double> out(in.count * size_t(c.out));
    for (size_t i = 0; i < in.count; ++i)
        c.double_ref(in.point(i), out.data() + i * size_t(c.out));
    return out;
}

ErrorStats errors_of(const std::vector<float>& got, const std::vector<double>& want) {
    ErrorStats s;
    double sum_sq = 0;
    for (size_t i = 0; i < got.size(); ++i) {
        const float g = got[i];
        const double r = want[i];
        const float rf = float(r);
        if (std::isnan(g) || std::isnan(rf) || std::isinf(g) || std::isinf(rf)) {
            const bool agree = (std::isnan(g) && std::isnan(rf)) || g == rf;
            if (!agree) ++s.mismatches;
            continue;
        }
        const double abs_err = std::fabs(double(g) - r);
        s.max_abs = std::max(s.max_abs, abs_err);
        s.max_ulp = std::max(s.max_ulp, abs_err / ulp_at(r));
        sum_sq += abs_err * abs_err;
        ++s.compared;
    }
    s.rms = s.compared ? std::sqrt(sum_sq / double(s.compared)) : 0.0;
    return s;
}

std::vector<float> float_reference_results(const ReportCase& c, const Inputs& in) {
    std::vector<float> out(in.count * size_t(c.out));
    for (size_t i = 0; i < in.count; ++i)
        c.float_ref(in.point(i), out.data() + i * size_t(c.out));
    return out;
}

std::vector<float> kernel_results(const ReportCase& c, rt::Target t, rt::Kernel k,
                                  rt::SplineKernel spline, const Inputs& in) {
    const Blocks blocks(c, t, in);
    AlignedFloats out(size_t(c.out) * blocks.w);
    std::vector<float> results(in.count * size_t(c.out));
    for (size_t b = 0; b < blocks.count; ++b) {
        if (spline)
            spline(blocks.block(b), out.data, c.knot_count);
        else
            k(blocks.block(b), out.data);
        for (size_t lane = 0; lane < blocks.w && b * blocks.w + lane < in.count; ++lane)
            for (size_t comp = 0; comp < size_t(c.out); ++comp)
                results[(b * blocks.w + lane) * size_t(c.out) + comp] =
                    out.data[comp * blocks.w + lane];
    }
    return results;
}

double kernel_ns_per_lane(const ReportCase& c, rt::Target t, rt::Kernel k, rt::SplineKernel spline,
                          const Inputs& in, int repetitions) {
    const Blocks blocks(c, t, in);
    AlignedFloats out(size_t(c.out) * blocks.w);
    // The same calls the JIT makes: one block per call, cycling through the sampled points.
    auto body = [&](size_t calls) {
        size_t b = 0;
        for (size_t i = 0; i < calls; ++i) {
            if (spline)
                spline(blocks.block(b), out.data, c.knot_count);
            else
                k(blocks.block(b), out.data);
            b = b + 1 == blocks.count ? 0 : b + 1;
        }
    };
    return median_seconds_per_call(body, repetitions) * 1e9 / double(blocks.w);
}

double scalar_ns_per_point(const ReportCase& c, const Inputs& in, int repetitions) {
    std::vector<float> out(size_t(c.out));
    volatile float sink = 0;
    auto body = [&](size_t calls) {
        size_t i = 0;
        for (size_t n = 0; n < calls; ++n) {
            c.float_ref(in.point(i), out.data());
            i = i + 1 == in.count ? 0 : i + 1;
        }
        sink = out[0];
    };
    (void)sink;
    return median_seconds_per_call(body, repetitions) * 1e9;
}

} // namespace sljit::bench
