// What every report case shares: sampling (with or without extremes), construction, lookup.
#include "bench/runtime/cases.h"

#include <limits>

namespace sljit::bench {

float Sampler::value(float lo, float hi) {
    static const float kExtremes[] = {1e7f,
                                      -1e7f,
                                      1e20f,
                                      -1e20f,
                                      std::numeric_limits<float>::infinity(),
                                      -std::numeric_limits<float>::infinity(),
                                      std::numeric_limits<float>::quiet_NaN(),
                                      std::numeric_limits<float>::denorm_min(),
                                      -1e-41f,
                                      0.0f,
                                      -0.0f,
                                      -3e9f};
    if (extremes && std::uniform_int_distribution<int>(0, 15)(rng) == 0)
        return kExtremes[std::uniform_int_distribution<size_t>(0, std::size(kExtremes) - 1)(rng)];
    return std::uniform_real_distribution<float>(lo, hi)(rng);
}

ReportCase make_case(std::string name, std::string callee, std::string domain, int in, int out,
                     SampleFn sample, FloatRefFn float_ref, DoubleRefFn double_ref,
                     bool integer_result) {
    ReportCase c;
    c.name = std::move(name);
    c.callee = std::move(callee);
    c.domain = std::move(domain);
    c.in = in;
    c.out = out;
    c.sample = sample;
    c.float_ref = float_ref;
    c.double_ref = double_ref;
    c.integer_result = integer_result;
    return c;
}

rt::Kernel find_case_kernel(const ReportCase& c, rt::Target t, rt::Precision p,
                            rt::SplineKernel* spline) {
    *spline = nullptr;
    switch (c.lookup) {
    case Lookup::Named:
        return rt::find_kernel(t, c.callee, p);
    case Lookup::Spline:
        *spline = rt::find_spline_kernel(t, static_cast<ref::SplineBasis>(c.selector % 8),
                                         c.selector >= 8, p);
        return nullptr;
    case Lookup::Filterstep:
        return rt::find_filterstep_kernel(t, static_cast<ref::StepFilter>(c.selector), p);
    case Lookup::Ctransform:
        return rt::find_ctransform_kernel(t, static_cast<ref::ColorSpace>(c.selector / 6),
                                          static_cast<ref::ColorSpace>(c.selector % 6), p);
    }
    return nullptr;
}

} // namespace sljit::bench
