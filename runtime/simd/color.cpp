// ctransform between rgb, hsv, hsl, xyz, xyY and YIQ, W lanes per call: runtime/ref/color.cpp's
// conversions with its branches as selects, in the same operation order (bit-exact). Both
// tiers are this one kernel. Compiled once per SIMD target.
#include "runtime/ref/color.h"
#include "runtime/simd/families.h"

namespace sljit::rt::HWY_NAMESPACE {
namespace {

using ref::ColorSpace;

struct Color {
    VF x, y, z;
};

// The reference's matrices rounded to float, read back from the reference itself: applying
// it in double to a unit vector returns one column exactly, so the constants cannot drift.
struct Mat3f {
    float m[3][3];
};
struct ColorMatrices {
    Mat3f rgb_to_xyz, xyz_to_rgb, rgb_to_yiq, yiq_to_rgb;
};

Mat3f columns_of(ref::Vec3<double> (*convert)(const ref::Vec3<double>&)) {
    Mat3f a{};
    for (int k = 0; k < 3; ++k) {
        ref::Vec3<double> e{k == 0 ? 1.0 : 0.0, k == 1 ? 1.0 : 0.0, k == 2 ? 1.0 : 0.0};
        ref::Vec3<double> col = convert(e);
        a.m[0][k] = float(col.x);
        a.m[1][k] = float(col.y);
        a.m[2][k] = float(col.z);
    }
    return a;
}

const ColorMatrices& matrices() {
    static const ColorMatrices m = {
        columns_of(&ref::rgb_to_xyz<double>), columns_of(&ref::xyz_to_rgb<double>),
        columns_of(&ref::rgb_to_yiq<double>), columns_of(&ref::yiq_to_rgb<double>)};
    return m;
}

// Row i: (m_i0·a + m_i1·b) + m_i2·c.
Color apply(const Mat3f& m, const Color& c) {
    auto row = [&](int i) {
        return (splat(m.m[i][0]) * c.x + splat(m.m[i][1]) * c.y) + splat(m.m[i][2]) * c.z;
    };
    return {row(0), row(1), row(2)};
}

VF safe_div(VF a, VF b) {
    return hn::IfThenZeroElse(b == hn::Zero(DF()), a / b);
}

// Hue into [0, 1); non-finite gives 0.
VF wrap_hue(VF h) {
    h = hn::IfThenElseZero(hn::IsFinite(h), h);
    h = h - hn::Floor(h);
    return hn::IfThenZeroElse(h >= splat(1.0f), h);
}

VF max3(const Color& c) {
    return max_nan_to_b(max_nan_to_b(c.x, c.y), c.z);
}
VF min3(const Color& c) {
    return min_nan_to_b(min_nan_to_b(c.x, c.y), c.z);
}

// The hexcone hue: the sector of the largest channel (x first, then y) plus the signed
// distance of the other two, /6, a negative hue lifted by 1 (and 1 itself wrapped to 0).
VF hue_of(const Color& c, VF mx, VF d) {
    VF h = hn::IfThenElse(c.y == mx, splat(2.0f) + (c.z - c.x) / d, splat(4.0f) + (c.x - c.y) / d);
    h = hn::IfThenElse(c.x == mx, (c.y - c.z) / d, h);
    h = h / splat(6.0f);
    VF lifted = h + splat(1.0f);
    lifted = hn::IfThenZeroElse(lifted >= splat(1.0f), lifted);
    h = hn::IfThenElse(h < hn::Zero(DF()), lifted, h);
    return hn::IfThenElseZero(d > hn::Zero(DF()), h);
}

Color rgb_to_hsv(const Color& c) {
    VF mx = max3(c), mn = min3(c), d = mx - mn;
    VF s = hn::IfThenElseZero(mx > hn::Zero(DF()), d / mx);
    return {hue_of(c, mx, d), s, mx};
}

// Sector i = min(floor(6h), 5), f its fraction, levels p, q, t; the six cases as selects.
Color hsv_to_rgb(const Color& c) {
    const DI di;
    VF h6 = wrap_hue(c.x) * splat(6.0f), s = c.y, v = c.z;
    VI i = hn::Min(hn::ConvertTo(di, hn::Floor(h6)), hn::Set(di, 5));
    VF f = h6 - hn::ConvertTo(DF(), i);
    VF p = v * (splat(1.0f) - s), q = v * (splat(1.0f) - s * f);
    VF t = v * (splat(1.0f) - s * (splat(1.0f) - f));
    auto is = [&](int k) { return hn::RebindMask(DF(), i == hn::Set(di, k)); };
    // Default (i = 5): (v, p, q).
    Color r{v, p, q};
    const Color cases[5] = {{v, t, p}, {q, v, p}, {p, v, t}, {p, q, v}, {t, p, v}};
    for (int k = 0; k < 5; ++k) {
        MF m = is(k);
        r = {hn::IfThenElse(m, cases[k].x, r.x), hn::IfThenElse(m, cases[k].y, r.y),
             hn::IfThenElse(m, cases[k].z, r.z)};
    }
    return r;
}

Color rgb_to_hsl(const Color& c) {
    VF mx = max3(c), mn = min3(c), d = mx - mn;
    VF l = splat(0.5f) * (mx + mn);
    VF s = hn::IfThenElse(l <= splat(0.5f), safe_div(d, mx + mn),
                          safe_div(d, (splat(2.0f) - mx) - mn));
    MF chromatic = d > hn::Zero(DF());
    return {hue_of(c, mx, d), hn::IfThenElseZero(chromatic, s), l};
}

VF hsl_channel(VF m1, VF m2, VF h) {
    h = wrap_hue(h);
    const VF sixth = splat(float(1.0 / 6.0)), two_thirds = splat(float(2.0 / 3.0));
    VF r = hn::IfThenElse(h < two_thirds, m1 + (m2 - m1) * (splat(6.0f) * (two_thirds - h)), m1);
    r = hn::IfThenElse(h < splat(0.5f), m2, r);
    return hn::IfThenElse(h < sixth, m1 + (m2 - m1) * (splat(6.0f) * h), r);
}

Color hsl_to_rgb(const Color& c) {
    VF h = wrap_hue(c.x), s = c.y, l = c.z;
    VF m2 = hn::IfThenElse(l <= splat(0.5f), l * (splat(1.0f) + s), (l + s) - l * s);
    VF m1 = splat(2.0f) * l - m2;
    const VF third = splat(float(1.0 / 3.0));
    Color r{hsl_channel(m1, m2, h + third), hsl_channel(m1, m2, h), hsl_channel(m1, m2, h - third)};
    MF grey = s == hn::Zero(DF());
    return {hn::IfThenElse(grey, l, r.x), hn::IfThenElse(grey, l, r.y),
            hn::IfThenElse(grey, l, r.z)};
}

// Black (X + Y + Z = 0) gets D65's chromaticity.
Color xyz_to_xyy(const Color& c) {
    VF sum = (c.x + c.y) + c.z;
    MF black = sum == hn::Zero(DF());
    return {hn::IfThenElse(black, splat(0.3127f), c.x / sum),
            hn::IfThenElse(black, splat(0.3290f), c.y / sum), c.y};
}

Color xyy_to_xyz(const Color& c) {
    VF x = c.x, y = c.y, lum = c.z;
    return {safe_div(x * lum, y), lum, safe_div(((splat(1.0f) - x) - y) * lum, y)};
}

template <ColorSpace S> Color to_rgb(const Color& c) {
    if constexpr (S == ColorSpace::kHsv)
        return hsv_to_rgb(c);
    else if constexpr (S == ColorSpace::kHsl)
        return hsl_to_rgb(c);
    else if constexpr (S == ColorSpace::kXyz)
        return apply(matrices().xyz_to_rgb, c);
    else if constexpr (S == ColorSpace::kXyY)
        return apply(matrices().xyz_to_rgb, xyy_to_xyz(c));
    else if constexpr (S == ColorSpace::kYiq)
        return apply(matrices().yiq_to_rgb, c);
    else
        return c;
}

template <ColorSpace S> Color from_rgb(const Color& c) {
    if constexpr (S == ColorSpace::kHsv)
        return rgb_to_hsv(c);
    else if constexpr (S == ColorSpace::kHsl)
        return rgb_to_hsl(c);
    else if constexpr (S == ColorSpace::kXyz)
        return apply(matrices().rgb_to_xyz, c);
    else if constexpr (S == ColorSpace::kXyY)
        return xyz_to_xyy(apply(matrices().rgb_to_xyz, c));
    else if constexpr (S == ColorSpace::kYiq)
        return apply(matrices().rgb_to_yiq, c);
    else
        return c;
}

// ref::ctransform(from, to, C): through rgb, even when from == to.
template <ColorSpace From, ColorSpace To> void ctransform_kernel(const float* in, float* out) {
    Color c = from_rgb<To>(to_rgb<From>({load_arg(in, 0), load_arg(in, 1), load_arg(in, 2)}));
    store_result(out, 0, c.x);
    store_result(out, 1, c.y);
    store_result(out, 2, c.z);
}

template <ColorSpace From, int To> void add_to(TargetTable& t) {
    if constexpr (To < kColorSpaces) {
        Kernel k = &ctransform_kernel<From, static_cast<ColorSpace>(To)>;
        t.ctransform[static_cast<int>(From)][To][0] = k;
        t.ctransform[static_cast<int>(From)][To][1] = k;
        add_to<From, To + 1>(t);
    }
}

} // namespace

void add_color_kernels(TargetTable& t) {
    add_to<ColorSpace::kRgb, 0>(t);
    add_to<ColorSpace::kHsv, 0>(t);
    add_to<ColorSpace::kHsl, 0>(t);
    add_to<ColorSpace::kXyz, 0>(t);
    add_to<ColorSpace::kXyY, 0>(t);
    add_to<ColorSpace::kYiq, 0>(t);
}

} // namespace sljit::rt::HWY_NAMESPACE
