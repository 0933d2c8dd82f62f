// sljit's float sin, cos and tan (trig.h) against the double library: the error bound over the
// fast path's whole range, the wide path beyond it, and the symmetries the algorithm keeps.
#include "runtime/ref/trig.h"

#include "runtime/ref/test_util.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>

namespace sljit::ref {
namespace {

// trig.h's bounds: the largest errors measured over every float of the fast range are
// 1.2634 ULP (sin) and 1.2610 ULP (cos); over every 61st, 2.7216 ULP (tan, their quotient).
constexpr double kMaxUlp = 1.27;
constexpr double kMaxTanUlp = 2.75;

using test::ulp_error;

struct WorstCase {
    double ulp = 0;
    float at = 0;
};

// Every `step`-th float of [0, kTrigFastLimit], with both signs.
template <typename F, typename G> WorstCase worst_error(F ours, G exact, uint32_t step) {
    WorstCase w;
    const uint32_t last = std::bit_cast<uint32_t>(kTrigFastLimit);
    for (uint32_t bits = 0; bits <= last; bits += step)
        for (float x : {std::bit_cast<float>(bits), -std::bit_cast<float>(bits)}) {
            double e = ulp_error(ours(x), exact(double(x)));
            if (e > w.ulp) w = {e, x};
        }
    return w;
}

uint32_t sample_step() {
    return std::getenv("SLJIT_TRIG_EXHAUSTIVE") ? 1 : 509;
}

TEST(Trig, SinWithinItsBoundOverTheFastRange) {
    WorstCase w = worst_error(sin_f, [](double x) { return std::sin(x); }, sample_step());
    EXPECT_LE(w.ulp, kMaxUlp) << "at " << w.at;
    EXPECT_GT(w.ulp, 0.5) << "a float sine is not correctly rounded everywhere: the sample is too thin";
}

TEST(Trig, CosWithinItsBoundOverTheFastRange) {
    WorstCase w = worst_error(cos_f, [](double x) { return std::cos(x); }, sample_step());
    EXPECT_LE(w.ulp, kMaxUlp) << "at " << w.at;
    EXPECT_GT(w.ulp, 0.5) << "a float cosine is not correctly rounded everywhere: the sample is too thin";
}

TEST(Trig, TanWithinItsBoundOverTheFastRange) {
    WorstCase w = worst_error(tan_f, [](double x) { return std::tan(x); }, sample_step());
    EXPECT_LE(w.ulp, kMaxTanUlp) << "at " << w.at;
    EXPECT_GT(w.ulp, 0.5) << "a float tangent is not correctly rounded everywhere: the sample is too thin";
}

// Near multiples of π/2 the reduced argument cancels to a few ULPs of x: the result's
// relative error stays within the bound (the reduction carries π/2 to 57 bits).
TEST(Trig, NearMultiplesOfHalfPi) {
    for (int q = 1; q < 7600; ++q) {
        const float x0 = float(q * 1.5707963267948966);
        for (float x : {std::nextafter(x0, 0.0f), x0, std::nextafter(x0, 2 * x0)}) {
            EXPECT_LE(ulp_error(sin_f(x), std::sin(double(x))), kMaxUlp) << x;
            EXPECT_LE(ulp_error(cos_f(x), std::cos(double(x))), kMaxUlp) << x;
            EXPECT_LE(ulp_error(tan_f(x), std::tan(double(x))), kMaxTanUlp) << x;
        }
    }
}

TEST(Trig, WidePathBeyondTheLimit) {
    const float inf = std::numeric_limits<float>::infinity();
    for (float x : {std::nextafter(kTrigFastLimit, inf), 12345.678f, 1e6f, 3.4e38f}) {
        for (float y : {x, -x}) {
            EXPECT_TRUE(trig_needs_wide(y));
            EXPECT_EQ(sin_f(y), float(std::sin(double(y)))) << y;
            EXPECT_EQ(cos_f(y), float(std::cos(double(y)))) << y;
            EXPECT_EQ(tan_f(y), float(std::tan(double(y)))) << y;
        }
    }
    EXPECT_FALSE(trig_needs_wide(kTrigFastLimit));
    EXPECT_FALSE(trig_needs_wide(-kTrigFastLimit));
    for (float x : {inf, -inf, std::numeric_limits<float>::quiet_NaN()}) {
        EXPECT_TRUE(trig_needs_wide(x));
        EXPECT_TRUE(std::isnan(sin_f(x)));
        EXPECT_TRUE(std::isnan(cos_f(x)));
        EXPECT_TRUE(std::isnan(tan_f(x)));
    }
}

// sin is odd and cos even bit for bit (the algorithm works on |x|); tiny x gives x itself,
// the sign of a zero included.
TEST(Trig, SymmetriesAndSmallArguments) {
    for (uint32_t bits = 0; bits <= std::bit_cast<uint32_t>(kTrigFastLimit); bits += 100003) {
        const float x = std::bit_cast<float>(bits);
        EXPECT_EQ(std::bit_cast<uint32_t>(sin_f(-x)), std::bit_cast<uint32_t>(-sin_f(x))) << x;
        EXPECT_EQ(std::bit_cast<uint32_t>(cos_f(-x)), std::bit_cast<uint32_t>(cos_f(x))) << x;
        EXPECT_EQ(std::bit_cast<uint32_t>(tan_f(-x)), std::bit_cast<uint32_t>(-tan_f(x))) << x;
    }
    for (float x : {0.0f, -0.0f, 1e-45f, -1e-40f, 1e-20f, 0x1.fffffep-13f}) {
        EXPECT_EQ(std::bit_cast<uint32_t>(sin_f(x)), std::bit_cast<uint32_t>(x)) << x;
        EXPECT_EQ(cos_f(x), 1.0f) << x;
        EXPECT_EQ(std::bit_cast<uint32_t>(tan_f(x)), std::bit_cast<uint32_t>(x)) << x;
    }
}

// The algorithm's bits, pinned: every 1021st float of the fast range, both signs, through
// sin, cos and tan, hashed (FNV-1a over the result bits). x86-64 and AArch64 builds (run
// under qemu) give this value; a deliberate change of trig.h's algorithm re-pins it.
TEST(Trig, SameBitsOnEveryPlatform) {
    test::BitHash hash;
    auto mix = [&hash](float f) { hash.add(f); };
    for (uint32_t bits = 0; bits <= std::bit_cast<uint32_t>(kTrigFastLimit); bits += 1021)
        for (float x : {std::bit_cast<float>(bits), -std::bit_cast<float>(bits)}) {
            mix(sin_f(x));
            mix(cos_f(x));
            mix(tan_f(x));
        }
    EXPECT_EQ(hash.value, 0x4b0440527c87a853ull);
}

} // namespace
} // namespace sljit::ref
