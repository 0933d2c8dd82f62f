// Running the group's lights for illuminance and ambient(), with a per-position cache.
#include "jit/interp/light_set.h"

#include "jit/interp/shader_io.h"

namespace sljit::interp {

using ir::Kind;

namespace {

template <typename T> Value<T> varying_copy(const Value<T>& v, uint32_t lanes) {
    Value<T> out;
    out.init(v.kind, true, lanes);
    for (int c = 0; c < v.comps(); ++c)
        for (uint32_t i = 0; i < lanes; ++i) out.at(c, i) = v.get(c, i);
    return out;
}

// The shader's varying-or-uniform v3 global `name` as a varying value; zero when absent.
template <typename T> Value<T> global_v3(const Executor<T>& ex, const char* name) {
    const Value<T>* slot = ex.view().slot(name, ir::SlotKind::Global);
    if (slot && slot->kind == Kind::V3) return varying_copy(*slot, ex.lanes());
    Value<T> zero;
    zero.init(Kind::V3, true, ex.lanes());
    return zero;
}

} // namespace

template <typename T> void LightSet<T>::add(const ir::Function& fn, const ParamMap& params) {
    Light light;
    light.fn = &fn;
    light.params = &params;
    light.ambient = is_ambient_light(fn);
    light.category = static_light_category(fn, params);
    lights_.push_back(std::move(light));
}

template <typename T>
bool LightSet<T>::covers(const Light& light, const LightInputs<T>& in,
                         const std::vector<uint8_t>& region) const {
    if (!light.ex) return false;
    for (size_t i = 0; i < region.size(); ++i) {
        if (!region[i]) continue;
        const uint32_t lane = uint32_t(i);
        if (!light.lanes[i] || !(light.position.v3(lane) == in.position->v3(lane)) ||
            !(light.reflection.v3(lane) == in.reflection->v3(lane)))
            return false;
    }
    return true;
}

// A fresh run of the light: its globals from the inputs, its parameters bound (defaults,
// then the instance's overrides), the body on the lanes of the region.
template <typename T>
const LightSample<T>& LightSet<T>::shade(Light& light, const LightInputs<T>& in,
                                         const std::vector<uint8_t>& region) {
    const uint32_t lanes = uint32_t(region.size());
    auto ex = std::make_unique<Executor<T>>(*light.fn, lanes, options_);
    ex->group = &group_;
    ex->set_entry(region);
    std::vector<std::string> errors;
    try {
        load_globals(*ex, in.globals(), errors);
        ex->surface_point = varying_copy(*in.position, lanes);
        ex->reflection = varying_copy(*in.reflection, lanes);
        bind_params(*ex, *light.params, errors);
        if (!errors.empty()) throw ExecError(errors.front());
        ex->run_body();
    } catch (const ExecError& e) {
        throw ExecError("light @" + light.fn->name + ": " + e.what());
    }
    warnings.insert(warnings.end(), ex->warnings.begin(), ex->warnings.end());

    LightSample<T>& s = light.sample;
    s.L.init(Kind::V3, true, lanes);
    for (uint32_t i = 0; i < lanes; ++i)
        if (ex->lit[i]) s.L.set3(i, -ex->light_dir.v3(i)); // the surface's L points at the light
    s.Cl = global_v3(*ex, "Cl");
    s.Ol = global_v3(*ex, "Ol");
    s.lit = ex->lit;
    s.params = ex->view();
    if (!light.category) {
        const Value<T>* c = ex->view().slot("__category", ir::SlotKind::Param);
        light.category = c && c->kind == Kind::Str ? c->str() : std::string();
    }
    light.lanes = region;
    light.position = varying_copy(*in.position, lanes);
    light.reflection = varying_copy(*in.reflection, lanes);
    light.ex = std::move(ex);
    return s;
}

template <typename T>
std::vector<const LightSample<T>*> LightSet<T>::visit(const LightInputs<T>& in,
                                                      const std::string& category,
                                                      const std::vector<uint8_t>& region) {
    std::vector<const LightSample<T>*> out;
    for (Light& light : lights_) {
        if (light.ambient) continue;
        if (light.category && !category_matches(category, *light.category)) continue;
        const LightSample<T>& s = covers(light, in, region) ? light.sample : shade(light, in, region);
        // A computed __category is known only now.
        if (category_matches(category, *light.category)) out.push_back(&s);
    }
    return out;
}

template <typename T>
void LightSet<T>::add_ambient(const LightInputs<T>& in, const std::vector<uint8_t>& region,
                              Value<T>& out) {
    for (Light& light : lights_) {
        if (!light.ambient) continue;
        const LightSample<T>& s = covers(light, in, region) ? light.sample : shade(light, in, region);
        for (uint32_t i = 0; i < out.width; ++i)
            if (region[i]) out.set3(i, out.v3(i) + s.Cl.v3(i));
    }
}

template class LightSet<float>;
template class LightSet<double>;

} // namespace sljit::interp
