// Shared pieces of the runtime/simd tests: one test per target (skipped where the CPU or the
// build lacks it), a driver that runs a kernel over many points W lanes at a time, seeded
// inputs with the extremes every kernel must survive, and ULP distance.
#pragma once

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "runtime/simd/kernels.h"

namespace sljit::rt {
// Lets GoogleTest print a failing test's target by name.
inline void PrintTo(Target t, std::ostream* os) {
    *os << target_name(t);
}
} // namespace sljit::rt

namespace sljit::rt::test {

class TargetTest : public ::testing::TestWithParam<Target> {
protected:
    void SetUp() override {
        if (!target_supported(GetParam()))
            GTEST_SKIP() << target_name(GetParam()) << " is not compiled in or not on this CPU";
    }
    Target target() const { return GetParam(); }
};

inline std::string target_param_name(const ::testing::TestParamInfo<Target>& info) {
    return target_name(info.param);
}

#define SLJIT_INSTANTIATE_TARGETS(Suite)                                                           \
    INSTANTIATE_TEST_SUITE_P(Targets, Suite,                                                       \
                             ::testing::Values(Target::Avx2, Target::Avx512, Target::Neon),        \
                             ::sljit::rt::test::target_param_name)

// One point's argument components (or result components).
using Point = std::vector<float>;

// Runs `kernel` on every point, W at a time, the last block padded with copies of point 0;
// returns each point's `out_comps` result components. The block layout is ABI.md's.
template <typename K, typename... Extra>
std::vector<Point> run_points(Target t, K kernel, const std::vector<Point>& points, int out_comps,
                              Extra... extra) {
    const size_t w = size_t(width(t));
    const size_t in_comps = points.empty() ? 0 : points[0].size();
    std::vector<Point> results(points.size(), Point(size_t(out_comps)));
    // 64-byte alignment, as the ABI requires; sized generously for every kernel's arguments.
    struct alignas(64) Block {
        float f[64 * 16];
    };
    auto in = std::make_unique<Block>(), out = std::make_unique<Block>();
    for (size_t base = 0; base < points.size(); base += w) {
        for (size_t lane = 0; lane < w; ++lane) {
            const Point& p = base + lane < points.size() ? points[base + lane] : points[0];
            for (size_t c = 0; c < in_comps; ++c)
                in->f[c * w + lane] = p[c];
        }
        kernel(in->f, out->f, extra...);
        for (size_t lane = 0; lane < w && base + lane < points.size(); ++lane)
            for (size_t c = 0; c < size_t(out_comps); ++c)
                results[base + lane][c] = out->f[c * w + lane];
    }
    return results;
}

// Distance in units in the last place, counting +0 and -0 as equal and NaN as equal to NaN
// only; a NaN against a number is the maximum.
inline uint32_t ulp_distance(float a, float b) {
    if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b) ? 0 : UINT32_MAX;
    auto ordered = [](float x) {
        int32_t i = std::bit_cast<int32_t>(x);
        return i < 0 ? int64_t(INT32_MIN) - int64_t(i) : int64_t(i);
    };
    int64_t d = ordered(a) - ordered(b);
    d = d < 0 ? -d : d;
    return d > int64_t(UINT32_MAX) ? UINT32_MAX : uint32_t(d);
}

// Same bits, except that +0 and -0 count as equal (the reference's sign of a zero is not part
// of any contract).
inline bool same_value(float a, float b) {
    return ulp_distance(a, b) == 0;
}

// The values every kernel must take on any lane without trapping or disturbing other lanes.
inline std::vector<float> extreme_values() {
    const float inf = std::numeric_limits<float>::infinity();
    return {0.0f,
            -0.0f,
            1e7f,
            -1e7f,
            1e20f,
            -1e20f,
            inf,
            -inf,
            std::numeric_limits<float>::quiet_NaN(),
            std::numeric_limits<float>::denorm_min(),
            -std::numeric_limits<float>::denorm_min(),
            1e-40f,
            -3.5f,
            -1e-30f,
            16777217.0f,
            -2147483904.0f,
            4294967296.0f,
            3.4e38f,
            -3.4e38f};
}

inline std::mt19937 make_rng() {
    return std::mt19937(20241214u);
}

// `count` points of `comps` components: uniform on [lo, hi], and when `extremes` is set one
// component in four replaced by an extreme value, so blocks mix garbage and ordinary lanes.
inline std::vector<Point> sample_points(int comps, int count, float lo, float hi, bool extremes) {
    std::mt19937 rng = make_rng();
    std::uniform_real_distribution<float> u(lo, hi);
    const std::vector<float> ex = extreme_values();
    std::uniform_int_distribution<size_t> pick(0, ex.size() - 1);
    std::uniform_int_distribution<int> quarter(0, 3);
    std::vector<Point> points(size_t(count), Point(size_t(comps), 0.0f));
    for (Point& p : points)
        for (float& c : p)
            c = extremes && quarter(rng) == 0 ? ex[pick(rng)] : u(rng);
    return points;
}

} // namespace sljit::rt::test
