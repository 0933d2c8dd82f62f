// The light-side built-in a surface calls outside illuminance: the sum of the group's
// ambient lights (the prelude's ambient() is `return __ambientlights();`).
#include "jit/interp/builtins.h"

namespace sljit::interp {

template <typename T> void add_light_builtins(BuiltinTable<T>& t) {
    // Σ Cl of the ambient lights at the caller's P, on the lanes the call runs; black
    // outside a group or when it has no ambient light.
    t["__ambientlights.c."] = [](CallCtx<T>& c) {
        for (uint32_t i = 0; i < c.width(); ++i) c.result->set3(i, {0, 0, 0});
        if (!c.group) return;
        std::vector<uint8_t> region(c.lanes, 1);
        if (c.mask) region = *c.mask;
        c.group->ambient({c.fn, c.slots}, region, *c.result);
    };
}

template void add_light_builtins<float>(BuiltinTable<float>&);
template void add_light_builtins<double>(BuiltinTable<double>&);

} // namespace sljit::interp
