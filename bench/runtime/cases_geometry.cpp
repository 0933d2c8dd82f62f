// Report cases of spline, filterstep, the transforms and the colour-space conversions.
#include <cstring>
#include <span>

#include "bench/runtime/cases.h"
#include "runtime/ref/color.h"
#include "runtime/ref/filterstep.h"
#include "runtime/ref/spline.h"
#include "runtime/ref/transform.h"

namespace sljit::bench {
namespace {

template <typename T> ref::Vec3<T> vec(const float* p) {
    return {T(p[0]), T(p[1]), T(p[2])};
}
template <typename T, typename R> void put(const ref::Vec3<T>& v, R* r) {
    r[0] = R(v.x), r[1] = R(v.y), r[2] = R(v.z);
}

// --- spline: the value in [-0.1, 1.1], knots in [-10, 10] -----------------------------------
template <int N> void spline_args(Sampler& s, float* in) {
    in[0] = s.value(-0.1f, 1.1f);
    for (int i = 1; i < N; ++i)
        in[i] = std::uniform_real_distribution<float>(-10, 10)(s.rng);
}

template <typename T, int B, int Knots, int Comps> void spline_ref(const float* a, T* r) {
    const auto basis = static_cast<ref::SplineBasis>(B);
    if constexpr (Comps == 1) {
        T knots[Knots];
        for (int k = 0; k < Knots; ++k)
            knots[k] = T(a[1 + k]);
        r[0] = ref::spline<T>(basis, T(a[0]), std::span<const T>(knots, Knots));
    } else {
        ref::Vec3<T> knots[Knots];
        for (int k = 0; k < Knots; ++k)
            knots[k] = vec<T>(a + 1 + 3 * k);
        put(ref::spline<T>(basis, T(a[0]), std::span<const ref::Vec3<T>>(knots, Knots)), r);
    }
}

template <int B, int Knots, int Comps> ReportCase spline_case(const char* name) {
    constexpr int in = 1 + Knots * Comps;
    ReportCase c =
        make_case(name, std::to_string(Knots) + " knots",
                  "value in [-0.1, 1.1], knots in [-10, 10]", in, Comps, &spline_args<in>,
                  &spline_ref<float, B, Knots, Comps>, &spline_ref<double, B, Knots, Comps>);
    c.lookup = Lookup::Spline;
    c.selector = B + (Comps == 3 ? 8 : 0);
    c.knot_count = Knots;
    return c;
}

// --- filterstep: edge, s1, s2 in [-2, 2], width 1 -------------------------------------------
void filterstep_args(Sampler& s, float* in) {
    for (int i = 0; i < 3; ++i)
        in[i] = s.value(-2.0f, 2.0f);
    in[3] = 1.0f;
}

template <typename T, int F> void filterstep_ref(const float* a, T* r) {
    r[0] = ref::filterstep_interval<T>(T(a[0]), T(a[1]), T(a[2]), static_cast<ref::StepFilter>(F),
                                       T(a[3]));
}

template <int F> ReportCase filterstep_case(const char* name) {
    ReportCase c =
        make_case(name, "filterstep.f.fff_p", "edge, s1, s2 in [-2, 2], width 1", 4, 1,
                  &filterstep_args, &filterstep_ref<float, F>, &filterstep_ref<double, F>);
    c.lookup = Lookup::Filterstep;
    c.selector = F;
    return c;
}

// --- transforms: a perspective-like matrix per point, entries in [-2, 2], the triple in
// [-10, 10] ---------------------------------------------------------------------------------
void transform_args(Sampler& s, float* in) {
    for (int i = 0; i < 16; ++i)
        in[i] = std::uniform_real_distribution<float>(-2, 2)(s.rng);
    in[15] = in[15] + 5.0f; // keeps w away from 0 for most points
    for (int i = 16; i < 19; ++i)
        in[i] = s.value(-10.0f, 10.0f);
}

template <typename T> ref::Mat4<T> matrix(const float* a) {
    ref::Mat4<T> m;
    for (int i = 0; i < 16; ++i)
        m.m[i / 4][i % 4] = T(a[i]);
    return m;
}

template <typename T, int Kind> void transform_ref(const float* a, T* r) {
    const ref::Mat4<T> m = matrix<T>(a);
    const ref::Vec3<T> v = vec<T>(a + 16);
    put(Kind == 0   ? ref::transform_point(m, v)
        : Kind == 1 ? ref::transform_vector(m, v)
                    : ref::transform_normal(m, v),
        r);
}

template <int Kind> ReportCase transform_case(const char* name, const char* callee) {
    return make_case(name, callee, "matrix entries in [-2, 2] (+5 on m33), triple in [-10, 10]", 19,
                     3, &transform_args, &transform_ref<float, Kind>, &transform_ref<double, Kind>);
}

// --- colour: components in [-0.1, 1.1] -------------------------------------------------------
void color_args(Sampler& s, float* in) {
    for (int i = 0; i < 3; ++i)
        in[i] = s.value(-0.1f, 1.1f);
}

template <typename T, int From, int To> void color_ref(const float* a, T* r) {
    put(ref::ctransform(static_cast<ref::ColorSpace>(From), static_cast<ref::ColorSpace>(To),
                        vec<T>(a)),
        r);
}

template <int From, int To> ReportCase color_case(const char* name) {
    ReportCase c = make_case(name, "ctransform", "components in [-0.1, 1.1]", 3, 3, &color_args,
                             &color_ref<float, From, To>, &color_ref<double, From, To>);
    c.lookup = Lookup::Ctransform;
    c.selector = From * 6 + To;
    return c;
}

} // namespace

std::vector<ReportCase> geometry_cases() {
    using B = ref::SplineBasis;
    using F = ref::StepFilter;
    using S = ref::ColorSpace;
    return {
        spline_case<int(B::kCatmullRom), 8, 3>("spline catmull-rom color"),
        spline_case<int(B::kCatmullRom), 8, 1>("spline catmull-rom float"),
        spline_case<int(B::kBezier), 7, 1>("spline bezier float"),
        spline_case<int(B::kBspline), 8, 1>("spline bspline float"),
        spline_case<int(B::kHermite), 8, 1>("spline hermite float"),
        spline_case<int(B::kLinear), 8, 1>("spline linear float"),
        filterstep_case<int(F::kCatmullRom)>("filterstep catmull-rom"),
        filterstep_case<int(F::kBox)>("filterstep box"),
        filterstep_case<int(F::kTriangle)>("filterstep triangle"),
        filterstep_case<int(F::kGaussian)>("filterstep gaussian"),
        transform_case<0>("transform point 4x4", "transform.p.mp"),
        transform_case<1>("vtransform", "vtransform.v.mv"),
        transform_case<2>("ntransform", "ntransform.n.mn"),
        color_case<int(S::kRgb), int(S::kHsv)>("rgb -> hsv"),
        color_case<int(S::kHsv), int(S::kRgb)>("hsv -> rgb"),
        color_case<int(S::kRgb), int(S::kHsl)>("rgb -> hsl"),
        color_case<int(S::kHsl), int(S::kRgb)>("hsl -> rgb"),
        color_case<int(S::kRgb), int(S::kXyz)>("rgb -> xyz"),
        color_case<int(S::kXyz), int(S::kRgb)>("xyz -> rgb"),
        color_case<int(S::kRgb), int(S::kXyY)>("rgb -> xyY"),
        color_case<int(S::kXyY), int(S::kRgb)>("xyY -> rgb"),
        color_case<int(S::kRgb), int(S::kYiq)>("rgb -> yiq"),
        color_case<int(S::kYiq), int(S::kRgb)>("yiq -> rgb"),
    };
}

} // namespace sljit::bench
