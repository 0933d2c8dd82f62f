// The derivatives pass: Du, Dv, Deriv, area, calculatenormal, 2-argument filterstep and the
// filtered texture lookups become ordinary IR, by forward-mode differentiation of only the
// values they need (IR.md 11.1). This file: the driver, the region rewrite, companion slots.
#include "frontend/passes/derivatives.h"

#include "frontend/passes/passes.h"
#include "frontend/passes/util.h"

namespace sljit::passes {

using namespace ir;
using derivs::Dir;

// needs: the IR as lowered (before uniformity and masking; types as the checker gave them).
// guarantees: no kDerivs call remains; each needed value x has companions ∂x/∂u, ∂x/∂v
// computed right after it with ordinary ops (and calls); a varying slot that carries them
// has companion slots `$x.du`, `$x.dv` stored wherever x is stored, so control flow needs
// nothing special and the mask pass masks those stores like any other. A function without
// kDerivs calls is left alone after one scan (find_needs's).
bool run_derivatives(Function& fn) {
    derivs::Needs needs = derivs::find_needs(fn);
    if (!needs.any_call) return false;
    derivs::Context cx(fn, std::move(needs));
    return cx.run();
}

} // namespace sljit::passes

namespace sljit::passes::derivs {

using namespace ir;

Context::Context(Function& fn, Needs needs)
    : fn_(fn), needs_(std::move(needs)), b_(fn, scratch_, std::move(needs_.types)) {
    du_.assign(fn.next_value, kNoValue);
    dv_.assign(fn.next_value, kNoValue);
    replacement_.assign(fn.next_value, kNoValue);
    companions_.assign(fn.slots.size(), Companions{});
    stored_in_body_.assign(fn.slots.size(), false);
}

bool Context::run() {
    // Only the shader's own writes count: a lighting region sets L, Cl and Ol, whose
    // derivatives are 0 whatever the light does (see sources).
    walk(fn_.body, [&](const Inst& i) {
        if (i.op == Opcode::Store || i.op == Opcode::StoreElem) stored_in_body_[i.slot] = true;
        for (const SlotArg& a : i.slot_args)
            if (a.out) stored_in_body_[a.slot] = true;
    });
    make_companions();
    // Initializers run before the body, at binding: they see the globals as the renderer
    // gave them, so they read sources directly and never the body's companion slots.
    // Each initializer is rebuilt outside fn_.slots, which grows as hidden globals are added.
    for (SlotId s = 0; s < fn_.slots.size(); ++s) {
        if (fn_.slots[s].init.empty()) continue;
        Region init = std::move(fn_.slots[s].init);
        rewrite_root(init, false);
        fn_.slots[s].init = std::move(init);
    }
    rewrite_root(fn_.body, true);
    return true;
}

// A varying slot some needed value is loaded from carries companions, if its stores can be
// followed: locals always; parameters and globals only when the body writes them (else a
// load's partials are the source's, with no slot). Interface arrays carry none.
void Context::make_companions() {
    size_t n = fn_.slots.size();
    for (SlotId s = 0; s < n; ++s) {
        Slot& slot = fn_.slots[s];
        Kind k = slot.type.kind;
        if (!needs_.slot[s] || !slot.type.varying) continue;
        if (k != Kind::F32 && k != Kind::V3 && k != Kind::M44) continue;
        bool follow = slot.kind == SlotKind::Local ||
                      ((slot.kind == SlotKind::Param || slot.kind == SlotKind::Global) &&
                       stored_in_body_[s] && !slot.type.is_array());
        if (!follow) continue;
        Type t = slot.type;
        std::string base = slot.name;
        Companions c;
        c.du = b_.local(base + ".du", t);
        c.dv = b_.local(base + ".dv", t);
        companions_[s] = c;
    }
    companions_.resize(fn_.slots.size());
    stored_in_body_.resize(fn_.slots.size(), false);
}

// The body starts with the entry partials of every interface slot it writes and reads back.
void Context::init_interface_companions() {
    for (SlotId s = 0; s < companions_.size(); ++s) {
        Companions c = companions_[s]; // a copy: source() may add slots and grow companions_
        SlotKind kind = fn_.slots[s].kind;
        if (c.du == kNoSlot || kind == SlotKind::Local) continue;
        Kind k = fn_.slots[s].type.kind;
        for (Dir d : kDirs) {
            in_prologue([&] {
                // Parameters have derivative 0 (they are bound per primitive, not per point).
                ValueId src = kind == SlotKind::Global ? source(s, d) : kNoValue;
                b_.store(c.of(d), value_or_zero(src, k));
                return kNoValue;
            });
        }
    }
}

void Context::rewrite_root(Region& root, bool is_body) {
    in_body_ = is_body;
    prologue_.clear();
    zero_cache_.assign(8, kNoValue);
    spacing_cache_.assign(2, kNoValue);
    source_cache_.clear();
    st_cache_.assign(4, kNoValue);
    if (is_body) init_interface_companions();
    rewrite_region(root);
    if (!prologue_.empty()) {
        for (Inst& i : prologue_) resolve_operands(i);
        root.insts.insert(root.insts.begin(), std::make_move_iterator(prologue_.begin()),
                          std::make_move_iterator(prologue_.end()));
        prologue_.clear();
    }
}

// Uses come after their definition in the rewrite's order (a region before the code after
// its construct), so an instruction is resolved once, when it is rewritten or emitted.
inline void Context::resolve_operands(Inst& i) const {
    if (!any_replaced_) return;
    auto resolve = [&](ValueId& v) {
        while (v < replacement_.size() && replacement_[v] != kNoValue && replacement_[v] != v)
            v = replacement_[v];
    };
    for (ValueId& v : i.ops) resolve(v);
    resolve(i.mask);
}

// Most instructions need nothing emitted after them: a region stays in place up to the
// first one that does (or that is replaced), and only the rest is rebuilt.
void Context::rewrite_region(Region& r) {
    std::vector<Inst> rebuilt;
    bool rebuilding = false;
    for (size_t k = 0; k < r.insts.size(); ++k) {
        bool keep = rewrite_inst(r.insts[k]);
        if (keep) resolve_operands(r.insts[k]);
        if (!rebuilding && keep && scratch_.insts.empty()) continue;
        if (!rebuilding) {
            rebuilding = true;
            // Room for about one partial per instruction, so that growing seldom moves all.
            rebuilt.reserve(2 * r.insts.size() + scratch_.insts.size());
            for (size_t j = 0; j < k; ++j) rebuilt.push_back(std::move(r.insts[j]));
        }
        if (keep) rebuilt.push_back(std::move(r.insts[k]));
        flush_into(rebuilt);
    }
    if (rebuilding) r.insts = std::move(rebuilt);
}

bool Context::rewrite_inst(Inst& inst) {
    if (!inst.regions.empty()) {
        for (Region& sub : inst.regions) rewrite_region(sub);
        return true;
    }
    DerivCall what = classify_call(inst);
    if (what != DerivCall::None) {
        expand(inst, what); // emits the replacement and the partials of its result
        return false;
    }
    // The partials go into scratch_, to follow the instruction.
    if (inst.has_result() && inst.result < needs_.value.size() && needs_.value[inst.result])
        emit_partials(inst);
    if (inst.op == Opcode::Store || inst.op == Opcode::StoreElem || !inst.slot_args.empty())
        emit_companion_stores(inst);
    return true;
}

void Context::emit_partials(const Inst& i) {
    if (!i.type.varying) return; // uniform: 0
    if (i.op == Opcode::Load || i.op == Opcode::LoadElem) {
        emit_load_partials(i);
        return;
    }
    ValueId u = derive(i, Dir::U);
    ValueId v = derive(i, Dir::V);
    set_partials(i.result, u, v);
}

void Context::emit_load_partials(const Inst& load) {
    Companions c = companions_[load.slot];
    SlotKind kind = fn_.slots[load.slot].kind; // copies: source() may add slots
    bool interface = kind != SlotKind::Local;
    ValueId p[2] = {kNoValue, kNoValue};
    if (c.du != kNoSlot && (in_body_ || !interface)) {
        for (Dir d : kDirs)
            p[d == Dir::V] = load.op == Opcode::Load ? b_.load(c.of(d))
                                                     : b_.load_elem(c.of(d), load.ops[0]);
    } else if (kind == SlotKind::Global) {
        for (Dir d : kDirs) p[d == Dir::V] = source(load.slot, d);
    }
    set_partials(load.result, p[0], p[1]);
}

// After a store to a slot with companions: the stored value's partials go to them. After
// a call writing one through `out`: 0 (calls with outputs are not differentiated; IR.md).
void Context::emit_companion_stores(const Inst& i) {
    auto store_partials = [&](SlotId s, ValueId value, ValueId index) {
        Companions c = companions_[s];
        if (c.du == kNoSlot) return;
        if (!in_body_ && fn_.slots[s].kind != SlotKind::Local) return; // see rewrite_root
        Kind k = fn_.slots[s].type.kind;
        for (Dir d : kDirs) {
            ValueId p = value == kNoValue ? kNoValue : partial(value, d);
            ValueId z = value_or_zero(p, k);
            if (index == kNoValue)
                b_.store(c.of(d), z, i.mask);
            else
                b_.store_elem(c.of(d), index, z, i.mask);
        }
    };
    if (i.op == Opcode::Store) store_partials(i.slot, i.ops[0], kNoValue);
    if (i.op == Opcode::StoreElem) store_partials(i.slot, i.ops[1], i.ops[0]);
    for (const SlotArg& a : i.slot_args) {
        if (!a.out) continue;
        if (fn_.slots[a.slot].type.is_array()) continue; // no element to name: stays as is
        store_partials(a.slot, kNoValue, kNoValue);
    }
}

ValueId Context::partial(ValueId v, Dir d) const {
    const std::vector<ValueId>& p = d == Dir::U ? du_ : dv_;
    return v < p.size() ? p[v] : kNoValue;
}

void Context::set_partials(ValueId v, ValueId du, ValueId dv) {
    if (v >= du_.size()) return;
    du_[v] = du;
    dv_[v] = dv;
}

void Context::replace(ValueId old_value, ValueId with) {
    if (old_value >= replacement_.size()) return;
    replacement_[old_value] = with;
    any_replaced_ = true;
}

void Context::flush_into(std::vector<Inst>& out) {
    for (Inst& i : scratch_.insts) {
        resolve_operands(i);
        out.push_back(std::move(i));
    }
    scratch_.insts.clear();
}

// ---- zero-aware arithmetic

ValueId Context::zero(Kind k) {
    ValueId& z = zero_cache_[static_cast<int>(k)];
    if (z == kNoValue) {
        z = in_prologue([&] {
            if (k == Kind::V3) return b_.constant_v3(0, 0, 0);
            if (k == Kind::M44) return b_.constant_m44({});
            return b_.constant_f(0);
        });
    }
    return z;
}

ValueId Context::add(ValueId a, ValueId b) {
    if (a == kNoValue) return b;
    if (b == kNoValue) return a;
    return b_.fadd(a, b);
}

ValueId Context::sub(ValueId a, ValueId b) {
    if (b == kNoValue) return a;
    if (a == kNoValue) return b_.fneg(b);
    return b_.fsub(a, b);
}

ValueId Context::neg(ValueId a) { return a == kNoValue ? kNoValue : b_.fneg(a); }

ValueId Context::mul(ValueId a, ValueId b) {
    if (a == kNoValue || b == kNoValue) return kNoValue;
    return b_.fmul(a, b);
}

ValueId Context::div(ValueId a, ValueId b) { return a == kNoValue ? kNoValue : b_.fdiv(a, b); }

ValueId Context::call(std::string_view callee, std::initializer_list<ValueId> args) {
    std::vector<CallArg> a(args.begin(), args.end());
    Type result = callee.substr(callee.find('.') + 1, 1) == "f" ? uniform(Kind::F32)
                                                                : uniform(Kind::V3);
    return b_.call(result, callee, a);
}

ValueId Context::spacing(Dir d) {
    ValueId& cached = spacing_cache_[d == Dir::V];
    if (cached == kNoValue) {
        SlotId s = hidden_global(d == Dir::U ? "du" : "dv", Kind::F32);
        if (s == kNoSlot) return kNoValue;
        cached = in_prologue([&] { return b_.load(s); });
    }
    return cached;
}

SlotId Context::hidden_global(std::string_view name, Kind kind) {
    SlotId s = fn_.find_slot(name);
    if (s != kNoSlot) {
        Slot& slot = fn_.slots[s];
        if (slot.kind == SlotKind::Global)
            return slot.type.kind == kind && !slot.type.is_array() ? s : kNoSlot;
        if (slot.kind != SlotKind::Local) return kNoSlot;
        // An internal local is free to rename: the global takes its name.
        b_.rename_slot(s, fn_.unique_slot_name(std::string(name) + ".local"));
    }
    Slot g;
    g.name = name;
    g.kind = SlotKind::Global;
    g.type = varying(kind);
    g.readonly = true;
    s = fn_.add_slot(std::move(g));
    companions_.resize(fn_.slots.size());
    stored_in_body_.resize(fn_.slots.size(), false);
    return s;
}

} // namespace sljit::passes::derivs
