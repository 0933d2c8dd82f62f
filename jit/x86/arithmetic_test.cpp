// Straight-line arithmetic and batch in/out with tails, against the float interpreter,
// bit for bit (same operations in the same order, nothing fused).
#include "jit/x86/test_support.h"
#include "tools/grid.h"

namespace sljit::x86::testing {
namespace {

class ArithmeticTest : public ::testing::TestWithParam<Target> {
protected:
    void SetUp() override {
        if (!cpu_has(GetParam())) GTEST_SKIP() << "this CPU has no " << target_name(GetParam());
    }
    void check(const std::string& source, size_t w, size_t h) {
        ir::Function fn = compile_shader(source);
        Batch grid = cli::make_grid<float>({w, h});
        EXPECT_EQ(differential(fn, GetParam(), grid, {}, 0), "") << source;
    }
};

TEST_P(ArithmeticTest, FloatsAndTriples) {
    const char* src = R"(surface t(float Kd = 0.5; color tint = color(1, 0.5, 0.25)) {
        float a = s * Kd + t / 3;
        float b = (a - u) * (v + 1) / (s - 0.5);
        point q = P * a + point(b, -b, 1);
        Ci = tint * color(q) + Cs * (1 - a);
        Oi = Os * (q . N) + color(P ^ N);
    })";
    for (size_t w : {13u, 1u, 16u}) check(src, w, w == 1 ? 1 : 7);
}

TEST_P(ArithmeticTest, DivisionByZeroIsZero) {
    check("surface t() { Ci = color(1 / (s - s), -2 / (t - t), s / 0); }", 5, 3);
}

TEST_P(ArithmeticTest, MatricesAndComparisons) {
    const char* src = R"(surface t() {
        matrix m = matrix(1, s, 0, 0,  0, 1, t, 0,  0, 0, 1, 0,  s, t, 1, 1);
        matrix n = m * m;
        float k = comp(n, 3, 0) + comp(n, 1, 2);
        Ci = color(k, s < t ? 1 : 0, min(s, t));
        Oi = color(max(s, 0.3), step(0.5, s), s == t ? 1 : 0);
    })";
    check(src, 13, 7);
}

INSTANTIATE_TEST_SUITE_P(Targets, ArithmeticTest, ::testing::ValuesIn(kTargets),
                         [](const auto& info) { return std::string(target_name(info.param)); });

} // namespace
} // namespace sljit::x86::testing
