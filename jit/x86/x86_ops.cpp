// X86Ops: functions, registers, frame memory, constants, control flow and helper calls.
// The frame pointer and the run state are the two arguments of every generated function.
#include "jit/x86/x86_ops.h"

#include <cmath>

namespace sljit::x86 {

using namespace asmjit;
using namespace asmjit::x86;

void X86Ops::begin_function() {
    FuncNode* f = cc_.addFunc(FuncSignatureT<void, void*, void*>(CallConvId::kHost));
    f->frame().setAvxEnabled();
    if (avx512_) f->frame().setAvx512Enabled();
    f->frame().setAvxCleanup(); // vzeroupper before returning to C++
    functions_.push_back(f->label());
    func_nodes_.push_back(f);
    frame_ = cc_.newIntPtr("frame");
    state_ = cc_.newIntPtr("state");
    f->setArg(0, frame_);
    f->setArg(1, state_);
    exit_ = new_label();
}

int X86Ops::stack_bytes() const {
    int bytes = 0;
    for (const FuncNode* f : func_nodes_) bytes += int(f->frame().localStackSize());
    return bytes;
}

void X86Ops::end_function() {
    bind(exit_);
    cc_.ret();
    cc_.endFunc();
}

X86Ops::Vec X86Ops::new_vec() {
    if (avx512_) return cc_.newZmmPs();
    return cc_.newYmmPs();
}

jit::Vec X86Ops::add(Vec v) {
    vecs_.push_back(v);
    return jit::Vec{uint32_t(vecs_.size() - 1)};
}

jit::Mask X86Ops::add_vmask(Vec v) {
    vmasks_.push_back(v);
    return jit::Mask{uint32_t(vmasks_.size() - 1)};
}

jit::Mask X86Ops::add_kmask(KReg k) {
    kmasks_.push_back(k);
    return jit::Mask{uint32_t(kmasks_.size() - 1)};
}

Mem X86Ops::frame(int32_t offset) const { return ptr(frame_, offset); }

// vpcmpeqd has no zmm destination (AVX-512 compares write k registers): ternary logic
// with table 0xff sets every bit instead.
X86Ops::Vec X86Ops::all_ones() {
    Vec v = new_vec();
    if (avx512_) cc_.vpternlogd(v, v, v, imm(0xff));
    else cc_.vpcmpeqd(v, v, v);
    return v;
}

X86Ops::KReg X86Ops::k_all() {
    KReg k = cc_.newKw();
    cc_.kxnorw(k, k, k);
    return k;
}

jit::Vec X86Ops::broadcast(float x) {
    Vec v = new_vec();
    if (x == 0.0f && !std::signbit(x)) {
        cc_.vxorps(v, v, v);
    } else {
        Mem c = cc_.newConst(ConstPoolScope::kLocal, &x, 4);
        cc_.vbroadcastss(v, c);
    }
    return add(v);
}

jit::Vec X86Ops::load(int32_t offset) {
    Vec v = new_vec();
    cc_.vmovups(v, frame(offset));
    return add(v);
}

void X86Ops::store(int32_t offset, jit::Vec v) { cc_.vmovups(frame(offset), vec(v)); }

// The frame is the running thread's own and every slot of it is valid memory, so a masked
// store to it can rewrite the other lanes with their old bits. Slots are read back soon
// after they are stored, and a load cannot take its data from a vmaskmovps or {k} store
// in flight (measured on this project's AMD Zen 4: several cycles more per store and
// reload); from a plain store it can. vblendvps selects on the sign bit, as vmaskmovps.
void X86Ops::blend_into_frame(int32_t offset, Vec v, jit::Mask m) {
    Vec merged = new_vec();
    cc_.vmovups(merged, frame(offset));
    if (avx512_) cc_.k(kmask(m)).vblendmps(merged, merged, v); // k ? v : old
    else cc_.vblendvps(merged, merged, v, vmask(m));
    cc_.vmovups(frame(offset), merged);
}

void X86Ops::store_masked(int32_t offset, jit::Vec v, jit::Mask m) { blend_into_frame(offset, vec(v), m); }

jit::Mask X86Ops::load_mask(int32_t offset) {
    Vec v = new_vec();
    cc_.vmovups(v, frame(offset));
    if (!avx512_) return add_vmask(v);
    KReg k = cc_.newKw();
    cc_.vpmovd2m(k, v);
    return add_kmask(k);
}

void X86Ops::store_mask(int32_t offset, jit::Mask m) {
    if (!avx512_) {
        cc_.vmovups(frame(offset), vmask(m));
        return;
    }
    Vec v = new_vec();
    cc_.vpmovm2d(v, kmask(m));
    cc_.vmovups(frame(offset), v);
}

void X86Ops::store_mask_masked(int32_t offset, jit::Mask v, jit::Mask m) {
    if (!avx512_) {
        blend_into_frame(offset, vmask(v), m);
        return;
    }
    Vec bits = new_vec();
    cc_.vpmovm2d(bits, kmask(v));
    blend_into_frame(offset, bits, m);
}

jit::Ptr X86Ops::load_ptr(int32_t offset) {
    Gp p = cc_.newIntPtr();
    cc_.mov(p, qword_ptr(frame_, offset));
    ptrs_.push_back(p);
    return jit::Ptr{uint32_t(ptrs_.size() - 1)};
}

void X86Ops::store_ptr(int32_t offset, jit::Ptr p) { cc_.mov(qword_ptr(frame_, offset), ptrs_[p.id]); }

jit::Ptr X86Ops::const_ptr(const void* p) {
    Gp g = cc_.newIntPtr();
    cc_.mov(g, imm(p));
    ptrs_.push_back(g);
    return jit::Ptr{uint32_t(ptrs_.size() - 1)};
}

jit::Label X86Ops::new_label() {
    labels_.push_back(cc_.newLabel());
    return jit::Label{uint32_t(labels_.size() - 1)};
}

void X86Ops::bind(jit::Label l) { cc_.bind(labels_[l.id]); }
void X86Ops::jump(jit::Label l) { cc_.jmp(labels_[l.id]); }

void X86Ops::branch_if_none(jit::Mask m, jit::Label l) {
    if (avx512_) cc_.kortestw(kmask(m), kmask(m));
    else cc_.vptest(vmask(m), vmask(m));
    cc_.jz(labels_[l.id]);
}

jit::Counter X86Ops::new_counter() {
    counters_.push_back(cc_.newUInt64());
    return jit::Counter{uint32_t(counters_.size() - 1)};
}

void X86Ops::counter_reset(jit::Counter c) { cc_.xor_(counters_[c.id].r32(), counters_[c.id].r32()); }

void X86Ops::counter_step(jit::Counter c, int32_t limit_offset, jit::Label exceeded) {
    Gp n = counters_[c.id];
    cc_.inc(n);
    cc_.cmp(n, qword_ptr(frame_, limit_offset));
    cc_.ja(labels_[exceeded.id]);
}

void X86Ops::call_helper(jit::HelperFn fn, uint32_t site) {
    InvokeNode* call;
    cc_.invoke(&call, imm(reinterpret_cast<void*>(fn)), FuncSignatureT<void, void*, void*, uint32_t>(CallConvId::kHost));
    call->setArg(0, frame_);
    call->setArg(1, state_);
    call->setArg(2, imm(site));
}

void X86Ops::call_kernel(jit::KernelFn fn, int32_t in, int32_t out) {
    Gp a = cc_.newIntPtr(), b = cc_.newIntPtr();
    cc_.lea(a, ptr(frame_, in));
    cc_.lea(b, ptr(frame_, out));
    InvokeNode* call;
    cc_.invoke(&call, imm(reinterpret_cast<void*>(fn)), FuncSignatureT<void, const float*, float*>(CallConvId::kHost));
    call->setArg(0, a);
    call->setArg(1, b);
}

void X86Ops::call_counted_kernel(jit::CountedKernelFn fn, int32_t in, int32_t out, uint32_t count) {
    Gp a = cc_.newIntPtr(), b = cc_.newIntPtr();
    cc_.lea(a, ptr(frame_, in));
    cc_.lea(b, ptr(frame_, out));
    InvokeNode* call;
    cc_.invoke(&call, imm(reinterpret_cast<void*>(fn)),
               FuncSignatureT<void, const float*, float*, uint32_t>(CallConvId::kHost));
    call->setArg(0, a);
    call->setArg(1, b);
    call->setArg(2, imm(count));
}

} // namespace sljit::x86
