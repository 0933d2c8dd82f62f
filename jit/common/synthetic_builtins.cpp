// The synthetic built-ins: the interpreter's formulas for what has no vector op.
#include "jit/common/synthetic_builtins.h"

#include "jit/interp/light_geometry.h"

namespace sljit::jit {

using C = interp::CallCtx<float>;

interp::BuiltinFn<float> string_eq_builtin() {
    return [](C& c) {
        const bool eq = c.s(0) == c.s(1);
        for (uint32_t i = 0; i < c.width(); ++i) c.result->b[i] = eq;
    };
}

interp::BuiltinFn<float> string_ne_builtin() {
    return [](C& c) {
        const bool ne = c.s(0) != c.s(1);
        for (uint32_t i = 0; i < c.width(); ++i) c.result->b[i] = ne;
    };
}

interp::BuiltinFn<float> solar_builtin() {
    return [](C& c) {
        for (uint32_t i = 0; i < c.width(); ++i) c.result->set3(i, interp::solar_direction(c.v(0, i), c.v(1, i), c.f(2, i)));
    };
}

} // namespace sljit::jit
