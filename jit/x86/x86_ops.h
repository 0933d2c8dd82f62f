// The x86-64 emitter of the vector ops (jit/common/vector_ops.h): records each function in an
// asmjit x86::Builder with virtual registers, which reg_alloc.h places when the function ends:
// AVX2 with 8-lane ymm and ymm lane masks, AVX-512 with 16-lane zmm and k-register masks. Pure ops and frame loads go through
// local value numbering (value_numbering.h): straight-line code computes each value once.
#pragma once

#include "jit/common/vector_ops.h"
#include "jit/x86/dead_stores.h"
#include "jit/x86/reg_alloc.h"
#include "jit/x86/value_numbering.h"

#include <asmjit/x86.h>

#include <utility>
#include <vector>

namespace sljit::x86 {

class X86Ops final : public jit::VectorOps {
public:
    X86Ops(asmjit::x86::Builder& cc, bool avx512) : cc_(cc), avx512_(avx512), ra_(avx512) {}

    int width() const override { return avx512_ ? 16 : 8; }
    // The entry label of each function begun so far, in order.
    const std::vector<asmjit::Label>& function_labels() const { return functions_; }
    // The stack bytes the functions ended so far use (spill slots and scatter blocks).
    int stack_bytes() const { return stack_bytes_; }
    // After the last function: the constants they load go after the code.
    void finish();
    // Ops and frame loads that value numbering replaced by an earlier value.
    uint32_t reused_values() const { return vn_.reuses(); }
    uint32_t removed_stores() const { return dead_stores_.removed(); } // dead frame stores taken out

    void begin_function() override;
    void end_function() override;
    jit::Label exit_label() override { return exit_; }

    jit::Vec broadcast(float x) override;
    jit::Vec load(int32_t offset) override;
    void store(int32_t offset, jit::Vec v) override;
    void store_masked(int32_t offset, jit::Vec v, jit::Mask m) override;
    jit::Mask load_mask(int32_t offset) override;
    void store_mask(int32_t offset, jit::Mask v) override;
    void store_mask_masked(int32_t offset, jit::Mask v, jit::Mask m) override;
    jit::Ptr load_ptr(int32_t offset) override;
    void store_ptr(int32_t offset, jit::Ptr p) override;
    jit::Ptr const_ptr(const void* p) override;

    jit::Vec elem_offsets(jit::Vec index, uint32_t count, uint32_t elem_bytes) override;
    jit::Vec gather(int32_t base, jit::Vec offsets) override;
    void scatter(int32_t base, jit::Vec offsets, jit::Vec v, jit::Mask m) override;
    jit::Ptr load_ptr_indexed(int32_t base, jit::Vec offsets) override;
    void store_ptr_indexed(int32_t base, jit::Vec offsets, jit::Ptr p) override;

    jit::Vec binary(jit::BinaryOp op, jit::Vec a, jit::Vec b) override;
    jit::Vec unary(jit::UnaryOp op, jit::Vec a) override;
    jit::Vec fma(jit::Vec a, jit::Vec b, jit::Vec c) override;
    jit::Mask compare(jit::CmpOp op, jit::Vec a, jit::Vec b) override;
    jit::Vec select(jit::Mask m, jit::Vec a, jit::Vec b) override;

    // Exponent bits (x86_ops_bits.cpp).
    jit::Vec pow2i(jit::Vec n) override;
    jit::Vec exponent_field(jit::Vec x) override;
    jit::Vec with_exponent(jit::Vec x, uint32_t e) override;

    jit::Mask mask_const(bool value) override;
    jit::Mask mask_binary(jit::MaskOp op, jit::Mask a, jit::Mask b) override;
    jit::Mask mask_not(jit::Mask a) override;
    jit::Mask mask_select(jit::Mask c, jit::Mask a, jit::Mask b) override;
    jit::Mask mask_any(jit::Mask m) override;
    jit::Mask mask_all(jit::Mask m) override;
    jit::Ptr ptr_select(jit::Mask uniform_cond, jit::Ptr a, jit::Ptr b) override;

    jit::Label new_label() override;
    void bind(jit::Label l) override;
    void jump(jit::Label l) override;
    void branch_if_none(jit::Mask m, jit::Label l) override;

    jit::Counter new_counter() override;
    void counter_reset(jit::Counter c) override;
    void counter_step(jit::Counter c, int32_t limit_offset, jit::Label exceeded) override;

    void call_helper(jit::HelperFn fn, uint32_t site) override;
    void call_kernel(jit::KernelFn fn, int32_t in, int32_t out) override;
    void call_counted_kernel(jit::CountedKernelFn fn, int32_t in, int32_t out, uint32_t count) override;

private:
    using Vec = asmjit::x86::Vec;
    using KReg = asmjit::x86::KReg;
    using Gp = asmjit::x86::Gp;
    using Mem = asmjit::x86::Mem;

    // The value-numbered operations (OpKey::op: family << 8 | sub-operation).
    enum class Family : uint32_t {
        Broadcast, Binary, Unary, Fma, Compare, Select, Pow2i, ExponentField, WithExponent, ElemOffsets,
        MaskConst, MaskBinary, MaskNot, MaskSelect, MaskAny, MaskAll, PtrSelect, ConstPtr,
    };
    static uint32_t op_code(Family f, uint32_t sub = 0) { return uint32_t(f) << 8 | sub; }
    // A value is reused while its last use is fewer than this many emitted ops back: further,
    // the longer live range costs spills (measured in jit/x86/README.md).
    static constexpr uint32_t kReuseWindow = 32;

    Vec new_vec() { return ra_.new_vec(); }
    KReg new_k() { return ra_.new_k(); }
    Gp new_gp() { return ra_.new_gp(); }
    // Bytes in the constant pool, embedded after the code by finish().
    Mem constant(const void* data, size_t bytes);
    // A block of the function's own stack (below the spill slots), 64-byte aligned.
    Mem stack_block(uint32_t bytes);
    void emit_prologue(const std::vector<Gp>& saved, uint32_t stack_bytes);
    void emit_epilogue(const std::vector<Gp>& saved);
    void call(const void* fn);
    jit::Vec add(Vec v);
    jit::Mask add_vmask(Vec v); // AVX2: a ymm of 0 / ~0 lanes
    jit::Mask add_kmask(KReg k); // AVX-512
    jit::Ptr add_ptr(Gp p);
    jit::Vec remember(const OpKey& key, jit::Vec v);
    jit::Mask remember(const OpKey& key, jit::Mask m);
    jit::Ptr remember(const OpKey& key, jit::Ptr p);
    // Operand accessors: each use extends the value's live range for value numbering.
    Vec& vec(jit::Vec v) {
        vn_.used(ValueKind::Vec, v.id);
        return vecs_[v.id];
    }
    Vec& vmask(jit::Mask m) {
        vn_.used(ValueKind::Mask, m.id);
        return vmasks_[m.id];
    }
    KReg& kmask(jit::Mask m) {
        vn_.used(ValueKind::Mask, m.id);
        return kmasks_[m.id];
    }
    Gp& gp(jit::Ptr p) {
        vn_.used(ValueKind::Ptr, p.id);
        return ptrs_[p.id];
    }
    uint32_t vec_bytes() const { return uint32_t(width()) * 4; }
    Mem frame(int32_t offset) const;
    Vec blend_into_frame(int32_t offset, Vec old, Vec v, jit::Mask m); // masked frame store: lanes of m
    Vec all_ones(); // AVX2: every bit set
    KReg k_all();   // AVX-512: every lane set
    Gp mask_bits(jit::Mask m); // one bit per lane in a general register
    Vec blend_k(KReg k, Vec if_set, Vec if_clear); // AVX-512: per lane k ? if_set : if_clear
    // What is known of a value at compile time: every lane the same constant (a broadcast),
    // or element offsets of a constant index, so its gathers and scatters are plain frame
    // loads and stores of one element (value-numbered like any slot).
    struct Known {
        enum Kind : uint8_t { None, Constant, Element } kind = None;
        uint32_t bits = 0; // the constant's bits, or the element's byte offset in its array
    };
    void note(jit::Vec v, Known k) { known_.emplace_back(v.id, k); } // v is the newest value
    Known known(jit::Vec v) const;
    void scatter_lanes(int32_t base, jit::Vec offsets, jit::Vec v, jit::Mask m); // AVX2
    jit::Mask mask_from_flag(asmjit::x86::CondCode cc); // uniform: every lane = the flag

    asmjit::x86::Builder& cc_;
    bool avx512_;
    RegAlloc ra_;
    // The two arguments of every function, kept where calls preserve them.
    Gp frame_ = asmjit::x86::rbx, state_ = asmjit::x86::r12;
    jit::Label exit_;
    std::vector<asmjit::Label> functions_;
    asmjit::BaseNode* function_start_ = nullptr; // the current function's label
    uint32_t scratch_bytes_ = 0;                 // its stack blocks
    int stack_bytes_ = 0;
    asmjit::Zone const_zone_{1024};
    asmjit::ConstPool constants_{&const_zone_};
    asmjit::Label constants_label_;
    std::vector<Vec> vecs_;
    std::vector<std::pair<uint32_t, Known>> known_; // by vector id, ascending
    std::vector<Vec> vmasks_;
    std::vector<KReg> kmasks_;
    std::vector<Gp> ptrs_;
    std::vector<Gp> counters_;
    std::vector<asmjit::Label> labels_;
    ValueNumbering vn_{kReuseWindow};
    DeadStores dead_stores_{avx512_ ? 64u : 32u};
};

} // namespace sljit::x86
