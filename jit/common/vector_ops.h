// The arch-neutral vector operations the IR lowering (lowering.h) emits; each backend
// (jit/x86 for AVX2 and AVX-512, later jit/a64 for NEON) implements them once on its emitter.
#pragma once

#include <cstdint>

namespace sljit::jit {

// Handles of virtual registers; the emitter owns the registers they name.
struct Vec {   // W lanes of f32 (or i32 lane offsets for gather/scatter)
    uint32_t id = ~0u;
    bool valid() const { return id != ~0u; }
};
struct Mask {  // W lane booleans: a full-width vector mask (AVX2, NEON) or a k register
    uint32_t id = ~0u;
    bool valid() const { return id != ~0u; }
};
struct Ptr {   // a uniform pointer (strings are `const std::string*`)
    uint32_t id = ~0u;
};
struct Label {
    uint32_t id = ~0u;
};
struct Counter { // a uniform 64-bit loop iteration count
    uint32_t id = ~0u;
};

enum class BinaryOp { Add, Sub, Mul, Div, Min, Max }; // Div is IEEE; Min is b < a ? b : a
enum class UnaryOp { Neg, Abs, Sqrt, Floor, Ceil, Trunc, RoundEven };
enum class CmpOp { Lt, Le, Gt, Ge, Eq, Ne }; // IEEE: false with NaN, except Ne (true)
enum class MaskOp { And, AndNot, Or, Xor };  // AndNot is a & ~b

// A C++ helper the generated code calls: (block frame, run state, call-site index).
using HelperFn = void (*)(uint8_t* frame, void* state, uint32_t site);
// A runtime kernel (runtime/ABI.md): W-lane argument and result blocks; spline's also takes
// its knot count.
using KernelFn = void (*)(const float* in, float* out);
using CountedKernelFn = void (*)(const float* in, float* out, uint32_t count);

// Memory operands are byte offsets from the block frame's base (frame_layout.h): a vector
// occupies W * 4 bytes there, a mask W * 4 bytes (0 or ~0 per lane), a pointer 8 bytes.
class VectorOps {
public:
    virtual ~VectorOps() = default;
    virtual int width() const = 0; // W

    // Functions: the code between begin_function and end_function is one function
    // `void f(uint8_t* frame, void* state)`; exit_label() jumps to its end.
    virtual void begin_function() = 0;
    virtual void end_function() = 0;
    virtual Label exit_label() = 0;

    virtual Vec broadcast(float x) = 0;
    virtual Vec load(int32_t offset) = 0;
    virtual void store(int32_t offset, Vec v) = 0;
    virtual void store_masked(int32_t offset, Vec v, Mask m) = 0; // lanes of m only
    virtual Mask load_mask(int32_t offset) = 0;
    virtual void store_mask(int32_t offset, Mask v) = 0;
    virtual void store_mask_masked(int32_t offset, Mask v, Mask m) = 0;
    virtual Ptr load_ptr(int32_t offset) = 0;
    virtual void store_ptr(int32_t offset, Ptr p) = 0;
    virtual Ptr const_ptr(const void* p) = 0;

    // Arrays. elem_offsets: per lane, the index truncated toward zero and clamped to
    // [0, count - 1] (NaN gives 0), times elem_bytes, plus lane * 4: the byte offset of that
    // lane's element relative to the array's start.
    virtual Vec elem_offsets(Vec index, uint32_t count, uint32_t elem_bytes) = 0;
    virtual Vec gather(int32_t base, Vec offsets) = 0;
    virtual void scatter(int32_t base, Vec offsets, Vec v, Mask m) = 0; // m may be invalid: all
    // Pointer arrays are uniform: lane 0's offset (from elem_offsets with elem_bytes 8, minus
    // the lane term, which is 0 there) selects the element.
    virtual Ptr load_ptr_indexed(int32_t base, Vec offsets) = 0;
    virtual void store_ptr_indexed(int32_t base, Vec offsets, Ptr p) = 0;

    virtual Vec binary(BinaryOp op, Vec a, Vec b) = 0;
    virtual Vec unary(UnaryOp op, Vec a) = 0;
    virtual Vec fma(Vec a, Vec b, Vec c) = 0; // a * b + c, one rounding
    virtual Mask compare(CmpOp op, Vec a, Vec b) = 0;
    virtual Vec select(Mask m, Vec a, Vec b) = 0; // per lane m ? a : b

    // Exponent bits, for exp and log (runtime/ref/explog.h): pow2i(n) = 2^n for an integral
    // n in [-126, 127]; exponent_field(x) = x's biased exponent bits as a float (0..255);
    // with_exponent(x, e) = x with its exponent bits replaced by e < 256.
    virtual Vec pow2i(Vec n) = 0;
    virtual Vec exponent_field(Vec x) = 0;
    virtual Vec with_exponent(Vec x, uint32_t e) = 0;

    virtual Mask mask_const(bool value) = 0;
    virtual Mask mask_binary(MaskOp op, Mask a, Mask b) = 0;
    virtual Mask mask_not(Mask a) = 0;
    virtual Mask mask_select(Mask c, Mask a, Mask b) = 0;
    // Uniform results (every lane the same): some lane of m set / every lane set.
    virtual Mask mask_any(Mask m) = 0;
    virtual Mask mask_all(Mask m) = 0;
    virtual Ptr ptr_select(Mask uniform_cond, Ptr a, Ptr b) = 0;

    virtual Label new_label() = 0;
    virtual void bind(Label l) = 0;
    virtual void jump(Label l) = 0;
    virtual void branch_if_none(Mask m, Label l) = 0; // jump when no lane of m is set

    // Loop guard: reset to 0; step adds one and jumps when the count exceeds the uint64_t
    // at byte `limit_offset` of the frame.
    virtual Counter new_counter() = 0;
    virtual void counter_reset(Counter c) = 0;
    virtual void counter_step(Counter c, int32_t limit_offset, Label exceeded) = 0;

    // Calls fn(frame, state, site); every vector register is clobbered (the allocator
    // spills what lives across it).
    virtual void call_helper(HelperFn fn, uint32_t site) = 0;
    // Calls fn(frame + in, frame + out), both 64-byte aligned.
    virtual void call_kernel(KernelFn fn, int32_t in, int32_t out) = 0;
    virtual void call_counted_kernel(CountedKernelFn fn, int32_t in, int32_t out, uint32_t count) = 0;
};

} // namespace sljit::jit
