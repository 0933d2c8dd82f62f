// sljit's own float sine, cosine and tangent: one explicit algorithm, written once here as a template
// over the arithmetic it runs on, so that the scalar reference (trig.cpp, the float
// interpreter's sin and cos) and the JIT's inline vector code (jit/common/inline_builtins.cpp)
// perform the same IEEE float operations in the same order and get the same bits on every
// lane, on every architecture (no fused multiply-adds: the build uses -ffp-contract=off).
//
// Algorithm, for |x| ≤ kTrigFastLimit:
//   q = roundeven(|x|·2/π);  r = |x| - q·π/2 with π/2 in four parts (Cody & Waite, "Software
//   Manual for the Elementary Functions", 1980): the first three have at most 11 significant
//   bits, so q·part is exact for q < 2^13, and each subtraction is exact where the result
//   cancels (Sterbenz); the fourth is the rest rounded to float (π/2 to about 57 bits).
//   sin and cos of r ∈ [-π/4, π/4] (slightly wider from the rounding of |x|·2/π) are the
//   Cephes sinf.c / cosf.c polynomials (S. L. Moshier, Cephes Math Library 2.x: published
//   minimax coefficients), and the quadrant q mod 4 selects and negates them.
// Beyond the limit (and for ±inf, NaN): the double library sine or cosine rounded to float,
// which the JIT calls for those lanes only.
//
// Error against the double library (trig_test.cpp), for |x| ≤ kTrigFastLimit: sin and cos
// at most 1.27 ULP of the exact value (every float of the range checked: sin 1.2634 ULP at
// 621.24, cos 1.2610 ULP at 14.953; 0.7% of results not correctly rounded), tan (their
// quotient) at most 2.75 ULP (2.722 at 62.06, every 61st float). Beyond the range the wide
// path is the correctly rounded value but for double rounding.
#pragma once

namespace sljit::ref {

// The fast path's range: q = roundeven(|x|·2/π) stays below 2^13 = 8192 (7639 at most).
inline constexpr float kTrigFastLimit = 12000.0f;
// sin(x) rounds to x below this: x³/6 is under half an ULP of x.
inline constexpr float kSinIdentityBelow = 0x1p-12f;

inline constexpr float kTwoOverPi = 0.636619772367581343f;
// π/2 = kPiOver2[0] + kPiOver2[1] + kPiOver2[2] + kPiOver2[3] + O(2^-60); exact binary values.
inline constexpr float kPiOver2[4] = {0x1.92p+0f, 0x1.fb4p-12f, 0x1.444p-24f, 0x1.68c234p-39f};

// Cephes sinf.c: sin(r) ≈ r + r·z·((s0·z + s1)·z + s2), z = r².
inline constexpr float kSinPoly[3] = {-1.9515295891e-4f, 8.3321608736e-3f, -1.6666654611e-1f};
// Cephes cosf.c: cos(r) ≈ 1 - z/2 + z·z·((c0·z + c1)·z + c2).
inline constexpr float kCosPoly[3] = {2.443315711809948e-5f, -1.388731625493765e-3f, 4.166664568298827e-2f};

// The arithmetic A provides, on values A::V and lane conditions A::M (a float and a bool for
// the scalar reference, vector registers and masks for the JIT):
//   k(c) constant; add, sub, mul, div; abs, neg (sign flip); floor, round_even (ties to even);
//   lt, gt (IEEE: false with NaN); sel(m, a, b) = m ? a : b.
template <class A> struct TrigParts {
    typename A::V sin_r, cos_r; // the polynomials at the reduced argument
    typename A::M odd;          // q odd: sin and cos swap
    typename A::M upper;        // q mod 4 ≥ 2: both change sign
};

template <class A> TrigParts<A> trig_reduce(A& a, typename A::V ax) {
    using V = typename A::V;
    V q = a.round_even(a.mul(ax, a.k(kTwoOverPi)));
    // |x| - q·(first two parts) is exact (Sterbenz, and the parts' few bits); the third
    // subtraction's rounding error is kept (Knuth's TwoSum) in lo with the fourth part, so
    // the reduced argument is hi + lo to far below an ULP of hi.
    V r = a.sub(ax, a.mul(q, a.k(kPiOver2[0])));
    r = a.sub(r, a.mul(q, a.k(kPiOver2[1])));
    V t = a.neg(a.mul(q, a.k(kPiOver2[2])));
    V hi = a.add(r, t);
    V tv = a.sub(hi, r);
    V lo = a.add(a.sub(r, a.sub(hi, tv)), a.sub(t, tv));
    lo = a.sub(lo, a.mul(q, a.k(kPiOver2[3])));
    // sin(hi + lo) ≈ sin(hi) + lo and cos(hi + lo) ≈ cos(hi) - hi·lo: lo is below an ULP of hi.
    V z = a.mul(hi, hi);
    V sp = a.add(a.mul(a.add(a.mul(a.k(kSinPoly[0]), z), a.k(kSinPoly[1])), z), a.k(kSinPoly[2]));
    V sin_r = a.add(hi, a.add(a.mul(a.mul(sp, z), hi), lo));
    V cp = a.add(a.mul(a.add(a.mul(a.k(kCosPoly[0]), z), a.k(kCosPoly[1])), z), a.k(kCosPoly[2]));
    V cos_r = a.add(a.sub(a.sub(a.mul(a.mul(cp, z), z), a.mul(a.k(0.5f), z)), a.mul(hi, lo)), a.k(1.0f));
    // q < 2^13, so halving and flooring are exact: q - 2·⌊q/2⌋ is q's low bit, and the same
    // for ⌊q/2⌋ gives the next one.
    V half = a.floor(a.mul(q, a.k(0.5f)));
    V bit0 = a.sub(q, a.add(half, half));
    V quarter = a.floor(a.mul(half, a.k(0.5f)));
    V bit1 = a.sub(half, a.add(quarter, quarter));
    return {sin_r, cos_r, a.gt(bit0, a.k(0.0f)), a.gt(bit1, a.k(0.0f))};
}

// Each function from the parts of ax = |x|, so that sin, cos and tan of one argument can
// share one reduction. Valid where |x| ≤ kTrigFastLimit; other lanes get an unspecified value.
template <class A> typename A::V sin_from(A& a, typename A::V x, typename A::V ax, const TrigParts<A>& p) {
    using V = typename A::V;
    // Quadrants 0..3 of |x|: s, c, -s, -c; sin is odd, and x itself below the identity bound
    // (which also keeps the sign of a zero).
    V s = a.sel(p.odd, p.cos_r, p.sin_r);
    s = a.sel(p.upper, a.neg(s), s);
    s = a.sel(a.lt(x, a.k(0.0f)), a.neg(s), s);
    return a.sel(a.lt(ax, a.k(kSinIdentityBelow)), x, s);
}

template <class A> typename A::V cos_from(A& a, const TrigParts<A>& p) {
    using V = typename A::V;
    // Quadrants 0..3: c, -s, -c, s.
    V c = a.sel(p.odd, a.neg(p.sin_r), p.cos_r);
    return a.sel(p.upper, a.neg(c), c);
}

// tan = sin/cos of the reduced argument, -cos/sin in odd quadrants (its period is π); odd.
template <class A> typename A::V tan_from(A& a, typename A::V x, typename A::V ax, const TrigParts<A>& p) {
    using V = typename A::V;
    V t = a.sel(p.odd, a.neg(a.div(p.cos_r, p.sin_r)), a.div(p.sin_r, p.cos_r));
    t = a.sel(a.lt(x, a.k(0.0f)), a.neg(t), t);
    return a.sel(a.lt(ax, a.k(kSinIdentityBelow)), x, t); // x³/3 is below half an ULP there
}

// The lanes the fast path does not cover: |x| > kTrigFastLimit, ±inf, NaN.
inline bool trig_needs_wide(float x) { return !(x <= kTrigFastLimit && x >= -kTrigFastLimit); }
// The double library's sine and cosine rounded to float, for those lanes.
float sin_wide(float x);
float cos_wide(float x);
float tan_wide(float x);

// sljit's float sin, cos and tan: the fast path, or the wide one beyond its range.
float sin_f(float x);
float cos_f(float x);
float tan_f(float x);

} // namespace sljit::ref
