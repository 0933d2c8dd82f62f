// X86Ops array access: per-lane element offsets, gathers (AVX2 and AVX-512), scatters
// (AVX-512 vscatterdps; AVX2 has none, so lane by lane through a stack block).
#include "jit/x86/x86_ops.h"

#include <bit>

namespace sljit::x86 {

using namespace asmjit;
using namespace asmjit::x86;

// clamp(trunc(index), 0, count - 1) with NaN → 0, in float first (index > 0 is false for NaN
// and negatives; min against count - 1 keeps the conversion in range), then
// index * elem_bytes + lane * 4. A constant index selects one element at compile time: no
// offsets are computed (the value has no register), its gathers and scatters are plain
// loads and stores of that element (array initializers, unrolled loops).
jit::Vec X86Ops::elem_offsets(jit::Vec index, uint32_t count, uint32_t elem_bytes) {
    const OpKey key{op_code(Family::ElemOffsets), index.id, count, elem_bytes};
    if (auto hit = vn_.find(key)) return jit::Vec{*hit};
    if (const Known k = known(index); k.kind == Known::Constant) {
        const float x = std::bit_cast<float>(k.bits), last = float(count - 1);
        const float positive = x > 0.0f ? x : 0.0f;
        const float clamped = positive < last ? positive : last; // vminps(positive, last)
        const jit::Vec element = add(new_vec());
        note(element, Known{Known::Element, uint32_t(clamped) * elem_bytes});
        return remember(key, element);
    }
    jit::Vec zero = broadcast(0.0f);
    jit::Vec positive = select(compare(jit::CmpOp::Gt, index, zero), index, zero);
    Vec clamped = new_vec();
    cc_.vminps(clamped, vec(positive), vec(broadcast(float(count - 1))));
    Vec i = new_vec();
    cc_.vcvttps2dq(i, clamped);
    Mem stride = constant(&elem_bytes, 4);
    Vec s = new_vec();
    cc_.vpbroadcastd(s, stride);
    cc_.vpmulld(i, i, s);
    int32_t lanes[16];
    for (int l = 0; l < 16; ++l) lanes[l] = l * 4;
    Mem lane_offsets = constant(lanes, size_t(width()) * 4);
    cc_.vpaddd(i, i, lane_offsets);
    return remember(key, add(i));
}

// The destination is zeroed first so that it is live into the gather: the allocator then
// keeps it apart from the index and the mask, as the instruction requires.
jit::Vec X86Ops::gather(int32_t base, jit::Vec offsets) {
    if (const Known k = known(offsets); k.kind == Known::Element) return load(base + int32_t(k.bits));
    dead_stores_.read_anywhere();
    Vec d = new_vec();
    cc_.vxorps(d, d, d);
    Mem at = ptr(frame_, vec(offsets), 0, base);
    if (avx512_) {
        KReg k = k_all();
        cc_.k(k).vgatherdps(d, at);
    } else {
        Vec m = all_ones();
        cc_.vgatherdps(d, at, m);
    }
    return add(d);
}

void X86Ops::scatter(int32_t base, jit::Vec offsets, jit::Vec v, jit::Mask m) {
    if (const Known k = known(offsets); k.kind == Known::Element) {
        if (m.valid()) store_masked(base + int32_t(k.bits), v, m);
        else store(base + int32_t(k.bits), v);
        return;
    }
    dead_stores_.read_anywhere(); // AVX2's lanes read their elements back
    if (avx512_) {
        KReg k = new_k();
        if (m.valid()) cc_.kmovw(k, kmask(m));
        else cc_.kxnorw(k, k, k);
        cc_.k(k).vscatterdps(ptr(frame_, vec(offsets), 0, base), vec(v));
    } else {
        scatter_lanes(base, offsets, v, m);
    }
    ra_.frame_writes().wrote_anywhere();
    vn_.frame_clobbered(); // the lanes' places are not known here
}

// AVX2 has no scatter: lane by lane through a stack block, in lane order (a later lane wins,
// as vscatterdps). A lane outside the mask stores its element's own bits back (cmov from
// the frame, always valid memory) instead of branching: no label, so the values live across
// the scatter stay in their registers.
void X86Ops::scatter_lanes(int32_t base, jit::Vec offsets, jit::Vec v, jit::Mask m) {
    const int w = width();
    Mem block = stack_block(uint32_t(w) * 4 * 3);
    Mem offs = block, vals = block, lanes = block;
    vals.addOffset(w * 4);
    lanes.addOffset(w * 8);
    cc_.vmovups(offs, vec(offsets));
    cc_.vmovups(vals, vec(v));
    if (m.valid()) cc_.vmovups(lanes, vmask(m));
    for (int l = 0; l < w; ++l) {
        Gp off = new_gp(), x = new_gp().r32();
        Mem o = offs, val = vals;
        o.addOffset(l * 4);
        o.setSize(4);
        val.addOffset(l * 4);
        val.setSize(4);
        cc_.mov(off.r32(), o); // offsets are non-negative: zero extension is right
        cc_.mov(x, val);
        const Mem element = dword_ptr(frame_, off, 0, base);
        if (m.valid()) {
            Mem lane = lanes;
            lane.addOffset(l * 4);
            lane.setSize(4);
            cc_.cmp(lane, 0);
            cc_.cmove(x, element);
        }
        cc_.mov(element, x);
    }
}

// Pointer arrays are uniform: lane 0's offset, which has no lane term, selects the element.
jit::Ptr X86Ops::load_ptr_indexed(int32_t base, jit::Vec offsets) {
    if (const Known k = known(offsets); k.kind == Known::Element) return load_ptr(base + int32_t(k.bits));
    dead_stores_.read_anywhere();
    Gp off = new_gp();
    cc_.vmovd(off.r32(), vec(offsets).xmm());
    Gp p = new_gp();
    cc_.mov(p, qword_ptr(frame_, off, 0, base));
    return add_ptr(p);
}

void X86Ops::store_ptr_indexed(int32_t base, jit::Vec offsets, jit::Ptr p) {
    if (const Known k = known(offsets); k.kind == Known::Element) return store_ptr(base + int32_t(k.bits), p);
    dead_stores_.read_anywhere();
    Gp off = new_gp();
    cc_.vmovd(off.r32(), vec(offsets).xmm());
    cc_.mov(qword_ptr(frame_, off, 0, base), gp(p));
    ra_.frame_writes().wrote_anywhere();
    vn_.frame_clobbered();
}

} // namespace sljit::x86
