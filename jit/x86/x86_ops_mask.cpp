// X86Ops lane masks: ymm lanes of 0 / ~0 under AVX2, k registers under AVX-512. Uniform
// booleans are masks with every lane equal; any/all reduce to one and broadcast it back.
#include "jit/x86/x86_ops.h"

#include <algorithm>

namespace sljit::x86 {

using namespace asmjit;
using namespace asmjit::x86;

jit::Mask X86Ops::mask_const(bool value) {
    const OpKey key{op_code(Family::MaskConst), value};
    if (auto hit = vn_.find(key)) return jit::Mask{*hit};
    if (avx512_) {
        KReg k = new_k();
        if (value) cc_.kxnorw(k, k, k);
        else cc_.kxorw(k, k, k);
        return remember(key, add_kmask(k));
    }
    Vec v = new_vec();
    if (value) cc_.vpcmpeqd(v, v, v);
    else cc_.vxorps(v, v, v);
    return remember(key, add_vmask(v));
}

// And, Or and Xor are bitwise, so symmetric: one key for both operand orders.
jit::Mask X86Ops::mask_binary(jit::MaskOp op, jit::Mask a, jit::Mask b) {
    const bool symmetric = op != jit::MaskOp::AndNot;
    const OpKey key{op_code(Family::MaskBinary, uint32_t(op)), symmetric ? std::min(a.id, b.id) : a.id,
                    symmetric ? std::max(a.id, b.id) : b.id};
    if (auto hit = vn_.find(key)) return jit::Mask{*hit};
    if (avx512_) {
        KReg k = new_k();
        switch (op) {
        case jit::MaskOp::And: cc_.kandw(k, kmask(a), kmask(b)); break;
        case jit::MaskOp::AndNot: cc_.kandnw(k, kmask(b), kmask(a)); break; // ~b & a
        case jit::MaskOp::Or: cc_.korw(k, kmask(a), kmask(b)); break;
        case jit::MaskOp::Xor: cc_.kxorw(k, kmask(a), kmask(b)); break;
        }
        return remember(key, add_kmask(k));
    }
    Vec v = new_vec();
    switch (op) {
    case jit::MaskOp::And: cc_.vandps(v, vmask(a), vmask(b)); break;
    case jit::MaskOp::AndNot: cc_.vandnps(v, vmask(b), vmask(a)); break; // ~b & a
    case jit::MaskOp::Or: cc_.vorps(v, vmask(a), vmask(b)); break;
    case jit::MaskOp::Xor: cc_.vxorps(v, vmask(a), vmask(b)); break;
    }
    return remember(key, add_vmask(v));
}

jit::Mask X86Ops::mask_not(jit::Mask a) {
    const OpKey key{op_code(Family::MaskNot), a.id};
    if (auto hit = vn_.find(key)) return jit::Mask{*hit};
    if (avx512_) {
        KReg k = new_k();
        cc_.knotw(k, kmask(a));
        return remember(key, add_kmask(k));
    }
    Vec v = new_vec();
    cc_.vxorps(v, vmask(a), all_ones());
    return remember(key, add_vmask(v));
}

jit::Mask X86Ops::mask_select(jit::Mask c, jit::Mask a, jit::Mask b) {
    const OpKey key{op_code(Family::MaskSelect), c.id, a.id, b.id};
    if (auto hit = vn_.find(key)) return jit::Mask{*hit};
    if (avx512_) {
        KReg t = new_k(), e = new_k(), k = new_k();
        cc_.kandw(t, kmask(c), kmask(a));
        cc_.kandnw(e, kmask(c), kmask(b)); // ~c & b
        cc_.korw(k, t, e);
        return remember(key, add_kmask(k));
    }
    Vec v = new_vec();
    cc_.vblendvps(v, vmask(b), vmask(a), vmask(c));
    return remember(key, add_vmask(v));
}

X86Ops::Gp X86Ops::mask_bits(jit::Mask m) {
    Gp g = new_gp().r32();
    if (avx512_) cc_.kmovw(g, kmask(m));
    else cc_.vmovmskps(g, vmask(m));
    return g;
}

// Every lane set to the flag `cond` (after a test): 0 or ~0 in a register, then broadcast.
jit::Mask X86Ops::mask_from_flag(CondCode cond) {
    Gp g = new_gp().r32();
    cc_.mov(g, 0);
    Gp one = new_gp().r32();
    cc_.mov(one, -1);
    cc_.cmov(cond, g, one);
    if (avx512_) {
        KReg k = new_k();
        cc_.kmovw(k, g);
        return add_kmask(k);
    }
    Vec v = new_vec();
    cc_.vmovd(v.xmm(), g);
    cc_.vpbroadcastd(v, v.xmm());
    return add_vmask(v);
}

jit::Mask X86Ops::mask_any(jit::Mask m) {
    const OpKey key{op_code(Family::MaskAny), m.id};
    if (auto hit = vn_.find(key)) return jit::Mask{*hit};
    if (avx512_) cc_.kortestw(kmask(m), kmask(m));
    else cc_.vptest(vmask(m), vmask(m));
    return remember(key, mask_from_flag(CondCode::kNZ));
}

jit::Mask X86Ops::mask_all(jit::Mask m) {
    const OpKey key{op_code(Family::MaskAll), m.id};
    if (auto hit = vn_.find(key)) return jit::Mask{*hit};
    if (avx512_) {
        cc_.kortestw(kmask(m), kmask(m)); // CF: every bit set
        return remember(key, mask_from_flag(CondCode::kC));
    }
    Gp bits = mask_bits(m);
    cc_.cmp(bits, 0xff);
    return remember(key, mask_from_flag(CondCode::kE));
}

jit::Ptr X86Ops::ptr_select(jit::Mask uniform_cond, jit::Ptr a, jit::Ptr b) {
    const OpKey key{op_code(Family::PtrSelect), uniform_cond.id, a.id, b.id};
    if (auto hit = vn_.find(key)) return jit::Ptr{*hit};
    Gp bits = mask_bits(uniform_cond);
    Gp d = new_gp();
    cc_.mov(d, gp(b));
    cc_.test(bits, 1);
    cc_.cmov(CondCode::kNZ, d, gp(a));
    return remember(key, add_ptr(d));
}

} // namespace sljit::x86
