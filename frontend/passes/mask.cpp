// The mask pass: varying control flow becomes lane masks (ISPC style), so that every
// if/loop condition left is uniform. The exact lowering of each construct is in IR.md,
// "The mask pass"; this file follows it case by case.
#include "frontend/ir/divergence.h"
#include "frontend/passes/passes.h"

#include <unordered_map>
#include <unordered_set>

namespace sljit::passes {

using namespace ir;

namespace {

// An open construct of the original function while its regions are lowered (which of
// its regions we are in); its mask slots, if masked, are in Masker::loops_/fnblocks_.
struct Scope {
    const Inst* inst;
    int region;
};

struct LoopSlots {
    SlotId run = kNoSlot;  // lanes still looping
    SlotId iter = kNoSlot; // lanes in this iteration (== run when no masked continue)
};

class Masker {
public:
    explicit Masker(Function& fn) : fn_(fn), orig_(detach_body(fn)) {
        d_ = analyze_divergence_and_types(orig_, types_);
        find_escape_effects();
    }

    void run() {
        for (size_t s = 0; s < orig_.slots.size(); ++s) {
            if (orig_.slots[s].init.empty()) continue;
            Region out;
            begin_root();
            lower(orig_.slots[s].init, 0, orig_.slots[s].init.insts.size(), out, kNoValue);
            end_root(out);
            fn_.slots[s].init = std::move(out);
        }
        Region body;
        begin_root();
        if (d_.masked_return) {
            fn_live_ = new_mask_slot("live");
            store(body, fn_live_, materialize(kNoValue));
        }
        lower(orig_.body, 0, orig_.body.insts.size(), body, kNoValue);
        end_root(body);
        fn_.body = std::move(body);
        fn_.masked = true;
    }

private:
    // The function as lowering starts: the body and the initializers, rebuilt from
    // scratch, move out of fn; the slots are copied.
    static Function detach_body(Function& fn) {
        Region body = std::move(fn.body);
        fn.body = Region{};
        std::vector<Region> inits;
        inits.reserve(fn.slots.size());
        for (Slot& s : fn.slots) {
            inits.push_back(std::move(s.init));
            s.init = Region{};
        }
        Function orig = fn;
        orig.body = std::move(body);
        for (size_t s = 0; s < inits.size(); ++s) orig.slots[s].init = std::move(inits[s]);
        return orig;
    }

    // ----- emission helpers

    ValueId emit(Region& out, Opcode op, Type t, OperandList ops) {
        Inst i;
        i.op = op;
        i.type = t;
        i.ops = std::move(ops);
        i.result = fn_.new_value();
        out.insts.push_back(std::move(i));
        return out.insts.back().result;
    }
    ValueId mask_op(Region& out, Opcode op, ValueId a, ValueId b = kNoValue) {
        OperandList ops{a};
        if (b != kNoValue) ops.push_back(b);
        return emit(out, op, varying(Kind::B), std::move(ops));
    }
    ValueId any(Region& out, ValueId m) { return emit(out, Opcode::Any, uniform(Kind::B), {m}); }
    ValueId load(Region& out, SlotId s) {
        Inst i;
        i.op = Opcode::Load;
        i.type = varying(Kind::B);
        i.slot = s;
        i.result = fn_.new_value();
        out.insts.push_back(std::move(i));
        return out.insts.back().result;
    }
    void store(Region& out, SlotId s, ValueId v) {
        Inst i;
        i.op = Opcode::Store;
        i.slot = s;
        i.ops = {v};
        out.insts.push_back(std::move(i));
    }
    // slot &= ~m: the lanes of m leave whatever the slot tracks.
    void clear(Region& out, SlotId s, ValueId m) {
        ValueId old = load(out, s);
        store(out, s, mask_op(out, Opcode::MaskAndNot, old, m));
    }
    SlotId new_mask_slot(const std::string& name) {
        Slot s;
        s.name = fn_.unique_slot_name(name);
        s.kind = SlotKind::Mask;
        s.type = varying(Kind::B);
        return fn_.add_slot(std::move(s));
    }
    static Inst shell(const Inst& i) {
        Inst n;
        n.op = i.op;
        n.type = i.type;
        n.result = i.result;
        n.slot = i.slot;
        n.imm = i.imm;
        n.mask = i.mask;
        n.ops = i.ops;
        n.fimm = i.fimm;
        n.name = i.name;
        n.slot_args = i.slot_args;
        n.regions.resize(i.regions.size());
        return n;
    }

    // ----- the current mask. kNoValue means "every lane this invocation runs", which needs
    // no instruction until something has to name it.

    void begin_root() {
        entry_ = fn_.new_value();
        entry_used_ = false;
    }
    void end_root(Region& out) {
        if (!entry_used_) return;
        Inst i;
        i.op = Opcode::MaskEntry;
        i.type = varying(Kind::B);
        i.result = entry_;
        out.insts.insert(out.insts.begin(), std::move(i));
    }
    ValueId materialize(ValueId cur) {
        if (cur != kNoValue) return cur;
        entry_used_ = true;
        return entry_;
    }

    // The slot that loses lanes whenever anything escapes past the current point: the
    // innermost masked loop's iter slot, the innermost masked fnblock's live slot, or the
    // shader's live slot.
    SlotId innermost_slot() const {
        for (auto it = scopes_.rbegin(); it != scopes_.rend(); ++it) {
            const Inst* c = it->inst;
            if (c->op == Opcode::Loop) {
                auto f = loops_.find(c);
                return f == loops_.end() ? kNoSlot : f->second.iter;
            }
            if (c->op == Opcode::FnBlock) {
                auto f = fnblocks_.find(c);
                return f == fnblocks_.end() ? kNoSlot : f->second;
            }
        }
        return fn_live_;
    }

    // After a construct that some lanes escaped from: they are off from here on.
    ValueId reload(Region& out, ValueId cur) {
        SlotId s = innermost_slot();
        if (s == kNoSlot) return cur; // cannot happen in verified IR
        return maybe_empty(mask_op(out, Opcode::MaskAnd, materialize(cur), load(out, s)));
    }
    ValueId maybe_empty(ValueId m) {
        may_be_empty_.insert(m);
        return m;
    }

    // ----- lowering

    // Straight-line instructions move from `in` to `out`; constructs are rebuilt, and stay
    // in `in` (their addresses key the maps).
    ValueId lower(Region& in, size_t begin, size_t end, Region& out, ValueId cur) {
        if (out.insts.empty()) out.insts.reserve(end - begin); // most copy one to one
        for (size_t k = begin; k < end; ++k) {
            Inst& i = in.insts[k];
            switch (i.op) {
            case Opcode::If:
            case Opcode::Loop:
            case Opcode::FnBlock:
            case Opcode::Illuminance:
            case Opcode::Illuminate:
            case Opcode::Solar:
                if (may_be_empty_.count(cur) && !is_varying_if(i)) {
                    lower_when_live(i, out, cur);
                } else {
                    lower_construct(i, out, cur);
                }
                break;
            case Opcode::Break:
            case Opcode::Continue:
            case Opcode::FnRet:
            case Opcode::Return:
                if (d_.is_masked(i)) {
                    lower_escape(i, out, cur);
                } else {
                    out.insts.push_back(shell(i));
                }
                break;
            default:
                if (needs_live_test(i, cur)) {
                    lower_live_store(i, out, cur);
                    break;
                }
                out.insts.push_back(std::move(i));
                mask_if_writing(out.insts.back(), cur);
                break;
            }
            if (!i.regions.empty() && d_.exits_masked(i)) cur = reload(out, cur);
        }
        return cur;
    }

    void lower_construct(Inst& i, Region& out, ValueId cur) {
        switch (i.op) {
        case Opcode::If: lower_if(i, out, cur); break;
        case Opcode::Loop:
            if (d_.is_masked(i)) {
                lower_masked_loop(i, out, cur);
            } else {
                lower_nested(i, out, cur);
            }
            break;
        case Opcode::FnBlock: lower_fnblock(i, out, cur); break;
        default: lower_lighting(i, out, cur); break;
        }
    }

    bool is_varying_if(const Inst& i) const {
        return i.op == Opcode::If && i.ops[0] < types_.size() && types_[i.ops[0]].varying;
    }

    // Where every lane may have escaped, a construct runs only when some lane is live, as
    // lane by lane: a uniform loop must not spin with its counter's stores skipped. (A
    // varying if tests each side's lanes already.)
    void lower_when_live(Inst& i, Region& out, ValueId cur) {
        Inst n;
        n.op = Opcode::If;
        n.ops = {any(out, cur)};
        n.regions.resize(2);
        may_be_empty_.erase(cur);
        lower_construct(i, n.regions[0], cur);
        may_be_empty_.insert(cur);
        out.insts.push_back(std::move(n));
    }

    // A straight-line instruction runs under the current mask when it writes lanes.
    void mask_if_writing(Inst& n, ValueId cur) const {
        if (cur == kNoValue) return;
        bool writes_varying = false;
        if ((n.op == Opcode::Store || n.op == Opcode::StoreElem) && n.slot < orig_.slots.size())
            writes_varying = orig_.slots[n.slot].type.varying;
        bool out_args = false;
        for (const SlotArg& a : n.slot_args) out_args = out_args || a.out;
        if (writes_varying || n.op == Opcode::CallSe || (n.op == Opcode::Call && out_args))
            n.mask = cur;
    }

    // A store to a uniform slot runs once when any lane is live (IR.md section 9): where
    // every lane may have escaped already, that takes a test (`if (u >= 0) return;` or a
    // break every lane takes must not run the uniform stores after it).
    bool needs_live_test(const Inst& n, ValueId cur) const {
        if (n.op != Opcode::Store && n.op != Opcode::StoreElem) return false;
        return n.slot < orig_.slots.size() && !orig_.slots[n.slot].type.varying &&
               may_be_empty_.count(cur);
    }
    void lower_live_store(Inst& store, Region& out, ValueId cur) {
        Inst n;
        n.op = Opcode::If;
        n.ops = {any(out, cur)};
        n.regions.resize(2);
        n.regions[0].insts.push_back(std::move(store));
        out.insts.push_back(std::move(n));
    }

    // A construct whose branches stay branches: same condition, same mask inside.
    void lower_nested(Inst& i, Region& out, ValueId cur) {
        Inst n = shell(i);
        for (size_t k = 0; k < i.regions.size(); ++k) {
            scopes_.push_back({&i, static_cast<int>(k)});
            lower(i.regions[k], 0, i.regions[k].insts.size(), n.regions[k], cur);
            scopes_.pop_back();
        }
        out.insts.push_back(std::move(n));
    }

    void lower_if(Inst& i, Region& out, ValueId cur) {
        if (!is_varying_if(i)) return lower_nested(i, out, cur);
        ValueId c = i.ops[0];
        // Each side runs under its own mask, and only when some lane takes it.
        ValueId m = materialize(cur);
        ValueId side[2] = {kNoValue, kNoValue};
        if (!i.regions[0].empty()) side[0] = mask_op(out, Opcode::MaskAnd, m, c);
        if (!i.regions[1].empty()) side[1] = mask_op(out, Opcode::MaskAndNot, m, c);
        for (int k = 0; k < 2; ++k) {
            if (side[k] == kNoValue) continue;
            Inst n;
            n.op = Opcode::If;
            n.ops = {any(out, side[k])};
            n.regions.resize(2);
            scopes_.push_back({&i, k});
            lower(i.regions[k], 0, i.regions[k].insts.size(), n.regions[0], side[k]);
            scopes_.pop_back();
            out.insts.push_back(std::move(n));
        }
    }

    void lower_masked_loop(Inst& i, Region& out, ValueId cur) {
        ValueId m = materialize(cur);
        int n_loop = ++loop_count_;
        LoopSlots ls;
        ls.run = new_mask_slot("loop" + std::to_string(n_loop) + ".run");
        ls.iter = needs_iter_.count(&i) ? new_mask_slot("loop" + std::to_string(n_loop) + ".iter")
                                        : ls.run;
        loops_[&i] = ls;
        store(out, ls.run, m);
        Inst n = shell(i);

        // cond: runs for the looping lanes; those whose condition fails stop looping.
        Region& cond = i.regions[0];
        scopes_.push_back({&i, 0});
        Region& nc = n.regions[0];
        // Once an escape has cleared lanes from run, a later cond and step may have none.
        const bool run_shrinks = run_cleared_.count(&i) != 0;
        ValueId r = load(nc, ls.run);
        if (run_shrinks) maybe_empty(r);
        ValueId c_cur = lower(cond, 0, cond.insts.size() - 1, nc, r);
        ValueId still = mask_op(nc, Opcode::MaskAnd, c_cur, cond.insts.back().ops[0]);
        store(nc, ls.run, still);
        Inst c;
        c.op = Opcode::Cond;
        c.ops = {any(nc, still)};
        nc.insts.push_back(std::move(c));
        scopes_.pop_back();

        // body: this iteration's lanes; continue removes lanes from iter only.
        scopes_.push_back({&i, 1});
        ValueId b = load(n.regions[1], ls.run);
        if (ls.iter != ls.run) store(n.regions[1], ls.iter, b);
        lower(i.regions[1], 0, i.regions[1].insts.size(), n.regions[1], b);
        scopes_.pop_back();

        // step: every lane still looping, including those that continued.
        if (!i.regions[2].empty()) {
            scopes_.push_back({&i, 2});
            ValueId s = load(n.regions[2], ls.run);
            if (run_shrinks) maybe_empty(s);
            lower(i.regions[2], 0, i.regions[2].insts.size(), n.regions[2], s);
            scopes_.pop_back();
        }
        out.insts.push_back(std::move(n));
    }

    void lower_fnblock(Inst& i, Region& out, ValueId cur) {
        if (!d_.is_masked(i)) return lower_nested(i, out, cur);
        SlotId live = new_mask_slot("fn" + std::to_string(++fnblock_count_) + ".live");
        fnblocks_[&i] = live;
        store(out, live, materialize(cur));
        lower_nested(i, out, cur);
    }

    void lower_lighting(Inst& i, Region& out, ValueId cur) {
        Inst n = shell(i);
        n.mask = materialize(cur);
        scopes_.push_back({&i, 0});
        Region& body = n.regions[0];
        ValueId lanes = emit(body, Opcode::MaskLight, varying(Kind::B), {});
        if (d_.exits_masked(i)) {
            // Lanes that escaped while an earlier light ran must stay off.
            SlotId s = innermost_slot();
            if (s != kNoSlot)
                lanes = maybe_empty(mask_op(body, Opcode::MaskAnd, lanes, load(body, s)));
        }
        lower(i.regions[0], 0, i.regions[0].insts.size(), body, lanes);
        scopes_.pop_back();
        out.insts.push_back(std::move(n));
    }

    void clear_loop(Region& out, const Inst* loop, ValueId m, bool run_too) {
        auto f = loops_.find(loop);
        if (f == loops_.end()) return;
        if (run_too) clear(out, f->second.run, m);
        if (f->second.iter != f->second.run || !run_too) clear(out, f->second.iter, m);
    }

    // The lanes of `cur` take the escape: they leave every construct up to its target.
    void lower_escape(const Inst& i, Region& out, ValueId cur) {
        ValueId m = materialize(cur);
        int loops = 0;
        for (auto it = scopes_.rbegin(); it != scopes_.rend(); ++it) {
            const Inst* c = it->inst;
            bool is_loop_body = c->op == Opcode::Loop && it->region == 1;
            if (i.op == Opcode::Break || i.op == Opcode::Continue) {
                if (is_loop_body && ++loops == i.imm) {
                    clear_loop(out, c, m, i.op == Opcode::Break);
                    return;
                }
            }
            if (i.op == Opcode::FnRet && c->op == Opcode::FnBlock) {
                auto f = fnblocks_.find(c);
                if (f != fnblocks_.end()) clear(out, f->second, m);
                return;
            }
            if (c->op == Opcode::Loop) clear_loop(out, c, m, true);
            if (c->op == Opcode::FnBlock) {
                auto f = fnblocks_.find(c);
                if (f != fnblocks_.end()) clear(out, f->second, m);
            }
        }
        if (i.op == Opcode::Return && fn_live_ != kNoSlot) clear(out, fn_live_, m);
    }

    // What the masked escapes will clear, known before lowering (a loop's cond is lowered
    // before its body): loops that a masked continue targets need an iter slot apart from
    // run; loops whose run a masked escape clears (the same walk as lower_escape's).
    void find_escape_effects() {
        std::vector<Scope> stack;
        for (const Slot& s : orig_.slots) collect(s.init, stack);
        collect(orig_.body, stack);
    }
    void note_escape(const Inst& i, const std::vector<Scope>& stack) {
        int loops = 0;
        for (auto it = stack.rbegin(); it != stack.rend(); ++it) {
            const Inst* c = it->inst;
            bool is_loop_body = c->op == Opcode::Loop && it->region == 1;
            if ((i.op == Opcode::Break || i.op == Opcode::Continue) && is_loop_body &&
                ++loops == i.imm) {
                if (i.op == Opcode::Continue) {
                    needs_iter_.insert(c);
                } else {
                    run_cleared_.insert(c);
                }
                return;
            }
            if (i.op == Opcode::FnRet && c->op == Opcode::FnBlock) return;
            if (c->op == Opcode::Loop) run_cleared_.insert(c);
        }
    }
    void collect(const Region& r, std::vector<Scope>& stack) {
        for (const Inst& i : r.insts) {
            bool escape = i.op == Opcode::Break || i.op == Opcode::Continue ||
                          i.op == Opcode::FnRet || i.op == Opcode::Return;
            if (escape && d_.is_masked(i)) note_escape(i, stack);
            for (size_t k = 0; k < i.regions.size(); ++k) {
                stack.push_back({&i, static_cast<int>(k)});
                collect(i.regions[k], stack);
                stack.pop_back();
            }
        }
    }

    Function& fn_;
    Function orig_; // lowered from; its constructs' addresses key the maps below
    std::vector<Type> types_;
    Divergence d_;
    std::unordered_set<const Inst*> needs_iter_;
    std::unordered_set<const Inst*> run_cleared_;
    std::unordered_set<ValueId> may_be_empty_; // masks that may have no lane left
    std::unordered_map<const Inst*, LoopSlots> loops_;
    std::unordered_map<const Inst*, SlotId> fnblocks_;
    std::vector<Scope> scopes_;
    SlotId fn_live_ = kNoSlot;
    ValueId entry_ = kNoValue;
    bool entry_used_ = false;
    int loop_count_ = 0, fnblock_count_ = 0;
};

} // namespace

// mask
// needs: a verified function whose types are final (uniformity has run); not yet masked.
// guarantees: fn.masked; every if and loop condition is uniform; a store to a varying
//   slot, a call.se, or a call with out arguments under varying control carries the
//   current lane mask; every lighting region carries its entry mask and begins with
//   mask.light; masked escapes are gone, replaced by updates of mask slots; where every
//   lane may have escaped, a store to a uniform slot and a construct run under `if any` of
//   the mask. The lanes each store and call.se affect are exactly those that would run it
//   lane by lane.
bool run_mask(Function& fn) {
    if (fn.masked) return false;
    Masker(fn).run();
    return true;
}

} // namespace sljit::passes
