// Report cases of the SLEEF-based math built-ins, each on its natural domain plus extremes.
#include <cmath>

#include "bench/runtime/cases.h"
#include "runtime/ref/math.h"

namespace sljit::bench {
namespace {

template <int Lo, int Hi> void one(Sampler& s, float* in) {
    in[0] = s.value(float(Lo), float(Hi));
}
template <int Lo, int Hi> void two(Sampler& s, float* in) {
    in[0] = s.value(float(Lo), float(Hi));
    in[1] = s.value(float(Lo), float(Hi));
}
// pow: bases in [0, 4] (a quarter negative), exponents in [-8, 8] (a quarter integral).
void pow_args(Sampler& s, float* in) {
    in[0] = s.value(0.0f, 4.0f);
    in[1] = s.value(-8.0f, 8.0f);
    if (s.rng() % 4 == 0) in[0] = -in[0];
    if (s.rng() % 4 == 0) in[1] = std::round(in[1]);
}
// acos/asin: mostly inside [-1, 1], some outside (clamped).
void unit_args(Sampler& s, float* in) {
    in[0] = s.value(-1.1f, 1.1f);
}

} // namespace

std::vector<ReportCase> math_cases() {
#define SLJIT_UNARY(fn)                                                                            \
    [](const float* a, float* r) { r[0] = fn(a[0]); },                                             \
        [](const float* a, double* r) { r[0] = fn(double(a[0])); }
#define SLJIT_BINARY(fn)                                                                           \
    [](const float* a, float* r) { r[0] = fn(a[0], a[1]); },                                       \
        [](const float* a, double* r) { r[0] = fn(double(a[0]), double(a[1])); }
    std::vector<ReportCase> cases = {
        make_case("sin", "sin.f.f", "[-1e4, 1e4]", 1, 1, &one<-10000, 10000>,
                  SLJIT_UNARY(std::sin)),
        make_case("cos", "cos.f.f", "[-1e4, 1e4]", 1, 1, &one<-10000, 10000>,
                  SLJIT_UNARY(std::cos)),
        make_case("tan", "tan.f.f", "[-1e4, 1e4]", 1, 1, &one<-10000, 10000>,
                  SLJIT_UNARY(std::tan)),
        make_case("asin", "asin.f.f", "[-1.1, 1.1]", 1, 1, &unit_args, SLJIT_UNARY(ref::safe_asin)),
        make_case("acos", "acos.f.f", "[-1.1, 1.1]", 1, 1, &unit_args, SLJIT_UNARY(ref::safe_acos)),
        make_case("atan", "atan.f.f", "[-1e3, 1e3]", 1, 1, &one<-1000, 1000>,
                  SLJIT_UNARY(std::atan)),
        make_case("atan2", "atan.f.ff", "[-10, 10]^2", 2, 1, &two<-10, 10>,
                  SLJIT_BINARY(ref::safe_atan2)),
        make_case("exp", "exp.f.f", "[-80, 80]", 1, 1, &one<-80, 80>, SLJIT_UNARY(std::exp)),
        make_case("log", "log.f.f", "[-1, 1e6]", 1, 1, &one<-1, 1000000>,
                  SLJIT_UNARY(ref::safe_log)),
        make_case("log base", "log.f.ff", "[0, 100]^2", 2, 1, &two<0, 100>,
                  SLJIT_BINARY(ref::safe_log)),
        make_case("pow", "pow.f.ff", "x in ±[0, 4], y in [-8, 8]", 2, 1, &pow_args,
                  SLJIT_BINARY(ref::safe_pow)),
        make_case("sqrt", "sqrt.f.f", "[-1, 1e6]", 1, 1, &one<-1, 1000000>,
                  SLJIT_UNARY(ref::safe_sqrt)),
        make_case("inversesqrt", "inversesqrt.f.f", "[-1, 1e6]", 1, 1, &one<-1, 1000000>,
                  SLJIT_UNARY(ref::safe_inversesqrt)),
    };
#undef SLJIT_UNARY
#undef SLJIT_BINARY
    return cases;
}

} // namespace sljit::bench
