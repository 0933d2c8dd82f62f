// A group's lights in the surface's code, as jit/interp/executor_lighting.cpp, light_set.cpp
// and builtins_messages.cpp run them. The lights are known when the surface compiles, so an
// illuminance runs each light's own code inline (LightFrameOps: its frame nested in the
// surface's), unless the light's last run covered these lanes at this position; then the
// loop's body is lowered once per light, on the lanes the light lit inside the loop's cone,
// so lightsource() there reads that light's frame directly. ambient() sums the ambient
// lights the same way.
#include "jit/common/lowering.h"

#include "jit/common/builtin_flags.h"
#include "jit/common/group_layout.h"
#include "jit/common/inline_trig.h"
#include "jit/common/light_geometry_ops.h"
#include "jit/common/light_ops.h"
#include "jit/common/light_runtime.h"
#include "jit/common/synthetic_builtins.h"
#include "jit/interp/light_geometry.h"

#include "frontend/passes/util.h"
#include "shadeops/builtins.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>

namespace sljit::jit {

using ir::Kind;

namespace {

// interp::varying_v3 of executor_lighting.cpp: where illuminance puts L, Cl and Ol.
const SlotStorage* varying_v3(const ir::Function& fn, const FrameLayout& layout, const char* name) {
    const ir::SlotId id = fn.find_slot(name);
    if (id == ir::kNoSlot || fn.slots[id].type != ir::varying(Kind::V3)) return nullptr;
    return &layout.slots[id];
}

// The light's global v3 `name` (light_set.cpp global_v3): its slot, else none (zero).
const SlotStorage* light_v3(const LightProgram& lp, const char* name) {
    const ir::SlotId id = lp.program.fn.find_slot(name);
    if (id == ir::kNoSlot || lp.program.fn.slots[id].kind != ir::SlotKind::Global ||
        lp.program.fn.slots[id].type.kind != Kind::V3 || lp.program.fn.slots[id].type.is_array())
        return nullptr;
    return &lp.program.layout.slots[id];
}

// Whether fn writes one of the slots `names`.
bool stores_any(const ir::Function& fn, std::initializer_list<const char*> names) {
    for (const char* name : names) {
        const ir::SlotId id = fn.find_slot(name);
        if (id != ir::kNoSlot && passes::writes_slot(fn, id)) return true;
    }
    return false;
}

// R of the caller's I, N and Ng as they are now (N stands in for a missing Ng), as
// interp::GroupRunner::light_inputs computes it; 0 without I or N.
std::vector<Vec> caller_reflection(VectorOps& ops, const ShaderProgram& p, int32_t lane) {
    const CallerGlobal &gi = p.caller_I, &gn = p.caller_N, &gng = p.caller_Ng;
    if (gi.offset < 0 || gn.offset < 0) return std::vector<Vec>(3, ops.broadcast(0.0f));
    auto load_v3 = [&](const CallerGlobal& g) {
        std::vector<Vec> v;
        for (int c = 0; c < 3; ++c) v.push_back(ops.load(g.offset + c * lane));
        return v;
    };
    const std::vector<Vec> I = load_v3(gi), N = load_v3(gn);
    std::vector<Vec> Ng = gng.offset >= 0 ? load_v3(gng) : N;
    if (gng.offset >= 0 && gng.present >= 0) {
        Mask has_ng = ops.load_mask(gng.present);
        for (size_t c = 0; c < 3; ++c) Ng[c] = ops.select(has_ng, Ng[c], N[c]);
    }
    std::vector<Vec> r = LightGeometryOps(ops).reflection_direction(I, N, Ng);
    Mask known = ops.mask_const(true);
    for (const CallerGlobal* g : {&gi, &gn})
        if (g->present >= 0) known = ops.mask_binary(MaskOp::And, known, ops.load_mask(g->present));
    if (gi.present >= 0 || gn.present >= 0)
        for (Vec& c : r) c = ops.select(known, c, ops.broadcast(0.0f));
    return r;
}

// Whether illuminance bodies may read L, Cl and Ol where each light left them instead of
// copies in the surface's slots (lower_light_value_load): the surface reads them only in
// bodies and never stores or passes them, each light runs once per block, and no message
// passing (the surface's or a light's) reads the surface's frame.
bool light_values_in_place(const ir::Function& fn, const ShaderProgram& p, bool read_in_bodies_only) {
    if (!read_in_bodies_only || lights_may_rerun(fn)) return false;
    std::vector<ir::SlotId> slots;
    for (const char* name : {"L", "Cl", "Ol"})
        if (ir::SlotId id = fn.find_slot(name); id != ir::kNoSlot) slots.push_back(id);
    bool in_place = true;
    auto check = [&](const ir::Inst& i) {
        if ((i.op == ir::Opcode::Store || i.op == ir::Opcode::StoreElem) &&
            std::find(slots.begin(), slots.end(), i.slot) != slots.end())
            in_place = false;
        for (const ir::SlotArg& a : i.slot_args)
            if (std::find(slots.begin(), slots.end(), a.slot) != slots.end()) in_place = false;
        if (ir::is_call(i.op) && i.name.rfind("lightsource.", 0) != 0 &&
            (builtin_flags(i.name).value_or(0) & kMessage))
            in_place = false;
    };
    ir::walk(fn, check);
    for (const LightProgram& lp : p.lights) ir::walk(lp.program.fn, check);
    return in_place;
}

} // namespace

// A load of L, Cl or Ol in an illuminance body whose light's values are read in place: L
// is the light's (light_dir_), Cl and Ol its slots after its run (zero without them).
bool Lowering::lower_light_value_load(const ir::Inst& inst) {
    if (!light_values_in_place_ || current_light_ < 0 || fn_.slots[inst.slot].type != ir::varying(Kind::V3))
        return false;
    const std::string& name = fn_.slots[inst.slot].name;
    if (name == "L") {
        set_vecs(inst, light_dir_);
        return true;
    }
    if (name != "Cl" && name != "Ol") return false;
    const LightProgram& lp = program_.lights[size_t(current_light_)];
    const SlotStorage* from = light_v3(lp, name.c_str());
    std::vector<Vec> v;
    for (int c = 0; c < 3; ++c)
        v.push_back(from ? ops_.load(lp.base + from->offset + c * layout_.lane_bytes()) : ops_.broadcast(0.0f));
    set_vecs(inst, std::move(v));
    return true;
}

bool Lowering::light_values_read_in_bodies_only(const ir::Function& fn) { return light_values_only_in_bodies(fn); }

// The cache key's R: per illuminance when a light uses R and the surface's code stores I,
// N or Ng; else none, since R is then the same at every loop of a block, and a solar light
// computes it when it runs.
std::vector<Vec> Lowering::reflection_for_lights() {
    bool solar = false;
    for (const LightProgram& lp : program_.lights) solar = solar || lp.uses_solar;
    if (!solar || !stores_any(fn_, {"I", "N", "Ng"})) return {};
    return caller_reflection(ops_, program_, layout_.lane_bytes());
}

std::vector<Vec> Lowering::solar_light_direction(const std::vector<Vec>& reflection, ir::ValueId axis,
                                                 ir::ValueId angle, Mask lanes) {
    std::vector<Vec> a;
    for (int c = 0; c < 3; ++c) a.push_back(comp(axis, c));
    if (regs(angle).is_const) return LightGeometryOps(ops_).solar_direction(reflection, a, regs(angle).constant[0]);
    CallSite site;
    site.callee = "$solar_direction";
    site.fn = solar_builtin();
    const int32_t at = emit_synthetic(std::move(site), {{Kind::V3, reflection}, {Kind::V3, a}, {Kind::F32, {comp(angle, 0)}}},
                                      Kind::V3, lanes);
    std::vector<Vec> l;
    for (int c = 0; c < 3; ++c) l.push_back(ops_.load(at + c * layout_.lane_bytes()));
    return l;
}

Vec Lowering::cone_cosine(ir::ValueId angle) {
    // interp::in_cone's cosine: at compile time when the angle is a constant, else inline.
    if (regs(angle).is_const) return ops_.broadcast(interp::cone_cosine(regs(angle).constant[0]));
    return inline_cos(ops_, layout_.scratch, comp(angle, 0));
}

Mask Lowering::in_light_cone(const std::vector<Vec>& dir, ir::ValueId axis, ir::ValueId angle) {
    std::vector<Vec> a;
    for (int c = 0; c < 3; ++c) a.push_back(comp(axis, c));
    LightGeometryOps m(ops_);
    return m.in_cone(dir, m.normalize(a), cone_cosine(angle));
}

Mask Lowering::check_category(Ptr selector, uint32_t light, const std::string* known) {
    CategoryCheck check;
    check.selector = layout_.scratch;
    check.light = light;
    check.known = known;
    check.result = layout_.scratch + 64;
    ops_.store_ptr(check.selector, selector);
    program_.category_checks.push_back(check);
    ops_.call_helper(&category_check, uint32_t(program_.category_checks.size() - 1));
    return ops_.load_mask(check.result);
}

// A fresh run of light `l` on `region` (light_set.cpp shade) unless its last run covers
// those lanes at the same position (and R, when it is part of the key: reflection_for_lights);
// no cache when the code runs each light at most once per block. The light's code runs on a
// live region only (ShaderProgram::entry_lanes_live): `region_live` when the caller tested it.
void Lowering::run_light(uint32_t l, const std::vector<Vec>& position, const std::vector<Vec>& reflection,
                         Mask region, bool region_live) {
    LightProgram& lp = program_.lights[l];
    const FrameLayout& ll = lp.program.layout;
    const int32_t lane = layout_.lane_bytes();
    const bool cached = lights_may_rerun(fn_);
    // No test, and no join after the light (a join ends the emitter's value numbering), when
    // the caller tested the region and there is no cache.
    const bool test = cached || !region_live;
    Label done;
    if (test) done = ops_.new_label();
    if (!cached) {
        if (test) ops_.branch_if_none(region, done);
    } else {
        Mask covered = ops_.load_mask(lp.cache_lanes);
        for (int c = 0; c < 3; ++c)
            covered = ops_.mask_binary(
                MaskOp::And, covered, ops_.compare(CmpOp::Eq, ops_.load(lp.cache_position + c * lane), position[size_t(c)]));
        for (size_t c = 0; c < reflection.size(); ++c)
            covered = ops_.mask_binary(
                MaskOp::And, covered,
                ops_.compare(CmpOp::Eq, ops_.load(lp.cache_reflection + int32_t(c) * lane), reflection[c]));
        ops_.branch_if_none(ops_.mask_binary(MaskOp::AndNot, region, covered), done);

        ops_.store_mask(lp.cache_lanes, region);
        for (int c = 0; c < 3; ++c) ops_.store(lp.cache_position + c * lane, position[size_t(c)]);
        for (size_t c = 0; c < reflection.size(); ++c)
            ops_.store(lp.cache_reflection + int32_t(c) * lane, reflection[c]);
    }

    // A fresh executor's state: every non-parameter slot zero (its bytes, not the alignment
    // after it, which nothing reads), nothing lit, the region live. light_dir is read on lit
    // lanes only (lower_illuminance), so it keeps what it had.
    const int32_t base = lp.base;
    Vec zero = ops_.broadcast(0.0f);
    for (const SlotStorage& s : ll.slots)
        if (s.offset >= int32_t(ll.params_end))
            for (int32_t at = 0; at < int32_t(s.bytes); at += lane) ops_.store(base + s.offset + at, zero);
    ops_.store_mask(base + ll.lit, ops_.mask_const(false));
    for (int c = 0; c < 3; ++c) ops_.store(base + ll.surface_point + c * lane, position[size_t(c)]);
    if (lp.uses_solar) {
        const std::vector<Vec> r = reflection.empty() ? caller_reflection(ops_, program_, lane) : reflection;
        for (int c = 0; c < 3; ++c) ops_.store(base + ll.reflection + c * lane, r[size_t(c)]);
    }
    ops_.store_mask(base + ll.entry_mask, region);
    for (const LightGlobal& g : lp.globals) {
        const SlotStorage& to = ll.slots[g.slot];
        for (int c = 0; c < to.comps; ++c) {
            Vec v;
            switch (g.source) {
            case LightGlobal::Source::Position:
                if (to.comps != 3) continue;
                v = position[size_t(c)];
                break;
            case LightGlobal::Source::CallerSlot:
                v = ops_.load(g.from + c * lane);
                if (g.present >= 0) v = ops_.select(ops_.load_mask(g.present), v, zero);
                break;
            case LightGlobal::Source::Staged: v = ops_.load(g.from + c * lane); break;
            case LightGlobal::Source::Zero: continue;
            }
            ops_.store(base + to.offset + c * lane, v);
        }
    }

    LightFrameOps light_ops(ops_, program_, l);
    Lowering light(lp.program, light_ops, kernel_target_, approximate_math_);
    if (lp.random_sites) light_ops.call_helper(&reset_light_random, 0);
    if (!lp.program.init_once) light.lower_init(); // else once per batch (batch_runner.cpp)
    light.lower_body();
    for (const std::string& e : light.errors()) fail(e);
    if (test) ops_.bind(done);
}

// illuminance([category,] position [, axis, angle]) (executor_lighting.cpp): for each light
// of the group that can match the category, in the group's order, the body runs on the lanes
// of the region that the light lit and whose L lies in the cone, with L, Cl and Ol set there.
void Lowering::lower_illuminance(const ir::Inst& inst) {
    if (program_.lights.empty()) return; // alone: no lights, the body runs zero times
    const size_t n = inst.ops.size();
    const bool has_category = n == 2 || n == 4;
    size_t k = 0;
    const ir::ValueId category = has_category ? inst.ops[k++] : ir::kNoValue;
    const ir::ValueId position = inst.ops[k++];
    const bool cone = n > k + 1;
    const int32_t lane = layout_.lane_bytes();

    Label done = ops_.new_label();
    Mask region = inst.mask != ir::kNoValue ? mask(inst.mask) : entry_mask();
    ops_.branch_if_none(region, done);
    std::vector<Vec> p;
    for (int c = 0; c < 3; ++c) p.push_back(comp(position, c));
    const std::vector<Vec> r = reflection_for_lights();

    // A constant selector decides each light with a known category now.
    const std::string* selector = nullptr;
    if (has_category && regs(category).is_const) selector = regs(category).const_string;
    const bool runtime_selector = has_category && !selector;

    // The cone's unit axis and the cosine of its angle, once for every light.
    LightGeometryOps m(ops_);
    std::vector<Vec> unit_axis;
    Vec cos_angle;
    if (cone) {
        for (int c = 0; c < 3; ++c) unit_axis.push_back(comp(inst.ops[k], c));
        unit_axis = m.normalize(unit_axis);
        cos_angle = cone_cosine(inst.ops[k + 1]);
    }

    // Read in place, L, Cl and Ol need no copies.
    const bool in_place = light_values_in_place(fn_, program_, light_values_local_);
    const SlotStorage* to_l = in_place ? nullptr : varying_v3(fn_, layout_, "L");
    const SlotStorage* to_cl = in_place ? nullptr : varying_v3(fn_, layout_, "Cl");
    const SlotStorage* to_ol = in_place ? nullptr : varying_v3(fn_, layout_, "Ol");
    for (uint32_t l = 0; l < program_.lights.size(); ++l) {
        const LightProgram& lp = program_.lights[l];
        if (lp.ambient) continue;
        if (has_category && !runtime_selector && lp.category && !category_matches(*selector, *lp.category)) continue;
        Label next = ops_.new_label();
        if (runtime_selector && lp.category)
            ops_.branch_if_none(check_category(ptr(category), l, &*lp.category), next);
        run_light(l, p, r, region, true);

        const FrameLayout& ll = lp.program.layout;
        Mask on = ops_.mask_binary(MaskOp::And, ops_.load_mask(lp.base + ll.lit), region);
        if (has_category && !lp.category) // computed: known after the run
            on = ops_.mask_binary(MaskOp::And, on,
                                  check_category(runtime_selector ? ptr(category) : ops_.const_ptr(selector), l, nullptr));
        std::vector<Vec> L;
        for (int c = 0; c < 3; ++c) L.push_back(ops_.unary(UnaryOp::Neg, ops_.load(lp.base + ll.light_dir + c * lane)));
        std::vector<Vec> unit_l;
        if (cone) {
            unit_l = m.normalize(L);
            on = ops_.mask_binary(MaskOp::And, on, m.unit_in_cone(unit_l, unit_axis, cos_angle));
        }
        ops_.branch_if_none(on, next);

        const SlotStorage* cl = light_v3(lp, "Cl");
        const SlotStorage* ol = light_v3(lp, "Ol");
        for (int c = 0; c < 3; ++c) {
            auto light_comp = [&](const SlotStorage* s) {
                return s ? ops_.load(lp.base + s->offset + c * lane) : ops_.broadcast(0.0f);
            };
            auto put = [&](const SlotStorage* to, Vec v) {
                if (!to) return;
                if (light_values_local_) ops_.store(to->offset + c * lane, v);
                else ops_.store_masked(to->offset + c * lane, v, on);
            };
            put(to_l, L[size_t(c)]);
            put(to_cl, light_comp(cl));
            put(to_ol, light_comp(ol));
        }
        const Mask saved_mask = light_mask_;
        const int saved_light = current_light_;
        std::vector<Vec> saved_dir = std::move(light_dir_), saved_unit = std::move(unit_light_dir_);
        light_mask_ = on;
        current_light_ = int(l);
        light_dir_ = L;
        unit_light_dir_ = std::move(unit_l);
        light_values_in_place_ = in_place;
        lower_region(inst.regions[0]);
        light_values_in_place_ = false;
        light_mask_ = saved_mask;
        current_light_ = saved_light;
        light_dir_ = std::move(saved_dir);
        unit_light_dir_ = std::move(saved_unit);
        ops_.bind(next);
    }
    ops_.bind(done);
}

bool Lowering::lower_group_call(const ir::Inst& inst) {
    if (inst.name == "lightsource.f.sa" && current_light_ >= 0) {
        lower_lightsource(inst);
        return true;
    }
    if (inst.name == "__ambientlights.c." && !program_.lights.empty()) {
        lower_ambient(inst);
        return true;
    }
    return false;
}

// lightsource(name, var) in the body for the current light (builtins_messages.cpp): the
// light's parameter `name` after its run, copied into var on the call's lanes when its kind
// and count fit (and a varying one does not go into a uniform var); the result says whether.
void Lowering::lower_lightsource(const ir::Inst& inst) {
    const LightProgram& lp = program_.lights[size_t(current_light_)];
    const ValueRegs& name = regs(inst.ops[0]);
    if (!name.is_const || !name.const_string)
        return fail("lightsource() with a parameter name computed at run time (the JIT needs a constant name)");
    ir::SlotId var = ir::kNoSlot;
    for (const ir::SlotArg& a : inst.slot_args)
        if (a.pos == 1 && a.slot < fn_.slots.size()) var = a.slot;
    const ir::SlotId param = lp.program.fn.find_slot(*name.const_string);
    bool found = var != ir::kNoSlot && param != ir::kNoSlot && lp.program.fn.slots[param].kind == ir::SlotKind::Param;
    if (found) {
        const ir::Type pt = lp.program.fn.slots[param].type, vt = fn_.slots[var].type;
        found = pt.kind == vt.kind && pt.count == vt.count && (vt.varying || !pt.varying);
    }
    if (found) {
        const SlotStorage& from = lp.program.layout.slots[param];
        const SlotStorage& to = layout_.slots[var];
        const bool varying = fn_.slots[var].type.varying;
        Mask lanes = inst.mask != ir::kNoValue ? mask(inst.mask) : entry_mask();
        for (uint32_t e = 0; e < to.elems; ++e) {
            if (fn_.slots[var].type.kind == Kind::Str) {
                ops_.store_ptr(to.offset + int32_t(e) * 8, ops_.load_ptr(lp.base + from.offset + int32_t(e) * 8));
                continue;
            }
            for (int c = 0; c < to.comps; ++c) {
                const int32_t at = int32_t(e * to.elem_bytes) + c * layout_.lane_bytes();
                Vec v = ops_.load(lp.base + from.offset + at);
                if (varying) ops_.store_masked(to.offset + at, v, lanes);
                else ops_.store(to.offset + at, v);
            }
        }
    }
    ValueRegs& result = def(inst);
    result.is_const = true;
    result.constant[0] = found ? 1.0f : 0.0f;
}

// ambient() (group_runner.cpp): Σ Cl of the ambient lights at the caller's P, on the call's
// lanes, in the group's order; 0 elsewhere.
void Lowering::lower_ambient(const ir::Inst& inst) {
    const int32_t lane = layout_.lane_bytes();
    Vec zero = ops_.broadcast(0.0f);
    std::vector<Vec> sum(3, zero);
    const CallerGlobal& at = program_.caller_P; // offset -1 without ambient lights
    if (at.offset >= 0) {
        Mask region = inst.mask != ir::kNoValue ? mask(inst.mask) : entry_mask();
        if (at.present >= 0) region = ops_.mask_binary(MaskOp::And, region, ops_.load_mask(at.present));
        std::vector<Vec> p;
        for (int c = 0; c < 3; ++c) p.push_back(ops_.load(at.offset + c * lane));
        const std::vector<Vec> r = reflection_for_lights();
        for (uint32_t l = 0; l < program_.lights.size(); ++l) {
            const LightProgram& lp = program_.lights[l];
            if (!lp.ambient) continue;
            run_light(l, p, r, region, false);
            if (const SlotStorage* cl = light_v3(lp, "Cl"))
                for (int c = 0; c < 3; ++c)
                    sum[size_t(c)] = ops_.binary(BinaryOp::Add, sum[size_t(c)], ops_.load(lp.base + cl->offset + c * lane));
        }
        for (int c = 0; c < 3; ++c) sum[size_t(c)] = ops_.select(region, sum[size_t(c)], zero);
    }
    set_vecs(inst, std::move(sum));
}

} // namespace sljit::jit
