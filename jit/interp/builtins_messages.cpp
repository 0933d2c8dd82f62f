// Message passing (the seed's "blackboard"): surface(), displacement(), atmosphere() and
// lightsource() read a parameter of another shader of the group into their out argument.
#include "jit/interp/builtins.h"

namespace sljit::interp {

namespace {

// A parameter can be assigned to the variable when both have the same kind (the IR does
// not tell point from color, so any triple takes any triple) and element count, and a
// varying value does not go into a uniform variable (SL would reject that assignment).
template <typename T> bool assignable(const Value<T>& param, const Value<T>& var) {
    return param.kind == var.kind && param.elems == var.elems && (var.varying || !param.varying);
}

// Copies parameter `name` of `source` into the out argument 1 on the call's lanes; the
// result is 1 when it did, else 0 with the variable left alone (SPEC.md "Message passing").
template <typename T> void read_message(CallCtx<T>& c, const ShaderView<T>& source) {
    const Value<T>* param = source.slot(c.s(0).c_str(), ir::SlotKind::Param);
    Value<T>* var = c.outs.size() > 1 ? c.outs[1] : nullptr;
    const bool found = param && var && assignable(*param, *var);
    for (uint32_t i = 0; i < c.width(); ++i) c.result->at(0, i) = found ? T(1) : T(0);
    if (!found) return;
    if (var->kind == ir::Kind::Str) {
        var->s = param->s;
        return;
    }
    const int nc = var->comps();
    for (uint32_t e = 0; e < var->elems; ++e)
        for (int k = 0; k < nc; ++k)
            for (uint32_t i = 0; i < var->width; ++i) {
                if (var->varying && !c.active(i)) continue;
                const size_t row = size_t(e) * nc + k;
                var->f[row * var->width + i] = param->f[row * param->width + param->lane(i)];
            }
}

template <typename T> BuiltinFn<T> read_from(ir::ShaderKind kind) {
    return [kind](CallCtx<T>& c) {
        ShaderView<T> source;
        if (c.group) source = c.group->shader(kind);
        read_message(c, source);
    };
}

} // namespace

template <typename T> void add_message_builtins(BuiltinTable<T>& t) {
    t["surface.f.sa"] = read_from<T>(ir::ShaderKind::Surface);
    t["displacement.f.sa"] = read_from<T>(ir::ShaderKind::Displacement);
    t["atmosphere.f.sa"] = read_from<T>(ir::ShaderKind::Volume);
    // Inside illuminance: the current light, after it ran (so its output parameters hold
    // what it computed at these points).
    t["lightsource.f.sa"] = [](CallCtx<T>& c) {
        ShaderView<T> source;
        if (c.light) source = c.light->params;
        read_message(c, source);
    };
}

template void add_message_builtins<float>(BuiltinTable<float>&);
template void add_message_builtins<double>(BuiltinTable<double>&);

} // namespace sljit::interp
