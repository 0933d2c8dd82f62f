// jit/interp/light_geometry.h in vector ops: R for solar, solar's cone clamp and the cone
// test, with InlineMath's dot, normalize, faceforward and reflect (inline_math.h: the
// reference's operations in its order), so every lane has the interpreter's bits. An angle
// is a constant here: its cosine and sine are std::cos and std::sin on the float angle, as
// the interpreter computes them.
#pragma once

#include "jit/common/inline_math.h"
#include "jit/common/vector_ops.h"

#include <vector>

namespace sljit::jit {

class LightGeometryOps {
public:
    using Triple = std::vector<Vec>; // the lowering's triples: three registers

    explicit LightGeometryOps(VectorOps& ops) : o_(ops), m_(ops) {}

    // ref::normalize: (0,0,0) below the smallest normal squared length, for NaN and when it
    // overflows even after scaling by 2^-80.
    Triple normalize(const Triple& v);
    // normalize(reflect(I, faceforward(normalize(N), I, Ng))).
    Triple reflection_direction(const Triple& I, const Triple& N, const Triple& Ng);
    // solar(axis, angle)'s L for reflection direction R.
    Triple solar_direction(const Triple& R, const Triple& axis, float angle);
    // Whether d lies within the cone of a unit axis and an angle's cosine.
    Mask in_cone(const Triple& d, const Triple& unit_axis, Vec cos_angle);
    // The same test for d already normalized.
    Mask unit_in_cone(const Triple& unit_d, const Triple& unit_axis, Vec cos_angle);

private:
    V3 perpendicular(const V3& unit);

    VectorOps& o_;
    InlineMath m_;
};

} // namespace sljit::jit
