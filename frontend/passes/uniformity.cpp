// Uniform/varying analysis (after Mesa NIR's divergence analysis): one bit per value and
// per local, grown from the varying inputs to the least fixed point, then written into
// the types.
#include "frontend/ir/divergence.h"
#include "frontend/passes/passes.h"

namespace sljit::passes {

using namespace ir;

namespace {

class Uniformity {
public:
    explicit Uniformity(Function& fn) : fn_(fn) {}

    bool run() {
        // Interface slots keep their declared uniformity; locals start uniform.
        slot_varying_.resize(fn_.slots.size());
        declared_uniform_.resize(fn_.slots.size());
        for (size_t s = 0; s < fn_.slots.size(); ++s) {
            const Slot& sl = fn_.slots[s];
            slot_varying_[s] = sl.kind == SlotKind::Local ? false : sl.type.varying;
            declared_uniform_[s] = !sl.type.varying;
        }
        // Values start uniform (value_types with every varying bit clear). The divergence
        // depends on the types of if and loop conditions only: it is recomputed when one of
        // those changed, not every iteration.
        types_.assign(fn_.next_value, kVoid);
        is_condition_.assign(fn_.next_value, false);
        walk(fn_, [&](const Inst& i) {
            if (i.has_result() && i.result < types_.size())
                types_[i.result] = i.type.with_varying(false);
            if ((i.op == Opcode::If || i.op == Opcode::Cond) && !i.ops.empty() &&
                i.ops[0] < is_condition_.size())
                is_condition_[i.ops[0]] = true;
        });
        for (bool again = true; again;) {
            if (divergence_stale_) d_ = analyze_divergence(fn_, types_);
            divergence_stale_ = false;
            again = iterate();
        }
        return apply();
    }

private:
    bool is_varying(ValueId v) const { return v < types_.size() && types_[v].varying; }

    // One pass over the function with the divergence of the current guess; true when
    // another pass may change something. Operands come before their users in the walk, so
    // a value's new type is seen by its users in the same pass: only a local turned
    // varying (read by loads that may come earlier, as in a loop) or a changed if or loop
    // condition (the divergence) can change more.
    bool iterate() {
        bool local_changed = false; // a local became varying
        walk_divergent(fn_, d_, types_, [&](const Inst& i, bool divergent) {
            bool v = false;
            for (ValueId o : i.ops) v = v || is_varying(o);
            switch (i.op) {
            case Opcode::Const:
            case Opcode::Any:
            case Opcode::All: v = false; break;
            case Opcode::Load:
            case Opcode::LoadElem: v = v || slot_varying(i.slot); break;
            case Opcode::MaskEntry:
            case Opcode::MaskLight:
            case Opcode::MaskAnd:
            case Opcode::MaskAndNot:
            case Opcode::MaskOr:
            case Opcode::MaskNot:
            case Opcode::Blend: v = true; break;
            case Opcode::Call:
            case Opcode::CallSe:
                v = v || (i.imm & kCallVarying);
                for (const SlotArg& a : i.slot_args)
                    if (!a.out) v = v || slot_varying(a.slot);
                for (const SlotArg& a : i.slot_args)
                    if (a.out && (v || divergent))
                        local_changed = make_varying(a.slot) || local_changed;
                break;
            case Opcode::Store:
            case Opcode::StoreElem:
                if (v || divergent) local_changed = make_varying(i.slot) || local_changed;
                break;
            default: break;
            }
            if (i.has_result() && i.result < types_.size() && types_[i.result].varying != v) {
                types_[i.result].varying = v;
                if (is_condition_[i.result]) divergence_stale_ = true;
            }
        });
        return local_changed || divergence_stale_;
    }

    bool slot_varying(SlotId s) const { return s < slot_varying_.size() && slot_varying_[s]; }

    bool make_varying(SlotId s) {
        if (s >= slot_varying_.size() || slot_varying_[s]) return false;
        if (fn_.slots[s].kind != SlotKind::Local) return false; // the verifier reports it
        if (fn_.slots[s].type.kind == Kind::Str) return false;  // ditto: strings are uniform
        // A local the source declared uniform stays so: stored in a loop or lighting body it
        // counts iterations; a varying value stored into it is the verifier's to report.
        if (declared_uniform_[s]) return false;
        slot_varying_[s] = true;
        return true;
    }

    bool apply() {
        bool changed = false;
        for (size_t s = 0; s < fn_.slots.size(); ++s) {
            Slot& sl = fn_.slots[s];
            if (sl.kind == SlotKind::Local && sl.type.varying != slot_varying_[s]) {
                sl.type.varying = slot_varying_[s];
                changed = true;
            }
        }
        walk(fn_, [&](Inst& i) {
            if (!i.has_result() || i.result >= types_.size()) return;
            bool v = types_[i.result].varying;
            if (i.type.kind == Kind::Str) v = false;
            if (i.type.varying != v) {
                i.type.varying = v;
                changed = true;
            }
        });
        return changed;
    }

    Function& fn_;
    std::vector<bool> slot_varying_;
    std::vector<bool> declared_uniform_;
    std::vector<Type> types_;
    std::vector<bool> is_condition_; // by value id: the condition of some if or loop
    Divergence d_;                   // of the current guess
    bool divergence_stale_ = true;
};

} // namespace

// uniformity
// needs: a verified function before the mask pass (a masked function is left alone).
// guarantees: a value is varying iff an operand is, it loads a varying slot, or it is a
//   kCallVarying call, mask op or blend; a local is varying iff it is stored a varying
//   value (or at a varying index) or stored under varying control flow (divergence.h).
//   Declared-varying locals may become uniform; declared-uniform locals stay uniform
//   (a store in a masked loop or lighting body counts iterations, IR.md §9); params and
//   globals keep their declared types. Least fixed point.
bool run_uniformity(Function& fn) {
    if (fn.masked) return false;
    return Uniformity(fn).run();
}

} // namespace sljit::passes
