// Lighting regions: an illuminance loop runs its body once per light of the group, and a
// light's illuminate/solar computes L and runs its body on the lanes it lights.
#include "jit/interp/executor.h"

#include "jit/interp/light_geometry.h"

#include <algorithm>

namespace sljit::interp {

using ir::Inst;
using ir::Kind;
using ir::Opcode;

template <typename T> void Executor<T>::exec_lighting(const Inst& inst) {
    if (masked_off(inst)) return;
    if (inst.op == Opcode::Illuminance) exec_illuminance(inst);
    else exec_emission(inst);
}

// illuminance([category,] position [, axis, angle]): the group runs (or finds cached) its
// lights at the position on the lanes entering the loop; each light's body runs on the lanes
// it lit whose L lies in the loop's cone, with L, Cl and Ol set there. Without a group
// there are no lights, and the body runs zero times.
template <typename T> void Executor<T>::exec_illuminance(const Inst& inst) {
    if (!group) return;
    const size_t n_ops = inst.ops.size();
    const bool has_category = n_ops == 2 || n_ops == 4;
    size_t k = 0;
    const std::string category = has_category ? val(inst.ops[k++]).str() : std::string();
    const Value<T>& position = val(inst.ops[k++]);
    const Value<T>* axis = n_ops > k ? &val(inst.ops[k]) : nullptr;
    const Value<T>* angle = n_ops > k + 1 ? &val(inst.ops[k + 1]) : nullptr;

    LaneMask entering = run_mask(inst);
    std::vector<uint8_t> region = entering ? *entering : std::vector<uint8_t>(lanes_, 1);
    if (std::none_of(region.begin(), region.end(), [](uint8_t on) { return on != 0; })) return;
    const std::vector<const LightSample<T>*> samples = group->lights(view(), position, category, region);

    auto varying_v3 = [&](const char* name) -> Value<T>* {
        ir::SlotId id = fn_.find_slot(name);
        if (id == ir::kNoSlot || slots[id].kind != Kind::V3 || !slots[id].varying) return nullptr;
        return &slots[id];
    };
    Value<T>* L = varying_v3("L");
    Value<T>* Cl = varying_v3("Cl");
    Value<T>* Ol = varying_v3("Ol");

    std::vector<uint8_t> saved_mask = std::move(light_mask_);
    const LightSample<T>* saved_light = current_light_;
    for (const LightSample<T>* s : samples) {
        std::vector<uint8_t> on(lanes_, 0);
        bool any = false;
        for (uint32_t i = 0; i < lanes_; ++i) {
            if (!region[i] || !s->lit[i]) continue;
            on[i] = !axis || in_cone(s->L.v3(i), axis->v3(i), angle->get(0, i));
            any = any || on[i];
        }
        if (!any) continue;
        for (uint32_t i = 0; i < lanes_; ++i) {
            if (!on[i]) continue;
            if (L) L->set3(i, s->L.v3(i));
            if (Cl) Cl->set3(i, s->Cl.v3(i));
            if (Ol) Ol->set3(i, s->Ol.v3(i));
        }
        light_mask_ = std::move(on);
        current_light_ = s;
        exec(inst.regions[0]); // no escape leaves a lighting body after the mask pass
    }
    light_mask_ = std::move(saved_mask);
    current_light_ = saved_light;
}

// illuminate(from [, axis, angle]): L = Ps - from; the lanes outside the cone are not lit.
// solar(axis, angle) and solar(): L from solar_direction / -R; every lane is lit. L is kept
// in light_dir (the group reads it) and stored to the shader's L on the entering lanes.
template <typename T> void Executor<T>::exec_emission(const Inst& inst) {
    LaneMask region = run_mask(inst);
    std::vector<uint8_t> lit_here(lanes_, 0);
    Value<T> l_values;
    l_values.init(Kind::V3, true, lanes_);
    for (uint32_t i = 0; i < lanes_; ++i) {
        if (region && !(*region)[i]) continue;
        ref::Vec3<T> l;
        bool inside = true;
        if (inst.op == Opcode::Illuminate) {
            l = surface_point.v3(i) - val(inst.ops[0]).v3(i);
            if (inst.ops.size() == 3)
                inside = in_cone(l, val(inst.ops[1]).v3(i), val(inst.ops[2]).get(0, i));
        } else if (inst.ops.size() == 2) {
            l = solar_direction(reflection.v3(i), val(inst.ops[0]).v3(i), val(inst.ops[1]).get(0, i));
        } else {
            l = -reflection.v3(i); // solar(): exactly -R
        }
        l_values.set3(i, l);
        lit_here[i] = inside;
        if (inside) {
            light_dir.set3(i, l);
            lit[i] = 1;
        }
    }
    ir::SlotId ls = fn_.find_slot("L");
    if (ls != ir::kNoSlot && slots[ls].kind == Kind::V3 && slots[ls].varying)
        for (uint32_t i = 0; i < lanes_; ++i)
            if (!region || (*region)[i]) slots[ls].set3(i, l_values.v3(i));
    std::vector<uint8_t> saved = std::move(light_mask_);
    light_mask_ = std::move(lit_here);
    exec(inst.regions[0]);
    light_mask_ = std::move(saved);
}

// executor.cpp instantiates the class; these members are defined here.
template void Executor<float>::exec_lighting(const Inst&);
template void Executor<float>::exec_illuminance(const Inst&);
template void Executor<float>::exec_emission(const Inst&);
template void Executor<double>::exec_lighting(const Inst&);
template void Executor<double>::exec_illuminance(const Inst&);
template void Executor<double>::exec_emission(const Inst&);

} // namespace sljit::interp
