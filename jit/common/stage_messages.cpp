// StageMessages: which stage asks which for what, the answers, and the hidden batch
// variables that carry a stage's parameters to the stages after it.
#include "jit/common/stage_messages.h"

#include "jit/common/group_stages.h"

#include <algorithm>
#include <optional>

namespace sljit::jit {

namespace {

using ir::Kind;

// Where a stage comes in interp::run_group's order.
int stage_order(ir::ShaderKind k) {
    return k == ir::ShaderKind::Displacement ? 0 : k == ir::ShaderKind::Surface ? 1 : 2;
}

const GroupShader* stage_of(const Group& g, ir::ShaderKind k) {
    for (const std::optional<GroupShader>* s : {&g.displacement, &g.surface, &g.atmosphere})
        if (*s && (*s)->function.kind == k) return &**s;
    return nullptr;
}

// The text of the string constant v of fn, or null when v is computed.
const std::string* const_string(const ir::Function& fn, ir::ValueId v) {
    const std::string* out = nullptr;
    ir::walk(fn, [&](const ir::Inst& i) {
        if (i.op == ir::Opcode::Const && i.result == v && i.type.kind == Kind::Str) out = &i.name;
    });
    return out;
}

// Whether fn's code, past the parameter's own initializer, writes slot `id` (a store, or
// an out argument of a call).
bool written_after_binding(const ir::Function& fn, ir::SlotId id) {
    bool written = false;
    auto visit = [&](const ir::Inst& i) {
        written = written || ((i.op == ir::Opcode::Store || i.op == ir::Opcode::StoreElem) && i.slot == id);
        for (const ir::SlotArg& a : i.slot_args) written = written || (a.out && a.slot == id);
    };
    ir::walk(fn.body, visit);
    for (size_t s = 0; s < fn.slots.size(); ++s)
        if (s != id) ir::walk(fn.slots[s].init, visit);
    return written;
}

// The default of parameter `slot` when it is constants only: `const` then `store` (or
// `store.elem` at a constant index, as array initializers fold); elements it leaves out
// are 0, as the interpreter's fresh slots.
std::optional<ParamValue> constant_default(const ir::Slot& slot) {
    const int comps = ir::component_count(slot.type.kind);
    const uint32_t elems = std::max(1u, slot.type.count);
    ParamValue v;
    v.is_string = slot.type.kind == Kind::Str;
    if (v.is_string && slot.type.is_array()) return std::nullopt;
    v.numbers.assign(v.is_string ? 0 : size_t(elems) * size_t(comps), 0.0f);
    std::vector<const ir::Inst*> consts;
    auto constant = [&](ir::ValueId id) -> const ir::Inst* {
        for (const ir::Inst* c : consts)
            if (c->result == id) return c;
        return nullptr;
    };
    for (const ir::Inst& i : slot.init.insts) {
        if (i.op == ir::Opcode::Const) {
            consts.push_back(&i);
            continue;
        }
        const bool whole = i.op == ir::Opcode::Store && i.ops.size() == 1;
        const bool elem = i.op == ir::Opcode::StoreElem && i.ops.size() == 2;
        if (!whole && !elem) return std::nullopt;
        const ir::Inst* value = constant(i.ops.back());
        if (!value) return std::nullopt;
        if (v.is_string) {
            if (!whole || value->type.kind != Kind::Str) return std::nullopt;
            v.text = value->name;
            continue;
        }
        if (value->fimm.size() != size_t(comps)) return std::nullopt;
        size_t at = 0;
        if (elem) {
            const ir::Inst* index = constant(i.ops[0]);
            if (!index || index->fimm.size() != 1 || !slot.type.is_array()) return std::nullopt;
            const float x = index->fimm[0]; // IR.md: truncated toward zero, clamped, NaN gives 0
            const float clamped = x >= 0 ? std::min(x, float(elems - 1)) : 0.0f;
            at = size_t(clamped) * size_t(comps);
        } else if (slot.type.is_array()) {
            return std::nullopt;
        }
        for (int c = 0; c < comps; ++c) v.numbers[at + size_t(c)] = value->fimm[size_t(c)];
    }
    return v;
}

// The value parameter `id` is bound to when it is known now: the instance's setting (one
// value for every point, not one per point), else a constant default.
std::optional<ParamValue> bound_constant(const GroupShader& s, ir::SlotId id) {
    const ir::Slot& slot = s.function.slots[id];
    if (auto it = s.params.find(slot.name); it != s.params.end()) {
        const ParamValue& p = it->second;
        const size_t want = size_t(std::max(1u, slot.type.count)) * size_t(ir::component_count(slot.type.kind));
        if (slot.type.kind == Kind::Str) {
            if (!p.is_string || slot.type.is_array()) return std::nullopt;
            return p;
        }
        if (p.is_string || p.numbers.size() != want) return std::nullopt;
        return p;
    }
    return constant_default(slot);
}

bool numeric(Kind k) { return k == Kind::F32 || k == Kind::V3 || k == Kind::M44; }

} // namespace

StageMessages::StageMessages(const Group& group, std::vector<std::string>& errors) {
    // The stages whose code runs the lights: the surface always (x86_jit.cpp compile_group).
    std::vector<ir::ShaderKind> light_runners;
    for (const std::optional<GroupShader>* s : {&group.displacement, &group.surface, &group.atmosphere})
        if (*s && ((*s)->function.kind == ir::ShaderKind::Surface || uses_lights((*s)->function)))
            light_runners.push_back((*s)->function.kind);

    auto ask = [&](const ir::Function& fn, ir::ShaderKind asker) {
        ir::walk(fn, [&](const ir::Inst& i) {
            if (!ir::is_call(i.op)) return;
            const std::optional<ir::ShaderKind> kind = message_source(i.name);
            if (!kind || *kind == fn.kind) return;
            const GroupShader* source = stage_of(group, *kind);
            if (!source) return; // no such stage: 0, as the lowering answers
            const std::string where = "@" + fn.name + ": " + i.name.substr(0, i.name.find('.'));
            const bool runs_lights =
                std::find(light_runners.begin(), light_runners.end(), *kind) != light_runners.end();
            if (asker == ir::ShaderKind::Light && runs_lights) {
                // The stage's frame as it is now, while its illuminance runs the light
                // (light_runtime.h caller_view); another stage running the lights finds no answer.
                if (light_runners.size() > 1)
                    errors.push_back(where + "() in a light that several stages run does not run on the x86 JIT yet");
                return;
            }
            const std::string* name = i.ops.empty() ? nullptr : const_string(fn, i.ops[0]);
            if (!name) {
                errors.push_back(where + "() with a parameter name computed at run time does not run on the x86 JIT "
                                         "yet (the JIT needs a constant name)");
                return;
            }
            for (const Asked& a : asked_)
                if (a.asker == asker && a.answer.source == *kind && a.answer.param == *name) return;
            Asked a;
            a.asker = asker;
            a.answer.source = *kind;
            a.answer.param = *name;
            const ir::Function& sf = source->function;
            const ir::SlotId id = sf.find_slot(*name);
            a.answer.exists = id != ir::kNoSlot && sf.slots[id].kind == ir::SlotKind::Param;
            if (!a.answer.exists) return asked_.push_back(std::move(a));
            const ir::Slot& param = sf.slots[id];
            a.answer.type = param.type;
            std::optional<ParamValue> known;
            if (!written_after_binding(sf, id)) known = bound_constant(*source, id);
            const bool ran_before = asker != ir::ShaderKind::Light && stage_order(*kind) < stage_order(asker);
            if (known) {
                a.answer.is_constant = true;
                a.answer.constant = std::move(*known);
            } else if (ran_before && numeric(param.type.kind) && !param.type.is_array()) {
                a.variable = std::string(ir::shader_kind_name(*kind)) + ":" + *name;
                const bool exported = std::any_of(exports_.begin(), exports_.end(), [&](const Export& e) {
                    return e.stage == *kind && e.param == *name;
                });
                if (!exported) exports_.push_back({*kind, *name, a.variable, param.output});
            } else {
                const std::string what = !ran_before && asker != ir::ShaderKind::Light
                                             ? "before @" + sf.name + " runs"
                                             : "as @" + sf.name + " computes it";
                errors.push_back(where + "(\"" + *name + "\") reads @" + sf.name + "'s " + *name + " " + what +
                                 ", which does not run on the x86 JIT yet (it answers constant parameters, and "
                                 "numbers an earlier stage left)");
                return;
            }
            asked_.push_back(std::move(a));
        });
    };
    for (const std::optional<GroupShader>* s : {&group.displacement, &group.surface, &group.atmosphere})
        if (*s) ask((*s)->function, (*s)->function.kind);
    for (const GroupShader& l : group.lights) ask(l.function, ir::ShaderKind::Light);
}

bool StageMessages::add_answers(ShaderProgram& p, std::string& error) const {
    const uint64_t lane = uint64_t(p.layout.width) * 4;
    uint64_t at = p.frame_bytes;
    for (const Asked& a : asked_) {
        if (a.asker == ir::ShaderKind::Light) {
            for (LightProgram& lp : p.lights) lp.program.stage_messages.push_back(a.answer);
            continue;
        }
        if (a.asker != p.fn.kind) continue;
        StageMessage m = a.answer;
        if (!a.variable.empty()) {
            // The copy and its presence mask (always set: the stage before wrote it).
            StagedGlobal g;
            g.name = a.variable;
            g.comps = ir::component_count(m.type.kind);
            at = (at + 63) & ~uint64_t(63);
            g.offset = int32_t(at);
            at += uint64_t(g.comps) * lane;
            g.present = int32_t(at);
            at += lane;
            if (at > kMaxFrameBytes) {
                error = "@" + p.fn.name + ": the group's frame needs more than 256 MiB per block";
                return false;
            }
            m.staged = g.offset;
            p.staged.push_back(std::move(g));
        }
        p.stage_messages.push_back(std::move(m));
    }
    p.frame_bytes = uint32_t((at + 63) & ~uint64_t(63));
    return true;
}

void StageMessages::add_exports(ShaderProgram& p) const {
    for (const Export& e : exports_) {
        if (e.stage != p.fn.kind || e.output) continue; // an output is written back anyway
        const ir::SlotId id = p.fn.find_slot(e.param);
        const ir::Slot& slot = p.fn.slots[id];
        p.io.outputs.push_back(BlockCopy{id, p.layout.slots[id].offset, ir::component_count(slot.type.kind),
                                         !slot.type.varying, 0.0f});
    }
}

StageMessages::Run::Run(const StageMessages& messages, Batch& batch) : messages_(messages), batch_(batch) {
    for (const Export& e : messages_.exports_)
        if (Batch::Variable* v = batch_.find(e.variable)) {
            callers_hidden_.emplace_back(e.variable, std::move(*v));
            batch_.remove(e.variable);
        }
}

void StageMessages::Run::before(ir::ShaderKind stage) {
    for (const Export& e : messages_.exports_) {
        if (e.stage != stage || e.output) continue;
        if (Batch::Variable* v = batch_.find(e.param)) {
            saved_.emplace_back(e.param, std::move(*v));
            batch_.remove(e.param);
        }
    }
}

void StageMessages::Run::after(ir::ShaderKind stage) {
    for (const Export& e : messages_.exports_) {
        if (e.stage != stage) continue;
        Batch::Variable* v = batch_.find(e.param);
        if (!v) continue;
        Batch::Variable& hidden = batch_.add(e.variable, v->components);
        if (e.output) {
            hidden.data = v->data;
            continue;
        }
        hidden.data = std::move(v->data);
        batch_.remove(e.param);
    }
    for (auto& [name, v] : saved_) batch_.add(name, v.components) = std::move(v);
    saved_.clear();
}

StageMessages::Run::~Run() {
    for (const Export& e : messages_.exports_) batch_.remove(e.variable);
    for (auto& [name, v] : saved_) batch_.add(name, v.components) = std::move(v);
    for (auto& [name, v] : callers_hidden_) batch_.add(name, v.components) = std::move(v);
}

} // namespace sljit::jit
