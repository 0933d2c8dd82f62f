// transform, vtransform and ntransform to a named space and from one to another, with the
// names constant: the JIT computes the matrix once per run and calls the matrix form's
// kernel. Every lane must keep the interpreter's bits, and the warnings (unknown spaces,
// spaces RunOptions does not give) must be the interpreter's, in text and in number: for
// every form, tails of every length, lights, two threads, AVX2 and AVX-512.
#include "jit/x86/test_support.h"
#include "tools/grid.h"

#include <algorithm>
#include <thread>

namespace sljit::x86::testing {
namespace {

// Every string form, one space and two, on point, vector and normal; the results of each
// go to their own output so that a wrong one cannot hide behind another.
const char* kEveryForm = R"(
surface every_form(output varying point a = 0, b = 0; output varying vector c = 0, d = 0;
                   output varying normal e = 0, f = 0) {
    a = transform("shader", P);
    b = transform("object", "world", P);
    c = vtransform("object", I);
    d = vtransform("shader", "object", dPdu);
    e = ntransform("world", N + P);
    f = ntransform("world", "shader", N + 0.5 * P);
    Ci = color(xcomp(a), ycomp(c), zcomp(e));
}
)";

// The classic pattern shaders' first line, with a second transform under a varying if.
const char* kPatternStart = R"(
surface pattern_start(float scale = 3) {
    point PP = transform("shader", P) * scale;
    if (s > 0.5) {
        PP = transform("object", "shader", PP);
    }
    Ci = color(xcomp(PP), ycomp(PP), zcomp(PP));
}
)";

// A space named by a parameter is no constant without the link step: that call stays a
// fallback, beside constant ones whose matrices the run caches by call site.
const char* kParameterSpace = R"(
surface parameter_space(string space = "shader") {
    point a = transform(space, P);
    point b = transform("object", P);
    vector c = vtransform(space, "world", I);
    Ci = color(xcomp(a) + xcomp(b), ycomp(a) + ycomp(c), zcomp(b) + zcomp(c));
}
)";

const char* kUnknownSpace = R"(
surface unknown_space() {
    point a = transform("nowhere", P);
    vector b = vtransform("nowhere", "elsewhere", I);
    normal c = ntransform("shader", "elsewhere", N);
    Ci = color(xcomp(a) + ycomp(b), zcomp(c), 1);
}
)";

// A light that transforms its own position: its run state has its own matrices.
const char* kSpaceLight = R"(
light space_light(float intensity = 1) {
    point here = transform("shader", "object", Ps);
    illuminate(point "world" (0, 1, 0)) {
        Cl = intensity * color(xcomp(here), ycomp(here), 1) / (L . L);
    }
}
)";

const char* kLitSurface = R"(
surface lit_surface() {
    point PP = transform("object", P);
    Ci = 0;
    illuminance(PP, N, 1.5) {
        Ci += Cl * (normalize(L) . normalize(N));
    }
}
)";

// Rotation, scale and translation, chosen so that no inverse is exact in float.
interp::RunOptions with_spaces() {
    interp::RunOptions opts;
    opts.spaces["shader"] = {0.8f, 0.6f, 0, 0, -0.6f, 0.8f, 0, 0, 0, 0, 3, 0, 0.25f, -1.5f, 7, 1};
    opts.spaces["object"] = {1.5f, 0, 0.2f, 0, 0.1f, 0.7f, 0, 0, 0, 0.3f, 1.1f, 0, -2, 0.5f, 0.125f, 1};
    opts.spaces["world"] = {0.9f, 0, -0.43589f, 0, 0, 1, 0, 0, 0.43589f, 0, 0.9f, 0, 0, 0, -3, 1};
    return opts;
}

Batch grid(size_t points) { return cli::make_grid<float>(cli::GridSize{points, 1}); }

// What one run gives: its results, errors and warnings.
struct Outcome {
    Batch batch;
    std::vector<std::string> errors, warnings;
};

Outcome on_interpreter(const ir::Function& fn, const Batch& batch, interp::RunOptions opts) {
    Outcome o{batch, {}, {}};
    opts.warnings = &o.warnings;
    o.errors = interp::run(fn, o.batch, opts);
    return o;
}

Outcome on_jit(const Shader& shader, const Batch& batch, interp::RunOptions opts) {
    Outcome o{batch, {}, {}};
    opts.warnings = &o.warnings;
    o.errors = shader.run(o.batch, opts);
    return o;
}

std::string joined(const std::vector<std::string>& lines) {
    std::string s;
    for (const std::string& l : lines) s += " [" + l + "]";
    return s;
}

// The differences between two runs: results bit for bit, errors, warnings in order.
std::string differences(const Outcome& want, const Outcome& got) {
    if (want.errors != got.errors) return "errors differ: interp" + joined(want.errors) + ", jit" + joined(got.errors);
    std::string d = compare_batches(want.batch, got.batch, 0);
    if (want.warnings != got.warnings) d += "warnings differ: interp" + joined(want.warnings) + ", jit" + joined(got.warnings);
    return d;
}

std::unique_ptr<Shader> compiled(const ir::Function& fn, Target t) {
    std::vector<std::string> errors;
    std::unique_ptr<Shader> shader = Shader::compile(fn, t, errors);
    EXPECT_TRUE(shader) << "@" << fn.name << ": " << (errors.empty() ? "" : errors[0]);
    return shader;
}

// The interpreter's and target t's runs of fn on a grid of 1 to 35 points and of 1000.
void expect_agreement(const ir::Function& fn, Target t, const interp::RunOptions& opts) {
    std::unique_ptr<Shader> shader = compiled(fn, t);
    if (!shader) return;
    std::vector<size_t> sizes;
    for (size_t n = 1; n <= 35; ++n) sizes.push_back(n);
    sizes.push_back(1000);
    for (size_t n : sizes) {
        const Batch b = grid(n);
        EXPECT_EQ(differences(on_interpreter(fn, b, opts), on_jit(*shader, b, opts)), "")
            << "@" << fn.name << ", " << n << " points";
    }
}

class SpaceTransform : public ::testing::TestWithParam<Target> {};

TEST_P(SpaceTransform, EveryFormWithGivenSpaces) {
    if (!cpu_has(GetParam())) GTEST_SKIP() << "this CPU has no " << target_name(GetParam());
    for (const char* source : {kEveryForm, kPatternStart}) {
        const ir::Function fn = compile_shader(source);
        ASSERT_TRUE(on_interpreter(fn, grid(3), with_spaces()).warnings.empty());
        expect_agreement(fn, GetParam(), with_spaces());
    }
}

// Spaces RunOptions does not give are the identity, with the interpreter's warning each.
TEST_P(SpaceTransform, EveryFormWithoutSpaces) {
    if (!cpu_has(GetParam())) GTEST_SKIP() << "this CPU has no " << target_name(GetParam());
    const ir::Function fn = compile_shader(kEveryForm);
    ASSERT_EQ(on_interpreter(fn, grid(3), {}).warnings.size(), 3u); // shader, object, world
    expect_agreement(fn, GetParam(), {});
    interp::RunOptions only_world;
    only_world.spaces["world"] = with_spaces().spaces["world"];
    expect_agreement(fn, GetParam(), only_world);
}

TEST_P(SpaceTransform, BesideASpaceNamedByAParameter) {
    if (!cpu_has(GetParam())) GTEST_SKIP() << "this CPU has no " << target_name(GetParam());
    const ir::Function fn = compile_shader(kParameterSpace);
    interp::RunOptions opts = with_spaces();
    expect_agreement(fn, GetParam(), opts);
    opts.params["space"] = "object";
    expect_agreement(fn, GetParam(), opts);
    opts.params["space"] = "nowhere";
    expect_agreement(fn, GetParam(), opts);
}

TEST_P(SpaceTransform, UnknownSpaceWarnsAsTheInterpreter) {
    if (!cpu_has(GetParam())) GTEST_SKIP() << "this CPU has no " << target_name(GetParam());
    const ir::Function fn = compile_shader(kUnknownSpace);
    const std::vector<std::string> expected = {"unknown coordinate system \"nowhere\"",
                                               "unknown coordinate system \"elsewhere\""};
    EXPECT_EQ(on_interpreter(fn, grid(100), with_spaces()).warnings, expected);
    std::unique_ptr<Shader> shader = compiled(fn, GetParam());
    ASSERT_TRUE(shader);
    EXPECT_EQ(on_jit(*shader, grid(100), with_spaces()).warnings, expected);
    expect_agreement(fn, GetParam(), with_spaces());
}

// Each run has its own state, so each thread computes its own matrices from its options.
TEST_P(SpaceTransform, TwoThreadsWithTheirOwnSpaces) {
    if (!cpu_has(GetParam())) GTEST_SKIP() << "this CPU has no " << target_name(GetParam());
    const ir::Function fn = compile_shader(kEveryForm);
    std::unique_ptr<Shader> shader = compiled(fn, GetParam());
    ASSERT_TRUE(shader);
    interp::RunOptions given = with_spaces(), swapped = with_spaces();
    std::swap(swapped.spaces["shader"], swapped.spaces["object"]);
    const Batch b = grid(4100);
    const Outcome want_given = on_interpreter(fn, b, given), want_swapped = on_interpreter(fn, b, swapped);
    for (int round = 0; round < 4; ++round) {
        Outcome got_given, got_swapped;
        std::thread first([&] { got_given = on_jit(*shader, b, given); });
        std::thread second([&] { got_swapped = on_jit(*shader, b, swapped); });
        first.join();
        second.join();
        EXPECT_EQ(differences(want_given, got_given), "");
        EXPECT_EQ(differences(want_swapped, got_swapped), "");
    }
}

// A light's code inlined in the surface's transforms with the light's own run state. The
// light's uniform initializers (here `point "world" (0, 1, 0)`) run once before the first
// block, so its warning comes first in the JIT, as it did through the C++ fallback: the
// warnings are compared as sets.
TEST_P(SpaceTransform, InsideALight) {
    if (!cpu_has(GetParam())) GTEST_SKIP() << "this CPU has no " << target_name(GetParam());
    Group g;
    g.surface = GroupShader{compile_shader(kLitSurface), {}};
    g.lights.push_back(GroupShader{compile_shader(kSpaceLight), {}});
    std::vector<std::string> errors;
    std::unique_ptr<Shader> shader = Shader::compile_group(g, GetParam(), errors);
    ASSERT_TRUE(shader) << (errors.empty() ? "" : errors[0]);
    for (size_t n : {size_t(1), size_t(7), size_t(17), size_t(100)})
        for (const interp::RunOptions& opts : {with_spaces(), interp::RunOptions()}) {
            Outcome want{grid(n), {}, {}}, got{grid(n), {}, {}};
            interp::RunOptions oi = opts, oj = opts;
            oi.warnings = &want.warnings;
            oj.warnings = &got.warnings;
            want.errors = interp::run_group(g, want.batch, oi);
            got.errors = shader->run(got.batch, oj);
            std::sort(want.warnings.begin(), want.warnings.end());
            std::sort(got.warnings.begin(), got.warnings.end());
            EXPECT_EQ(differences(want, got), "") << n << " points";
        }
}

INSTANTIATE_TEST_SUITE_P(Targets, SpaceTransform, ::testing::ValuesIn(kTargets),
                         [](const ::testing::TestParamInfo<Target>& info) { return std::string(target_name(info.param)); });

} // namespace
} // namespace sljit::x86::testing
