// The table each compiled SIMD target fills with its kernels, shared between the per-target
// translation units and the baseline lookup (kernels.cpp). Plain data only: code compiled with
// one target's flags must not be merged by the linker into code of another (no inline
// functions or templates cross this boundary).
#pragma once

#include <cstddef>

#include "runtime/simd/kernels.h"

namespace sljit::rt {

// One kernel reached by name: callee `name.R.args`. R is the result's type letter as
// registered ('f', or one of p v n c); a lookup with any triple letter finds a triple kernel,
// since point, vector, normal and color results share one.
struct NamedKernel {
    const char* name;
    const char* args;
    char result;
    Kernel exact;
    Kernel fast;
};

inline constexpr int kSplineBases = 5; // ORDER: ref::SplineBasis
inline constexpr int kStepFilters = 4; // ORDER: ref::StepFilter
inline constexpr int kColorSpaces = 6; // ORDER: ref::ColorSpace
inline constexpr int kMaxNamedKernels = 256;

struct TargetTable {
    NamedKernel named[kMaxNamedKernels];
    int named_count;
    // [basis][triple][precision: 0 exact, 1 fast]
    SplineKernel spline[kSplineBases][2][2];
    Kernel filterstep[kStepFilters][2];          // edge, s1, s2, width
    Kernel filterstep_centered[kStepFilters][2]; // edge, c, w
    Kernel ctransform[kColorSpaces][kColorSpaces][2];
};

// Appends one named kernel (defined in kernels.cpp; a full table is a programming error and
// aborts).
void add_named(TargetTable& t, const char* name, const char* args, char result, Kernel exact,
               Kernel fast);

// Filled by target_table.cpp of each compiled target: Highway names the per-target namespaces
// N_AVX2, N_AVX3 (AVX-512) and N_NEON.
namespace N_AVX2 {
void fill_target_table(TargetTable& t);
}
namespace N_AVX3 {
void fill_target_table(TargetTable& t);
}
namespace N_NEON {
void fill_target_table(TargetTable& t);
}

} // namespace sljit::rt
