// run_program: interp::run's contract (interpreter.cpp) for a compiled shader. A run that
// can fail midway stages its outputs and writes them only when it succeeded, as the
// interpreter (which writes back at the end) leaves the batch untouched on an error.
#include "jit/common/batch_runner.h"

#include "jit/common/group_layout.h"
#include "jit/common/light_runtime.h"
#include "jit/common/run_state.h"
#include "jit/interp/light_geometry.h"
#include "jit/interp/print_order.h"
#include "jit/interp/shader_io.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <memory>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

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

bool has_loop(const ir::Function& fn) {
    bool loops = false;
    ir::walk(fn, [&](const ir::Inst& i) { loops = loops || i.op == ir::Opcode::Loop; });
    return loops;
}

// Slots whose first use is a whole, unmasked store in the body's straight-line start (no
// initializer names them): the block's code writes every lane before anything reads them.
std::vector<bool> stored_first(const ir::Function& fn) {
    std::vector<bool> named(fn.slots.size(), false), first(fn.slots.size(), false);
    auto name = [&](const ir::Inst& i) {
        if (i.slot < named.size()) named[i.slot] = true;
        for (const ir::SlotArg& a : i.slot_args)
            if (a.slot < named.size()) named[a.slot] = true;
    };
    for (const ir::Slot& s : fn.slots) ir::walk(s.init, name);
    for (const ir::Inst& i : fn.body.insts) {
        const bool jumps = i.op == ir::Opcode::Return || i.op == ir::Opcode::Break ||
                           i.op == ir::Opcode::Continue || i.op == ir::Opcode::FnRet;
        if (!i.regions.empty() || jumps) break; // what follows may not run
        if (i.op == ir::Opcode::Store && i.mask == ir::kNoValue && i.slot < named.size() && !named[i.slot] &&
            !fn.slots[i.slot].type.is_array())
            first[i.slot] = true;
        name(i);
    }
    return first;
}

// Whether a call can see slots the code does not name: a call that reads the globals or
// every slot (message passing); the group's lights see theirs (add_group_reads).
bool slots_seen_by_calls(const ShaderProgram& p) {
    for (const CallSite& site : p.sites)
        if (site.reads_globals || site.reads_shader) return true;
    return false;
}

// The globals the code can read: those its instructions name but does not store first, Ng
// (inline faceforward), L (illuminate), and for a group what its lights read
// (add_group_reads); all of them when calls see them.
std::vector<bool> visible_slots(const ShaderProgram& p, const std::vector<bool>& first) {
    std::vector<bool> seen(p.fn.slots.size(), true);
    if (slots_seen_by_calls(p)) return seen;
    seen.assign(seen.size(), false);
    auto mark = [&](ir::SlotId id) {
        if (id < seen.size()) seen[id] = true;
    };
    ir::walk(p.fn, [&](const ir::Inst& i) {
        mark(i.slot);
        for (const ir::SlotArg& a : i.slot_args) mark(a.slot);
    });
    for (size_t s = 0; s < seen.size(); ++s) seen[s] = seen[s] && !first[s];
    mark(p.fn.find_slot("Ng"));
    mark(p.fn.find_slot("L"));
    add_group_reads(p, seen);
    return seen;
}

bool copied_global(const ir::Slot& slot) {
    return slot.kind == SlotKind::Global && numeric(slot.type.kind) && !slot.type.is_array();
}

// The frame past the parameters that a block must find zeroed: everything up to the call
// scratch but the numeric globals (read_inputs writes them whole; those it does not read
// the code stores whole first or never names), the slots the code stores whole first (a
// global only when no call or light sees it: message passing finds only params and globals), the entry mask (written whole) and the loop limit; the light
// inputs and results too unless the shader lights (read_light_inputs writes only the live
// lanes).
std::vector<std::pair<uint32_t, uint32_t>> block_clears(const ShaderProgram& p, const std::vector<bool>& first) {
    const FrameLayout& l = p.layout;
    const bool seen_by_calls = slots_seen_by_calls(p);
    std::vector<std::pair<uint32_t, uint32_t>> kept;
    for (size_t s = 0; s < p.fn.slots.size(); ++s) // with the padding to the next slot, which nothing reads
        if (copied_global(p.fn.slots[s]) || (first[s] && (p.fn.slots[s].kind != SlotKind::Global || !seen_by_calls)))
            kept.push_back({uint32_t(l.slots[s].offset), (uint32_t(l.slots[s].offset) + l.slots[s].bytes + 63) & ~63u});
    bool lighting = p.fn.kind == ir::ShaderKind::Light;
    ir::walk(p.fn, [&](const ir::Inst& i) {
        lighting = lighting || i.op == ir::Opcode::Illuminate || i.op == ir::Opcode::Solar;
    });
    kept.push_back({uint32_t(l.entry_mask), uint32_t(lighting ? l.surface_point : l.loop_limit)});
    kept.push_back({uint32_t(l.loop_limit), uint32_t(l.scratch)});
    std::sort(kept.begin(), kept.end());
    std::vector<std::pair<uint32_t, uint32_t>> clears;
    uint32_t at = l.params_end;
    for (const auto& [begin, end] : kept) {
        if (begin > at) clears.push_back({at, begin});
        at = std::max(at, end);
    }
    if (at < uint32_t(l.scratch)) clears.push_back({at, uint32_t(l.scratch)});
    return clears;
}

// One component's block copy between the frame (W floats at `offset`) and `data`: the
// batch's component (the batch is component-major, so a block's points are contiguous), or
// a fixed image of W lanes.
struct ComponentCopy {
    float* data;
    int32_t offset;
};

// The planned globals resolved against this run's batch: varying ones copied per block;
// uniform and missing ones (interp::run: point 0, else 0 and Cs, Os 1) from the same W
// lanes per component in `images` every block.
struct Inputs {
    std::vector<ComponentCopy> varying, fixed;
    std::vector<std::vector<float>> images;
};

Inputs resolve_inputs(const ShaderProgram& p, Batch& batch) {
    const int w = p.layout.width;
    Inputs in;
    for (const BlockCopy& c : p.io.inputs) {
        Batch::Variable* var = batch.find(interp::batch_name_of_global(p.fn.slots[c.slot].name));
        for (int k = 0; k < c.comps; ++k) {
            if (var && !c.uniform) {
                in.varying.push_back({var->data.data() + size_t(k) * batch.count(), c.offset + k * w * 4});
                continue;
            }
            const float x = !var ? c.missing : batch.count() ? var->at(k, 0) : 0.0f;
            in.images.emplace_back(size_t(w), x);
            in.fixed.push_back({in.images.back().data(), c.offset + k * w * 4}); // kept when `images` grows
        }
    }
    return in;
}

// `Lanes` is the block's count when it is a constant (full blocks of 8 or 16), so the
// copies inline as vector moves; 0 for the tail, whose other lanes are zeroed.
template <uint32_t Lanes>
void read_inputs(const Inputs& in, int w, size_t start, uint32_t count, uint8_t* frame) {
    const size_t live = Lanes ? Lanes : count, lanes = Lanes ? Lanes : size_t(w);
    for (const ComponentCopy& c : in.varying) {
        std::memcpy(frame + c.offset, c.data + start, live * 4);
        if (!Lanes) std::memset(frame + c.offset + live * 4, 0, (size_t(w) - live) * 4);
    }
    for (const ComponentCopy& c : in.fixed) std::memcpy(frame + c.offset, c.data, lanes * 4);
}

#if defined(__x86_64__)
// A prefetch of the line `bytes` past p, which may lie past the end of p's array: the
// address is computed as an integer, so no pointer out of the array is formed.
inline void prefetch_ahead(const float* p, size_t bytes) {
    _mm_prefetch(reinterpret_cast<const char*>(reinterpret_cast<uintptr_t>(p) + bytes), _MM_HINT_T0);
}

// A full block's inputs on x86 as one vector move per component, of the width of the JIT's
// loads of those lanes: the baseline build's memcpy stores them in 16-byte pieces, and a
// wider load of several smaller stores cannot be forwarded from them, so the block's first
// loads would wait for the copies to reach the cache. Each component's stream is prefetched
// eight blocks ahead (a shader reads up to a dozen of them, more than the hardware
// prefetchers follow well; past the end the prefetch is only a hint).
__attribute__((target("avx2"))) void read_inputs_ymm(const Inputs& in, size_t start, uint8_t* frame) {
    for (const ComponentCopy& c : in.varying) {
        prefetch_ahead(c.data + start, 8 * 32);
        _mm256_storeu_ps(reinterpret_cast<float*>(frame + c.offset), _mm256_loadu_ps(c.data + start));
    }
    for (const ComponentCopy& c : in.fixed)
        _mm256_storeu_ps(reinterpret_cast<float*>(frame + c.offset), _mm256_loadu_ps(c.data));
}
__attribute__((target("avx512f"))) void read_inputs_zmm(const Inputs& in, size_t start, uint8_t* frame) {
    for (const ComponentCopy& c : in.varying) {
        prefetch_ahead(c.data + start, 8 * 64);
        _mm512_storeu_ps(reinterpret_cast<float*>(frame + c.offset), _mm512_loadu_ps(c.data + start));
    }
    for (const ComponentCopy& c : in.fixed)
        _mm512_storeu_ps(reinterpret_cast<float*>(frame + c.offset), _mm512_loadu_ps(c.data));
}
#endif

// A block's inputs; `full` is the block's count when it is whole (8 or 16), else 0.
void read_block_inputs(const Inputs& in, int w, uint32_t full, size_t start, uint32_t count, uint8_t* frame) {
#if defined(__x86_64__)
    if (full == 8) return read_inputs_ymm(in, start, frame);
    if (full == 16) return read_inputs_zmm(in, start, frame);
#endif
    if (full == 8) read_inputs<8>(in, w, start, count, frame);
    else if (full == 16) read_inputs<16>(in, w, start, count, frame);
    else read_inputs<0>(in, w, start, count, frame);
}

template <uint32_t Lanes>
void write_outputs(const std::vector<ComponentCopy>& out, size_t start, uint32_t count, const uint8_t* frame) {
    const size_t live = Lanes ? Lanes : count;
    for (const ComponentCopy& c : out) std::memcpy(c.data + start, frame + c.offset, live * 4);
}

#if defined(__x86_64__)
// A full block's outputs as one vector move per component: the baseline build's memcpy takes
// two (AVX2) or four (AVX-512) 16-byte pieces, a dozen instructions per component per block.
__attribute__((target("avx2"))) void write_outputs_ymm(const std::vector<ComponentCopy>& out, size_t start,
                                                       const uint8_t* frame) {
    for (const ComponentCopy& c : out)
        _mm256_storeu_ps(c.data + start, _mm256_loadu_ps(reinterpret_cast<const float*>(frame + c.offset)));
}
__attribute__((target("avx512f"))) void write_outputs_zmm(const std::vector<ComponentCopy>& out, size_t start,
                                                          const uint8_t* frame) {
    for (const ComponentCopy& c : out)
        _mm512_storeu_ps(c.data + start, _mm512_loadu_ps(reinterpret_cast<const float*>(frame + c.offset)));
}
#endif

// A block's outputs; `full` as for read_block_inputs.
void write_block_outputs(const std::vector<ComponentCopy>& out, uint32_t full, size_t start, uint32_t count,
                         const uint8_t* frame) {
#if defined(__x86_64__)
    if (full == 8) return write_outputs_ymm(out, start, frame);
    if (full == 16) return write_outputs_zmm(out, start, frame);
#endif
    if (full == 8) write_outputs<8>(out, start, count, frame);
    else if (full == 16) write_outputs<16>(out, start, count, frame);
    else write_outputs<0>(out, start, count, frame);
}

// The entry mask: the block's live lanes set, the others clear.
void write_entry_mask(int w, uint32_t count, uint8_t* mask) {
    std::memset(mask, 0xff, size_t(count) * 4);
    std::memset(mask + size_t(count) * 4, 0, size_t(w - int(count)) * 4);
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

// Whether a printf of the program prints once per batch: only such a call counts its runs in
// a block (RunState::prints_block), so only then do the counts need zeroing per block.
bool has_uniform_prints(const ShaderProgram& p) {
    return std::any_of(p.sites.begin(), p.sites.end(), [](const CallSite& s) { return s.uniform_print; });
}

void clear_block_prints(RunState& st) {
    std::fill(st.prints_block.begin(), st.prints_block.end(), 0);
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
    st->prints_block.assign(lp.program.sites.size(), 0);
    st->slot_values.resize(lp.program.fn.slots.size());
    return st;
}

// The caller's globals a group stages (StagedGlobal) against this run's batch: the presence
// masks set once (the frame starts zeroed, so are the copies of missing variables), the
// present ones added to the per-block copies.
void stage_globals(const ShaderProgram& p, Batch& batch, uint8_t* frame, Inputs& inputs) {
    const int w = p.layout.width;
    for (const StagedGlobal& g : p.staged) {
        Batch::Variable* var = batch.find(g.name);
        const bool present = var && (g.comps == 0 || var->components == g.comps);
        std::memset(frame + g.present, present ? 0xff : 0, size_t(w) * 4);
        if (present)
            for (int c = 0; c < g.comps; ++c)
                inputs.varying.push_back({var->data.data() + size_t(c) * batch.count(), g.offset + c * w * 4});
    }
}

struct FreeFrame {
    void operator()(uint8_t* p) const { std::free(p); }
};

} // namespace

BlockIo plan_block_io(const ShaderProgram& p) {
    BlockIo io;
    const std::vector<bool> written = written_slots(p.fn), first = stored_first(p.fn), seen = visible_slots(p, first);
    for (size_t s = 0; s < p.fn.slots.size(); ++s) {
        const ir::Slot& slot = p.fn.slots[s];
        if (!numeric(slot.type.kind) || slot.type.is_array()) continue;
        BlockCopy c{ir::SlotId(s), p.layout.slots[s].offset, ir::component_count(slot.type.kind), !slot.type.varying,
                    slot.name == "Cs" || slot.name == "Os" ? 1.0f : 0.0f};
        if (slot.kind == SlotKind::Global && seen[s]) io.inputs.push_back(c);
        if ((slot.kind == SlotKind::Global && written[s]) || (slot.kind == SlotKind::Param && slot.output)) {
            io.outputs.push_back(c);
            io.writes_uniform = io.writes_uniform || (slot.kind == SlotKind::Global && c.uniform);
        }
    }
    io.clears = block_clears(p, first);
    io.has_loop = has_loop(p.fn);
    for (const LightProgram& lp : p.lights) io.has_loop = io.has_loop || has_loop(lp.program.fn);
    return io;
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

    // Outputs go straight into the batch (a missing variable added first) when nothing can
    // stop the run after the first block (only a runaway loop can, besides a built-in
    // throwing, e.g. out of memory), no output variable has other components, and no
    // written global is uniform (uniform globals are read from point 0, which the first
    // block would have overwritten). Else they are staged and written on success.
    Inputs inputs = resolve_inputs(p, batch); // before outputs are added
    bool direct = !p.io.has_loop && !p.io.writes_uniform;
    for (const BlockCopy& o : p.io.outputs) {
        const auto* var = batch.find(p.fn.slots[o.slot].name);
        direct = direct && (!var || var->components == o.comps);
    }
    // Staging needs no zeroing: every block writes its points of every output.
    std::vector<std::unique_ptr<float[]>> staged(direct ? 0 : p.io.outputs.size());
    std::vector<ComponentCopy> outputs;
    for (size_t o = 0; o < p.io.outputs.size(); ++o) {
        const BlockCopy& c = p.io.outputs[o];
        float* data = nullptr;
        if (direct) {
            data = batch.add(p.fn.slots[c.slot].name, c.comps).data.data();
        } else {
            staged[o].reset(new float[size_t(c.comps) * n]);
            data = staged[o].get();
        }
        for (int k = 0; k < c.comps; ++k) outputs.push_back({data + size_t(k) * n, c.offset + k * w * 4});
    }

    interp::PrintOrder prints(options); // the blocks' printf texts, point by point at the end
    RunState st;
    st.program = &p;
    st.user_options = &options;
    st.call_options = options;
    st.call_options.params.clear();
    st.batch_count = n;
    st.random_counts.assign(random_site_count(p.fn), std::vector<uint32_t>(n, 0));
    st.prints_total.assign(p.sites.size(), 0);
    st.prints_block.assign(p.sites.size(), 0);
    st.slot_values.resize(p.fn.slots.size());
    bool uniform_prints = has_uniform_prints(p);
    for (const LightProgram& lp : p.lights) {
        st.lights.push_back(light_state(lp, st, n, options));
        uniform_prints = uniform_prints || has_uniform_prints(lp.program);
    }

    const uint32_t frame_bytes = std::max(p.frame_bytes, p.layout.total);
    std::unique_ptr<uint8_t, FreeFrame> frame(static_cast<uint8_t*>(std::aligned_alloc(64, frame_bytes)));
    if (!frame) return {"@" + p.fn.name + ": cannot allocate the block frame"};
    std::memset(frame.get(), 0, frame_bytes);
    // The code only reads the loop limits and the entry mask: set once, the mask again for
    // the tail.
    const uint64_t limit = options.max_loop_iterations;
    std::memcpy(frame.get() + p.layout.loop_limit, &limit, sizeof limit);
    for (const LightProgram& lp : p.lights)
        std::memcpy(frame.get() + lp.base + lp.program.layout.loop_limit, &limit, sizeof limit);
    stage_globals(p, batch, frame.get(), inputs);
    const bool cached_lights = !p.lights.empty() && lights_may_rerun(p.fn);
    uint32_t mask_count = 0;
    for (size_t start = 0; start < n; start += size_t(w)) {
        const uint32_t count = uint32_t(std::min(n - start, size_t(w)));
        const bool run_init = start == 0 || !p.init_once;
        if (run_init) std::memset(frame.get(), 0, p.layout.params_end);
        for (const auto& [begin, end] : p.io.clears) std::memset(frame.get() + begin, 0, end - begin);
        if (count != mask_count) write_entry_mask(w, count, frame.get() + p.layout.entry_mask);
        mask_count = count;
        const uint32_t full = count == uint32_t(w) ? count : 0; // 8 or 16: the fast paths
        read_block_inputs(inputs, w, full, start, count, frame.get());
        if (p.fn.kind == ir::ShaderKind::Light) read_light_inputs(p, batch, uint32_t(start), count, frame.get());
        st.block_start = uint32_t(start);
        st.block_count = count;
        st.call_options.first_point_index = options.first_point_index + uint32_t(start);
        if (uniform_prints) clear_block_prints(st);
        if (cached_lights) // no run cached yet
            for (const LightProgram& lp : p.lights) std::memset(frame.get() + lp.cache_lanes, 0, size_t(w) * 4);
        for (size_t l = 0; l < p.lights.size(); ++l) {
            const LightProgram& lp = p.lights[l];
            RunState& ls = *st.lights[l];
            uint8_t* light_frame = frame.get() + lp.base;
            ls.block_start = st.block_start;
            ls.block_count = count;
            ls.call_options.first_point_index = st.call_options.first_point_index;
            if (uniform_prints) clear_block_prints(ls);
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
        write_block_outputs(outputs, full, start, count, frame.get());
    }
    for (size_t o = 0; o < staged.size(); ++o) {
        const BlockCopy& c = p.io.outputs[o];
        std::vector<float>& data = batch.add(p.fn.slots[c.slot].name, c.comps).data;
        if (n) std::memcpy(data.data(), staged[o].get(), size_t(c.comps) * n * 4);
    }
    if (options.warnings) options.warnings->insert(options.warnings->end(), st.warnings.begin(), st.warnings.end());
    return errors;
}

} // namespace sljit::jit
