// SLEEF's vector functions for the one target this translation unit is compiled for: the
// only place that names a target's native vector type. Per-target sources only.
#pragma once

#include <sleef.h>

#include "runtime/simd/vec.h"

// SLEEF's names: Sleef_<fn>f<W>_<accuracy><isa>, e.g. Sleef_sinf8_u10avx2 (u10: 1.0 ULP,
// u35: 3.5 ULP).
#if HWY_TARGET == HWY_AVX2
#define SLJIT_SLEEF(fn, accuracy) Sleef_##fn##f8_##accuracy##avx2
#elif HWY_TARGET == HWY_AVX3
#define SLJIT_SLEEF(fn, accuracy) Sleef_##fn##f16_##accuracy##avx512f
#elif HWY_TARGET == HWY_NEON
#define SLJIT_SLEEF(fn, accuracy) Sleef_##fn##f4_##accuracy##advsimd
#else
#error "runtime/simd is compiled for AVX2, AVX-512 or NEON only"
#endif

namespace sljit::rt::HWY_NAMESPACE::sleef {

#define SLJIT_SLEEF_UNARY(fn, accuracy)                                                            \
    inline VF fn##_##accuracy(VF x) {                                                              \
        return VF{SLJIT_SLEEF(fn, accuracy)(x.raw)};                                               \
    }
#define SLJIT_SLEEF_BINARY(fn, accuracy)                                                           \
    inline VF fn##_##accuracy(VF a, VF b) {                                                        \
        return VF{SLJIT_SLEEF(fn, accuracy)(a.raw, b.raw)};                                        \
    }

SLJIT_SLEEF_UNARY(sin, u10)
SLJIT_SLEEF_UNARY(sin, u35)
SLJIT_SLEEF_UNARY(cos, u10)
SLJIT_SLEEF_UNARY(cos, u35)
SLJIT_SLEEF_UNARY(tan, u10)
SLJIT_SLEEF_UNARY(tan, u35)
SLJIT_SLEEF_UNARY(asin, u10)
SLJIT_SLEEF_UNARY(asin, u35)
SLJIT_SLEEF_UNARY(acos, u10)
SLJIT_SLEEF_UNARY(acos, u35)
SLJIT_SLEEF_UNARY(atan, u10)
SLJIT_SLEEF_UNARY(atan, u35)
SLJIT_SLEEF_BINARY(atan2, u10)
SLJIT_SLEEF_BINARY(atan2, u35)
SLJIT_SLEEF_UNARY(log, u10)
SLJIT_SLEEF_UNARY(log, u35)
SLJIT_SLEEF_UNARY(exp, u10)
SLJIT_SLEEF_BINARY(pow, u10)
SLJIT_SLEEF_UNARY(erf, u10)

#undef SLJIT_SLEEF_UNARY
#undef SLJIT_SLEEF_BINARY

} // namespace sljit::rt::HWY_NAMESPACE::sleef
