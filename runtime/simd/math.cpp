// SL's transcendental built-ins on SLEEF (exact tier: the 1.0-ULP functions, fast tier: the
// 3.5-ULP ones where SLEEF has them), with the edge-case rules of runtime/ref/math.cpp applied
// around them in the same order. sqrt and inversesqrt use the correctly rounded square root.
// Compiled once per SIMD target.
#include "runtime/ref/types.h"
#include "runtime/simd/families.h"
#include "runtime/simd/sleef_target.h"

namespace sljit::rt::HWY_NAMESPACE {
namespace {

constexpr bool is_fast(Precision p) {
    return p == Precision::Fast;
}

// b == 0 gives 0 (SL's x / 0).
inline VF safe_div(VF a, VF b) {
    return hn::IfThenZeroElse(b == hn::Zero(DF()), a / b);
}

// SLEEF's sin, cos and tan choose their argument reduction for the whole vector: a cheaper
// one when every lane is below 125 in magnitude, else a longer one (Payne-Hanek beyond 39000,
// chosen per lane). A lane's result would then change by an ULP with its neighbours' values.
// So each lane's reduction follows from its own argument: lanes below kSmallTrig (under
// SLEEF's 125) are evaluated with the others zeroed, the rest, when there are any, with the
// small ones replaced by 1e30, which always selects the per-lane long path.
constexpr float kSmallTrig = 100.0f;

template <VF (*F)(VF)> VF lane_independent_trig(VF x) {
    const MF small = hn::Abs(x) < splat(kSmallTrig);
    const VF r = F(hn::IfThenElseZero(small, x));
    if (hn::AllTrue(DF(), small)) return r;
    return hn::IfThenElse(small, r, F(hn::IfThenElse(small, splat(1e30f), x)));
}

template <Precision P> VF sl_sin(VF x) {
    return is_fast(P) ? lane_independent_trig<&sleef::sin_u35>(x)
                      : lane_independent_trig<&sleef::sin_u10>(x);
}
template <Precision P> VF sl_cos(VF x) {
    return is_fast(P) ? lane_independent_trig<&sleef::cos_u35>(x)
                      : lane_independent_trig<&sleef::cos_u10>(x);
}
template <Precision P> VF sl_tan(VF x) {
    return is_fast(P) ? lane_independent_trig<&sleef::tan_u35>(x)
                      : lane_independent_trig<&sleef::tan_u10>(x);
}
// acos and asin clamp their input to [-1, 1] (NaN gives -1).
template <Precision P> VF sl_asin(VF x) {
    x = clamp(x, splat(-1.0f), splat(1.0f));
    return is_fast(P) ? sleef::asin_u35(x) : sleef::asin_u10(x);
}
template <Precision P> VF sl_acos(VF x) {
    x = clamp(x, splat(-1.0f), splat(1.0f));
    return is_fast(P) ? sleef::acos_u35(x) : sleef::acos_u10(x);
}
template <Precision P> VF sl_atan(VF x) {
    return is_fast(P) ? sleef::atan_u35(x) : sleef::atan_u10(x);
}
// atan(y, x): both zero (either sign) gives 0.
template <Precision P> VF sl_atan2(VF y, VF x) {
    VF r = is_fast(P) ? sleef::atan2_u35(y, x) : sleef::atan2_u10(y, x);
    const VF zero = hn::Zero(DF());
    return hn::IfThenZeroElse(hn::And(y == zero, x == zero), r);
}
// SLEEF has exp and pow at 1.0 ULP only: both tiers use them.
template <Precision> VF sl_exp(VF x) {
    return sleef::exp_u10(x);
}
// log clamps its input to the smallest normal float (NaN included).
template <Precision P> VF sl_log(VF x) {
    x = max_nan_to_b(x, splat(ref::kSmallestNormal));
    return is_fast(P) ? sleef::log_u35(x) : sleef::log_u10(x);
}
template <Precision P> VF sl_log_base(VF x, VF base) {
    return safe_div(sl_log<P>(x), sl_log<P>(base));
}
// ref::safe_pow's rules in order: y == 0 gives 1, then x == 0 gives 0, then x < 0 with a
// non-integer y gives 0, else pow (which keeps the sign rule for x < 0, integer y).
template <Precision> VF sl_pow(VF x, VF y) {
    const VF zero = hn::Zero(DF());
    VF r = sleef::pow_u10(x, y);
    // Not (floor(y) == y) rather than floor(y) != y: the vector != is ordered (false for a NaN
    // y) while C++'s is not, and the reference gives pow(x < 0, NaN) = 0.
    MF non_integer = hn::Not(hn::Floor(y) == y);
    r = hn::IfThenZeroElse(hn::And(x < zero, non_integer), r);
    r = hn::IfThenZeroElse(x == zero, r);
    return hn::IfThenElse(y == zero, splat(1.0f), r);
}
// sqrt(x ≤ 0 or NaN) = 0: the input is clamped to 0 first, as the reference does.
template <Precision> VF sl_sqrt(VF x) {
    return hn::Sqrt(max_nan_to_b(x, hn::Zero(DF())));
}
// Newton steps the fast inversesqrt takes after the hardware estimate: x86's rsqrtps (12
// bits) and AVX-512's rsqrt14 need one to reach float precision, NEON's frsqrte (8 bits) two.
constexpr int kRsqrtNewtonSteps = HWY_TARGET == HWY_NEON ? 2 : 1;

// 1/sqrt(x), x ≤ 0 (or NaN) gives 0. The fast tier refines the hardware estimate with
// Newton steps r' = r·(1.5 - 0.5·x·r²); the estimate treats denormals as 0, so those are
// scaled by 2^24 first and the result by 2^12.
template <Precision P> VF sl_inversesqrt(VF x) {
    MF positive = x > hn::Zero(DF());
    VF safe = hn::IfThenElse(positive, x, splat(1.0f));
    VF r;
    if constexpr (is_fast(P)) {
        MF denormal = safe < splat(ref::kSmallestNormal);
        safe = hn::IfThenElse(denormal, safe * splat(0x1p24f), safe);
        r = hn::ApproximateReciprocalSqrt(safe);
        const VF half_x = splat(0.5f) * safe;
        for (int i = 0; i < kRsqrtNewtonSteps; ++i)
            r = r * hn::NegMulAdd(half_x, r * r, splat(1.5f));
        r = hn::IfThenElse(denormal, r * splat(0x1p12f), r);
        r = hn::IfThenElseZero(hn::IsFinite(safe), r); // 1/sqrt(inf) = 0, not 0·inf
    } else {
        r = splat(1.0f) / hn::Sqrt(safe);
    }
    return hn::IfThenElseZero(positive, r);
}

template <VF (*F)(VF)> void unary_kernel(const float* in, float* out) {
    store_result(out, 0, F(load_arg(in, 0)));
}
template <VF (*F)(VF, VF)> void binary_kernel(const float* in, float* out) {
    store_result(out, 0, F(load_arg(in, 0), load_arg(in, 1)));
}

#define SLJIT_ADD_UNARY(t, name, fn)                                                               \
    add_named(t, name, "f", 'f', &unary_kernel<&fn<Precision::Exact>>,                             \
              &unary_kernel<&fn<Precision::Fast>>)
#define SLJIT_ADD_BINARY(t, name, fn)                                                              \
    add_named(t, name, "ff", 'f', &binary_kernel<&fn<Precision::Exact>>,                           \
              &binary_kernel<&fn<Precision::Fast>>)

} // namespace

void add_math_kernels(TargetTable& t) {
    SLJIT_ADD_UNARY(t, "sin", sl_sin);
    SLJIT_ADD_UNARY(t, "cos", sl_cos);
    SLJIT_ADD_UNARY(t, "tan", sl_tan);
    SLJIT_ADD_UNARY(t, "asin", sl_asin);
    SLJIT_ADD_UNARY(t, "acos", sl_acos);
    SLJIT_ADD_UNARY(t, "atan", sl_atan);
    SLJIT_ADD_BINARY(t, "atan", sl_atan2);
    SLJIT_ADD_UNARY(t, "exp", sl_exp);
    SLJIT_ADD_UNARY(t, "log", sl_log);
    SLJIT_ADD_BINARY(t, "log", sl_log_base);
    SLJIT_ADD_BINARY(t, "pow", sl_pow);
    SLJIT_ADD_UNARY(t, "sqrt", sl_sqrt);
    SLJIT_ADD_UNARY(t, "inversesqrt", sl_inversesqrt);
}

#undef SLJIT_ADD_UNARY
#undef SLJIT_ADD_BINARY

} // namespace sljit::rt::HWY_NAMESPACE
