// LightGeometryOps: each formula evaluates every branch of its scalar original and selects
// per lane, in the original's order of operations.
#include "jit/common/light_geometry_ops.h"

#include "runtime/ref/types.h"

#include <cmath>
#include <limits>

namespace sljit::jit {

Vec LightGeometryOps::dot(const V3& a, const V3& b) {
    Vec xy = add(mul(a[0], b[0]), mul(a[1], b[1]));
    return add(xy, mul(a[2], b[2]));
}

LightGeometryOps::V3 LightGeometryOps::normalize(const V3& v) {
    const Vec inf = num(std::numeric_limits<float>::infinity());
    Mask over = o_.compare(CmpOp::Eq, dot(v, v), inf);
    V3 w(3);
    for (size_t c = 0; c < 3; ++c) w[c] = o_.select(over, mul(v[c], num(0x1p-80f)), v[c]);
    Vec d = dot(w, w);
    Mask ok = o_.mask_binary(MaskOp::And, o_.compare(CmpOp::Ge, d, num(ref::kSmallestNormal)),
                             o_.compare(CmpOp::Lt, d, inf));
    Vec len = o_.unary(UnaryOp::Sqrt, d);
    V3 r(3);
    for (size_t c = 0; c < 3; ++c) r[c] = o_.select(ok, o_.binary(BinaryOp::Div, w[c], len), num(0.0f));
    return r;
}

LightGeometryOps::V3 LightGeometryOps::reflection_direction(const V3& I, const V3& N, const V3& Ng) {
    // faceforward(n, I, Ng): n where -(I·Ng) >= 0, which is I·Ng <= 0 (NaN: neither).
    const V3 n = normalize(N);
    Mask toward = o_.compare(CmpOp::Le, dot(I, Ng), num(0.0f));
    V3 nf(3);
    for (size_t c = 0; c < 3; ++c) nf[c] = o_.select(toward, n[c], o_.unary(UnaryOp::Neg, n[c]));
    // reflect(I, nf) = I - (2 (I·nf)) nf.
    Vec k = mul(num(2.0f), dot(I, nf));
    V3 r(3);
    for (size_t c = 0; c < 3; ++c) r[c] = sub(I[c], mul(k, nf[c]));
    return normalize(r);
}

LightGeometryOps::V3 LightGeometryOps::perpendicular(const V3& a) {
    V3 mag(3);
    for (size_t c = 0; c < 3; ++c) mag[c] = o_.unary(UnaryOp::Abs, a[c]);
    // e: the coordinate axis of the smallest |a| component, x before y before z on ties.
    Mask x_least = o_.mask_binary(MaskOp::And, o_.compare(CmpOp::Le, mag[0], mag[1]),
                                  o_.compare(CmpOp::Le, mag[0], mag[2]));
    Mask y_before_z = o_.compare(CmpOp::Le, mag[1], mag[2]);
    const Vec one = num(1.0f), zero = num(0.0f);
    V3 e{o_.select(x_least, one, zero), o_.select(x_least, zero, o_.select(y_before_z, one, zero)),
         o_.select(x_least, zero, o_.select(y_before_z, zero, one))};
    V3 cross{sub(mul(a[1], e[2]), mul(a[2], e[1])), sub(mul(a[2], e[0]), mul(a[0], e[2])),
             sub(mul(a[0], e[1]), mul(a[1], e[0]))};
    return normalize(cross);
}

LightGeometryOps::V3 LightGeometryOps::solar_direction(const V3& R, const V3& axis, float angle) {
    if (!(angle > 0.0f)) return axis;
    const Vec cos_angle = num(std::cos(angle)), sin_angle = num(std::sin(angle));
    const V3 a = normalize(axis);
    V3 d(3);
    for (size_t c = 0; c < 3; ++c) d[c] = o_.unary(UnaryOp::Neg, R[c]);
    Mask unknown = o_.compare(CmpOp::Eq, dot(d, d), num(0.0f));
    Vec cos_d = dot(a, d);
    Mask inside = o_.compare(CmpOp::Ge, cos_d, cos_angle);
    // Toward -R, perpendicular to the axis; any edge when -R is opposite the axis.
    V3 toward(3);
    for (size_t c = 0; c < 3; ++c) toward[c] = sub(d[c], mul(cos_d, a[c]));
    V3 w = normalize(toward);
    Mask opposite = o_.compare(CmpOp::Eq, dot(w, w), num(0.0f));
    const V3 any = perpendicular(a);
    V3 out(3);
    for (size_t c = 0; c < 3; ++c) {
        Vec edge = add(mul(cos_angle, a[c]), mul(sin_angle, o_.select(opposite, any[c], w[c])));
        out[c] = o_.select(unknown, a[c], o_.select(inside, d[c], edge));
    }
    return out;
}

Mask LightGeometryOps::in_cone(const V3& d, const V3& unit_axis, Vec cos_angle) {
    return o_.compare(CmpOp::Ge, dot(normalize(d), unit_axis), cos_angle);
}

} // namespace sljit::jit
