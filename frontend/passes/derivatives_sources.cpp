// Derivatives pass: where derivatives come from — the partials of the shading globals at
// entry (IR.md 11.1, "Sources"). Each is computed once, in the prologue of its region root.
#include "frontend/passes/derivatives.h"

#include <string>

namespace sljit::passes::derivs {

using namespace ir;

namespace {

// Globals whose partials the renderer supplies as hidden globals d<name>du, d<name>dv.
constexpr std::string_view kSuppliedBySampler[] = {"N", "Ng", "I", "Cs", "Os", "Ps"};

} // namespace

ValueId Context::source(SlotId global, Dir d) {
    size_t key = 2 * static_cast<size_t>(global) + (d == Dir::V);
    if (key >= source_cache_.size()) source_cache_.resize(key + 1, kNoValue);
    if (source_cache_[key] != kNoValue) return source_cache_[key];
    const std::string name = fn_.slots[global].name; // copied: hidden_global may add slots
    Kind kind = fn_.slots[global].type.kind;
    ValueId v = kNoValue;
    if (name == "u" || name == "v") {
        // ∂u/∂u = ∂v/∂v = 1, the cross terms 0.
        if ((name == "u") == (d == Dir::U)) v = in_prologue([&] { return b_.constant_f(1); });
    } else if (name == "P") {
        SlotId s = hidden_global(d == Dir::U ? "dPdu" : "dPdv", Kind::V3);
        if (s != kNoSlot) v = in_prologue([&] { return b_.load(s); });
    } else if (name == "s" || name == "t") {
        v = st_partial(name == "s", d);
    } else {
        for (std::string_view g : kSuppliedBySampler) {
            if (name != g) continue;
            SlotId s = hidden_global("d" + name + (d == Dir::U ? "du" : "dv"), kind);
            if (s != kNoSlot) v = in_prologue([&] { return b_.load(s); });
        }
    }
    // Everything else (du, dv, dPdu, dPdv, time, alpha, L, Cl, Ol, Ci, Oi, …) starts with
    // derivative 0: no second derivatives, and lights give none.
    source_cache_[key] = v;
    return v;
}

// ∂s/∂u, ∂s/∂v, ∂t/∂u, ∂t/∂v are the hidden globals dsdu, dsdv, dtdu, dtdv. A batch that
// gives none of them reads four zeros; then (and whenever all four are 0 at a point) the
// default parameterization s = u, t = v of RI Spec 3.1 applies: ∂s/∂u = ∂t/∂v = 1 and the
// cross terms stay 0. So a renderer that says nothing gets PRMan's behaviour, and one with
// real texture coordinates gets its own, with no flag to set.
ValueId Context::st_partial(bool is_s, Dir d) {
    int which = (is_s ? 0 : 2) + (d == Dir::V);
    if (st_cache_[which] != kNoValue) return st_cache_[which];
    SlotId g[4] = {hidden_global("dsdu", Kind::F32), hidden_global("dsdv", Kind::F32),
                   hidden_global("dtdu", Kind::F32), hidden_global("dtdv", Kind::F32)};
    for (SlotId s : g)
        if (s == kNoSlot) return kNoValue; // a parameter took the name: no source
    in_prologue([&] {
        ValueId x[4];
        for (int k = 0; k < 4; ++k) x[k] = b_.load(g[k]);
        ValueId z = b_.constant_f(0), one = b_.constant_f(1);
        ValueId none = b_.fcmp(Opcode::FcmpEq, x[0], z);
        for (int k = 1; k < 4; ++k) none = b_.logic_and(none, b_.fcmp(Opcode::FcmpEq, x[k], z));
        st_cache_[0] = b_.select(none, one, x[0]);
        st_cache_[1] = x[1];
        st_cache_[2] = x[2];
        st_cache_[3] = b_.select(none, one, x[3]);
        return kNoValue;
    });
    return st_cache_[which];
}

} // namespace sljit::passes::derivs
