// SL's scalar and geometric math with SPEC.md's edge cases; see math.h for the contracts.
#include "runtime/ref/math.h"

#include "runtime/ref/explog.h"
#include "runtime/ref/inverse_trig.h"
#include "runtime/ref/pow.h"

#include <cmath>
#include <type_traits>

namespace sljit::ref {

template <typename T> T safe_div(T a, T b) {
    return b == T(0) ? T(0) : a / b;
}

template <typename T> T safe_sqrt(T x) {
    return std::sqrt(max_nan_to_b(x, T(0)));
}

template <typename T> T safe_inversesqrt(T x) {
    return x > T(0) ? T(1) / std::sqrt(x) : T(0);
}

// The rules apply in this order:
//   y == 0                     -> 1  (even for x == 0 or NaN)
//   x == 0                     -> 0  (y > 0 is exact; y < 0 is a pole, given 0 like x/0)
//   x < 0, y not an integer    -> 0  (the real result does not exist)
//   otherwise                  -> std::pow(x, y)  (x < 0 with integer y keeps the sign rule)
// Float is sljit's own pow (pow.h, the same rules), which the JIT reproduces bit for bit;
// double keeps the library's, the accuracy reference.
template <typename T> T safe_pow(T x, T y) {
    if constexpr (std::is_same_v<T, float>) return pow_f(x, y);
    if (y == T(0)) return T(1);
    if (x == T(0)) return T(0);
    if (x < T(0) && std::floor(y) != y) return T(0);
    return std::pow(x, y);
}

// Float runs sljit's own asin, acos and atan2 (inverse_trig.h), which the JIT reproduces bit for
// bit; double keeps the library's.
template <typename T> T safe_acos(T x) {
    if constexpr (std::is_same_v<T, float>) return acos_f(clamp(x, T(-1), T(1)));
    else return std::acos(clamp(x, T(-1), T(1)));
}

template <typename T> T safe_asin(T x) {
    if constexpr (std::is_same_v<T, float>) return asin_f(clamp(x, T(-1), T(1)));
    else return std::asin(clamp(x, T(-1), T(1)));
}

// Float is sljit's own log (explog.h), which the JIT reproduces bit for bit; double keeps the
// library's, the accuracy reference.
template <typename T> T safe_log(T x) {
    const T clamped = max_nan_to_b(x, T(kSmallestNormal));
    if constexpr (std::is_same_v<T, float>) return log_f(clamped);
    else return std::log(clamped);
}

template <typename T> T safe_log(T x, T base) {
    return safe_div(safe_log(x), safe_log(base));
}

// Both zeros of either sign give 0: the direction is undefined, and std::atan2 would give
// ±π for a negative-zero x.
template <typename T> T safe_atan2(T y, T x) {
    if constexpr (std::is_same_v<T, float>) return atan2_f(y, x); // the same rule inside
    if (y == T(0) && x == T(0)) return T(0);
    return std::atan2(y, x);
}

template <typename T> T safe_mod(T a, T b) {
    if (b == T(0)) return T(0);
    return a - b * std::floor(a / b);
}

template <typename T> T sign(T x) {
    return x > T(0) ? T(1) : (x < T(0) ? T(-1) : T(0));
}

// std::round rounds halves away from zero without the double rounding of floor(x + 0.5)
// (which gets 0.49999997f wrong).
template <typename T> T round_half_away(T x) {
    return std::round(x);
}

template <typename T> T step(T edge, T x) {
    return x < edge ? T(0) : T(1);
}

// The two tests come first, so the division only runs with e0 ≤ x < e1, where e1 - e0 > 0:
// e0 == e1 therefore is step(e0, x). The polynomial is t·t·(3 - 2t), in that order.
template <typename T> T smoothstep(T e0, T e1, T x) {
    if (x < e0) return T(0);
    if (x >= e1) return T(1);
    T t = (x - e0) / (e1 - e0);
    return (t * t) * (T(3) - T(2) * t);
}

// RI Spec 3.2 §15.1: min if x < min, max if x > max, else x. The order matters when the
// bounds cross (min > max): x below min gives min (ARMan's smoke.sl ends its march on
// clamp(ss, 0.005, end - d) that way). NaN gives min.
template <typename T> T clamp(T x, T lo, T hi) {
    return x > lo ? min_nan_to_b(x, hi) : lo;
}

template <typename T> T mix(T a, T b, T t) {
    return (T(1) - t) * a + t * b;
}

template <typename T> Vec3<T> clamp(const Vec3<T>& x, const Vec3<T>& lo, const Vec3<T>& hi) {
    return {clamp(x.x, lo.x, hi.x), clamp(x.y, lo.y, hi.y), clamp(x.z, lo.z, hi.z)};
}

template <typename T> Vec3<T> mix(const Vec3<T>& a, const Vec3<T>& b, T t) {
    return {mix(a.x, b.x, t), mix(a.y, b.y, t), mix(a.z, b.z, t)};
}

template <typename T> Vec3<T> mix(const Vec3<T>& a, const Vec3<T>& b, const Vec3<T>& t) {
    return {mix(a.x, b.x, t.x), mix(a.y, b.y, t.y), mix(a.z, b.z, t.z)};
}

template <typename T> T length(const Vec3<T>& v) {
    return std::sqrt(dot(v, v));
}

template <typename T> T distance(const Vec3<T>& a, const Vec3<T>& b) {
    return length(a - b);
}

// Below the threshold the squared length has lost its precision (or is 0), so the quotient
// would be noise or NaN; a backend running with denormals flushed (FTZ/DAZ) still agrees on
// which vectors count as zero.
// The divisions are per component (not a multiply by 1/length) for the last bit.
// A squared length that overflows (|v| above about 1.8e19 in float) still has a direction:
// v is scaled by a power of two (exact) and measured again; if it still overflows (an
// infinite component) the result is (0,0,0) like any other length that is not a number.
// The scale, 2^-80 in float and 2^-640 in double (5/8 of the exponent range), keeps 3·max²
// finite and the square of the smallest overflowing length normal.
template <typename T> Vec3<T> normalize(const Vec3<T>& v) {
    constexpr T kInf = std::numeric_limits<T>::infinity();
    constexpr T kScale = std::is_same_v<T, float> ? T(0x1p-80) : T(0x1p-640);
    Vec3<T> w = v;
    T d = dot(w, w);
    if (d == kInf) {
        w = v * kScale;
        d = dot(w, w);
    }
    if (!(d >= T(kSmallestNormal)) || d == kInf) return {T(0), T(0), T(0)};
    T len = std::sqrt(d);
    return {w.x / len, w.y / len, w.z / len};
}

template <typename T> Vec3<T> faceforward(const Vec3<T>& n, const Vec3<T>& i, const Vec3<T>& nref) {
    return -dot(i, nref) >= T(0) ? n : -n;
}

template <typename T> Vec3<T> reflect(const Vec3<T>& i, const Vec3<T>& n) {
    T k = T(2) * dot(i, n);
    return i - k * n;
}

// RI Spec 3.2's refract: with d = I·N, k = 1 - eta²(1 - d²) is cos² of the refracted angle;
// the result is eta·I - (eta·d + sqrt(k))·N.
template <typename T> Vec3<T> refract(const Vec3<T>& i, const Vec3<T>& n, T eta) {
    T d = dot(i, n);
    T k = T(1) - (eta * eta) * (T(1) - d * d);
    if (k < T(0)) return {T(0), T(0), T(0)};
    T f = eta * d + std::sqrt(k);
    return eta * i - f * n;
}

// Fresnel's equations for a dielectric and unpolarized light (Hecht, Optics, §4.6.2):
// with c = cos θi, ct = cos θt and e = n1/n2 (eta), dividing the textbook amplitude ratios
// by n2 gives
//   rs = (e·c - ct) / (e·c + ct),   rp = (c - e·ct) / (c + e·ct),   Kr = (rs² + rp²) / 2.
// I and N are normalized here and c = |Î·N̂| (clamped to 1), so the side N faces does not
// matter; only eta² enters Snell's law, and |eta| is used in the ratios. Snell gives
// ct² = 1 - e²(1 - c²); below 0 is total internal reflection (Kr = 1). The divisions use
// safe_div: the only 0/0 is grazing incidence with |eta| = 1, an invisible interface (Kr 0).
// R and T are reflect(I, N) and refract(I, N, eta) of the arguments as given.
template <typename T> FresnelResult<T> fresnel(const Vec3<T>& i, const Vec3<T>& n, T eta) {
    T c = min_nan_to_b(std::fabs(dot(normalize(i), normalize(n))), T(1));
    T e = std::fabs(eta);
    T k = T(1) - (e * e) * (T(1) - c * c);
    T kr = T(1);
    if (k >= T(0)) {
        T ct = std::sqrt(k);
        T rs = safe_div(e * c - ct, e * c + ct);
        T rp = safe_div(c - e * ct, c + e * ct);
        kr = T(0.5) * (rs * rs + rp * rp);
    }
    return {kr, T(1) - kr, reflect(i, n), refract(i, n, eta)};
}

// The segment parameter of the closest point is clamped to [0, 1]; at either end the distance
// is taken to that end point directly, so the degenerate and end cases are exact.
template <typename T> T ptlined(const Vec3<T>& p0, const Vec3<T>& p1, const Vec3<T>& q) {
    Vec3<T> d = p1 - p0;
    T dd = dot(d, d);
    if (!(dd > T(0))) return distance(q, p0);
    T t = dot(q - p0, d) / dd;
    if (!(t > T(0))) return distance(q, p0);
    if (t >= T(1)) return distance(q, p1);
    return distance(q, p0 + t * d);
}

// Rodrigues: with unit axis k and v = Q - P0,
//   v' = v·cos a + (k × v)·sin a + k·((k·v)(1 - cos a)),   result P0 + v'
// summed in that order per component.
template <typename T>
Vec3<T> rotate(const Vec3<T>& q, T angle, const Vec3<T>& p0, const Vec3<T>& p1) {
    Vec3<T> axis = p1 - p0;
    if (!(dot(axis, axis) >= T(kSmallestNormal))) return q;
    Vec3<T> k = normalize(axis);
    Vec3<T> v = q - p0;
    T c = std::cos(angle);
    T s = std::sin(angle);
    T f = dot(k, v) * (T(1) - c);
    Vec3<T> kxv = cross(k, v);
    return {((v.x * c + kxv.x * s) + k.x * f) + p0.x, ((v.y * c + kxv.y * s) + k.y * f) + p0.y,
            ((v.z * c + kxv.z * s) + k.z * f) + p0.z};
}

#define SLJIT_REF_MATH(T)                                                                          \
    template T safe_div<T>(T, T);                                                                  \
    template T safe_sqrt<T>(T);                                                                    \
    template T safe_inversesqrt<T>(T);                                                             \
    template T safe_pow<T>(T, T);                                                                  \
    template T safe_acos<T>(T);                                                                    \
    template T safe_asin<T>(T);                                                                    \
    template T safe_log<T>(T);                                                                     \
    template T safe_log<T>(T, T);                                                                  \
    template T safe_atan2<T>(T, T);                                                                \
    template T safe_mod<T>(T, T);                                                                  \
    template T sign<T>(T);                                                                         \
    template T round_half_away<T>(T);                                                              \
    template T step<T>(T, T);                                                                      \
    template T smoothstep<T>(T, T, T);                                                             \
    template T clamp<T>(T, T, T);                                                                  \
    template T mix<T>(T, T, T);                                                                    \
    template Vec3<T> clamp<T>(const Vec3<T>&, const Vec3<T>&, const Vec3<T>&);                     \
    template Vec3<T> mix<T>(const Vec3<T>&, const Vec3<T>&, T);                                    \
    template Vec3<T> mix<T>(const Vec3<T>&, const Vec3<T>&, const Vec3<T>&);                       \
    template T length<T>(const Vec3<T>&);                                                          \
    template T distance<T>(const Vec3<T>&, const Vec3<T>&);                                        \
    template Vec3<T> normalize<T>(const Vec3<T>&);                                                 \
    template Vec3<T> faceforward<T>(const Vec3<T>&, const Vec3<T>&, const Vec3<T>&);               \
    template Vec3<T> reflect<T>(const Vec3<T>&, const Vec3<T>&);                                   \
    template Vec3<T> refract<T>(const Vec3<T>&, const Vec3<T>&, T);                                \
    template FresnelResult<T> fresnel<T>(const Vec3<T>&, const Vec3<T>&, T);                       \
    template T ptlined<T>(const Vec3<T>&, const Vec3<T>&, const Vec3<T>&);                         \
    template Vec3<T> rotate<T>(const Vec3<T>&, T, const Vec3<T>&, const Vec3<T>&);

SLJIT_REF_MATH(float)
SLJIT_REF_MATH(double)
#undef SLJIT_REF_MATH

} // namespace sljit::ref
