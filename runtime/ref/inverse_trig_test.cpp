// sljit's float asin, acos, atan and atan2 (inverse_trig.h) against the double library: the
// error bound over their domains (sampled densely), the signed zeros and infinities, and the
// bits pinned across platforms.
#include "runtime/ref/inverse_trig.h"

#include "runtime/ref/math.h"
#include "runtime/ref/test_util.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

namespace sljit::ref {
namespace {

// inverse_trig.h's bounds: the largest errors measured over every float of each domain and
// 10^7 random atan2 pairs (SLJIT_INVERSE_TRIG_EXHAUSTIVE=1): asin 2.0449 ULP at 0.8406, acos
// 1.1937 at 0.6054, atan 2.0895 at 0.4360, atan2 2.3484. By default every 509th float and
// 10^5 pairs.
constexpr double kAsinMaxUlp = 2.05;
constexpr double kAcosMaxUlp = 1.2;
constexpr double kAtanMaxUlp = 2.09;
constexpr double kAtan2MaxUlp = 2.35;

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNan = std::numeric_limits<float>::quiet_NaN();

using test::ulp_error;

bool exhaustive() { return std::getenv("SLJIT_INVERSE_TRIG_EXHAUSTIVE") != nullptr; }

struct WorstCase {
    double ulp = 0;
    float at = 0;
};

// Every step-th float of both signs up to `last` in magnitude.
template <typename F, typename G> WorstCase worst_error(F ours, G exact, float last) {
    const uint32_t step = exhaustive() ? 1 : 509;
    WorstCase w;
    for (uint32_t sign : {0u, 0x80000000u})
        for (uint64_t bits = 0; bits <= std::bit_cast<uint32_t>(last); bits += step) {
            const float x = std::bit_cast<float>(uint32_t(bits) | sign);
            const double e = ulp_error(ours(x), exact(double(x)));
            if (e > w.ulp) w = {e, x};
        }
    return w;
}

TEST(InverseTrig, AsinWithinItsBound) {
    WorstCase w = worst_error(asin_f, [](double x) { return std::asin(x); }, 1.0f);
    EXPECT_LE(w.ulp, kAsinMaxUlp) << "at " << w.at;
}

TEST(InverseTrig, AcosWithinItsBound) {
    WorstCase w = worst_error(acos_f, [](double x) { return std::acos(x); }, 1.0f);
    EXPECT_LE(w.ulp, kAcosMaxUlp) << "at " << w.at;
}

TEST(InverseTrig, AtanWithinItsBound) {
    WorstCase w = worst_error(atan_f, [](double x) { return std::atan(x); }, std::numeric_limits<float>::max());
    EXPECT_LE(w.ulp, kAtanMaxUlp) << "at " << w.at;
}

TEST(InverseTrig, Atan2WithinItsBound) {
    std::mt19937 rng = test::make_rng();
    std::uniform_real_distribution<double> exponent(-30, 30), unit(-1, 1);
    double worst = 0;
    float wy = 0, wx = 0;
    const int pairs = exhaustive() ? 10000000 : 100000;
    for (int i = 0; i < pairs; ++i) {
        const float y = float(std::copysign(std::exp2(exponent(rng)), unit(rng)));
        const float x = float(std::copysign(std::exp2(exponent(rng)), unit(rng)));
        const double e = ulp_error(atan2_f(y, x), std::atan2(double(y), double(x)));
        if (e > worst) {
            worst = e;
            wy = y;
            wx = x;
        }
    }
    EXPECT_LE(worst, kAtan2MaxUlp) << "atan2(" << wy << ", " << wx << ")";
}

bool same_bits(float a, float b) { return std::bit_cast<uint32_t>(a) == std::bit_cast<uint32_t>(b); }

TEST(InverseTrig, SignedZerosInfinitiesAndNaN) {
    EXPECT_TRUE(same_bits(asin_f(-0.0f), -0.0f));
    EXPECT_TRUE(same_bits(atan_f(-0.0f), -0.0f));
    EXPECT_EQ(acos_f(1.0f), 0.0f);
    EXPECT_EQ(acos_f(-1.0f), float(M_PI));
    EXPECT_EQ(asin_f(1.0f), float(M_PI / 2));
    EXPECT_EQ(atan_f(kInf), float(M_PI / 2));
    EXPECT_EQ(atan_f(-kInf), -float(M_PI / 2));
    EXPECT_TRUE(std::isnan(atan_f(kNan)));
    // safe_asin/safe_acos clamp: NaN is clamped to -1 (ref::clamp), beyond ±1 to ±1.
    EXPECT_EQ(safe_acos(2.0f), 0.0f);
    EXPECT_EQ(safe_asin(-3.0f), -float(M_PI / 2));
    for (float y : {1.0f, -1.0f, 0.0f, -0.0f, kInf, -kInf})
        for (float x : {2.0f, -2.0f, 0.0f, -0.0f, kInf, -kInf}) {
            if (y == 0 && x == 0) {
                EXPECT_TRUE(same_bits(atan2_f(y, x), 0.0f)) << y << ", " << x; // ref::safe_atan2
                continue;
            }
            if (std::isfinite(y) && y != 0 && std::isfinite(x) && x != 0) continue; // the bound's
            EXPECT_TRUE(same_bits(atan2_f(y, x), std::atan2(y, x))) << y << ", " << x;
        }
    EXPECT_TRUE(std::isnan(atan2_f(kNan, 1.0f)));
    EXPECT_TRUE(std::isnan(atan2_f(1.0f, kNan)));
    EXPECT_TRUE(std::isnan(atan2_f(0.0f, kNan)));
    EXPECT_TRUE(std::isnan(atan2_f(kInf, kNan)));
    EXPECT_TRUE(std::isnan(atan2_f(kNan, 0.0f)));
}

// The bits, pinned: a change of the algorithm (or a compiler contracting it into fused
// multiply-adds) shows here first; the JIT reproduces these bits lane by lane.
TEST(InverseTrig, BitsArePinned) {
    EXPECT_EQ(std::bit_cast<uint32_t>(asin_f(0.3f)), 0x3E9C00ADu);
    EXPECT_EQ(std::bit_cast<uint32_t>(asin_f(0.9f)), 0x3F8F549Bu);
    EXPECT_EQ(std::bit_cast<uint32_t>(acos_f(-0.7f)), 0x4016280Au);
    EXPECT_EQ(std::bit_cast<uint32_t>(atan_f(1.7f)), 0x3F850052u);
    EXPECT_EQ(std::bit_cast<uint32_t>(atan2_f(-0.5f, -3.0f)), 0xC03E7E0Fu);
}

} // namespace
} // namespace sljit::ref
