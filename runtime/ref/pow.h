// sljit's float pow: one explicit algorithm, written once as a template over the arithmetic it
// runs on (as explog.h and trig.h), so that the float interpreter (pow_f) and the JIT's inline
// vector code perform the same IEEE float operations in the same order and agree bit for bit.
// exp(y·log x) in plain float loses |y·log x| ULPs, so the logarithm and the product are
// carried as unevaluated sums of two floats (hi + lo, "double-float"), with the exact sums and
// products of Knuth's two-sum and Dekker's two-product (T. J. Dekker, "A floating-point
// technique for extending the available precision", Numer. Math. 18, 1971): only adds,
// subtracts and multiplies, no fused multiply-add (the build uses -ffp-contract=off).
//
// |x| = m·2^e with m ∈ [√½, √2); log m = 2·atanh(s) with s = (m-1)/(m+1), |s| ≤ 0.1716:
// 2s as a double-float (s's rounding error recovered from the exact residual), plus the series
// s³·(2/3 + 2/5·s² + … + 2/11·s⁸), a correction under 1% of the total computed in float. Then
// log|x| = e·ln2 + log m with ln2 split so that e·hi is exact, t = y·log|x| by two-product, and
// e^t as explog.h's exp: n = roundeven(t·log2 e), r = t - n·ln2 (+ t's low part), Cephes' expf
// polynomial, the scaling by 2^n in two exact halves (so denormal results round once).
//
// The edge cases are ref::safe_pow's (math.cpp) and C's pow's, applied by selects in this
// order, the later winning: |x| = inf gives inf for y > 0 and 0 for y < 0; a NaN y, then a NaN
// x, gives NaN; |x| = 1 gives 1; x < 0 with an odd integer y negates; x < 0 with a non-integer
// y gives 0; x = ±0 gives 0; y = 0 gives 1. |y| beyond 2^31 is clamped there: for every finite
// x other than ±1 and 0, |y·log|x|| ≥ 2^31·2^-24 = 128 still overflows or underflows e^t.
//
// Error against the double library (pow_test.cpp, 5·10^6 random pairs per range): at most
// 1.35 ULP where |y·ln x| ≤ 16 (results from 1e-7 to 9e6), 2.75 where |y·ln x| ≤ 40, and 5.3
// beyond (pow(1.3938, -248.8)): the float-rounded series term's error, under 1% of log m for
// m near √½ or √2 (e = 0), is multiplied by y.
#pragma once

#include "runtime/ref/explog.h"
#include "runtime/ref/math.h"

#include <initializer_list>
#include <limits>

namespace sljit::ref {

// ln2 = kPowLn2Hi + kPowLn2Lo + O(2^-40): the first has 16 significant bits, so e·kPowLn2Hi
// is exact for every exponent |e| ≤ 2^8.
inline constexpr float kPowLn2Hi = 0.693145751953125f; // 45426 / 2^16
inline constexpr float kPowLn2Lo = 1.42860682030941723e-6f;
inline constexpr float kPowYLimit = 2147483648.0f;   // 2^31
inline constexpr float kTwo23 = 8388608.0f;          // 2^23: every float at least this is an integer

namespace pow_detail {

template <class A> struct Pair {
    typename A::V hi, lo;
};

// hi + lo = a + b exactly (Knuth's two-sum, any magnitudes).
template <class A> Pair<A> two_sum(A& a, typename A::V x, typename A::V y) {
    auto s = a.add(x, y);
    auto yy = a.sub(s, x);
    auto xx = a.sub(s, yy);
    return {s, a.add(a.sub(x, xx), a.sub(y, yy))};
}

// hi + lo = x + y exactly when |x| ≥ |y| (or x = 0).
template <class A> Pair<A> fast_two_sum(A& a, typename A::V x, typename A::V y) {
    auto s = a.add(x, y);
    return {s, a.sub(y, a.sub(s, x))};
}

// Veltkamp's split: hi has the upper 12 significant bits of x, lo = x - hi the rest.
template <class A> Pair<A> split(A& a, typename A::V x) {
    auto c = a.mul(a.k(4097.0f), x); // 2^12 + 1
    auto hi = a.sub(c, a.sub(c, x));
    return {hi, a.sub(x, hi)};
}

// hi + lo = x·y exactly (Dekker's two-product), barring overflow.
template <class A> Pair<A> two_product(A& a, typename A::V x, typename A::V y) {
    auto p = a.mul(x, y);
    const Pair<A> xs = split(a, x), ys = split(a, y);
    auto err = a.add(a.add(a.sub(a.mul(xs.hi, ys.hi), p), a.mul(xs.hi, ys.lo)), a.mul(xs.lo, ys.hi));
    return {p, a.add(err, a.mul(xs.lo, ys.lo))};
}

// Whether w (≥ 0, or NaN) is not an integer: below 2^23, adding and subtracting 2^23 rounds it
// to one (every float from 2^23 up is one); NaN is not one.
template <class A> typename A::M not_integer(A& a, typename A::V w) {
    auto rounded = a.sel(a.lt(w, a.k(kTwo23)), a.sub(a.add(w, a.k(kTwo23)), a.k(kTwo23)), w);
    return a.ne(rounded, w);
}

// log|x| as hi + lo, for |x| a positive finite float (denormals included).
template <class A> Pair<A> log_pair(A& a, typename A::V ax) {
    using V = typename A::V;
    const auto denormal = a.lt(ax, a.k(kSmallestNormal));
    V xs = a.sel(denormal, a.mul(ax, a.k(16777216.0f)), ax); // 2^24
    V e = a.sub(a.exponent_field(xs), a.sel(denormal, a.k(150.0f), a.k(126.0f)));
    V m = a.with_exponent(xs, 126); // [0.5, 1)
    const auto small = a.lt(m, a.k(kSqrtHalf));
    e = a.sel(small, a.sub(e, a.k(1.0f)), e);
    m = a.sel(small, a.add(m, m), m); // [√½, √2)
    V f = a.sub(m, a.k(1.0f));         // exact (Sterbenz)
    const Pair<A> g = two_sum(a, m, a.k(1.0f));
    V s = a.div(f, g.hi);
    // f - s·(g.hi + g.lo), exactly up to the last product's rounding, gives s's error.
    const Pair<A> sg = two_product(a, s, g.hi);
    V rem = a.sub(a.sub(a.sub(f, sg.hi), sg.lo), a.mul(s, g.lo));
    V s_lo = a.div(rem, g.hi);
    V z = a.mul(s, s);
    V series = a.k(2.0f / 11.0f);
    for (float c : {2.0f / 9.0f, 2.0f / 7.0f, 2.0f / 5.0f, 2.0f / 3.0f}) series = a.add(a.mul(series, z), a.k(c));
    V correction = a.mul(a.mul(s, z), series);
    // e·ln2 + 2s + (2·s_lo + correction + e·ln2's low part).
    const Pair<A> top = two_sum(a, a.mul(e, a.k(kPowLn2Hi)), a.add(s, s));
    V low = a.add(top.lo, a.add(a.add(a.add(s_lo, s_lo), correction), a.mul(e, a.k(kPowLn2Lo))));
    return fast_two_sum(a, top.hi, low);
}

// e^(t.hi + t.lo), as explog.h's exp_of with the low part added to the reduced argument.
template <class A> typename A::V exp_pair(A& a, const Pair<A>& t) {
    using V = typename A::V;
    // Clamped as exp_of clamps (the low part goes with the high one: it is past the edge too).
    const auto below_high = a.lt(t.hi, a.k(kExpHigh)), above_low = a.gt(t.hi, a.k(kExpLow));
    V c = a.sel(below_high, t.hi, a.k(kExpHigh));
    c = a.sel(above_low, c, a.k(kExpLow));
    V lo = a.sel(above_low, a.sel(below_high, t.lo, a.k(0.0f)), a.k(0.0f));
    V n = a.round_even(a.mul(c, a.k(kLog2E)));
    V r = a.sub(c, a.mul(n, a.k(kPowLn2Hi))); // exact: n·hi is, and c is within a factor 2 of it
    r = a.add(a.sub(r, a.mul(n, a.k(kPowLn2Lo))), lo);
    V p = a.k(kExpPoly[0]);
    for (int i = 1; i < 6; ++i) p = a.add(a.mul(p, r), a.k(kExpPoly[i]));
    V e = a.add(a.add(a.mul(p, a.mul(r, r)), r), a.k(1.0f));
    V n1 = a.floor(a.mul(n, a.k(0.5f)));
    V n2 = a.sub(n, n1);
    return a.mul(a.mul(e, a.pow2i(n1)), a.pow2i(n2));
}

} // namespace pow_detail

template <class A> typename A::V pow_of(A& a, typename A::V x, typename A::V y) {
    using V = typename A::V;
    using namespace pow_detail;
    const V zero = a.k(0.0f), one = a.k(1.0f), inf = a.k(std::numeric_limits<float>::infinity());
    V ax = a.abs(x);
    V yc = a.sel(a.lt(y, a.k(kPowYLimit)), y, a.k(kPowYLimit));
    yc = a.sel(a.gt(yc, a.k(-kPowYLimit)), yc, a.k(-kPowYLimit));
    const Pair<A> l = log_pair(a, ax);
    Pair<A> t = two_product(a, yc, l.hi);
    t = fast_two_sum(a, t.hi, a.add(t.lo, a.mul(yc, l.lo)));
    V r = exp_pair(a, t);

    r = a.sel(a.lt(ax, inf), r, a.sel(a.gt(y, zero), inf, zero));
    r = a.sel(a.ne(y, y), y, r);
    r = a.sel(a.ne(x, x), x, r);
    r = a.sel(a.ne(ax, one), r, one);
    V ay = a.abs(y);
    const auto non_integer = not_integer(a, ay);
    const auto odd = not_integer(a, a.mul(ay, a.k(0.5f))); // for an integer y
    V signed_r = a.sel(non_integer, zero, a.sel(odd, a.neg(r), r));
    r = a.sel(a.lt(x, zero), signed_r, r);
    r = a.sel(a.ne(x, zero), r, zero);
    return a.sel(a.ne(y, zero), r, one);
}

// The scalar instance (pow.cpp): ref::safe_pow<float>.
float pow_f(float x, float y);

} // namespace sljit::ref
