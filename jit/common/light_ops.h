// The vector ops of a light's code inlined in its surface's function: the light's frame lies
// at `base` within the surface's, so every frame offset moves by base; its helper calls go
// through light_call (light_runtime.h) with the light's frame and run state; its function
// boundaries become the start and end of the inlined code.
#pragma once

#include "jit/common/program.h"
#include "jit/common/vector_ops.h"

namespace sljit::jit {

class LightFrameOps final : public VectorOps {
public:
    LightFrameOps(VectorOps& ops, ShaderProgram& surface, uint32_t light)
        : ops_(ops), surface_(surface), light_(light), base_(surface.lights[light].base) {}

    int width() const override { return ops_.width(); }
    // The light's `return` leaves the inlined code, not the surface's function. Its end is
    // bound only when something jumps there: a bind ends the emitter's value numbering.
    void begin_function() override {
        exit_ = ops_.new_label();
        exit_used_ = false;
    }
    void end_function() override {
        if (exit_used_) ops_.bind(exit_);
    }
    Label exit_label() override {
        exit_used_ = true;
        return exit_;
    }

    Vec broadcast(float x) override { return ops_.broadcast(x); }
    Vec load(int32_t offset) override { return ops_.load(base_ + offset); }
    void store(int32_t offset, Vec v) override { ops_.store(base_ + offset, v); }
    void store_masked(int32_t offset, Vec v, Mask m) override { ops_.store_masked(base_ + offset, v, m); }
    Mask load_mask(int32_t offset) override { return ops_.load_mask(base_ + offset); }
    void store_mask(int32_t offset, Mask v) override { ops_.store_mask(base_ + offset, v); }
    void store_mask_masked(int32_t offset, Mask v, Mask m) override { ops_.store_mask_masked(base_ + offset, v, m); }
    Ptr load_ptr(int32_t offset) override { return ops_.load_ptr(base_ + offset); }
    void store_ptr(int32_t offset, Ptr p) override { ops_.store_ptr(base_ + offset, p); }
    Ptr const_ptr(const void* p) override { return ops_.const_ptr(p); }

    Vec elem_offsets(Vec index, uint32_t count, uint32_t elem_bytes) override {
        return ops_.elem_offsets(index, count, elem_bytes);
    }
    Vec gather(int32_t base, Vec offsets) override { return ops_.gather(base_ + base, offsets); }
    void scatter(int32_t base, Vec offsets, Vec v, Mask m) override { ops_.scatter(base_ + base, offsets, v, m); }
    Ptr load_ptr_indexed(int32_t base, Vec offsets) override { return ops_.load_ptr_indexed(base_ + base, offsets); }
    void store_ptr_indexed(int32_t base, Vec offsets, Ptr p) override {
        ops_.store_ptr_indexed(base_ + base, offsets, p);
    }

    Vec binary(BinaryOp op, Vec a, Vec b) override { return ops_.binary(op, a, b); }
    Vec unary(UnaryOp op, Vec a) override { return ops_.unary(op, a); }
    Vec fma(Vec a, Vec b, Vec c) override { return ops_.fma(a, b, c); }
    Mask compare(CmpOp op, Vec a, Vec b) override { return ops_.compare(op, a, b); }
    Vec select(Mask m, Vec a, Vec b) override { return ops_.select(m, a, b); }
    Vec pow2i(Vec n) override { return ops_.pow2i(n); }
    Vec exponent_field(Vec x) override { return ops_.exponent_field(x); }
    Vec with_exponent(Vec x, uint32_t e) override { return ops_.with_exponent(x, e); }

    Mask mask_const(bool value) override { return ops_.mask_const(value); }
    Mask mask_binary(MaskOp op, Mask a, Mask b) override { return ops_.mask_binary(op, a, b); }
    Mask mask_not(Mask a) override { return ops_.mask_not(a); }
    Mask mask_select(Mask c, Mask a, Mask b) override { return ops_.mask_select(c, a, b); }
    Mask mask_any(Mask m) override { return ops_.mask_any(m); }
    Mask mask_all(Mask m) override { return ops_.mask_all(m); }
    Ptr ptr_select(Mask uniform_cond, Ptr a, Ptr b) override { return ops_.ptr_select(uniform_cond, a, b); }

    Label new_label() override { return ops_.new_label(); }
    void bind(Label l) override { ops_.bind(l); }
    void jump(Label l) override { ops_.jump(l); }
    void branch_if_none(Mask m, Label l) override { ops_.branch_if_none(m, l); }

    Counter new_counter() override { return ops_.new_counter(); }
    void counter_reset(Counter c) override { ops_.counter_reset(c); }
    void counter_step(Counter c, int32_t limit_offset, Label exceeded) override {
        ops_.counter_step(c, base_ + limit_offset, exceeded);
    }

    void call_helper(HelperFn fn, uint32_t site) override;
    void call_kernel(KernelFn fn, int32_t in, int32_t out) override { ops_.call_kernel(fn, base_ + in, base_ + out); }
    void call_counted_kernel(CountedKernelFn fn, int32_t in, int32_t out, uint32_t count) override {
        ops_.call_counted_kernel(fn, base_ + in, base_ + out, count);
    }

private:
    VectorOps& ops_;
    ShaderProgram& surface_;
    uint32_t light_;
    int32_t base_;
    Label exit_;
    bool exit_used_ = false;
};

} // namespace sljit::jit
