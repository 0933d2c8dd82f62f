// The kernels the runtime report measures: for each, how to sample its inputs, its float
// reference (timed as the scalar baseline) and its double reference (the error oracle).
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "runtime/simd/kernels.h"

namespace sljit::bench {

// Draws argument values: uniform on a case's domain, and with `extremes` set one value in 16
// replaced by an extreme one (±1e7, ±1e20, ±Inf, NaN, denormals, ±0, -3e9).
struct Sampler {
    std::mt19937 rng;
    bool extremes = false;
    float value(float lo, float hi);
};

// Fills one point's argument components (uint32 bits for random).
using SampleFn = void (*)(Sampler& s, float* in);
using FloatRefFn = void (*)(const float* in, float* out);
using DoubleRefFn = void (*)(const float* in, double* out);

// How a case finds its kernel: by callee name, or through one of the typed lookups.
enum class Lookup { Named, Spline, Filterstep, Ctransform };

struct ReportCase {
    std::string name;   // what the table shows, e.g. "noise 3-D"
    std::string callee; // the mangled callee (or the spline / filter / space pair)
    std::string domain; // the sampled domain, in words
    int in = 0, out = 0;
    SampleFn sample = nullptr;
    FloatRefFn float_ref = nullptr;
    DoubleRefFn double_ref = nullptr;
    Lookup lookup = Lookup::Named;
    int selector = 0;            // spline basis (+8: triple knots), filter, or from·6 + to
    uint32_t knot_count = 0;     // spline only
    bool integer_result = false; // cellnoise, random: errors are exact bit counts
};

// The kernel of a case for a target and tier (null when absent); spline kernels come back
// through `spline`.
rt::Kernel find_case_kernel(const ReportCase& c, rt::Target t, rt::Precision p,
                            rt::SplineKernel* spline);

// Every case, grouped: noise family, math, then spline, filterstep, transforms, colour.
std::vector<ReportCase> noise_cases();
std::vector<ReportCase> math_cases();
std::vector<ReportCase> geometry_cases();

ReportCase make_case(std::string name, std::string callee, std::string domain, int in, int out,
                     SampleFn sample, FloatRefFn float_ref, DoubleRefFn double_ref,
                     bool integer_result = false);

} // namespace sljit::bench
