// One target's kernel table: every family, registered in one place (compiled per target).
#include "runtime/simd/families.h"

namespace sljit::rt::HWY_NAMESPACE {

void fill_target_table(TargetTable& t) {
    add_noise_kernels(t);
    add_cellnoise_kernels(t);
    add_math_kernels(t);
    add_spline_kernels(t);
    add_filterstep_kernels(t);
    add_transform_kernels(t);
    add_color_kernels(t);
}

} // namespace sljit::rt::HWY_NAMESPACE
