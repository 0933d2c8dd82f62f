// ctransform kernels for every pair of spaces against runtime/ref/color, bit for bit.
#include "runtime/ref/color.h"
#include "runtime/simd/test_util.h"

namespace sljit::rt::test {
namespace {

using ref::ColorSpace;

constexpr ColorSpace kSpaces[] = {ColorSpace::kRgb, ColorSpace::kHsv, ColorSpace::kHsl,
                                  ColorSpace::kXyz, ColorSpace::kXyY, ColorSpace::kYiq};

class ColorKernelTest : public TargetTest {};

TEST_P(ColorKernelTest, EveryPairIsBitExact) {
    for (ColorSpace from : kSpaces)
        for (ColorSpace to : kSpaces)
            for (bool extremes : {false, true}) {
                Kernel k = find_ctransform_kernel(target(), from, to);
                ASSERT_NE(k, nullptr);
                std::vector<Point> in = sample_points(3, 1500, -0.25f, 1.25f, extremes);
                // Greys and exact hue boundaries exercise the selects' tie rules.
                in.push_back({0.5f, 0.5f, 0.5f});
                in.push_back({1.0f, 0.0f, 0.0f});
                in.push_back({0.0f, 0.0f, 0.0f});
                std::vector<Point> got = run_points(target(), k, in, 3);
                for (size_t i = 0; i < in.size(); ++i) {
                    ref::Vec3<float> want =
                        ref::ctransform(from, to, ref::Vec3<float>{in[i][0], in[i][1], in[i][2]});
                    const float w[3] = {want.x, want.y, want.z};
                    for (int c = 0; c < 3; ++c)
                        ASSERT_TRUE(same_value(got[i][c], w[c]))
                            << int(from) << " -> " << int(to) << " (" << in[i][0] << ", "
                            << in[i][1] << ", " << in[i][2] << ") comp " << c << ": " << got[i][c]
                            << " vs " << w[c];
                }
            }
}

SLJIT_INSTANTIATE_TARGETS(ColorKernelTest);

} // namespace
} // namespace sljit::rt::test
