// The JIT's inline sin/cos/tan (runtime/ref/trig.h's fast path on every lane, the rare wide
// lanes through C++), for lowering code outside the call lowering that needs one of them.
#pragma once

#include "jit/common/vector_ops.h"

#include <cstdint>

namespace sljit::jit {

// cos of x on every lane with ref::cos_f's bits; `scratch` is frame scratch of 4 lanes' width.
Vec inline_cos(VectorOps& ops, int32_t scratch, Vec x);

} // namespace sljit::jit
