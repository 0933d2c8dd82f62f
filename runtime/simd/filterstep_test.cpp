// filterstep kernels (both forms, every filter) against runtime/ref/filterstep: bit for bit
// except the Gaussian, whose erf is SLEEF's.
#include "runtime/ref/filterstep.h"
#include "runtime/simd/test_util.h"

namespace sljit::rt::test {
namespace {

using ref::StepFilter;

constexpr StepFilter kFilters[] = {StepFilter::kBox, StepFilter::kTriangle, StepFilter::kCatmullRom,
                                   StepFilter::kGaussian};

// Bound against the float reference: bit-exact, except the Gaussian (SLEEF's and glibc's erf
// are each within 1 ULP: 2 ULP of erf, times 1/(2·erf(√2)) ≈ 0.52, plus the final rounding)
// and the fast Catmull-Rom (two fused steps): 3e-7 absolute. The fast Gaussian's erf is
// Abramowitz & Stegun's 1.5e-7 formula, ≈ 0.8e-7 after the scale, plus float rounding: 4e-7.
float bound(StepFilter f, Precision p) {
    if (f == StepFilter::kGaussian) return p == Precision::Fast ? 4e-7f : 3e-7f;
    if (f == StepFilter::kCatmullRom && p == Precision::Fast) return 3e-7f;
    return 0.0f;
}

bool within(float got, float want, float tol) {
    return tol == 0.0f ? same_value(got, want)
                       : (std::isnan(got) && std::isnan(want)) || std::fabs(got - want) <= tol;
}

class FilterstepKernelTest : public TargetTest {};

TEST_P(FilterstepKernelTest, IntervalFormMatchesTheReference) {
    for (StepFilter f : kFilters)
        for (Precision p : {Precision::Exact, Precision::Fast})
            for (bool extremes : {false, true}) {
                Kernel k = find_filterstep_kernel(target(), f, p);
                ASSERT_NE(k, nullptr);
                std::vector<Point> in = sample_points(4, 3000, -2.0f, 2.0f, extremes);
                std::vector<Point> got = run_points(target(), k, in, 1);
                for (size_t i = 0; i < in.size(); ++i) {
                    const Point& a = in[i];
                    float want = ref::filterstep_interval(a[0], a[1], a[2], f, a[3]);
                    ASSERT_TRUE(within(got[i][0], want, bound(f, p)))
                        << "filter " << int(f) << " (" << a[0] << ", " << a[1] << ", " << a[2]
                        << ", " << a[3] << "): got " << got[i][0] << " want " << want;
                }
            }
}

TEST_P(FilterstepKernelTest, CenteredFormMatchesTheReference) {
    for (StepFilter f : kFilters)
        for (Precision p : {Precision::Exact, Precision::Fast}) {
            Kernel k = find_filterstep_centered_kernel(target(), f, p);
            ASSERT_NE(k, nullptr);
            std::vector<Point> in = sample_points(3, 3000, -1.0f, 1.0f, true);
            std::vector<Point> got = run_points(target(), k, in, 1);
            for (size_t i = 0; i < in.size(); ++i) {
                float want = ref::filterstep_centered(in[i][0], in[i][1], in[i][2], f);
                ASSERT_TRUE(within(got[i][0], want, bound(f, p))) << "filter " << int(f);
            }
        }
}

TEST_P(FilterstepKernelTest, DefaultCalleeIsCatmullRom) {
    std::vector<Point> in = sample_points(4, 200, -2.0f, 2.0f, false);
    EXPECT_EQ(
        run_points(target(), find_kernel(target(), "filterstep.f.fff_p"), in, 1),
        run_points(target(), find_filterstep_kernel(target(), StepFilter::kCatmullRom), in, 1));
}

SLJIT_INSTANTIATE_TARGETS(FilterstepKernelTest);

} // namespace
} // namespace sljit::rt::test
