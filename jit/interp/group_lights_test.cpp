// Which lights an illuminance loop visits: ambient lights never (ambient() sums them),
// categories, the loop's cone, __nondiffuse/__nonspecular (uniform and varying), the
// per-position cache, and the group's make-up.
#include "jit/interp/test_util.h"

#include <cmath>

namespace sljit::interp {
namespace {

using testing::facing_grid;
using testing::num;
using testing::text_shader;
using testing::tree_shader;
using testing::var3;

GroupShader category_light(const char* categories) {
    return tree_shader("tests/shaders/lights/categorylight.sl", {{"__category", categories}});
}

// Ci = (lights visited by illuminance(category, P), then ambient()) — one loop per channel.
const char* kCounter = R"(
    surface counter(string a = ""; string b = "") {
        float na = 0, nb = 0;
        illuminance(a, P) { na += 1; }
        illuminance(b, P) { nb += 1; }
        Ci = color(na, nb, 0) + ambient();
    })";

TEST(GroupLights, AmbientLightsAreSkippedByIlluminanceAndSummedByAmbient) {
    Group g;
    g.surface = text_shader(kCounter);
    g.lights.push_back(tree_shader("shadeops/shaders/ambientlight.sl", {{"intensity", num(0.25f)}}));
    g.lights.push_back(tree_shader("shadeops/shaders/pointlight.sl"));
    g.lights.push_back(tree_shader("shadeops/shaders/ambientlight.sl",
                                   {{"lightcolor", num(0.5f, 0.0f, 1.0f)}}));
    Batch b = facing_grid<float>(3, 3);
    auto errors = run_group(g, b, {});
    ASSERT_TRUE(errors.empty()) << errors[0];
    for (size_t i = 0; i < b.count(); ++i)
        EXPECT_EQ(var3(b, "Ci", i), (ref::Vec3<float>{1.0f + 0.75f, 1.0f + 0.25f, 1.25f})) << i;
}

TEST(GroupLights, CategoriesSelectLights) {
    struct Case {
        const char* selector;
        float visited; // of the lights below: key, fill, "key, rim", none
    };
    const Case cases[] = {{"", 4}, {"key", 2}, {"-key", 2}, {"fill,rim", 2},
                          {"rim", 1}, {"key,-rim", 1}, {"-key,-fill", 1}, {"back", 0}};
    for (const Case& c : cases) {
        Group g;
        g.surface = text_shader(kCounter, {{"a", c.selector}});
        g.lights = {category_light("key"), category_light("fill"), category_light("key, rim"),
                    category_light("")};
        Batch b = facing_grid<float>(2, 1);
        auto errors = run_group(g, b, {});
        ASSERT_TRUE(errors.empty()) << errors[0];
        EXPECT_EQ(var3(b, "Ci", 0).x, c.visited) << "illuminance(\"" << c.selector << "\", P)";
        EXPECT_EQ(var3(b, "Ci", 0).y, 4.0f); // b = "": every light
    }
}

TEST(GroupLights, CategoryRules) {
    EXPECT_TRUE(category_matches("", ""));
    EXPECT_TRUE(category_matches("", "key"));
    EXPECT_FALSE(category_matches("key", ""));
    EXPECT_TRUE(category_matches("-key", ""));
    EXPECT_TRUE(category_matches(" key ", "fill , key"));
    EXPECT_FALSE(category_matches("keys", "key"));
    EXPECT_FALSE(category_matches("key,-rim", "key,rim"));
    EXPECT_TRUE(category_matches(",,", "key"));
}

// A computed __category (not a constant) is known after the light ran.
TEST(GroupLights, ComputedCategory) {
    Group g;
    g.surface = text_shader(kCounter, {{"a", "spe"}});
    g.lights.push_back(text_shader(R"(
        light computed(string __category = concat("sp", "e")) { illuminate(point(0)) { Cl = 1; } })"));
    g.lights.push_back(category_light("diffuse"));
    Batch b = facing_grid<float>(2, 2);
    auto errors = run_group(g, b, {});
    ASSERT_TRUE(errors.empty()) << errors[0];
    EXPECT_EQ(var3(b, "Ci", 0).x, 1.0f);
}

// illuminance(P, axis, angle) visits a lane only when L lies within angle of the axis.
TEST(GroupLights, IlluminanceConeSelectsLanes) {
    Group g;
    g.surface = text_shader(R"(
        surface cone() { float n = 0; illuminance(P, vector(1, 0, 0), PI / 4) { n += 1; } Ci = n; })");
    g.lights.push_back(tree_shader("shadeops/shaders/pointlight.sl", {{"from", num(0.0f, 0.0f, 1.0f)}}));
    Batch b = facing_grid<float>(8, 1); // on y = 0: L = (−x, 0, 0)
    auto errors = run_group(g, b, {});
    ASSERT_TRUE(errors.empty()) << errors[0];
    for (size_t i = 0; i < b.count(); ++i) {
        float x = b.find("P")->at(0, i);
        EXPECT_EQ(var3(b, "Ci", i).x, x < 0 ? 1.0f : 0.0f) << "x = " << x;
    }
}

// halfdiffuse's __nondiffuse is 1 where xcomp(Ps) > 0: diffuse() drops the light on those
// points only; specular() still sees it everywhere.
TEST(GroupLights, VaryingNondiffuseIsPerPoint) {
    Group g;
    g.surface = text_shader(R"(
        surface split() {
            normal Nf = faceforward(normalize(N), I);
            Ci = diffuse(Nf);
            Oi = specular(Nf, -normalize(I), 0.5);
        })");
    g.lights.push_back(tree_shader("tests/shaders/lights/halfdiffuse.sl"));
    Batch b = facing_grid<float>(6, 2);
    auto errors = run_group(g, b, {});
    ASSERT_TRUE(errors.empty()) << errors[0];
    for (size_t i = 0; i < b.count(); ++i) {
        float x = b.find("P")->at(0, i);
        if (x > 0) EXPECT_EQ(var3(b, "Ci", i).x, 0.0f) << i;
        else EXPECT_GT(var3(b, "Ci", i).x, 0.0f) << i;
        EXPECT_GT(var3(b, "Oi", i).x, 0.0f) << i;
    }
}

// A uniform __nonspecular = 1: plastic's highlight is gone, its diffuse part stays; with the
// override __nonspecular = 0 the highlight is back.
TEST(GroupLights, UniformNonspecularDropsTheHighlight) {
    auto shade = [](float nonspecular) {
        Group g;
        g.surface = tree_shader("shadeops/shaders/plastic.sl");
        g.lights.push_back(tree_shader("tests/shaders/lights/nonspecular.sl",
                                       {{"__nonspecular", num(nonspecular)}}));
        Batch b = facing_grid<float>(1, 1); // P = (0, 0, 1): the highlight's centre
        auto errors = run_group(g, b, {});
        EXPECT_TRUE(errors.empty()) << errors[0];
        return var3(b, "Ci", 0).x;
    };
    EXPECT_FLOAT_EQ(shade(1), 0.5f); // Kd · (L̂·N) = 0.5
    EXPECT_FLOAT_EQ(shade(0), 1.0f); // + Ks · 1
}

// The classic skylight (solar(), __nondiffuse = 1) lights only plastic's highlight. At the
// centre R = (0, 0, -1): the sky colour is halfway between ground and sky, and the highlight
// and (without the flag) the diffuse term are each K · Cl.
TEST(GroupLights, SkylightIsSpecularOnly) {
    auto shade = [](float nondiffuse) {
        Group g;
        g.surface = tree_shader("shadeops/shaders/plastic.sl");
        g.lights.push_back(tree_shader("tests/shaders/classic/skylight.sl",
                                       {{"__nondiffuse", num(nondiffuse)}}));
        Batch b = facing_grid<float>(1, 1);
        auto errors = run_group(g, b, {});
        EXPECT_TRUE(errors.empty()) << errors[0];
        return var3(b, "Ci", 0);
    };
    const ref::Vec3<float> sky{0.375f, 0.425f, 0.575f};
    const ref::Vec3<float> specular_only = shade(1), both = shade(0);
    EXPECT_FLOAT_EQ(specular_only.x, 0.5f * sky.x);
    EXPECT_FLOAT_EQ(specular_only.y, 0.5f * sky.y);
    EXPECT_FLOAT_EQ(specular_only.z, 0.5f * sky.z);
    EXPECT_FLOAT_EQ(both.x, sky.x);
    EXPECT_FLOAT_EQ(both.z, sky.z);
}

// plastic's diffuse() and specular() loop over the same P: each light runs once.
TEST(GroupLights, SecondLoopAtTheSamePositionReusesTheLights) {
    Group g;
    g.surface = tree_shader("shadeops/shaders/plastic.sl");
    g.lights.push_back(text_shader(R"(
        light noisy() { printf("ran at %f\n", xcomp(Ps)); illuminate(point(0)) { Cl = 1; } })"));
    Batch b = facing_grid<float>(3, 2);
    std::string printed;
    RunOptions opts;
    opts.print_output = &printed;
    auto errors = run_group(g, b, opts);
    ASSERT_TRUE(errors.empty()) << errors[0];
    size_t lines = 0;
    for (char c : printed) lines += c == '\n';
    EXPECT_EQ(lines, b.count()); // one light run on every point, not one per loop
}

// illuminance(category, P, axis, angle): both the category and the cone select.
TEST(GroupLights, CategoryAndConeTogether) {
    Group g;
    g.surface = text_shader(R"(
        surface both() { float n = 0; illuminance("key", P, vector(1, 0, 0), PI / 4) { n += 1; } Ci = n; })");
    GroupShader key = category_light("key"), fill = category_light("fill");
    key.params["from"] = num(0, 0, 1);
    fill.params["from"] = num(0, 0, 1);
    g.lights = {key, fill, key};
    Batch b = facing_grid<float>(4, 1);
    auto errors = run_group(g, b, {});
    ASSERT_TRUE(errors.empty()) << errors[0];
    for (size_t i = 0; i < b.count(); ++i)
        EXPECT_EQ(var3(b, "Ci", i).x, b.find("P")->at(0, i) < 0 ? 2.0f : 0.0f) << i;
}

// The seed's diffuse() in SL (uniform nondif), compiled both ways: a light with a uniform
// __nondiffuse = 1 is skipped, the others are not.
TEST(GroupLights, SeedDiffuseHonoursUniformNondiffuse) {
    for (bool either_way : {false, true}) {
        CompileOptions opts;
        if (either_way) opts.preprocess.defines.emplace_back("EITHER_WAY", "1");
        auto c = compile_file(std::string(SLJIT_SOURCE_DIR) + "/tests/shaders/seed/diffuse_sl.sl", opts);
        ASSERT_TRUE(c->ok()) << c->diags.render(false);
        Group with_flag, without;
        with_flag.surface = without.surface = GroupShader{c->module.functions[0], {}};
        GroupShader skipped = text_shader(R"(
            light flagged(float __nondiffuse = 1) { illuminate(point(0, 0, 0)) { Cl = 100; } })");
        GroupShader seen = tree_shader("shadeops/shaders/pointlight.sl");
        with_flag.lights = {skipped, seen};
        without.lights = {seen};
        Batch a = facing_grid<float>(3, 2), b = facing_grid<float>(3, 2);
        auto errors = run_group(with_flag, a, {});
        ASSERT_TRUE(errors.empty()) << errors[0];
        errors = run_group(without, b, {});
        ASSERT_TRUE(errors.empty()) << errors[0];
        for (size_t i = 0; i < a.count(); ++i) {
            EXPECT_EQ(var3(a, "Ci", i), var3(b, "Ci", i)) << i << (either_way ? " EITHER_WAY" : "");
            EXPECT_GT(var3(a, "Ci", i).x, 0.0f);
        }
    }
}

// A light that calls ambient() itself sees no lights (and does not run itself again).
TEST(GroupLights, LightsSeeNoLights) {
    Group g;
    g.surface = text_shader(R"(surface amb() { Ci = ambient(); })");
    g.lights.push_back(text_shader(R"(light selfish() { Cl = ambient() + color(0.5); })"));
    Batch b = facing_grid<float>(2, 2);
    auto errors = run_group(g, b, {});
    ASSERT_TRUE(errors.empty()) << errors[0];
    EXPECT_EQ(var3(b, "Ci", 0), (ref::Vec3<float>{0.5f, 0.5f, 0.5f}));
}

TEST(GroupLights, EmptyBatch) {
    Group g;
    g.surface = tree_shader("shadeops/shaders/plastic.sl");
    g.lights.push_back(tree_shader("shadeops/shaders/pointlight.sl"));
    g.lights.push_back(tree_shader("shadeops/shaders/ambientlight.sl"));
    Batch b = facing_grid<float>(0, 0);
    auto errors = run_group(g, b, {});
    EXPECT_TRUE(errors.empty()) << errors[0];
}

TEST(GroupLights, WrongKindsAreErrors) {
    Group g;
    g.surface = tree_shader("shadeops/shaders/pointlight.sl");
    g.lights.push_back(tree_shader("shadeops/shaders/matte.sl"));
    g.atmosphere = tree_shader("shadeops/shaders/matte.sl");
    Batch b = facing_grid<float>(1, 1);
    auto errors = run_group(g, b, {});
    ASSERT_EQ(errors.size(), 3u);
    EXPECT_NE(errors[0].find("@pointlight is a light shader, not a surface shader"), std::string::npos)
        << errors[0];
    EXPECT_NE(errors[1].find("@matte is a surface shader, not a volume shader"), std::string::npos)
        << errors[1];
    EXPECT_NE(errors[2].find("the light @matte is a surface shader"), std::string::npos) << errors[2];
}

TEST(GroupLights, BadOverrideOfALightIsAnErrorBeforeRunning) {
    Group g;
    g.surface = tree_shader("shadeops/shaders/matte.sl");
    g.lights.push_back(tree_shader("shadeops/shaders/pointlight.sl", {{"from", num(1.0f, 2.0f)}}));
    g.lights.push_back(tree_shader("shadeops/shaders/pointlight.sl", {{"nosuch", num(1.0f)}}));
    Batch b = facing_grid<float>(2, 2);
    auto errors = run_group(g, b, {});
    ASSERT_EQ(errors.size(), 2u);
    EXPECT_NE(errors[0].find("override of parameter from needs 3 numbers"), std::string::npos) << errors[0];
    EXPECT_NE(errors[1].find("nosuch"), std::string::npos) << errors[1];
    EXPECT_EQ(b.find("Ci"), nullptr); // nothing ran
}

} // namespace
} // namespace sljit::interp
