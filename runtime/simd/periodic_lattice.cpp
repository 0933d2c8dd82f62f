// pnoise's periodic lattice in int64, lane by lane (see periodic_lattice.h).
#include "runtime/simd/periodic_lattice.h"

#include <cmath>

#include "runtime/ref/hash.h"

namespace sljit::rt {

void periodic_cell_scalar(float x, float p, uint32_t* lo, uint32_t* hi) {
    const ref::LatticeCoord<float> lc = ref::lattice_coord(x);
    int64_t period = 0;
    if (std::isfinite(p) && std::floor(p) >= 1.0f) period = ref::lattice_coord(p).cell;
    if (period < 1) {
        *lo = ref::wrap32(lc.cell);
        *hi = *lo + 1u;
        return;
    }
    int64_t c = lc.cell % period;
    if (c < 0) c += period;
    *lo = ref::wrap32(c);
    *hi = ref::wrap32(c + 1 == period ? 0 : c + 1);
}

} // namespace sljit::rt
