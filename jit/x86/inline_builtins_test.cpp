// The built-ins emitted inline (jit/common/inline_builtins.cpp) against the interpreter, bit
// for bit, on edge inputs: ±0, halves, denormals, the smallest normal, huge values, ±inf, NaN.
#include "jit/x86/test_support.h"
#include "tools/grid.h"

#include <bit>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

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
    // fresnel's out arguments, unmasked and under a varying condition (only those lanes written).
    R"(surface fresnels() {
        float kr, kt, k2 = -1, t2 = -1;
        vector R, T;
        fresnel(I, N, s, kr, kt, R, T);
        if (t > 0.5) fresnel(N, I, u, k2, t2);
        Ci = color(kr, kt, k2) + color R;
        Oi = color(T) * t2;
    })",
    "surface refraction() { Ci = color refract(I, N, s); Oi = color refract(normalize(I), normalize(N), 1 / 1.5); }",
    "surface triples() { Ci = clamp(color(s, t, u), color(0), color(1)); Oi = mix(color(s), color(t), color(u, s, t)); }",
    // exp, log and log(x, base): overflow, underflow, denormals, ±inf, NaN; log's clamp of x ≤ 0.
    "surface explog() { Ci = color(exp(s), exp(-t), log(s)); Oi = color(log(t), log(s, t), exp(u * 0.01)); }",
    // sin, cos and tan: the fast path, and the wide lanes (huge, ±inf, NaN) among them.
    "surface trig() { Ci = color(sin(s), cos(s), sin(u)); Oi = color(cos(u), sin(t * 1e-3), cos(t * 1e4)); }",
    // One operand in several regions: each region's calls share their own reduction.
    R"(surface trig_regions() {
        float x = s * 10;
        if (t > 0.5) Ci = color(sin(x), cos(x), 0); else Ci = color(cos(x), tan(x), sin(x));
        Oi = color(sin(x), cos(u), 1);
    })",
    // pow (runtime/ref/pow.h) with every edge pair: zeros, negative bases with integer and
    // non-integer exponents, denormals, infinities, NaN; mod with b = 0; radians, degrees.
    "surface powers() { Ci = color(pow(s, t), pow(t, s), pow(u, 0.5)); Oi = color(pow(s, 3), pow(-2, t), pow(t, -s)); }",
    "surface modulo() { Ci = color(mod(s, t), mod(t, s), mod(u, 0.7)); Oi = color(radians(s), degrees(t), mod(s * 1e7, 3)); }",
    // asin, acos (clamped to [-1, 1]), atan and atan2 with every edge pair: signed zeros,
    // infinities, both zero, NaN.
    "surface inverse_trig() { Ci = color(asin(s), acos(t), atan(s)); Oi = color(atan(s, t), atan(t, s), asin(u * 0.3)); }",
    "surface tangent() { Ci = color(tan(s), tan(u), tan(t * 1e-3)); Oi = color(tan(t * 1e4), tan(1.5707964), 0); }",
    // filterstep: each filter inline (the default is Catmull-Rom), with and without a width,
    // widths of zero, below the bound, infinite and NaN included.
    R"(surface fsteps() {
        Ci = color(filterstep(s, t, u), filterstep(s, t, u, "filter", "box"),
                   filterstep(s, t, u, "filter", "triangle", "width", 2));
        Oi = color(filterstep(0.5, s, t, "filter", "catmull-rom", "width", u),
                   filterstep(t, s, 0.25, "width", 0.5, "filter", "box", "width", s),
                   filterstep(u, t, s, "filter", "triangle"));
    })",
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

// sin, cos and tan over a sweep of arguments, blocks mixing both paths: near multiples of π/2
// (where the reduction cancels), around the fast path's limit, and across [-2e4, 2e4].
TEST_P(InlineBuiltinsTest, TrigBitExactOverItsRange) {
    if (!cpu_has(GetParam())) GTEST_SKIP() << "this CPU has no " << target_name(GetParam());
    std::vector<float> xs;
    for (int q = -7700; q <= 7700; q += 37)
        for (float d : {-1e-3f, 0.0f, 1e-3f}) xs.push_back(float(q * 1.5707963267948966) + d);
    for (float limit : {12000.0f, -12000.0f})
        for (float x = std::nextafter(limit, 0.0f), i = 0; i < 3; ++i, x = std::nextafter(x, 2 * limit))
            xs.push_back(x);
    for (int i = 0; i < 4001; ++i) xs.push_back(-2e4f + 10.0f * float(i) + 0.123f * float(i % 7));
    for (int i = 0; i < 2001; ++i) xs.push_back(std::ldexp(float(i % 97) + 0.5f, i % 30 - 26) * (i % 2 ? -1.0f : 1.0f));
    Batch batch(xs.size());
    auto& s = batch.add("s", 1);
    for (size_t i = 0; i < xs.size(); ++i) s.at(0, i) = xs[i];
    ir::Function fn = compile_shader("surface sweep() { Ci = color(sin(s), cos(s), sin(-s)); Oi = color(cos(-s), tan(s), tan(-s)); }");
    EXPECT_EQ(differential(fn, GetParam(), batch, {}, 0), "");
}

// exp and log over a sweep of arguments covering their whole finite range: exp from below its
// underflow (denormal results) to beyond its overflow by small steps, log over every binade
// (about 25 floats in each).
TEST_P(InlineBuiltinsTest, ExpLogBitExactOverTheirRange) {
    if (!cpu_has(GetParam())) GTEST_SKIP() << "this CPU has no " << target_name(GetParam());
    std::vector<float> xs;
    for (int i = 0; i < 8001; ++i) xs.push_back(-110.0f + 0.025f * float(i) + 1e-4f * float(i % 13));
    for (uint32_t bits = 1; bits < 0x7f800000u; bits += 0x51e1fu) xs.push_back(std::bit_cast<float>(bits));
    Batch batch(xs.size());
    auto& s = batch.add("s", 1);
    for (size_t i = 0; i < xs.size(); ++i) s.at(0, i) = xs[i];
    ir::Function fn = compile_shader("surface sweep() { Ci = color(exp(s), exp(-s), log(s)); Oi = color(log(-s), log(s, 2), exp(s * 1e-3)); }");
    EXPECT_EQ(differential(fn, GetParam(), batch, {}, 0), "");
}

// pow over pairs spanning its range: bases from denormal to huge (both signs), exponents from
// tiny to large (integers among them), results from underflow to overflow.
TEST_P(InlineBuiltinsTest, PowBitExactOverItsRange) {
    if (!cpu_has(GetParam())) GTEST_SKIP() << "this CPU has no " << target_name(GetParam());
    std::vector<std::pair<float, float>> xy;
    for (int i = 0; i < 3001; ++i) {
        const float x = std::ldexp(1.0f + float(i % 61) / 61.0f, i % 300 - 150) * (i % 7 == 3 ? -1.0f : 1.0f);
        const float y = float((i * 37) % 401 - 200) * (i % 3 == 0 ? 1.0f : 0.0173f);
        xy.push_back({x, y});
    }
    for (int i = 0; i < 2001; ++i) xy.push_back({0.9f + 0.0001f * float(i), float(i % 40) * 25.3f - 500.0f});
    Batch batch(xy.size());
    auto& s = batch.add("s", 1);
    auto& t = batch.add("t", 1);
    for (size_t i = 0; i < xy.size(); ++i) {
        s.at(0, i) = xy[i].first;
        t.at(0, i) = xy[i].second;
    }
    ir::Function fn = compile_shader("surface sweep() { Ci = color(pow(s, t), pow(s, -t), pow(-s, t)); Oi = color(pow(t, s), pow(s, 2.5), mod(s, t)); }");
    EXPECT_EQ(differential(fn, GetParam(), batch, {}, 0), "");
}

// asin, acos and atan over their domains (every binade), atan2 over every quadrant.
TEST_P(InlineBuiltinsTest, InverseTrigBitExactOverItsRange) {
    if (!cpu_has(GetParam())) GTEST_SKIP() << "this CPU has no " << target_name(GetParam());
    std::vector<float> xs;
    for (int i = 0; i < 4001; ++i) xs.push_back(-1.0f + 0.0005f * float(i) + 1e-5f * float(i % 7));
    for (uint32_t bits = 1; bits < 0x7f800000u; bits += 0x51e1fu) xs.push_back(std::bit_cast<float>(bits));
    Batch batch(xs.size());
    auto& s = batch.add("s", 1);
    auto& t = batch.add("t", 1);
    for (size_t i = 0; i < xs.size(); ++i) {
        s.at(0, i) = xs[i];
        t.at(0, i) = xs[(i * 7919) % xs.size()] * (i % 2 ? -1.0f : 1.0f);
    }
    ir::Function fn = compile_shader("surface sweep() { Ci = color(asin(s), acos(s), atan(s)); Oi = color(atan(-s), atan(s, t), atan(t, -s)); }");
    EXPECT_EQ(differential(fn, GetParam(), batch, {}, 0), "");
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
