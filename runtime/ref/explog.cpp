// The scalar instance of explog.h's algorithms: plain float operations, conditions as bools,
// the exponent bit operations on the float's bits (both sides of every select are computed,
// as the vector code computes them).
#include "runtime/ref/explog.h"

#include <bit>
#include <cmath>
#include <cstdint>

namespace sljit::ref {
namespace {

struct ScalarArith {
    using V = float;
    using M = bool;
    V k(float c) const { return c; }
    V add(V a, V b) const { return a + b; }
    V sub(V a, V b) const { return a - b; }
    V mul(V a, V b) const { return a * b; }
    // explog.h floors halves of integers in [-150, 128] and rounds x·log2 e for |x| ≤ 104:
    // there these equal IEEE floor and roundToIntegralTiesToEven.
    V floor(V a) const { return std::floor(a); }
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

} // namespace

float exp_f(float x) {
    ScalarArith a;
    return exp_of(a, x);
}

float log_f(float x) {
    ScalarArith a;
    return log_of(a, x);
}

} // namespace sljit::ref
