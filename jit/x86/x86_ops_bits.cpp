// X86Ops exponent-bit operations (exp and log, runtime/ref/explog.h): integer instructions on
// the float lanes' bits, the same on ymm (AVX2) and zmm (AVX-512F).
#include "jit/x86/x86_ops.h"

#include <bit>

namespace sljit::x86 {

using namespace asmjit;
using namespace asmjit::x86;

// n is integral and in [-126, 127]: the biased exponent n + 127 shifted into place.
jit::Vec X86Ops::pow2i(jit::Vec n) {
    const OpKey key{op_code(Family::Pow2i), n.id};
    if (auto hit = vn_.find(key)) return jit::Vec{*hit};
    Vec d = new_vec();
    cc_.vcvttps2dq(d, vec(n));
    cc_.vpaddd(d, d, vec(broadcast(std::bit_cast<float>(127u))));
    cc_.vpslld(d, d, 23);
    return remember(key, add(d));
}

jit::Vec X86Ops::exponent_field(jit::Vec x) {
    const OpKey key{op_code(Family::ExponentField), x.id};
    if (auto hit = vn_.find(key)) return jit::Vec{*hit};
    Vec d = new_vec();
    cc_.vpslld(d, vec(x), 1); // drop the sign
    cc_.vpsrld(d, d, 24);
    cc_.vcvtdq2ps(d, d);
    return remember(key, add(d));
}

jit::Vec X86Ops::with_exponent(jit::Vec x, uint32_t e) {
    const OpKey key{op_code(Family::WithExponent), x.id, e};
    if (auto hit = vn_.find(key)) return jit::Vec{*hit};
    Vec d = new_vec();
    cc_.vandps(d, vec(x), vec(broadcast(std::bit_cast<float>(0x807fffffu))));
    cc_.vorps(d, d, vec(broadcast(std::bit_cast<float>((e & 0xffu) << 23))));
    return remember(key, add(d));
}

} // namespace sljit::x86
