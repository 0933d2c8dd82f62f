// filterstep(): limits, monotonicity, the value at the edge, the degenerate widths, and each
// closed form against a numerical integral of its kernel.
#include "runtime/ref/filterstep.h"

#include <functional>
#include <numbers>

#include "runtime/ref/test_util.h"

namespace sljit::ref {
namespace {

template <typename T> class RefFilterstep : public ::testing::Test {};
TYPED_TEST_SUITE(RefFilterstep, test::FloatTypes);

constexpr StepFilter kAllFilters[] = {StepFilter::kBox, StepFilter::kTriangle,
                                      StepFilter::kCatmullRom, StepFilter::kGaussian};

TEST(RefFilterstepNames, Known) {
    EXPECT_EQ(find_step_filter("box"), StepFilter::kBox);
    EXPECT_EQ(find_step_filter("triangle"), StepFilter::kTriangle);
    EXPECT_EQ(find_step_filter("catmull-rom"), StepFilter::kCatmullRom);
    EXPECT_EQ(find_step_filter("gaussian"), StepFilter::kGaussian);
    EXPECT_FALSE(find_step_filter("sinc"));
    EXPECT_EQ(kDefaultStepFilter, StepFilter::kCatmullRom);
}

TYPED_TEST(RefFilterstep, LimitsAndEdge) {
    using T = TypeParam;
    for (StepFilter f : kAllFilters) {
        // Every kernel has support [c - W/2, c + W/2]: exactly 0 and 1 beyond it.
        EXPECT_EQ(filterstep_centered(T(1), T(0.49), T(1), f), T(0)) << int(f);
        EXPECT_EQ(filterstep_centered(T(1), T(1.51), T(1), f), T(1)) << int(f);
        EXPECT_EQ(filterstep_centered(T(1), T(-1e30), T(1), f), T(0)) << int(f);
        EXPECT_EQ(filterstep_centered(T(1), T(1e30), T(1), f), T(1)) << int(f);
        // Symmetric kernels give exactly 1/2 with the centre on the edge.
        EXPECT_EQ(filterstep_centered(T(3), T(3), T(0.5), f), T(0.5)) << int(f);
        EXPECT_EQ(filterstep_interval(T(3), T(2), T(4), f, T(1)), T(0.5)) << int(f);
    }
}

TYPED_TEST(RefFilterstep, MonotonicAndInUnitInterval) {
    using T = TypeParam;
    for (StepFilter f : kAllFilters) {
        T prev = T(0);
        for (int i = 0; i <= 4000; ++i) {
            T c = T(-1) + T(i) * T(0.0005);
            T v = filterstep_centered(T(0), c, T(1.5), f);
            EXPECT_GE(v, prev) << int(f) << " at " << c;
            EXPECT_GE(v, T(0));
            EXPECT_LE(v, T(1));
            prev = v;
        }
    }
}

// Symmetric kernels: F(edge, c) + F(edge, 2·edge - c) = 1, to a few roundings.
TYPED_TEST(RefFilterstep, Symmetric) {
    using T = TypeParam;
    for (StepFilter f : kAllFilters)
        for (int i = 0; i <= 50; ++i) {
            T d = T(i) * T(0.0125);
            T sum = filterstep_centered(T(2), T(2) + d, T(1), f) +
                    filterstep_centered(T(2), T(2) - d, T(1), f);
            EXPECT_NEAR(sum, T(1), test::kTightTol<T> * 4) << int(f) << " at " << d;
        }
}

TYPED_TEST(RefFilterstep, DegenerateWidthsArePlainStep) {
    using T = TypeParam;
    const T nan = std::numeric_limits<T>::quiet_NaN();
    for (StepFilter f : kAllFilters)
        for (T w : {T(0), T(-1), T(-1e-3), nan, T(1e-9)}) {
            EXPECT_EQ(filterstep_centered(T(1), T(0.999), w, f), T(0)) << w;
            EXPECT_EQ(filterstep_centered(T(1), T(1), w, f), T(1)) << w;
            EXPECT_EQ(filterstep_centered(T(1), T(1.001), w, f), T(1)) << w;
        }
    // The threshold is relative to |c| + 1: 1e-6 is a width at c = 0 but not at c = 1e3.
    EXPECT_EQ(filterstep_centered(T(0), T(0), T(1e-6), StepFilter::kBox), T(0.5));
    EXPECT_EQ(filterstep_centered(T(1e3), T(1e3), T(1e-6), StepFilter::kBox), T(1));
    // Zero width from equal interval ends, and a zero or negative "width" multiplier.
    EXPECT_EQ(filterstep_interval(T(1), T(2), T(2), StepFilter::kGaussian, T(1)), T(1));
    EXPECT_EQ(filterstep_interval(T(1), T(0), T(2), StepFilter::kTriangle, T(0)), T(1));
    EXPECT_EQ(filterstep_interval(T(1), T(0), T(1.9), StepFilter::kTriangle, T(-2)), T(0));
}

TYPED_TEST(RefFilterstep, IntervalFormIsCentreAndWidth) {
    using T = TypeParam;
    for (StepFilter f : kAllFilters) {
        EXPECT_EQ(filterstep_interval(T(0.3), T(0), T(1), f, T(1)),
                  filterstep_centered(T(0.3), T(0.5), T(1), f));
        EXPECT_EQ(filterstep_interval(T(0.3), T(1), T(0), f, T(1)),
                  filterstep_interval(T(0.3), T(0), T(1), f, T(1)));
        EXPECT_EQ(filterstep_interval(T(0.3), T(0), T(1), f, T(2)),
                  filterstep_centered(T(0.3), T(0.5), T(2), f));
    }
}

// 1/2 with the centre on the edge for every filter and every width from 1e-6 to 1e6
// (symmetric kernels), and exactly 0 and 1 just outside the support c ± W/2.
TYPED_TEST(RefFilterstep, HalfAtTheEdgeAndExactOutsideForEveryWidth) {
    using T = TypeParam;
    for (StepFilter f : kAllFilters)
        for (T w : {T(1e-6), T(1e-3), T(0.5), T(1), T(37), T(1e6)}) {
            EXPECT_EQ(filterstep_centered(T(0), T(0), w, f), T(0.5)) << int(f) << " W " << w;
            EXPECT_EQ(filterstep_centered(T(0), -T(0.5) * w * T(1.001), w, f), T(0)) << w;
            EXPECT_EQ(filterstep_centered(T(0), T(0.5) * w * T(1.001), w, f), T(1)) << w;
        }
}

// Monotonic in the edge too (moving the edge up can only uncover less of the filter), and
// invariant under moving edge and centre together or scaling edge, centre and width by 2
// (exact operations on these dyadic inputs, so only the closed form's own rounding is left).
TYPED_TEST(RefFilterstep, MonotonicInEdgeTranslationAndScaleInvariant) {
    using T = TypeParam;
    for (StepFilter f : kAllFilters) {
        T prev = T(1);
        for (int i = 0; i <= 800; ++i) {
            T edge = T(-2) + T(i) * T(1.0 / 200);
            T v = filterstep_centered(edge, T(0.25), T(1.25), f);
            EXPECT_LE(v, prev) << int(f) << " edge " << edge;
            prev = v;
        }
        for (int i = 0; i <= 64; ++i) {
            T c = T(-1) + T(i) / T(32);
            T base = filterstep_centered(T(0.125), c, T(0.75), f);
            EXPECT_NEAR(filterstep_centered(T(8.125), c + T(8), T(0.75), f), base,
                        T(64) * test::kTightTol<T>)
                << int(f) << " c " << c;
            EXPECT_EQ(filterstep_centered(T(0.25), T(2) * c, T(1.5), f), base) << int(f);
        }
    }
}

// As the width shrinks the filtered step converges to the step: at a fixed distance d from
// the edge, every width below 2d gives exactly step's value, and wider filters blend.
TYPED_TEST(RefFilterstep, ConvergesToStepAsWidthShrinks) {
    using T = TypeParam;
    for (StepFilter f : kAllFilters)
        for (T d : {T(0.01), T(-0.01), T(0.3)}) {
            const T step_value = d < T(0) ? T(0) : T(1);
            for (T w = T(1.9) * std::fabs(d); w > T(1e-7); w *= T(0.5))
                EXPECT_EQ(filterstep_centered(T(1), T(1) + d, w, f), step_value)
                    << int(f) << " d " << d << " W " << w;
            T wide = filterstep_centered(T(1), T(1) + d, T(8) * std::fabs(d), f);
            EXPECT_GT(wide, T(0)) << int(f);
            EXPECT_LT(wide, T(1)) << int(f);
        }
}

// SPEC.md's box formula, clamp((c + W/2 - edge)/W, 0, 1), evaluated as written (in double, so
// its own rounding stays below the tolerance).
TYPED_TEST(RefFilterstep, BoxMatchesSpecFormula) {
    using T = TypeParam;
    for (int i = 0; i <= 100; ++i) {
        double c = -1 + i * 0.02, w = 0.75, edge = 0.1;
        double want = std::min(std::max((c + w / 2 - edge) / w, 0.0), 1.0);
        EXPECT_NEAR(filterstep_centered(T(edge), T(c), T(w), StepFilter::kBox), T(want),
                    test::kTightTol<T> * 4);
    }
}

// Each closed form is the integral of its kernel: compare with Simpson's rule on 20000
// intervals, in double. On smooth pieces the rule's error is ~1e-15; a kink inside an
// interval (the triangle's at 0, Catmull-Rom's at ±1/4) costs O(h²) with h ≤ 5e-5, a few
// 1e-9, hence the tolerance 1e-8 — still far below any real mistake in a formula.
TEST(RefFilterstepKernels, ClosedFormsIntegrateTheirKernels) {
    auto cr = [](double x) { // Catmull-Rom on [-2, 2]
        x = std::fabs(x);
        if (x < 1) return (3 * x * x * x - 5 * x * x + 2) / 2;
        if (x < 2) return (-x * x * x + 5 * x * x - 8 * x + 4) / 2;
        return 0.0;
    };
    const double erf_sqrt2 = std::erf(std::sqrt(2.0));
    // Kernels on u in [-1/2, 1/2], unit area.
    const std::pair<StepFilter, std::function<double(double)>> kernels[] = {
        {StepFilter::kBox, [](double) { return 1.0; }},
        {StepFilter::kTriangle, [](double u) { return 2 * (1 - std::fabs(2 * u)); }},
        {StepFilter::kCatmullRom, [&](double u) { return 4 * cr(4 * u); }},
        {StepFilter::kGaussian,
         [&](double u) {
             double v = 2 * u;
             return 2 * std::exp(-2 * v * v) / (std::sqrt(std::numbers::pi / 2) * erf_sqrt2);
         }},
    };
    for (const auto& [f, k] : kernels)
        for (int i = 0; i <= 40; ++i) {
            double s = -0.5 + i * 0.025; // (c - edge)/W
            // F(s) = ∫_{-1/2}^{s} k(u) du, then clamped as the step is.
            const int n = 20000;
            double h = (s + 0.5) / n, sum = 0;
            for (int j = 0; j <= n; ++j) {
                double u = -0.5 + j * h;
                double wgt = (j == 0 || j == n) ? 1 : (j % 2 ? 4 : 2);
                sum += wgt * k(u);
            }
            double want = std::min(std::max(sum * h / 3, 0.0), 1.0);
            EXPECT_NEAR(filterstep_centered(0.0, s, 1.0, f), want, 1e-8)
                << int(f) << " at s = " << s;
        }
}

// The Catmull-Rom step is sharper than the box of the same width (its kernel's negative
// lobes are clamped away): it reaches 0 and 1 at |s| = a*/4 with G(a*) = 1/2, a* ≈ 0.6871.
TEST(RefFilterstepKernels, CatmullRomSaturatesInside) {
    EXPECT_EQ(filterstep_centered(0.0, 0.18, 1.0, StepFilter::kCatmullRom), 1.0);
    EXPECT_EQ(filterstep_centered(0.0, -0.18, 1.0, StepFilter::kCatmullRom), 0.0);
    EXPECT_LT(filterstep_centered(0.0, 0.17, 1.0, StepFilter::kCatmullRom), 1.0);
    EXPECT_GT(filterstep_centered(0.0, -0.17, 1.0, StepFilter::kCatmullRom), 0.0);
}

} // namespace
} // namespace sljit::ref
