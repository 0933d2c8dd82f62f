// Built-in calls: inline when inline_builtins.cpp has the callee (filterstep too, but
// Gaussian's); else a runtime/simd kernel (runtime/ABI.md) when one computes the reference's
// bits (transforms to constant named spaces too, their matrix computed once per run); else
// through C++, the interpreter's own implementation run on the block's lanes
// (call_fallback.cpp). Operands are spilled to the frame's scratch and the result reloaded
// from it.
#include "jit/common/lowering.h"

#include "jit/common/builtin_flags.h"
#include "jit/common/call_fallback.h"
#include "jit/common/group_stages.h"

#include "jit/interp/spaces.h"
#include "runtime/ref/spline.h"
#include "shadeops/builtins.h"

#include <algorithm>
#include <functional>
#include <optional>
#include <unordered_set>

namespace sljit::jit {

using ir::Kind;

namespace {

// The ray calls that answer as in an empty world (jit/interp/builtins_renderer.cpp): the
// same on every lane whatever the rays: trace() and indirectdiffuse() black, occlusion() 0
// (its map form finds no file), transmission() white.
bool answers_as_empty_world(const std::string& callee) {
    for (const char* family : {"trace.", "transmission.", "occlusion.", "indirectdiffuse."})
        if (callee.rfind(family, 0) == 0) return true;
    return false;
}

// Families whose exact kernels have the reference's bits (runtime/ABI.md "Precision
// tiers") and whose interpreter built-in is that reference function: the JIT calls them
// and stays bit-identical to the interpreter.
bool bit_exact_kernel(const std::string& callee) {
    for (const char* p : {"noise.", "pnoise.", "cellnoise.", "sqrt.f.f", "inversesqrt.f.f", "transform.p.mp",
                          "vtransform.v.mv", "ntransform.n.mn"})
        if (callee.rfind(p, 0) == 0) return true;
    return false;
}

// SLEEF's math, within 2 ULP (3 for tan and log(x, base)) of the reference: only when the
// compile allows approximate math (JitOptions::approximate_math).
bool sleef_kernel(const std::string& callee) {
    for (const char* name : {"sin.f.f", "cos.f.f", "tan.f.f", "asin.f.f", "acos.f.f", "atan.f.f", "atan.f.ff", "exp.f.f",
                             "log.f.f", "log.f.ff", "pow.f.ff"})
        if (callee == name) return true;
    return false;
}

// A transform to a named space: `transform.p.sp` (to, x) or `.ssp` (from, to, x), and the
// vtransform and ntransform forms; the kernel is the matrix form's, `transform.p.mp`.
struct SpaceForm {
    int spaces = 0;     // 1 or 2 string operands before the triple
    std::string kernel; // the matrix form's callee
};

std::optional<SpaceForm> space_form(const std::string& callee) {
    // family.R.ARGS: R one letter, ARGS "s" or "ss" then the triple's letter.
    const size_t dot = callee.find('.');
    if (dot == std::string::npos || callee.size() < dot + 5 || callee[dot + 2] != '.') return std::nullopt;
    const std::string family = callee.substr(0, dot);
    if (family != "transform" && family != "vtransform" && family != "ntransform") return std::nullopt;
    const std::string args = callee.substr(dot + 3);
    SpaceForm form;
    if (args.size() == 2 && args[0] == 's') form.spaces = 1;
    else if (args.size() == 3 && args[0] == 's' && args[1] == 's') form.spaces = 2;
    else return std::nullopt;
    form.kernel = callee.substr(0, dot + 3) + "m" + args.back();
    if (!bit_exact_kernel(form.kernel)) return std::nullopt;
    return form;
}

// The site's built-in: the interpreter's matrix of the named space(s), so the bits and the
// warnings are its own.
interp::BuiltinFn<float> space_matrix(const SpaceForm& form, const std::string& first, const std::string& second) {
    if (form.spaces == 1)
        return [to = first](interp::CallCtx<float>& c) {
            c.result->set_m44(0, interp::current_to_space<float>(*c.options, to, c.warnings));
        };
    return [from = first, to = second](interp::CallCtx<float>& c) {
        c.result->set_m44(0, interp::space_to_space<float>(*c.options, from, to, c.warnings));
    };
}

// A float noise(P) or pnoise(P, period) call the pair and triple kernels can take.
bool pairable_noise(const ir::Inst& i) {
    const size_t args = i.name == "noise.f.p" ? 1 : (i.name == "pnoise.f.pp" ? 2 : 0);
    return i.op == ir::Opcode::Call && args && i.slot_args.empty() && i.mask == ir::kNoValue && i.has_result() &&
           i.ops.size() == args;
}

// The kernel of `points` calls of `callee` in one: noise3.f.ppp, pnoise2.f.pppp, …
std::string grouped_noise_kernel(const std::string& callee, int32_t points) {
    const size_t dot = callee.find('.');
    std::string args;
    for (int32_t k = 0; k < points; ++k) args += callee.substr(dot + 3);
    return callee.substr(0, dot) + std::to_string(points) + ".f." + args;
}

// How far after a noise call (or its last partner) a partner may be (the unrolled fBm octave
// is ~8 instructions).
constexpr size_t kPairWindow = 24;

// The instructions of r strictly between positions `first` and `second` that the argument
// of r.insts[second] needs, in order; false when one of them is not a plain computation
// (calls, loads and constructs stay where they are) or needs the first call's result.
bool argument_ahead(const ir::Region& r, size_t first, size_t second, std::vector<const ir::Inst*>& ahead) {
    std::unordered_map<ir::ValueId, size_t> defined; // between the two calls
    for (size_t k = first + 1; k < second; ++k)
        if (r.insts[k].has_result()) defined.emplace(r.insts[k].result, k);
    std::vector<size_t> needed;
    std::vector<ir::ValueId> work(r.insts[second].ops.begin(), r.insts[second].ops.end());
    while (!work.empty()) {
        const ir::ValueId v = work.back();
        work.pop_back();
        if (v == r.insts[first].result) return false;
        auto d = defined.find(v);
        if (d == defined.end()) continue;
        const ir::Inst& i = r.insts[d->second];
        if (!i.info().pure || ir::is_call(i.op) || i.op == ir::Opcode::Load || i.op == ir::Opcode::LoadElem ||
            !i.regions.empty() || i.mask != ir::kNoValue)
            return false;
        needed.push_back(d->second);
        defined.erase(d);
        work.insert(work.end(), i.ops.begin(), i.ops.end());
    }
    std::sort(needed.begin(), needed.end());
    for (size_t k : needed) ahead.push_back(&r.insts[k]);
    return true;
}

} // namespace

bool Lowering::lower_noise_pair(const ir::Inst& inst) {
    if (!block_code_ || !pairable_noise(inst)) return false;
    if (!noise_pairs_found_) {
        noise_pairs_found_ = true;
        // Each partner is the first pairable call within kPairWindow after the call before it.
        std::function<void(const ir::Region&)> find = [&](const ir::Region& r) {
            std::unordered_set<const ir::Inst*> partners;
            for (size_t a = 0; a < r.insts.size(); ++a) {
                for (const ir::Region& sub : r.insts[a].regions) find(sub);
                if (!pairable_noise(r.insts[a]) || partners.count(&r.insts[a])) continue;
                NoisePair pair;
                for (size_t last = a, b = a + 1; b < r.insts.size() && b <= last + kPairWindow && pair.partners.size() < 2;
                     ++b) {
                    if (!r.insts[b].regions.empty()) break;
                    if (!pairable_noise(r.insts[b]) || r.insts[b].name != r.insts[a].name) continue;
                    if (!argument_ahead(r, a, b, pair.ahead)) break;
                    pair.partners.push_back(&r.insts[b]);
                    last = b;
                }
                if (pair.partners.empty()) continue;
                // In program order, once each (what a later partner needs the earlier may too).
                std::sort(pair.ahead.begin(), pair.ahead.end());
                pair.ahead.erase(std::unique(pair.ahead.begin(), pair.ahead.end()), pair.ahead.end());
                partners.insert(pair.partners.begin(), pair.partners.end());
                noise_pairs_.emplace(&r.insts[a], std::move(pair));
            }
        };
        find(fn_.body);
    }
    auto found = noise_pairs_.find(&inst);
    if (found == noise_pairs_.end() || !rt::target_supported(kernel_target_)) return false;
    const NoisePair& pair = found->second;
    for (const ir::Inst* partner : pair.partners)
        if (partner->result < layout_.once.size() && layout_.once[partner->result].batch) return false;
    const int32_t points = int32_t(pair.partners.size()) + 1;
    rt::Kernel kernel = rt::find_kernel(kernel_target_, grouped_noise_kernel(inst.name, points), rt::Precision::Exact);
    const int32_t lane = layout_.lane_bytes();
    const int32_t args = int32_t(inst.ops.size()); // triples each: the point (and period)
    const int32_t out = (layout_.scratch + 3 * args * points * lane + 63) & ~63;
    if (!kernel || uint32_t(out + points * lane - layout_.scratch) > layout_.scratch_bytes) return false;
    for (const ir::Inst* i : pair.ahead) {
        lower_inst(*i);
        lowered_ahead_.insert(i);
    }
    for (int32_t k = 0; k < points; ++k) {
        const ir::Inst& call = k == 0 ? inst : *pair.partners[size_t(k - 1)];
        for (int32_t j = 0; j < args; ++j)
            spill_value(call.ops[size_t(j)], regs(call.ops[size_t(j)]).type, layout_.scratch + 3 * (k * args + j) * lane);
    }
    ops_.call_kernel(kernel, layout_.scratch, out);
    reload_result(inst, out);
    for (int32_t k = 1; k < points; ++k) {
        const ir::Inst& partner = *pair.partners[size_t(k - 1)];
        reload_result(partner, out + k * lane);
        lowered_ahead_.insert(&partner);
    }
    return true;
}

bool Lowering::lower_kernel_call(const ir::Inst& inst) {
    if (inst.op != ir::Opcode::Call || !inst.slot_args.empty() || inst.mask != ir::kNoValue || !inst.has_result())
        return false;
    if (lower_noise_pair(inst)) return true;
    if (!(bit_exact_kernel(inst.name) || (approximate_math_ && sleef_kernel(inst.name)))) return false;
    if (!rt::target_supported(kernel_target_)) return false;
    rt::Kernel kernel = rt::find_kernel(kernel_target_, inst.name, rt::Precision::Exact);
    if (!kernel) return false;
    int32_t at = layout_.scratch;
    for (ir::ValueId v : inst.ops) {
        const ir::Kind k = regs(v).kind;
        if (k != Kind::F32 && k != Kind::V3 && k != Kind::M44) return false;
        at += ir::component_count(k) * layout_.lane_bytes();
    }
    const int32_t out = (at + 63) & ~63;
    const int32_t end = out + ir::component_count(inst.type.kind) * layout_.lane_bytes();
    if (uint32_t(end - layout_.scratch) > layout_.scratch_bytes) return false;
    at = layout_.scratch;
    for (ir::ValueId v : inst.ops) {
        spill_value(v, regs(v).type, at);
        at += ir::component_count(regs(v).kind) * layout_.lane_bytes();
    }
    ops_.call_kernel(kernel, layout_.scratch, out);
    reload_result(inst, out);
    return true;
}

bool Lowering::lower_space_transform(const ir::Inst& inst) {
    if (inst.op != ir::Opcode::Call || !inst.slot_args.empty() || inst.mask != ir::kNoValue || !inst.has_result() ||
        !rt::target_supported(kernel_target_))
        return false;
    const std::optional<SpaceForm> form = space_form(inst.name);
    if (!form || inst.ops.size() != size_t(form->spaces) + 1) return false;
    for (int k = 0; k < form->spaces; ++k)
        if (!regs(inst.ops[size_t(k)]).is_const || !regs(inst.ops[size_t(k)]).const_string) return false;
    const ir::ValueId x = inst.ops.back();
    if (regs(x).kind != Kind::V3) return false;
    rt::Kernel kernel = rt::find_kernel(kernel_target_, form->kernel, rt::Precision::Exact);
    if (!kernel) return false;
    // The kernel's block: the matrix (16 components), then the triple; the result after it.
    const int32_t lane = layout_.lane_bytes();
    const int32_t matrix = layout_.scratch, triple = matrix + 16 * lane;
    const int32_t out = (triple + 3 * lane + 63) & ~63;
    if (uint32_t(out + 3 * lane - layout_.scratch) > layout_.scratch_bytes) return false;
    spill_value(x, regs(x).type, triple);
    CallSite site;
    site.callee = inst.name;
    site.fn = space_matrix(*form, *regs(inst.ops[0]).const_string,
                           form->spaces == 2 ? *regs(inst.ops[1]).const_string : std::string());
    site.result = ir::uniform(Kind::M44);
    site.result_offset = matrix;
    site.once_per_run = true;
    program_.sites.push_back(std::move(site));
    ops_.call_helper(&broadcast_run_matrix, uint32_t(program_.sites.size() - 1));
    ops_.call_kernel(kernel, matrix, out);
    reload_result(inst, out);
    return true;
}

// spline([basis,] value, knot…), the knots as arguments or one array: the value and the knots
// are the kernel's block in call order (runtime/ABI.md "spline"), an array's elements in
// order. A basis must be a constant the runtime knows; an unknown one warns at run time, so
// it stays a fallback.
bool Lowering::lower_spline_kernel(const ir::Inst& inst) {
    const std::string& name = inst.name;
    const bool array = inst.slot_args.size() == 1 && !inst.slot_args[0].out;
    if (inst.op != ir::Opcode::Call || (!inst.slot_args.empty() && !array) || !inst.has_result() ||
        name.rfind("spline.", 0) != 0 || name.size() < 10 || (!array && name.back() != '_') ||
        !rt::target_supported(kernel_target_))
        return false;
    const bool named = name[9] == 's'; // spline.R.s…: the basis comes first
    ref::SplineBasis basis = ref::kDefaultSplineBasis;
    if (named) {
        const ValueRegs& b = regs(inst.ops[0]);
        if (!b.is_const || !b.const_string) return false;
        std::optional<ref::SplineBasis> known = ref::find_spline_basis(*b.const_string);
        if (!known) return false;
        basis = *known;
    }
    const bool triple = inst.type.kind == Kind::V3;
    rt::SplineKernel kernel = rt::find_spline_kernel(kernel_target_, basis, triple, rt::Precision::Exact);
    const size_t first = named ? 1 : 0;
    if (!kernel || inst.ops.size() < first + (array ? 1 : 2)) return false;
    const int kc = triple ? 3 : 1;
    size_t knots = inst.ops.size() - first - 1;
    const SlotStorage* knot_array = nullptr;
    if (array) {
        const ir::SlotArg& sa = inst.slot_args[0];
        if (inst.ops.size() != first + 1 || sa.pos != first + 1 || sa.slot >= fn_.slots.size()) return false;
        const ir::Type& t = fn_.slots[sa.slot].type;
        if (!t.is_array() || ir::component_count(t.kind) != kc) return false;
        knot_array = &layout_.slots[sa.slot];
        knots = knot_array->elems;
    }
    for (size_t k = first + 1; k < inst.ops.size(); ++k)
        if (ir::component_count(regs(inst.ops[k]).kind) != kc) return false;
    const int32_t lane = layout_.lane_bytes();
    const int32_t in_bytes = int32_t((1 + knots * size_t(kc)) * size_t(lane));
    const int32_t out = (layout_.scratch + in_bytes + 63) & ~63;
    if (uint32_t(out + kc * lane - layout_.scratch) > layout_.scratch_bytes) return false;
    int32_t at = layout_.scratch;
    for (size_t k = first; k < inst.ops.size(); ++k) {
        spill_value(inst.ops[k], regs(inst.ops[k]).type, at);
        at += ir::component_count(regs(inst.ops[k]).kind) * lane;
    }
    if (knot_array)
        for (uint32_t e = 0; e < knot_array->elems; ++e)
            for (int c = 0; c < kc; ++c) {
                ops_.store(at, ops_.load(knot_array->offset + int32_t(e * knot_array->elem_bytes) + c * lane));
                at += lane;
            }
    ops_.call_counted_kernel(kernel, layout_.scratch, out, uint32_t(knots));
    reload_result(inst, out);
    return true;
}

bool Lowering::lower_stage_message(const ir::Inst& inst) {
    const std::optional<ir::ShaderKind> source = message_source(inst.name);
    if (!source || *source == fn_.kind) return false;
    const std::string* name = inst.ops.empty() ? nullptr : regs(inst.ops[0]).const_string;
    const StageMessage* answer = nullptr;
    for (const StageMessage& m : program_.stage_messages)
        if (m.source == *source && name && m.param == *name) answer = &m;
    // A light without an answer asks its caller (light_runtime.h caller_view).
    if (!answer && fn_.kind == ir::ShaderKind::Light) return false;
    ir::SlotId var = ir::kNoSlot;
    for (const ir::SlotArg& a : inst.slot_args)
        if (a.pos == 1 && a.slot < fn_.slots.size()) var = a.slot;
    // builtins_messages.cpp's assignable: the same kind and count, nothing varying into a
    // uniform variable.
    bool found = answer && answer->exists && var != ir::kNoSlot;
    if (found) {
        const ir::Type pt = answer->type, vt = fn_.slots[var].type;
        found = pt.kind == vt.kind && pt.count == vt.count && (vt.varying || !pt.varying);
    }
    if (found) {
        const SlotStorage& to = layout_.slots[var];
        const bool varying = fn_.slots[var].type.varying;
        const int32_t lane = layout_.lane_bytes();
        Mask lanes = inst.mask != ir::kNoValue ? mask(inst.mask) : entry_mask();
        if (answer->constant.is_string) {
            const std::string& text = program_.strings.emplace_back(answer->constant.text);
            ops_.store_ptr(to.offset, ops_.const_ptr(&text));
        }
        for (uint32_t e = 0; e < to.elems && to.comps && fn_.slots[var].type.kind != Kind::Str; ++e)
            for (int c = 0; c < to.comps; ++c) {
                const int32_t at = int32_t(e * to.elem_bytes) + c * lane;
                const size_t k = size_t(e) * size_t(to.comps) + size_t(c);
                Vec v;
                if (answer->is_constant) v = ops_.broadcast(answer->constant.numbers[k]);
                // A uniform parameter's value from lane 0, which every block has live.
                else if (!answer->type.varying) v = ops_.gather(answer->staged + at, ops_.broadcast(0.0f));
                else v = ops_.load(answer->staged + at);
                if (varying) ops_.store_masked(to.offset + at, v, lanes);
                else ops_.store(to.offset + at, v);
            }
    }
    if (inst.has_result()) {
        ValueRegs& result = def(inst);
        result.is_const = true;
        result.constant[0] = found ? 1.0f : 0.0f;
    }
    return true;
}

bool Lowering::lower_known_unit(const ir::Inst& inst) {
    if (unit_light_dir_.empty() || inst.name.rfind("normalize.", 0) != 0 || inst.ops.size() != 1) return false;
    const ValueRegs& v = regs(inst.ops[0]);
    if (v.is_const || v.comps.size() != 3) return false;
    for (size_t c = 0; c < 3; ++c)
        if (v.comps[c].id != light_dir_[c].id) return false;
    set_vecs(inst, unit_light_dir_);
    return true;
}

void Lowering::lower_call(const ir::Inst& inst) {
    if (lower_known_unit(inst) || lower_inline_builtin(inst) || lower_inline_geometry(inst) ||
        lower_inline_color(inst) || lower_stage_message(inst) || lower_kernel_call(inst) ||
        lower_space_transform(inst) || lower_spline_kernel(inst) || lower_filterstep_kernel(inst))
        return;
    const auto& table = interp::builtin_table<float>();
    auto it = table.find(inst.name);
    if (it == table.end()) return fail("no implementation of built-in @" + inst.name);
    CallSite site;
    site.callee = inst.name;
    site.fn = it->second;
    // faceforward(N, I) reads Ng (CallCtx::global); message passing reads a shader of the
    // group, which alone is the shader itself (jit/interp/group_runner.cpp).
    const uint32_t flags = builtin_flags(inst.name).value_or(0);
    site.reads_globals = flags & kReadsGlobals;
    site.reads_shader = flags & kMessage;
    if (auto r = random_sites_.find(&inst); r != random_sites_.end()) site.random_site = r->second;
    // Out arguments (a CallSe) are results too: option() and the other queries are pure.
    site.pure = same_results_for_same_arguments(inst.name) && !(inst.imm & ir::kCallVarying);
    site.texture_lookup = flags & kTexture; // texture, environment, shadow
    site.empty_world_ray = answers_as_empty_world(inst.name);
    if (inst.name.rfind("printf.", 0) == 0) {
        site.uniform_print = true;
        for (ir::ValueId v : inst.ops) site.uniform_print = site.uniform_print && !regs(v).type.varying;
    }
    emit_fallback(inst, std::move(site));
}

void Lowering::spill_value(ir::ValueId v, ir::Type t, int32_t offset) {
    switch (t.kind) {
    case Kind::B: ops_.store_mask(offset, mask(v)); break;
    case Kind::Str: ops_.store_ptr(offset, ptr(v)); break;
    default:
        for (int c = 0; c < ir::component_count(t.kind); ++c)
            ops_.store(offset + c * layout_.lane_bytes(), comp(v, c));
        break;
    }
}

void Lowering::reload_result(const ir::Inst& inst, int32_t offset) {
    ValueRegs& v = def(inst);
    switch (inst.type.kind) {
    case Kind::B: v.mask = ops_.load_mask(offset); break;
    case Kind::Str: v.ptr = ops_.load_ptr(offset); break;
    default:
        for (int c = 0; c < ir::component_count(inst.type.kind); ++c)
            v.comps.push_back(ops_.load(offset + c * layout_.lane_bytes()));
        break;
    }
}

int32_t Lowering::emit_synthetic(CallSite site, const std::vector<SyntheticArg>& args, ir::Kind result, Mask lanes) {
    int32_t at = layout_.scratch;
    for (const SyntheticArg& a : args) {
        CallArgument arg;
        arg.type = ir::varying(a.kind);
        arg.offset = at;
        for (const Vec& v : a.comps) {
            ops_.store(at, v);
            at += layout_.lane_bytes();
        }
        site.args.push_back(arg);
    }
    site.mask_offset = at;
    ops_.store_mask(at, lanes);
    site.result = ir::varying(result);
    site.result_offset = at + layout_.lane_bytes();
    program_.sites.push_back(std::move(site));
    ops_.call_helper(&call_fallback, uint32_t(program_.sites.size() - 1));
    return program_.sites.back().result_offset;
}

void Lowering::emit_fallback(const ir::Inst& inst, CallSite site) {
    std::vector<ir::Type> types;
    for (ir::ValueId v : inst.ops) types.push_back(regs(v).type);
    const size_t nargs = inst.ops.size() + inst.slot_args.size();
    site.args.assign(nargs, CallArgument());
    std::vector<bool> taken(nargs, false);
    for (const ir::SlotArg& sa : inst.slot_args) {
        if (sa.pos >= nargs || sa.slot >= fn_.slots.size()) return fail("bad slot argument of @" + inst.name);
        site.args[sa.pos].is_slot = true;
        site.args[sa.pos].out = sa.out;
        site.args[sa.pos].slot = sa.slot;
        taken[sa.pos] = true;
    }
    int32_t at = layout_.scratch;
    size_t next = 0;
    for (size_t k = 0; k < inst.ops.size(); ++k) {
        while (next < nargs && taken[next]) ++next;
        if (next >= nargs) return fail("too many arguments of @" + inst.name);
        CallArgument& a = site.args[next++];
        a.type = types[k];
        a.offset = at;
        spill_value(inst.ops[k], a.type, at);
        at += std::max(1, ir::component_count(a.type.kind)) * layout_.lane_bytes();
    }
    site.mask_offset = at;
    ops_.store_mask(at, inst.mask != ir::kNoValue ? mask(inst.mask) : entry_mask());
    at += layout_.lane_bytes();
    site.result = inst.type;
    site.result_offset = at;
    at += std::max(1, ir::component_count(inst.type.kind)) * layout_.lane_bytes();
    if (uint32_t(at - layout_.scratch) > layout_.scratch_bytes) return fail("call scratch too small for @" + inst.name);
    program_.sites.push_back(std::move(site));
    ops_.call_helper(&call_fallback, uint32_t(program_.sites.size() - 1));
    if (inst.has_result()) reload_result(inst, program_.sites.back().result_offset);
}

} // namespace sljit::jit
