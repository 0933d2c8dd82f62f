// Constant folding: evaluates pure operators on constants, applies exact identities, and
// replaces branches on constants by the code that runs.
#include "frontend/ir/constant.h"
#include "frontend/passes/passes.h"
#include "frontend/passes/util.h"

#include <cmath>
#include <optional>

namespace sljit::passes {

using namespace ir;

namespace {

struct Def {
    Opcode op = Opcode::Const;
    int32_t imm = 0;
    OperandList ops;
};

class Folder {
public:
    explicit Folder(Function& fn)
        : fn_(fn), consts_(fn.next_value), defs_(fn.next_value), repl_(fn.next_value, kNoValue) {}

    bool run() {
        for (Slot& s : fn_.slots) region(s.init);
        region(fn_.body);
        return changed_;
    }

private:
    ValueId resolve(ValueId v) const { return resolve_replacement(repl_, v); }
    const Constant* konst(ValueId v) const {
        return v < consts_.size() && consts_[v] ? &*consts_[v] : nullptr;
    }
    bool is_value(ValueId v, float x) const {
        const Constant* c = konst(v);
        if (!c || (c->kind != Kind::F32 && c->kind != Kind::V3 && c->kind != Kind::M44)) return false;
        for (int k = 0; k < component_count(c->kind); ++k)
            if (c->f[k] != x || std::signbit(c->f[k]) != std::signbit(x)) return false;
        return true;
    }
    const Constant* konst_b(ValueId v) const {
        const Constant* c = konst(v);
        return c && c->kind == Kind::B ? c : nullptr;
    }
    void replace(Inst& i, ValueId with) {
        repl_[i.result] = with;
        changed_ = true;
    }
    void become_const(Inst& i, const Constant& c) {
        ValueId r = i.result;
        i = constant_inst(r, c);
        changed_ = true;
    }

    // Splices `taken` into r at idx in place of the construct there.
    void splice(Region& r, size_t idx, Region taken) {
        r.insts.erase(r.insts.begin() + idx);
        r.insts.insert(r.insts.begin() + idx, std::make_move_iterator(taken.insts.begin()),
                       std::make_move_iterator(taken.insts.end()));
        changed_ = true;
    }

    void region(Region& r) {
        for (size_t idx = 0; idx < r.insts.size();) {
            Inst& i = r.insts[idx];
            for (ValueId& v : i.ops) v = resolve(v);
            if (i.mask != kNoValue) i.mask = resolve(i.mask);

            if (i.op == Opcode::If) {
                if (const Constant* c = konst_b(i.ops[0])) {
                    splice(r, idx, std::move(i.regions[c->b ? 0 : 1]));
                    continue; // fold the spliced code where it now stands
                }
                for (Region& sub : i.regions) region(sub);
            } else if (i.op == Opcode::Loop) {
                region(i.regions[0]);
                const Region& cr = i.regions[0];
                const Constant* c = nullptr;
                if (!cr.empty() && cr.insts.back().op == Opcode::Cond && !cr.insts.back().ops.empty())
                    c = konst_b(resolve(cr.insts.back().ops[0]));
                if (c && !c->b) {
                    // The condition is evaluated once and is false: only its code runs.
                    Region once = std::move(i.regions[0]);
                    once.insts.pop_back();
                    size_t n = once.insts.size();
                    splice(r, idx, std::move(once));
                    idx += n;
                    continue;
                }
                region(i.regions[1]);
                region(i.regions[2]);
            } else if (!i.regions.empty()) {
                for (Region& sub : i.regions) region(sub);
            } else if (i.op == Opcode::Const) {
                // recorded below
            } else if (i.info().pure && i.has_result() && !is_call(i.op)) {
                fold(i);
            }
            if (r.insts[idx].has_result()) record(r.insts[idx]);
            if (r.insts[idx].info().terminator && idx + 1 < r.insts.size()) {
                r.insts.resize(idx + 1); // unreachable after the terminator
                changed_ = true;
            }
            ++idx;
        }
    }

    // Remembers constants, and the definitions identity() looks through.
    void record(const Inst& i) {
        if (i.result >= consts_.size()) return;
        if (i.op == Opcode::Const) {
            Constant c;
            if (constant_of(i, c)) consts_[i.result] = std::move(c);
            return;
        }
        if (looked_through(i.op)) defs_[i.result] = Def{i.op, i.imm, i.ops};
    }
    static bool looked_through(Opcode op) {
        return op == Opcode::FNeg || op == Opcode::Not || op == Opcode::Make3 ||
               op == Opcode::Splat || op == Opcode::Insert;
    }

    void fold(Inst& i) {
        if (i.op == Opcode::MaskEntry || i.op == Opcode::MaskLight) return;
        SmallVector<const Constant*, 4> ops; // operands fit inline: no allocation
        for (ValueId v : i.ops) {
            const Constant* c = konst(v);
            if (!c) break;
            ops.push_back(c);
        }
        if (ops.size() == i.ops.size() && !ops.empty()) {
            Constant out;
            if (evaluate(i.op, i.imm, {ops.data(), ops.size()}, out) && out.kind == i.type.kind) {
                become_const(i, out);
                return;
            }
        }
        identity(i);
    }

    const Def* def_of(ValueId v) const {
        return v < defs_.size() && defs_[v] ? &*defs_[v] : nullptr;
    }

    // Identities that hold for every input, including -0, inf and NaN.
    void identity(Inst& i) {
        const OperandList& o = i.ops;
        switch (i.op) {
        case Opcode::FMul:
            if (is_value(o[1], 1.0f)) return replace(i, o[0]);
            if (is_value(o[0], 1.0f)) return replace(i, o[1]);
            return;
        case Opcode::FDiv:
            if (is_value(o[1], 1.0f)) return replace(i, o[0]);
            return;
        case Opcode::FAdd:
            if (is_value(o[1], -0.0f)) return replace(i, o[0]);
            if (is_value(o[0], -0.0f)) return replace(i, o[1]);
            return;
        case Opcode::FSub:
            if (is_value(o[1], 0.0f)) return replace(i, o[0]);
            return;
        case Opcode::FNeg:
        case Opcode::Not:
            if (const Def* d = def_of(o[0]); d && d->op == i.op) return replace(i, d->ops[0]);
            return;
        case Opcode::And:
        case Opcode::Or: {
            bool is_and = i.op == Opcode::And;
            for (int k = 0; k < 2; ++k) {
                if (const Constant* c = konst_b(o[k])) {
                    if (c->b == is_and) return replace(i, o[1 - k]); // x & true, x | false
                    Constant r;
                    r.kind = Kind::B;
                    r.b = !is_and;
                    return become_const(i, r); // x & false, x | true
                }
            }
            if (o[0] == o[1]) return replace(i, o[0]);
            return;
        }
        case Opcode::Select:
            if (const Constant* c = konst_b(o[0])) return replace(i, c->b ? o[1] : o[2]);
            if (o[1] == o[2]) return replace(i, o[1]);
            return;
        case Opcode::Extract:
            if (const Def* d = def_of(o[0])) {
                if (d->op == Opcode::Make3) return replace(i, d->ops[i.imm]);
                if (d->op == Opcode::Splat) return replace(i, d->ops[0]);
                if (d->op == Opcode::Insert && d->imm == i.imm) return replace(i, d->ops[1]);
            }
            return;
        default: return;
        }
    }

    Function& fn_;
    std::vector<std::optional<Constant>> consts_;
    std::vector<std::optional<Def>> defs_;
    std::vector<ValueId> repl_;
    bool changed_ = false;
};

} // namespace

// fold
// needs: a verified function.
// guarantees: no pure operator (but calls) has only constant operands; no if or loop
//   condition is a known constant false (if: a known true either); exact identities
//   (x*1, x/1, x+(-0), x-0, --x, !!x, b&true, b|false, select on a constant or equal arms,
//   extract of make3/splat/insert) are applied by renaming uses; code after a terminator
//   is gone. Leaves the dead definitions to dce.
bool run_fold(Function& fn) {
    Folder f(fn);
    bool changed = f.run();
    return changed;
}

} // namespace sljit::passes
