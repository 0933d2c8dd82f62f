// The values of a shader body that the once-per-batch function (the parameter initializers'
// one) computes instead of every block, and where their copies go in the frame.
#pragma once

#include "frontend/ir/ir.h"

#include <cstdint>
#include <vector>

namespace sljit::jit {

// Frame offsets are 64-byte aligned: a cache line, one zmm.
constexpr uint64_t align64(uint64_t x) { return (x + 63) & ~uint64_t(63); }

// A body value that the once-per-batch function (the parameter initializers' one) may
// compute: uniform, from constants, parameters, uniform globals the shader never writes and
// other such values, without side effects. How each part of the code gets it:
struct OnceValue {
    bool batch = false; // the once-per-batch function computes it (for `copy` or another such value)
    bool block = true;  // the block code needs it: loads its copy, or computes it (-1: a load of
                        // a parameter or global, or a move of registers, as cheap as a copy)
    int32_t copy = -1;  // where the once-per-batch function leaves it (W lanes per component)
};

// Whether the parameter initializers can run once per batch: every parameter is uniform,
// no initializer has a side effect or a per-lane call, and the body stores no parameter.
// The values computed once per batch need it too.
bool initializers_run_once(const ir::Function& fn);

// Which body values run once per batch (by value id; empty when none can), their copies
// placed from frame offset `at` on (advanced past them).
std::vector<OnceValue> plan_once_values(const ir::Function& fn, int width, uint64_t& at);

} // namespace sljit::jit
