// Hoisting: a uniform value computed inside a varying loop is computed once, just before
// the loop, when everything it depends on is defined outside the loop.
#include "frontend/ir/divergence.h"
#include "frontend/passes/passes.h"
#include "frontend/passes/util.h"

#include <vector>

namespace sljit::passes {

using namespace ir;

namespace {

class Hoist {
public:
    explicit Hoist(Function& fn) : fn_(fn) {
        // Masked-ness by loop ordinal (pre-order): hoisting moves no loop, so the ordinals
        // stay valid while instruction addresses do not.
        std::vector<Type> types;
        Divergence d = analyze_divergence_and_types(fn, types);
        walk(fn_, [&](const Inst& i) {
            if (i.op == Opcode::Loop) masked_.push_back(d.is_masked(i));
        });
    }

    bool run() {
        for (Slot& s : fn_.slots) region(s.init);
        region(fn_.body);
        return changed_;
    }

private:
    void region(Region& r) {
        for (size_t idx = 0; idx < r.insts.size(); ++idx) {
            if (r.insts[idx].op == Opcode::Loop) {
                size_t ordinal = next_loop_++;
                if (ordinal < masked_.size() && masked_[ordinal]) {
                    std::vector<Inst> out = hoist_from(r.insts[idx]);
                    if (!out.empty()) {
                        changed_ = true;
                        r.insts.insert(r.insts.begin() + idx, std::make_move_iterator(out.begin()),
                                       std::make_move_iterator(out.end()));
                        idx += out.size();
                    }
                }
            }
            for (Region& sub : r.insts[idx].regions) region(sub);
        }
    }

    std::vector<Inst> hoist_from(Inst& loop) {
        ++loop_mark_;
        if (inside_.size() < fn_.next_value) inside_.resize(fn_.next_value, 0);
        walk_defs(loop);
        written_.assign(fn_.slots.size(), false);
        mark_written(fn_, loop, written_);
        std::vector<Inst> out;
        for (Region& sub : loop.regions) scan(sub, false, out);
        return out;
    }

    void walk_defs(const Inst& loop) {
        for (const Region& sub : loop.regions)
            walk(sub, [&](const Inst& i) {
                if (i.has_result() && i.result < inside_.size()) inside_[i.result] = loop_mark_;
            });
    }

    bool candidate(const Inst& i) const {
        if (!i.has_result() || i.type.varying) return false;
        if (i.op == Opcode::MaskEntry || i.op == Opcode::MaskLight) return false;
        if (i.op == Opcode::Load || i.op == Opcode::LoadElem) {
            if (i.slot >= written_.size() || written_[i.slot]) return false;
        } else if (!i.info().pure || (i.op == Opcode::Call && !i.slot_args.empty())) {
            return false;
        }
        for (ValueId v : i.ops)
            if (v < inside_.size() && inside_[v] == loop_mark_) return false;
        return true;
    }

    // Program order, so an instruction whose operands were just hoisted can follow them.
    // Nothing leaves a lighting body: L, Cl and Ol change from one light to the next.
    void scan(Region& r, bool in_lighting, std::vector<Inst>& out) {
        for (size_t idx = 0; idx < r.insts.size();) {
            Inst& i = r.insts[idx];
            if (!i.regions.empty()) {
                bool lit = in_lighting || is_lighting(i.op);
                for (Region& sub : i.regions) scan(sub, lit, out);
                ++idx;
                continue;
            }
            if (!in_lighting && candidate(i)) {
                if (i.result < inside_.size()) inside_[i.result] = 0;
                out.push_back(std::move(i));
                r.insts.erase(r.insts.begin() + idx);
                continue;
            }
            ++idx;
        }
    }

    Function& fn_;
    std::vector<bool> masked_;
    size_t next_loop_ = 0;
    // By value id: defined inside the loop being hoisted from when equal to loop_mark_
    // (a new mark per loop instead of clearing the table).
    std::vector<uint32_t> inside_;
    uint32_t loop_mark_ = 0;
    std::vector<bool> written_;
    bool changed_ = false;
};

} // namespace

// hoist
// needs: uniformity has run (types are final); before mask.
// guarantees: in a masked loop (divergence.h), no uniform pure instruction and no uniform
//   load of a slot the loop never writes has all its operands defined outside the loop:
//   such instructions now stand, in their original order, just before the loop. Nothing
//   moves out of a lighting body.
bool run_hoist(Function& fn) {
    if (fn.masked) return false;
    return Hoist(fn).run();
}

} // namespace sljit::passes
