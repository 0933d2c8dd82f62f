// The group run: checks, parameter binding, the stages in order with the batch carrying
// globals between them, and the light inputs an illuminance loop hands to the lights.
#include "jit/interp/group_runner.h"

#include "jit/interp/light_geometry.h"
#include "jit/interp/print_order.h"
#include "jit/interp/shader_io.h"

#include <set>

namespace sljit::interp {

using ir::Kind;

namespace {

// Variables a light never takes from the batch: its own outputs, the position it is given,
// and the surface's results.
bool light_sets_itself(const std::string& name) {
    return name == "L" || name == "Cl" || name == "Ol" || name == "Ps" || name == "P" ||
           name == "Ci" || name == "Oi";
}

template <typename T> void put_v3(BasicBatch<T>& batch, const char* name, const Value<T>& v) {
    auto& var = batch.add(name, 3);
    for (int c = 0; c < 3; ++c)
        for (size_t i = 0; i < batch.count(); ++i) var.at(c, i) = v.get(c, uint32_t(i));
}

} // namespace

template <typename T> void GroupRunner<T>::add_stage(const ir::Function& fn, const ParamMap& params) {
    stages_.push_back({&fn, &params, nullptr});
}

template <typename T> void GroupRunner<T>::add_light(const ir::Function& fn, const ParamMap& params) {
    light_list_.push_back({&fn, &params});
    lights_.add(fn, params);
}

template <typename T> bool GroupRunner<T>::bind(Stage& stage, std::vector<std::string>& errors) {
    const uint32_t n = uint32_t(batch_.count());
    stage.ex = std::make_unique<Executor<T>>(*stage.fn, n, options_);
    stage.ex->group = this;
    load_globals(*stage.ex, batch_, errors);
    if (!errors.empty()) return false;
    bind_params(*stage.ex, *stage.params, errors);
    return errors.empty();
}

template <typename T> std::vector<std::string> GroupRunner<T>::run() {
    std::vector<std::string> errors;
    const uint32_t n = uint32_t(batch_.count());
    for (const Stage& s : stages_) {
        auto e = check_shader(*s.fn, *s.params, n);
        errors.insert(errors.end(), e.begin(), e.end());
    }
    for (const Light& l : light_list_) {
        auto e = check_shader(*l.fn, *l.params, n);
        errors.insert(errors.end(), e.begin(), e.end());
    }
    if (!errors.empty()) return errors;

    // Each stage's printf texts point by point. Initializers run while the stages are bound,
    // before the first runs, so theirs go with the first stage's (for one shader that is
    // what a JIT gives, which runs them in each block before the body).
    PrintOrder prints(options_);
    const Stage* running = nullptr;
    try {
        for (Stage& s : stages_) {
            running = &s;
            if (!bind(s, errors)) return errors;
        }
        for (size_t k = 0; k < stages_.size(); ++k) {
            Stage& s = stages_[k];
            running = &s;
            // Globals as the stages before left them (the displaced P, the surface's Ci).
            if (k > 0) load_globals(*s.ex, batch_, errors);
            if (!errors.empty()) return errors;
            if (s.fn->kind == ir::ShaderKind::Light) light_inputs_from_batch(*s.ex, batch_);
            s.ex->run_body();
            write_back(*s.ex, batch_);
            prints.flush();
        }
    } catch (const ExecError& e) {
        errors.push_back("@" + running->fn->name + ": " + e.what());
        return errors;
    }
    if (options_.warnings) {
        // Each message once: a light runs once per illuminance position and would repeat its
        // warnings (an unknown space in a parameter default) every time.
        std::set<std::string> seen;
        auto report = [&](const std::vector<std::string>& warnings) {
            for (const std::string& w : warnings)
                if (seen.insert(w).second) options_.warnings->push_back(w);
        };
        for (const Stage& s : stages_) report(s.ex->warnings);
        report(lights_.warnings);
    }
    return errors;
}

template <typename T> ShaderView<T> GroupRunner<T>::shader(ir::ShaderKind kind) const {
    for (const Stage& s : stages_)
        if (s.fn->kind == kind && s.ex) return s.ex->view();
    return {};
}

template <typename T>
LightInputs<T> GroupRunner<T>::light_inputs(const ShaderView<T>& caller, const Value<T>& position) {
    const uint32_t n = uint32_t(batch_.count());
    position_.init(Kind::V3, true, n);
    for (uint32_t i = 0; i < n; ++i) position_.set3(i, position.v3(i));
    reflection_.init(Kind::V3, true, n);
    Value<T> I, N, Ng;
    if (current_global(caller, batch_, "I", I) && current_global(caller, batch_, "N", N) &&
        I.kind == Kind::V3 && N.kind == Kind::V3) {
        if (!current_global(caller, batch_, "Ng", Ng) || Ng.kind != Kind::V3) Ng = N;
        for (uint32_t i = 0; i < n; ++i)
            reflection_.set3(i, reflection_direction(I.v3(i), N.v3(i), Ng.v3(i)));
    }
    LightInputs<T> in;
    in.position = &position_;
    in.reflection = &reflection_;
    // A light sees the globals as the caller holds them (it may have changed N), with Ps and
    // P the illuminated position.
    light_globals_ready_ = false;
    in.globals = [this, caller]() -> const BasicBatch<T>& {
        if (light_globals_ready_) return light_globals_;
        light_globals_ready_ = true;
        light_globals_ = BasicBatch<T>(batch_.count());
        for (const auto& [name, var] : batch_) {
            if (light_sets_itself(name)) continue;
            Value<T> v;
            if (!current_global(caller, batch_, name.c_str(), v)) continue;
            auto& out = light_globals_.add(name, v.comps());
            for (int c = 0; c < v.comps(); ++c)
                for (size_t i = 0; i < batch_.count(); ++i) out.at(c, i) = v.get(c, uint32_t(i));
        }
        put_v3(light_globals_, "Ps", position_);
        put_v3(light_globals_, "P", position_);
        return light_globals_;
    };
    return in;
}

template <typename T>
std::vector<const LightSample<T>*> GroupRunner<T>::lights(const ShaderView<T>& caller,
                                                          const Value<T>& position,
                                                          const std::string& category,
                                                          const std::vector<uint8_t>& region) {
    // A light sees no lights (the verifier keeps illuminance out of lights; this also keeps
    // the light runs from re-entering themselves).
    if (lights_.empty() || caller.fn->kind == ir::ShaderKind::Light) return {};
    return lights_.visit(light_inputs(caller, position), category, region);
}

template <typename T>
void GroupRunner<T>::ambient(const ShaderView<T>& caller, const std::vector<uint8_t>& region,
                             Value<T>& out) {
    for (uint32_t i = 0; i < out.width; ++i) out.set3(i, {0, 0, 0});
    if (lights_.empty() || caller.fn->kind == ir::ShaderKind::Light) return; // as in lights()
    Value<T> P;
    if (!current_global(caller, batch_, "P", P) || P.kind != Kind::V3) return;
    lights_.add_ambient(light_inputs(caller, P), region, out);
}

template class GroupRunner<float>;
template class GroupRunner<double>;

} // namespace sljit::interp
