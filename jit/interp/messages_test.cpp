// Message passing inside a group, in every direction: the surface reads the displacement,
// the atmosphere and (in illuminance) each light; lights and the atmosphere read the
// surface; the atmosphere reads the displacement. Absent shaders, absent parameters and
// types that cannot be assigned give 0 and leave the variable alone.
#include "jit/interp/test_util.h"

#include "sljit/texture.h"

#include <cmath>

namespace sljit::interp {
namespace {

using testing::facing_grid;
using testing::num;
using testing::text_shader;
using testing::tree_shader;
using testing::var3;
using D3 = ref::Vec3<double>;

double length_d(const D3& v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }

// messagesurface, two surfacereader lights, wavy (height 0.5) and messagefog.
Group full_group(ParamMap surface = {}, ParamMap fog = {}, ParamMap wavy = {{"height", num(0.5f)}}) {
    Group g;
    g.displacement = tree_shader("tests/shaders/seed/wavy.sl", std::move(wavy));
    g.surface = tree_shader("tests/shaders/lights/messagesurface.sl", std::move(surface));
    g.lights.push_back(tree_shader("tests/shaders/lights/surfacereader.sl"));
    g.lights.push_back(tree_shader("tests/shaders/lights/surfacereader.sl", {{"from", num(0.0f, 0.0f, 2.0f)}}));
    g.atmosphere = tree_shader("tests/shaders/lights/messagefog.sl", std::move(fog));
    return g;
}

// wavy moves P along N by height · sin(2π s) (object space is the identity here).
template <typename T> D3 displaced(const BasicBatch<T>& b, size_t i, double height) {
    const double s = b.find("s")->at(0, i);
    D3 p{b.find("P")->at(0, i), b.find("P")->at(1, i), b.find("P")->at(2, i)};
    return p + height * std::sin(2 * M_PI * s) * D3{0, 0, -1};
}

template <typename T> void every_direction(double lightsum_start) {
    ParamMap surface;
    if (lightsum_start != 0) surface["lightsum"] = num(lightsum_start);
    Group g = full_group(surface, {{"tint", num(0.9f, 0.0f, 0.0f)}}, {{"height", num(0.25f)}});
    BasicBatch<T> b = facing_grid<T>(4, 3);
    BasicBatch<T> before = b;
    auto errors = run_group(g, b, {});
    ASSERT_TRUE(errors.empty()) << errors[0];
    // The IR's constants are floats (0.9, PI, …), so double runs agree to float rounding.
    const double tol = sizeof(T) == 4 ? 2e-6 : 1e-7;
    for (size_t i = 0; i < b.count(); ++i) {
        const D3 p = displaced(before, i, 0.25);
        // lightsource() of each light's output varying distance, after the light ran.
        const double sum = lightsum_start + length_d(p) + length_d(p - D3{0, 0, 2});
        auto ci = var3(b, "Ci", i);
        // atmosphere("tint") read before the atmosphere ran: its bound value, the override;
        // then messagefog adds surface("Kd") = 0.75.
        EXPECT_NEAR(ci.x, 0.9 + 0.75, tol) << i;
        // displacement("height") from the surface, then from the atmosphere.
        EXPECT_NEAR(ci.y, 0.25 + 0.25, tol) << i;
        // messagefog adds 1 (it found Kd) + 2 (it found height).
        EXPECT_NEAR(ci.z, sum + 3, 4 * tol) << i;
        EXPECT_NEAR(b.find("lightsum")->at(0, i), sum, 4 * tol) << i;
        // surface("Kd") from the lights: their seenKd equals the surface's Kd.
        EXPECT_EQ(var3(b, "Oi", i).x, T(1)) << i;
        // wavy's output varying oldP went to the batch: the undisplaced P.
        EXPECT_EQ(var3(b, "oldP", i), var3(before, "P", i)) << i;
        EXPECT_NEAR(var3(b, "P", i).z, p.z, tol) << i;
    }
}

TEST(Messages, EveryDirection) { every_direction<float>(0); }
TEST(Messages, EveryDirectionDouble) { every_direction<double>(0); }
// An output varying parameter starts from its instance value, not garbage (DESIGN.md).
TEST(Messages, OutputVaryingStartsFromItsOverride) { every_direction<float>(10); }

TEST(Messages, AbsentShadersGiveZeroAndLeaveTheVariable) {
    Group g;
    g.surface = tree_shader("tests/shaders/lights/messagesurface.sl");
    Batch b = facing_grid<float>(3, 1);
    auto errors = run_group(g, b, {});
    ASSERT_TRUE(errors.empty()) << errors[0];
    for (size_t i = 0; i < b.count(); ++i) {
        EXPECT_EQ(var3(b, "Ci", i), (ref::Vec3<float>{-1, -1, 0}));
        EXPECT_EQ(var3(b, "Oi", i), (ref::Vec3<float>{0, 0, 0}));
    }
}

// surfacereader under a surface without Kd keeps its 0.25.
TEST(Messages, LightReadingAnAbsentSurfaceParameter) {
    Group g;
    g.surface = text_shader(R"(
        surface nokd() { float k = -1; illuminance(P) { lightsource("seenKd", k); } Ci = k; })");
    g.lights.push_back(tree_shader("tests/shaders/lights/surfacereader.sl"));
    Batch b = facing_grid<float>(2, 2);
    auto errors = run_group(g, b, {});
    ASSERT_TRUE(errors.empty()) << errors[0];
    EXPECT_EQ(var3(b, "Ci", 0).x, 0.25f);
}

// Only assignable types are copied: float into float, string into string, a varying value
// never into a uniform variable, a float never into a colour.
TEST(Messages, TypesThatCannotBeAssignedGiveZero) {
    Group g;
    g.surface = text_shader(R"(
        surface typed(float Kd = 0.5; varying float vp = 2; string name = "x") {
            color c = -1;
            uniform float u = -1;
            float v = s - 10; // varying: the uniformity pass would make a constant -1 uniform
            float w = -1, same = 0;
            string s = "none";
            float r1 = surface("Kd", c);
            float r2 = surface("vp", u);
            float r3 = surface("vp", v);
            float r4 = surface("name", s);
            float r5 = surface("nothere", w);
            if (s == "x")
                same = 1;
            Ci = color(r1 + 2 * r2 + 4 * r3 + 8 * r4 + 16 * r5, comp(c, 0) + u, v);
            Oi = color(same, w, 0);
        })");
    Batch b = facing_grid<float>(2, 1);
    auto errors = run_group(g, b, {});
    ASSERT_TRUE(errors.empty()) << errors[0];
    EXPECT_EQ(var3(b, "Ci", 0), (ref::Vec3<float>{12, -2, 2}));
    EXPECT_EQ(var3(b, "Oi", 0), (ref::Vec3<float>{1, -1, 0}));
}

// The seed's pair without its texture: with wavy the surface paints from the undisplaced
// point (N is tilted so that the displacement moves x and y); without it, from P.
TEST(Messages, WavyOldPReachesTheSurface) {
    for (bool with_wavy : {true, false}) {
        Group g;
        if (with_wavy) g.displacement = tree_shader("tests/shaders/seed/wavy.sl");
        g.surface = tree_shader("tests/shaders/lights/oldpprobe.sl");
        Batch b = facing_grid<float>(5, 2);
        auto& N = *b.find("N");
        for (size_t i = 0; i < b.count(); ++i) {
            N.at(0, i) = 0.6f;
            N.at(1, i) = 0.3f;
        }
        Batch before = b;
        auto errors = run_group(g, b, {});
        ASSERT_TRUE(errors.empty()) << errors[0];
        bool moved = false;
        for (size_t i = 0; i < b.count(); ++i) {
            EXPECT_EQ(var3(b, "Ci", i), var3(before, "P", i)) << i << (with_wavy ? " with" : " without");
            moved = moved || !(var3(b, "P", i) == var3(before, "P", i));
        }
        EXPECT_EQ(moved, with_wavy);
    }
}

// A light reads the surface's parameters as they are while the surface runs (an output it
// has just written), the displacement reads them before the surface ran (its bound
// values), and a light's Ol reaches the surface.
TEST(Messages, LiveAndBoundValues) {
    Group g;
    g.displacement = text_shader(R"(
        displacement readsurf(output varying float got = -1) { float k = -1; surface("Kd", k); got = k; })");
    g.surface = text_shader(R"(
        surface writer(float Kd = 0.5; output varying float mark = 0) {
            mark = s;
            color lit = 0, opacity = 0;
            illuminance(P) { lit += Cl; opacity += Ol; }
            Ci = lit;
            Oi = opacity;
        })",
                            {{"Kd", num(0.3f)}});
    g.lights.push_back(text_shader(R"(
        light marker() {
            float m = -1 + 0 * s; // varying, or the uniformity pass makes m uniform and a
                                  // varying output cannot be assigned to it
            surface("mark", m);
            illuminate(point(0, 0, 0)) { Cl = m; Ol = 0.5; }
        })"));
    Batch b = facing_grid<float>(4, 2);
    auto errors = run_group(g, b, {});
    ASSERT_TRUE(errors.empty()) << errors[0];
    for (size_t i = 0; i < b.count(); ++i) {
        EXPECT_EQ(b.find("got")->at(0, i), 0.3f) << i;
        EXPECT_EQ(var3(b, "Ci", i).x, b.find("s")->at(0, i)) << i;
        EXPECT_EQ(var3(b, "Oi", i).y, 0.5f) << i;
    }
}

// An atmosphere's illuminance runs the group's lights too.
TEST(Messages, AtmosphereIlluminance) {
    Group g;
    g.surface = tree_shader("shadeops/shaders/constant.sl");
    g.lights.push_back(tree_shader("shadeops/shaders/pointlight.sl", {{"from", num(0, 0, 0)}}));
    g.atmosphere = text_shader(R"(
        volume inscatter() { color c = 0; illuminance(P) { c += Cl; } Ci += c; })");
    Batch b = facing_grid<float>(3, 3);
    auto errors = run_group(g, b, {});
    ASSERT_TRUE(errors.empty()) << errors[0];
    for (size_t i = 0; i < b.count(); ++i) {
        ref::Vec3<float> p = var3(b, "P", i);
        EXPECT_FLOAT_EQ(var3(b, "Ci", i).x, 1 + 1 / ref::dot(p, p)) << i; // Cs + intensity/r²
    }
}

// shadername(kind) names the group's members; "light" the current light.
TEST(Messages, ShadernameNamesTheGroup) {
    Group g;
    g.displacement = tree_shader("tests/shaders/seed/wavy.sl");
    g.surface = text_shader(R"(
        surface names() {
            printf("%s %s %s|", shadername("displacement"), shadername("atmosphere"), shadername("surface"));
            illuminance(P) { printf("%s|", shadername("light")); }
        })");
    g.lights.push_back(tree_shader("shadeops/shaders/pointlight.sl"));
    g.atmosphere = tree_shader("shadeops/shaders/fog.sl");
    std::string printed;
    RunOptions opts;
    opts.print_output = &printed;
    Batch b = facing_grid<float>(2, 1);
    auto errors = run_group(g, b, opts);
    ASSERT_TRUE(errors.empty()) << errors[0];
    EXPECT_EQ(printed, "wavy fog names|pointlight|");
}

// A texture whose colour at (s, t) is (s, t, 0): what prepainted paints shows where it looked.
class CoordinateTexture final : public TextureService {
public:
    LookupStatus texture(const std::string&, const TextureOptions&, const LaneSet& lanes,
                         const TextureQuad& quad, int channels, float* const* out) const override {
        for (size_t i = 0; i < lanes.count; ++i) {
            if (!lanes.on(i)) continue;
            for (int c = 0; c < channels; ++c) out[c][i] = c == 0 ? quad.s[0][i] : c == 1 ? quad.t[0][i] : 0;
        }
        return {};
    }
    LookupStatus environment(const std::string&, const TextureOptions&, const LaneSet&,
                             const VectorQuad&, int, float* const*) const override {
        return {false, "no environments here"};
    }
    LookupStatus shadow(const std::string&, const TextureOptions&, const LaneSet&, const VectorQuad&,
                        float*) const override {
        return {false, "no shadows here"};
    }
    bool texture_info(const std::string&, const std::string&, TextureInfoValue&) const override {
        return false;
    }
};

// The seed's wavy + prepainted, verbatim: with wavy, prepainted paints from wavy's oldP (the
// undisplaced point); without it, from P. N is tilted so that the displacement moves x and y.
TEST(Messages, SeedWavyAndPrepainted) {
    CoordinateTexture texture;
    RunOptions opts;
    opts.textures = &texture;
    for (bool with_wavy : {true, false}) {
        Group g;
        if (with_wavy) g.displacement = tree_shader("tests/shaders/seed/wavy.sl");
        g.surface = tree_shader("tests/shaders/seed/prepainted.sl");
        Batch b = facing_grid<float>(6, 3);
        auto& N = *b.find("N");
        for (size_t i = 0; i < b.count(); ++i) N.at(0, i) = 0.8f;
        Batch before = b;
        auto errors = run_group(g, b, opts);
        ASSERT_TRUE(errors.empty()) << errors[0];
        bool moved = false;
        for (size_t i = 0; i < b.count(); ++i) {
            const ref::Vec3<float> p = var3(before, "P", i);
            EXPECT_EQ(var3(b, "Ci", i), (ref::Vec3<float>{0.5f * p.x, 0.5f * p.y, 0})) << i;
            moved = moved || var3(b, "P", i).x != p.x;
        }
        EXPECT_EQ(moved, with_wavy);
    }
}

} // namespace
} // namespace sljit::interp
