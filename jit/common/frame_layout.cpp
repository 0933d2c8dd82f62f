// Frame layout: params first, then the copies of the values computed once per batch (so a
// block can keep both while the rest is cleared), then the other slots, the entry mask, the
// light inputs and results, the loop limit and the call scratch, each 64-byte aligned.
#include "jit/common/frame_layout.h"

#include <algorithm>
#include <unordered_set>

namespace sljit::jit {

namespace {

constexpr uint64_t kMaxFrameBytes = uint64_t(1) << 28; // 256 MiB per block

uint64_t align64(uint64_t x) { return (x + 63) & ~uint64_t(63); }

// Bytes one value of this kind takes in scratch (a string pointer fits in one vector).
uint64_t value_bytes(ir::Kind k, int width) {
    return uint64_t(ir::component_count(k)) * uint64_t(width) * 4;
}

using ir::Opcode;

// Slots whose loads give the same value in every block of a batch (with initializers run
// once): the parameters, and the numeric uniform globals the shader never writes (copied
// from the batch's point 0 each block). A light's globals are its caller's as they are when
// it runs, so a light has only its parameters.
std::vector<bool> stable_slots(const ir::Function& fn) {
    std::vector<bool> stable(fn.slots.size(), false);
    for (size_t s = 0; s < fn.slots.size(); ++s) {
        const ir::Slot& slot = fn.slots[s];
        const bool numeric = slot.type.kind == ir::Kind::F32 || slot.type.kind == ir::Kind::V3 || slot.type.kind == ir::Kind::M44;
        stable[s] = slot.kind == ir::SlotKind::Param ||
                    (slot.kind == ir::SlotKind::Global && !slot.type.varying && numeric && fn.kind != ir::ShaderKind::Light);
    }
    ir::walk(fn.body, [&](const ir::Inst& i) {
        if ((i.op == Opcode::Store || i.op == Opcode::StoreElem) && i.slot < stable.size()) stable[i.slot] = false;
        for (const ir::SlotArg& a : i.slot_args)
            if (a.out && a.slot < stable.size()) stable[a.slot] = false;
    });
    return stable;
}

// Whether running `r` may leave the region it is in before its end: a return, or a fnret
// of the enclosing fnblock (those of nested fnblocks stay inside them).
bool may_leave(const ir::Region& r) {
    for (const ir::Inst& i : r.insts) {
        if (i.op == Opcode::Return || i.op == Opcode::FnRet) return true;
        for (const ir::Region& sub : i.regions) {
            if (i.op == Opcode::FnBlock) {
                bool returns = false;
                ir::walk(sub, [&](const ir::Inst& j) { returns = returns || j.op == Opcode::Return; });
                if (returns) return true;
            } else if (may_leave(sub)) {
                return true;
            }
        }
    }
    return false;
}

// The instructions every run of the body executes: the top level and the fnblocks in it,
// each up to the first instruction that may leave it (uniform control flow stays a branch;
// escapes under varying control are mask updates, so the code after them still runs).
void mark_unconditional(const ir::Region& r, std::unordered_set<const ir::Inst*>& out) {
    for (const ir::Inst& i : r.insts) {
        out.insert(&i);
        if (i.op == Opcode::Return || i.op == Opcode::FnRet) return;
        if (i.op == Opcode::FnBlock) {
            mark_unconditional(i.regions[0], out);
            bool returns = false;
            ir::walk(i.regions[0], [&](const ir::Inst& j) { returns = returns || j.op == Opcode::Return; });
            if (returns) return;
        } else {
            for (const ir::Region& sub : i.regions)
                if (may_leave(sub)) return;
        }
    }
}

// Calls whose callee reads what its arguments do not say: the globals, the group's shaders,
// the lights (their results are varying or they write out arguments; this is the guard).
bool reads_hidden_state(const std::string& callee) {
    for (const char* p : {"faceforward.", "surface.", "displacement.", "atmosphere.", "lightsource.", "__ambientlights.",
                          "random."})
        if (callee.rfind(p, 0) == 0) return true;
    return false;
}

bool pure_operator(Opcode op) {
    return (op >= Opcode::FAdd && op <= Opcode::FcmpNe) || op == Opcode::And || op == Opcode::Or ||
           op == Opcode::Not || op == Opcode::Select || op == Opcode::B2F;
}

// Register moves: as cheap to redo per block as to reload.
bool moves_only(Opcode op) {
    return op == Opcode::Extract || op == Opcode::Insert || op == Opcode::Make3 || op == Opcode::Splat ||
           op == Opcode::MComp || op == Opcode::MInsert;
}

// Bytes of a value's copy: W lanes per component, a mask W words, a string one pointer.
uint64_t copy_bytes(ir::Kind k, int width) {
    return k == ir::Kind::Str ? 8 : uint64_t(std::max(1, ir::component_count(k))) * uint64_t(width) * 4;
}

// Which body values run once per batch (FrameLayout::once), copies placed from `at` on.
// A pure operator may sit anywhere (it has no effect, even on lanes or paths that do not
// need it); a pure call only where every run executes it, so that a warning it gives is one
// the interpreter gives too.
std::vector<OnceValue> plan_once_values(const ir::Function& fn, int width, uint64_t& at) {
    if (!initializers_run_once(fn)) return {};
    const std::vector<bool> stable = stable_slots(fn);
    std::unordered_set<const ir::Inst*> unconditional;
    mark_unconditional(fn.body, unconditional);
    std::vector<const ir::Inst*> order;
    ir::walk(fn.body, [&](const ir::Inst& i) { order.push_back(&i); });

    const size_t n = fn.next_value;
    std::vector<bool> constant(n, false), once(n, false);
    auto known = [&](ir::ValueId v) { return v < n && (constant[v] || once[v]); };
    auto eligible = [&](const ir::Inst& i) {
        if (i.type.varying || i.mask != ir::kNoValue) return false;
        for (ir::ValueId v : i.ops)
            if (!known(v)) return false;
        switch (i.op) {
        case Opcode::Load:
        case Opcode::LoadElem: return i.slot < stable.size() && stable[i.slot];
        case Opcode::Call:
            if ((i.imm & ir::kCallVarying) || !unconditional.count(&i) || reads_hidden_state(i.name)) return false;
            for (const ir::SlotArg& a : i.slot_args)
                if (a.out || a.slot >= stable.size() || !stable[a.slot]) return false;
            return true;
        default: return pure_operator(i.op);
        }
    };
    for (const ir::Inst* i : order) {
        if (!i->has_result() || i->result >= n) continue;
        if (i->op == Opcode::Const) constant[i->result] = true;
        else once[i->result] = eligible(*i);
    }

    // Backwards (uses follow definitions): what the block code lowers needs its operands in
    // the block code; what the once-per-batch function computes needs them there.
    std::vector<OnceValue> plan(n);
    std::vector<bool> in_block(n, false), in_batch(n, false), copied(n, false);
    auto computed = [](const ir::Inst& i) { return i.op != Opcode::Load && !moves_only(i.op); };
    for (auto it = order.rbegin(); it != order.rend(); ++it) {
        const ir::Inst& i = **it;
        if (i.op == Opcode::Const && i.result < n) { // an immediate: in both, as needed
            plan[i.result].batch = in_batch[i.result];
            continue;
        }
        const bool is_once = i.has_result() && i.result < n && once[i.result];
        if (!is_once) {
            for (ir::ValueId v : i.ops)
                if (v < n) in_block[v] = true;
            if (i.mask < n) in_block[i.mask] = true;
            continue;
        }
        OnceValue& p = plan[i.result];
        p.block = in_block[i.result];
        copied[i.result] = p.block && computed(i);
        p.batch = copied[i.result] || in_batch[i.result];
        for (ir::ValueId v : i.ops) {
            if (v >= n) continue;
            in_batch[v] = in_batch[v] || p.batch;
            in_block[v] = in_block[v] || (p.block && !copied[i.result]);
        }
    }
    for (const ir::Inst* i : order) // copies in definition order
        if (i->has_result() && i->result < n && copied[i->result]) {
            plan[i->result].copy = int32_t(at);
            at = align64(at + copy_bytes(i->type.kind, width));
        }
    return plan;
}

} // namespace

bool initializers_run_once(const ir::Function& fn) {
    bool once = true;
    for (const ir::Slot& s : fn.slots) {
        if (s.kind != ir::SlotKind::Param) continue;
        if (s.type.varying) once = false;
        ir::walk(s.init, [&](const ir::Inst& i) {
            if (i.op == ir::Opcode::CallSe || (ir::is_call(i.op) && (i.imm & ir::kCallVarying))) once = false;
        });
    }
    auto is_param = [&](ir::SlotId id) { return id < fn.slots.size() && fn.slots[id].kind == ir::SlotKind::Param; };
    ir::walk(fn.body, [&](const ir::Inst& i) {
        if ((i.op == ir::Opcode::Store || i.op == ir::Opcode::StoreElem) && is_param(i.slot)) once = false;
        for (const ir::SlotArg& a : i.slot_args)
            if (a.out && is_param(a.slot)) once = false;
    });
    return once;
}

bool layout_frame(const ir::Function& fn, int width, FrameLayout& out, std::string& error) {
    out = FrameLayout();
    out.width = width;
    out.slots.resize(fn.slots.size());
    uint64_t at = 0;
    auto place = [&](size_t s) {
        const ir::Type t = fn.slots[s].type;
        SlotStorage& st = out.slots[s];
        st.elems = t.is_array() ? t.count : 1;
        st.comps = ir::component_count(t.kind);
        st.elem_bytes = t.kind == ir::Kind::Str ? 8 : uint32_t(st.comps) * uint32_t(width) * 4;
        const uint64_t bytes = uint64_t(st.elems) * st.elem_bytes;
        st.offset = int32_t(at);
        st.bytes = uint32_t(std::min<uint64_t>(bytes, kMaxFrameBytes));
        at = align64(at + bytes);
        if (at > kMaxFrameBytes) at = kMaxFrameBytes + 64; // reported below
    };
    for (size_t s = 0; s < fn.slots.size(); ++s)
        if (fn.slots[s].kind == ir::SlotKind::Param) place(s);
    out.once = plan_once_values(fn, width, at);
    if (at > kMaxFrameBytes) at = kMaxFrameBytes + 64; // reported below
    out.params_end = uint32_t(at);
    for (size_t s = 0; s < fn.slots.size(); ++s)
        if (fn.slots[s].kind != ir::SlotKind::Param) place(s);
    out.entry_mask = int32_t(at);
    at = align64(at + uint64_t(width) * 4);
    out.surface_point = int32_t(at);
    at = align64(at + 3 * uint64_t(width) * 4);
    out.reflection = int32_t(at);
    at = align64(at + 3 * uint64_t(width) * 4);
    out.lit = int32_t(at);
    at = align64(at + uint64_t(width) * 4);
    out.light_dir = int32_t(at);
    at = align64(at + 3 * uint64_t(width) * 4);
    out.loop_limit = int32_t(at);
    at += 64;

    uint64_t scratch = kMinScratchVectors * uint64_t(width) * 4;
    ir::walk(fn, [&](const ir::Inst& i) {
        if (!ir::is_call(i.op)) return;
        // result, mask, and the alignment of a kernel's result block
        uint64_t need = value_bytes(i.type.kind, width) + uint64_t(width) * 4 + 64;
        for (size_t k = 0; k < i.ops.size(); ++k) need += 16 * uint64_t(width) * 4;
        scratch = std::max(scratch, need);
    });
    out.scratch = int32_t(at);
    out.scratch_bytes = uint32_t(std::min(scratch, kMaxFrameBytes));
    at = align64(at + scratch);
    if (at > kMaxFrameBytes) {
        error = "@" + fn.name + ": the slots need more than 256 MiB per block of " +
                std::to_string(width) + " lanes";
        return false;
    }
    out.total = uint32_t(at);
    return true;
}

} // namespace sljit::jit
