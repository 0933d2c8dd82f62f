// The directions of lighting: the surface's reflection direction R that solar() answers,
// solar's cone clamp, and the cone test of illuminate and illuminance (SPEC.md "Lights").
#pragma once

#include "runtime/ref/math.h"
#include "runtime/ref/trig.h"

#include <cmath>
#include <type_traits>

namespace sljit::interp {

// R = normalize(reflect(I, faceforward(normalize(N), I, Ng))): the direction the viewer's
// ray leaves the surface in (DESIGN.md "solar cones").
template <typename T>
ref::Vec3<T> reflection_direction(const ref::Vec3<T>& I, const ref::Vec3<T>& N,
                                  const ref::Vec3<T>& Ng) {
    ref::Vec3<T> nf = ref::faceforward(ref::normalize(N), I, Ng);
    return ref::normalize(ref::reflect(I, nf));
}

// The cosine a cone test compares with: float takes sljit's own cos (runtime/ref/trig.h), which
// the JIT computes inline when the angle is only known at run time; double the library's.
template <typename T> T cone_cosine(T angle) {
    if constexpr (std::is_same_v<T, float>) return ref::cos_f(angle);
    else return std::cos(angle);
}

// Whether direction d is within `angle` radians of `axis` (both need not be unit length).
template <typename T> bool in_cone(const ref::Vec3<T>& d, const ref::Vec3<T>& axis, T angle) {
    return ref::dot(ref::normalize(d), ref::normalize(axis)) >= cone_cosine(angle);
}

// A unit vector perpendicular to unit a: a crossed with the coordinate axis a is least
// aligned with.
template <typename T> ref::Vec3<T> perpendicular(const ref::Vec3<T>& a) {
    T ax = std::fabs(a.x), ay = std::fabs(a.y), az = std::fabs(a.z);
    ref::Vec3<T> e = ax <= ay && ax <= az ? ref::Vec3<T>{1, 0, 0}
                     : ay <= az           ? ref::Vec3<T>{0, 1, 0}
                                          : ref::Vec3<T>{0, 0, 1};
    return ref::normalize(ref::cross(a, e));
}

// solar(axis, angle)'s L (the direction the light travels) for a surface whose reflection
// direction is R. The light would arrive along -R; a cone accepts -R itself when -R lies
// within `angle` of the axis, else the cone's edge direction nearest to it: the axis rotated
// toward -R by `angle` along their great circle. A zero-width cone (distantlight's
// solar(A, 0)) is L = axis as given, not normalized; an unknown R (zero) gives the unit axis.
template <typename T>
ref::Vec3<T> solar_direction(const ref::Vec3<T>& R, const ref::Vec3<T>& axis, T angle) {
    if (!(angle > T(0))) return axis;
    const ref::Vec3<T> a = ref::normalize(axis);
    const ref::Vec3<T> d = -R;
    if (ref::dot(d, d) == T(0)) return a;
    const T c = ref::dot(a, d);
    if (c >= std::cos(angle)) return d;
    ref::Vec3<T> w = ref::normalize(d - c * a); // toward -R, perpendicular to the axis
    if (ref::dot(w, w) == T(0)) w = perpendicular(a); // -R opposite the axis: any edge
    return std::cos(angle) * a + std::sin(angle) * w;
}

} // namespace sljit::interp
