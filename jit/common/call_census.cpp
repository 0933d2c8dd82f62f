#include "jit/common/call_census.h"

namespace sljit::jit {

void count_fallback_sites(const ShaderProgram& program, std::map<std::string, uint32_t>& census) {
    for (const CallSite& site : program.sites)
        if (!site.once_per_run) ++census[site.callee];
    for (const LightProgram& light : program.lights) count_fallback_sites(light.program, census);
}

} // namespace sljit::jit
