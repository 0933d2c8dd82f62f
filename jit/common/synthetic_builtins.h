// Operations the lowering hands to C++ through the call mechanism although they are not SL
// built-ins: string comparison and the light directions, with the interpreter's formulas.
#pragma once

#include "jit/interp/builtins.h"

namespace sljit::jit {

// (str a, str b) → b: a == b / a != b by content.
interp::BuiltinFn<float> string_eq_builtin();
interp::BuiltinFn<float> string_ne_builtin();
// (v3 R, v3 axis, f32 angle) → v3: solar(axis, angle)'s L for reflection direction R
// (light_geometry.h solar_direction).
interp::BuiltinFn<float> solar_builtin();

} // namespace sljit::jit
