// Which constructs run with lanes switched off: the one definition of "varying control
// flow" shared by the verifier, the uniformity analysis and the mask pass.
#pragma once

#include "frontend/ir/ir.h"

#include <unordered_set>
#include <vector>

namespace sljit::ir {

// An escape is break, continue, fnret or return; its target is the loop, fnblock or (for
// return) the shader it leaves. Definitions (IR.md, "Masking"):
//  - an escape is divergent when, between it and its target, it passes a varying if, a
//    masked loop, a masked fnblock or a lighting region: then some lanes may take it while
//    others do not;
//  - a loop is masked when its condition is varying, a divergent escape targets it, or a
//    masked escape passes through it; a fnblock is masked when a divergent fnret targets
//    it or a masked return passes through it; the shader is "masked-return" when a
//    divergent return exists;
//  - an escape is masked (lowered to mask updates rather than a branch) when its target is
//    masked.
// Escapes the verifier rejects (bad depth, crossing a fnblock) are ignored here.
struct Divergence {
    bool masked_return = false;
    std::unordered_set<const Inst*> masked; // masked loops, fnblocks and escapes
    std::unordered_set<const Inst*> exits;  // constructs that a masked escape leaves

    // (Most functions have no masked construct: the empty tests skip hashing.)
    bool is_masked(const Inst& i) const { return !masked.empty() && masked.count(&i) != 0; }
    // True when a masked escape inside `i` leaves it: afterwards fewer lanes may be live.
    bool exits_masked(const Inst& i) const { return !exits.empty() && exits.count(&i) != 0; }
};

// `types` is indexed by value id (value_types(fn), or the analysis's current guess).
Divergence analyze_divergence(const Function& fn, const std::vector<Type>& types);
// The same with the types the instructions have: value_types(fn) is computed into `types`
// in the same walk (for a pass that needs both).
Divergence analyze_divergence_and_types(const Function& fn, std::vector<Type>& types);

// Whether an if's condition is varying, given value types.
bool varying_value(const std::vector<Type>& types, ValueId v);

namespace detail {
template <class Visit>
void walk_divergent_region(const Region& r, bool div, const Divergence& d,
                           const std::vector<Type>& types, Visit& visit) {
    for (const Inst& i : r.insts) {
        visit(i, div);
        bool inner = div; // the divergence inside i's regions
        if (i.op == Opcode::If)
            inner = div || (!i.ops.empty() && varying_value(types, i.ops[0]));
        else if (i.op == Opcode::Loop)
            inner = div || d.is_masked(i);
        else if (is_lighting(i.op))
            inner = true;
        for (const Region& sub : i.regions)
            walk_divergent_region(sub, inner, d, types, visit);
        if (!i.regions.empty() && d.exits_masked(i)) div = true;
    }
}
} // namespace detail

// Calls visit(inst, divergent) for every instruction in program order (parameter
// initializers first, each starting convergent), constructs before their regions.
// `divergent` is true when lanes may be off at this point for reasons of control flow
// alone: inside a varying if, a masked loop or a lighting body, or after a construct that
// a masked escape leaves. This is where the mask pass will put explicit masks. (A template,
// so that the visitor inlines: the uniformity analysis runs it to a fixed point.)
template <class Visit>
void walk_divergent(const Function& fn, const Divergence& d, const std::vector<Type>& types,
                    Visit&& visit) {
    for (const Slot& s : fn.slots)
        detail::walk_divergent_region(s.init, false, d, types, visit);
    detail::walk_divergent_region(fn.body, false, d, types, visit);
}

} // namespace sljit::ir
