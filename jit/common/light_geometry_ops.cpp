// LightGeometryOps: each formula evaluates every branch of its scalar original and selects
// per lane, in the original's order of operations.
#include "jit/common/light_geometry_ops.h"

#include <cmath>

namespace sljit::jit {

namespace {

V3 triple(const LightGeometryOps::Triple& v) { return {v[0], v[1], v[2]}; }
LightGeometryOps::Triple registers(const V3& v) { return {v[0], v[1], v[2]}; }

} // namespace

LightGeometryOps::Triple LightGeometryOps::normalize(const Triple& v) { return registers(m_.normalize(triple(v))); }

LightGeometryOps::Triple LightGeometryOps::reflection_direction(const Triple& I, const Triple& N, const Triple& Ng) {
    const V3 i = triple(I);
    return registers(m_.normalize(m_.reflect(i, m_.faceforward(m_.normalize(triple(N)), i, triple(Ng)))));
}

V3 LightGeometryOps::perpendicular(const V3& a) {
    V3 mag;
    for (size_t c = 0; c < 3; ++c) mag[c] = m_.abs(a[c]);
    // e: the coordinate axis of the smallest |a| component, x before y before z on ties.
    Mask x_least = o_.mask_binary(MaskOp::And, m_.le(mag[0], mag[1]), m_.le(mag[0], mag[2]));
    Mask y_before_z = m_.le(mag[1], mag[2]);
    const Vec one = m_.k(1.0f), zero = m_.k(0.0f);
    V3 e{m_.sel(x_least, one, zero), m_.sel(x_least, zero, m_.sel(y_before_z, one, zero)),
         m_.sel(x_least, zero, m_.sel(y_before_z, zero, one))};
    V3 cross{m_.sub(m_.mul(a[1], e[2]), m_.mul(a[2], e[1])), m_.sub(m_.mul(a[2], e[0]), m_.mul(a[0], e[2])),
             m_.sub(m_.mul(a[0], e[1]), m_.mul(a[1], e[0]))};
    return m_.normalize(cross);
}

LightGeometryOps::Triple LightGeometryOps::solar_direction(const Triple& R, const Triple& axis, float angle) {
    if (!(angle > 0.0f)) return axis;
    const Vec cos_angle = m_.k(std::cos(angle)), sin_angle = m_.k(std::sin(angle));
    const V3 a = m_.normalize(triple(axis));
    V3 d;
    for (size_t c = 0; c < 3; ++c) d[c] = m_.neg(R[c]);
    Mask unknown = o_.compare(CmpOp::Eq, m_.dot(d, d), m_.k(0.0f));
    Vec cos_d = m_.dot(a, d);
    Mask inside = m_.ge(cos_d, cos_angle);
    // Toward -R, perpendicular to the axis; any edge when -R is opposite the axis.
    V3 toward;
    for (size_t c = 0; c < 3; ++c) toward[c] = m_.sub(d[c], m_.mul(cos_d, a[c]));
    V3 w = m_.normalize(toward);
    Mask opposite = o_.compare(CmpOp::Eq, m_.dot(w, w), m_.k(0.0f));
    const V3 any = perpendicular(a);
    Triple out(3);
    for (size_t c = 0; c < 3; ++c) {
        Vec edge = m_.add(m_.mul(cos_angle, a[c]), m_.mul(sin_angle, m_.sel(opposite, any[c], w[c])));
        out[c] = m_.sel(unknown, a[c], m_.sel(inside, d[c], edge));
    }
    return out;
}

Mask LightGeometryOps::in_cone(const Triple& d, const Triple& unit_axis, Vec cos_angle) {
    return unit_in_cone(normalize(d), unit_axis, cos_angle);
}

Mask LightGeometryOps::unit_in_cone(const Triple& unit_d, const Triple& unit_axis, Vec cos_angle) {
    return m_.ge(m_.dot(triple(unit_d), triple(unit_axis)), cos_angle);
}

} // namespace sljit::jit
