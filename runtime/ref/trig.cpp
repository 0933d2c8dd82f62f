// The scalar instance of trig.h's algorithm: plain float operations, conditions as bools
// (both sides of every select are computed, as the vector code computes them).
#include "runtime/ref/trig.h"

#include <cmath>

namespace sljit::ref {
namespace {

struct ScalarArith {
    using V = float;
    using M = bool;
    V k(float c) const { return c; }
    V add(V a, V b) const { return a + b; }
    V sub(V a, V b) const { return a - b; }
    V mul(V a, V b) const { return a * b; }
    V abs(V a) const { return std::fabs(a); }
    V neg(V a) const { return -a; }
    V floor(V a) const { return std::floor(a); }
    V round_even(V a) const { return std::nearbyint(a); } // the default rounding mode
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

float sin_f(float x) {
    if (trig_needs_wide(x)) return sin_wide(x);
    ScalarArith a;
    return sin_fast(a, x);
}

float cos_f(float x) {
    if (trig_needs_wide(x)) return cos_wide(x);
    ScalarArith a;
    return cos_fast(a, x);
}

} // namespace sljit::ref
