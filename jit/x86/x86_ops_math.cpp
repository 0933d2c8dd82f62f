// X86Ops arithmetic, comparisons and selects: the same instructions on ymm (AVX2) and zmm
// (AVX-512); comparisons write a lane-mask ymm or a k register.
#include "jit/x86/x86_ops.h"

#include <algorithm>
#include <bit>

namespace sljit::x86 {

using namespace asmjit;
using namespace asmjit::x86;

namespace {
// vcmpps predicates: ordered and signalling for < <= > >= (false with NaN), ordered quiet
// equality, unordered quiet inequality (true with NaN: ne = not eq).
uint32_t predicate(jit::CmpOp op) {
    switch (op) {
    case jit::CmpOp::Lt: return 0x01; // LT_OS
    case jit::CmpOp::Le: return 0x02; // LE_OS
    case jit::CmpOp::Gt: return 0x0E; // GT_OS
    case jit::CmpOp::Ge: return 0x0D; // GE_OS
    case jit::CmpOp::Eq: return 0x00; // EQ_OQ
    case jit::CmpOp::Ne: return 0x04; // NEQ_UQ
    }
    return 0;
}
} // namespace

// No operand order is canonicalized: with two NaN operands the result is the first one's,
// so a + b and b + a may differ in their bits.
jit::Vec X86Ops::binary(jit::BinaryOp op, jit::Vec a, jit::Vec b) {
    const OpKey key{op_code(Family::Binary, uint32_t(op)), a.id, b.id};
    if (auto hit = vn_.find(key)) return jit::Vec{*hit};
    Vec d = new_vec();
    switch (op) {
    case jit::BinaryOp::Add: cc_.vaddps(d, vec(a), vec(b)); break;
    case jit::BinaryOp::Sub: cc_.vsubps(d, vec(a), vec(b)); break;
    case jit::BinaryOp::Mul: cc_.vmulps(d, vec(a), vec(b)); break;
    case jit::BinaryOp::Div: cc_.vdivps(d, vec(a), vec(b)); break;
    // minps x, y = x < y ? x : y, so minps b, a = b < a ? b : a: the IR's fmin exactly.
    case jit::BinaryOp::Min: cc_.vminps(d, vec(b), vec(a)); break;
    case jit::BinaryOp::Max: cc_.vmaxps(d, vec(b), vec(a)); break;
    }
    return remember(key, add(d));
}

jit::Vec X86Ops::unary(jit::UnaryOp op, jit::Vec a) {
    const OpKey key{op_code(Family::Unary, uint32_t(op)), a.id};
    if (auto hit = vn_.find(key)) return jit::Vec{*hit};
    Vec d = new_vec();
    switch (op) {
    case jit::UnaryOp::Neg: cc_.vxorps(d, vec(a), vec(broadcast(-0.0f))); break;
    // A constant, shared within straight-line code; AVX-512's all-ones idiom (vpternlogd)
    // would read its fresh destination as far as asmjit's allocator knows: a stack slot.
    case jit::UnaryOp::Abs: cc_.vandps(d, vec(a), vec(broadcast(std::bit_cast<float>(0x7fffffffu)))); break;
    case jit::UnaryOp::Sqrt: cc_.vsqrtps(d, vec(a)); break;
    // Rounding control 1 floor, 2 ceil, 3 trunc, 0 nearest even; 8 suppresses inexact.
    case jit::UnaryOp::Floor:
    case jit::UnaryOp::Ceil:
    case jit::UnaryOp::Trunc:
    case jit::UnaryOp::RoundEven: {
        const uint32_t mode = op == jit::UnaryOp::Floor ? 1 : op == jit::UnaryOp::Ceil ? 2 : op == jit::UnaryOp::Trunc ? 3 : 0;
        if (avx512_) cc_.vrndscaleps(d, vec(a), imm(mode | 8));
        else cc_.vroundps(d, vec(a), imm(mode | 8));
        break;
    }
    }
    return remember(key, add(d));
}

jit::Vec X86Ops::fma(jit::Vec a, jit::Vec b, jit::Vec c) {
    const OpKey key{op_code(Family::Fma), a.id, b.id, c.id};
    if (auto hit = vn_.find(key)) return jit::Vec{*hit};
    Vec d = new_vec();
    cc_.vmovaps(d, vec(a));
    cc_.vfmadd213ps(d, vec(b), vec(c)); // d = d * b + c
    return remember(key, add(d));
}

// Equality and inequality are symmetric (a mask has no NaN to propagate): one key for both
// operand orders.
jit::Mask X86Ops::compare(jit::CmpOp op, jit::Vec a, jit::Vec b) {
    const bool symmetric = op == jit::CmpOp::Eq || op == jit::CmpOp::Ne;
    const OpKey key{op_code(Family::Compare, uint32_t(op)), symmetric ? std::min(a.id, b.id) : a.id,
                    symmetric ? std::max(a.id, b.id) : b.id};
    if (auto hit = vn_.find(key)) return jit::Mask{*hit};
    if (avx512_) {
        KReg k = new_k();
        cc_.vcmpps(k, vec(a), vec(b), imm(predicate(op)));
        return remember(key, add_kmask(k));
    }
    Vec m = new_vec();
    cc_.vcmpps(m, vec(a), vec(b), imm(predicate(op)));
    return remember(key, add_vmask(m));
}

jit::Vec X86Ops::select(jit::Mask m, jit::Vec a, jit::Vec b) {
    const OpKey key{op_code(Family::Select), m.id, a.id, b.id};
    if (auto hit = vn_.find(key)) return jit::Vec{*hit};
    if (avx512_) return remember(key, add(blend_k(kmask(m), vec(a), vec(b))));
    Vec d = new_vec();
    cc_.vblendvps(d, vec(b), vec(a), vmask(m)); // m ? a : b
    return remember(key, add(d));
}

} // namespace sljit::x86
