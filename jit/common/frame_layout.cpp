// Frame layout: params first, then the copies of the values computed once per batch (so a
// block can keep both while the rest is cleared), then the other slots, the entry mask, the
// light inputs and results, the loop limit and the call scratch, each 64-byte aligned.
#include "jit/common/frame_layout.h"

#include <algorithm>

namespace sljit::jit {

namespace {

// Bytes one value of this kind takes in scratch (a string pointer fits in one vector).
uint64_t value_bytes(ir::Kind k, int width) {
    return uint64_t(ir::component_count(k)) * uint64_t(width) * 4;
}

} // namespace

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
