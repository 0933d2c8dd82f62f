// Dead-code elimination: unused removable values, stores to locals nobody reads, empty or
// effect-free constructs, and then the locals and mask slots nothing names any more.
#include "frontend/passes/passes.h"
#include "frontend/passes/util.h"

namespace sljit::passes {

using namespace ir;

namespace {

bool is_local(const Function& fn, SlotId s) {
    return s < fn.slots.size() &&
           (fn.slots[s].kind == SlotKind::Local || fn.slots[s].kind == SlotKind::Mask);
}

// True when the region does nothing but compute values (so a loop around it that has an
// empty body has no effect except possibly never ending, which SL does not promise).
bool effect_free(const Region& r) {
    for (const Inst& i : r.insts)
        if (!removable(i) && i.op != Opcode::Cond) return false;
    return true;
}

class Dce {
public:
    explicit Dce(Function& fn) : fn_(fn) {}

    bool run() {
        count();
        // unuse() keeps the use and read counts exact, so another sweep can only find
        // something when a value or a slot lost its last use or read after the sweep passed
        // its definition or a store to it.
        for (bool again = true; again;) {
            swept_.assign(fn_.next_value, 0);
            store_kept_.assign(fn_.slots.size(), 0);
            again_ = false;
            bool changed = false;
            for (Slot& s : fn_.slots) changed = region(s.init) || changed;
            changed = region(fn_.body) || changed;
            changed_ = changed_ || changed;
            again = again_;
        }
        drop_unused_slots();
        return changed_;
    }

private:
    // One sweep, backwards so that a value's users go before it does. Dead instructions
    // are marked, then the region is compacted once (erasing one by one is quadratic).
    // The marks of nested regions stack above this region's in gone_ (no allocation per
    // region).
    bool region(Region& r) {
        size_t base = gone_.size(), n = r.insts.size();
        gone_.resize(base + n, 0);
        bool changed = false, removed = false;
        for (size_t k = n; k > 0; --k) {
            Inst& i = r.insts[k - 1];
            for (Region& sub : i.regions) changed = region(sub) || changed;
            if (dead(i)) {
                unuse(i);
                gone_[base + k - 1] = 1;
                removed = true;
            } else {
                if (i.result < swept_.size()) swept_[i.result] = 1;
                bool store = i.op == Opcode::Store || i.op == Opcode::StoreElem;
                if (store && i.slot < store_kept_.size()) store_kept_[i.slot] = 1;
            }
        }
        if (removed) {
            size_t kept = 0;
            for (size_t k = 0; k < n; ++k) {
                if (gone_[base + k]) continue;
                if (kept != k) r.insts[kept] = std::move(r.insts[k]);
                ++kept;
            }
            r.insts.resize(kept);
        }
        gone_.resize(base);
        return changed || removed;
    }

    // Uses of every value, reads of every slot (loads and by-reference arguments), and the
    // instructions naming each slot: one walk, then unuse() keeps them exact.
    void count() {
        uses_.assign(fn_.next_value, 0);
        reads_.assign(fn_.slots.size(), 0);
        names_.assign(fn_.slots.size(), 0);
        walk(fn_, [&](const Inst& i) { note(i, true); });
    }

    // Counts what i names (add) or takes it off the counts.
    void note(const Inst& i, bool add) {
        auto bump = [add](std::vector<uint32_t>& counts, uint32_t k) {
            if (k < counts.size()) counts[k] = add ? counts[k] + 1 : counts[k] - 1;
        };
        for (ValueId v : i.ops) bump(uses_, v);
        bump(uses_, i.mask);
        for_each_read(i, [&](SlotId s) { bump(reads_, s); });
        bump(names_, i.slot);
        for (const SlotArg& a : i.slot_args) bump(names_, a.slot);
    }

    template <class F> static void for_each_read(const Inst& i, F&& f) {
        if (i.op == Opcode::Load || i.op == Opcode::LoadElem) f(i.slot);
        for (const SlotArg& a : i.slot_args)
            if (!a.out) f(a.slot);
    }

    // Takes a removed instruction's uses, reads and names off the counts; a value or slot
    // left with none whose definition or store this sweep already passed needs another.
    void unuse(const Inst& i) {
        walk_one(i, [&](const Inst& x) {
            note(x, false);
            for (ValueId v : x.ops) check_unused(v);
            check_unused(x.mask);
            for_each_read(x, [&](SlotId s) {
                if (s < reads_.size() && reads_[s] == 0 && store_kept_[s]) again_ = true;
            });
        });
    }

    void check_unused(ValueId v) {
        if (v < uses_.size() && uses_[v] == 0 && v < swept_.size() && swept_[v]) again_ = true;
    }

    template <class F> static void walk_one(const Inst& i, F&& f) {
        f(i);
        for (const Region& r : i.regions) walk(r, f);
    }

    bool dead(const Inst& i) const {
        switch (i.op) {
        case Opcode::Store:
        case Opcode::StoreElem: return is_local(fn_, i.slot) && reads_[i.slot] == 0;
        case Opcode::If: return i.regions[0].empty() && i.regions[1].empty();
        case Opcode::FnBlock: return i.regions[0].empty();
        case Opcode::Loop:
            return i.regions[1].empty() && i.regions[2].empty() && effect_free(i.regions[0]);
        default: break;
        }
        if (i.has_result() && i.result < uses_.size() && uses_[i.result] == 0) return removable(i);
        return false;
    }

    void drop_unused_slots() {
        std::vector<SlotId> map(fn_.slots.size(), kNoSlot);
        SlotId next = 0;
        for (size_t s = 0; s < fn_.slots.size(); ++s) {
            if (is_local(fn_, static_cast<SlotId>(s)) && names_[s] == 0) continue;
            map[s] = next++;
        }
        if (next == fn_.slots.size()) return; // nothing to drop: the ids stay
        changed_ = true;
        std::vector<Slot> kept;
        kept.reserve(next);
        for (size_t s = 0; s < fn_.slots.size(); ++s)
            if (map[s] != kNoSlot) kept.push_back(std::move(fn_.slots[s]));
        fn_.slots = std::move(kept);
        walk(fn_, [&](Inst& i) {
            if (i.slot < map.size()) i.slot = map[i.slot];
            for (SlotArg& a : i.slot_args)
                if (a.slot < map.size()) a.slot = map[a.slot];
        });
    }

    Function& fn_;
    std::vector<uint32_t> uses_;  // by value id
    std::vector<uint32_t> reads_; // by slot id
    std::vector<uint32_t> names_; // by slot id: instructions naming the slot
    std::vector<char> gone_;  // region()'s marks: dead instructions, innermost region last
    std::vector<char> swept_; // values whose definition this sweep has passed (and kept)
    std::vector<char> store_kept_; // slots a store this sweep has passed (and kept) writes
    bool again_ = false;           // the sweep left something that became dead behind it
    bool changed_ = false;
};

} // namespace

// dce
// needs: a verified function.
// guarantees: every removable instruction (pure operator, load, pure call writing no
//   slot) has a use; no store targets a local or mask slot that nothing reads; no if has
//   two empty sides, no fnblock is empty, no loop has an empty body and step around an
//   effect-free condition; every local and mask slot is named by some instruction.
//   Params, globals and their stores stay: they are the shader's interface. Lighting
//   regions stay even when empty (they run the lights).
bool run_dce(Function& fn) { return Dce(fn).run(); }

} // namespace sljit::passes
