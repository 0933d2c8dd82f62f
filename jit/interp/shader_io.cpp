// Batch ↔ executor for one shader: checks, globals, parameter binding, write-back.
#include "jit/interp/shader_io.h"

#include "jit/interp/light_geometry.h"

namespace sljit::interp {

namespace {

using ir::Kind;
using ir::SlotKind;

bool numeric(Kind k) { return k == Kind::F32 || k == Kind::V3 || k == Kind::M44; }

// Slots the body or an initializer stores or passes as `out`; illuminate and solar set L.
std::vector<bool> written_slots(const ir::Function& fn) {
    std::vector<bool> w(fn.slots.size(), false);
    ir::walk(fn, [&](const ir::Inst& i) {
        if ((i.op == ir::Opcode::Store || i.op == ir::Opcode::StoreElem) && i.slot < w.size())
            w[i.slot] = true;
        for (const ir::SlotArg& a : i.slot_args)
            if (a.out && a.slot < w.size()) w[a.slot] = true;
        if (i.op == ir::Opcode::Illuminate || i.op == ir::Opcode::Solar) {
            ir::SlotId l = fn.find_slot("L");
            if (l != ir::kNoSlot) w[l] = true;
        }
    });
    return w;
}

template <typename T>
void read_global(const ir::Slot& slot, Value<T>& v, const BasicBatch<T>& batch,
                 std::vector<std::string>& errors) {
    if (!numeric(slot.type.kind) || slot.type.is_array()) return;
    const auto* var = batch.find(batch_name_of_global(slot.name));
    const int nc = v.comps();
    if (!var) {
        if (slot.name == "P") errors.push_back("batch has no variable P, which the shader reads");
        if (slot.name == "Cs" || slot.name == "Os") std::fill(v.f.begin(), v.f.end(), T(1));
        return;
    }
    if (var->components != nc) {
        errors.push_back("batch variable " + slot.name + " has " + std::to_string(var->components) +
                         " components, the shader's global has " + std::to_string(nc));
        return;
    }
    for (int c = 0; c < nc; ++c)
        for (uint32_t i = 0; i < v.width; ++i) v.at(c, i) = batch.count() ? var->at(c, i) : T(0);
}

template <typename T>
void write_variable(const std::string& name, const Value<T>& v, BasicBatch<T>& batch) {
    auto& var = batch.add(name, v.comps());
    for (int c = 0; c < v.comps(); ++c)
        for (uint32_t i = 0; i < batch.count(); ++i) var.at(c, i) = v.get(c, i);
}

// Why the override does not fit the parameter on `count` points, or "" when it does: a
// string for a string, else one value (1, 3 or 16 numbers per element) or, for a varying
// parameter, one per point.
std::string override_mismatch(const ir::Slot& slot, const ParamValue& p, size_t count) {
    if (slot.type.kind == Kind::Str)
        return p.is_string ? "" : "parameter " + slot.name + " is a string; the override is not";
    const size_t one = size_t(ir::component_count(slot.type.kind)) *
                       (slot.type.is_array() ? slot.type.count : 1);
    const bool per_point = slot.type.varying && count > 1 && p.numbers.size() == one * count;
    if (p.is_string || !numeric(slot.type.kind) || (p.numbers.size() != one && !per_point))
        return "override of parameter " + slot.name + " needs " + std::to_string(one) + " numbers" +
               (slot.type.varying ? " (or that many per point)" : "");
    return "";
}

template <typename T> void apply_override(const ir::Slot& slot, const ParamValue& p, Value<T>& v) {
    if (slot.type.kind == Kind::Str) {
        for (auto& s : v.s) s = p.text; // every element of a string array
        return;
    }
    const bool per_point = p.numbers.size() == v.f.size() && v.width > 1;
    for (size_t k = 0; k < v.f.size(); ++k) {
        // v.f is (element, component, point); a per-point override is laid out the same way.
        v.f[k] = T(per_point ? p.numbers[k] : p.numbers[k / v.width]);
    }
}

template <typename T>
bool batch_v3(const BasicBatch<T>& batch, const char* name, Value<T>& out, uint32_t lanes) {
    const auto* var = batch.find(name);
    if (!var || var->components != 3) return false;
    out.init(Kind::V3, true, lanes);
    for (int c = 0; c < 3; ++c)
        for (uint32_t i = 0; i < lanes; ++i) out.at(c, i) = var->at(c, i);
    return true;
}

} // namespace

std::vector<std::string> check_shader(const ir::Function& fn, const ParamMap& params, size_t count) {
    std::vector<std::string> errors;
    if (!fn.masked) errors.push_back("@" + fn.name + " has not been through the mask pass");
    for (const std::string& m : missing_builtins(fn))
        errors.push_back("@" + fn.name + ": no interpreter implementation of built-in @" + m);
    for (const auto& [name, value] : params) {
        ir::SlotId s = fn.find_slot(name);
        if (s == ir::kNoSlot || fn.slots[s].kind != SlotKind::Param) {
            errors.push_back("override of " + name + ", which is not a parameter of @" + fn.name);
            continue;
        }
        std::string mismatch = override_mismatch(fn.slots[s], value, count);
        if (!mismatch.empty()) errors.push_back("@" + fn.name + ": " + mismatch);
    }
    return errors;
}

template <typename T>
void load_globals(Executor<T>& ex, const BasicBatch<T>& batch, std::vector<std::string>& errors) {
    const ir::Function& fn = ex.function();
    for (size_t s = 0; s < fn.slots.size(); ++s)
        if (fn.slots[s].kind == SlotKind::Global) read_global(fn.slots[s], ex.slots[s], batch, errors);
}

template <typename T>
void bind_params(Executor<T>& ex, const ParamMap& params, std::vector<std::string>& errors) {
    const ir::Function& fn = ex.function();
    for (size_t s = 0; s < fn.slots.size(); ++s) {
        const ir::Slot& slot = fn.slots[s];
        if (slot.kind != SlotKind::Param) continue;
        ex.run_init(ir::SlotId(s));
        auto it = params.find(slot.name);
        if (it == params.end()) continue;
        std::string mismatch = override_mismatch(slot, it->second, ex.lanes());
        if (mismatch.empty()) apply_override(slot, it->second, ex.slots[s]);
        else errors.push_back(mismatch);
    }
}

template <typename T> void write_back(const Executor<T>& ex, BasicBatch<T>& batch) {
    const ir::Function& fn = ex.function();
    const std::vector<bool> written = written_slots(fn);
    for (size_t s = 0; s < fn.slots.size(); ++s) {
        const ir::Slot& slot = fn.slots[s];
        if (!numeric(slot.type.kind) || slot.type.is_array()) continue;
        bool out = (slot.kind == SlotKind::Global && written[s]) ||
                   (slot.kind == SlotKind::Param && slot.output);
        if (out) write_variable(slot.name, ex.slots[s], batch);
    }
}

template <typename T> void light_inputs_from_batch(Executor<T>& ex, const BasicBatch<T>& batch) {
    const uint32_t n = ex.lanes();
    Value<T> ps;
    if (batch_v3(batch, "Ps", ps, n) || batch_v3(batch, "P", ps, n)) ex.surface_point = ps;
    Value<T> I, N, Ng;
    if (!batch_v3(batch, "I", I, n) || !batch_v3(batch, "N", N, n)) return;
    if (!batch_v3(batch, "Ng", Ng, n)) Ng = N;
    for (uint32_t i = 0; i < n; ++i)
        ex.reflection.set3(i, reflection_direction(I.v3(i), N.v3(i), Ng.v3(i)));
}

template <typename T>
bool current_global(const ShaderView<T>& view, const BasicBatch<T>& batch, const char* name,
                    Value<T>& out) {
    const uint32_t n = uint32_t(batch.count());
    if (const Value<T>* v = view.slot(name, SlotKind::Global); v && numeric(v->kind) && v->elems == 1) {
        out.init(v->kind, true, n);
        for (int c = 0; c < v->comps(); ++c)
            for (uint32_t i = 0; i < n; ++i) out.at(c, i) = v->get(c, i);
        return true;
    }
    const auto* var = batch.find(name);
    if (!var || (var->components != 1 && var->components != 3 && var->components != 16)) return false;
    out.init(var->components == 1 ? Kind::F32 : var->components == 3 ? Kind::V3 : Kind::M44, true, n);
    for (int c = 0; c < var->components; ++c)
        for (uint32_t i = 0; i < n; ++i) out.at(c, i) = var->at(c, i);
    return true;
}

template void load_globals(Executor<float>&, const Batch&, std::vector<std::string>&);
template void load_globals(Executor<double>&, const BatchD&, std::vector<std::string>&);
template void bind_params(Executor<float>&, const ParamMap&, std::vector<std::string>&);
template void bind_params(Executor<double>&, const ParamMap&, std::vector<std::string>&);
template void write_back(const Executor<float>&, Batch&);
template void write_back(const Executor<double>&, BatchD&);
template void light_inputs_from_batch(Executor<float>&, const Batch&);
template void light_inputs_from_batch(Executor<double>&, const BatchD&);
template bool current_global(const ShaderView<float>&, const Batch&, const char*, Value<float>&);
template bool current_global(const ShaderView<double>&, const BatchD&, const char*, Value<double>&);

} // namespace sljit::interp
