// spline(): names and knot counts, where each basis interpolates, continuity across segment
// boundaries, clamping of the value, and the triple form.
#include "runtime/ref/spline.h"

#include <vector>

#include "runtime/ref/test_util.h"

namespace sljit::ref {
namespace {

using test::kTightTol;
using test::make_rng;

template <typename T> class RefSpline : public ::testing::Test {};
TYPED_TEST_SUITE(RefSpline, test::FloatTypes);

constexpr SplineBasis kAllBases[] = {SplineBasis::kCatmullRom, SplineBasis::kBezier,
                                     SplineBasis::kBspline, SplineBasis::kHermite,
                                     SplineBasis::kLinear};

template <typename T> T eval(SplineBasis b, T v, const std::vector<T>& k) {
    return spline<T>(b, v, std::span<const T>(k));
}

// Knots 0.5, -1.25, 2, … in a fixed pseudo-random pattern of length n.
template <typename T> std::vector<T> knots(std::size_t n) {
    auto rng = make_rng();
    std::uniform_int_distribution<int> q(-64, 64);
    std::vector<T> k(n);
    for (T& x : k)
        x = T(q(rng)) / T(16);
    return k;
}

TEST(RefSplineNames, BasesStepsAndCounts) {
    EXPECT_EQ(find_spline_basis("catmull-rom"), SplineBasis::kCatmullRom);
    EXPECT_EQ(find_spline_basis("bezier"), SplineBasis::kBezier);
    EXPECT_EQ(find_spline_basis("bspline"), SplineBasis::kBspline);
    EXPECT_EQ(find_spline_basis("hermite"), SplineBasis::kHermite);
    EXPECT_EQ(find_spline_basis("linear"), SplineBasis::kLinear);
    EXPECT_FALSE(find_spline_basis("cubic"));
    EXPECT_FALSE(find_spline_basis(""));
    EXPECT_FALSE(find_spline_basis("Bezier"));
    EXPECT_EQ(kDefaultSplineBasis, SplineBasis::kCatmullRom);
    EXPECT_EQ(spline_step(SplineBasis::kCatmullRom), 1);
    EXPECT_EQ(spline_step(SplineBasis::kBezier), 3);
    EXPECT_EQ(spline_step(SplineBasis::kBspline), 1);
    EXPECT_EQ(spline_step(SplineBasis::kHermite), 2);
    EXPECT_EQ(spline_step(SplineBasis::kLinear), 1);
    for (SplineBasis b : kAllBases)
        for (std::size_t n : {0, 1, 2, 3})
            EXPECT_FALSE(spline_knot_count_valid(b, n));
    EXPECT_TRUE(spline_knot_count_valid(SplineBasis::kCatmullRom, 4));
    EXPECT_TRUE(spline_knot_count_valid(SplineBasis::kCatmullRom, 5));
    EXPECT_TRUE(spline_knot_count_valid(SplineBasis::kBezier, 7));
    EXPECT_FALSE(spline_knot_count_valid(SplineBasis::kBezier, 5));
    EXPECT_FALSE(spline_knot_count_valid(SplineBasis::kBezier, 6));
    EXPECT_TRUE(spline_knot_count_valid(SplineBasis::kHermite, 6));
    EXPECT_FALSE(spline_knot_count_valid(SplineBasis::kHermite, 5));
    EXPECT_TRUE(spline_knot_count_valid(SplineBasis::kLinear, 4));
}

// Catmull-rom passes through f2 at 0, f(n-1) at 1, and every interior knot at the segment
// boundaries seg/nsegs (up to the rounding of a few operations at t = 1).
TYPED_TEST(RefSpline, CatmullRomInterpolatesInteriorKnots) {
    using T = TypeParam;
    for (std::size_t n : {4, 5, 9}) {
        std::vector<T> k = knots<T>(n);
        std::size_t nsegs = n - 3;
        EXPECT_EQ(eval(SplineBasis::kCatmullRom, T(0), k), k[1]);
        EXPECT_NEAR(eval(SplineBasis::kCatmullRom, T(1), k), k[n - 2], T(8) * kTightTol<T>);
        for (std::size_t s = 1; s < nsegs; ++s)
            EXPECT_NEAR(eval(SplineBasis::kCatmullRom, T(s) / T(nsegs), k), k[s + 1],
                        T(8) * kTightTol<T>);
    }
}

TYPED_TEST(RefSpline, BezierInterpolatesEndpointsOfEachSegment) {
    using T = TypeParam;
    std::vector<T> k = knots<T>(7);
    EXPECT_EQ(eval(SplineBasis::kBezier, T(0), k), k[0]);
    EXPECT_NEAR(eval(SplineBasis::kBezier, T(0.5), k), k[3], T(8) * kTightTol<T>);
    EXPECT_NEAR(eval(SplineBasis::kBezier, T(1), k), k[6], T(8) * kTightTol<T>);
    // The middle of a single cubic segment: (k0 + 3k1 + 3k2 + k3)/8.
    std::vector<T> one{T(0), T(1), T(3), T(8)};
    EXPECT_EQ(eval(SplineBasis::kBezier, T(0.5), one), T(2.5)); // (0 + 3 + 9 + 8)/8
}

// Hermite knots are P0, T0, P1, T1, …: the curve passes through the P and its derivative
// with respect to the segment parameter is the T.
TYPED_TEST(RefSpline, HermiteInterpolatesPointsWithTangents) {
    using T = TypeParam;
    std::vector<T> k{T(1), T(4), T(3), T(-2), T(0.5), T(1)};
    EXPECT_EQ(eval(SplineBasis::kHermite, T(0), k), T(1));
    EXPECT_NEAR(eval(SplineBasis::kHermite, T(0.5), k), T(3), T(8) * kTightTol<T>);
    EXPECT_NEAR(eval(SplineBasis::kHermite, T(1), k), T(0.5), T(8) * kTightTol<T>);
    // d/dvalue = T0 · nsegs at value 0 (two segments): central difference, O(h²) error.
    const T h = T(1e-3);
    T slope = (eval(SplineBasis::kHermite, h, k) - eval(SplineBasis::kHermite, T(0), k)) / h;
    EXPECT_NEAR(slope, T(4) * T(2), T(0.05));
}

TYPED_TEST(RefSpline, BsplineReproducesLinesAndConstants) {
    using T = TypeParam;
    // Uniform cubic B-splines reproduce affine data: knots i give x + 1 over [0, 1]·nsegs.
    std::vector<T> line{T(0), T(1), T(2), T(3), T(4), T(5)};
    for (int i = 0; i <= 12; ++i) {
        T v = T(i) / T(12);
        EXPECT_NEAR(eval(SplineBasis::kBspline, v, line), T(1) + v * T(3), T(8) * kTightTol<T>);
    }
}

TYPED_TEST(RefSpline, LinearLerpsInteriorKnots) {
    using T = TypeParam;
    std::vector<T> k{T(9), T(2), T(4), T(0), T(9)};
    EXPECT_EQ(eval(SplineBasis::kLinear, T(0), k), T(2));
    EXPECT_EQ(eval(SplineBasis::kLinear, T(0.25), k), T(3));
    EXPECT_EQ(eval(SplineBasis::kLinear, T(0.5), k), T(4));
    EXPECT_EQ(eval(SplineBasis::kLinear, T(0.75), k), T(2));
    EXPECT_EQ(eval(SplineBasis::kLinear, T(1), k), T(0));
}

// Every basis sums its weights to 1, so constant knots give the constant (hermite: constant
// points with zero tangents).
TYPED_TEST(RefSpline, ConstantKnotsGiveTheConstant) {
    using T = TypeParam;
    for (SplineBasis b : kAllBases) {
        std::vector<T> k(10, T(0.75));
        if (b == SplineBasis::kHermite)
            for (std::size_t i = 1; i < k.size(); i += 2)
                k[i] = T(0);
        for (int i = 0; i <= 20; ++i)
            EXPECT_NEAR(eval(b, T(i) / T(20), k), T(0.75), T(4) * kTightTol<T>) << int(b);
    }
}

// C0 across segment boundaries: the value just below a boundary and the value at it differ
// by at most slope · gap; the knots are bounded by 4, so slopes are below ~100 per unit of
// value for these knot counts.
TYPED_TEST(RefSpline, ContinuousAcrossSegmentBoundaries) {
    using T = TypeParam;
    for (SplineBasis b : kAllBases) {
        std::size_t n = b == SplineBasis::kBezier ? 13 : 12;
        std::vector<T> k = knots<T>(n);
        std::size_t nsegs = (n - 4) / std::size_t(spline_step(b)) + 1;
        for (std::size_t s = 1; s < nsegs; ++s) {
            T at = T(s) / T(nsegs);
            T below = std::nextafter(at, T(0));
            T gap = at - below;
            EXPECT_NEAR(eval(b, below, k), eval(b, at, k), T(100) * gap + T(64) * kTightTol<T>)
                << int(b) << " segment " << s;
        }
    }
}

TYPED_TEST(RefSpline, ValueIsClampedToUnitInterval) {
    using T = TypeParam;
    using L = std::numeric_limits<T>;
    for (SplineBasis b : kAllBases) {
        std::vector<T> k = knots<T>(10);
        T at0 = eval(b, T(0), k), at1 = eval(b, T(1), k);
        EXPECT_EQ(eval(b, T(-0.5), k), at0);
        EXPECT_EQ(eval(b, -L::infinity(), k), at0);
        EXPECT_EQ(eval(b, L::quiet_NaN(), k), at0); // NaN counts as 0
        EXPECT_EQ(eval(b, T(1.5), k), at1);
        EXPECT_EQ(eval(b, L::infinity(), k), at1);
        EXPECT_EQ(eval(b, L::max(), k), at1);
    }
}

TYPED_TEST(RefSpline, TriplesAreComponentwise) {
    using T = TypeParam;
    std::vector<T> kx = knots<T>(7), ky(7), kz(7);
    for (std::size_t i = 0; i < 7; ++i)
        ky[i] = kx[6 - i], kz[i] = kx[i] * T(0.5) - T(1);
    std::vector<Vec3<T>> k3(7);
    for (std::size_t i = 0; i < 7; ++i)
        k3[i] = {kx[i], ky[i], kz[i]};
    for (SplineBasis b : kAllBases)
        for (T v : {T(0), T(0.1), T(0.5), T(0.77), T(1)}) {
            Vec3<T> r = spline<T>(b, v, std::span<const Vec3<T>>(k3));
            EXPECT_EQ(r, (Vec3<T>{eval(b, v, kx), eval(b, v, ky), eval(b, v, kz)}));
        }
}

// An unusable count never reads past the end: fewer than 4 knots give 0, and a count the
// basis cannot use evaluates its longest valid prefix.
TYPED_TEST(RefSpline, InvalidCountsAreSafe) {
    using T = TypeParam;
    std::vector<T> three{T(1), T(2), T(3)};
    EXPECT_EQ(eval(SplineBasis::kCatmullRom, T(0.5), three), T(0));
    EXPECT_EQ(eval(SplineBasis::kLinear, T(0.5), std::vector<T>{}), T(0));
    std::vector<T> five = knots<T>(5);
    std::vector<T> four(five.begin(), five.begin() + 4);
    EXPECT_EQ(eval(SplineBasis::kBezier, T(0.6), five), eval(SplineBasis::kBezier, T(0.6), four));
    EXPECT_EQ(eval(SplineBasis::kHermite, T(1), five), eval(SplineBasis::kHermite, T(1), four));
}

} // namespace
} // namespace sljit::ref

namespace sljit::ref {
namespace {

// The slope of the spline with respect to its value, from one side of `at`, by the
// second-order one-sided difference (3f(b) − 4f(b ∓ h) + f(b ∓ 2h)) / 2h: its error is
// O(h²·f''') plus float rounding eps·|f|/h, both below 1e-2 here with h = 1e-3.
template <typename T> T one_sided_slope(SplineBasis b, const std::vector<T>& k, T at, int side) {
    const T g = T(1e-3) * T(side); // side +1: the points below `at`; -1: above
    return (T(3) * eval(b, at, k) - T(4) * eval(b, at - g, k) + eval(b, at - T(2) * g, k)) /
           (T(2) * g);
}

// C1 across segment boundaries for the bases that have it: Catmull-Rom and B-spline by
// construction, Hermite because neighbouring segments share a point and its tangent. The
// slopes are of order nsegs · (knot step) ≈ 100, so a tolerance of 0.05 + 1e-3 of the slope
// is far below a real kink; linear (C0 only) is checked to have kinks, so the test can fail.
TYPED_TEST(RefSpline, SmoothBasesAreC1AcrossSegmentBoundaries) {
    using T = TypeParam;
    const std::vector<T> k = knots<T>(12);
    for (SplineBasis b : {SplineBasis::kCatmullRom, SplineBasis::kBspline, SplineBasis::kHermite,
                          SplineBasis::kLinear}) {
        const std::size_t nsegs = (k.size() - 4) / std::size_t(spline_step(b)) + 1;
        T worst_jump = 0;
        for (std::size_t s = 1; s < nsegs; ++s) {
            const T at = T(s) / T(nsegs);
            const T left = one_sided_slope(b, k, at, +1), right = one_sided_slope(b, k, at, -1);
            const T jump = std::fabs(left - right);
            worst_jump = std::max(worst_jump, jump);
            if (b != SplineBasis::kLinear) {
                EXPECT_LE(jump, T(0.05) + T(1e-3) * (std::fabs(left) + std::fabs(right)))
                    << int(b) << " segment " << s << ": " << left << " vs " << right;
            }
        }
        if (b == SplineBasis::kLinear) {
            EXPECT_GT(worst_jump, T(1)) << "linear has no kinks?";
        }
    }
}

// The uniform cubic B-spline is C2: second differences agree on both sides of every
// boundary (double only: float rounding over h² = 1e-6 is too coarse to see it).
TEST(RefSplineSmoothness, BsplineIsC2) {
    const std::vector<double> k = knots<double>(10);
    const std::size_t nsegs = k.size() - 3;
    const double h = 1e-3;
    for (std::size_t s = 1; s < nsegs; ++s) {
        const double at = double(s) / double(nsegs);
        auto f = [&](double v) { return eval(SplineBasis::kBspline, v, k); };
        double left = (f(at) - 2 * f(at - h) + f(at - 2 * h)) / (h * h);
        double right = (f(at + 2 * h) - 2 * f(at + h) + f(at)) / (h * h);
        // The one-sided second differences are O(h·f''') off, f''' ≤ nsegs³·|k| ≈ 2000.
        EXPECT_NEAR(left, right, 0.02 * (std::fabs(left) + std::fabs(right)) + 10) << s;
    }
}

} // namespace
} // namespace sljit::ref
