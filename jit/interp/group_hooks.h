// What a running shader asks of its group: the other shaders' parameters (message passing),
// the lights of an illuminance loop, the sum of the ambient lights. group_runner.cpp answers.
#pragma once

#include "jit/interp/value.h"

#include <string>
#include <vector>

namespace sljit::interp {

// A shader's slots as they are now: parameters (bound, or as the shader left them) and
// globals. fn is null when the group has no such shader.
template <typename T> struct ShaderView {
    const ir::Function* fn = nullptr;
    const std::vector<Value<T>>* slots = nullptr;

    // The slot of that name, or null (also when there is no shader).
    const Value<T>* slot(const char* name, ir::SlotKind kind) const {
        if (!fn) return nullptr;
        ir::SlotId id = fn->find_slot(name);
        if (id == ir::kNoSlot || fn->slots[id].kind != kind) return nullptr;
        return &(*slots)[id];
    }
};

// One light's result at the points of an illuminance loop, as the surface sees it.
template <typename T> struct LightSample {
    Value<T> L;                // from the surface to the light: the light's own L negated
    Value<T> Cl, Ol;           // what the light left in Cl and Ol
    std::vector<uint8_t> lit;  // lanes a lighting body of the light ran on
    ShaderView<T> params;      // the light after it ran, for lightsource()
};

template <typename T> class GroupHooks {
public:
    virtual ~GroupHooks() = default;
    // The group's displacement, surface or volume (atmosphere) shader.
    virtual ShaderView<T> shader(ir::ShaderKind kind) const = 0;
    // The non-ambient lights of `illuminance(category, position, …)` run by `caller` on the
    // lanes of `region` (cached per position). The samples stay valid until the next call.
    virtual std::vector<const LightSample<T>*> lights(const ShaderView<T>& caller,
                                                      const Value<T>& position,
                                                      const std::string& category,
                                                      const std::vector<uint8_t>& region) = 0;
    // Σ Cl of the ambient lights at the caller's P, on the lanes of `region`.
    virtual void ambient(const ShaderView<T>& caller, const std::vector<uint8_t>& region,
                         Value<T>& out) = 0;
};

} // namespace sljit::interp
