// The scalar instance of trig.h's algorithm (on scalar_arith.h), and the wide-argument path.
#include "runtime/ref/trig.h"

#include "runtime/ref/scalar_arith.h"

#include <cmath>
#include <cstdint>

namespace sljit::ref {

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
