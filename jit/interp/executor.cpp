// The executor: one instruction at a time, each over all lanes (uniform values once).
// Escapes travel outward as Exit values; a masked function's conditions are all uniform.
#include "jit/interp/executor.h"

#include "jit/interp/ops.h"
#include "runtime/ref/math.h"

#include <cmath>

namespace sljit::interp {

using ir::Inst;
using ir::Kind;
using ir::Opcode;

namespace {
bool is_random(const Inst& i) {
    return ir::is_call(i.op) && i.name.rfind("random.", 0) == 0;
}
} // namespace

template <typename T>
Executor<T>::Executor(const ir::Function& fn, uint32_t lanes, const RunOptions& options)
    : fn_(fn), lanes_(lanes), options_(options), table_(builtin_table<T>()) {
    values_.resize(fn.next_value);
    surface_point.init(Kind::V3, true, lanes);
    reflection.init(Kind::V3, true, lanes);
    light_dir.init(Kind::V3, true, lanes);
    lit.assign(lanes, 0);
    entry_.assign(lanes, 1);
    slots.resize(fn.slots.size());
    for (size_t s = 0; s < fn.slots.size(); ++s) {
        const ir::Type t = fn.slots[s].type;
        slots[s].init(t.kind, t.varying, lanes, t.is_array() ? t.count : 1);
    }
    ir::walk(fn, [&](const Inst& i) {
        if (is_random(i)) sites_.emplace(&i, uint32_t(sites_.size()));
    });
    site_counts_.assign(sites_.size(), std::vector<uint32_t>(lanes, 0));
}

template <typename T> void Executor<T>::set_entry(std::vector<uint8_t> lanes) {
    if (lanes.size() != lanes_) throw ExecError("entry mask of the wrong width");
    entry_ = std::move(lanes);
    partial_entry_ = false;
    for (uint8_t on : entry_) partial_entry_ = partial_entry_ || !on;
}

template <typename T> void Executor<T>::run_init(ir::SlotId s) {
    exec(fn_.slots[s].init);
}

template <typename T> void Executor<T>::run_body() {
    exec(fn_.body);
}

template <typename T> Value<T>& Executor<T>::def(const Inst& inst) {
    if (inst.result >= values_.size()) throw ExecError("value id out of range");
    Value<T>& v = values_[inst.result];
    v.init(inst.type.kind, inst.type.varying, lanes_);
    return v;
}

template <typename T> const Value<T>& Executor<T>::val(ir::ValueId id) const {
    if (id >= values_.size() || values_[id].kind == Kind::Void)
        throw ExecError("use of undefined value %" + std::to_string(id));
    return values_[id];
}

template <typename T> LaneMask Executor<T>::mask_of(const Inst& inst) const {
    if (inst.mask == ir::kNoValue) return nullptr;
    const Value<T>& m = val(inst.mask);
    return m.varying ? &m.b : nullptr;
}

template <typename T> LaneMask Executor<T>::run_mask(const Inst& inst) const {
    LaneMask m = mask_of(inst);
    return m || !partial_entry_ ? m : &entry_;
}

template <typename T> bool Executor<T>::masked_off(const Inst& inst) const {
    if (inst.mask == ir::kNoValue) return false;
    const Value<T>& m = val(inst.mask);
    return !m.varying && !m.b[0];
}

// Array index: truncated toward zero, clamped to [0, N - 1] (IR.md), NaN gives 0.
template <typename T>
uint32_t Executor<T>::elem_index(const Value<T>& slot, const Value<T>& index, uint32_t lane) const {
    T x = index.get(0, lane);
    if (!(x > T(0))) return 0;
    T t = std::trunc(x);
    if (t >= T(slot.elems - 1)) return slot.elems - 1;
    return static_cast<uint32_t>(t);
}

template <typename T> void Executor<T>::exec_const(const Inst& inst) {
    Value<T>& v = def(inst);
    switch (inst.type.kind) {
    case Kind::Str: v.s[0] = inst.name; break;
    case Kind::B: v.b[0] = inst.imm != 0; break;
    default:
        for (size_t k = 0; k < inst.fimm.size() && k < v.f.size(); ++k) v.f[k] = T(inst.fimm[k]);
        break;
    }
}

template <typename T> void Executor<T>::exec_load(const Inst& inst) {
    const Value<T>& s = slots[inst.slot];
    Value<T>& v = def(inst);
    const bool elem = inst.op == Opcode::LoadElem;
    const Value<T>* index = elem ? &val(inst.ops[0]) : nullptr;
    const int nc = v.comps();
    for (uint32_t i = 0; i < v.width; ++i) {
        uint32_t e = elem ? elem_index(s, *index, i) : 0;
        uint32_t sl = s.varying ? i : 0;
        if (v.kind == Kind::Str) {
            v.s[0] = s.s[e];
        } else if (v.kind == Kind::B) {
            v.b[i] = s.b[size_t(e) * s.width + sl];
        } else {
            for (int c = 0; c < nc; ++c) v.f[size_t(c) * v.width + i] = s.f[(size_t(e) * nc + c) * s.width + sl];
        }
    }
}

template <typename T> void Executor<T>::exec_store(const Inst& inst) {
    Value<T>& s = slots[inst.slot];
    const bool elem = inst.op == Opcode::StoreElem;
    const Value<T>* index = elem ? &val(inst.ops[0]) : nullptr;
    const Value<T>& v = val(inst.ops[elem ? 1 : 0]);
    if (masked_off(inst)) return;
    LaneMask m = run_mask(inst);
    const int nc = s.comps();
    for (uint32_t i = 0; i < s.width; ++i) {
        if (m && s.varying && !(*m)[i]) continue;
        uint32_t e = elem ? elem_index(s, *index, i) : 0;
        if (s.kind == Kind::Str) {
            s.s[e] = v.str();
        } else if (s.kind == Kind::B) {
            s.b[size_t(e) * s.width + i] = v.bit(i);
        } else {
            for (int c = 0; c < nc; ++c) s.f[(size_t(e) * nc + c) * s.width + i] = v.get(c, i);
        }
    }
}

template <typename T> void Executor<T>::exec_call(const Inst& inst) {
    auto it = table_.find(inst.name);
    if (it == table_.end()) throw ExecError("no implementation of built-in @" + inst.name);
    CallCtx<T> c;
    c.lanes = lanes_;
    c.options = &options_;
    c.warnings = &warnings;
    c.fn = &fn_;
    c.slots = &slots;
    c.group = group;
    c.light = current_light_;
    if (masked_off(inst)) return;
    c.mask = run_mask(inst);
    const size_t nargs = inst.ops.size() + inst.slot_args.size();
    c.args.assign(nargs, nullptr);
    c.outs.assign(nargs, nullptr);
    for (const ir::SlotArg& sa : inst.slot_args) {
        if (sa.pos >= nargs) throw ExecError("slot argument position out of range");
        c.args[sa.pos] = &slots[sa.slot];
        if (sa.out) c.outs[sa.pos] = &slots[sa.slot];
    }
    size_t next = 0;
    for (ir::ValueId id : inst.ops) {
        while (next < nargs && c.args[next]) ++next;
        c.args[next] = &val(id);
    }
    if (inst.has_result()) c.result = &def(inst);
    if (auto site = sites_.find(&inst); site != sites_.end()) {
        c.call_site = site->second;
        c.counts = &site_counts_[site->second];
    }
    it->second(c);
}

template <typename T> typename Executor<T>::Exit Executor<T>::exec_loop(const Inst& inst) {
    uint64_t iterations = 0;
    for (;;) {
        exec(inst.regions[0]);
        if (!cond_) return {};
        if (++iterations > options_.max_loop_iterations)
            throw ExecError("loop ran more than max_loop_iterations times");
        Exit e = exec(inst.regions[1]);
        if (e.flow == Flow::Break) {
            if (e.depth > 1) return {Flow::Break, e.depth - 1};
            return {};
        }
        if (e.flow == Flow::Continue && e.depth > 1) return {Flow::Continue, e.depth - 1};
        if (e.flow == Flow::FnRet || e.flow == Flow::Return) return e;
        exec(inst.regions[2]);
    }
}

template <typename T> typename Executor<T>::Exit Executor<T>::exec(const ir::Region& r) {
    for (const Inst& inst : r.insts) {
        switch (inst.op) {
        case Opcode::Const: exec_const(inst); break;
        case Opcode::Load:
        case Opcode::LoadElem: exec_load(inst); break;
        case Opcode::Store:
        case Opcode::StoreElem: exec_store(inst); break;
        case Opcode::Call:
        case Opcode::CallSe: exec_call(inst); break;
        case Opcode::MaskEntry: def(inst).b = entry_; break;
        case Opcode::MaskLight: {
            Value<T>& v = def(inst);
            if (light_mask_.size() == lanes_) v.b = light_mask_;
            break;
        }
        case Opcode::If: {
            const Value<T>& c = val(inst.ops[0]);
            if (c.varying) throw ExecError("varying if condition in a masked function");
            Exit e = exec(inst.regions[c.b[0] ? 0 : 1]);
            if (e.flow != Flow::Next) return e;
            break;
        }
        case Opcode::Loop: {
            Exit e = exec_loop(inst);
            if (e.flow != Flow::Next) return e;
            break;
        }
        case Opcode::Cond: {
            const Value<T>& c = val(inst.ops[0]);
            if (c.varying) throw ExecError("varying loop condition in a masked function");
            cond_ = c.b[0] != 0;
            return {};
        }
        case Opcode::Break: return {Flow::Break, inst.imm};
        case Opcode::Continue: return {Flow::Continue, inst.imm};
        case Opcode::FnRet: return {Flow::FnRet, 0};
        case Opcode::Return: return {Flow::Return, 0};
        case Opcode::FnBlock: {
            Exit e = exec(inst.regions[0]);
            if (e.flow == Flow::Return) return e;
            break; // fnret ends here
        }
        case Opcode::Illuminance:
        case Opcode::Illuminate:
        case Opcode::Solar: exec_lighting(inst); break;
        default: {
            std::vector<const Value<T>*> ops;
            ops.reserve(inst.ops.size());
            for (ir::ValueId id : inst.ops) ops.push_back(&val(id));
            Value<T>& out = def(inst);
            if (!eval_pure(inst, ops, out, lanes_))
                throw ExecError(std::string("cannot execute opcode ") + ir::op_name(inst.op));
            break;
        }
        }
    }
    return {};
}

template class Executor<float>;
template class Executor<double>;

} // namespace sljit::interp
