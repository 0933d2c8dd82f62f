// Slots in the block frame: whole-slot loads and stores (masked stores write only their
// lanes), and array elements through per-lane offsets (gather / scatter).
#include "jit/common/lowering.h"

namespace sljit::jit {

using ir::Kind;

namespace {
bool in_range(const ir::Function& fn, ir::SlotId s) { return s < fn.slots.size(); }
} // namespace

// A varying slot honours the store's mask; a uniform slot is written whole (IR.md 10: stores
// to uniform slots are never masked; the interpreter ignores a varying mask there too).
Mask Lowering::store_mask(const ir::Inst& inst, const ir::Slot& slot) {
    if (inst.mask == ir::kNoValue) return Mask();
    const ValueRegs& m = regs(inst.mask);
    if (!slot.type.varying && !m.is_const) return Mask();
    return mask(inst.mask);
}

void Lowering::lower_load(const ir::Inst& inst) {
    if (!in_range(fn_, inst.slot)) return fail("load of an unknown slot");
    if (lower_light_value_load(inst)) return;
    const SlotStorage& st = layout_.slots[inst.slot];
    ValueRegs& v = def(inst);
    switch (inst.type.kind) {
    case Kind::B: v.mask = ops_.load_mask(st.offset); break;
    case Kind::Str: v.ptr = ops_.load_ptr(st.offset); break;
    default:
        for (int c = 0; c < st.comps; ++c) v.comps.push_back(ops_.load(st.offset + c * layout_.lane_bytes()));
        break;
    }
}

void Lowering::lower_store(const ir::Inst& inst) {
    if (!in_range(fn_, inst.slot)) return fail("store to an unknown slot");
    const ir::Slot& slot = fn_.slots[inst.slot];
    const SlotStorage& st = layout_.slots[inst.slot];
    const ir::ValueId v = inst.ops[0];
    const Mask m = store_mask(inst, slot);
    switch (slot.type.kind) {
    case Kind::B:
        if (m.valid()) ops_.store_mask_masked(st.offset, mask(v), m);
        else ops_.store_mask(st.offset, mask(v));
        return;
    case Kind::Str: {
        // Uniform: a mask can only be a uniform condition, which skips the store or not.
        Label skip = ops_.new_label();
        if (m.valid()) ops_.branch_if_none(m, skip);
        ops_.store_ptr(st.offset, ptr(v));
        ops_.bind(skip);
        return;
    }
    default: {
        std::vector<Vec> comps;
        for (int c = 0; c < st.comps; ++c) comps.push_back(comp(v, c));
        return store_slot(inst.slot, comps, m);
    }
    }
}

void Lowering::store_slot(ir::SlotId slot, const std::vector<Vec>& comps, Mask m) {
    const SlotStorage& st = layout_.slots[slot];
    for (int c = 0; c < st.comps; ++c) {
        const int32_t at = st.offset + c * layout_.lane_bytes();
        if (m.valid()) ops_.store_masked(at, comps[size_t(c)], m);
        else ops_.store(at, comps[size_t(c)]);
    }
}

void Lowering::lower_load_elem(const ir::Inst& inst) {
    if (!in_range(fn_, inst.slot)) return fail("load.elem of an unknown slot");
    const SlotStorage& st = layout_.slots[inst.slot];
    ValueRegs& v = def(inst);
    if (inst.type.kind == Kind::Str) {
        v.ptr = ops_.load_ptr_indexed(st.offset, ops_.elem_offsets(comp(inst.ops[0], 0), st.elems, 8));
        return;
    }
    if (inst.type.kind == Kind::B) return fail("arrays of b are not IR");
    Vec offsets = ops_.elem_offsets(comp(inst.ops[0], 0), st.elems, st.elem_bytes);
    std::vector<Vec> comps;
    for (int c = 0; c < st.comps; ++c) comps.push_back(ops_.gather(st.offset + c * layout_.lane_bytes(), offsets));
    values_[inst.result].comps = std::move(comps);
}

void Lowering::lower_store_elem(const ir::Inst& inst) {
    if (!in_range(fn_, inst.slot)) return fail("store.elem to an unknown slot");
    const ir::Slot& slot = fn_.slots[inst.slot];
    const SlotStorage& st = layout_.slots[inst.slot];
    const ir::ValueId v = inst.ops[1];
    const Mask m = store_mask(inst, slot);
    if (slot.type.kind == Kind::Str) {
        Label skip = ops_.new_label();
        if (m.valid()) ops_.branch_if_none(m, skip);
        ops_.store_ptr_indexed(st.offset, ops_.elem_offsets(comp(inst.ops[0], 0), st.elems, 8), ptr(v));
        ops_.bind(skip);
        return;
    }
    if (slot.type.kind == Kind::B) return fail("arrays of b are not IR");
    Vec offsets = ops_.elem_offsets(comp(inst.ops[0], 0), st.elems, st.elem_bytes);
    for (int c = 0; c < st.comps; ++c) ops_.scatter(st.offset + c * layout_.lane_bytes(), offsets, comp(v, c), m);
}

} // namespace sljit::jit
