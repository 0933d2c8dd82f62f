// Divergence: finds each escape's path to its target, then iterates the masked-ness rules
// of divergence.h to a fixed point (they only ever add marks, so this terminates).
#include "frontend/ir/divergence.h"

#include <span>

namespace sljit::ir {

bool varying_value(const std::vector<Type>& types, ValueId v) {
    return v < types.size() && types[v].varying;
}

namespace {

struct Open {
    const Inst* inst;
    int region; // which of inst's regions we are in
};

struct Escape {
    const Inst* inst;
    const Inst* target; // nullptr: the shader (return)
    // The constructs between, innermost first: passed[first, first + count) of the
    // escapes' shared list (one array for all, not one allocation per escape).
    uint32_t first, count;
};

struct Escapes {
    std::vector<Escape> list;
    std::vector<const Inst*> passed;

    std::span<const Inst* const> between(const Escape& e) const {
        return {passed.data() + e.first, e.count};
    }
};

// Collects every well-formed escape with its path, and marks the loops whose condition
// varies (in the same walk: most instructions are neither). With `record` (the same vector
// as `types`), each result's type is written as the walk reaches it; a loop's condition is
// read after its regions, where it is defined.
void collect(const Region& r, const std::vector<Type>& types, std::vector<Type>* record,
             std::vector<Open>& stack, Escapes& out, Divergence& d, bool in_body) {
    for (const Inst& i : r.insts) {
        if (record && i.has_result() && i.result < record->size()) (*record)[i.result] = i.type;
        if (i.op == Opcode::Break || i.op == Opcode::Continue || i.op == Opcode::FnRet ||
            i.op == Opcode::Return) {
            Escape e{&i, nullptr, static_cast<uint32_t>(out.passed.size()), 0};
            bool ok = false;
            int loops = 0;
            for (auto it = stack.rbegin(); it != stack.rend(); ++it) {
                const Inst* c = it->inst;
                if (i.op == Opcode::Break || i.op == Opcode::Continue) {
                    if (c->op == Opcode::FnBlock || is_lighting(c->op)) break;
                    if (c->op == Opcode::Loop) {
                        if (it->region != 1) break; // escapes may not leave cond/step
                        if (++loops == i.imm) {
                            e.target = c;
                            ok = true;
                            break;
                        }
                    }
                } else if (i.op == Opcode::FnRet) {
                    if (c->op == Opcode::FnBlock) {
                        e.target = c;
                        ok = true;
                        break;
                    }
                    if (c->op == Opcode::Loop && it->region != 1) break;
                } else if (c->op == Opcode::Loop && it->region != 1) {
                    break;
                }
                out.passed.push_back(c);
                ++e.count;
            }
            if (i.op == Opcode::Return && in_body && e.count == stack.size()) ok = true;
            if (ok) out.list.push_back(e);
            else out.passed.resize(e.first);
            continue;
        }
        for (size_t k = 0; k < i.regions.size(); ++k) {
            stack.push_back({&i, static_cast<int>(k)});
            collect(i.regions[k], types, record, stack, out, d, in_body);
            stack.pop_back();
        }
        if (i.op == Opcode::Loop && !i.regions.empty() && !i.regions[0].empty()) {
            const Inst& c = i.regions[0].insts.back();
            if (c.op == Opcode::Cond && !c.ops.empty() && varying_value(types, c.ops[0]))
                d.masked.insert(&i);
        }
    }
}


Divergence analyze(const Function& fn, const std::vector<Type>& types,
                   std::vector<Type>* record) {
    Divergence d;
    Escapes escapes;
    std::vector<Open> stack;
    for (const Slot& s : fn.slots) collect(s.init, types, record, stack, escapes, d, false);
    collect(fn.body, types, record, stack, escapes, d, true);

    auto target_masked = [&](const Escape& e) {
        return e.target ? d.is_masked(*e.target) : d.masked_return;
    };
    for (bool changed = true; changed;) {
        changed = false;
        for (const Escape& e : escapes.list) {
            bool divergent = false;
            for (const Inst* c : escapes.between(e)) {
                if ((c->op == Opcode::If && !c->ops.empty() && varying_value(types, c->ops[0])) ||
                    ((c->op == Opcode::Loop || c->op == Opcode::FnBlock) && d.is_masked(*c)) ||
                    is_lighting(c->op))
                    divergent = true;
            }
            if (divergent && !target_masked(e)) {
                if (e.target) {
                    d.masked.insert(e.target);
                } else {
                    d.masked_return = true;
                }
                changed = true;
            }
            if (target_masked(e)) {
                if (d.masked.insert(e.inst).second) changed = true;
                for (const Inst* c : escapes.between(e)) {
                    if ((c->op == Opcode::Loop || c->op == Opcode::FnBlock) &&
                        d.masked.insert(c).second)
                        changed = true;
                }
            }
        }
    }
    for (const Escape& e : escapes.list)
        if (d.is_masked(*e.inst))
            for (const Inst* c : escapes.between(e)) d.exits.insert(c);
    return d;
}

} // namespace

Divergence analyze_divergence(const Function& fn, const std::vector<Type>& types) {
    return analyze(fn, types, nullptr);
}

Divergence analyze_divergence_and_types(const Function& fn, std::vector<Type>& types) {
    types.assign(fn.next_value, kVoid);
    return analyze(fn, types, &types);
}

} // namespace sljit::ir
