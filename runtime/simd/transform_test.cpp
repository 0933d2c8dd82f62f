// transform, vtransform and ntransform kernels with per-lane matrices (perspective ones
// included) against runtime/ref/transform: the exact tier bit for bit.
#include "runtime/ref/transform.h"
#include "runtime/simd/test_util.h"

#include <algorithm>

namespace sljit::rt::test {
namespace {

using V3 = ref::Vec3<float>;

struct TransformForm {
    const char* callee;
    V3 (*ref)(const ref::Mat4<float>&, const V3&);
};

constexpr TransformForm kForms[] = {{"transform.p.mp", &ref::transform_point<float>},
                                    {"vtransform.v.mv", &ref::transform_vector<float>},
                                    {"ntransform.n.mn", &ref::transform_normal<float>}};

// 16 matrix elements then the triple; one point in eight gets a w column of zeros (a point
// at infinity) so the undivided branch runs too.
std::vector<Point> transform_points(bool extremes) {
    std::vector<Point> points = sample_points(19, 2000, -4.0f, 4.0f, extremes);
    for (size_t i = 0; i < points.size(); i += 8)
        for (int r = 0; r < 4; ++r)
            points[i][size_t(r * 4 + 3)] = 0.0f;
    return points;
}

// Σ|terms| of column k of (x, y, z, 1)·M (no translation for vectors; normals use the
// cofactors, bounded here by products of the 3×3 entries' magnitudes).
float column_magnitude(const Point& a, int k, bool translate) {
    float m = 0.0f;
    for (int r = 0; r < 3; ++r)
        m += std::fabs(a[size_t(16 + r)] * a[size_t(r * 4 + k)]);
    return translate ? m + std::fabs(a[size_t(12 + k)]) : m;
}

float fast_bound(std::string_view callee, const Point& a, int c, float want) {
    const float ulps = 8.0f * std::numeric_limits<float>::epsilon();
    if (callee == "ntransform.n.mn") {
        float m = 0.0f;
        for (int r = 0; r < 3; ++r)
            for (int k = 0; k < 3; ++k)
                m = std::max(m, std::fabs(a[size_t(r * 4 + k)]));
        float n = std::fabs(a[16]) + std::fabs(a[17]) + std::fabs(a[18]);
        return ulps * 2.0f * m * m * n;
    }
    if (callee == "vtransform.v.mv") return ulps * column_magnitude(a, c, false);
    float w = 0.0f;
    for (int r = 0; r < 3; ++r)
        w += a[size_t(16 + r)] * a[size_t(r * 4 + 3)];
    w += a[15];
    if (w == 0.0f) return ulps * column_magnitude(a, c, true);
    return ulps * (column_magnitude(a, c, true) + std::fabs(want) * column_magnitude(a, 3, true)) /
               std::fabs(w) +
           ulps * std::fabs(want);
}

class TransformKernelTest : public TargetTest {};

TEST_P(TransformKernelTest, MatchesTheReference) {
    for (const TransformForm& f : kForms)
        for (Precision p : {Precision::Exact, Precision::Fast})
            for (bool extremes : {false, true}) {
                Kernel k = find_kernel(target(), f.callee, p);
                ASSERT_NE(k, nullptr) << f.callee;
                std::vector<Point> in = transform_points(extremes);
                std::vector<Point> got = run_points(target(), k, in, 3);
                for (size_t i = 0; i < in.size(); ++i) {
                    ref::Mat4<float> m;
                    std::memcpy(m.m, in[i].data(), sizeof m.m);
                    V3 want = f.ref(m, {in[i][16], in[i][17], in[i][18]});
                    const float w[3] = {want.x, want.y, want.z};
                    for (int c = 0; c < 3; ++c) {
                        if (p == Precision::Exact) {
                            ASSERT_TRUE(same_value(got[i][c], w[c]))
                                << f.callee << " point " << i << ": " << got[i][c] << " vs "
                                << w[c];
                        } else if (!extremes) {
                            // Fused dot products (and one reciprocal): each column is off by
                            // a few ulps of the sum of its terms' magnitudes, and the divide
                            // scales that by 1/|w|, plus |result|/|w| times w's own error.
                            ASSERT_LE(std::fabs(got[i][c] - w[c]),
                                      fast_bound(f.callee, in[i], c, w[c]))
                                << f.callee << " point " << i;
                        } else if (std::isfinite(w[c])) {
                            ASSERT_FALSE(std::isnan(got[i][c])) << f.callee << " point " << i;
                        }
                    }
                }
            }
}

SLJIT_INSTANTIATE_TARGETS(TransformKernelTest);

} // namespace
} // namespace sljit::rt::test
