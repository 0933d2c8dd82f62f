// The built-ins emitted inline (jit/common/inline_builtins.cpp) against the interpreter, bit
// for bit, on edge inputs: ±0, halves, denormals, the smallest normal, huge values, ±inf, NaN.
#include "jit/x86/test_support.h"
#include "tools/grid.h"

#include <limits>

namespace sljit::x86::testing {
namespace {

const float kEdges[] = {0.0f, -0.0f, 0.5f, -0.5f, 2.5f, -2.5f, 0.49999997f, 1.0f, -1.0f, 3.75f,
                        1e-40f, -1e-40f, 1.1754944e-38f, 3e19f, -3e19f, 1e30f,
                        std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
                        std::numeric_limits<float>::quiet_NaN()};

// Every pair of edge values in (s, t), u = their sum, and P, N, I built from them.
Batch edge_batch() {
    const size_t n = std::size(kEdges) * std::size(kEdges);
    Batch b(n);
    auto& s = b.add("s", 1);
    auto& t = b.add("t", 1);
    auto& u = b.add("u", 1);
    auto& P = b.add("P", 3);
    auto& N = b.add("N", 3);
    auto& I = b.add("I", 3);
    for (size_t i = 0; i < n; ++i) {
        float a = kEdges[i / std::size(kEdges)], c = kEdges[i % std::size(kEdges)];
        s.at(0, i) = a;
        t.at(0, i) = c;
        u.at(0, i) = a + c;
        float p[3] = {a, c, 1.0f}, nn[3] = {c, 0.25f, a}, ii[3] = {0.5f, a, -c};
        for (int k = 0; k < 3; ++k) {
            P.at(k, i) = p[k];
            N.at(k, i) = nn[k];
            I.at(k, i) = ii[k];
        }
    }
    return b;
}

const char* const kShaders[] = {
    "surface rounding() { Ci = color(round(s), floor(s), ceil(t)); Oi = color(abs(s), sign(t), step(s, t)); }",
    "surface steps() { Ci = color(smoothstep(s, t, u), smoothstep(0, 1, s), clamp(s, t, u)); Oi = mix(Cs, color(s, t, u), t); }",
    "surface roots() { Ci = color(sqrt(s), inversesqrt(t), min(s, t, u)); Oi = color(max(s, t), length(P), distance(P, N)); }",
    "surface directions() { Ci = color normalize(P); Oi = color faceforward(N, I); }",
    "surface more_directions() { Ci = color reflect(I, N); Oi = color faceforward(N, I, P); }",
    "surface triples() { Ci = clamp(color(s, t, u), color(0), color(1)); Oi = mix(color(s), color(t), color(u, s, t)); }",
};

class InlineBuiltinsTest : public ::testing::TestWithParam<Target> {};

TEST_P(InlineBuiltinsTest, BitExactOnEdgeInputs) {
    if (!cpu_has(GetParam())) GTEST_SKIP() << "this CPU has no " << target_name(GetParam());
    const Batch batch = edge_batch();
    for (const char* src : kShaders) {
        ir::Function fn = compile_shader(src);
        EXPECT_EQ(differential(fn, GetParam(), batch, {}, 0), "") << src;
    }
}

INSTANTIATE_TEST_SUITE_P(Targets, InlineBuiltinsTest, ::testing::ValuesIn(kTargets),
                         [](const auto& info) { return std::string(target_name(info.param)); });

} // namespace
} // namespace sljit::x86::testing

namespace sljit::x86::testing {
namespace {

// JitOptions::approximate_math: SLEEF's kernels stand in for the interpreter's libm calls.
// Tolerance 3e-7 relative (4 float ULP at most over [1, 2)): runtime/ABI.md bounds them
// by 2 ULP (3 for tan) against the reference, and the interpreter's libm is within 1 ULP of
// the same correctly rounded value; each result is stored unmodified, so nothing amplifies.
TEST_P(InlineBuiltinsTest, ApproximateMathWithinItsUlpBound) {
    if (!cpu_has(GetParam())) GTEST_SKIP() << "this CPU has no " << target_name(GetParam());
    ir::Function fn = compile_shader(R"(surface sleef(output varying color inverse = 0) {
        float x = (s - 0.5) * 7, y = t * 3 + 0.1;
        Ci = color(sin(x), cos(x), tan(x * 0.2));
        Oi = color(exp(x), log(y), pow(y, x));
        inverse = color(asin(s), acos(t), atan(x, y));
    })");
    std::vector<std::string> errors;
    JitOptions approximate;
    approximate.approximate_math = true;
    auto shader = Shader::compile(fn, GetParam(), errors, approximate);
    ASSERT_TRUE(shader) << (errors.empty() ? "" : errors[0]);
    Batch want = cli::make_grid<float>({29, 11}), got = want;
    ASSERT_TRUE(interp::run(fn, want, {}).empty());
    ASSERT_TRUE(shader->run(got, {}).empty());
    EXPECT_EQ(compare_batches(want, got, 3e-7), "");
}

} // namespace
} // namespace sljit::x86::testing
