// pnoise's periodic lattice for the lanes the vector path does not take (a period or a cell
// of 2^24 or more), in 64-bit integers exactly as runtime/ref/noise.cpp wraps them. Compiled
// for the baseline and called per lane from the per-target noise kernels.
#pragma once

#include <cstdint>

namespace sljit::rt {

// The wrapped lattice coordinates of the cell containing x and of the next one, for period
// p (SPEC.md: floor(p) < 1 or a non-finite p is not periodic).
void periodic_cell_scalar(float x, float p, uint32_t* lo, uint32_t* hi);

} // namespace sljit::rt
