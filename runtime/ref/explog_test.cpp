// sljit's float exp and log (explog.h) against the double library: the error bound over the
// whole finite range (sampled densely), the edge rules, and the bits pinned across platforms.
#include "runtime/ref/explog.h"

#include "runtime/ref/test_util.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>

namespace sljit::ref {
namespace {

// explog.h's bounds: the largest errors measured with SLJIT_EXPLOG_EXHAUSTIVE=1 over every
// float whose exp is finite and nonzero (0.9903 ULP at 70.40, denormal results in denormal
// ULPs) and every positive normal float (log: 0.8291 ULP at 0.7000); by default every 509th.
constexpr double kExpMaxUlp = 0.991;
constexpr double kLogMaxUlp = 0.83;

constexpr float kInf = std::numeric_limits<float>::infinity();

using test::ulp_error;

struct WorstCase {
    double ulp = 0;
    float at = 0;
};

uint32_t sample_step() {
    return std::getenv("SLJIT_EXPLOG_EXHAUSTIVE") ? 1 : 509;
}

// Every `step`-th float from bits `first` to `last` (one sign).
template <typename F, typename G> WorstCase worst_error(F ours, G exact, uint32_t first, uint32_t last, uint32_t step) {
    WorstCase w;
    for (uint64_t bits = first; bits <= last; bits += step) {
        const float x = std::bit_cast<float>(uint32_t(bits));
        const double e = ulp_error(ours(x), exact(double(x)));
        if (e > w.ulp) w = {e, x};
    }
    return w;
}

TEST(ExpLog, ExpWithinItsBoundOverTheFiniteRange) {
    auto exact = [](double x) { return std::exp(x); };
    const uint32_t step = sample_step();
    // exp's results are finite and nonzero for x in (-103.98, 88.72]: both signs up to there.
    WorstCase pos = worst_error(exp_f, exact, 0, std::bit_cast<uint32_t>(88.72283f), step);
    WorstCase neg = worst_error(exp_f, exact, 0x80000000u, std::bit_cast<uint32_t>(-103.97f), step);
    EXPECT_LE(pos.ulp, kExpMaxUlp) << "at " << pos.at;
    EXPECT_LE(neg.ulp, kExpMaxUlp) << "at " << neg.at;
    EXPECT_GT(pos.ulp, 0.5) << "a float exp is not correctly rounded everywhere: the sample is too thin";
}

TEST(ExpLog, LogWithinItsBoundOverThePositiveNormals) {
    WorstCase w = worst_error(log_f, [](double x) { return std::log(x); }, std::bit_cast<uint32_t>(0x1p-126f),
                              std::bit_cast<uint32_t>(std::numeric_limits<float>::max()), sample_step());
    EXPECT_LE(w.ulp, kLogMaxUlp) << "at " << w.at;
    EXPECT_GT(w.ulp, 0.5) << "a float log is not correctly rounded everywhere: the sample is too thin";
}

// Overflow gives +inf, underflow the rounded denormal and then 0, NaN itself; exact points.
TEST(ExpLog, ExpEdges) {
    EXPECT_LE(ulp_error(exp_f(88.72283f), std::exp(double(88.72283f))), kExpMaxUlp); // the largest finite result
    EXPECT_EQ(exp_f(88.7229f), kInf);
    EXPECT_EQ(exp_f(1000.0f), kInf);
    EXPECT_EQ(exp_f(kInf), kInf);
    EXPECT_EQ(std::bit_cast<uint32_t>(exp_f(-kInf)), 0u);
    EXPECT_EQ(std::bit_cast<uint32_t>(exp_f(-104.0f)), 0u);
    EXPECT_EQ(std::bit_cast<uint32_t>(exp_f(-1e30f)), 0u);
    EXPECT_EQ(exp_f(-103.2789f), 0x1p-149f); // e^x ≈ 1.4·2^-149
    EXPECT_EQ(exp_f(0.0f), 1.0f);
    EXPECT_EQ(exp_f(-0.0f), 1.0f);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    EXPECT_EQ(std::bit_cast<uint32_t>(exp_f(nan)), std::bit_cast<uint32_t>(nan));
    EXPECT_EQ(std::bit_cast<uint32_t>(exp_f(-nan)), std::bit_cast<uint32_t>(-nan));
}

TEST(ExpLog, LogEdges) {
    EXPECT_EQ(log_f(1.0f), 0.0f);
    EXPECT_EQ(log_f(kInf), kInf);
    EXPECT_EQ(log_f(std::numeric_limits<float>::max()), float(std::log(double(std::numeric_limits<float>::max()))));
    EXPECT_EQ(log_f(0x1p-126f), float(std::log(0x1p-126)));
    for (int e = -126; e < 128; ++e) EXPECT_LE(ulp_error(log_f(std::ldexp(1.0f, e)), e * std::log(2.0)), kLogMaxUlp) << e;
}

// The algorithms' bits, pinned: every 1021st float through exp (both signs) and log (positive),
// hashed (FNV-1a over the result bits). A deliberate change of explog.h re-pins it.
TEST(ExpLog, SameBitsOnEveryPlatform) {
    test::BitHash hash;
    auto mix = [&hash](float f) { hash.add(f); };
    for (uint32_t bits = 0; bits < 0x7f800000u; bits += 1021) {
        const float x = std::bit_cast<float>(bits);
        mix(exp_f(x));
        mix(exp_f(-x));
        if (x >= 0x1p-126f) mix(log_f(x));
    }
    EXPECT_EQ(hash.value, 0xa3513f4f842bed37ull);
}

} // namespace
} // namespace sljit::ref
