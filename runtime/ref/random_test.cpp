// random(): range and resolution, determinism for a given key, and statistical independence
// between call sites, lanes (consecutive point indices), loop counts, seeds and components.
#include <cstdint>
#include <functional>
#include <vector>

#include "runtime/ref/noise.h"
#include "runtime/ref/test_util.h"

namespace sljit::ref {
namespace {

template <typename T> class RefRandom : public ::testing::Test {};
TYPED_TEST_SUITE(RefRandom, test::FloatTypes);

constexpr int kSamples = 20000;

// Pearson correlation of two sample sequences.
double correlation(const std::vector<double>& a, const std::vector<double>& b) {
    double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
    const double n = double(a.size());
    for (size_t i = 0; i < a.size(); ++i) {
        sa += a[i], sb += b[i];
        saa += a[i] * a[i], sbb += b[i] * b[i], sab += a[i] * b[i];
    }
    double cov = sab / n - (sa / n) * (sb / n);
    return cov / std::sqrt((saa / n - (sa / n) * (sa / n)) * (sbb / n - (sb / n) * (sb / n)));
}

// For independent uniform samples r has standard error 1/√n (0.007 for n = 20000): a bound of
// 0.035 is five of those, so a failure means a real dependence, not bad luck.
constexpr double kMaxCorrelation = 0.035;

template <typename T>
std::vector<double> stream(const std::function<T(uint32_t)>& draw, int n = kSamples) {
    std::vector<double> out(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i)
        out[size_t(i)] = double(draw(uint32_t(i)));
    return out;
}

TYPED_TEST(RefRandom, RangeAndResolution) {
    using T = TypeParam;
    const uint32_t extremes[] = {0u, 1u, 0x7fffffffu, 0x80000000u, 0xffffffffu};
    for (uint32_t seed : extremes)
        for (uint32_t point : extremes)
            for (uint32_t site : extremes)
                for (uint32_t count : extremes) {
                    T r = random_value<T>(seed, point, site, count);
                    T k = r * T(16777216);
                    ASSERT_TRUE(r >= T(0) && r < T(1) && k == std::floor(k)) << r;
                    Vec3<T> v = random_vec3<T>(seed, point, site, count);
                    for (T c : {v.x, v.y, v.z})
                        ASSERT_TRUE(c >= T(0) && c < T(1));
                }
}

// Determinism: the same key gives the same value however the calls are ordered, so reruns,
// backends and lane widths agree; float and double give the same numbers.
TYPED_TEST(RefRandom, DeterministicForAKey) {
    using T = TypeParam;
    std::vector<T> forward, backward(1000);
    for (uint32_t i = 0; i < 1000; ++i)
        forward.push_back(random_value<T>(42, i, 5, i % 4));
    for (uint32_t i = 1000; i-- > 0;)
        backward[i] = random_value<T>(42, i, 5, i % 4);
    EXPECT_EQ(forward, backward);
    for (uint32_t i = 0; i < 1000; ++i) {
        ASSERT_EQ(double(forward[i]), double(random_value<float>(42, i, 5, i % 4)));
        ASSERT_EQ(random_vec3<T>(42, i, 5, 0).x, random_value<T>(42, i, 5, 0));
    }
}

// Independence of the streams a shader sees: two call sites at the same points, neighbouring
// lanes at one site, successive runs of one site in a loop, two render seeds, and the three
// components of the point form.
TYPED_TEST(RefRandom, StreamsAreUncorrelated) {
    using T = TypeParam;
    auto site = [](uint32_t s) {
        return stream<T>([s](uint32_t i) { return random_value<T>(0, i, s, 0); });
    };
    EXPECT_LT(std::fabs(correlation(site(0), site(1))), kMaxCorrelation) << "call sites 0, 1";
    EXPECT_LT(std::fabs(correlation(site(3), site(11))), kMaxCorrelation) << "call sites 3, 11";
    auto lane = stream<T>([](uint32_t i) { return random_value<T>(0, i, 2, 0); }, kSamples + 1);
    std::vector<double> now(lane.begin(), lane.end() - 1), next(lane.begin() + 1, lane.end());
    EXPECT_LT(std::fabs(correlation(now, next)), kMaxCorrelation) << "lanes i, i + 1";
    auto count = [](uint32_t c) {
        return stream<T>([c](uint32_t i) { return random_value<T>(0, i, 2, c); });
    };
    EXPECT_LT(std::fabs(correlation(count(0), count(1))), kMaxCorrelation) << "counts 0, 1";
    auto seed = [](uint32_t s) {
        return stream<T>([s](uint32_t i) { return random_value<T>(s, i, 2, 0); });
    };
    EXPECT_LT(std::fabs(correlation(seed(1), seed(2))), kMaxCorrelation) << "seeds 1, 2";
    auto comp = [](int k) {
        return stream<T>([k](uint32_t i) {
            Vec3<T> v = random_vec3<T>(7, i, 0, 0);
            return k == 0 ? v.x : (k == 1 ? v.y : v.z);
        });
    };
    EXPECT_LT(std::fabs(correlation(comp(0), comp(1))), kMaxCorrelation) << "components x, y";
    EXPECT_LT(std::fabs(correlation(comp(1), comp(2))), kMaxCorrelation) << "components y, z";
}

// Uniform on [0, 1) and pairwise uniform on the unit square: χ² over 64 cells (63 degrees of
// freedom, mean 63, standard deviation 11.2) of 64000 draws stays below 120, five standard
// deviations up. The pairs are neighbouring lanes, the case a SIMD backend would get wrong.
TYPED_TEST(RefRandom, UniformAloneAndPairwise) {
    using T = TypeParam;
    const int n = 64000;
    std::vector<int> line(64), square(64);
    for (int i = 0; i < n; ++i) {
        T a = random_value<T>(3, uint32_t(i), 9, 0);
        T b = random_value<T>(3, uint32_t(i) + 1, 9, 0);
        ++line[size_t(a * T(64))];
        ++square[size_t(a * T(8)) * 8 + size_t(b * T(8))];
    }
    auto chi2 = [&](const std::vector<int>& bins) {
        double expect = double(n) / 64, sum = 0;
        for (int b : bins)
            sum += (b - expect) * (b - expect) / expect;
        return sum;
    };
    EXPECT_LT(chi2(line), 120.0);
    EXPECT_LT(chi2(square), 120.0);
}

} // namespace
} // namespace sljit::ref
