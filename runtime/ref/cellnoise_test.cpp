// cellnoise, random() and the shared hash: uniformity, constancy on cells, negative cells,
// distinct neighbours, extreme input, and the published constants the hash is built from.
#include <functional>
#include <set>
#include <vector>

#include "runtime/ref/hash.h"
#include "runtime/ref/noise.h"
#include "runtime/ref/test_util.h"

namespace sljit::ref {
namespace {

using test::make_rng;

template <typename T> class RefCellnoise : public ::testing::Test {};
TYPED_TEST_SUITE(RefCellnoise, test::FloatTypes);

// Values are k · 2^-24 for an integer k < 2^24.
template <typename T> bool is_24_bit_unit(T v) {
    T k = v * T(16777216.0);
    return v >= T(0) && v < T(1) && k == std::floor(k);
}

TYPED_TEST(RefCellnoise, ConstantOnEachCellAndIn01) {
    using T = TypeParam;
    auto rng = make_rng();
    std::uniform_int_distribution<int> cell(-1000, 1000);
    std::uniform_real_distribution<double> inside(0.0, 1.0);
    for (int trial = 0; trial < 500; ++trial) {
        int i = cell(rng), j = cell(rng), k = cell(rng), l = cell(rng);
        T c1 = cellnoise(T(i)), c2 = cellnoise(T(i), T(j));
        T c3 = cellnoise(Vec3<T>{T(i), T(j), T(k)}),
          c4 = cellnoise(Vec3<T>{T(i), T(j), T(k)}, T(l));
        Vec3<T> v3 = cellnoise_vec3(Vec3<T>{T(i), T(j), T(k)});
        for (T v : {c1, c2, c3, c4, v3.x, v3.y, v3.z})
            EXPECT_TRUE(is_24_bit_unit(v)) << v;
        for (int s = 0; s < 4; ++s) {
            // Offsets in [0, 1) that stay inside the cell after rounding to T.
            auto in = [&](int base) {
                T x = T(base) + T(inside(rng));
                return x < T(base + 1) ? x : T(base);
            };
            T x = in(i), y = in(j), z = in(k), w = in(l);
            EXPECT_EQ(cellnoise(x), c1);
            EXPECT_EQ(cellnoise(x, y), c2);
            EXPECT_EQ(cellnoise(Vec3<T>{x, y, z}), c3);
            EXPECT_EQ(cellnoise(Vec3<T>{x, y, z}, w), c4);
            EXPECT_EQ(cellnoise_vec3(Vec3<T>{x, y, z}), v3);
        }
    }
}

// Every form, the triple ones component by component: constant on each unit cell, a 24-bit
// value in [0, 1), and mean 0.5. 20000 cells give each mean a standard error of
// (1/√12)/√20000 = 0.002; the bound 0.01 is five of those.
TYPED_TEST(RefCellnoise, EveryFormConstantOnCellsIn01WithMeanHalf) {
    using T = TypeParam;
    using F = std::function<Vec3<T>(T, T, T, T)>;
    auto same3 = [](T v) { return Vec3<T>{v, v, v}; };
    const std::pair<const char*, F> forms[] = {
        {"float 1-D", [&](T x, T, T, T) { return same3(cellnoise(x)); }},
        {"float 2-D", [&](T x, T y, T, T) { return same3(cellnoise(x, y)); }},
        {"float 3-D", [&](T x, T y, T z, T) { return same3(cellnoise(Vec3<T>{x, y, z})); }},
        {"float 4-D", [&](T x, T y, T z, T w) { return same3(cellnoise(Vec3<T>{x, y, z}, w)); }},
        {"triple 1-D", [](T x, T, T, T) { return cellnoise_vec3(x); }},
        {"triple 2-D", [](T x, T y, T, T) { return cellnoise_vec3(x, y); }},
        {"triple 3-D", [](T x, T y, T z, T) { return cellnoise_vec3(Vec3<T>{x, y, z}); }},
        {"triple 4-D", [](T x, T y, T z, T w) { return cellnoise_vec3(Vec3<T>{x, y, z}, w); }},
    };
    auto rng = make_rng();
    std::uniform_int_distribution<int> cell(-1000000, 1000000);
    std::uniform_real_distribution<double> inside(0.0, 1.0);
    // An offset in [0, 1) that stays in the cell after rounding to T (at 10^6, float keeps
    // only 1/16 steps).
    auto in = [&](int base) {
        T x = T(base) + T(inside(rng));
        return x < T(base + 1) ? x : T(base);
    };
    const int n = 20000;
    for (const auto& [name, f] : forms) {
        double sum[3] = {};
        for (int i = 0; i < n; ++i) {
            int a = cell(rng), b = cell(rng), c = cell(rng), d = cell(rng);
            Vec3<T> corner = f(T(a), T(b), T(c), T(d));
            for (T v : {corner.x, corner.y, corner.z}) ASSERT_TRUE(is_24_bit_unit(v)) << name;
            ASSERT_EQ(f(in(a), in(b), in(c), in(d)), corner) << name << " at cell " << a;
            sum[0] += corner.x, sum[1] += corner.y, sum[2] += corner.z;
        }
        for (double s : sum) EXPECT_NEAR(s / n, 0.5, 0.01) << name;
    }
}

TYPED_TEST(RefCellnoise, NegativeCellsUseFloor) {
    using T = TypeParam;
    // (-1, 0] is not one cell: -0.5 and -1e-30 are in cell -1, 0 and -0 in cell 0.
    EXPECT_EQ(cellnoise(T(-0.5)), cellnoise(T(-1)));
    EXPECT_EQ(cellnoise(T(-1e-30)), cellnoise(T(-1)));
    EXPECT_EQ(cellnoise(-T(0)), cellnoise(T(0)));
    EXPECT_NE(cellnoise(T(-0.5)), cellnoise(T(0.5)));
    EXPECT_EQ(cellnoise(T(-2.5), T(-0.1)), cellnoise(T(-3), T(-1)));
    EXPECT_NE(cellnoise(T(-2.5), T(-0.1)), cellnoise(T(-2), T(0)));
    EXPECT_EQ(cellnoise(Vec3<T>{T(-0.1), T(-7.9), T(3.2)}), cellnoise(Vec3<T>{T(-1), T(-8), T(3)}));
}

// Adjacent cells differ: a coincidence has probability 2^-24 per pair, and the pairs checked
// here (a few 10^4, fixed) have none.
TYPED_TEST(RefCellnoise, NeighbouringCellsDiffer) {
    using T = TypeParam;
    for (int i = -5000; i < 5000; ++i)
        EXPECT_NE(cellnoise(T(i)), cellnoise(T(i + 1))) << i;
    for (int i = -40; i < 40; ++i)
        for (int j = -40; j < 40; ++j) {
            T c = cellnoise(T(i), T(j));
            EXPECT_NE(c, cellnoise(T(i + 1), T(j)));
            EXPECT_NE(c, cellnoise(T(i), T(j + 1)));
            Vec3<T> p{T(i), T(j), T(i - j)};
            T c3 = cellnoise(p);
            EXPECT_NE(c3, cellnoise(Vec3<T>{p.x, p.y, p.z + T(1)}));
            EXPECT_NE(cellnoise(p, T(j)), cellnoise(p, T(j + 1)));
        }
}

// Uniform on [0, 1): ten equal bins over 10^5 cells expect 10^4 each with a standard
// deviation of about 95; ±500 is over five of those.
TYPED_TEST(RefCellnoise, Uniform) {
    using T = TypeParam;
    int bins[10] = {};
    double sum = 0;
    const int n = 100000;
    for (int i = 0; i < n; ++i) {
        T v = cellnoise(Vec3<T>{T(i % 47), T(i / 47), T(-3)});
        sum += v;
        ++bins[int(v * T(10))];
    }
    EXPECT_NEAR(sum / n, 0.5, 0.005); // standard error 0.0009
    for (int b : bins)
        EXPECT_NEAR(b, n / 10, 500);
}

// No short period: for every p below 1000 some cell among the first 64 differs from cell + p.
TYPED_TEST(RefCellnoise, NoShortPeriod) {
    using T = TypeParam;
    for (int p = 1; p < 1000; ++p) {
        bool differs = false;
        for (int i = 0; i < 64 && !differs; ++i)
            differs = cellnoise(T(i)) != cellnoise(T(i + p));
        EXPECT_TRUE(differs) << p;
    }
}

TYPED_TEST(RefCellnoise, ExtremeAndNonFiniteCoordinates) {
    using T = TypeParam;
    using L = std::numeric_limits<T>;
    const T extremes[] = {T(1e7),      T(-1e7),       T(1e20),        T(-1e20),      L::max(),
                          L::lowest(), L::infinity(), -L::infinity(), L::quiet_NaN()};
    for (T a : extremes) {
        EXPECT_TRUE(is_24_bit_unit(cellnoise(a))) << a;
        EXPECT_TRUE(is_24_bit_unit(cellnoise(a, T(0.5)))) << a;
        EXPECT_TRUE(is_24_bit_unit(cellnoise(Vec3<T>{a, a, T(2)}))) << a;
        EXPECT_TRUE(is_24_bit_unit(cellnoise(Vec3<T>{a, T(1), T(2)}, a))) << a;
        Vec3<T> v = cellnoise_vec3(Vec3<T>{a, T(1), T(2)}, a);
        EXPECT_TRUE(is_24_bit_unit(v.x) && is_24_bit_unit(v.y) && is_24_bit_unit(v.z));
    }
    for (T bad : {L::quiet_NaN(), L::infinity(), -L::infinity()}) {
        EXPECT_EQ(cellnoise(bad), cellnoise(T(0)));
        EXPECT_EQ(cellnoise(Vec3<T>{T(4), bad, T(5)}), cellnoise(Vec3<T>{T(4), T(0), T(5)}));
    }
    // 1e7 and 1e7 + 1 are different cells in both precisions.
    EXPECT_NE(cellnoise(T(1e7)), cellnoise(T(1e7) + T(1)));
}

TYPED_TEST(RefCellnoise, TriplesUseTheirOwnSeeds) {
    using T = TypeParam;
    Vec3<T> p{T(3.5), T(-2.5), T(9.25)};
    Vec3<T> v = cellnoise_vec3(p);
    EXPECT_EQ(v.x, cellnoise(p));
    EXPECT_NE(v.x, v.y);
    EXPECT_NE(v.y, v.z);
    EXPECT_EQ(cellnoise_vec3(T(2.5)).x, cellnoise(T(2.5)));
    EXPECT_EQ(cellnoise_vec3(T(2.5), T(1.5)).x, cellnoise(T(2.5), T(1.5)));
}

TYPED_TEST(RefCellnoise, RandomIsAPureUniformHash) {
    using T = TypeParam;
    // Same key, same value; each argument changes it.
    const T base = random_value<T>(7, 1000, 3, 0);
    EXPECT_EQ(random_value<T>(7, 1000, 3, 0), base);
    EXPECT_NE(random_value<T>(8, 1000, 3, 0), base);
    EXPECT_NE(random_value<T>(7, 1001, 3, 0), base);
    EXPECT_NE(random_value<T>(7, 1000, 4, 0), base);
    EXPECT_NE(random_value<T>(7, 1000, 3, 1), base);
    Vec3<T> v = random_vec3<T>(7, 1000, 3, 0);
    EXPECT_EQ(v.x, base);
    EXPECT_NE(v.x, v.y);
    EXPECT_NE(v.y, v.z);
    // Uniform over consecutive point indices (as a batch sees them): mean within 0.005
    // (standard error 0.0009 for 10^5 samples), every value a 24-bit fraction, and the
    // float and double forms are the same numbers.
    double sum = 0;
    std::set<float> distinct;
    for (uint32_t i = 0; i < 100000; ++i) {
        T r = random_value<T>(0, i, 12, i % 3);
        ASSERT_TRUE(is_24_bit_unit(r));
        ASSERT_EQ(double(r), double(random_value<float>(0, i, 12, i % 3)));
        sum += r;
        if (i < 1000) distinct.insert(float(r));
    }
    EXPECT_NEAR(sum / 100000, 0.5, 0.005);
    EXPECT_GE(distinct.size(), 995u); // 1000 draws from 2^24 values: ~0.03 expected repeats
}

// MurmurHash3's fmix32, checked against values computed independently (Python, from the
// published algorithm) — the function every backend reimplements.
TEST(RefHash, Fmix32KnownValues) {
    EXPECT_EQ(mix32(0u), 0u);
    EXPECT_EQ(mix32(1u), 0x514e28b7u);
    EXPECT_EQ(mix32(2u), 0x30f4c306u);
    EXPECT_EQ(mix32(0xdeadbeefu), 0x0de5c6a9u);
    EXPECT_EQ(mix32(0xffffffffu), 0x81f16f39u);
    EXPECT_EQ(mix32(0x80000000u), 0x6d3c65a0u);
}

// The seeds are floor(frac(sqrt(p)) · 2^32) for the primes 2 … 23, as hash.h says (double's
// 53 bits leave 20 bits of margin below the 32 used).
TEST(RefHash, SeedsAreSquareRootsOfPrimes) {
    const uint32_t* seeds[3] = {kNoiseSeeds, kCellnoiseSeeds, kRandomSeeds};
    const int primes[9] = {2, 3, 5, 7, 11, 13, 17, 19, 23};
    for (int i = 0; i < 9; ++i) {
        double r = std::sqrt(double(primes[i]));
        double frac = r - std::floor(r);
        EXPECT_EQ(seeds[i / 3][i % 3], uint32_t(std::floor(frac * 4294967296.0))) << primes[i];
    }
}

TEST(RefHash, LatticeCoordinates) {
    EXPECT_EQ(lattice_coord(-0.5f).cell, -1);
    EXPECT_EQ(lattice_coord(-0.5f).frac, 0.5f);
    EXPECT_EQ(lattice_coord(3.0).cell, 3);
    EXPECT_EQ(lattice_coord(3.0).frac, 0.0);
    EXPECT_EQ(lattice_coord(std::numeric_limits<float>::quiet_NaN()).cell, 0);
    EXPECT_EQ(lattice_coord(1e30f).cell, int64_t(1) << 62); // clamped, no overflow
    EXPECT_EQ(lattice_coord(-1e300).cell, -(int64_t(1) << 62));
    EXPECT_EQ(wrap32(-1), 0xffffffffu);
    EXPECT_EQ(wrap32(int64_t(1) << 32), 0u);
    // A tiny negative coordinate: cell -1 with a fraction that rounds to 1.
    EXPECT_EQ(lattice_coord(-1e-30f).cell, -1);
    EXPECT_EQ(lattice_coord(-1e-30f).frac, 1.0f);
}

TEST(RefCellnoiseGolden, FloatValues) {
    // Produced by this implementation (see noise_test.cpp's golden values for why).
    EXPECT_EQ(cellnoise(0.5f), 0x1.44727cp-1f);
    EXPECT_EQ(cellnoise(-0.5f), 0x1.90c508p-3f);
    EXPECT_EQ(cellnoise(Vec3<float>{1.5f, -2.5f, 3.5f}), 0x1.56e4p-6f);
    EXPECT_EQ(random_value<float>(0, 0, 0, 0), 0x1.0b707p-3f);
    EXPECT_EQ(random_value<float>(1, 2, 3, 4), 0x1.d1d0f2p-1f);
}

} // namespace
} // namespace sljit::ref
