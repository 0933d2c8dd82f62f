// Message passing between the stages of a group on the x86 JIT (jit/common/stage_messages.h)
// against the float interpreter's run_group, lane by lane and bit for bit: a surface reading
// its displacement, an atmosphere reading the surface and the displacement, earlier stages
// reading the constants of later ones, lightsource() and a light's surface() in a group of
// three stages; uniform and varying parameters under varying control, absent parameters and
// ones of another type; what is still refused says so.
#include "jit/interp/test_util.h"
#include "jit/x86/test_support.h"

#include <cmath>

namespace sljit::x86 {
namespace {

using interp::testing::num;
using interp::testing::text_shader;
using interp::testing::tree_shader;
using testing::compare_batches;
using testing::kTargets;

// A tilted patch in front of the eye: P, N, I, s and t differ on every lane.
Batch patch(size_t n) {
    Batch b(n);
    auto& P = b.add("P", 3);
    auto& N = b.add("N", 3);
    auto& I = b.add("I", 3);
    auto& s = b.add("s", 1);
    auto& t = b.add("t", 1);
    for (size_t i = 0; i < n; ++i) {
        const float u = (float(i % 9) + 0.5f) / 9.0f, v = (float(i / 9 % 5) + 0.5f) / 5.0f;
        const float p[3] = {2 * u - 1, 1 - 2 * v, 2.0f + 0.25f * std::sin(5.0f * u)};
        const float nn[3] = {0.4f * std::sin(3.0f * float(i)), 0.3f * std::cos(2.0f * float(i)), -1.0f};
        for (int c = 0; c < 3; ++c) {
            P.at(c, i) = I.at(c, i) = p[c];
            N.at(c, i) = nn[c];
        }
        s.at(0, i) = u;
        t.at(0, i) = v;
    }
    return b;
}

// run_group and target t on copies of `batch`: the differences, or the first error.
std::string group_differential(const Group& g, Target t, const Batch& batch) {
    Batch a = batch, b = batch;
    const std::vector<std::string> ea = interp::run_group(g, a, {});
    if (!ea.empty()) return "interpreter: " + ea.front();
    std::vector<std::string> eb;
    std::unique_ptr<Shader> shader = Shader::compile_group(g, t, eb);
    if (!shader) return "compile failed: " + (eb.empty() ? std::string() : eb.front());
    eb = shader->run(b, {});
    if (!eb.empty()) return "jit: " + eb.front();
    return compare_batches(a, b, 0);
}

// Tails of 8 and 16 lanes and several blocks, on each target the CPU runs.
const size_t kSizes[] = {1, 3, 7, 8, 9, 15, 16, 17, 40, 45};

void expect_same(const Group& g, const std::string& what, const Batch& (*extra)(Batch&) = nullptr) {
    for (Target t : kTargets) {
        if (!cpu_has(t)) continue;
        for (size_t n : kSizes) {
            Batch batch = patch(n);
            if (extra) extra(batch);
            const std::string d = group_differential(g, t, batch);
            EXPECT_EQ(d, "") << what << " on " << target_name(t) << ", " << n << " points";
            if (!d.empty()) return;
        }
    }
}

// A displacement whose parameters are of every sort a message can ask for: constants it
// never writes (a number, a colour, a string, an array), and values it computes per point
// (an output and a plain parameter) or once (a uniform parameter).
const char* kDisplacement = R"(
displacement carrier(float height = 0.25; color tint = color(0.5, 0.25, 0.125); string label = "grooves";
                     float weights[3] = {1, 2, 4}; output varying float bump = 0; varying float wobble = 0;
                     float scale = 1; point anchor = point(1, 2, 3))
{
    bump = sin(s * 7) * height;
    if (t > 0.4)
        wobble = t * 3;
    scale = 2.5;
    P += N * bump;
})";

// A surface asking its displacement for each, under varying control, into variables of the
// parameter's type and of others (another kind, an array of another length, uniform for a
// varying parameter): Ci and Oi show every value and every answer.
const char* kSurface = R"(
surface asker(float Kd = 0.5; output varying float glow = 0)
{
    float h = -1, b = -1, w = -1, wrong = -7, missing = -3;
    uniform float sc = -1, ub = -2;
    color tint = 0;
    string label = "none";
    float weights[3] = {0, 0, 0}, short[2] = {9, 9};
    float got = displacement("height", h) + 2 * displacement("scale", sc) + 4 * displacement("tint", wrong) +
                8 * displacement("nothing", missing) + 16 * displacement("bump", ub) +
                32 * displacement("weights", short) + 64 * displacement("anchor", tint);
    if (s > 0.3) {
        got += 128 * displacement("bump", b);
        got += 256 * displacement("tint", tint);
    } else {
        got += 512 * displacement("wobble", w);
    }
    displacement("label", label);
    displacement("weights", weights);
    glow = b + w;
    Ci = color(h + b, w * sc, got) + tint + weights[0] + 10 * weights[2] + wrong + missing + ub + short[1];
    Oi = label == "grooves" ? color(1, sc, 0) : color(0, sc, 1);
})";

Group three_stages(GroupShader displacement, GroupShader surface, GroupShader atmosphere) {
    Group g;
    g.displacement = std::move(displacement);
    g.surface = std::move(surface);
    g.atmosphere = std::move(atmosphere);
    return g;
}

TEST(X86StageMessages, SurfaceReadsItsDisplacement) {
    Group g;
    g.displacement = text_shader(kDisplacement);
    g.surface = text_shader(kSurface);
    expect_same(g, "carrier → asker");
    g.displacement = text_shader(kDisplacement, {{"height", num(0.75f)}, {"label", ParamValue("set")}});
    expect_same(g, "carrier with settings → asker");
}

// The batch's own variable of an exported parameter's name is left as the interpreter
// leaves it (a plain parameter is not written back).
const Batch& with_wobble(Batch& b) {
    auto& w = b.add("wobble", 1);
    for (size_t i = 0; i < b.count(); ++i) w.at(0, i) = float(i);
    return b;
}

TEST(X86StageMessages, ExportsLeaveTheBatchAsTheInterpreterDoes) {
    Group g;
    g.displacement = text_shader(kDisplacement);
    g.surface = text_shader(kSurface);
    expect_same(g, "carrier → asker, batch with wobble", with_wobble);
}

// The caller's own batch variables named as the hidden ones that carry the displacement's
// parameters ("displacement:bump"): no shader reads them, and the run leaves them as given.
const Batch& with_hidden_names(Batch& b) {
    auto& w = b.add("displacement:wobble", 1);
    auto& bump = b.add("displacement:bump", 3);
    for (size_t i = 0; i < b.count(); ++i) {
        w.at(0, i) = float(i) + 0.5f;
        for (int c = 0; c < 3; ++c) bump.at(c, i) = float(c) - float(i);
    }
    return b;
}

TEST(X86StageMessages, HiddenNamesCannotCollideWithTheCallersVariables) {
    Group g;
    g.displacement = text_shader(kDisplacement);
    g.surface = text_shader(kSurface);
    expect_same(g, "carrier → asker, batch with displacement:wobble and displacement:bump", with_hidden_names);
}

// An atmosphere reading the surface after it ran (an output it computed, a setting) and
// the displacement through the surface's run; the surface and the displacement read the
// atmosphere's and the surface's bound constants before those run.
TEST(X86StageMessages, EveryDirectionBetweenStages) {
    const char* atmosphere = R"(
volume listener(float density = 0.125; color haze = color(0.25, 0.5, 0.75); varying float depthscale = 2)
{
    float glow = -1, kd = -1, bump = -1, wob = -1, none = 5;
    float got = surface("glow", glow) + 2 * surface("Kd", kd) + 4 * displacement("bump", bump) +
                8 * surface("none", none);
    if (ycomp(P) < 0.2)
        got += 16 * displacement("wobble", wob);
    Ci = Ci * (1 - density) + color(glow, kd + bump, got) + wob + none + depthscale;
})";
    const char* surface = R"(
surface seer(float Kd = 0.5; output varying float glow = 0)
{
    float dens = -1, ds = -1;
    uniform float uds = -2;
    color haze = 0;
    float got = atmosphere("density", dens) + 2 * atmosphere("haze", haze) + 4 * atmosphere("depthscale", ds) +
                8 * atmosphere("depthscale", uds) + 16 * displacement("height", glow);
    if (s < 0.5)
        glow += s;
    Ci = color(dens, ds + uds, got) + haze;
    Oi = 1;
})";
    const char* displacement = R"(
displacement early(float height = 0.5; output varying float bump = 0; varying float wobble = 0)
{
    float kd = -1, dens = -1;
    float got = surface("Kd", kd) + 2 * atmosphere("density", dens);
    bump = kd * s + dens + got;
    if (s > 0.2)
        wobble = t + got;
    P += N * bump * 0.1;
})";
    expect_same(three_stages(text_shader(displacement), text_shader(surface, {{"Kd", num(0.375f)}}), text_shader(atmosphere)),
                "early → seer → listener");
    expect_same(three_stages(text_shader(displacement), text_shader(surface), text_shader(atmosphere, {{"density", num(0.5f)}})),
                "early → seer → listener with a density");
}

// lightsource() of each light, one lacking the parameter and one whose parameter is of
// another type, and lights reading the surface with surface(), in a group of three stages;
// the repository's message shaders together.
TEST(X86StageMessages, LightsInAGroupOfThreeStages) {
    const char* lights[] = {
        R"(light marked(float intensity = 1; output varying float dist = 0; float isfill = 1) {
            float kd = -1;
            surface("Kd", kd);
            illuminate(point(0, 1, -1)) { dist = length(L) * kd; Cl = intensity * kd; }
        })",
        R"(light plain(color tint = 1) { illuminate(point(1, 0, -1)) Cl = tint; })",
        R"(light typed(color isfill = color(1, 0, 0); point dist = 2) {
            illuminate(point(-1, 0, -1)) Cl = isfill;
        })",
        // The other stages' constants, absent parameters and ones of another type.
        R"(light asking(float intensity = 1) {
            float h = -1, none = -2, wrong = -3;
            color tint = -1;
            float got = displacement("height", h) + 2 * atmosphere("tint", tint) +
                        4 * displacement("nothing", none) + 8 * atmosphere("tint", wrong);
            illuminate(point(0, -1, -1)) Cl = intensity * (tint + h + got + none + wrong);
        })"};
    const char* surface = R"(
surface lit(float Kd = 0.625; output varying float glow = 0)
{
    float h = -1, b = -1;
    displacement("height", h);
    displacement("bump", b);
    color sum = 0;
    illuminance(P) {
        float fill = -1, d = -1;
        float got = lightsource("isfill", fill) + 2 * lightsource("dist", d);
        if (s > 0.5)
            sum += Cl * (got + fill + d);
        else
            sum += Cl;
    }
    glow = h;
    Ci = sum + b;
    Oi = 1;
})";
    Group g = three_stages(text_shader(kDisplacement), text_shader(surface), tree_shader("tests/shaders/lights/messagefog.sl"));
    for (const char* l : lights) g.lights.push_back(text_shader(l));
    expect_same(g, "carrier → lit with three lights → messagefog");

    Group repo = three_stages(text_shader("displacement heightened(float height = 0.25) { P += N * height * s; }"),
                              tree_shader("tests/shaders/lights/messagesurface.sl"),
                              tree_shader("tests/shaders/lights/messagefog.sl", {{"tint", num(0.5f, 0.25f, 1.0f)}}));
    repo.lights.push_back(tree_shader("tests/shaders/lights/surfacereader.sl"));
    repo.lights.push_back(text_shader(lights[1]));
    repo.lights.push_back(tree_shader("tests/shaders/lights/surfacereader.sl", {{"from", num(1.0f, 1.0f, -1.0f)}}));
    expect_same(repo, "messagesurface with surfacereader lights, messagefog");
}

// What the JIT cannot answer yet is an error naming the call.
TEST(X86StageMessages, WhatIsNotAnsweredIsRefused) {
    auto refused = [](const Group& g, const std::string& part) {
        std::vector<std::string> errors;
        EXPECT_EQ(Shader::compile_group(g, Target::Avx2, errors), nullptr) << part;
        ASSERT_FALSE(errors.empty()) << part;
        EXPECT_NE(errors[0].find(part), std::string::npos) << errors[0];
        EXPECT_NE(errors[0].find("does not run on the x86 JIT yet"), std::string::npos) << errors[0];
    };
    // A later stage's parameter that it computes.
    Group later;
    later.surface = text_shader("surface early() { float d = 0; atmosphere(\"depth\", d); Ci = d; }");
    later.atmosphere = text_shader("volume late(varying float depth = 0) { depth = length(P); Ci *= depth; }");
    refused(later, "atmosphere(\"depth\") reads @late's depth before @late runs");
    // A string an earlier stage computes.
    Group strings;
    strings.displacement = text_shader("displacement named(string which = \"a\") { which = concat(which, \"b\"); }");
    strings.surface = text_shader("surface reader() { string w = \"\"; displacement(\"which\", w); Ci = w == \"b\"; }");
    refused(strings, "displacement(\"which\") reads @named's which as @named computes it");
    // A light asking the displacement for what it computes.
    Group light;
    light.displacement = text_shader(kDisplacement);
    light.surface = text_shader("surface dull() { Ci = diffuse(N); }");
    light.lights.push_back(text_shader("light asks() { float b = 0; displacement(\"bump\", b); illuminate(P) Cl = b; }"));
    refused(light, "displacement(\"bump\") reads @carrier's bump as @carrier computes it");
}

} // namespace
} // namespace sljit::x86
