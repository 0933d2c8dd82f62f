// cellnoise and random() kernels against runtime/ref, bit for bit (the hash is integer
// arithmetic, so nothing may differ), on ordinary and extreme inputs.
#include "runtime/ref/noise.h"
#include "runtime/simd/test_util.h"

namespace sljit::rt::test {
namespace {

using V3 = ref::Vec3<float>;

struct CellForm {
    const char* callee;
    int in;
    int out;
    std::function<Point(const Point&)> ref;
};

Point three(const V3& v) {
    return {v.x, v.y, v.z};
}

std::vector<CellForm> cell_forms() {
    return {
        {"cellnoise.f.f", 1, 1, [](const Point& a) { return Point{ref::cellnoise(a[0])}; }},
        {"cellnoise.f.ff", 2, 1, [](const Point& a) { return Point{ref::cellnoise(a[0], a[1])}; }},
        {"cellnoise.f.p", 3, 1,
         [](const Point& a) {
             return Point{ref::cellnoise(V3{a[0], a[1], a[2]})};
         }},
        {"cellnoise.f.pf", 4, 1,
         [](const Point& a) {
             return Point{ref::cellnoise(V3{a[0], a[1], a[2]}, a[3])};
         }},
        {"cellnoise.c.f", 1, 3, [](const Point& a) { return three(ref::cellnoise_vec3(a[0])); }},
        {"cellnoise.p.ff", 2, 3,
         [](const Point& a) { return three(ref::cellnoise_vec3(a[0], a[1])); }},
        {"cellnoise.v.p", 3, 3,
         [](const Point& a) {
             return three(ref::cellnoise_vec3(V3{a[0], a[1], a[2]}));
         }},
        {"cellnoise.c.pf", 4, 3,
         [](const Point& a) {
             return three(ref::cellnoise_vec3(V3{a[0], a[1], a[2]}, a[3]));
         }},
    };
}

class CellnoiseKernelTest : public TargetTest {};

TEST_P(CellnoiseKernelTest, BitExactWithTheReference) {
    for (const CellForm& f : cell_forms()) {
        for (Precision p : {Precision::Exact, Precision::Fast}) {
            Kernel k = find_kernel(target(), f.callee, p);
            ASSERT_NE(k, nullptr) << f.callee;
            for (auto [lo, hi] :
                 {std::pair{-100.0f, 100.0f}, std::pair{-3e9f, 3e9f}, std::pair{-1e20f, 1e20f}}) {
                std::vector<Point> in = sample_points(f.in, 2000, lo, hi, true);
                std::vector<Point> got = run_points(target(), k, in, f.out);
                for (size_t i = 0; i < in.size(); ++i) {
                    Point want = f.ref(in[i]);
                    for (int c = 0; c < f.out; ++c)
                        ASSERT_EQ(got[i][c], want[c]) << f.callee << " at " << in[i][0];
                }
            }
        }
    }
}

TEST_P(CellnoiseKernelTest, RandomIsBitExactWithTheReference) {
    std::mt19937 rng = make_rng();
    std::vector<Point> in(1000, Point(4));
    for (Point& p : in)
        for (float& c : p)
            c = std::bit_cast<float>(uint32_t(rng())); // any bits: uint32 lanes
    for (const char* callee : {"random.f.", "random.c.", "random.p."}) {
        const bool triple = callee[7] != 'f';
        std::vector<Point> got =
            run_points(target(), find_kernel(target(), callee), in, triple ? 3 : 1);
        for (size_t i = 0; i < in.size(); ++i) {
            uint32_t a[4];
            std::memcpy(a, in[i].data(), sizeof a);
            if (triple) {
                ref::Vec3<float> want = ref::random_vec3<float>(a[0], a[1], a[2], a[3]);
                ASSERT_EQ(got[i], (Point{want.x, want.y, want.z}));
            } else {
                ASSERT_EQ(got[i][0], ref::random_value<float>(a[0], a[1], a[2], a[3]));
            }
        }
    }
}

SLJIT_INSTANTIATE_TARGETS(CellnoiseKernelTest);

} // namespace
} // namespace sljit::rt::test
