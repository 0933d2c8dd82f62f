// sljit's float asin, acos, atan and atan2: one explicit algorithm each, written once as a
// template over the arithmetic it runs on (as trig.h and explog.h), so that the float
// interpreter and the JIT's inline vector code perform the same IEEE float operations in the
// same order and agree bit for bit. The algorithms are Cephes' asinf.c and atanf.c
// (S. L. Moshier, Cephes Math Library 2.x: the range reductions and the published minimax
// coefficients), with the multiples of π/4 added as two floats (hi + (lo + r)) and odd
// polynomials evaluated on the signed argument where it is small, so ±0 keeps its sign.
//
// asin(x), |x| ≤ 1: |x| ≤ ½: x + x·z·P(z), z = x²; above: π/2 - 2·asin(√((1 - |x|)/2)), signed.
// acos(x), |x| ≤ 1: π/2 - asin(x) for |x| ≤ ½; 2·asin(√((1 - x)/2)) above ½; π - that of -x
//   below -½.
// atan(x): |x| ≤ tan(π/8): x + x·z·Q(z); up to tan(3π/8): π/4 + atan((|x| - 1)/(|x| + 1));
//   above: π/2 + atan(-1/|x|); signed. ±inf gives ±π/2.
// atan2(y, x): atan(y/x), plus ±π (the sign of y, -0 included) where x < 0; both zeros give 0
//   (ref::safe_atan2), both infinite ±π/4 or ±3π/4, and the other signed zeros and
//   infinities C's atan2 gives.
//
// Error against the double library (inverse_trig_test.cpp, every float of each domain): asin
// 2.05 ULP, acos 1.2, atan 2.09, atan2 2.35 over 10^7 random pairs. Cephes' single precision
// polynomials are good to about 1.5 ULP themselves.
#pragma once

#include <limits>

namespace sljit::ref {

// π and its fractions as hi + lo: hi is the float nearest, lo the rest rounded to float.
inline constexpr float kPiHi = 3.14159274101257324f, kPiLo = -8.74227766e-8f;
inline constexpr float kHalfPiHi = 1.57079637050628662f, kHalfPiLo = -4.37113883e-8f;
inline constexpr float kQuarterPiHi = 0.785398185253143311f, kQuarterPiLo = -2.18556941e-8f;
inline constexpr float kTanEighthPi = 0.414213562373095049f;      // tan(π/8) = √2 - 1
inline constexpr float kTanThreeEighthsPi = 2.41421356237309505f; // tan(3π/8) = √2 + 1
// Cephes asinf.c: asin(x) ≈ x + x·z·P(z), z = x², |x| ≤ ½ (highest coefficient first).
inline constexpr float kAsinPoly[5] = {4.2163199048e-2f, 2.4181311049e-2f, 4.5470025998e-2f, 7.4953002686e-2f,
                                       1.6666752422e-1f};
// Cephes atanf.c: atan(x) ≈ x + x·z·Q(z), z = x², |x| ≤ tan(π/8).
inline constexpr float kAtanPoly[4] = {8.05374449538e-2f, -1.38776856032e-1f, 1.99777106478e-1f,
                                       -3.33329491539e-1f};

namespace inverse_trig_detail {

// x·z·P(z), z = x²: the odd polynomial's part beyond x.
template <class A> typename A::V tail(A& a, typename A::V x, const float* c, int n) {
    auto z = a.mul(x, x);
    auto p = a.k(c[0]);
    for (int i = 1; i < n; ++i) p = a.add(a.mul(p, z), a.k(c[i]));
    return a.mul(a.mul(p, z), x);
}

// x + tail; ±0 gives itself (the sum would be +0).
template <class A> typename A::V odd_poly(A& a, typename A::V x, const float* c, int n) {
    return a.sel(a.ne(x, a.k(0.0f)), a.add(tail(a, x, c, n), x), x);
}

// (hi + x) + (lo + t): a multiple of π/4 as two floats plus the polynomial x + t. hi + x is
// exact where they nearly cancel (Sterbenz), so only t's and lo's roundings remain there.
template <class A> typename A::V plus(A& a, float hi, float lo, typename A::V x, typename A::V t) {
    return a.add(a.add(a.k(hi), x), a.add(a.k(lo), t));
}

// r with the sign of x (x ≠ 0 wherever this is selected).
template <class A> typename A::V with_sign_of(A& a, typename A::V x, typename A::V r) {
    return a.sel(a.lt(x, a.k(0.0f)), a.neg(r), r);
}

// √((1 - |x|)/2) for |x| ≤ 1: 1 - |x| and the halving are exact from ½ up.
template <class A> typename A::V half_chord(A& a, typename A::V ax) {
    return a.sqrt(a.mul(a.k(0.5f), a.sub(a.k(1.0f), ax)));
}

} // namespace inverse_trig_detail

// x ∈ [-1, 1] (ref::safe_asin clamps first).
template <class A> typename A::V asin_of(A& a, typename A::V x) {
    using namespace inverse_trig_detail;
    auto ax = a.abs(x);
    auto s = half_chord(a, ax);
    auto m2 = a.k(-2.0f);
    auto large = plus(a, kHalfPiHi, kHalfPiLo, a.mul(m2, s), a.mul(m2, tail(a, s, kAsinPoly, 5)));
    return a.sel(a.gt(ax, a.k(0.5f)), with_sign_of(a, x, large), odd_poly(a, x, kAsinPoly, 5));
}

// x ∈ [-1, 1] (ref::safe_acos clamps first).
template <class A> typename A::V acos_of(A& a, typename A::V x) {
    using namespace inverse_trig_detail;
    auto ax = a.abs(x);
    auto s = half_chord(a, ax);
    auto two = a.k(2.0f), m2 = a.k(-2.0f);
    auto t = tail(a, s, kAsinPoly, 5);
    auto positive = a.add(a.mul(two, s), a.mul(two, t));
    auto negative = plus(a, kPiHi, kPiLo, a.mul(m2, s), a.mul(m2, t));
    auto middle = plus(a, kHalfPiHi, kHalfPiLo, a.neg(x), a.neg(tail(a, x, kAsinPoly, 5)));
    auto outer = a.sel(a.lt(x, a.k(0.0f)), negative, positive);
    return a.sel(a.gt(ax, a.k(0.5f)), outer, middle);
}

template <class A> typename A::V atan_of(A& a, typename A::V x) {
    using namespace inverse_trig_detail;
    auto ax = a.abs(x);
    auto one = a.k(1.0f);
    auto tm = a.div(a.sub(ax, one), a.add(ax, one));
    auto th = a.neg(a.div(one, ax));
    auto mid = plus(a, kQuarterPiHi, kQuarterPiLo, tm, tail(a, tm, kAtanPoly, 4));
    auto high = plus(a, kHalfPiHi, kHalfPiLo, th, tail(a, th, kAtanPoly, 4));
    auto reduced = a.sel(a.gt(ax, a.k(kTanThreeEighthsPi)), high, mid);
    return a.sel(a.gt(ax, a.k(kTanEighthPi)), with_sign_of(a, x, reduced), odd_poly(a, x, kAtanPoly, 4));
}

template <class A> typename A::V atan2_of(A& a, typename A::V y, typename A::V x) {
    using namespace inverse_trig_detail;
    using V = typename A::V;
    const V zero = a.k(0.0f), inf = a.k(std::numeric_limits<float>::infinity());
    V r = atan_of(a, a.div(y, x));
    // y < 0, and y = -0 (1/y = -inf), whose quadrant C's atan2 takes as negative.
    const auto y_negative = a.lt(a.sel(a.ne(y, zero), y, a.div(a.k(1.0f), y)), zero);
    V turned = a.sel(y_negative, plus(a, -kPiHi, -kPiLo, r, zero), plus(a, kPiHi, kPiLo, r, zero));
    r = a.sel(a.lt(x, zero), turned, r);
    // x = ±0 (y/x is an infinity of x's sign) and y = ±inf: the axes and the corners.
    auto signed_y = [&](V v) { return a.sel(y_negative, a.neg(v), v); };
    V half = signed_y(a.k(kHalfPiHi));
    V corner = signed_y(a.sel(a.gt(x, zero), a.k(kQuarterPiHi), a.k(3.0f * kQuarterPiHi)));
    r = a.sel(a.ne(x, zero), r, half);
    r = a.sel(a.ne(a.abs(y), inf), r, a.sel(a.ne(a.abs(x), inf), half, corner));
    r = a.sel(a.ne(y, y), y, a.sel(a.ne(x, x), x, r));
    return a.sel(a.ne(y, zero), r, a.sel(a.ne(x, zero), r, zero));
}

// The scalar instances (inverse_trig.cpp), on scalar_arith.h.
float asin_f(float x);
float acos_f(float x);
float atan_f(float x);
float atan2_f(float y, float x);

} // namespace sljit::ref
