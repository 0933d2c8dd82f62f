// Straight-line arithmetic and batch in/out with tails, against the float interpreter,
// bit for bit (same operations in the same order, nothing fused).
#include "jit/x86/test_support.h"
#include "tools/grid.h"

#include <limits>
#include <random>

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

// Seeded random inputs, a fifth of them special (±0, ±inf, NaN, denormals, huge), through
// every pure operator the IR has: the vector ops against the interpreter's scalar ones.
TEST_P(ArithmeticTest, EveryOperatorOnRandomInputs) {
    const char* src = R"(surface ops() {
        float a = s, b = t, c = u;
        float q = a / b, m = min(a, b), M = max(b, c);
        float cmp = (a < b ? 1 : 0) + (a <= c ? 2 : 0) + (b > c ? 4 : 0) + (a >= b ? 8 : 0)
                  + (a == b ? 16 : 0) + (a != c ? 32 : 0) + ((a < b && b < c) || !(a > c) ? 64 : 0);
        point p = point(a, b, c), r = point(c, a, b);
        matrix x = matrix(a, b, c, 1,  b, c, a, 0,  c, a, b, 0,  0, 0, 1, a);
        matrix y = x * x;
        Ci = color(q + m, M - cmp, -a * (b - c)) + color(p ^ r) + color(p . r);
        Oi = color(comp(y, 0, 1), comp(y, 3, 3), comp(y, 2, 0)) + (p == r ? color(1) : color(0));
    })";
    ir::Function fn = compile_shader(src);
    const float inf = std::numeric_limits<float>::infinity();
    const float specials[] = {0.0f, -0.0f, inf, -inf, std::numeric_limits<float>::quiet_NaN(),
                              1e-42f, -3e-39f, 3e38f, -2e30f, 1.0f};
    std::mt19937 rng(2024);
    std::uniform_real_distribution<float> uniform(-4.0f, 4.0f);
    Batch b(301);
    for (const char* name : {"s", "t", "u"}) {
        auto& v = b.add(name, 1);
        for (size_t i = 0; i < b.count(); ++i)
            v.at(0, i) = rng() % 5 == 0 ? specials[rng() % std::size(specials)] : uniform(rng);
    }
    b.add("P", 3);
    EXPECT_EQ(differential(fn, GetParam(), b, {}, 0), "");
}

INSTANTIATE_TEST_SUITE_P(Targets, ArithmeticTest, ::testing::ValuesIn(kTargets),
                         [](const auto& info) { return std::string(target_name(info.param)); });

} // namespace
} // namespace sljit::x86::testing
