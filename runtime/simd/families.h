// The kernel families each per-target translation unit registers into its TargetTable
// (target_table.cpp calls them in this order). Per-target sources only.
#pragma once

#include "runtime/simd/registry.h"
#include "runtime/simd/vec.h"

namespace sljit::rt::HWY_NAMESPACE {

void add_noise_kernels(TargetTable& t);      // noise, pnoise (noise.cpp)
void add_cellnoise_kernels(TargetTable& t);  // cellnoise, random (cellnoise.cpp)
void add_math_kernels(TargetTable& t);       // SLEEF transcendentals (math.cpp)

} // namespace sljit::rt::HWY_NAMESPACE
