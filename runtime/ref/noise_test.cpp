// Property tests of gradient noise and pnoise: range, mean, lattice values, continuity,
// periodicity, decorrelated triples, and extreme or non-finite coordinates.
#include "runtime/ref/noise.h"

#include <algorithm>
#include <array>
#include <functional>
#include <vector>

#include "runtime/ref/hash.h"
#include "runtime/ref/test_util.h"

namespace sljit::ref {
namespace {

using test::make_rng;

template <typename T> class RefNoise : public ::testing::Test {};
TYPED_TEST_SUITE(RefNoise, test::FloatTypes);

// Every float-valued noise form, as a function of four coordinates (extra ones ignored).
template <typename T> using Noise4 = std::function<T(T, T, T, T)>;

template <typename T> std::vector<std::pair<int, Noise4<T>>> noise_forms() {
    return {
        {1, [](T x, T, T, T) { return noise(x); }},
        {2, [](T x, T y, T, T) { return noise(x, y); }},
        {3,
         [](T x, T y, T z, T) {
             return noise(Vec3<T>{x, y, z});
         }},
        {4,
         [](T x, T y, T z, T w) {
             return noise(Vec3<T>{x, y, z}, w);
         }},
        {1, [](T x, T, T, T) { return noise_vec3(x).y; }},
        {2, [](T x, T y, T, T) { return noise_vec3(x, y).z; }},
        {3,
         [](T x, T y, T z, T) {
             return noise_vec3(Vec3<T>{x, y, z}).y;
         }},
        {4,
         [](T x, T y, T z, T w) {
             return noise_vec3(Vec3<T>{x, y, z}, w).z;
         }},
        // Non-periodic periods (floor < 1) and huge periods behave like noise.
        {1, [](T x, T, T, T) { return pnoise(x, T(0.5)); }},
        {3,
         [](T x, T y, T z, T) {
             return pnoise(Vec3<T>{x, y, z}, Vec3<T>{T(7), T(0), T(9)});
         }},
        {4,
         [](T x, T y, T z, T w) {
             return pnoise_vec3(Vec3<T>{x, y, z}, w, Vec3<T>{T(3), T(4), T(5)}, T(6)).x;
         }},
    };
}

// The sample mean over N points spread over many cells: per-point standard deviation is
// about 0.1 (1-D: 0.2), and points share cells, so with ≥ 2000 cells visited the mean's
// standard error is below 0.005; 0.02 is four of those.
TYPED_TEST(RefNoise, RangeAndMean) {
    using T = TypeParam;
    // Sampled extremes must reach well outside the middle: a wrong (too small) scale would
    // show here. PRMan's measured ranges for comparison: 1-D 0.21–0.78, 2-D 0.09–0.91,
    // 3-D 0.06–0.95, 4-D 0.03–0.96.
    const double kMinSpread[5] = {0, 0.3, 0.25, 0.25, 0.2};
    auto rng = make_rng();
    std::uniform_real_distribution<double> coord(-1000.0, 1000.0);
    for (auto& [dims, f] : noise_forms<T>()) {
        const int n = 40000;
        double sum = 0, lo = 1, hi = 0;
        for (int i = 0; i < n; ++i) {
            T v = f(T(coord(rng)), T(coord(rng)), T(coord(rng)), T(coord(rng)));
            ASSERT_GE(v, T(0));
            ASSERT_LE(v, T(1));
            sum += v;
            lo = std::min(lo, double(v));
            hi = std::max(hi, double(v));
        }
        EXPECT_NEAR(sum / n, 0.5, 0.02) << dims << "-D";
        EXPECT_LT(lo, 0.5 - kMinSpread[dims]) << dims << "-D";
        EXPECT_GT(hi, 0.5 + kMinSpread[dims]) << dims << "-D";
    }
}

// Every component of every triple form of noise and pnoise (the forms above check one
// component each) stays in [0, 1] with mean 0.5. With 20000 points spread over ±1000 (distinct
// cells almost always) and a per-point standard deviation below 0.15 (noise.cpp), the mean's
// standard error is about 0.001; 0.01 is ten of those.
TYPED_TEST(RefNoise, EveryComponentOfEveryTripleFormInRangeWithMeanHalf) {
    using T = TypeParam;
    using V = Vec3<T>;
    using F = std::function<V(T, T, T, T)>;
    const std::pair<const char*, F> forms[] = {
        {"noise 1-D", [](T x, T, T, T) { return noise_vec3(x); }},
        {"noise 2-D", [](T x, T y, T, T) { return noise_vec3(x, y); }},
        {"noise 3-D",
         [](T x, T y, T z, T) {
             return noise_vec3(V{x, y, z});
         }},
        {"noise 4-D",
         [](T x, T y, T z, T w) {
             return noise_vec3(V{x, y, z}, w);
         }},
        {"pnoise 1-D", [](T x, T, T, T) { return pnoise_vec3(x, T(5)); }},
        {"pnoise 2-D", [](T x, T y, T, T) { return pnoise_vec3(x, y, T(3), T(8)); }},
        {"pnoise 3-D",
         [](T x, T y, T z, T) {
             return pnoise_vec3(V{x, y, z}, V{T(2), T(6), T(4)});
         }},
        {"pnoise 4-D",
         [](T x, T y, T z, T w) {
             return pnoise_vec3(V{x, y, z}, w, V{T(7), T(3), T(5)}, T(2));
         }},
    };
    auto rng = make_rng();
    std::uniform_real_distribution<double> coord(-1000.0, 1000.0);
    const int n = 20000;
    for (const auto& [name, f] : forms) {
        double sum[3] = {};
        for (int i = 0; i < n; ++i) {
            V v = f(T(coord(rng)), T(coord(rng)), T(coord(rng)), T(coord(rng)));
            for (T c : {v.x, v.y, v.z}) ASSERT_TRUE(c >= T(0) && c <= T(1)) << name << " " << c;
            sum[0] += v.x, sum[1] += v.y, sum[2] += v.z;
        }
        for (int k = 0; k < 3; ++k)
            EXPECT_NEAR(sum[k] / n, 0.5, 0.01) << name << " component " << k;
    }
}

TYPED_TEST(RefNoise, ExactlyHalfOnTheIntegerLattice) {
    using T = TypeParam;
    const T ints[] = {T(0), T(1), T(-1), T(7), T(-13), T(1000), T(-65536), T(1e7), T(-1e7)};
    for (auto& [dims, f] : noise_forms<T>())
        for (T a : ints)
            for (T b : {T(0), T(-3), T(12)})
                EXPECT_EQ(f(a, b, -b, a), T(0.5)) << dims << "-D at " << a << ", " << b;
    EXPECT_EQ(pnoise(Vec3<T>{T(5), T(-6), T(7)}, Vec3<T>{T(4), T(4), T(4)}), T(0.5));
    EXPECT_EQ(noise_vec3(T(3), T(-4)), (Vec3<T>{T(0.5), T(0.5), T(0.5)}));
}

// Lipschitz continuity, across cell boundaries too: the raw noise has a bounded gradient
// (fade' ≤ 15/8 times gradients of length ≤ √5), so a step of h moves it by at most ~10·h.
TYPED_TEST(RefNoise, ContinuousAcrossCells) {
    using T = TypeParam;
    const T h = T(1) / T(1024);
    for (auto& [dims, f] : noise_forms<T>())
        for (int i = -20; i <= 20; ++i) {
            T x = T(i) + T(0.25) * T(dims);
            T y = T(i) * T(0.5);
            T base = f(T(i), y, -y, x);
            EXPECT_NEAR(f(T(i) - h, y, -y, x), base, T(10) * h) << dims << "-D at " << i;
            EXPECT_NEAR(f(T(i) + h, y, -y, x), base, T(10) * h) << dims << "-D at " << i;
        }
}

TYPED_TEST(RefNoise, PeriodicNoiseRepeatsExactly) {
    using T = TypeParam;
    auto rng = make_rng();
    // Coordinates on a 1/256 grid in [-64, 64): x + k·P is then exact in float.
    std::uniform_int_distribution<int> grid(-64 * 256, 64 * 256 - 1);
    auto pick = [&] { return T(grid(rng)) / T(256); };
    for (T period : {T(1), T(2), T(3), T(5), T(7.9), T(16)}) {
        const T p = std::floor(period);
        for (int trial = 0; trial < 50; ++trial) {
            T x = pick(), y = pick(), z = pick(), w = pick();
            for (int k : {-3, -1, 1, 2, 5}) {
                T s = T(k) * p;
                EXPECT_EQ(pnoise(x + s, period), pnoise(x, period));
                EXPECT_EQ(pnoise(x + s, y, period, period), pnoise(x, y, period, period));
                EXPECT_EQ(pnoise(x, y + s, period, period), pnoise(x, y, period, period));
                Vec3<T> pp{period, period, period};
                EXPECT_EQ(pnoise(Vec3<T>{x, y + s, z}, pp), pnoise(Vec3<T>{x, y, z}, pp));
                EXPECT_EQ(pnoise(Vec3<T>{x, y, z}, w + s, pp, period),
                          pnoise(Vec3<T>{x, y, z}, w, pp, period));
                EXPECT_EQ(pnoise_vec3(Vec3<T>{x + s, y, z - s}, pp),
                          pnoise_vec3(Vec3<T>{x, y, z}, pp));
            }
        }
    }
    // Period 1: every cell uses the same gradient.
    EXPECT_EQ(pnoise(T(0.25), T(1)), pnoise(T(17.25), T(1)));
    EXPECT_EQ(pnoise(T(0.25), T(1)), pnoise(T(-17.75), T(1)));
}

TYPED_TEST(RefNoise, UnwrappedDimensionsOfPnoiseAreNoise) {
    using T = TypeParam;
    const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
    for (T x : {T(0.3), T(-5.7), T(123.25)}) {
        for (T p : {T(0), T(0.99), T(-4), nan, inf})
            EXPECT_EQ(pnoise(x, p), noise(x)) << p;
        EXPECT_EQ(pnoise(Vec3<T>{x, T(1.5), -x}, T(2.5), Vec3<T>{T(0), T(0.5), T(-1)}, T(0)),
                  noise(Vec3<T>{x, T(1.5), -x}, T(2.5)));
        // A period beyond every non-negative cell used does not change the value.
        T ax = std::fabs(x);
        EXPECT_EQ(pnoise(ax, ax + T(0.5), T(1e6), T(1e6)), noise(ax, ax + T(0.5)));
    }
}

// The three components use different seeds: component 0 is the float form; across many
// points the components are uncorrelated (|r| < 0.05: with 20000 samples over thousands of
// cells the standard error of r is about 0.01). Two components can coincide by chance: right
// at a lattice plane the noise has one dimension less and fewer distinct gradient dot
// products, so an equal pair turns up about once in 10^5 points; allow 10 in 20000.
TYPED_TEST(RefNoise, TriplesAreDecorrelated) {
    using T = TypeParam;
    auto rng = make_rng();
    std::uniform_real_distribution<double> coord(-500.0, 500.0);
    const int n = 20000;
    double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
    int equal = 0;
    for (int i = 0; i < n; ++i) {
        Vec3<T> p{T(coord(rng)), T(coord(rng)), T(coord(rng))};
        Vec3<T> v = noise_vec3(p);
        ASSERT_EQ(v.x, noise(p));
        equal += v.x == v.y || v.y == v.z || v.x == v.z;
        double a = v.y, b = v.z;
        sx += a, sy += b, sxx += a * a, syy += b * b, sxy += a * b;
    }
    double cov = sxy / n - (sx / n) * (sy / n);
    double r = cov / std::sqrt((sxx / n - (sx / n) * (sx / n)) * (syy / n - (sy / n) * (sy / n)));
    EXPECT_LT(std::fabs(r), 0.05);
    EXPECT_LE(equal, 10);
    EXPECT_EQ(noise_vec3(T(0.3)).x, noise(T(0.3)));
    EXPECT_EQ(noise_vec3(T(0.3), T(0.6)).x, noise(T(0.3), T(0.6)));
    EXPECT_EQ(noise_vec3(Vec3<T>{T(1.3), T(2.5), T(3.7)}, T(0.2)).x,
              noise(Vec3<T>{T(1.3), T(2.5), T(3.7)}, T(0.2)));
}

TYPED_TEST(RefNoise, ExtremeAndNonFiniteCoordinates) {
    using T = TypeParam;
    using L = std::numeric_limits<T>;
    const T extremes[] = {T(1e7),           T(-1e7),        T(1e7) + T(0.5), T(-1e7) - T(0.5),
                          T(1e20),          T(-1e20),       L::max(),        L::lowest(),
                          L::infinity(),    -L::infinity(), L::quiet_NaN(),  L::denorm_min(),
                          -L::denorm_min(), T(-1e-30)};
    for (auto& [dims, f] : noise_forms<T>())
        for (T a : extremes)
            for (T b : {T(0.37), a}) {
                T v = f(a, b, T(0.5), a);
                EXPECT_TRUE(std::isfinite(v)) << dims << "-D " << a;
                EXPECT_GE(v, T(0));
                EXPECT_LE(v, T(1));
            }
    // Non-finite coordinates are treated as 0.
    for (T bad : {L::quiet_NaN(), L::infinity(), -L::infinity()}) {
        EXPECT_EQ(noise(bad), T(0.5));
        EXPECT_EQ(noise(bad, T(0.3)), noise(T(0), T(0.3)));
        EXPECT_EQ(noise(Vec3<T>{T(0.2), bad, T(0.7)}), noise(Vec3<T>{T(0.2), T(0), T(0.7)}));
        EXPECT_EQ(noise(Vec3<T>{T(0.2), T(0.4), T(0.7)}, bad),
                  noise(Vec3<T>{T(0.2), T(0.4), T(0.7)}, T(0)));
        EXPECT_EQ(pnoise(bad, T(0.6), T(4), T(4)), pnoise(T(0), T(0.6), T(4), T(4)));
    }
    // Beyond 2^24 (float) or 2^53 (double) every value is a lattice point.
    EXPECT_EQ(noise(T(1e20)), T(0.5));
    EXPECT_EQ(noise(Vec3<T>{T(-1e20), T(3e19), T(1e38)}), T(0.5));
}

// The double version is the reference for the float one: both evaluate the same formulas,
// so away from huge coordinates they agree to float rounding (a few 1e-7 of the output).
TYPED_TEST(RefNoise, FloatAgreesWithDouble) {
    auto rng = make_rng();
    std::uniform_real_distribution<float> coord(-50.0f, 50.0f);
    for (int i = 0; i < 2000; ++i) {
        float x = coord(rng), y = coord(rng), z = coord(rng), w = coord(rng);
        EXPECT_NEAR(noise(x), noise(double(x)), 2e-6);
        EXPECT_NEAR(noise(x, y), noise(double(x), double(y)), 2e-6);
        EXPECT_NEAR(noise(Vec3<float>{x, y, z}), noise(Vec3<double>{x, y, z}), 2e-6);
        EXPECT_NEAR(noise(Vec3<float>{x, y, z}, w), noise(Vec3<double>{x, y, z}, double(w)), 2e-6);
    }
}

// The definition is complete as documented: 3-D noise written again from noise.cpp's
// comments, the way a SIMD backend would (shared x- and xy-level hashes, Perlin's
// branch-free gradient selection instead of the table), gives the same bits.
float documented_noise3(float x, float y, float z) {
    LatticeCoord<float> cx = lattice_coord(x), cy = lattice_coord(y), cz = lattice_coord(z);
    auto grad = [](uint32_t h, float dx, float dy, float dz) {
        h &= 15u;
        float u = h < 8 ? dx : dy;
        float v = h < 4 ? dy : (h == 12 || h == 14 ? dx : dz);
        return ((h & 1) ? -u : u) + ((h & 2) ? -v : v);
    };
    auto fade = [](float t) { return ((t * t) * t) * (t * (t * 6.0f - 15.0f) + 10.0f); };
    auto lerp = [](float t, float a, float b) { return a + t * (b - a); };
    uint32_t ix = wrap32(cx.cell), iy = wrap32(cy.cell), iz = wrap32(cz.cell);
    float fx = cx.frac, fy = cy.frac, fz = cz.frac;
    uint32_t hx[2] = {hash_step(kNoiseSeeds[0], ix), hash_step(kNoiseSeeds[0], ix + 1)};
    float n[2][2][2];
    for (int b = 0; b < 2; ++b)
        for (int a = 0; a < 2; ++a) {
            uint32_t hxy = hash_step(hx[a], iy + uint32_t(b));
            for (int c = 0; c < 2; ++c)
                n[c][b][a] = grad(hash_step(hxy, iz + uint32_t(c)), a ? fx - 1 : fx,
                                  b ? fy - 1 : fy, c ? fz - 1 : fz);
        }
    float u = fade(fx), v = fade(fy), w = fade(fz);
    float r = lerp(w, lerp(v, lerp(u, n[0][0][0], n[0][0][1]), lerp(u, n[0][1][0], n[0][1][1])),
                   lerp(v, lerp(u, n[1][0][0], n[1][0][1]), lerp(u, n[1][1][0], n[1][1][1])));
    float out = 0.5f + float(0.4824) * r;
    return std::min(std::max(out, 0.0f), 1.0f);
}

TEST(RefNoiseDefinition, IndependentFloat3DMatchesBitForBit) {
    auto rng = make_rng();
    std::uniform_real_distribution<float> coord(-300.0f, 300.0f);
    for (int i = 0; i < 20000; ++i) {
        float x = coord(rng), y = coord(rng), z = coord(rng);
        ASSERT_EQ(noise(Vec3<float>{x, y, z}), documented_noise3(x, y, z)) << x << " " << y;
    }
    for (float x : {-1e-30f, 1e7f + 0.5f, -1e20f, 0.0f, -0.0f})
        EXPECT_EQ(noise(Vec3<float>{x, 0.25f, -x}), documented_noise3(x, 0.25f, -x));
}

// Regression values for the float definition, which every backend reproduces bit for bit.
// They were produced by this implementation; a change here changes rendered images, so it
// must be deliberate (and the backends' tests follow).
TEST(RefNoiseGolden, FloatValues) {
    struct Golden {
        float x, y, z, w;
        float n1, n2, n3, n4;
    };
    const Golden golden[] = {
        {0x1p-1f, 0x1p-1f, 0x1p-1f, 0x1p-1f, //
         0x1.87b02ep-2f, 0x1.54af5p-1f, 0x1.84817p-2f, 0x1.d65c92p-2f},
        {0x1.4p+0f, -0x1.6p+1f, 0x1.cp+1f, -0x1p-3f, //
         0x1.51feb4p-2f, 0x1.368af4p-2f, 0x1.0d71fcp-1f, 0x1.87ab0ap-2f},
        {-0x1.d33334p+2f, 0x1.066666p+2f, -0x1.333334p-1f, 0x1.3cccccp+3f, //
         0x1.c7f9fcp-2f, 0x1.3a838cp-1f, 0x1.a3c0cp-2f, 0x1.96c688p-2f},
        {0x1.edd2f2p+6f, -0x1.472916p+9f, 0x1.0624dep-10f, 0x1.535c28p+5f, //
         0x1.218228p-2f, 0x1.07b52ep-1f, 0x1.1524b4p-1f, 0x1.1f2178p-1f},
        {-0x1.0624dep-10f, 0x1.ff7ceep-1f, -0x1.f44p+9f, 0x1.e84808p+19f, //
         0x1.0078d8p-1f, 0x1.00821cp-1f, 0x1.3d605p-1f, 0x1.c6b788p-2f},
    };
    for (const Golden& g : golden) {
        EXPECT_EQ(noise(g.x), g.n1) << g.x;
        EXPECT_EQ(noise(g.x, g.y), g.n2) << g.x << ", " << g.y;
        EXPECT_EQ(noise(Vec3<float>{g.x, g.y, g.z}), g.n3);
        EXPECT_EQ(noise(Vec3<float>{g.x, g.y, g.z}, g.w), g.n4);
    }
}

} // namespace
} // namespace sljit::ref
