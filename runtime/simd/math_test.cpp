// The SLEEF-based math kernels against runtime/ref/math.h's float functions (glibc's or
// sljit's own algorithms inside), lane by lane in ULPs, and SL's edge-case rules exactly.
#include "runtime/ref/math.h"
#include "runtime/simd/test_util.h"

namespace sljit::rt::test {
namespace {

struct MathForm {
    const char* callee;
    int arity;
    std::function<float(float, float)> ref;
    float lo, hi; // the ordinary domain sampled
};

std::vector<MathForm> math_forms() {
    return {
        {"sin.f.f", 1, [](float x, float) { return std::sin(x); }, -1e4f, 1e4f},
        {"cos.f.f", 1, [](float x, float) { return std::cos(x); }, -1e4f, 1e4f},
        {"tan.f.f", 1, [](float x, float) { return std::tan(x); }, -1e4f, 1e4f},
        {"asin.f.f", 1, [](float x, float) { return ref::safe_asin(x); }, -1.2f, 1.2f},
        {"acos.f.f", 1, [](float x, float) { return ref::safe_acos(x); }, -1.2f, 1.2f},
        {"atan.f.f", 1, [](float x, float) { return std::atan(x); }, -1e3f, 1e3f},
        {"atan.f.ff", 2, [](float y, float x) { return ref::safe_atan2(y, x); }, -10.0f, 10.0f},
        {"exp.f.f", 1, [](float x, float) { return std::exp(x); }, -100.0f, 100.0f},
        {"log.f.f", 1, [](float x, float) { return ref::safe_log(x); }, -1.0f, 1e6f},
        {"log.f.ff", 2, [](float x, float b) { return ref::safe_log(x, b); }, 0.0f, 100.0f},
        {"pow.f.ff", 2, [](float x, float y) { return ref::safe_pow(x, y); }, -4.0f, 8.0f},
        {"sqrt.f.f", 1, [](float x, float) { return ref::safe_sqrt(x); }, -10.0f, 1e6f},
        {"inversesqrt.f.f", 1, [](float x, float) { return ref::safe_inversesqrt(x); }, -1.0f,
         1e6f},
    };
}

// Bounds against the float reference, whose library functions are within about 1 ULP of the
// true value themselves: SLEEF's 1.0-ULP functions then differ by at most 2 (3 for the
// compositions log(x, base) and tan near its poles), the 3.5-ULP ones by 5 (7). sqrt and
// the exact inversesqrt are correctly rounded, hence identical; the fast inversesqrt (Newton
// steps on the hardware estimate until float precision) is within 8 ULP.
uint32_t bound(std::string_view callee, Precision p) {
    const bool fast = p == Precision::Fast;
    if (callee == "sqrt.f.f") return 0;
    if (callee == "inversesqrt.f.f") return fast ? 8 : 0;
    if (callee == "log.f.ff" || callee == "tan.f.f") return fast ? 7 : 3;
    if (callee == "exp.f.f") return 2; // 1.0-ULP SLEEF in both tiers
    // The reference's own asin, atan and atan2 (runtime/ref/inverse_trig.h) are within 2.1
    // ULP (2.35 for atan2), its pow within 1.35 over these ranges (pow.h): one more.
    if (callee == "pow.f.ff") return 3;
    if (callee == "asin.f.f" || callee == "acos.f.f" || callee == "atan.f.f" || callee == "atan.f.ff")
        return fast ? 6 : 3;
    return fast ? 5 : 2;
}

class MathKernelTest : public TargetTest {};

TEST_P(MathKernelTest, WithinTheStatedUlpsOfTheFloatReference) {
    for (const MathForm& f : math_forms()) {
        for (Precision p : {Precision::Exact, Precision::Fast}) {
            Kernel k = find_kernel(target(), f.callee, p);
            ASSERT_NE(k, nullptr) << f.callee;
            for (bool extremes : {false, true}) {
                std::vector<Point> in = sample_points(f.arity, 4000, f.lo, f.hi, extremes);
                std::vector<Point> got = run_points(target(), k, in, 1);
                for (size_t i = 0; i < in.size(); ++i) {
                    float want = f.ref(in[i][0], f.arity == 2 ? in[i][1] : 0.0f);
                    ASSERT_LE(ulp_distance(got[i][0], want), bound(f.callee, p))
                        << f.callee << (p == Precision::Fast ? " fast" : " exact") << " ("
                        << in[i][0] << (f.arity == 2 ? ", " + std::to_string(in[i][1]) : "")
                        << "): got " << got[i][0] << " want " << want;
                }
            }
        }
    }
}

// SPEC.md's edge cases, which SLEEF alone would not give.
TEST_P(MathKernelTest, EdgeCasesFollowSl) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    auto eval = [&](const char* callee, Point args) {
        return run_points(target(), find_kernel(target(), callee), {args}, 1)[0][0];
    };
    EXPECT_EQ(eval("sqrt.f.f", {-4.0f}), 0.0f);
    EXPECT_EQ(eval("sqrt.f.f", {nan}), 0.0f);
    EXPECT_EQ(eval("inversesqrt.f.f", {0.0f}), 0.0f);
    EXPECT_EQ(eval("pow.f.ff", {-2.0f, 0.5f}), 0.0f);
    EXPECT_EQ(eval("pow.f.ff", {-2.0f, 3.0f}), -8.0f);
    EXPECT_EQ(eval("pow.f.ff", {nan, 0.0f}), 1.0f);
    EXPECT_EQ(eval("pow.f.ff", {0.0f, -1.0f}), 0.0f);
    EXPECT_EQ(eval("acos.f.f", {2.0f}), 0.0f);
    EXPECT_EQ(eval("asin.f.f", {-7.0f}), ref::safe_asin(-1.0f));
    EXPECT_EQ(eval("log.f.f", {0.0f}), ref::safe_log(0.0f));
    EXPECT_EQ(eval("log.f.ff", {8.0f, 1.0f}), 0.0f);
    EXPECT_EQ(eval("atan.f.ff", {0.0f, -0.0f}), 0.0f);
    EXPECT_EQ(eval("atan.f.ff", {-0.0f, -0.0f}), 0.0f);
}

TEST_P(MathKernelTest, UnknownCalleesAreNull) {
    EXPECT_EQ(find_kernel(target(), "sin.f.ff"), nullptr);
    EXPECT_EQ(find_kernel(target(), "nosuch.f.f"), nullptr);
    EXPECT_EQ(find_kernel(target(), "sin"), nullptr);
    EXPECT_EQ(find_kernel(target(), ""), nullptr);
    EXPECT_EQ(find_kernel(target(), "noise.x.p"), nullptr);
    EXPECT_NE(find_kernel(target(), "noise.v.p"), nullptr);
}

SLJIT_INSTANTIATE_TARGETS(MathKernelTest);

} // namespace
} // namespace sljit::rt::test
