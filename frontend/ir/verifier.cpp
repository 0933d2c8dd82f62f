// Verifier: structure (regions, terminators, escapes), definitions and visibility, operand
// and result types per opcode, slot rules, and the uniformity and mask invariants.
#include "frontend/ir/verifier.h"

#include "frontend/ir/divergence.h"
#include "frontend/ir/printer.h"

#include <algorithm>
#include <array>
#include <string_view>

namespace sljit::ir {

namespace {

constexpr size_t kMaxErrors = 100;

// Characters of slot names (1) and of callee names, which may also hold '$' (2).
constexpr std::array<uint8_t, 256> kNameChars = [] {
    std::array<uint8_t, 256> t{};
    for (int c = 0; c < 256; ++c) {
        bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                  c == '_' || c == '.';
        t[c] = ok ? 3 : c == '$' ? 2 : 0;
    }
    return t;
}();

bool valid_name(const std::string& s, bool allow_dollar) {
    uint8_t need = allow_dollar ? 2 : 1;
    for (char c : s)
        if (!(kNameChars[static_cast<unsigned char>(c)] & need)) return false;
    return !s.empty();
}

struct Ctx {
    const Inst* inst; // enclosing construct
    int region;       // which of its regions
};

class Verifier {
public:
    explicit Verifier(const Function& fn) : fn_(fn) {}

    std::vector<std::string> run() {
        types_.assign(fn_.next_value, kVoid);
        defined_.assign(fn_.next_value, 0);
        visible_.assign(fn_.next_value, 0);
        exists_.assign(fn_.next_value, 0);
        walk(fn_, [&](const Inst& i) {
            if (i.result < fn_.next_value) exists_[i.result] = 1;
        });
        check_slots();
        for (size_t s = 0; s < fn_.slots.size(); ++s) {
            in_init_ = true;
            region(fn_.slots[s].init);
        }
        in_init_ = false;
        region(fn_.body);
        if (errors_.empty()) check_divergent_stores();
        return std::move(errors_);
    }

private:
    void error(std::string msg) {
        if (errors_.size() < kMaxErrors) errors_.push_back("@" + fn_.name + ": " + std::move(msg));
    }
    void error(const Inst& i, const std::string& msg) { error(inst_head(fn_, i) + ": " + msg); }

    void check_slots() {
        // Names seen so far, by open addressing in one array (the function's own lookup is a
        // linear scan, and a shader has about a hundred slots).
        size_t capacity = 16;
        while (capacity < 2 * fn_.slots.size()) capacity *= 2;
        std::vector<SlotId> seen(capacity, kNoSlot);
        for (const Slot& s : fn_.slots) {
            auto bad = [&](const char* what) { error("slot $" + s.name + ": " + what); };
            if (!valid_name(s.name, false)) bad("bad slot name");
            size_t at = std::hash<std::string_view>{}(s.name) & (capacity - 1);
            while (seen[at] != kNoSlot && fn_.slots[seen[at]].name != s.name)
                at = (at + 1) & (capacity - 1);
            if (seen[at] != kNoSlot) bad("declared twice");
            else seen[at] = static_cast<SlotId>(&s - fn_.slots.data());
            if (s.type.is_void()) bad("slot has no type");
            if (s.type.kind == Kind::Str && s.type.varying) bad("strings are always uniform");
            if (s.type.is_array() && s.type.kind == Kind::B) bad("no arrays of b");
            if (s.kind == SlotKind::Mask && !(s.type == varying(Kind::B)))
                bad("a mask slot has type v.b");
            if (s.readonly && s.kind != SlotKind::Global) bad("only globals are readonly");
            if (s.output && s.kind != SlotKind::Param) bad("only params are outputs");
            if (!s.init.empty() && s.kind != SlotKind::Param) bad("only params have initializers");
        }
    }

    // ----- regions, definitions and visibility

    void region(const Region& r) {
        size_t mark = defs_.size();
        for (size_t k = 0; k < r.insts.size(); ++k) {
            const Inst& i = r.insts[k];
            if (i.info().terminator && k + 1 != r.insts.size())
                error(i, "a terminator must be the last instruction of its region");
            inst(i);
            if (i.has_result() && i.result < fn_.next_value && !visible_[i.result]) {
                visible_[i.result] = 1;
                defs_.push_back(i.result);
            }
        }
        for (size_t k = mark; k < defs_.size(); ++k) visible_[defs_[k]] = 0;
        defs_.resize(mark);
    }

    bool operand_ok(const Inst& i, ValueId v) {
        if (v == kNoValue || v >= fn_.next_value || !exists_[v]) {
            error(i, "operand %" + (v == kNoValue ? std::string("?") : std::to_string(v)) +
                         " is not defined");
            return false;
        }
        if (!visible_[v]) {
            error(i, "operand %" + std::to_string(v) +
                         " is not defined before this use in this or an enclosing region");
            return false;
        }
        return true;
    }

    Type t(ValueId v) const { return types_[v]; }

    void inst(const Inst& i) {
        if (i.regions.size() != static_cast<size_t>(i.info().regions)) {
            error(i, "wrong number of regions");
            return;
        }
        bool ops_ok = true;
        for (ValueId v : i.ops) ops_ok = operand_ok(i, v) && ops_ok;
        if (i.mask != kNoValue) ops_ok = operand_ok(i, i.mask) && ops_ok;
        if (i.has_result()) {
            if (i.result >= fn_.next_value) {
                error(i, "value id beyond the function's next_value");
            } else if (defined_[i.result]) {
                error(i, "%" + std::to_string(i.result) + " is defined twice");
            } else {
                defined_[i.result] = 1;
                types_[i.result] = i.type;
            }
            if (i.type.is_void() || i.type.is_array()) error(i, "a value must have a scalar type");
            if (i.type.kind == Kind::Str && i.type.varying) error(i, "strings are always uniform");
        } else if (i.info().has_result && !is_call(i.op)) {
            error(i, "missing result");
        }
        if (ops_ok) types_ok(i);
        control(i);
    }

    // ----- types per opcode

    void want_ops(const Inst& i, size_t n) {
        if (i.ops.size() != n) throw std::string("expects " + std::to_string(n) + " operand(s)");
    }
    void want_kind(const Inst& i, size_t k, Kind kind) {
        if (t(i.ops[k]).kind != kind)
            throw std::string("operand %" + std::to_string(i.ops[k]) + " is " +
                              kind_name(t(i.ops[k]).kind) + ", expected " + kind_name(kind));
    }
    void want_result(const Inst& i, Kind kind) {
        if (i.type.kind != kind)
            throw std::string("result is ") + kind_name(i.type.kind) + ", expected " + kind_name(kind);
    }
    void same_kinds(const Inst& i, bool allow_m44, bool allow_other) {
        Kind k = t(i.ops[0]).kind;
        for (ValueId v : i.ops)
            if (t(v).kind != k) throw std::string("operands must have the same kind");
        bool ok = k == Kind::F32 || k == Kind::V3 || (allow_m44 && k == Kind::M44) ||
                  (allow_other && (k == Kind::Str || k == Kind::B || k == Kind::M44));
        if (!ok) throw std::string("operands of kind ") + kind_name(k) + " not allowed";
    }
    const Slot* want_slot(const Inst& i, bool array) {
        if (i.slot >= fn_.slots.size()) throw std::string("no such slot");
        const Slot& s = fn_.slots[i.slot];
        if (s.type.is_array() != array)
            throw std::string(array ? "slot $" + s.name + " is not an array (use load/store)"
                                    : "slot $" + s.name + " is an array (use load.elem/store.elem)");
        return &s;
    }
    void want_writable(const Inst& i, const Slot& s) {
        (void)i;
        if (s.readonly) throw std::string("stores to readonly global $" + s.name);
    }
    void want_mask_allowed(const Inst& i) {
        if (i.mask == kNoValue) return;
        if (!fn_.masked) throw std::string("mask operand before the mask pass");
        if (t(i.mask).kind != Kind::B) throw std::string("mask operand must be b");
    }

    void types_ok(const Inst& i) {
        try {
            signature(i);
            if (i.has_result() && !i.type.varying && i.op != Opcode::Any && i.op != Opcode::All) {
                for (ValueId v : i.ops)
                    if (t(v).varying)
                        throw std::string("uniform result computed from varying operand %" +
                                          std::to_string(v));
                if (is_call(i.op))
                    for (const SlotArg& a : i.slot_args)
                        if (!a.out && a.slot < fn_.slots.size() && fn_.slots[a.slot].type.varying)
                            throw std::string("uniform result computed from varying slot $" +
                                              fn_.slots[a.slot].name);
            }
        } catch (const std::string& msg) {
            error(i, msg);
        }
    }

    void signature(const Inst& i) {
        switch (i.op) {
        case Opcode::Const: {
            want_ops(i, 0);
            if (i.type.varying) throw std::string("a constant is uniform");
            int n = component_count(i.type.kind);
            bool numeric = i.type.kind == Kind::F32 || i.type.kind == Kind::V3 || i.type.kind == Kind::M44;
            if (numeric && static_cast<int>(i.fimm.size()) != n)
                throw std::string("constant needs " + std::to_string(n) + " component(s)");
            if (i.type.kind == Kind::B && i.imm != 0 && i.imm != 1) throw std::string("bad b constant");
            return;
        }
        case Opcode::Load: {
            const Slot* s = want_slot(i, false);
            want_ops(i, 0);
            if (i.type.kind != s->type.kind) throw std::string("load type differs from the slot's");
            if (s->type.varying && !i.type.varying) throw std::string("uniform load of a varying slot");
            return;
        }
        case Opcode::LoadElem: {
            const Slot* s = want_slot(i, true);
            want_ops(i, 1);
            want_kind(i, 0, Kind::F32);
            if (i.type.kind != s->type.kind) throw std::string("load type differs from the slot's");
            if (s->type.varying && !i.type.varying) throw std::string("uniform load of a varying slot");
            return;
        }
        case Opcode::Store:
        case Opcode::StoreElem: {
            bool elem = i.op == Opcode::StoreElem;
            const Slot* s = want_slot(i, elem);
            want_ops(i, elem ? 2 : 1);
            if (elem) want_kind(i, 0, Kind::F32);
            ValueId v = i.ops.back();
            if (t(v).kind != s->type.kind)
                throw std::string("stores ") + kind_name(t(v).kind) + " to $" + s->name + " of kind " +
                    kind_name(s->type.kind);
            want_writable(i, *s);
            if (!s->type.varying && (t(v).varying || (elem && t(i.ops[0]).varying)))
                throw std::string("stores a varying value to uniform slot $" + s->name);
            want_mask_allowed(i);
            if (i.mask != kNoValue && !s->type.varying)
                throw std::string("masked store to uniform slot $" + s->name);
            return;
        }
        case Opcode::FAdd:
        case Opcode::FSub:
        case Opcode::FMul:
        case Opcode::FDiv:
        case Opcode::FMin:
        case Opcode::FMax:
            want_ops(i, 2);
            same_kinds(i, true, false);
            want_result(i, t(i.ops[0]).kind);
            return;
        case Opcode::FNeg:
            want_ops(i, 1);
            same_kinds(i, true, false);
            want_result(i, t(i.ops[0]).kind);
            return;
        case Opcode::Fma:
            want_ops(i, 3);
            same_kinds(i, false, false);
            want_result(i, t(i.ops[0]).kind);
            return;
        case Opcode::Dot:
        case Opcode::Cross:
            want_ops(i, 2);
            want_kind(i, 0, Kind::V3);
            want_kind(i, 1, Kind::V3);
            want_result(i, i.op == Opcode::Dot ? Kind::F32 : Kind::V3);
            return;
        case Opcode::Extract:
        case Opcode::Insert:
            want_ops(i, i.op == Opcode::Extract ? 1 : 2);
            want_kind(i, 0, Kind::V3);
            if (i.op == Opcode::Insert) want_kind(i, 1, Kind::F32);
            if (i.imm < 0 || i.imm > 2) throw std::string("component must be 0, 1 or 2");
            want_result(i, i.op == Opcode::Extract ? Kind::F32 : Kind::V3);
            return;
        case Opcode::Make3:
            want_ops(i, 3);
            for (size_t k = 0; k < 3; ++k) want_kind(i, k, Kind::F32);
            want_result(i, Kind::V3);
            return;
        case Opcode::Splat:
            want_ops(i, 1);
            want_kind(i, 0, Kind::F32);
            want_result(i, Kind::V3);
            return;
        case Opcode::MMul:
            want_ops(i, 2);
            want_kind(i, 0, Kind::M44);
            want_kind(i, 1, Kind::M44);
            want_result(i, Kind::M44);
            return;
        case Opcode::MComp:
        case Opcode::MInsert:
            want_ops(i, i.op == Opcode::MComp ? 1 : 2);
            want_kind(i, 0, Kind::M44);
            if (i.op == Opcode::MInsert) want_kind(i, 1, Kind::F32);
            if (i.imm < 0 || i.imm > 15) throw std::string("matrix element must be 0..15");
            want_result(i, i.op == Opcode::MComp ? Kind::F32 : Kind::M44);
            return;
        case Opcode::FcmpEq:
        case Opcode::FcmpNe:
            want_ops(i, 2);
            same_kinds(i, true, true);
            want_result(i, Kind::B);
            return;
        case Opcode::FcmpLt:
        case Opcode::FcmpLe:
        case Opcode::FcmpGt:
        case Opcode::FcmpGe:
            want_ops(i, 2);
            want_kind(i, 0, Kind::F32);
            want_kind(i, 1, Kind::F32);
            want_result(i, Kind::B);
            return;
        case Opcode::And:
        case Opcode::Or:
        case Opcode::MaskAnd:
        case Opcode::MaskAndNot:
        case Opcode::MaskOr:
            want_ops(i, 2);
            want_kind(i, 0, Kind::B);
            want_kind(i, 1, Kind::B);
            want_result(i, Kind::B);
            return;
        case Opcode::Not:
        case Opcode::MaskNot:
            want_ops(i, 1);
            want_kind(i, 0, Kind::B);
            want_result(i, Kind::B);
            return;
        case Opcode::Any:
        case Opcode::All:
            want_ops(i, 1);
            want_kind(i, 0, Kind::B);
            want_result(i, Kind::B);
            if (i.type.varying) throw std::string("any/all give a uniform b");
            return;
        case Opcode::Select:
        case Opcode::Blend:
            want_ops(i, 3);
            want_kind(i, 0, Kind::B);
            if (t(i.ops[1]).kind != t(i.ops[2]).kind) throw std::string("both arms must have the same kind");
            want_result(i, t(i.ops[1]).kind);
            return;
        case Opcode::B2F:
            want_ops(i, 1);
            want_kind(i, 0, Kind::B);
            want_result(i, Kind::F32);
            return;
        case Opcode::MaskEntry:
        case Opcode::MaskLight:
            want_ops(i, 0);
            if (!(i.type == varying(Kind::B))) throw std::string("a lane mask has type v.b");
            if (!fn_.masked) throw std::string("mask values appear only after the mask pass");
            return;
        case Opcode::Call:
        case Opcode::CallSe: call_ok(i); return;
        default: return; // control flow: control()
        }
    }

    void call_ok(const Inst& i) {
        if (!valid_name(i.name, true)) throw std::string("bad callee name");
        if (i.imm & ~kCallVarying) throw std::string("bad call flags");
        if ((i.imm & kCallVarying) && i.has_result() && !i.type.varying)
            throw std::string("a varying call has a varying result");
        size_t total = i.ops.size() + i.slot_args.size();
        bool varying_in = i.type.varying;
        for (ValueId v : i.ops) varying_in = varying_in || t(v).varying;
        for (size_t k = 0; k < i.slot_args.size(); ++k) {
            const SlotArg& a = i.slot_args[k];
            if (a.pos >= total || (k && a.pos <= i.slot_args[k - 1].pos))
                throw std::string("bad slot argument position");
            if (a.slot >= fn_.slots.size()) throw std::string("no such slot argument");
            if (!a.out) varying_in = varying_in || fn_.slots[a.slot].type.varying;
        }
        for (const SlotArg& a : i.slot_args) {
            if (!a.out) continue;
            const Slot& s = fn_.slots[a.slot];
            want_writable(i, s);
            if (varying_in && !s.type.varying)
                throw std::string("varying call writes uniform slot $" + s.name);
        }
        want_mask_allowed(i);
    }

    // ----- control flow

    void control(const Inst& i) {
        switch (i.op) {
        case Opcode::If:
            cond_ok(i, i.ops.size() == 1 ? i.ops[0] : kNoValue, "if");
            nest(i);
            return;
        case Opcode::Loop: {
            const Region& c = i.regions[0];
            if (c.empty() || c.insts.back().op != Opcode::Cond)
                error(i, "a loop's cond region must end with 'cond'");
            nest(i);
            return;
        }
        case Opcode::Cond:
            if (ctx_.empty() || ctx_.back().inst->op != Opcode::Loop || ctx_.back().region != 0)
                error(i, "'cond' outside a loop's cond region");
            cond_ok(i, i.ops.size() == 1 ? i.ops[0] : kNoValue, "loop");
            return;
        case Opcode::Break:
        case Opcode::Continue: escape_depth(i); return;
        case Opcode::FnRet:
        case Opcode::Return: escape_target(i); return;
        case Opcode::FnBlock: nest(i); return;
        case Opcode::MaskLight: {
            bool inside = false;
            for (const Ctx& c : ctx_) inside = inside || is_lighting(c.inst->op);
            if (!inside) error(i, "mask.light outside a lighting region");
            return;
        }
        case Opcode::Illuminance:
        case Opcode::Illuminate:
        case Opcode::Solar: lighting(i); return;
        default: return;
        }
    }

    void nest(const Inst& i) {
        for (size_t k = 0; k < i.regions.size(); ++k) {
            ctx_.push_back({&i, static_cast<int>(k)});
            region(i.regions[k]);
            ctx_.pop_back();
        }
    }

    void cond_ok(const Inst& i, ValueId c, const char* what) {
        if (c == kNoValue || c >= fn_.next_value || !defined_[c]) {
            if (c == kNoValue) error(i, std::string(what) + " needs one condition");
            return;
        }
        if (t(c).kind != Kind::B) error(i, std::string(what) + " condition must be b");
        if (fn_.masked && t(c).varying)
            error(i, std::string("varying ") + what + " condition after the mask pass");
    }

    void escape_depth(const Inst& i) {
        if (i.imm < 1) {
            error(i, "depth must be at least 1");
            return;
        }
        int loops = 0;
        for (auto it = ctx_.rbegin(); it != ctx_.rend(); ++it) {
            const Inst* c = it->inst;
            if (c->op == Opcode::FnBlock || is_lighting(c->op)) break;
            if (c->op == Opcode::Loop) {
                if (it->region != 1) {
                    error(i, "break/continue in a loop's cond or step region");
                    return;
                }
                if (++loops == i.imm) return;
            }
        }
        error(i, "depth " + std::to_string(i.imm) + " exceeds the " + std::to_string(loops) +
                     " enclosing loop(s)");
    }

    void escape_target(const Inst& i) {
        for (auto it = ctx_.rbegin(); it != ctx_.rend(); ++it) {
            const Inst* c = it->inst;
            if (i.op == Opcode::FnRet && c->op == Opcode::FnBlock) return;
            if (c->op == Opcode::Loop && it->region != 1) {
                error(i, "escape from a loop's cond or step region");
                return;
            }
        }
        if (i.op == Opcode::FnRet) error(i, "fnret outside a fnblock");
        else if (in_init_) error(i, "return in a parameter initializer");
    }

    void lighting(const Inst& i) {
        size_t n = i.ops.size();
        bool defined = true;
        for (ValueId v : i.ops) defined = defined && v < fn_.next_value && defined_[v];
        bool ok = true;
        auto kind_at = [&](size_t k, Kind want) {
            if (k >= n || t(i.ops[k]).kind != want) ok = false;
        };
        if (defined) {
            if (i.op == Opcode::Illuminance) {
                if (n < 1 || n > 4) ok = false;
                size_t p = (n == 2 || n == 4) ? 1 : 0;
                if (p == 1) kind_at(0, Kind::Str);
                kind_at(p, Kind::V3);
                if (n - p == 3) {
                    kind_at(p + 1, Kind::V3);
                    kind_at(p + 2, Kind::F32);
                }
                if (fn_.kind != ShaderKind::Surface && fn_.kind != ShaderKind::Volume)
                    error(i, "illuminance only in surface and volume shaders");
            } else if (i.op == Opcode::Illuminate) {
                if (n != 1 && n != 3) ok = false;
                kind_at(0, Kind::V3);
                if (n == 3) {
                    kind_at(1, Kind::V3);
                    kind_at(2, Kind::F32);
                }
            } else {
                if (n != 0 && n != 2) ok = false;
                if (n == 2) {
                    kind_at(0, Kind::V3);
                    kind_at(1, Kind::F32);
                }
            }
            if (i.op != Opcode::Illuminance && fn_.kind != ShaderKind::Light)
                error(i, "illuminate and solar only in light shaders");
        }
        if (defined && !ok) error(i, "bad operands (see IR.md for the forms)");
        if (fn_.masked && i.mask == kNoValue) error(i, "a lighting region needs its mask after the mask pass");
        if (!fn_.masked && i.mask != kNoValue) error(i, "mask operand before the mask pass");
        for (const Ctx& c : ctx_)
            if (is_lighting(c.inst->op)) error(i, "lighting regions do not nest");
        nest(i);
    }

    // Before the mask pass: a store to a uniform slot inside a varying `if` would make the
    // slot differ per lane, unless every use of the slot is inside that same `if` (a
    // uniform declared there: the lanes that get there agree). Loops and lighting bodies
    // run uniformly, an iteration at a time, so uniform stores in them are fine (IR.md §9).
    void check_divergent_stores() {
        if (fn_.masked) return;
        // The varying ifs form a tree (node 0: outside all); each slot keeps the innermost
        // node enclosing every access to it, each store the node it stands in.
        if_nodes_.assign(1, IfNode{0, 0});
        enclosing_.assign(fn_.slots.size(), kNoNode);
        stores_.clear();
        for (const Slot& sl : fn_.slots) note_accesses(sl.init, 0);
        note_accesses(fn_.body, 0);
        std::vector<const Store*> bad;
        for (const Store& st : stores_) {
            // Interface slots live outside all ifs; a local only needs its own.
            uint32_t common = fn_.slots[st.slot].kind == SlotKind::Local
                                  ? if_nodes_[enclosing_[st.slot]].depth : 0;
            if (if_nodes_[st.node].depth > common) bad.push_back(&st);
        }
        std::stable_sort(bad.begin(), bad.end(),
                         [](const Store* x, const Store* y) { return x->slot < y->slot; });
        for (const Store* st : bad)
            error(*st->inst, "stores uniform slot $" + fn_.slots[st->slot].name +
                                 " under varying control flow");
    }

    void note_accesses(const Region& r, uint32_t node) {
        for (const Inst& i : r.insts) {
            if (i.op == Opcode::Load || i.op == Opcode::LoadElem) note(i, i.slot, false, node);
            if (i.op == Opcode::Store || i.op == Opcode::StoreElem) note(i, i.slot, true, node);
            if (is_call(i.op))
                for (const SlotArg& a : i.slot_args) note(i, a.slot, a.out, node);
            if (i.regions.empty()) continue;
            uint32_t inner = node;
            if (i.op == Opcode::If && !i.ops.empty() && varying_value(types_, i.ops[0])) {
                inner = static_cast<uint32_t>(if_nodes_.size());
                if_nodes_.push_back(IfNode{node, if_nodes_[node].depth + 1});
            }
            for (const Region& sub : i.regions) note_accesses(sub, inner);
        }
    }

    void note(const Inst& i, SlotId s, bool store, uint32_t node) {
        if (s >= fn_.slots.size() || fn_.slots[s].type.varying) return;
        enclosing_[s] = enclosing_[s] == kNoNode ? node : common_if(enclosing_[s], node);
        if (store) stores_.push_back(Store{&i, s, node});
    }

    // The innermost varying if enclosing both nodes.
    uint32_t common_if(uint32_t a, uint32_t b) const {
        while (if_nodes_[a].depth > if_nodes_[b].depth) a = if_nodes_[a].parent;
        while (if_nodes_[b].depth > if_nodes_[a].depth) b = if_nodes_[b].parent;
        while (a != b) {
            a = if_nodes_[a].parent;
            b = if_nodes_[b].parent;
        }
        return a;
    }

    struct IfNode {
        uint32_t parent;
        uint32_t depth; // varying ifs around it and itself
    };
    struct Store {
        const Inst* inst;
        SlotId slot;
        uint32_t node;
    };
    static constexpr uint32_t kNoNode = ~0u;

    const Function& fn_;
    std::vector<std::string> errors_;
    std::vector<Type> types_;
    std::vector<uint8_t> defined_, visible_, exists_;
    std::vector<ValueId> defs_; // values each open region defined, innermost last
    std::vector<Ctx> ctx_;
    bool in_init_ = false;
    std::vector<IfNode> if_nodes_; // check_divergent_stores's
    std::vector<uint32_t> enclosing_;
    std::vector<Store> stores_;
};

} // namespace

std::vector<std::string> verify(const Function& fn) { return Verifier(fn).run(); }

std::vector<std::string> verify(const Module& m) {
    std::vector<std::string> all;
    for (const Function& fn : m.functions) {
        std::vector<std::string> e = verify(fn);
        all.insert(all.end(), e.begin(), e.end());
    }
    return all;
}

} // namespace sljit::ir
