// The kernel families each per-target translation unit registers into its TargetTable
// (target_table.cpp calls them in this order). Per-target sources only.
#pragma once

#include "runtime/simd/registry.h"
#include "runtime/simd/vec.h"

namespace sljit::rt::HWY_NAMESPACE {

void add_noise_kernels(TargetTable& t);      // noise, pnoise (noise.cpp)
void add_cellnoise_kernels(TargetTable& t);  // cellnoise, random (cellnoise.cpp)
void add_math_kernels(TargetTable& t);       // SLEEF transcendentals (math.cpp)
void add_spline_kernels(TargetTable& t);     // spline bases (spline.cpp)
void add_filterstep_kernels(TargetTable& t); // filterstep filters (filterstep.cpp)
void add_transform_kernels(TargetTable& t);  // transform, vtransform, ntransform (transform.cpp)
void add_color_kernels(TargetTable& t);      // ctransform (color.cpp)

} // namespace sljit::rt::HWY_NAMESPACE
