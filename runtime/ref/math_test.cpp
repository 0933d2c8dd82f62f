// SPEC.md's edge-case table, one test per row, in float and double; then the geometric
// built-ins (normalize, faceforward, reflect, refract, fresnel, ptlined, rotate).
#include "runtime/ref/math.h"

#include <vector>

#include "runtime/ref/test_util.h"

namespace sljit::ref {
namespace {

using test::expect_near_vec;
using test::finite_vec;
using test::kTightTol;

template <typename T> class RefMath : public ::testing::Test {};
TYPED_TEST_SUITE(RefMath, test::FloatTypes);

constexpr double kPi = 3.14159265358979323846;

// Finite values of every kind: zeros of both signs, denormals, tiny, unit, huge.
template <typename T> std::vector<T> special_values() {
    using L = std::numeric_limits<T>;
    std::vector<T> v = {T(0),
                        -T(0),
                        L::denorm_min(),
                        -L::denorm_min(),
                        T(kSmallestNormal),
                        T(1e-30),
                        T(-1e-30),
                        T(0.5),
                        T(-0.5),
                        T(1),
                        T(-1),
                        T(2.5),
                        T(-2.5),
                        T(3),
                        T(-3),
                        T(1e30),
                        T(-1e30),
                        L::max(),
                        L::lowest()};
    return v;
}

TYPED_TEST(RefMath, DivisionByZeroIsZero) {
    using T = TypeParam;
    EXPECT_EQ(safe_div(T(1), T(0)), T(0));
    EXPECT_EQ(safe_div(T(-3), -T(0)), T(0));
    EXPECT_EQ(safe_div(T(0), T(0)), T(0));
    EXPECT_EQ(safe_div(T(6), T(3)), T(2));
    for (T a : special_values<T>())
        for (T b : special_values<T>())
            EXPECT_FALSE(std::isnan(safe_div(a, b))) << a << " / " << b;
}

TYPED_TEST(RefMath, SqrtOfNegativeIsZero) {
    using T = TypeParam;
    EXPECT_EQ(safe_sqrt(T(-1)), T(0));
    EXPECT_EQ(safe_sqrt(T(-1e30)), T(0));
    EXPECT_EQ(safe_sqrt(-T(0)), T(0));
    EXPECT_EQ(safe_sqrt(T(4)), T(2));
    EXPECT_EQ(safe_sqrt(std::numeric_limits<T>::quiet_NaN()), T(0));
}

TYPED_TEST(RefMath, InversesqrtOfNonPositiveIsZero) {
    using T = TypeParam;
    EXPECT_EQ(safe_inversesqrt(T(0)), T(0));
    EXPECT_EQ(safe_inversesqrt(-T(0)), T(0));
    EXPECT_EQ(safe_inversesqrt(T(-4)), T(0));
    EXPECT_EQ(safe_inversesqrt(T(4)), T(0.5));
    // The smallest denormal's inverse square root is large but finite.
    EXPECT_TRUE(std::isfinite(safe_inversesqrt(std::numeric_limits<T>::denorm_min())));
}

TYPED_TEST(RefMath, PowRules) {
    using T = TypeParam;
    EXPECT_EQ(safe_pow(T(-2), T(0.5)), T(0)); // negative base, non-integer exponent
    EXPECT_EQ(safe_pow(T(-8), T(1) / T(3)), T(0));
    EXPECT_EQ(safe_pow(T(-2), T(3)), T(-8)); // integer exponents keep the sign rule
    EXPECT_EQ(safe_pow(T(-2), T(2)), T(4));
    EXPECT_EQ(safe_pow(T(-2), T(-1)), T(-0.5));
    for (T x : {T(0), T(-3), T(5), std::numeric_limits<T>::quiet_NaN()})
        EXPECT_EQ(safe_pow(x, T(0)), T(1)) << x;
    EXPECT_EQ(safe_pow(T(0), T(2)), T(0));
    EXPECT_EQ(safe_pow(T(0), T(1e-3)), T(0));
    EXPECT_EQ(safe_pow(T(0), T(-1)), T(0)); // the pole, like x / 0
    EXPECT_EQ(safe_pow(T(2), T(10)), T(1024));
    for (T a : special_values<T>())
        for (T b : special_values<T>())
            EXPECT_FALSE(std::isnan(safe_pow(a, b))) << a << " ^ " << b;
}

TYPED_TEST(RefMath, AcosAsinClampTheirInput) {
    using T = TypeParam;
    EXPECT_EQ(safe_acos(T(2)), T(0));
    EXPECT_NEAR(safe_acos(T(-2)), T(kPi), kTightTol<T>);
    EXPECT_NEAR(safe_asin(T(1.5)), T(kPi / 2), kTightTol<T>);
    EXPECT_NEAR(safe_asin(T(-7)), T(-kPi / 2), kTightTol<T>);
    EXPECT_EQ(safe_asin(T(0)), T(0));
    for (T x : special_values<T>()) {
        EXPECT_FALSE(std::isnan(safe_acos(x))) << x;
        EXPECT_FALSE(std::isnan(safe_asin(x))) << x;
    }
}

TYPED_TEST(RefMath, LogClampsToSmallestNormalFloat) {
    using T = TypeParam;
    // log(FLT_MIN) = -126·ln 2 = -87.3365…, in both precisions.
    const T floor_log = T(-126.0 * 0.69314718055994530942);
    EXPECT_NEAR(safe_log(T(0)), floor_log, T(1e-4));
    EXPECT_EQ(safe_log(T(0)), safe_log(T(-5)));
    EXPECT_EQ(safe_log(T(0)), safe_log(std::numeric_limits<T>::denorm_min()));
    EXPECT_EQ(safe_log(T(1)), T(0));
    EXPECT_NEAR(safe_log(T(8), T(2)), T(3), kTightTol<T> * 4);
    EXPECT_EQ(safe_log(T(8), T(1)), T(0)); // log base 1 divides by zero
    EXPECT_TRUE(std::isfinite(safe_log(T(0), T(10))));
    EXPECT_TRUE(std::isfinite(safe_log(T(10), T(0))));
    for (T a : special_values<T>())
        for (T b : special_values<T>())
            EXPECT_FALSE(std::isnan(safe_log(a, b))) << a << " log " << b;
}

TYPED_TEST(RefMath, Atan2OfZerosIsZero) {
    using T = TypeParam;
    EXPECT_EQ(safe_atan2(T(0), T(0)), T(0));
    EXPECT_EQ(safe_atan2(-T(0), -T(0)), T(0));
    EXPECT_EQ(safe_atan2(T(0), -T(0)), T(0));
    EXPECT_NEAR(safe_atan2(T(1), T(0)), T(kPi / 2), kTightTol<T>);
    EXPECT_NEAR(safe_atan2(T(0), T(-1)), T(kPi), kTightTol<T>);
    for (T a : special_values<T>())
        for (T b : special_values<T>())
            EXPECT_FALSE(std::isnan(safe_atan2(a, b))) << a << ", " << b;
}

TYPED_TEST(RefMath, ModByZeroIsZeroElseFloorRule) {
    using T = TypeParam;
    EXPECT_EQ(safe_mod(T(5), T(0)), T(0));
    EXPECT_EQ(safe_mod(T(-5), -T(0)), T(0));
    EXPECT_EQ(safe_mod(T(-1), T(3)), T(2)); // the sign follows b, unlike fmod
    EXPECT_EQ(safe_mod(T(7), T(-3)), T(-2));
    EXPECT_EQ(safe_mod(T(5.5), T(2)), T(1.5));
    for (T a : special_values<T>())
        for (T b : special_values<T>())
            EXPECT_FALSE(std::isnan(safe_mod(a, b))) << a << " mod " << b;
}

TYPED_TEST(RefMath, SignRoundStep) {
    using T = TypeParam;
    EXPECT_EQ(sign(T(-3)), T(-1));
    EXPECT_EQ(sign(T(0)), T(0));
    EXPECT_EQ(sign(-T(0)), T(0));
    EXPECT_EQ(sign(T(1e-30)), T(1));
    EXPECT_EQ(round_half_away(T(0.5)), T(1));
    EXPECT_EQ(round_half_away(T(-0.5)), T(-1));
    EXPECT_EQ(round_half_away(T(2.5)), T(3));
    EXPECT_EQ(round_half_away(T(-2.5)), T(-3));
    // The largest value below 1/2 rounds down (floor(x + 0.5) would give 1 in float).
    EXPECT_EQ(round_half_away(std::nextafter(T(0.5), T(0))), T(0));
    EXPECT_EQ(step(T(1), T(1)), T(1));
    EXPECT_EQ(step(T(1), std::nextafter(T(1), T(0))), T(0));
}

TYPED_TEST(RefMath, SmoothstepAndItsDegenerateEdge) {
    using T = TypeParam;
    EXPECT_EQ(smoothstep(T(0), T(1), T(-1)), T(0));
    EXPECT_EQ(smoothstep(T(0), T(1), T(1)), T(1));
    EXPECT_EQ(smoothstep(T(0), T(1), T(0.5)), T(0.5));
    EXPECT_EQ(smoothstep(T(0), T(1), T(0.25)), T(0.15625)); // 1/16 · (3 - 1/2)
    // e0 == e1 is step(e0, x): no 0/0.
    EXPECT_EQ(smoothstep(T(2), T(2), T(1.9)), T(0));
    EXPECT_EQ(smoothstep(T(2), T(2), T(2)), T(1));
    EXPECT_EQ(smoothstep(T(2), T(2), T(3)), T(1));
    T prev = T(0);
    for (int i = 0; i <= 1000; ++i) {
        T v = smoothstep(T(-1), T(3), T(-2) + T(i) * T(0.006));
        EXPECT_GE(v, prev);
        prev = v;
    }
}

TYPED_TEST(RefMath, ClampAndMix) {
    using T = TypeParam;
    EXPECT_EQ(clamp(T(5), T(0), T(1)), T(1));
    EXPECT_EQ(clamp(T(-5), T(0), T(1)), T(0));
    EXPECT_EQ(clamp(T(0.25), T(0), T(1)), T(0.25));
    EXPECT_EQ(clamp(std::numeric_limits<T>::quiet_NaN(), T(0), T(1)), T(0));
    // Crossed bounds follow the spec's order (min if below min, else max if above max).
    EXPECT_EQ(clamp(T(0.001), T(0.005), T(0)), T(0.005));
    EXPECT_EQ(clamp(T(0.5), T(0.005), T(0)), T(0));
    EXPECT_EQ(clamp(std::numeric_limits<T>::quiet_NaN(), T(2), T(1)), T(2));
    // (1 - t)a + tb is exact at both ends, whatever a and b are.
    EXPECT_EQ(mix(T(0.1), T(0.7), T(0)), T(0.1));
    EXPECT_EQ(mix(T(0.1), T(0.7), T(1)), T(0.7));
    EXPECT_EQ(mix(T(2), T(4), T(0.5)), T(3));
    Vec3<T> a{T(0), T(1), T(2)}, b{T(2), T(3), T(4)};
    EXPECT_EQ(mix(a, b, T(0.5)), (Vec3<T>{T(1), T(2), T(3)}));
    EXPECT_EQ(mix(a, b, Vec3<T>{T(0), T(1), T(0.5)}), (Vec3<T>{T(0), T(3), T(3)}));
    EXPECT_EQ(
        clamp(Vec3<T>{T(-1), T(0.5), T(9)}, Vec3<T>{T(0), T(0), T(0)}, Vec3<T>{T(1), T(1), T(1)}),
        (Vec3<T>{T(0), T(0.5), T(1)}));
}

TYPED_TEST(RefMath, NormalizeOfZeroAndDenormalLengthIsZero) {
    using T = TypeParam;
    const Vec3<T> zero{T(0), T(0), T(0)};
    EXPECT_EQ(normalize(zero), zero);
    EXPECT_EQ(normalize(Vec3<T>{std::numeric_limits<T>::denorm_min(), T(0), T(0)}), zero);
    // Length 1e-30 is a normal number in both types, but its square is not a normal float:
    // the same (0,0,0) in double keeps the double reference equal to the float function.
    EXPECT_EQ(normalize(Vec3<T>{T(1e-30), T(-1e-30), T(0)}), zero);
    EXPECT_EQ(normalize(Vec3<T>{std::numeric_limits<T>::quiet_NaN(), T(0), T(0)}), zero);
    expect_near_vec(normalize(Vec3<T>{T(3), T(0), T(-4)}), Vec3<T>{T(0.6), T(0), T(-0.8)},
                    kTightTol<T>);
    EXPECT_NEAR(length(normalize(Vec3<T>{T(1e-15), T(2e-15), T(3e-15)})), T(1), kTightTol<T>);
    EXPECT_EQ(length(Vec3<T>{T(3), T(4), T(0)}), T(5));
    EXPECT_EQ(distance(Vec3<T>{T(1), T(1), T(1)}, Vec3<T>{T(1), T(4), T(5)}), T(5));
}

// A finite vector whose squared length overflows T still has a direction: the largest
// finite vectors normalize to unit length (found by tests/stability: float gave (0,0,0)).
TYPED_TEST(RefMath, NormalizeOfHugeVectorIsUnit) {
    using T = TypeParam;
    using L = std::numeric_limits<T>;
    const T big = L::max() / T(2);
    expect_near_vec(normalize(Vec3<T>{big * T(0.6), T(0), -big * T(0.8)}),
                    Vec3<T>{T(0.6), T(0), T(-0.8)}, kTightTol<T>);
    expect_near_vec(normalize(Vec3<T>{L::max(), L::max(), T(1)}),
                    Vec3<T>{T(0.70710678118654752), T(0.70710678118654752), T(0)}, kTightTol<T>);
    EXPECT_EQ(normalize(Vec3<T>{L::max(), T(0), T(0)}), (Vec3<T>{T(1), T(0), T(0)}));
    // Not finite: (0,0,0), never NaN.
    const Vec3<T> zero{T(0), T(0), T(0)};
    EXPECT_EQ(normalize(Vec3<T>{L::infinity(), T(1), T(0)}), zero);
    EXPECT_EQ(normalize(Vec3<T>{-L::infinity(), L::infinity(), T(0)}), zero);
}

TYPED_TEST(RefMath, FaceforwardReflect) {
    using T = TypeParam;
    Vec3<T> n{T(0), T(0), T(1)};
    EXPECT_EQ(faceforward(n, Vec3<T>{T(0), T(0), T(-1)}, n), n);
    EXPECT_EQ(faceforward(n, Vec3<T>{T(0), T(0), T(1)}, n), -n);
    EXPECT_EQ(faceforward(n, Vec3<T>{T(1), T(0), T(0)}, n), n); // -I·Nref = 0 counts as facing
    EXPECT_EQ(reflect(Vec3<T>{T(1), T(-1), T(0)}, Vec3<T>{T(0), T(1), T(0)}),
              (Vec3<T>{T(1), T(1), T(0)}));
}

TYPED_TEST(RefMath, RefractAndTotalInternalReflection) {
    using T = TypeParam;
    Vec3<T> n{T(0), T(0), T(1)};
    // Normal incidence passes straight through.
    expect_near_vec(refract(Vec3<T>{T(0), T(0), T(-1)}, n, T(1) / T(1.5)),
                    Vec3<T>{T(0), T(0), T(-1)}, kTightTol<T>);
    // Snell: sin θt = eta sin θi at 45° into glass.
    Vec3<T> i = normalize(Vec3<T>{T(1), T(0), T(-1)});
    Vec3<T> t = refract(i, n, T(1) / T(1.5));
    EXPECT_NEAR(t.x, T(std::sqrt(0.5) / 1.5), kTightTol<T> * 4);
    EXPECT_NEAR(length(t), T(1), kTightTol<T> * 4);
    // From glass to air beyond the critical angle: (0,0,0).
    Vec3<T> grazing = normalize(Vec3<T>{T(1), T(0), T(-0.2)});
    EXPECT_EQ(refract(grazing, n, T(1.5)), (Vec3<T>{T(0), T(0), T(0)}));
}

TYPED_TEST(RefMath, FresnelUnpolarized) {
    using T = TypeParam;
    Vec3<T> n{T(0), T(0), T(1)};
    Vec3<T> down{T(0), T(0), T(-1)};
    // Normal incidence: Kr = ((n1 - n2)/(n1 + n2))² = 0.04 for air to glass (1.5).
    FresnelResult<T> f = fresnel(down, n, T(1) / T(1.5));
    EXPECT_NEAR(f.kr, T(0.04), kTightTol<T> * 4);
    EXPECT_EQ(f.kr + f.kt, T(1));
    EXPECT_EQ(f.r, reflect(down, n));
    EXPECT_EQ(f.t, refract(down, n, T(1) / T(1.5)));
    // Matched indices: an invisible interface reflects nothing, at any angle, even grazing.
    EXPECT_NEAR(fresnel(normalize(Vec3<T>{T(1), T(0), T(-1)}), n, T(1)).kr, T(0), kTightTol<T>);
    EXPECT_EQ(fresnel(Vec3<T>{T(1), T(0), T(0)}, n, T(1)).kr, T(0));
    // Grazing incidence into glass reflects everything.
    EXPECT_NEAR(fresnel(Vec3<T>{T(1), T(0), T(0)}, n, T(1) / T(1.5)).kr, T(1), kTightTol<T>);
    // Total internal reflection: Kr = 1, Kt = 0, T = (0,0,0).
    FresnelResult<T> tir = fresnel(normalize(Vec3<T>{T(1), T(0), T(-0.2)}), n, T(1.5));
    EXPECT_EQ(tir.kr, T(1));
    EXPECT_EQ(tir.kt, T(0));
    EXPECT_EQ(tir.t, (Vec3<T>{T(0), T(0), T(0)}));
    // Brewster's angle (tan θB = n2/n1): rp = 0, so Kr = rs²/2 there; rs at θB is
    // (cos θi - n cos θt)/(cos θi + n cos θt) with n = 1.5.
    double thb = std::atan(1.5), tht = std::asin(std::sin(thb) / 1.5);
    double rs = (std::cos(thb) - 1.5 * std::cos(tht)) / (std::cos(thb) + 1.5 * std::cos(tht));
    Vec3<T> ib{T(std::sin(thb)), T(0), T(-std::cos(thb))};
    EXPECT_NEAR(fresnel(ib, n, T(1) / T(1.5)).kr, T(0.5 * rs * rs), T(1e-6));
    // The side N faces does not matter; degenerate vectors give numbers.
    EXPECT_EQ(fresnel(down, -n, T(1) / T(1.5)).kr, f.kr);
    FresnelResult<T> z = fresnel(Vec3<T>{T(0), T(0), T(0)}, Vec3<T>{T(0), T(0), T(0)}, T(0));
    EXPECT_TRUE(std::isfinite(z.kr) && std::isfinite(z.kt) && finite_vec(z.r) && finite_vec(z.t));
    // Kr stays in [0, 1] over a sweep of angles and indices.
    for (int a = 0; a <= 90; ++a)
        for (T eta : {T(0.3), T(0.67), T(1), T(1.5), T(3)}) {
            double th = a * kPi / 180;
            T kr = fresnel(Vec3<T>{T(std::sin(th)), T(0), T(-std::cos(th))}, n, eta).kr;
            EXPECT_GE(kr, T(0));
            EXPECT_LE(kr, T(1));
        }
}

TYPED_TEST(RefMath, PtlinedDistanceToSegment) {
    using T = TypeParam;
    Vec3<T> p0{T(0), T(0), T(0)}, p1{T(2), T(0), T(0)};
    EXPECT_EQ(ptlined(p0, p1, Vec3<T>{T(1), T(3), T(0)}), T(3));  // beside the middle
    EXPECT_EQ(ptlined(p0, p1, Vec3<T>{T(-3), T(4), T(0)}), T(5)); // past p0: to p0
    EXPECT_EQ(ptlined(p0, p1, Vec3<T>{T(5), T(0), T(4)}), T(5));  // past p1: to p1
    EXPECT_EQ(ptlined(p0, p0, Vec3<T>{T(0), T(3), T(4)}), T(5));  // P0 == P1
    EXPECT_EQ(ptlined(p1, p1, p1), T(0));
}

TYPED_TEST(RefMath, RotateRodrigues) {
    using T = TypeParam;
    Vec3<T> o{T(0), T(0), T(0)}, z{T(0), T(0), T(1)};
    // SPEC.md's example: rotate((1,0,0), π/2, (0,0,0), (0,0,1)) = (0,1,0); cos(π/2) in T is
    // not exactly 0, hence the tolerance.
    expect_near_vec(rotate(Vec3<T>{T(1), T(0), T(0)}, T(kPi / 2), o, z), Vec3<T>{T(0), T(1), T(0)},
                    kTightTol<T>);
    // Zero-length axis: Q unchanged.
    Vec3<T> q{T(1), T(2), T(3)};
    EXPECT_EQ(rotate(q, T(1), q, q), q);
    EXPECT_EQ(rotate(q, T(1), o, Vec3<T>{T(1e-30), T(0), T(0)}), q);
    // About an off-origin axis: the distance to the axis and the position along it stay.
    Vec3<T> a{T(1), T(1), T(0)}, b{T(1), T(1), T(5)};
    Vec3<T> r = rotate(Vec3<T>{T(3), T(1), T(2)}, T(kPi), a, b);
    expect_near_vec(r, Vec3<T>{T(-1), T(1), T(2)}, kTightTol<T> * 4);
    EXPECT_EQ(rotate(q, T(0), a, b), q);
}

} // namespace
} // namespace sljit::ref
