// Measurements of one report case: error statistics against the double reference, and
// time per lane of a kernel or of the scalar float reference.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "bench/runtime/cases.h"

namespace sljit::bench {

// Points stored one after another, `in` floats each.
struct Inputs {
    std::vector<float> values;
    int in = 0;
    size_t count = 0;
    const float* point(size_t i) const { return values.data() + i * size_t(in); }
};

// `count` points of the case's domain; with `extremes`, one value in 16 is an extreme one.
Inputs sample_inputs(const ReportCase& c, size_t count, uint32_t seed, bool extremes);

// The double reference of every point: count × out values.
std::vector<double> double_reference(const ReportCase& c, const Inputs& in);

// Errors of float results against the double reference, over the components of every point
// where both are finite. ULPs are float ULPs at the reference value. A point where one side
// is finite (after rounding the reference to float) and the other is not, or one is NaN,
// counts as a mismatch instead.
struct ErrorStats {
    double max_abs = 0, max_ulp = 0, rms = 0;
    uint64_t compared = 0, mismatches = 0;
};

ErrorStats errors_of(const std::vector<float>& got, const std::vector<double>& want);

// The results of the case's float reference, and of a kernel (W lanes per call, the last
// block padded), for every point.
std::vector<float> float_reference_results(const ReportCase& c, const Inputs& in);
std::vector<float> kernel_results(const ReportCase& c, rt::Target t, rt::Kernel k,
                                  rt::SplineKernel spline, const Inputs& in);

// Median over repetitions of nanoseconds per lane (per point for the scalar reference).
double kernel_ns_per_lane(const ReportCase& c, rt::Target t, rt::Kernel k, rt::SplineKernel spline,
                          const Inputs& in, int repetitions);
double scalar_ns_per_point(const ReportCase& c, const Inputs& in, int repetitions);

} // namespace sljit::bench
