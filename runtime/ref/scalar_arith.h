// The scalar arithmetic that trig.h's, explog.h's, pow.h's and inverse_trig.h's algorithm
// templates run on in the reference: plain float operations, conditions as bools, the
// exponent bit operations on the float's bits. Both sides of every select are computed, as the vector code computes
// them; picking one of two values gives the same bits as computing only that one.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>

namespace sljit::ref {

struct ScalarArith {
    using V = float;
    using M = bool;
    V k(float c) const { return c; }
    V add(V a, V b) const { return a + b; }
    V sub(V a, V b) const { return a - b; }
    V mul(V a, V b) const { return a * b; }
    V div(V a, V b) const { return a / b; }
    V abs(V a) const { return std::fabs(a); }
    V sqrt(V a) const { return std::sqrt(a); } // correctly rounded, as vsqrtps; callers pass a ≥ 0
    V neg(V a) const { return -a; }
    // The templates floor only small values (|a| < 2^13): truncation, less one when that
    // rounded up, is IEEE floor there up to the sign of zero, which no caller observes
    // (the result feeds integer exponents and a subtraction from an integer). It avoids
    // the library call baseline x86-64 makes for std::floor.
    V floor(V a) const {
        const V t = float(int32_t(a));
        return t > a ? t - 1.0f : t;
    }
    // Adding and subtracting 1.5·2^23 rounds |a| < 2^22 to an integer, ties to even
    // (IEEE roundToIntegralTiesToEven), without std::nearbyint's call.
    V round_even(V a) const { return (a + 0x1.8p23f) - 0x1.8p23f; }
    M lt(V a, V b) const { return a < b; }
    M gt(V a, V b) const { return a > b; }
    M ne(V a, V b) const { return a != b; }
    V sel(M m, V a, V b) const { return m ? a : b; }
    V pow2i(V n) const { return std::bit_cast<float>(uint32_t(int32_t(n) + 127) << 23); }
    V exponent_field(V x) const { return float((std::bit_cast<uint32_t>(x) >> 23) & 0xffu); }
    V with_exponent(V x, uint32_t e) const {
        return std::bit_cast<float>((std::bit_cast<uint32_t>(x) & 0x807fffffu) | (e << 23));
    }
};

} // namespace sljit::ref
