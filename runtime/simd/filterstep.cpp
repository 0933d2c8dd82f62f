// filterstep(): step(edge, x) convolved with a box, triangle, Catmull-Rom or Gaussian filter,
// the closed forms of runtime/ref/filterstep.cpp in the same order (bit-exact except the
// Gaussian's erf, which is SLEEF's). Compiled once per SIMD target.
#include "runtime/simd/families.h"
#include "runtime/simd/sleef_target.h"

namespace sljit::rt::HWY_NAMESPACE {
namespace {

using ref::StepFilter;

VF box_step(VF s) {
    return clamp(s + splat(0.5f), hn::Zero(DF()), splat(1.0f));
}

// The reference's tests in priority order (v ≤ -1, v ≥ 1, v < 0) become selects applied in
// reverse, so a NaN v falls through to the last formula as it does there.
VF triangle_step(VF s) {
    VF v = splat(2.0f) * s;
    VF lower = splat(1.0f) + v, upper = splat(1.0f) - v;
    VF r = splat(1.0f) - splat(0.5f) * (upper * upper);
    r = hn::IfThenElse(v < hn::Zero(DF()), splat(0.5f) * (lower * lower), r);
    r = hn::IfThenElse(v >= splat(1.0f), splat(1.0f), r);
    return hn::IfThenElse(v <= splat(-1.0f), hn::Zero(DF()), r);
}

// F = clamp(1/2 ± G(min(|4s|, 1)), 0, 1), G(a) = ((3/8·a - 5/6)·a²)·a + a; the fast tier
// fuses the two multiply-adds.
template <Precision P> VF catmull_rom_step(VF s) {
    VF a = min_nan_to_b(hn::Abs(splat(4.0f) * s), splat(1.0f));
    const VF five_sixths = splat(float(5.0 / 6.0));
    VF g = P == Precision::Fast
               ? hn::MulAdd(hn::MulAdd(splat(0.375f), a, hn::Neg(five_sixths)) * (a * a), a, a)
               : ((splat(0.375f) * a - five_sixths) * (a * a)) * a + a;
    VF f = hn::IfThenElse(s < hn::Zero(DF()), splat(0.5f) - g, splat(0.5f) + g);
    return clamp(f, hn::Zero(DF()), splat(1.0f));
}

// erf for the fast tier: Abramowitz & Stegun 7.1.26 (Handbook of Mathematical Functions,
// after Hastings), erf(x) = 1 - (a1·t + … + a5·t^5)·exp(-x²), t = 1/(1 + p·x) for x ≥ 0, odd
// in x, absolute error below 1.5e-7; SLEEF's erf is several times slower on AVX2.
VF erf_abramowitz_stegun(VF x) {
    const VF ax = hn::Abs(x);
    const VF t = splat(1.0f) / hn::MulAdd(splat(0.3275911f), ax, splat(1.0f));
    VF poly = hn::MulAdd(splat(1.061405429f), t, splat(-1.453152027f));
    poly = hn::MulAdd(poly, t, splat(1.421413741f));
    poly = hn::MulAdd(poly, t, splat(-0.284496736f));
    poly = hn::MulAdd(poly, t, splat(0.254829592f));
    const VF e = hn::NegMulAdd(poly * t, sleef::exp_u10(hn::Neg(ax * ax)), splat(1.0f));
    return hn::CopySign(e, x);
}

// F = 1/2 + erf(√2·v) / (2·erf(√2)) inside the support, exactly 0 and 1 outside.
template <Precision P> VF gaussian_step(VF s) {
    VF v = splat(2.0f) * s;
    constexpr double kSqrt2 = 1.4142135623730950488;
    constexpr double kHalfInvErfSqrt2 = 0.5 / 0.95449973610364158560; // 1 / (2·erf(√2))
    const VF x = splat(float(kSqrt2)) * v;
    const VF erf = P == Precision::Fast ? erf_abramowitz_stegun(x) : sleef::erf_u10(x);
    VF r = splat(0.5f) + erf * splat(float(kHalfInvErfSqrt2));
    r = hn::IfThenElse(v >= splat(1.0f), splat(1.0f), r);
    return hn::IfThenElse(v <= splat(-1.0f), hn::Zero(DF()), r);
}

// ref::filterstep_centered: below a width of 1e-8·(|c| + 1) (or NaN) the plain step.
template <StepFilter F, Precision P> VF filterstep_centered(VF edge, VF c, VF w) {
    MF wide = w >= splat(1e-8f) * (hn::Abs(c) + splat(1.0f));
    VF s = (c - edge) / w;
    VF r;
    if constexpr (F == StepFilter::kBox)
        r = box_step(s);
    else if constexpr (F == StepFilter::kTriangle)
        r = triangle_step(s);
    else if constexpr (F == StepFilter::kCatmullRom)
        r = catmull_rom_step<P>(s);
    else
        r = gaussian_step<P>(s);
    VF step = hn::IfThenElseZero(hn::Not(c < edge), splat(1.0f));
    return hn::IfThenElse(wide, r, step);
}

// in: edge, c, w.
template <StepFilter F, Precision P> void centered_kernel(const float* in, float* out) {
    store_result(out, 0,
                 filterstep_centered<F, P>(load_arg(in, 0), load_arg(in, 1), load_arg(in, 2)));
}

// in: edge, s1, s2, width: c = (s1 + s2)/2, w = |s2 - s1|·width.
template <StepFilter F, Precision P> void interval_kernel(const float* in, float* out) {
    VF s1 = load_arg(in, 1), s2 = load_arg(in, 2);
    VF c = splat(0.5f) * (s1 + s2);
    VF w = hn::Abs(s2 - s1) * load_arg(in, 3);
    store_result(out, 0, filterstep_centered<F, P>(load_arg(in, 0), c, w));
}

template <StepFilter F> void add_filter(TargetTable& t) {
    const int f = static_cast<int>(F);
    t.filterstep[f][0] = &interval_kernel<F, Precision::Exact>;
    t.filterstep[f][1] = &interval_kernel<F, Precision::Fast>;
    t.filterstep_centered[f][0] = &centered_kernel<F, Precision::Exact>;
    t.filterstep_centered[f][1] = &centered_kernel<F, Precision::Fast>;
}

} // namespace

void add_filterstep_kernels(TargetTable& t) {
    add_filter<StepFilter::kBox>(t);
    add_filter<StepFilter::kTriangle>(t);
    add_filter<StepFilter::kCatmullRom>(t);
    add_filter<StepFilter::kGaussian>(t);
    // The callee's default filter (SPEC.md: catmull-rom) for a call without "filter".
    add_named(t, "filterstep", "fff_p", 'f',
              &interval_kernel<StepFilter::kCatmullRom, Precision::Exact>,
              &interval_kernel<StepFilter::kCatmullRom, Precision::Fast>);
}

} // namespace sljit::rt::HWY_NAMESPACE
