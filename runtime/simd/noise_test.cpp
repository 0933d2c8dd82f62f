// noise and pnoise kernels against runtime/ref's float noise, lane by lane: the exact tier
// bit for bit, the fast tier within its stated bound; ranges at extreme inputs.
#include "runtime/ref/noise.h"
#include "runtime/simd/test_util.h"

namespace sljit::rt::test {
namespace {

using V3 = ref::Vec3<float>;

// One callee and its reference: `in` argument components, 1 or 3 result components.
struct NoiseForm {
    const char* callee;
    int in;
    int out;
    std::function<Point(const Point&)> ref;
    int points = 1; // the pnoise points in `in`, each its coordinates then its periods
};

Point one(float v) {
    return {v};
}
Point three(const V3& v) {
    return {v.x, v.y, v.z};
}

std::vector<NoiseForm> noise_forms() {
    return {
        {"noise.f.f", 1, 1, [](const Point& a) { return one(ref::noise(a[0])); }},
        {"noise.f.ff", 2, 1, [](const Point& a) { return one(ref::noise(a[0], a[1])); }},
        {"noise.f.p", 3, 1,
         [](const Point& a) {
             return one(ref::noise(V3{a[0], a[1], a[2]}));
         }},
        {"noise.f.pf", 4, 1,
         [](const Point& a) {
             return one(ref::noise(V3{a[0], a[1], a[2]}, a[3]));
         }},
        {"noise.c.f", 1, 3, [](const Point& a) { return three(ref::noise_vec3(a[0])); }},
        {"noise.p.ff", 2, 3, [](const Point& a) { return three(ref::noise_vec3(a[0], a[1])); }},
        {"noise.v.p", 3, 3,
         [](const Point& a) {
             return three(ref::noise_vec3(V3{a[0], a[1], a[2]}));
         }},
        {"noise.c.pf", 4, 3,
         [](const Point& a) {
             return three(ref::noise_vec3(V3{a[0], a[1], a[2]}, a[3]));
         }},
        {"noise2.f.pp", 6, 2,
         [](const Point& a) {
             return Point{ref::noise(V3{a[0], a[1], a[2]}), ref::noise(V3{a[3], a[4], a[5]})};
         }},
        {"noise3.f.ppp", 9, 3,
         [](const Point& a) {
             return Point{ref::noise(V3{a[0], a[1], a[2]}), ref::noise(V3{a[3], a[4], a[5]}),
                          ref::noise(V3{a[6], a[7], a[8]})};
         }},
        {"pnoise.f.ff", 2, 1, [](const Point& a) { return one(ref::pnoise(a[0], a[1])); }},
        {"pnoise.f.ffff", 4, 1,
         [](const Point& a) { return one(ref::pnoise(a[0], a[1], a[2], a[3])); }},
        {"pnoise.f.pp", 6, 1,
         [](const Point& a) {
             return one(ref::pnoise(V3{a[0], a[1], a[2]}, V3{a[3], a[4], a[5]}));
         }},
        {"pnoise2.f.pppp", 12, 2,
         [](const Point& a) {
             return Point{ref::pnoise(V3{a[0], a[1], a[2]}, V3{a[3], a[4], a[5]}),
                          ref::pnoise(V3{a[6], a[7], a[8]}, V3{a[9], a[10], a[11]})};
         },
         2},
        {"pnoise3.f.pppppp", 18, 3,
         [](const Point& a) {
             return Point{ref::pnoise(V3{a[0], a[1], a[2]}, V3{a[3], a[4], a[5]}),
                          ref::pnoise(V3{a[6], a[7], a[8]}, V3{a[9], a[10], a[11]}),
                          ref::pnoise(V3{a[12], a[13], a[14]}, V3{a[15], a[16], a[17]})};
         },
         3},
        {"pnoise.f.pfpf", 8, 1,
         [](const Point& a) {
             return one(ref::pnoise(V3{a[0], a[1], a[2]}, a[3], V3{a[4], a[5], a[6]}, a[7]));
         }},
        {"pnoise.c.ff", 2, 3, [](const Point& a) { return three(ref::pnoise_vec3(a[0], a[1])); }},
        {"pnoise.c.pp", 6, 3,
         [](const Point& a) {
             return three(ref::pnoise_vec3(V3{a[0], a[1], a[2]}, V3{a[3], a[4], a[5]}));
         }},
        {"pnoise.c.pfpf", 8, 3,
         [](const Point& a) {
             return three(ref::pnoise_vec3(V3{a[0], a[1], a[2]}, a[3], V3{a[4], a[5], a[6]}, a[7]));
         }},
    };
}

// Periods: small integers and fractions (the usual case), below 1 (not periodic), and
// huge or non-finite ones, which take the int64 path.
std::vector<Point> periodic_points(const NoiseForm& f, int count, bool extremes) {
    const int dims = f.in / (2 * f.points);
    std::vector<Point> points = sample_points(f.in, count, -40.0f, 40.0f, extremes);
    std::mt19937 rng = make_rng();
    const float periods[] = {1.0f,
                             2.0f,
                             3.5f,
                             4.0f,
                             7.0f,
                             16.0f,
                             255.9f,
                             0.5f,
                             0.0f,
                             -3.0f,
                             3e7f,
                             1e20f,
                             std::numeric_limits<float>::infinity()};
    std::uniform_int_distribution<size_t> pick(0, std::size(periods) - 1);
    for (Point& p : points)
        for (int g = 0; g < f.points; ++g)
            for (int d = 0; d < dims; ++d)
                p[size_t(2 * dims * g + dims + d)] = periods[pick(rng)];
    return points;
}

std::vector<Point> inputs_for(const NoiseForm& f, int count, bool extremes) {
    if (std::string_view(f.callee).starts_with("pnoise"))
        return periodic_points(f, count, extremes);
    return sample_points(f.in, count, -50.0f, 50.0f, extremes);
}

class NoiseKernelTest : public TargetTest {};

TEST_P(NoiseKernelTest, ExactTierIsBitExactWithTheFloatReference) {
    for (const NoiseForm& f : noise_forms()) {
        Kernel k = find_kernel(target(), f.callee, Precision::Exact);
        ASSERT_NE(k, nullptr) << f.callee;
        for (bool extremes : {false, true}) {
            std::vector<Point> in = inputs_for(f, 3000, extremes);
            std::vector<Point> got = run_points(target(), k, in, f.out);
            int mismatches = 0;
            for (size_t i = 0; i < in.size() && mismatches < 5; ++i) {
                Point want = f.ref(in[i]);
                for (int c = 0; c < f.out; ++c)
                    if (!same_value(got[i][c], want[c])) {
                        ++mismatches;
                        ADD_FAILURE() << f.callee << " point " << i << " comp " << c << ": got "
                                      << got[i][c] << " want " << want[c];
                    }
            }
        }
    }
}

// The fast tier fuses the fade polynomial and the lerps: it rounds differently in a handful
// of unit-sized steps, so it stays within 1e-6 (8 ulps of 1/2 … 1) of the exact tier.
TEST_P(NoiseKernelTest, FastTierWithinItsBound) {
    for (const NoiseForm& f : noise_forms()) {
        Kernel k = find_kernel(target(), f.callee, Precision::Fast);
        ASSERT_NE(k, nullptr) << f.callee;
        std::vector<Point> in = inputs_for(f, 3000, true);
        std::vector<Point> got = run_points(target(), k, in, f.out);
        for (size_t i = 0; i < in.size(); ++i) {
            Point want = f.ref(in[i]);
            for (int c = 0; c < f.out; ++c)
                ASSERT_NEAR(got[i][c], want[c], 1e-6f) << f.callee << " point " << i;
        }
    }
}

TEST_P(NoiseKernelTest, InRangeAndFiniteAtExtremes) {
    for (const NoiseForm& f : noise_forms()) {
        for (Precision p : {Precision::Exact, Precision::Fast}) {
            std::vector<Point> in = inputs_for(f, 500, true);
            for (Point& pt : in)
                for (float& c : pt)
                    c = c * 1e18f; // most coordinates far beyond 2^32 cells
            std::vector<Point> got =
                run_points(target(), find_kernel(target(), f.callee, p), in, f.out);
            for (const Point& r : got)
                for (float v : r) {
                    ASSERT_TRUE(v >= 0.0f && v <= 1.0f) << f.callee << " gave " << v;
                }
        }
    }
}

// Lanes holding NaN, Inf and huge values must not change what the other lanes compute.
TEST_P(NoiseKernelTest, GarbageLanesDoNotDisturbValidOnes) {
    const int w = width(target());
    Kernel k = find_kernel(target(), "pnoise.c.pp", Precision::Exact);
    std::vector<Point> clean = sample_points(6, w, -5.0f, 5.0f, false);
    for (Point& p : clean)
        p[3] = p[4] = p[5] = 4.0f;
    std::vector<Point> mixed = clean;
    const std::vector<float> ex = extreme_values();
    for (int lane = 1; lane < w; lane += 2)
        for (size_t c = 0; c < 6; ++c)
            mixed[size_t(lane)][c] = ex[(size_t(lane) + c) % ex.size()];
    std::vector<Point> a = run_points(target(), k, clean, 3), b = run_points(target(), k, mixed, 3);
    for (int lane = 0; lane < w; lane += 2)
        for (int c = 0; c < 3; ++c)
            EXPECT_TRUE(same_value(a[size_t(lane)][c], b[size_t(lane)][c]));
}

TEST_P(NoiseKernelTest, LatticeIsExactlyOneHalfAndPeriodic) {
    Kernel noise = find_kernel(target(), "noise.f.p");
    Kernel pnoise = find_kernel(target(), "pnoise.f.pp");
    std::vector<Point> lattice = {{0, 0, 0}, {-3, 7, 12}, {1e6f, -2e6f, 5}};
    for (const Point& r : run_points(target(), noise, lattice, 1))
        EXPECT_EQ(r[0], 0.5f);
    std::vector<Point> a = {{0.3f, 1.7f, -2.2f, 4, 4, 4}}, b = {{4.3f, -2.3f, 5.8f, 4, 4, 4}};
    EXPECT_EQ(run_points(target(), pnoise, a, 1)[0][0], run_points(target(), pnoise, b, 1)[0][0]);
}

SLJIT_INSTANTIATE_TARGETS(NoiseKernelTest);

} // namespace
} // namespace sljit::rt::test
