// SL's scalar and geometric math with the edge cases of SPEC.md ("Edge cases"): every
// function returns a number for finite input unless the true result overflows.
#pragma once

#include "runtime/ref/types.h"

namespace sljit::ref {

// Instantiated for float (what every backend must reproduce) and double (the reference for
// error figures). Transcendental values come from the C++ library in T; the edge-case rules
// around them are exact. NaN never comes out of a clamp: clamps map NaN to their lower bound
// (see max_nan_to_b), so sqrt(NaN) = 0, log(NaN) = log(smallest normal), acos(NaN) = π.

// --- scalar -----------------------------------------------------------------------------------
template <typename T> T safe_div(T a, T b);          // a / b; b == 0 gives 0
template <typename T> T safe_sqrt(T x);              // x ≤ 0 (or NaN) gives 0
template <typename T> T safe_inversesqrt(T x);       // 1 / sqrt(x); x ≤ 0 (or NaN) gives 0
template <typename T> T safe_pow(T x, T y);          // see math.cpp for the rules, in order
template <typename T> T safe_acos(T x);              // input clamped to [-1, 1]
template <typename T> T safe_asin(T x);              // input clamped to [-1, 1]
template <typename T> T safe_log(T x);               // input clamped to the smallest normal float
template <typename T> T safe_log(T x, T base);       // log(x) / log(base); base 1 gives 0
template <typename T> T safe_atan2(T y, T x);        // SL atan(y, x); both zero gives 0
template <typename T> T safe_mod(T a, T b);          // a - b·floor(a/b); b == 0 gives 0
template <typename T> T sign(T x);                   // -1, 0 or 1 (NaN gives 0)
template <typename T> T round_half_away(T x);        // SL round: halves away from zero
template <typename T> T step(T edge, T x);           // x < edge ? 0 : 1
template <typename T> T smoothstep(T e0, T e1, T x); // e0 == e1 behaves as step(e0, x)
template <typename T> T clamp(T x, T lo, T hi);      // x <= lo or NaN: lo; else min(x, hi)
template <typename T> T mix(T a, T b, T t);          // (1 - t)·a + t·b: exact at t = 0 and 1

// --- triples ----------------------------------------------------------------------------------
template <typename T> Vec3<T> clamp(const Vec3<T>& x, const Vec3<T>& lo, const Vec3<T>& hi);
template <typename T> Vec3<T> mix(const Vec3<T>& a, const Vec3<T>& b, T t);
template <typename T> Vec3<T> mix(const Vec3<T>& a, const Vec3<T>& b, const Vec3<T>& t);
template <typename T> T length(const Vec3<T>& v);
template <typename T> T distance(const Vec3<T>& a, const Vec3<T>& b);
// (0,0,0) when the squared length is below the smallest normal float (zero, denormal-length
// vectors, and anything whose squared length underflows) or NaN, or when a component is
// infinite. A finite vector whose squared length overflows is normalized after an exact
// scaling by 2^-64, so it still gives its unit direction.
template <typename T> Vec3<T> normalize(const Vec3<T>& v);
// N if -I·Nref ≥ 0, else -N (SPEC.md "Geometry"); the 2-argument form passes Ng as Nref.
template <typename T> Vec3<T> faceforward(const Vec3<T>& n, const Vec3<T>& i, const Vec3<T>& nref);
template <typename T> Vec3<T> reflect(const Vec3<T>& i, const Vec3<T>& n);
// RI Spec's refraction for unit I and N with eta = n(incident side) / n(entered side);
// total internal reflection gives (0,0,0).
template <typename T> Vec3<T> refract(const Vec3<T>& i, const Vec3<T>& n, T eta);

template <typename T> struct FresnelResult {
    T kr;      // reflected fraction, unpolarized light
    T kt;      // 1 - kr
    Vec3<T> r; // reflect(I, N)
    Vec3<T> t; // refract(I, N, eta): (0,0,0) under total internal reflection
};
template <typename T> FresnelResult<T> fresnel(const Vec3<T>& i, const Vec3<T>& n, T eta);

// Distance from q to the segment p0–p1; p0 == p1 gives distance(q, p0).
template <typename T> T ptlined(const Vec3<T>& p0, const Vec3<T>& p1, const Vec3<T>& q);
// Q rotated by angle radians about the axis through p0 along p1 - p0 (right-hand rule on the
// coordinates, Rodrigues' formula); an axis too short to normalize gives Q.
template <typename T>
Vec3<T> rotate(const Vec3<T>& q, T angle, const Vec3<T>& p0, const Vec3<T>& p1);

} // namespace sljit::ref
