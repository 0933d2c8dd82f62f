// spline through its runtime kernel (jit/common/lower_calls.cpp): knots as arguments and as
// one array (uniform or varying elements), each basis, float and triple, against the
// interpreter bit for bit.
#include "jit/x86/test_support.h"
#include "tools/grid.h"

namespace sljit::x86::testing {
namespace {

const char* const kShaders[] = {
    R"(surface spline_arrays() {
        color cs[5] = {color(1, 0, 0), color(0, 1, 0), color(0, 0, 1), color(1, 1, 0), color(0, 1, 1)};
        float fs[6] = {0, 0.3, 0.1, 0.9, 0.5, 1};
        uniform float us[4] = {1, 2, 3, 4};
        Ci = spline("catmull-rom", s, cs) + spline(t, fs) + spline("linear", s * t, us);
        Oi = spline("bspline", t * 1.4 - 0.2, cs);
    })",
    // Varying knots in an array written per lane, next to the variadic form.
    R"(surface spline_varying(float k = 0.5) {
        point ps[4];
        float i;
        for (i = 0; i < 4; i += 1) ps[i] = point(s * i, t + i, k * i);
        P = spline("hermite", t, ps) + spline("bezier", s, P, P * 2, P * 3, P * 4);
        Ci = color spline("catmull-rom", s, ps) + spline(s, 0, t, 1, s, 0);
    })",
};

class SplineKernelJitTest : public ::testing::TestWithParam<Target> {};

TEST_P(SplineKernelJitTest, BitExactWithTheInterpreter) {
    expect_bit_exact(kShaders, GetParam(), cli::make_grid<float>({37, 11}));
}

INSTANTIATE_TEST_SUITE_P(Targets, SplineKernelJitTest, ::testing::ValuesIn(kTargets),
                         [](const auto& info) { return std::string(target_name(info.param)); });

} // namespace
} // namespace sljit::x86::testing
