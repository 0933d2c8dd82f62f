// The scalar instances of explog.h's algorithms (on scalar_arith.h).
#include "runtime/ref/explog.h"

#include "runtime/ref/scalar_arith.h"

namespace sljit::ref {

float exp_f(float x) {
    ScalarArith a;
    return exp_of(a, x);
}

float log_f(float x) {
    ScalarArith a;
    return log_of(a, x);
}

} // namespace sljit::ref
