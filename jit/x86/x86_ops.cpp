// X86Ops: functions, registers, frame memory, constants, control flow and helper calls.
// The frame pointer and the run state are the two arguments of every generated function.
#include "jit/x86/x86_ops.h"

#include <algorithm>
#include <bit>
#include <cmath>

namespace sljit::x86 {

using namespace asmjit;
using namespace asmjit::x86;

// Each function: its label, then (inserted when it ends, once the allocator knows the stack
// and the registers it needs) the prologue; the epilogue after the exit label.
void X86Ops::begin_function() {
    const Label entry = cc_.newLabel();
    functions_.push_back(entry);
    cc_.bind(entry);
    function_start_ = cc_.cursor();
    scratch_bytes_ = 0;
    exit_ = new_label();
    vn_.forget_all(); // the registers of the function before are not this one's
    dead_stores_.read_anywhere();
    ra_.frame_writes().clear();
}

void X86Ops::end_function() {
    bind(exit_);
    ra_.frame_writes().unwritten_loads([&](uint32_t vreg, const BaseNode* load) { ra_.constant_defined(vreg, load); });
    const uint32_t stack = ra_.allocate(cc_, function_start_, scratch_bytes_);
    std::vector<Gp> saved{rbx, r12};
    for (const Gp& r : {r13, r14, r15})
        if (ra_.callee_saved_used() >> r.id() & 1) saved.push_back(r);
    cc_.setCursor(cc_.lastNode()); // the allocator left it where it inserted last
    emit_epilogue(saved);
    cc_.setCursor(function_start_);
    emit_prologue(saved, stack);
    cc_.setCursor(cc_.lastNode());
    stack_bytes_ += int(stack);
}

void X86Ops::finish() {
    if (constants_label_.isValid()) cc_.embedConstPool(constants_label_, constants_);
}

// SysV: rbx, rbp and r12-r15 are the caller's (rbx and r12 hold the arguments, r13-r15 are
// saved when the allocator used them). rbp keeps the entry rsp, so rsp can be aligned to 64
// for the spill slots (and stays 16-aligned for calls).
void X86Ops::emit_prologue(const std::vector<Gp>& saved, uint32_t stack_bytes) {
    cc_.push(rbp);
    cc_.mov(rbp, rsp);
    for (const Gp& r : saved) cc_.push(r);
    if (stack_bytes) cc_.sub(rsp, stack_bytes);
    cc_.and_(rsp, -64);
    cc_.mov(frame_, rdi);
    cc_.mov(state_, rsi);
}

void X86Ops::emit_epilogue(const std::vector<Gp>& saved) {
    cc_.lea(rsp, ptr(rbp, -8 * int32_t(saved.size())));
    for (size_t i = saved.size(); i-- > 0;) cc_.pop(saved[i]);
    cc_.pop(rbp);
    cc_.vzeroupper(); // no dirty upper halves into C++ (SSE code would pay for them)
    cc_.ret();
}

Mem X86Ops::constant(const void* data, size_t bytes) {
    if (!constants_label_.isValid()) constants_label_ = cc_.newLabel();
    size_t offset = 0;
    constants_.add(data, bytes, offset);
    return ptr(constants_label_, int32_t(offset));
}

Mem X86Ops::stack_block(uint32_t bytes) {
    const uint32_t at = scratch_bytes_;
    scratch_bytes_ += (bytes + 63u) & ~63u;
    return ptr(rsp, int32_t(at));
}

jit::Vec X86Ops::add(Vec v) {
    vecs_.push_back(v);
    vn_.defined(ValueKind::Vec, uint32_t(vecs_.size() - 1));
    return jit::Vec{uint32_t(vecs_.size() - 1)};
}

jit::Mask X86Ops::add_vmask(Vec v) {
    vmasks_.push_back(v);
    vn_.defined(ValueKind::Mask, uint32_t(vmasks_.size() - 1));
    return jit::Mask{uint32_t(vmasks_.size() - 1)};
}

jit::Mask X86Ops::add_kmask(KReg k) {
    kmasks_.push_back(k);
    vn_.defined(ValueKind::Mask, uint32_t(kmasks_.size() - 1));
    return jit::Mask{uint32_t(kmasks_.size() - 1)};
}

jit::Ptr X86Ops::add_ptr(Gp p) {
    ptrs_.push_back(p);
    vn_.defined(ValueKind::Ptr, uint32_t(ptrs_.size() - 1));
    return jit::Ptr{uint32_t(ptrs_.size() - 1)};
}

jit::Vec X86Ops::remember(const OpKey& key, jit::Vec v) {
    vn_.remember(key, ValueKind::Vec, v.id);
    return v;
}

jit::Mask X86Ops::remember(const OpKey& key, jit::Mask m) {
    vn_.remember(key, ValueKind::Mask, m.id);
    return m;
}

jit::Ptr X86Ops::remember(const OpKey& key, jit::Ptr p) {
    vn_.remember(key, ValueKind::Ptr, p.id);
    return p;
}

Mem X86Ops::frame(int32_t offset) const { return ptr(frame_, offset); }

// vpcmpeqd has no zmm destination (AVX-512 compares write k registers): an all-set k
// register widened instead (vpternlogd v, v, v, 0xff would read v as far as asmjit's
// allocator knows, so a fresh v got a stack slot). A fresh register each time, never
// shared: AVX2's gather clears its mask.
X86Ops::Vec X86Ops::all_ones() {
    Vec v = new_vec();
    if (avx512_) cc_.vpmovm2d(v, k_all());
    else cc_.vpcmpeqd(v, v, v);
    return v;
}

// Fresh each time too: a gather or scatter clears its mask register.
X86Ops::KReg X86Ops::k_all() {
    KReg k = new_k();
    cc_.kxnorw(k, k, k);
    return k;
}

// vblendmps {k} writes every lane, but asmjit's allocator takes any {k} destination as
// merged into, so a fresh one would be read uninitialized: a stack slot and a load per blend
// (most of AVX-512's spills). A copy of if_clear, then a masked move, reads only what the
// allocator sees defined; the copy is free when if_clear dies here (the same register).
X86Ops::Vec X86Ops::blend_k(KReg k, Vec if_set, Vec if_clear) {
    Vec d = new_vec();
    cc_.vmovaps(d, if_clear);
    cc_.k(k).vmovaps(d, if_set);
    return d;
}

jit::Vec X86Ops::broadcast(float x) {
    const OpKey key{op_code(Family::Broadcast), std::bit_cast<uint32_t>(x)};
    if (auto hit = vn_.find(key)) return jit::Vec{*hit};
    Vec v = new_vec();
    if (x == 0.0f && !std::signbit(x)) {
        cc_.vxorps(v, v, v);
    } else {
        cc_.vbroadcastss(v, constant(&x, 4));
    }
    ra_.constant_defined(v.id(), cc_.cursor());
    const jit::Vec b = add(v);
    note(b, Known{Known::Constant, std::bit_cast<uint32_t>(x)});
    return remember(key, b);
}

X86Ops::Known X86Ops::known(jit::Vec v) const {
    auto at = std::lower_bound(known_.begin(), known_.end(), v.id, [](const auto& e, uint32_t id) { return e.first < id; });
    return at != known_.end() && at->first == v.id ? at->second : Known{};
}

jit::Vec X86Ops::load(int32_t offset) {
    if (auto known = vn_.slot(offset, vec_bytes(), ValueKind::Vec)) return jit::Vec{*known};
    Vec v = new_vec();
    cc_.vmovups(v, frame(offset));
    ra_.frame_writes().loaded(v.id(), cc_.cursor(), offset, vec_bytes());
    dead_stores_.read(offset, vec_bytes());
    const jit::Vec loaded = add(v);
    vn_.loaded(offset, vec_bytes(), ValueKind::Vec, loaded.id);
    return loaded;
}

void X86Ops::store(int32_t offset, jit::Vec v) {
    cc_.vmovups(frame(offset), vec(v));
    ra_.frame_writes().wrote(offset, vec_bytes());
    dead_stores_.stored(cc_, cc_.cursor(), offset, vec_bytes());
    vn_.stored(offset, vec_bytes(), ValueKind::Vec, v.id);
}

// The frame is the running thread's own and every slot of it is valid memory, so a masked
// store to it can rewrite the other lanes with their old bits. Slots are read back soon
// after they are stored, and a load cannot take its data from a vmaskmovps or {k} store
// in flight (measured on this project's AMD Zen 4: several cycles more per store and
// reload); from a plain store it can. vblendvps selects on the sign bit, as vmaskmovps.
// `old` holds the slot's bits (the slot's known value when there is one). Returns the
// merged register, which the slot holds afterwards.
X86Ops::Vec X86Ops::blend_into_frame(int32_t offset, Vec old, Vec v, jit::Mask m) {
    Vec merged;
    if (avx512_) {
        merged = blend_k(kmask(m), v, old);
    } else {
        merged = new_vec();
        cc_.vblendvps(merged, old, v, vmask(m));
    }
    cc_.vmovups(frame(offset), merged);
    ra_.frame_writes().wrote(offset, vec_bytes());
    dead_stores_.stored(cc_, cc_.cursor(), offset, vec_bytes());
    return merged;
}

// The merge is a select, value-numbered: one value stored masked to several slots whose old
// bits are the same register (a colour's components just zeroed) is blended once.
void X86Ops::store_masked(int32_t offset, jit::Vec v, jit::Mask m) { store(offset, select(m, v, load(offset))); }

jit::Mask X86Ops::load_mask(int32_t offset) {
    if (auto known = vn_.slot(offset, vec_bytes(), ValueKind::Mask)) return jit::Mask{*known};
    Vec v = new_vec();
    cc_.vmovups(v, frame(offset));
    ra_.frame_writes().loaded(v.id(), cc_.cursor(), offset, vec_bytes());
    dead_stores_.read(offset, vec_bytes());
    jit::Mask loaded;
    if (avx512_) {
        KReg k = new_k();
        cc_.vpmovd2m(k, v);
        loaded = add_kmask(k);
    } else {
        loaded = add_vmask(v);
    }
    vn_.loaded(offset, vec_bytes(), ValueKind::Mask, loaded.id);
    return loaded;
}

void X86Ops::store_mask(int32_t offset, jit::Mask m) {
    if (avx512_) {
        Vec v = new_vec();
        cc_.vpmovm2d(v, kmask(m));
        cc_.vmovups(frame(offset), v);
    } else {
        cc_.vmovups(frame(offset), vmask(m));
    }
    ra_.frame_writes().wrote(offset, vec_bytes());
    dead_stores_.stored(cc_, cc_.cursor(), offset, vec_bytes());
    vn_.stored(offset, vec_bytes(), ValueKind::Mask, m.id);
}

// The frame holds a mask slot as lanes of 0 / ~0; AVX2's mask registers are those lanes, so
// the merged register is the slot's new mask. AVX-512's would need a k register again: the
// slot is reloaded instead.
void X86Ops::store_mask_masked(int32_t offset, jit::Mask v, jit::Mask m) {
    if (!avx512_) return store_mask(offset, mask_select(m, v, load_mask(offset)));
    Vec bits = new_vec(), old = new_vec();
    cc_.vpmovm2d(bits, kmask(v));
    cc_.vmovups(old, frame(offset));
    dead_stores_.read(offset, vec_bytes());
    blend_into_frame(offset, old, bits, m);
    vn_.clobbered(offset, vec_bytes());
}

jit::Ptr X86Ops::load_ptr(int32_t offset) {
    if (auto known = vn_.slot(offset, 8, ValueKind::Ptr)) return jit::Ptr{*known};
    Gp p = new_gp();
    cc_.mov(p, qword_ptr(frame_, offset));
    ra_.frame_writes().loaded(p.id(), cc_.cursor(), offset, 8);
    dead_stores_.read(offset, 8);
    const jit::Ptr loaded = add_ptr(p);
    vn_.loaded(offset, 8, ValueKind::Ptr, loaded.id);
    return loaded;
}

void X86Ops::store_ptr(int32_t offset, jit::Ptr p) {
    cc_.mov(qword_ptr(frame_, offset), gp(p));
    ra_.frame_writes().wrote(offset, 8);
    dead_stores_.stored(cc_, cc_.cursor(), offset, 8);
    vn_.stored(offset, 8, ValueKind::Ptr, p.id);
}

jit::Ptr X86Ops::const_ptr(const void* p) {
    const uint64_t bits = reinterpret_cast<uintptr_t>(p);
    const OpKey key{op_code(Family::ConstPtr), uint32_t(bits), uint32_t(bits >> 32)};
    if (auto hit = vn_.find(key)) return jit::Ptr{*hit};
    Gp g = new_gp();
    cc_.mov(g, imm(p));
    ra_.constant_defined(g.id(), cc_.cursor());
    return remember(key, add_ptr(g));
}

jit::Label X86Ops::new_label() {
    labels_.push_back(cc_.newLabel());
    return jit::Label{uint32_t(labels_.size() - 1)};
}

// A join: what the code before computed does not hold on the other paths in.
void X86Ops::bind(jit::Label l) {
    cc_.bind(labels_[l.id]);
    vn_.forget_all();
    dead_stores_.read_anywhere();
}
void X86Ops::jump(jit::Label l) {
    dead_stores_.read_anywhere();
    cc_.jmp(labels_[l.id]);
}

void X86Ops::branch_if_none(jit::Mask m, jit::Label l) {
    dead_stores_.read_anywhere();
    if (avx512_) cc_.kortestw(kmask(m), kmask(m));
    else cc_.vptest(vmask(m), vmask(m));
    cc_.jz(labels_[l.id]);
}

jit::Counter X86Ops::new_counter() {
    counters_.push_back(new_gp());
    return jit::Counter{uint32_t(counters_.size() - 1)};
}

void X86Ops::counter_reset(jit::Counter c) { cc_.xor_(counters_[c.id].r32(), counters_[c.id].r32()); }

void X86Ops::counter_step(jit::Counter c, int32_t limit_offset, jit::Label exceeded) {
    Gp n = counters_[c.id];
    dead_stores_.read_anywhere(); // the limit, and the paths out
    cc_.inc(n);
    cc_.cmp(n, qword_ptr(frame_, limit_offset));
    cc_.ja(labels_[exceeded.id]);
}

// Calls read and write the frame, and clobber every vector register: nothing before a call
// is reused after it (what is, the allocator stores before the call and reloads).
void X86Ops::call(const void* fn) {
    ra_.frame_writes().wrote_anywhere();
    dead_stores_.read_anywhere();
    cc_.mov(rax, imm(fn));
    cc_.call(rax);
}

void X86Ops::call_helper(jit::HelperFn fn, uint32_t site) {
    vn_.forget_all();
    cc_.mov(rdi, frame_);
    cc_.mov(rsi, state_);
    cc_.mov(edx, site);
    call(reinterpret_cast<const void*>(fn));
}

void X86Ops::call_kernel(jit::KernelFn fn, int32_t in, int32_t out) {
    vn_.forget_all();
    cc_.lea(rdi, ptr(frame_, in));
    cc_.lea(rsi, ptr(frame_, out));
    call(reinterpret_cast<const void*>(fn));
}

void X86Ops::call_counted_kernel(jit::CountedKernelFn fn, int32_t in, int32_t out, uint32_t count) {
    vn_.forget_all();
    cc_.lea(rdi, ptr(frame_, in));
    cc_.lea(rsi, ptr(frame_, out));
    cc_.mov(edx, count);
    call(reinterpret_cast<const void*>(fn));
}

} // namespace sljit::x86
