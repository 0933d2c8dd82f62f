// Every kernel of every lookup, on every compiled target this CPU runs: garbage (NaN, Inf,
// huge, denormal values and random bit patterns) on the odd lanes must leave the even lanes'
// results bit for bit as they are with ordinary inputs there.
#include <algorithm>

#include "runtime/simd/test_util.h"

namespace sljit::rt::test {
namespace {

constexpr size_t kComponents = 64; // more than any kernel reads (spline: 1 + 8·3 here)
constexpr uint32_t kKnots = 8;

struct AnyKernel {
    std::string what;
    Kernel kernel = nullptr;
    SplineKernel spline = nullptr;
};

std::vector<AnyKernel> every_kernel(Target t) {
    std::vector<AnyKernel> all;
    for (Precision p : {Precision::Exact, Precision::Fast}) {
        for (std::string_view name : kernel_names(t))
            all.push_back({std::string(name), find_kernel(t, name, p), nullptr});
        for (int b = 0; b < 5; ++b)
            for (bool triple : {false, true})
                all.push_back({"spline " + std::to_string(b), nullptr,
                               find_spline_kernel(t, ref::SplineBasis(b), triple, p)});
        for (int f = 0; f < 4; ++f) {
            all.push_back({"filterstep " + std::to_string(f),
                           find_filterstep_kernel(t, ref::StepFilter(f), p), nullptr});
            all.push_back({"filterstep centered " + std::to_string(f),
                           find_filterstep_centered_kernel(t, ref::StepFilter(f), p), nullptr});
        }
        for (int a = 0; a < 6; ++a)
            for (int b = 0; b < 6; ++b)
                all.push_back({"ctransform " + std::to_string(a) + " " + std::to_string(b),
                               find_ctransform_kernel(t, ref::ColorSpace(a), ref::ColorSpace(b), p),
                               nullptr});
    }
    return all;
}

class LanesTest : public TargetTest {};

TEST_P(LanesTest, GarbageLanesDoNotDisturbValidOnes) {
    const size_t w = size_t(width(target()));
    std::mt19937 rng = make_rng();
    std::uniform_real_distribution<float> ordinary(0.05f, 3.0f);
    const std::vector<float> ex = extreme_values();
    struct alignas(64) Block {
        float f[kComponents * 16];
    };
    auto clean = std::make_unique<Block>(), dirty = std::make_unique<Block>();
    auto out_clean = std::make_unique<Block>(), out_dirty = std::make_unique<Block>();
    const std::vector<AnyKernel> kernels = every_kernel(target());
    ASSERT_GT(kernels.size(), 100u);
    for (const AnyKernel& k : kernels) {
        ASSERT_TRUE(k.kernel || k.spline) << k.what;
        for (size_t i = 0; i < kComponents * w; ++i) {
            // Mostly small values, some past the thresholds where SLEEF's trigonometry
            // changes its argument reduction (125, 39000).
            const float large[] = {110.0f, 200.0f, 5e4f, -3e6f};
            clean->f[i] = rng() % 8 == 0 ? large[rng() % 4] : ordinary(rng);
            const size_t lane = i % w;
            if (lane % 2 == 0)
                dirty->f[i] = clean->f[i];
            else
                dirty->f[i] = (i / w) % 3 == 2 ? std::bit_cast<float>(uint32_t(rng()))
                                               : ex[size_t(rng()) % ex.size()];
        }
        std::fill(std::begin(out_clean->f), std::end(out_clean->f), 0.0f);
        std::fill(std::begin(out_dirty->f), std::end(out_dirty->f), 0.0f);
        if (k.spline) {
            k.spline(clean->f, out_clean->f, kKnots);
            k.spline(dirty->f, out_dirty->f, kKnots);
        } else {
            k.kernel(clean->f, out_clean->f);
            k.kernel(dirty->f, out_dirty->f);
        }
        for (size_t c = 0; c < 3; ++c)
            for (size_t lane = 0; lane < w; lane += 2)
                ASSERT_EQ(std::bit_cast<uint32_t>(out_clean->f[c * w + lane]),
                          std::bit_cast<uint32_t>(out_dirty->f[c * w + lane]))
                    << k.what << " component " << c << " lane " << lane;
        // Nothing beyond the three result components is written.
        for (size_t i = 3 * w; i < kComponents * w; ++i)
            ASSERT_EQ(out_dirty->f[i], 0.0f) << k.what;
    }
}

TEST_P(LanesTest, WidthMatchesTheTarget) {
    const int expected[] = {8, 16, 4};
    EXPECT_EQ(width(target()), expected[int(target())]);
    EXPECT_TRUE(target_compiled(target()));
}

SLJIT_INSTANTIATE_TARGETS(LanesTest);

} // namespace
} // namespace sljit::rt::test
