// sljit's float pow (pow.h) against the double library: the error bound over random pairs in
// the ranges shaders use and near the overflow and underflow edges, and safe_pow's edge rules.
#include "runtime/ref/pow.h"

#include "runtime/ref/math.h"
#include "runtime/ref/test_util.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>

namespace sljit::ref {
namespace {

// pow.h's bounds, by |y·ln x|: the largest errors measured with SLJIT_POW_PAIRS=5000000 over
// the ranges below (1.346, 2.742 and 5.275 ULP); by default 2·10^5 pairs per range.
struct Bound {
    double up_to_t, ulp;
};
constexpr Bound kPowBounds[] = {{16, 1.35}, {40, 2.75}, {1e30, 5.3}};

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNan = std::numeric_limits<float>::quiet_NaN();

using test::ulp_error;

int pairs() {
    const char* n = std::getenv("SLJIT_POW_PAIRS");
    return n ? std::atoi(n) : 200000;
}

// The worst error within each of kPowBounds' ranges of |y·ln x|.
struct Worst {
    double ulp[3] = {0, 0, 0};
    float x[3] = {0, 0, 0}, y[3] = {0, 0, 0};
};

// Random pairs with x = ±2^u (u uniform in [lx, hx]; x > 0 unless negative) and y uniform in
// [ly, hy] (rounded to an integer when integral).
Worst worst_over(double lx, double hx, double ly, double hy, bool negative, bool integral) {
    std::mt19937 rng = test::make_rng();
    std::uniform_real_distribution<double> ux(lx, hx), uy(ly, hy);
    Worst w;
    for (int i = 0; i < pairs(); ++i) {
        float x = float(std::exp2(ux(rng)));
        if (negative) x = -x;
        float y = float(uy(rng));
        if (integral) y = std::round(y);
        const double e = ulp_error(pow_f(x, y), std::pow(double(x), double(y)));
        const double t = std::fabs(double(y) * std::log(std::fabs(double(x))));
        for (int b = 0; b < 3; ++b)
            if (t <= kPowBounds[b].up_to_t && e > w.ulp[b]) {
                w.ulp[b] = e;
                w.x[b] = x;
                w.y[b] = y;
            }
    }
    return w;
}

void expect_within_bound(const Worst& w) {
    for (int b = 0; b < 3; ++b)
        EXPECT_LE(w.ulp[b], kPowBounds[b].ulp) << "pow(" << w.x[b] << ", " << w.y[b] << ")";
}

TEST(Pow, WithinItsBoundForShadingRanges) {
    expect_within_bound(worst_over(-20, 20, -40, 40, false, false)); // specular exponents, gammas
    expect_within_bound(worst_over(-1, 1, -400, 400, false, false)); // near 1, large exponents
    expect_within_bound(worst_over(-0.01, 0.01, -20000, 20000, false, false));
}

TEST(Pow, WithinItsBoundNearOverflowAndUnderflow) {
    // |y·log2 x| up to about 150: results from denormal to near FLT_MAX.
    expect_within_bound(worst_over(-126, 127, 0.9, 1.1, false, false));
    expect_within_bound(worst_over(1, 10, -15, 12, false, false));
    expect_within_bound(worst_over(-149, -126, 0.5, 1.0, false, false)); // denormal x
}

TEST(Pow, NegativeBasesWithIntegerExponents) {
    expect_within_bound(worst_over(-10, 10, -12, 12, true, true));
    EXPECT_EQ(pow_f(-2.0f, 3.0f), -8.0f);
    EXPECT_EQ(pow_f(-2.0f, 4.0f), 16.0f);
    EXPECT_EQ(pow_f(-2.0f, -1.0f), -0.5f);
    EXPECT_EQ(pow_f(-1.0f, 16777217.0f), 1.0f); // every float from 2^24 up is even
    EXPECT_EQ(pow_f(-kInf, 3.0f), -kInf);
    EXPECT_EQ(pow_f(-kInf, -3.0f), 0.0f);
    EXPECT_TRUE(std::signbit(pow_f(-kInf, -3.0f)));
}

TEST(Pow, ExactWherePowersAreExact) {
    EXPECT_EQ(pow_f(2.0f, 10.0f), 1024.0f);
    EXPECT_EQ(pow_f(4.0f, 0.5f), 2.0f);
    EXPECT_EQ(pow_f(10.0f, 2.0f), 100.0f);
    EXPECT_EQ(pow_f(0.5f, -3.0f), 8.0f);
    EXPECT_EQ(pow_f(2.0f, -149.0f), std::ldexp(1.0f, -149));
    EXPECT_EQ(pow_f(3.0f, 1.0f), 3.0f);
}

// SPEC.md's rules (ref::safe_pow, in order), then C's for infinities and NaN.
TEST(Pow, EdgeRulesAreSafePows) {
    for (float x : {0.0f, -0.0f, 1.0f, -3.0f, kInf, kNan}) EXPECT_EQ(pow_f(x, 0.0f), 1.0f) << x;
    for (float y : {1.0f, -1.0f, 0.5f, kInf, -kInf, kNan}) {
        EXPECT_EQ(pow_f(0.0f, y), 0.0f) << y;
        EXPECT_EQ(pow_f(-0.0f, y), 0.0f) << y;
        EXPECT_FALSE(std::signbit(pow_f(-0.0f, y))) << y;
    }
    EXPECT_EQ(pow_f(-2.0f, 0.5f), 0.0f);
    EXPECT_EQ(pow_f(-2.0f, kNan), 0.0f);
    for (float y : {0.5f, 1e30f, -1e30f, kInf, -kInf, kNan}) EXPECT_EQ(pow_f(1.0f, y), 1.0f) << y;
    EXPECT_EQ(pow_f(-1.0f, kInf), 1.0f);
    EXPECT_EQ(pow_f(kInf, 2.0f), kInf);
    EXPECT_EQ(pow_f(kInf, -2.0f), 0.0f);
    EXPECT_EQ(pow_f(2.0f, kInf), kInf);
    EXPECT_EQ(pow_f(2.0f, -kInf), 0.0f);
    EXPECT_EQ(pow_f(0.5f, kInf), 0.0f);
    EXPECT_EQ(pow_f(0.5f, -kInf), kInf);
    EXPECT_EQ(pow_f(1.0000001f, 1e30f), kInf);
    EXPECT_EQ(pow_f(0.99999994f, 1e30f), 0.0f);
    EXPECT_TRUE(std::isnan(pow_f(kNan, 2.0f)));
    EXPECT_TRUE(std::isnan(pow_f(2.0f, kNan)));
    EXPECT_EQ(pow_f(10.0f, 39.0f), kInf);
    EXPECT_EQ(pow_f(10.0f, -46.0f), 0.0f);
}

// The bits, pinned: a change of the algorithm (or a compiler contracting it into fused
// multiply-adds) shows here first; the JIT reproduces these bits lane by lane.
TEST(Pow, BitsArePinned) {
    EXPECT_EQ(std::bit_cast<uint32_t>(pow_f(0.7f, 10.0f)), 0x3CE76758u);
    EXPECT_EQ(std::bit_cast<uint32_t>(pow_f(0.3f, 6.6666665f)), 0x39AB4833u);
    EXPECT_EQ(std::bit_cast<uint32_t>(pow_f(1.3938f, -248.8f)), 0x03E1CE01u);
    EXPECT_EQ(std::bit_cast<uint32_t>(pow_f(123.4f, 0.4545f)), 0x410EC3ECu);
}

} // namespace
} // namespace sljit::ref
