// The scalar instance of pow.h's algorithm (on scalar_arith.h).
#include "runtime/ref/pow.h"

#include "runtime/ref/scalar_arith.h"

namespace sljit::ref {

float pow_f(float x, float y) {
    ScalarArith a;
    return pow_of(a, x, y);
}

} // namespace sljit::ref
