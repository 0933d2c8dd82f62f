// Shader groups on the x86 JIT against the float interpreter's run_group, lane by lane and
// bit for bit: standard surfaces with point, distant, spot and ambient lights, categories,
// cones, solar with and without cones, __nondiffuse/__nonspecular, lightsource() and surface() messages, illuminance under
// varying control flow and at several positions, light caches, displacement → surface →
// atmosphere, every tail length.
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
using testing::sorted_lines;

// Points on a wavy patch in front of the eye, normals tilted every way (not unit length), I
// from the eye at the origin, Cs varying: every lane of a block differs.
Batch patch(size_t n) {
    Batch b(n);
    auto& P = b.add("P", 3);
    auto& N = b.add("N", 3);
    auto& Ng = b.add("Ng", 3);
    auto& I = b.add("I", 3);
    auto& Cs = b.add("Cs", 3);
    auto& Os = b.add("Os", 3);
    auto& s = b.add("s", 1);
    auto& t = b.add("t", 1);
    b.add("E", 3);
    for (size_t i = 0; i < n; ++i) {
        const float u = (float(i % 11) + 0.5f) / 11.0f, v = (float(i / 11 % 7) + 0.5f) / 7.0f;
        const float p[3] = {2 * u - 1, 1 - 2 * v, 2.0f + 0.3f * std::sin(7.0f * u) * std::cos(5.0f * v)};
        const float nn[3] = {0.6f * std::sin(3.0f * float(i)), 0.5f * std::cos(2.0f * float(i)), -1.5f};
        for (int c = 0; c < 3; ++c) {
            P.at(c, i) = I.at(c, i) = p[c];
            N.at(c, i) = nn[c];
            Ng.at(c, i) = c == 2 ? -1.0f : 0.0f;
            Cs.at(c, i) = 0.5f + 0.5f * std::sin(float(i + size_t(c)));
            Os.at(c, i) = 1;
        }
        s.at(0, i) = u;
        t.at(0, i) = v;
    }
    return b;
}

// Batch sizes: every tail of 8 and 16 lanes, and several blocks.
std::vector<size_t> sizes() {
    std::vector<size_t> out;
    for (size_t n = 1; n <= 17; ++n) out.push_back(n);
    out.push_back(40);
    out.push_back(100);
    return out;
}

// The interpreter's run_group and target t on copies of `batch`: the differences, the
// errors of either side that differ, or empty.
std::string group_differential(const Group& g, Target t, const Batch& batch) {
    Batch a = batch, b = batch;
    std::string printed_a, printed_b;
    interp::RunOptions oa, ob;
    oa.print_output = &printed_a;
    ob.print_output = &printed_b;
    const std::vector<std::string> ea = interp::run_group(g, a, oa);
    std::vector<std::string> eb;
    std::unique_ptr<Shader> shader = Shader::compile_group(g, t, eb);
    if (!shader) return "compile failed: " + (eb.empty() ? std::string() : eb.front());
    eb = shader->run(b, ob);
    if (!ea.empty() || !eb.empty()) {
        if (ea.empty() != eb.empty())
            return "errors differ: interp " + (ea.empty() ? "none" : ea.front()) + ", jit " +
                   (eb.empty() ? "none" : eb.front());
        return "";
    }
    std::string d = compare_batches(a, b, 0);
    if (sorted_lines(printed_a) != sorted_lines(printed_b))
        d += "printf output differs:\n interp: " + printed_a.substr(0, 300) + "\n jit: " + printed_b.substr(0, 300);
    return d;
}

// `missing`: variables left out of the batch.
void expect_same(const Group& g, const std::string& what, const std::vector<std::string>& missing = {}) {
    for (Target t : kTargets) {
        if (!cpu_has(t)) continue;
        for (size_t n : sizes()) {
            Batch batch = patch(n);
            for (const std::string& name : missing) batch.remove(name);
            std::string d = group_differential(g, t, batch);
            EXPECT_EQ(d, "") << what << " on " << target_name(t) << ", " << n << " points";
            if (!d.empty()) return;
        }
    }
}

Group surface_with(GroupShader surface, std::vector<GroupShader> lights) {
    Group g;
    g.surface = std::move(surface);
    g.lights = std::move(lights);
    return g;
}

std::vector<std::pair<std::string, std::vector<GroupShader>>> light_sets() {
    GroupShader point = tree_shader("shadeops/shaders/pointlight.sl", {{"from", num(0.5f, 1.0f, -1.0f)}});
    GroupShader distant = tree_shader("shadeops/shaders/distantlight.sl", {{"to", num(0.2f, -0.3f, 1.0f)}});
    GroupShader spot = tree_shader("shadeops/shaders/spotlight.sl",
                            {{"from", num(0.0f, 0.0f, -1.0f)}, {"to", num(0.1f, 0.0f, 2.0f)},
                             {"coneangle", num(0.35f)}, {"conedeltaangle", num(0.1f)}});
    GroupShader ambient = tree_shader("shadeops/shaders/ambientlight.sl", {{"intensity", num(0.3f)}});
    GroupShader dim = tree_shader("shadeops/shaders/pointlight.sl", {{"from", num(-2, 0.5f, 1)}, {"intensity", num(3)}});
    return {{"point", {point}},
            {"distant", {distant}},
            {"spot", {spot}},
            {"ambient", {ambient}},
            {"all", {point, ambient, distant, spot, dim, ambient}}};
}

TEST(X86Group, StandardSurfacesWithStandardLights) {
    for (const char* surface : {"matte", "plastic", "metal"})
        for (const auto& [name, lights] : light_sets())
            expect_same(surface_with(tree_shader(std::string("shadeops/shaders/") + surface + ".sl"), lights),
                        std::string(surface) + " with " + name);
}

TEST(X86Group, RaceWorkloadWithThreePointLights) {
    std::vector<GroupShader> lights;
    for (const ParamValue& from : {num(1, 2, -3), num(-2, 1, 0), num(0, -3, 2)})
        lights.push_back(tree_shader("shadeops/shaders/pointlight.sl", {{"from", from}}));
    expect_same(surface_with(tree_shader("bench/shaders/race/lambert_phong.sl"), lights), "lambert_phong");
}

// One illuminance whose body reads L, Cl and Ol after varying joins and a loop, where the
// body reads them where each light left them (lower_light_value_load), not copies.
TEST(X86Group, LightValuesReadInPlaceAfterJoins) {
    GroupShader surface = text_shader(R"(
        surface inplace(float Kd = 0.7) {
            normal Nf = faceforward(normalize(N), I);
            color diff = 0, spec = 0;
            illuminance(P, Nf, PI / 2) {
                float d = normalize(L) . Nf;
                if (d > 0.5) {
                    diff += Cl * d;
                } else {
                    spec += Cl * Ol + color(L . L);
                }
                float k;
                for (k = 0; k < 3 * s; k += 1) spec += 0.1 * Cl;
                diff += Cl * (normalize(L) . Nf) + Ol;
            }
            Ci = Kd * diff + spec;
        })");
    for (const auto& [name, lights] : light_sets()) expect_same(surface_with(surface, lights), "in place with " + name);
}

// Ci = (lights visited by illuminance(a, P), by illuminance(b, P)) + ambient().
const char* kCounter = R"(
    surface counter(string a = ""; string b = "") {
        float na = 0, nb = 0;
        illuminance(a, P) { na += 1; }
        illuminance(b, P) { nb += 1; }
        Ci = color(na, nb, 0) + ambient();
    })";

TEST(X86Group, Categories) {
    auto light = [](const char* categories) {
        return tree_shader("tests/shaders/lights/categorylight.sl", {{"__category", categories}});
    };
    GroupShader computed = text_shader(R"(
        light computed(string __category = concat("sp", "e")) { illuminate(point(0)) { Cl = 1; } })");
    for (const char* selector : {"", "key", "-key", "fill,rim", "rim", "key,-rim", "back", "spe", "-spe"}) {
        // Constant selectors are decided when compiling; a parameter the override binds is
        // only known at run time (unless the link step folds it).
        for (bool constant : {true, false}) {
            Group g;
            if (constant) {
                std::string source = kCounter;
                source.replace(source.find("illuminance(a"), 13, std::string("illuminance(\"") + selector + "\"");
                g.surface = text_shader(source);
            } else {
                g.surface = text_shader(kCounter, {{"a", selector}});
            }
            g.lights = {light("key"), light("fill"), computed, light("key, rim"), light("")};
            expect_same(g, std::string("selector '") + selector + (constant ? "' (constant)" : "'"));
        }
    }
}

TEST(X86Group, LightsOfTheTestTree) {
    GroupShader plastic = tree_shader("shadeops/shaders/plastic.sl");
    expect_same(surface_with(plastic, {tree_shader("tests/shaders/lights/halfdiffuse.sl")}), "halfdiffuse");
    for (float flag : {0.0f, 1.0f}) {
        expect_same(surface_with(plastic, {tree_shader("tests/shaders/lights/nonspecular.sl", {{"__nonspecular", num(flag)}})}),
                    "nonspecular");
        expect_same(surface_with(plastic, {tree_shader("tests/shaders/classic/skylight.sl", {{"__nondiffuse", num(flag)}})}),
                    "skylight (solar())");
    }
    expect_same(surface_with(plastic, {tree_shader("tests/shaders/lights/conesolar.sl", {{"angle", num(0.3f)}})}),
                "conesolar");
    expect_same(surface_with(plastic, {tree_shader("tests/shaders/lights/omnisolar.sl")}), "omnisolar");
    // lightsource() outputs of the lights, and the lights' surface("Kd") of this surface.
    expect_same(surface_with(tree_shader("tests/shaders/lights/messagesurface.sl", {{"Kd", num(0.4f)}}),
                             {tree_shader("tests/shaders/lights/surfacereader.sl", {{"from", num(0, 1, 0)}}),
                              tree_shader("shadeops/shaders/pointlight.sl"),
                              tree_shader("tests/shaders/lights/surfacereader.sl", {{"from", num(1, -1, 3)}})}),
                "messagesurface with surfacereader lights");
}

// solar() and solar(axis, angle), inline for a constant angle and through the interpreter's
// formula for a computed one, at R of the caller's N as it is then (a later loop at the same
// position but another N runs the solar lights again). The surface turns N to face the eye
// where s = 0.5, so at P = (0, 0, z) -R runs along the z axis, opposite the axis (0, 0, -1)
// (any edge of the cone). -R inside and outside narrow and wide cones, axes not of unit
// length; Ng missing from the batch (N stands in), I missing (R unknown: the unit axis, or
// L = 0 for solar()). plastic never changes N: R is computed only when a solar light runs.
TEST(X86Group, SolarLights) {
    GroupShader surface = text_shader(R"(
        surface solarsum() {
            color c = 0;
            if (s > 0.4 && s < 0.6) N = normal(0, 0, -1);
            illuminance(P) { c += Cl + 3 * color(L); }
            illuminance(P, vector(0, 0, -1), 1.2) { c += 0.5 * Cl * color(L); }
            N += normal(0.3, 0, 0); // the same position at another R: the solar lights run again
            illuminance(P) { c += 0.25 * color(L); }
            Ci = c;
        })");
    GroupShader cones = text_shader(R"(
        light cones(vector axis = vector(0, 0, -1)) {
            solar(axis, 0.3) { Cl = 1; }
            solar(2 * axis, 2.5) { Cl += 0.25; }
        })");
    GroupShader omni = tree_shader("tests/shaders/lights/omnisolar.sl");
    GroupShader computed = tree_shader("tests/shaders/lights/conesolar.sl", {{"angle", num(0.7f)}});
    GroupShader distant = tree_shader("shadeops/shaders/distantlight.sl", {{"to", num(0.2f, -0.3f, 1.0f)}});
    GroupShader point = tree_shader("shadeops/shaders/pointlight.sl", {{"from", num(0.5f, 1.0f, -1.0f)}});
    for (const ParamValue& axis : {num(0, 0, -1), num(0.3f, -0.2f, 1), num(4, 0, 0)}) {
        GroupShader along = cones;
        along.params["axis"] = axis;
        const Group g = surface_with(surface, {along, point, omni, computed, distant});
        expect_same(g, "solar lights");
        expect_same(g, "solar lights without Ng", {"Ng"});
        expect_same(g, "solar lights without I", {"I"});
    }
    expect_same(surface_with(tree_shader("shadeops/shaders/plastic.sl"), {cones, omni}), "plastic with solar cones");
}

// illuminance under a varying if, twice at the same position (the second run is cached)
// and at other positions, with and without cones, a computed cone angle.
TEST(X86Group, LoopsAtSeveralPositions) {
    GroupShader surface = text_shader(R"(
        surface loops(float angle = 1.2) {
            normal Nf = faceforward(normalize(N), I);
            color a = 0, b = 0, c = 0;
            if (s > 0.3) {
                illuminance(P, Nf, PI / 2) { a += Cl * (normalize(L) . Nf); }
            }
            illuminance(P) { b += Cl * length(L); }
            illuminance(P + 0.5 * Nf, Nf, PI / 3) { b += 0.5 * Cl; }
            if (t < 0.6) {
                illuminance(P - 0.25 * Nf, -Nf, angle * s) { c += Cl; }
            }
            illuminance(P) { c += 0.25 * Cl; }
            Ci = a + b + c;
        })");
    for (const auto& [name, lights] : light_sets()) expect_same(surface_with(surface, lights), "loops with " + name);
}

// lightsource() of every kind of parameter: numbers, colours, strings, arrays, a varying
// output, a missing parameter and one of another type (both leave the variable alone).
TEST(X86Group, LightsourceMessages) {
    GroupShader light = text_shader(R"(
        light messenger(float f = 2; color c = color(1, 2, 3); string name = "key";
                        float arr[2] = {4, 5}; output varying float d = 0) {
            illuminate(point(0, 0, 1)) { d = length(L); Cl = 1; }
        })");
    GroupShader other = text_shader(R"(
        light other(float f = 7; string name = "fill") { illuminate(point(1, 1, 1)) { Cl = 0.5; } })");
    GroupShader surface = text_shader(R"(
        surface messages() {
            float f = -1, d = -1, wrong = -1, got = 0, arr[2] = {0, 0};
            uniform float uf = -1;
            color c = 0;
            string nm = "";
            illuminance(P) {
                got += lightsource("f", f) + 10 * lightsource("d", d) + 100 * lightsource("c", c) +
                       1000 * lightsource("missing", wrong) + 10000 * lightsource("c", wrong);
                lightsource("name", nm);
                lightsource("f", uf);
                lightsource("arr", arr);
                if (nm == "key") c += Cl;
            }
            Ci = color(f + d + uf, got, wrong) + c + arr[1];
        })");
    expect_same(surface_with(surface, {light, other, light}), "lightsource");
}

// A light's own parameters computed per point (inlined initializers), random() (a fresh
// count each run), loops, printf (the cache: one run per position), overrides.
TEST(X86Group, LightsThatDoMore) {
    GroupShader varying_param = text_shader(R"(
        light perpoint(varying float k = xcomp(Ps) * 2) { illuminate(point(0, 0, 0)) { Cl = k; } })");
    GroupShader random_light = text_shader(R"(
        light flicker() { illuminate(point(0, 1, 0)) { Cl = random(); } })");
    GroupShader looping = text_shader(R"(
        light looping(float n = 3) {
            illuminate(point(1, 0, 0)) { float i; Cl = 0; for (i = 0; i < n; i += 1) Cl += 0.1 * i; }
        })",
                               {{"n", num(5)}});
    GroupShader printing = text_shader(R"(
        light noisy() { printf("ran at %f\n", xcomp(Ps)); illuminate(point(0)) { Cl = 1; } })");
    GroupShader surface = text_shader(R"(
        surface twice() {
            color a = 0;
            illuminance(P) { a += Cl; }
            illuminance(P) { a += Cl; }
            illuminance(P + N) { a += 2 * Cl; }
            Ci = a;
        })");
    // Several illuminate statements, and one run in a loop: each lane keeps the L of the last
    // cone that lit it.
    GroupShader two_cones = text_shader(R"(
        light twocones(point a = point(0, 1, 0); point b = point(1, -1, 0)) {
            illuminate(a, vector(0, 0, 1), 0.6) { Cl = 1; }
            illuminate(b, vector(0, 0, 1), 0.6) { Cl += color(0, 0.5, 0); }
        })");
    GroupShader looped_cones = text_shader(R"(
        light loopedcones() {
            float i;
            for (i = 0; i < 2; i += 1) { illuminate(point(i, 0, 0), vector(0, 0, 1), 0.4 + 0.3 * i) { Cl = i + 1; } }
        })");
    expect_same(surface_with(surface, {varying_param, random_light, looping, printing}), "lights that do more");
    expect_same(surface_with(tree_shader("shadeops/shaders/plastic.sl"), {two_cones, looped_cones}), "several cones");
    expect_same(surface_with(tree_shader("shadeops/shaders/plastic.sl"), {printing, varying_param}), "plastic, noisy");
}

TEST(X86Group, OnlyAmbientLightsAndNoLights) {
    GroupShader ambient = tree_shader("shadeops/shaders/ambientlight.sl", {{"lightcolor", num(0.5f, 0.25f, 1)}});
    expect_same(surface_with(tree_shader("shadeops/shaders/matte.sl"), {ambient, ambient}), "matte, ambient only");
    expect_same(surface_with(text_shader(kCounter), {}), "counter without lights");
    expect_same(surface_with(tree_shader("shadeops/shaders/plastic.sl", {{"Kd", num(0.25f)}}), {}), "plastic, no lights");
}

// displacement → surface → atmosphere, each on what the one before wrote back.
TEST(X86Group, StagesRunInOrder) {
    std::vector<GroupShader> lights = light_sets().back().second;
    for (const char* displacement : {"shadeops/shaders/bumpy.sl", "tests/shaders/seed/wavy.sl"})
        for (const char* atmosphere : {"shadeops/shaders/fog.sl", "shadeops/shaders/depthcue.sl"}) {
            Group g = surface_with(tree_shader("shadeops/shaders/plastic.sl", {{"Ks", num(0.8f)}}), lights);
            g.displacement = tree_shader(displacement);
            g.atmosphere = tree_shader(atmosphere);
            expect_same(g, std::string(displacement) + " → plastic → " + atmosphere);
            g.surface.reset();
            expect_same(g, std::string(displacement) + " → " + atmosphere);
        }
}

// Message passing between stages (stage_messages_test.cpp has every direction): messagefog
// reads the surface's Kd and the displacement's height.
TEST(X86Group, MessagesBetweenStages) {
    Group g = surface_with(tree_shader("shadeops/shaders/plastic.sl"), {tree_shader("shadeops/shaders/pointlight.sl")});
    g.atmosphere = tree_shader("tests/shaders/lights/messagefog.sl");
    expect_same(g, "plastic → messagefog");
    g.displacement = tree_shader("tests/shaders/seed/wavy.sl");
    expect_same(g, "wavy → plastic → messagefog");
}

// An override that does not fit a light's parameter fails the run, as in run_group.
TEST(X86Group, BadLightOverridesAreErrors) {
    if (!cpu_has(Target::Avx2)) GTEST_SKIP();
    Group g = surface_with(tree_shader("shadeops/shaders/plastic.sl"),
                           {tree_shader("shadeops/shaders/pointlight.sl", {{"intensity", ParamValue("loud")}})});
    Batch a = patch(5), b = patch(5);
    EXPECT_FALSE(interp::run_group(g, a, {}).empty());
    std::vector<std::string> errors;
    auto shader = Shader::compile_group(g, Target::Avx2, errors);
    ASSERT_NE(shader, nullptr) << errors[0];
    EXPECT_FALSE(shader->run(b, {}).empty());
}

TEST(X86Group, GroupRunsTakeNoRunOptionParams) {
    if (!cpu_has(Target::Avx2)) GTEST_SKIP();
    Group g = surface_with(tree_shader("shadeops/shaders/plastic.sl"), {tree_shader("shadeops/shaders/pointlight.sl")});
    std::vector<std::string> errors;
    auto shader = Shader::compile_group(g, Target::Avx2, errors);
    ASSERT_NE(shader, nullptr) << errors[0];
    Batch b = patch(4);
    interp::RunOptions opts;
    opts.params["Kd"] = num(1);
    errors = shader->run(b, opts);
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_NE(errors[0].find("from the group"), std::string::npos) << errors[0];
}

} // namespace
} // namespace sljit::x86
