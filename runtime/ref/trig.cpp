// The scalar instance of trig.h's algorithm: plain float operations, conditions as bools
// (both sides of every select are computed, as the vector code computes them; picking one
// of two values gives the same bits as computing only that one).
#include "runtime/ref/trig.h"

#include <cmath>
#include <cstdint>

namespace sljit::ref {
namespace {

struct ScalarArith {
    using V = float;
    using M = bool;
    V k(float c) const { return c; }
    V add(V a, V b) const { return a + b; }
    V sub(V a, V b) const { return a - b; }
    V mul(V a, V b) const { return a * b; }
    V div(V a, V b) const { return a / b; }
    V abs(V a) const { return std::fabs(a); }
    V neg(V a) const { return -a; }
    // trig.h rounds |x|·2/π in [0, 2^13] and floors halves of integers below 2^13: there
    // these are exact and equal to IEEE roundToIntegralTiesToEven and floor, without the
    // library calls baseline x86-64 makes for std::nearbyint and std::floor.
    V floor(V a) const { return float(int32_t(a)); }
    V round_even(V a) const { return (a + 0x1.8p23f) - 0x1.8p23f; }
    M lt(V a, V b) const { return a < b; }
    M gt(V a, V b) const { return a > b; }
    V sel(M m, V a, V b) const { return m ? a : b; }
};

} // namespace

float sin_wide(float x) {
    return float(std::sin(double(x)));
}

float cos_wide(float x) {
    return float(std::cos(double(x)));
}

float tan_wide(float x) {
    return float(std::tan(double(x)));
}

float sin_f(float x) {
    if (trig_needs_wide(x)) return sin_wide(x);
    ScalarArith a;
    const float ax = std::fabs(x);
    return sin_from(a, x, ax, trig_reduce(a, ax));
}

float cos_f(float x) {
    if (trig_needs_wide(x)) return cos_wide(x);
    ScalarArith a;
    return cos_from(a, trig_reduce(a, std::fabs(x)));
}

float tan_f(float x) {
    if (trig_needs_wide(x)) return tan_wide(x);
    ScalarArith a;
    const float ax = std::fabs(x);
    return tan_from(a, x, ax, trig_reduce(a, ax));
}

} // namespace sljit::ref
