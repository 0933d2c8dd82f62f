// spline kernels for every basis, float and triple knots, valid and invalid knot counts,
// against runtime/ref/spline: the exact tier bit for bit, the fast tier within its bound.
#include "runtime/ref/spline.h"
#include "runtime/simd/test_util.h"

namespace sljit::rt::test {
namespace {

using ref::SplineBasis;

constexpr SplineBasis kBases[] = {SplineBasis::kCatmullRom, SplineBasis::kBezier,
                                  SplineBasis::kBspline, SplineBasis::kHermite,
                                  SplineBasis::kLinear};

// One point: the value then `count` knots of `comps` components; values reach outside
// [0, 1] and every fourth point carries an extreme value somewhere.
std::vector<Point> spline_points(int count, int comps, bool extremes) {
    std::vector<Point> points = sample_points(1 + count * comps, 1500, -10.0f, 10.0f, extremes);
    std::mt19937 rng = make_rng();
    std::uniform_real_distribution<float> value(-0.25f, 1.25f);
    for (Point& p : points)
        if (std::isfinite(p[0])) p[0] = value(rng);
    return points;
}

// Evaluates ref::spline for one point.
Point reference(SplineBasis b, int comps, const Point& p) {
    const size_t n = (p.size() - 1) / size_t(comps);
    if (comps == 1) return {ref::spline<float>(b, p[0], std::span<const float>(p.data() + 1, n))};
    std::vector<ref::Vec3<float>> knots(n);
    for (size_t k = 0; k < n; ++k)
        knots[k] = {p[1 + 3 * k], p[2 + 3 * k], p[3 + 3 * k]};
    ref::Vec3<float> r = ref::spline<float>(b, p[0], std::span<const ref::Vec3<float>>(knots));
    return {r.x, r.y, r.z};
}

class SplineKernelTest : public TargetTest {};

TEST_P(SplineKernelTest, ExactTierIsBitExact) {
    for (SplineBasis b : kBases)
        for (int comps : {1, 3})
            for (int count : {3, 4, 5, 7, 8, 10, 13}) {
                SplineKernel k = find_spline_kernel(target(), b, comps == 3);
                ASSERT_NE(k, nullptr);
                for (bool extremes : {false, true}) {
                    std::vector<Point> in = spline_points(count, comps, extremes);
                    std::vector<Point> got = run_points(target(), k, in, comps, uint32_t(count));
                    for (size_t i = 0; i < in.size(); ++i) {
                        Point want = reference(b, comps, in[i]);
                        for (int c = 0; c < comps; ++c)
                            ASSERT_TRUE(same_value(got[i][c], want[c]))
                                << "basis " << int(b) << " count " << count << " value " << in[i][0]
                                << ": got " << got[i][c] << " want " << want[c];
                    }
                }
            }
}

// The fast tier folds the divisor into the basis and fuses Horner's steps: with knots in
// [-10, 10] it stays within 2e-5 (a few ulps of the largest intermediate, 6·10·|M|).
TEST_P(SplineKernelTest, FastTierWithinItsBound) {
    for (SplineBasis b : kBases)
        for (int comps : {1, 3}) {
            const int count = 10;
            SplineKernel k = find_spline_kernel(target(), b, comps == 3, Precision::Fast);
            std::vector<Point> in = spline_points(count, comps, false);
            std::vector<Point> got = run_points(target(), k, in, comps, uint32_t(count));
            for (size_t i = 0; i < in.size(); ++i) {
                Point want = reference(b, comps, in[i]);
                for (int c = 0; c < comps; ++c)
                    ASSERT_NEAR(got[i][c], want[c], 2e-5f);
            }
        }
}

// With extreme knots and values the fast tier may round differently, but gives no NaN where
// the reference is a number.
TEST_P(SplineKernelTest, FastTierHasNoNaNWhereTheReferenceIsFinite) {
    for (SplineBasis b : kBases)
        for (int comps : {1, 3}) {
            const int count = 8;
            SplineKernel k = find_spline_kernel(target(), b, comps == 3, Precision::Fast);
            std::vector<Point> in = spline_points(count, comps, true);
            std::vector<Point> got = run_points(target(), k, in, comps, uint32_t(count));
            for (size_t i = 0; i < in.size(); ++i) {
                Point want = reference(b, comps, in[i]);
                for (int c = 0; c < comps; ++c)
                    if (std::isfinite(want[c])) {
                        ASSERT_FALSE(std::isnan(got[i][c])) << "basis " << int(b);
                    }
            }
        }
}

SLJIT_INSTANTIATE_TARGETS(SplineKernelTest);

} // namespace
} // namespace sljit::rt::test
