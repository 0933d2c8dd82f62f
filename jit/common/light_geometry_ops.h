// jit/interp/light_geometry.h in vector ops: R for solar, solar's cone clamp and the cone
// test, each with ref::dot, ref::normalize, faceforward and reflect (runtime/ref/math.cpp)
// as the same operations in the same order, so every lane has the interpreter's bits. An
// angle is a constant here: its cosine and sine are std::cos and std::sin on the float
// angle, as the interpreter computes them.
#pragma once

#include "jit/common/vector_ops.h"

#include <vector>

namespace sljit::jit {

class LightGeometryOps {
public:
    using V3 = std::vector<Vec>;

    explicit LightGeometryOps(VectorOps& ops) : o_(ops) {}

    Vec dot(const V3& a, const V3& b);
    // (0,0,0) below the smallest normal squared length, for NaN and when it overflows even
    // after scaling by 2^-80.
    V3 normalize(const V3& v);
    // normalize(reflect(I, faceforward(normalize(N), I, Ng))).
    V3 reflection_direction(const V3& I, const V3& N, const V3& Ng);
    // solar(axis, angle)'s L for reflection direction R.
    V3 solar_direction(const V3& R, const V3& axis, float angle);
    // Whether d lies within the cone of a unit axis and an angle's cosine.
    Mask in_cone(const V3& d, const V3& unit_axis, Vec cos_angle);

private:
    V3 perpendicular(const V3& unit);
    Vec add(Vec a, Vec b) { return o_.binary(BinaryOp::Add, a, b); }
    Vec sub(Vec a, Vec b) { return o_.binary(BinaryOp::Sub, a, b); }
    Vec mul(Vec a, Vec b) { return o_.binary(BinaryOp::Mul, a, b); }
    Vec num(float x) { return o_.broadcast(x); }

    VectorOps& o_;
};

} // namespace sljit::jit
