// Random programs through every backend: each generated shader must compile (checker,
// lowering, every pass with the IR verifier on), run on the float and double interpreters
// and agree with double within tolerance, agree with the unoptimized IR exactly (a share),
// and agree with every JIT target this build and CPU have. Also tests the harness itself.
#include "tests/randgen/differential.h"
#include "tests/randgen/generator.h"
#include "tests/randgen/minimize.h"

#include "frontend/pipeline.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace sljit::randgen {
namespace {

constexpr uint64_t kSeedsPerChunk = 25;
constexpr uint64_t kChunks = 12; // 300 programs; each chunk is one ctest of about a second

TEST(RandgenGenerator, SameSeedSameProgram) {
    GenOptions a;
    a.seed = 42;
    EXPECT_EQ(generate_shader(a), generate_shader(a));
    GenOptions b = a;
    b.seed = 43;
    EXPECT_NE(generate_shader(a), generate_shader(b));
}

// What the generator promises to cover, over a modest number of seeds.
TEST(RandgenGenerator, CoversTheLanguage) {
    std::string all;
    for (uint64_t seed = 1; seed <= 40; ++seed) {
        GenOptions g;
        g.seed = seed;
        g.lights = lit_seed(seed);
        all += generate_shader(g);
    }
    for (const char* form :
         {"while (", "for (", "break", "continue", "return", "extern ", "output ", "uniform ",
          "varying ", " ? ", " ^ ", " . ", "&&", "||", "!", "+=", "-=", "*=", "/=", "setcomp(",
          "comp(", "xcomp(", "setxcomp(", "point \"", "color \"", "matrix (", "spline(", "noise(",
          "pnoise(", "cellnoise(", "random()", "smoothstep(", "filterstep(", "mix(", "clamp(",
          "transform(", "ctransform(", "fresnel(", "[", "mod(", "pow(", "illuminance (P)",
          "illuminance (P, ", "illuminance (\"", "lightsource(", "diffuse(", "specular(", "ambient()"}) {
        EXPECT_NE(all.find(form), std::string::npos) << "no program uses " << form;
    }
}

class RandgenChunk : public testing::TestWithParam<uint64_t> {};

TEST_P(RandgenChunk, AllBackendsAgree) {
    DiffOptions options;
    double max_error = 0;
    size_t ill = 0, lanes = 0;
    std::vector<std::string> jits;
    for (uint64_t k = 0; k < kSeedsPerChunk; ++k) {
        GenOptions g;
        g.seed = GetParam() * kSeedsPerChunk + k + 1;
        g.lights = options.lights = lit_seed(g.seed);
        std::string source = generate_shader(g);
        options.compare_unoptimized = g.seed % 4 == 0;
        options.link = link_seed(g.seed);
        DiffResult r = run_differential(source, options);
        EXPECT_TRUE(r.compiled) << "seed " << g.seed;
        std::string problems;
        for (const std::string& p : r.problems) problems += "\n  " + p;
        EXPECT_TRUE(r.problems.empty()) << "seed " << g.seed << " (sljit_randgen --print " << g.seed
                                        << " shows the shader):" << problems;
        max_error = std::max(max_error, r.max_float_error);
        ill += r.ill_conditioned;
        lanes += r.lanes;
        if (jits.empty()) jits = r.jit_run;
    }
    std::string targets;
    for (const std::string& j : jits) targets += " " + j;
    std::printf("seeds %llu..%llu: float vs double max scaled error %.3g, %zu of %zu lanes "
                "ill-conditioned, JIT targets:%s\n",
                static_cast<unsigned long long>(GetParam() * kSeedsPerChunk + 1),
                static_cast<unsigned long long>((GetParam() + 1) * kSeedsPerChunk), max_error, ill,
                lanes, targets.empty() ? " none" : targets.c_str());
    // Conditioning exclusions must stay rare, or the comparison would prove little (a few
    // whole programs of rounding noise in 25 already make 10%; measured 0–12% per chunk).
    EXPECT_LT(double(ill), 0.25 * double(lanes));
}

INSTANTIATE_TEST_SUITE_P(Seeds, RandgenChunk, testing::Range<uint64_t>(0, kChunks));

TEST(RandgenHarness, ReportsACompileError) {
    DiffResult r = run_differential("surface bad() { Ci = nosuchfunction(P); }", {});
    EXPECT_FALSE(r.compiled);
    ASSERT_FALSE(r.problems.empty());
    EXPECT_NE(r.problems[0].find("nosuchfunction"), std::string::npos);
}

// cellnoise of a coordinate scaled far up changes cell under a 1e-6 nudge: on the left
// of the grid those lanes are set aside as ill-conditioned instead of failing the float
// comparison; the right is smooth and compared.
// Every form of illuminance over the harness's lights, with categories and lightsource():
// the float interpreter agrees with the double one, and each JIT target with it.
TEST(RandgenHarness, RunsALitProgram) {
    DiffOptions lit;
    lit.lights = true;
    DiffResult r = run_differential(
        "surface lit(output varying float out_f = 0) {\n"
        "    normal Nf = faceforward(normalize(N), I);\n"
        "    color c = 0;\n"
        "    illuminance (P) c += Cl;\n"
        "    illuminance (\"key\", P, Nf, PI / 2) { c += Cl * (normalize(L) . Nf); lightsource(\"__nondiffuse\", out_f); }\n"
        "    illuminance (\"-spot\", P + 0.1 * Nf, Nf, 0.7) if (s > 0.5) c += 0.5 * Cl;\n"
        "    Ci = c + diffuse(Nf) + specular(Nf, -normalize(I), 0.2) + ambient();\n"
        "}", lit);
    EXPECT_TRUE(r.compiled);
    std::string problems;
    for (const std::string& p : r.problems) problems += "\n  " + p;
    EXPECT_TRUE(r.problems.empty()) << problems;
    EXPECT_LT(r.ill_conditioned, r.lanes);
}

// The link folds the return to uniform and every store to Ci away: Ci keeps its 0, as in the
// generic run, and is no missing output (seed 9007621).
TEST(RandgenHarness, LinkedAwayOutputKeepsItsValue) {
    DiffOptions linked;
    linked.link = true;
    DiffResult r = run_differential(
        "surface gone(string k = \"world\") { if (k != \"camera\") return; Ci = s; }", linked);
    EXPECT_TRUE(r.compiled);
    EXPECT_TRUE(r.problems.empty()) << r.problems[0];
}

TEST(RandgenHarness, SetsAsideIllConditionedLanes) {
    DiffResult r = run_differential(
        "surface chaos() { Ci = s < 0.3 ? color cellnoise(P * 1e6) : color (s); }", {});
    EXPECT_TRUE(r.problems.empty()) << r.problems[0];
    EXPECT_GT(r.ill_conditioned, 0u);
    EXPECT_LE(r.ill_conditioned, 3 * r.lanes / 9); // the three columns with s < 0.3
}

// filterstep(dv, dv, du) is 0 in double and 3e-8 in float, which normalize() makes a unit
// vector: only moving du and dv shows those lanes ill-conditioned (randgen seed 7100246).
TEST(RandgenHarness, SetsAsideResidueOfTheGridSteps) {
    DiffResult r = run_differential(
        "surface residue() { Ci = s < 0.3 ? color normalize(vector filterstep(dv, dv, du,\n"
        "    \"filter\", \"box\")) : color (s); }", {});
    EXPECT_TRUE(r.problems.empty()) << r.problems[0];
    EXPECT_EQ(r.ill_conditioned, 3 * r.lanes / 9); // the three columns with s < 0.3
}

// The hue of an hsv -> hsl round trip equals its input only up to rounding, and clamp()
// compares the two: moving the inputs moves both alike, moving the call's result shows the
// lanes (seed 9007672).
TEST(RandgenHarness, SetsAsideARoundTripComparedWithItsInput) {
    DiffResult r = run_differential(
        "surface trip() { color c = clamp(Os, color (0.05), color (1));\n"
        "    Ci = s > 0.6 ? clamp(Os, ctransform(\"hsv\", \"hsl\", c), color (0.8, 0.43, 0.38))\n"
        "                 : color (s); }", {});
    EXPECT_TRUE(r.problems.empty()) << r.problems[0];
    EXPECT_GT(r.ill_conditioned, 0u);
    EXPECT_LE(r.ill_conditioned, 3 * r.lanes / 9); // within the three columns with s > 0.6
}

// A program whose outputs are mostly rounding noise is left out of float vs double as a
// whole: the dot product of a cross product with one of its factors is 0 plus noise.
TEST(RandgenHarness, SetsAsideAChaoticProgram) {
    DiffResult r = run_differential(
        "surface noisy() { vector a = vector (s, t, 1) * 3.7, b = P * 1.3;\n"
        "    Ci = ((a ^ b) . b) > 0 ? 1 : 0; }", {});
    EXPECT_TRUE(r.problems.empty()) << r.problems[0];
    EXPECT_EQ(r.ill_conditioned, r.lanes);
}

TEST(RandgenHarness, SmoothProgramIsWellConditioned) {
    DiffResult r = run_differential(
        "surface smooth(float k = 0.5) { Ci = color (sin(s * 3 + k), noise(P * 2), t * t); }", {});
    EXPECT_TRUE(r.problems.empty());
    EXPECT_EQ(r.ill_conditioned, 0u);
    EXPECT_GT(r.max_float_error, 0.0); // float and double really differ, a little
    EXPECT_LT(r.max_float_error, 1e-5);
}

TEST(RandgenMinimize, KeepsOnlyWhatTheFailureNeeds) {
    std::string source = "a\nb\nneedle\nc\nd\ne\nkeep\nf\n";
    std::string small = minimize(source, [](const std::string& s) {
        return s.find("needle") != std::string::npos && s.find("keep") != std::string::npos;
    });
    EXPECT_EQ(small, "needle\nkeep\n");
}

// On a real program with "still compiles and still calls pnoise" as the failure, the
// result compiles, calls pnoise and is much shorter.
TEST(RandgenMinimize, ShrinksAGeneratedProgram) {
    std::string source;
    for (uint64_t seed = 1; source.find("pnoise(") == std::string::npos; ++seed) {
        GenOptions g;
        g.seed = seed;
        g.statements = 10;
        source = generate_shader(g);
    }
    auto compiles_with_pnoise = [](const std::string& s) {
        CompileOptions co;
        co.lower = false;
        return s.find("pnoise(") != std::string::npos && compile_source("m.sl", s, co)->ok();
    };
    std::string small = minimize(source, compiles_with_pnoise);
    EXPECT_TRUE(compiles_with_pnoise(small));
    EXPECT_LT(small.size() * 3, source.size());
}

} // namespace
} // namespace sljit::randgen
