// The scalar instances of inverse_trig.h's algorithms (on scalar_arith.h).
#include "runtime/ref/inverse_trig.h"

#include "runtime/ref/scalar_arith.h"

namespace sljit::ref {

float asin_f(float x) {
    ScalarArith a;
    return asin_of(a, x);
}

float acos_f(float x) {
    ScalarArith a;
    return acos_of(a, x);
}

float atan_f(float x) {
    ScalarArith a;
    return atan_of(a, x);
}

float atan2_f(float y, float x) {
    ScalarArith a;
    return atan2_of(a, y, x);
}

} // namespace sljit::ref
