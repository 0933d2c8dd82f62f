// run_program: interp::run's contract (interpreter.cpp) for a compiled shader. A run that
// can fail midway stages its outputs and writes them only when it succeeded, as the
// interpreter (which writes back at the end) leaves the batch untouched on an error.
#include "jit/common/batch_runner.h"

#include "jit/common/light_runtime.h"
#include "jit/common/run_state.h"
#include "jit/interp/light_geometry.h"
#include "jit/interp/shader_io.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <memory>

namespace sljit::jit {

namespace {

using ir::Kind;
using ir::SlotKind;

bool numeric(Kind k) { return k == Kind::F32 || k == Kind::V3 || k == Kind::M44; }

// Slots the body or an initializer stores or passes as `out` (illuminate and solar set L).
std::vector<bool> written_slots(const ir::Function& fn) {
    std::vector<bool> w(fn.slots.size(), false);
    const ir::SlotId l = fn.find_slot("L");
    ir::walk(fn, [&](const ir::Inst& i) {
        if ((i.op == ir::Opcode::Store || i.op == ir::Opcode::StoreElem) && i.slot < w.size()) w[i.slot] = true;
        for (const ir::SlotArg& a : i.slot_args)
            if (a.out && a.slot < w.size()) w[a.slot] = true;
        if ((i.op == ir::Opcode::Illuminate || i.op == ir::Opcode::Solar) && l != ir::kNoSlot) w[l] = true;
    });
    return w;
}

// interp::run's checks: the shader's (interp::check_shader: not masked, missing built-ins,
// overrides that do not fit), then the globals' (missing P, component counts).
std::vector<std::string> check_inputs(const ir::Function& fn, const Batch& batch, const interp::RunOptions& opts) {
    std::vector<std::string> errors = interp::check_shader(fn, opts.params, batch.count());
    if (!errors.empty()) return errors;
    for (const ir::Slot& slot : fn.slots) {
        if (slot.kind != SlotKind::Global || !numeric(slot.type.kind) || slot.type.is_array()) continue;
        const auto* var = batch.find(slot.name);
        const int nc = ir::component_count(slot.type.kind);
        if (!var && slot.name == "P") errors.push_back("batch has no variable P, which the shader reads");
        if (var && var->components != nc)
            errors.push_back("batch variable " + slot.name + " has " + std::to_string(var->components) +
                             " components, the shader's global has " + std::to_string(nc));
    }
    return errors;
}

void store_f(uint8_t* p, float x) { std::memcpy(p, &x, 4); }
float load_f(const uint8_t* p) {
    float x;
    std::memcpy(&x, p, 4);
    return x;
}

// A numeric global and the batch variable it is read from (null: missing).
struct GlobalInput {
    size_t slot;
    const Batch::Variable* var;
    bool one_if_missing; // Cs and Os default to (1, 1, 1)
};

std::vector<GlobalInput> global_inputs(const ShaderProgram& p, const Batch& batch) {
    std::vector<GlobalInput> in;
    for (size_t s = 0; s < p.fn.slots.size(); ++s) {
        const ir::Slot& slot = p.fn.slots[s];
        if (slot.kind == SlotKind::Global && numeric(slot.type.kind) && !slot.type.is_array())
            in.push_back({s, batch.find(slot.name), slot.name == "Cs" || slot.name == "Os"});
    }
    return in;
}

// Globals into the frame: varying from the block's points (tail lanes 0), uniform from
// point 0 in every lane, missing Cs and Os (1, 1, 1), everything else missing 0.
void read_globals(const ShaderProgram& p, const std::vector<GlobalInput>& inputs, const Batch& batch, uint32_t start,
                  uint32_t count, uint8_t* frame) {
    const int w = p.layout.width;
    for (const GlobalInput& in : inputs) {
        const ir::Slot& slot = p.fn.slots[in.slot];
        const SlotStorage& st = p.layout.slots[in.slot];
        for (int c = 0; c < st.comps; ++c) {
            uint8_t* at = frame + st.offset + c * w * 4;
            if (in.var && slot.type.varying) {
                std::memcpy(at, &in.var->data[size_t(c) * batch.count() + start], size_t(count) * 4);
                continue; // the tail lanes stay 0 from the frame's clearing
            }
            float x = 0.0f;
            if (!in.var) x = in.one_if_missing ? 1.0f : 0.0f;
            else if (batch.count()) x = in.var->at(c, 0);
            if (x == 0.0f && !std::signbit(x)) continue; // the frame was cleared
            for (int i = 0; i < w; ++i) store_f(at + i * 4, x);
        }
    }
}

// A light's inputs when it runs alone (shader_io.cpp light_inputs_from_batch): Ps (else P)
// for illuminate, and solar's R from I, N and Ng (N when there is no Ng).
void read_light_inputs(const ShaderProgram& p, const Batch& batch, uint32_t start, uint32_t count, uint8_t* frame) {
    const int w = p.layout.width;
    auto v3 = [&](const char* name) {
        const auto* v = batch.find(name);
        return v && v->components == 3 ? v : nullptr;
    };
    const auto* ps = v3("Ps") ? v3("Ps") : v3("P");
    if (ps)
        for (int c = 0; c < 3; ++c)
            for (uint32_t i = 0; i < count; ++i) store_f(frame + p.layout.surface_point + (c * w + int(i)) * 4, ps->at(c, start + i));
    const auto *I = v3("I"), *N = v3("N"), *Ng = v3("Ng") ? v3("Ng") : v3("N");
    if (!I || !N) return;
    for (uint32_t i = 0; i < count; ++i) {
        auto at = [&](const Batch::Variable* v) { return ref::Vec3<float>{v->at(0, start + i), v->at(1, start + i), v->at(2, start + i)}; };
        const ref::Vec3<float> r = interp::reflection_direction(at(I), at(N), at(Ng));
        const float rc[3] = {r.x, r.y, r.z};
        for (int c = 0; c < 3; ++c) store_f(frame + p.layout.reflection + (c * w + int(i)) * 4, rc[c]);
    }
}

struct Output {
    ir::SlotId slot;
    int comps;
    std::vector<float> staged; // component-major over the batch, when staging
    float* data = nullptr;     // where the blocks write: staged, or the batch's variable
};

// Outputs go straight into the batch when nothing can stop the run after the first block
// (only a runaway loop can, besides a built-in throwing, e.g. out of memory), every output
// variable exists with its size, and no written global is uniform (uniform globals are read
// from point 0, which the first block would have overwritten).
bool write_directly(const ir::Function& fn, const Batch& batch, const std::vector<Output>& outputs) {
    bool loops = false;
    ir::walk(fn, [&](const ir::Inst& i) { loops = loops || i.op == ir::Opcode::Loop; });
    if (loops) return false;
    for (const Output& o : outputs) {
        const ir::Slot& slot = fn.slots[o.slot];
        const auto* var = batch.find(slot.name);
        if (!var || var->components != o.comps || !slot.type.varying) return false;
    }
    return true;
}

size_t random_site_count(const ir::Function& fn) {
    size_t n = 0;
    ir::walk(fn, [&](const ir::Inst& i) { n += ir::is_call(i.op) && i.name.rfind("random.", 0) == 0; });
    return n;
}

// The state of a light's code: its program and overrides; counters per point of the batch.
std::unique_ptr<RunState> light_state(const LightProgram& lp, RunState& caller, size_t n,
                                      const interp::RunOptions& options) {
    auto st = std::make_unique<RunState>();
    st->owned_group = caller_view(caller, *st);
    st->group = st->owned_group.get();
    st->program = &lp.program;
    st->owned_options = options;
    st->owned_options.params = lp.params;
    st->user_options = &st->owned_options;
    st->call_options = options;
    st->call_options.params.clear();
    st->batch_count = n;
    st->random_counts.assign(lp.random_sites, std::vector<uint32_t>(n, 0));
    st->prints_total.assign(lp.program.sites.size(), 0);
    st->slot_values.resize(lp.program.fn.slots.size());
    return st;
}

// What the group's part of the frame needs at the start of a block: no light run cached,
// the staged globals and presence masks from the batch, each light's loop limit.
void prepare_lights(const ShaderProgram& p, const Batch& batch, uint32_t start, uint32_t count, uint8_t* frame) {
    const int w = p.layout.width;
    for (const LightProgram& lp : p.lights) std::memset(frame + lp.cache_lanes, 0, size_t(w) * 4);
    for (const StagedGlobal& g : p.staged) {
        const auto* var = batch.find(g.name);
        const bool present = var && (g.comps == 0 || var->components == g.comps);
        std::memset(frame + g.present, present ? 0xff : 0, size_t(w) * 4);
        if (!g.comps) continue;
        std::memset(frame + g.offset, 0, size_t(g.comps) * size_t(w) * 4);
        if (present)
            for (int c = 0; c < g.comps; ++c)
                std::memcpy(frame + g.offset + c * w * 4, &var->data[size_t(c) * batch.count() + start], size_t(count) * 4);
    }
}

struct FreeFrame {
    void operator()(uint8_t* p) const { std::free(p); }
};

} // namespace

bool initializers_run_once(const ir::Function& fn) {
    bool once = true;
    for (const ir::Slot& s : fn.slots) {
        if (s.kind != ir::SlotKind::Param) continue;
        if (s.type.varying) once = false;
        ir::walk(s.init, [&](const ir::Inst& i) {
            if (i.op == ir::Opcode::CallSe || (ir::is_call(i.op) && (i.imm & ir::kCallVarying))) once = false;
        });
    }
    auto is_param = [&](ir::SlotId id) { return id < fn.slots.size() && fn.slots[id].kind == ir::SlotKind::Param; };
    ir::walk(fn.body, [&](const ir::Inst& i) {
        if ((i.op == ir::Opcode::Store || i.op == ir::Opcode::StoreElem) && is_param(i.slot)) once = false;
        for (const ir::SlotArg& a : i.slot_args)
            if (a.out && is_param(a.slot)) once = false;
    });
    return once;
}


std::vector<std::string> run_program(const ShaderProgram& p, BlockFn init, BlockFn body, Batch& batch,
                                     const interp::RunOptions& options, const std::vector<BlockFn>& light_inits) {
    std::vector<std::string> errors = check_inputs(p.fn, batch, options);
    for (const LightProgram& lp : p.lights) { // run_group checks every light
        std::vector<std::string> e = interp::check_shader(lp.program.fn, lp.params, batch.count());
        errors.insert(errors.end(), e.begin(), e.end());
    }
    if (!errors.empty()) return errors;
    const size_t n = batch.count();
    const int w = p.layout.width;

    std::vector<Output> outputs;
    const std::vector<bool> written = written_slots(p.fn);
    for (size_t s = 0; s < p.fn.slots.size(); ++s) {
        const ir::Slot& slot = p.fn.slots[s];
        if (!numeric(slot.type.kind) || slot.type.is_array()) continue;
        if ((slot.kind == SlotKind::Global && written[s]) || (slot.kind == SlotKind::Param && slot.output)) {
            const int nc = ir::component_count(slot.type.kind);
            outputs.push_back({ir::SlotId(s), nc, {}, nullptr});
        }
    }
    const bool direct = write_directly(p.fn, batch, outputs);
    for (Output& o : outputs) {
        if (direct) {
            o.data = batch.find(p.fn.slots[o.slot].name)->data.data();
        } else {
            o.staged.assign(size_t(o.comps) * n, 0.0f);
            o.data = o.staged.data();
        }
    }

    RunState st;
    st.program = &p;
    st.user_options = &options;
    st.call_options = options;
    st.call_options.params.clear();
    st.batch_count = n;
    st.random_counts.assign(random_site_count(p.fn), std::vector<uint32_t>(n, 0));
    st.prints_total.assign(p.sites.size(), 0);
    st.slot_values.resize(p.fn.slots.size());
    for (const LightProgram& lp : p.lights) st.lights.push_back(light_state(lp, st, n, options));

    const uint32_t frame_bytes = std::max(p.frame_bytes, p.layout.total);
    std::unique_ptr<uint8_t, FreeFrame> frame(static_cast<uint8_t*>(std::aligned_alloc(64, frame_bytes)));
    if (!frame) return {"@" + p.fn.name + ": cannot allocate the block frame"};
    std::memset(frame.get(), 0, frame_bytes);
    const std::vector<GlobalInput> inputs = global_inputs(p, batch);
    for (size_t start = 0; start < n; start += size_t(w)) {
        const uint32_t count = uint32_t(std::min(n - start, size_t(w)));
        const bool run_init = start == 0 || !p.init_once;
        const uint32_t keep = run_init ? 0 : p.layout.params_end;
        std::memset(frame.get() + keep, 0, uint32_t(p.layout.scratch) - keep); // scratch needs no clearing
        for (uint32_t i = 0; i < count; ++i) std::memset(frame.get() + p.layout.entry_mask + i * 4, 0xff, 4);
        const uint64_t limit = options.max_loop_iterations;
        std::memcpy(frame.get() + p.layout.loop_limit, &limit, sizeof limit);
        read_globals(p, inputs, batch, uint32_t(start), count, frame.get());
        if (p.fn.kind == ir::ShaderKind::Light) read_light_inputs(p, batch, uint32_t(start), count, frame.get());
        st.block_start = uint32_t(start);
        st.block_count = count;
        st.call_options.first_point_index = options.first_point_index + uint32_t(start);
        st.prints_block.assign(p.sites.size(), 0);
        if (!p.lights.empty()) prepare_lights(p, batch, uint32_t(start), count, frame.get());
        for (size_t l = 0; l < p.lights.size(); ++l) {
            const LightProgram& lp = p.lights[l];
            RunState& ls = *st.lights[l];
            uint8_t* light_frame = frame.get() + lp.base;
            std::memcpy(light_frame + lp.program.layout.loop_limit, &limit, sizeof limit);
            ls.block_start = st.block_start;
            ls.block_count = count;
            ls.call_options.first_point_index = st.call_options.first_point_index;
            ls.prints_block.assign(lp.program.sites.size(), 0);
            if (start == 0 && l < light_inits.size() && light_inits[l]) {
                // Uniform initializers without side effects: once, on the first block's lanes.
                std::memcpy(light_frame + lp.program.layout.entry_mask, frame.get() + p.layout.entry_mask, size_t(w) * 4);
                ls.caller_frame = frame.get();
                light_inits[l](light_frame, &ls);
                take_light_messages(st, ls);
            }
        }
        if (run_init) init(frame.get(), &st);
        body(frame.get(), &st);
        if (st.loop_limit_hit) st.errors.push_back("@" + p.fn.name + ": loop ran more than max_loop_iterations times");
        if (!st.errors.empty()) return st.errors;
        for (Output& o : outputs) {
            const SlotStorage& slot = p.layout.slots[o.slot];
            for (int c = 0; c < o.comps; ++c)
                for (uint32_t i = 0; i < count; ++i)
                    o.data[size_t(c) * n + start + i] = load_f(frame.get() + slot.offset + (c * w + int(i)) * 4);
        }
    }
    if (!direct)
        for (Output& o : outputs) batch.add(p.fn.slots[o.slot].name, o.comps).data.swap(o.staged);
    if (options.warnings) options.warnings->insert(options.warnings->end(), st.warnings.begin(), st.warnings.end());
    return errors;
}

} // namespace sljit::jit
