// LightFrameOps's helper calls: recorded in the surface's light_calls and made through
// light_call, which hands the helper the light's frame and state.
#include "jit/common/light_ops.h"

#include "jit/common/light_runtime.h"

namespace sljit::jit {

void LightFrameOps::call_helper(HelperFn fn, uint32_t site) {
    surface_.light_calls.push_back({fn, site, light_});
    ops_.call_helper(&light_call, uint32_t(surface_.light_calls.size() - 1));
}

} // namespace sljit::jit
