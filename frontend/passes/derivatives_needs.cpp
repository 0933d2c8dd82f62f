// Derivatives pass, first half: which calls need derivatives, and which values and slots
// they need them of (a backward walk from the calls' arguments through definitions and
// through the stores of every slot a needed value is loaded from).
#include "frontend/passes/derivatives.h"

#include <string>
#include <utility>

namespace sljit::passes::derivs {

using namespace ir;

namespace {

// "texture.c.sff_p" → base "texture", argument codes "sff_p".
void split_callee(std::string_view callee, std::string_view& base, std::string_view& args) {
    size_t dot1 = callee.find('.');
    base = callee.substr(0, dot1);
    size_t dot2 = dot1 == std::string_view::npos ? dot1 : callee.find('.', dot1 + 1);
    args = dot2 == std::string_view::npos ? std::string_view() : callee.substr(dot2 + 1);
}

} // namespace

DerivCall classify_callee(std::string_view callee) {
    std::string_view base, args;
    split_callee(callee, base, args);
    if (base == "Du") return DerivCall::Du;
    if (base == "Dv") return DerivCall::Dv;
    if (base == "Deriv") return DerivCall::Deriv;
    if (base == "area") return DerivCall::Area;
    if (base == "calculatenormal") return DerivCall::CalculateNormal;
    // The forms with explicit filter regions (3-argument filterstep, four corners) are
    // ordinary calls.
    if (base == "filterstep" && args == "ff_p") return DerivCall::FilterStep;
    if (base == "texture" && args == "s_p") return DerivCall::TextureImplicit;
    if (base == "texture" && args == "sff_p") return DerivCall::TextureExplicit;
    if (base == "environment" && args == "sv_p") return DerivCall::Environment;
    if (base == "shadow" && args == "sp_p") return DerivCall::Shadow;
    return DerivCall::None;
}

DerivCall classify_call(const Inst& i) {
    if (!is_call(i.op) || !i.has_result() || !i.slot_args.empty()) return DerivCall::None;
    DerivCall d = classify_callee(i.name);
    size_t needed = 1;
    switch (d) {
    case DerivCall::Deriv:
    case DerivCall::FilterStep:
    case DerivCall::Environment:
    case DerivCall::Shadow: needed = 2; break;
    case DerivCall::TextureExplicit: needed = 3; break;
    default: break;
    }
    return i.ops.size() >= needed ? d : DerivCall::None;
}

bool has_zero_derivative(const Inst& call) {
    if (call.op == Opcode::CallSe) return true; // random(), fresnel's outputs: see IR.md
    std::string_view base, args;
    split_callee(call.name, base, args);
    // Piecewise constant: 0 wherever the derivative exists (a grid renderer differencing
    // across a jump would see a spike; we do not reproduce it).
    static constexpr std::string_view kFlat[] = {"step", "floor", "ceil", "round", "sign",
                                                 "cellnoise"};
    for (std::string_view f : kFlat)
        if (base == f) return true;
    DerivCall d = classify_callee(call.name);
    // No second derivatives: Du(Du(x)) is 0, and so is anything built on area() etc.
    return d == DerivCall::Du || d == DerivCall::Dv || d == DerivCall::Deriv ||
           d == DerivCall::Area || d == DerivCall::CalculateNormal;
}

namespace {

// Space names whose transform divides by depth: their derivatives are not linear.
bool projective_space(std::string_view name) {
    return name == "screen" || name == "raster" || name == "NDC";
}

bool differentiable(Kind k) { return k == Kind::F32 || k == Kind::V3 || k == Kind::M44; }

class NeedsWalk {
public:
    explicit NeedsWalk(const Function& fn)
        : fn_(fn), defs_(fn.next_value, nullptr) {
        needs_.value.assign(fn.next_value, false);
        needs_.slot.assign(fn.slots.size(), false);
        needs_.types.resize(fn.next_value);
    }

    Needs run() {
        walk(fn_, [&](const Inst& i) { index(i); });
        if (!needs_.any_call) return std::move(needs_);
        group_stores();
        for (const Inst* call : calls_) seed(*call);
        while (!work_.empty()) {
            ValueId v = work_.back();
            work_.pop_back();
            visit(v);
        }
        return std::move(needs_);
    }

private:
    void index(const Inst& i) {
        if (i.has_result() && i.result < defs_.size()) {
            defs_[i.result] = &i;
            needs_.types[i.result] = i.type;
        }
        if (i.op == Opcode::Store && i.slot < fn_.slots.size()) stored_.push_back({i.slot, i.ops[0]});
        if (i.op == Opcode::StoreElem && i.slot < fn_.slots.size())
            stored_.push_back({i.slot, i.ops[1]});
        if (classify_call(i) != DerivCall::None) {
            needs_.any_call = true;
            calls_.push_back(&i);
        }
        if (i.op == Opcode::Const && i.type.kind == Kind::Str && projective_space(i.name))
            needs_.projective_spaces.push_back(i.result);
    }

    // stored_ by slot, in walk order (a counting sort): slot s's values are
    // stored_values_[store_begin_[s], store_begin_[s + 1]).
    void group_stores() {
        store_begin_.assign(fn_.slots.size() + 1, 0);
        for (const auto& [slot, value] : stored_) ++store_begin_[slot + 1];
        for (size_t s = 0; s < fn_.slots.size(); ++s) store_begin_[s + 1] += store_begin_[s];
        stored_values_.resize(stored_.size());
        std::vector<uint32_t> next(store_begin_.begin(), store_begin_.end() - 1);
        for (const auto& [slot, value] : stored_) stored_values_[next[slot]++] = value;
    }

    // The arguments whose derivatives the call's replacement reads; the rest (the name,
    // params) only matter to the derivative of the call's own result, seeded by visit().
    void seed(const Inst& call) {
        switch (classify_call(call)) {
        case DerivCall::Du:
        case DerivCall::Dv:
        case DerivCall::Area:
        case DerivCall::CalculateNormal: push_op(call, 0); break;
        case DerivCall::Deriv:
            push_op(call, 0);
            push_op(call, 1);
            break;
        case DerivCall::FilterStep:
        case DerivCall::Environment:
        case DerivCall::Shadow: push_op(call, 1); break;
        case DerivCall::TextureExplicit:
            push_op(call, 1);
            push_op(call, 2);
            break;
        case DerivCall::TextureImplicit: // s and t are globals: their sources need no values
        case DerivCall::None: break;
        }
    }

    void push_op(const Inst& i, size_t k) {
        if (k < i.ops.size()) push(i.ops[k]);
    }
    void push(ValueId v) {
        if (v < needs_.value.size() && !needs_.value[v]) work_.push_back(v);
    }

    void visit(ValueId v) {
        if (needs_.value[v]) return;
        needs_.value[v] = true;
        const Inst* def = defs_[v];
        // Uniform values are the same at every point: their derivatives are 0.
        if (!def || !def->type.varying || !differentiable(def->type.kind)) return;
        switch (def->op) {
        case Opcode::Const:
        case Opcode::B2F: return;
        case Opcode::Load:
        case Opcode::LoadElem:
            if (!needs_.slot[def->slot]) {
                needs_.slot[def->slot] = true;
                for (uint32_t k = store_begin_[def->slot]; k < store_begin_[def->slot + 1]; ++k)
                    push(stored_values_[k]);
            }
            return;
        case Opcode::Call:
        case Opcode::CallSe:
            if (has_zero_derivative(*def)) return;
            break;
        default: break;
        }
        for (ValueId op : def->ops) push(op);
    }

    const Function& fn_;
    Needs needs_;
    std::vector<const Inst*> defs_;
    std::vector<std::pair<SlotId, ValueId>> stored_; // every store: its slot and value
    std::vector<uint32_t> store_begin_;              // see group_stores()
    std::vector<ValueId> stored_values_;
    std::vector<const Inst*> calls_;
    std::vector<ValueId> work_;
};

} // namespace

Needs find_needs(const Function& fn) { return NeedsWalk(fn).run(); }

} // namespace sljit::passes::derivs
