// Shared pieces of the runtime/ref unit tests: the float/double type list and per-type
// tolerances, each with its reason.
#pragma once

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "runtime/ref/types.h"

namespace sljit::ref::test {

using FloatTypes = ::testing::Types<float, double>;

// A few ulps of a unit-sized result: expressions here have a handful of rounded operations,
// each worth half an ulp, so 8 ulps of 1 bounds them with room to spare.
template <typename T> constexpr T kTightTol = T(8) * std::numeric_limits<T>::epsilon();

// For chains of tens of operations with cancellation (matrix inverse round trips, colour
// round trips through 1/3-offset hues): about 1000 ulps of 1.
template <typename T> constexpr T kLooseTol = T(1024) * std::numeric_limits<T>::epsilon();

template <typename T> void expect_near_vec(const Vec3<T>& a, const Vec3<T>& b, T tol) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}

template <typename T> bool finite_vec(const Vec3<T>& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// One fixed seed for every randomized test, so failures reproduce.
inline std::mt19937 make_rng() {
    return std::mt19937(20240607u);
}

// The error of f in ULPs of the float binade of the exact (double) value; below the smallest
// normal, in ULPs of the denormals. An exact value beyond the largest float is matched only
// by the infinity of its sign.
inline double ulp_error(float f, double exact) {
    const double a = std::fabs(exact);
    if (a > double(std::numeric_limits<float>::max())) return std::isinf(f) && (f > 0) == (exact > 0) ? 0 : 1e9;
    const double ulp = a < double(std::numeric_limits<float>::min()) ? std::ldexp(1.0, -149)
                                                                     : std::ldexp(1.0, std::ilogb(float(a)) - 23);
    return std::fabs(double(f) - exact) / ulp;
}

// FNV-1a over the bits of floats, byte by byte: the tests that pin an algorithm's results
// across platforms (trig_test, explog_test) hash them with this.
struct BitHash {
    uint64_t value = 1469598103934665603ull;
    void add(float f) {
        const uint32_t b = std::bit_cast<uint32_t>(f);
        for (int i = 0; i < 4; ++i) {
            value ^= (b >> (8 * i)) & 0xff;
            value *= 1099511628211ull;
        }
    }
};

} // namespace sljit::ref::test
