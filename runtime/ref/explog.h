// sljit's float exp and log: one explicit algorithm each, written once here as a template over
// the arithmetic it runs on (as trig.h), so that the scalar reference (explog.cpp, the float
// interpreter's exp and log) and the JIT's inline vector code (jit/common/inline_builtins.cpp)
// perform the same IEEE float operations in the same order and get the same bits on every lane
// (no fused multiply-adds: the build uses -ffp-contract=off).
//
// exp(x): x is clamped to [kExpLow, kExpHigh] (NaN stays NaN through a final select), then
//   n = roundeven(x·log2(e)), r = x - n·ln2 with ln2 in two parts (Cody & Waite, "Software
//   Manual for the Elementary Functions", 1980: the first has 9 significant bits, so n·part is
//   exact for |n| < 2^15), e^r for r ∈ [-ln2/2, ln2/2] by the Cephes expf.c polynomial
//   (S. L. Moshier, Cephes Math Library 2.x: published minimax coefficients), and the scaling
//   by 2^n as two exact powers of two 2^⌊n/2⌋ · 2^(n-⌊n/2⌋), so that the first product is
//   exact and the second rounds once: overflow gives +inf and results below the smallest
//   normal are the correctly scaled denormal (or 0) by IEEE rounding, with no special case.
// log(x), for x a positive normal float or +inf (ref::safe_log clamps its input to the
//   smallest normal first): x = m·2^e with m ∈ [√½, √2) from the exponent field, f = m - 1
//   (exact), log(1 + f) by the Cephes logf.c polynomial, plus e·ln2 in the same two parts.
//   +inf gives +inf.
//
// Error against the double library (explog_test.cpp, every float checked): exp at most
// 0.991 ULP of the exact value wherever it is finite and nonzero (0.9903 at 70.40), log at
// most 0.83 ULP over the positive normals (0.8291 at 0.7000).
#pragma once

#include <limits>

namespace sljit::ref {

// exp's clamp: e^89 > FLT_MAX (so +inf), e^-104 < 2^-150 (half the smallest denormal, so 0);
// within it, n = roundeven(x·log2 e) ∈ [-150, 128] and both halves of the scaling stay in
// pow2i's range.
inline constexpr float kExpHigh = 89.0f;
inline constexpr float kExpLow = -104.0f;
inline constexpr float kLog2E = 1.44269504088896341f;
// ln2 = kLn2Hi + kLn2Lo + O(2^-32): Cephes' C1 = 355/512 and C2, exact binary values.
inline constexpr float kLn2Hi = 0.693359375f;
inline constexpr float kLn2Lo = -2.12194440e-4f;
// Cephes expf.c: e^r ≈ 1 + r + r²·P(r), P of degree 5 (highest coefficient first).
inline constexpr float kExpPoly[6] = {1.9875691500e-4f, 1.3981999507e-3f, 8.3334519073e-3f,
                                      4.1665795894e-2f, 1.6666665459e-1f, 5.0000001201e-1f};
// Cephes logf.c: log(1 + f) ≈ f - f²/2 + f³·Q(f), Q of degree 8 (highest first), f ∈ [√½-1, √2-1).
inline constexpr float kLogPoly[9] = {7.0376836292e-2f,  -1.1514610310e-1f, 1.1676998740e-1f,
                                      -1.2420140846e-1f, 1.4249322787e-1f,  -1.6668057665e-1f,
                                      2.0000714765e-1f,  -2.4999993993e-1f, 3.3333331174e-1f};
inline constexpr float kSqrtHalf = 0.707106781186547524f;

// The arithmetic A provides (trig.h's, plus): ne (IEEE: true with NaN); pow2i(n) = 2^n for an
// integral n ∈ [-126, 127]; exponent_field(x) = the biased exponent bits of x as a float
// (0..255); with_exponent(x, e) = x with its exponent bits replaced by e (sign and fraction kept).
template <class A> typename A::V exp_of(A& a, typename A::V x) {
    using V = typename A::V;
    // NaN fails both tests and goes on as kExpHigh; the last select gives it back.
    V c = a.sel(a.lt(x, a.k(kExpHigh)), x, a.k(kExpHigh));
    c = a.sel(a.gt(c, a.k(kExpLow)), c, a.k(kExpLow));
    V n = a.round_even(a.mul(c, a.k(kLog2E)));
    V r = a.sub(c, a.mul(n, a.k(kLn2Hi)));
    r = a.sub(r, a.mul(n, a.k(kLn2Lo)));
    V p = a.k(kExpPoly[0]);
    for (int i = 1; i < 6; ++i) p = a.add(a.mul(p, r), a.k(kExpPoly[i]));
    V e = a.add(a.add(a.mul(p, a.mul(r, r)), r), a.k(1.0f));
    // n ∈ [-150, 128]: ⌊n/2⌋ (exact: n is small) and the rest are each in [-75, 64].
    V n1 = a.floor(a.mul(n, a.k(0.5f)));
    V n2 = a.sub(n, n1);
    V y = a.mul(a.mul(e, a.pow2i(n1)), a.pow2i(n2));
    return a.sel(a.ne(x, x), x, y);
}

// x: a positive normal float or +inf.
template <class A> typename A::V log_of(A& a, typename A::V x) {
    using V = typename A::V;
    // x = m·2^(field - 126) with m ∈ [0.5, 1); below √½ use 2m and one less.
    V e = a.sub(a.exponent_field(x), a.k(126.0f));
    V m = a.with_exponent(x, 126);
    auto small = a.lt(m, a.k(kSqrtHalf));
    e = a.sel(small, a.sub(e, a.k(1.0f)), e);
    V f = a.sub(a.sel(small, a.add(m, m), m), a.k(1.0f));
    V z = a.mul(f, f);
    V q = a.k(kLogPoly[0]);
    for (int i = 1; i < 9; ++i) q = a.add(a.mul(q, f), a.k(kLogPoly[i]));
    V y = a.mul(a.mul(q, f), z);
    y = a.add(y, a.mul(e, a.k(kLn2Lo)));
    y = a.sub(y, a.mul(a.k(0.5f), z));
    V l = a.add(a.add(f, y), a.mul(e, a.k(kLn2Hi)));
    const float inf = std::numeric_limits<float>::infinity();
    return a.sel(a.lt(x, a.k(inf)), l, a.k(inf));
}

// sljit's float exp, and log of a positive normal float or +inf (ref::safe_log's input).
float exp_f(float x);
float log_f(float x);

} // namespace sljit::ref
