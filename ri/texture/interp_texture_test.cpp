// The interpreter's texture built-ins (jit/interp/builtins_texture.cpp) with the OIIO service
// in RunOptions, and without any service (the core build): SL in, values out.
#include "jit/interp/interpreter.h"
#include "ri/texture/oiio_texture_service.h"
#include "ri/texture/test_util.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace sljit::tex {
namespace {

// Four points at the centres of checker.tx's texels (0,0), (1,0), (0,1), (5,3), with P and
// N given per point.
Batch make_points(const std::vector<std::array<float, 3>>& P = {},
                  const std::vector<std::array<float, 3>>& N = {}) {
    const float st[4][2] = {{0.5f, 0.5f}, {1.5f, 0.5f}, {0.5f, 1.5f}, {5.5f, 3.5f}};
    Batch b(4);
    auto& s = b.add("s", 1);
    auto& t = b.add("t", 1);
    auto& p = b.add("P", 3);
    auto& n = b.add("N", 3);
    for (size_t i = 0; i < 4; ++i) {
        s.at(0, i) = st[i][0] / 8;
        t.at(0, i) = st[i][1] / 8;
        for (int c = 0; c < 3; ++c) {
            if (i < P.size()) p.at(c, i) = P[i][size_t(c)];
            if (i < N.size()) n.at(c, i) = N[i][size_t(c)];
        }
    }
    return b;
}

// checker.tx's texels: (x + y) even is (1, 0.5, 0.25), odd is (0, 0.25, 0.75).
const float kEven[3] = {1.f, 0.5f, 0.25f}, kOdd[3] = {0.f, 0.25f, 0.75f};
const float* const kExpected[4] = {kEven, kOdd, kOdd, kEven};

struct RunResult {
    std::vector<std::string> errors, warnings;
};

RunResult run(const std::string& source, Batch& b, const TextureService* ts,
              std::map<std::string, interp::ParamValue> params = {}) {
    ir::Function fn = compile_shader(source);
    interp::RunOptions opts;
    opts.textures = ts;
    opts.params = std::move(params);
    RunResult r;
    opts.warnings = &r.warnings;
    r.errors = interp::run(fn, b, opts);
    return r;
}

TEST(InterpTexture, EveryFormOfTexture) {
    OiioTextureService ts;
    Batch b = make_points();
    RunResult r = run(R"(
        surface t(string map = ""; varying float blur = 0;
                  output varying color implicit = 0; output varying color filled = 0;
                  output varying float green = 0) {
            Ci = texture(map, s, t);
            Oi = texture(map, s, t, s, t, s, t, s, t);
            implicit = texture(map);
            green = texture(map[1], s, t, "blur", blur);
            filled = texture(map[1], s, t, "fill", 0.5, "filter", "box");
        })",
                      b, &ts, {{"map", interp::ParamValue(texture_path("checker.tx"))}});
    ASSERT_TRUE(r.errors.empty()) << r.errors[0];
    EXPECT_TRUE(r.warnings.empty()) << r.warnings[0];
    const auto* Ci = b.find("Ci");
    const auto* Oi = b.find("Oi");
    const auto* implicit = b.find("implicit");
    const auto* filled = b.find("filled");
    const auto* green = b.find("green");
    ASSERT_TRUE(Ci && Oi && implicit && filled && green);
    for (size_t i = 0; i < 4; ++i) {
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(Ci->at(c, i), kExpected[i][c], 1e-6f) << i;
            EXPECT_NEAR(Oi->at(c, i), kExpected[i][c], 1e-6f) << i;
            EXPECT_NEAR(implicit->at(c, i), kExpected[i][c], 1e-6f) << i;
        }
        EXPECT_NEAR(green->at(0, i), kExpected[i][1], 1e-6f) << i;  // map[1]: green
        EXPECT_NEAR(filled->at(0, i), kExpected[i][1], 1e-6f) << i; // map[1]: green, blue,
        EXPECT_NEAR(filled->at(1, i), kExpected[i][2], 1e-6f) << i; // then the fill
        EXPECT_EQ(filled->at(2, i), 0.5f) << i;
    }
}

TEST(InterpTexture, DoublePrecisionRunMatchesTheTexels) {
    OiioTextureService ts;
    const Batch f = make_points();
    BatchD b(4);
    for (const char* name : {"s", "t"}) {
        auto& v = b.add(name, 1);
        for (size_t i = 0; i < 4; ++i)
            v.at(0, i) = f.find(name)->at(0, i);
    }
    b.add("P", 3);
    ir::Function fn = compile_shader("surface d(string map = \"\") { Ci = texture(map, s, t); }");
    interp::RunOptions opts;
    opts.textures = &ts;
    opts.params["map"] = interp::ParamValue(texture_path("checker.tx"));
    ASSERT_TRUE(interp::run(fn, b, opts).empty());
    for (size_t i = 0; i < 4; ++i)
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(b.find("Ci")->at(c, i), kExpected[i][c], 1e-6) << i;
}

TEST(InterpTexture, ImplicitCoordinatesReadSAndT) {
    OiioTextureService ts;
    Batch b = make_points();
    RunResult r =
        run("surface t(string map = \"\") { float x = s + t; Ci = texture(map) + x * 0; }", b, &ts,
            {{"map", interp::ParamValue(texture_path("checker.tx"))}});
    ASSERT_TRUE(r.errors.empty()) << r.errors[0];
    for (size_t i = 0; i < 4; ++i)
        EXPECT_NEAR(b.find("Ci")->at(2, i), kExpected[i][2], 1e-6f);
}

TEST(InterpTexture, EnvironmentOfTheNormal) {
    OiioTextureService ts;
    Batch b = make_points({}, {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, 0, 0}});
    RunResult r = run("surface e(string map = \"\") { Ci = environment(map, N); "
                      "Oi = environment(map, N, N, N, N); }",
                      b, &ts, {{"map", interp::ParamValue(texture_path("latlong.tx"))}});
    ASSERT_TRUE(r.errors.empty()) << r.errors[0];
    const auto* Ci = b.find("Ci");
    auto red = [](float s) { return (s * 64 - 0.5f) / 63; }; // latlong.tx's ramps
    auto green = [](float t) { return (t * 32 - 0.5f) / 31; };
    EXPECT_NEAR(Ci->at(0, 0), red(0.25f), 2e-3f); // +x
    EXPECT_NEAR(Ci->at(1, 0), green(0.5f), 2e-3f);
    EXPECT_NEAR(Ci->at(1, 1), 0.f, 2e-3f);        // +y: the top row
    EXPECT_NEAR(Ci->at(0, 2), red(0.5f), 2e-3f);  // +z: the centre
    EXPECT_NEAR(Ci->at(0, 3), red(0.75f), 2e-3f); // -x
    for (size_t i = 0; i < 4; ++i)
        for (int c = 0; c < 3; ++c)
            EXPECT_EQ(b.find("Oi")->at(c, i), Ci->at(c, i));
}

TEST(InterpTexture, ShadowInWorldSpace) {
    OiioTextureService ts;
    // Current space is world moved 10 along z: the test points are depth.tx's cases.
    Batch b = make_points({{-0.5f, 0, 12}, {-0.5f, 0, 10.5f}, {0.5f, 0, 12}, {-0.5f, 0, 11.05f}});
    ir::Function fn = compile_shader(R"(
        surface sh(string map = "") {
            Ci = shadow(map, P);
            Oi = shadow(map, P, P, P, P, "bias", 0.1);
        })");
    interp::RunOptions opts;
    opts.textures = &ts;
    opts.params["map"] = interp::ParamValue(texture_path("depth.tx"));
    opts.spaces["world"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 10, 1};
    ASSERT_TRUE(interp::run(fn, b, opts).empty());
    const float shadowed[4] = {1, 0, 0, 1}, biased[4] = {1, 0, 0, 0};
    for (size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(b.find("Ci")->at(0, i), shadowed[i]) << i;
        EXPECT_EQ(b.find("Oi")->at(0, i), biased[i]) << i;
    }
}

TEST(InterpTexture, RaytracedShadowNeedsAScene) {
    OiioTextureService ts;
    Batch b = make_points({{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}});
    RunResult r = run("surface r() { Ci = shadow(\"raytrace\", P); }", b, &ts);
    ASSERT_TRUE(r.errors.empty()) << r.errors[0];
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_NE(r.warnings[0].find("RI layer"), std::string::npos) << r.warnings[0];
    for (size_t i = 0; i < 4; ++i)
        EXPECT_EQ(b.find("Ci")->at(0, i), 0.f);
}

TEST(InterpTexture, TextureInfo) {
    OiioTextureService ts;
    Batch b = make_points();
    RunResult r = run(R"(
        surface i(string map = ""; string shadowmap = ""; output uniform float isshadow = 0) {
            uniform float res[2];
            uniform float n = 0;
            uniform string kind = "";
            uniform matrix m = 0;
            float a = textureinfo(map, "resolution", res);
            float c = textureinfo(map, "channels", n);
            float k = textureinfo(shadowmap, "type", kind);
            float v = textureinfo(shadowmap, "viewingmatrix", m);
            float bad = textureinfo(map, "resolution", n); /* a float cannot hold two */
            float none = textureinfo("no/such/file.tx", "resolution", res);
            Ci = color(res[0], res[1], n);
            Oi = color(a + c + k + v, bad + none, comp(m, 3, 2));
            if (kind == "shadow") isshadow = 1;
        })",
                      b, &ts,
                      {{"map", interp::ParamValue(texture_path("latlong.tx"))},
                       {"shadowmap", interp::ParamValue(texture_path("depth.tx"))}});
    ASSERT_TRUE(r.errors.empty()) << r.errors[0];
    EXPECT_EQ(b.find("Ci")->at(0, 0), 64.f);
    EXPECT_EQ(b.find("Ci")->at(1, 0), 32.f);
    EXPECT_EQ(b.find("Ci")->at(2, 0), 3.f);
    EXPECT_EQ(b.find("Oi")->at(0, 0), 4.f);
    EXPECT_EQ(b.find("Oi")->at(1, 0), 0.f);
    EXPECT_EQ(b.find("Oi")->at(2, 0), 1.f); // worldtocamera's z translation
    EXPECT_EQ(b.find("isshadow")->at(0, 0), 1.f);
}

TEST(InterpTexture, MissingFileWarnsOncePerName) {
    OiioTextureService ts;
    Batch b = make_points();
    RunResult r = run(R"(
        surface m() {
            Ci = texture("no/such/a.tx", s, t, "fill", 0.25) + texture("no/such/a.tx", t, s);
            Oi = texture("no/such/b.tx", s, t);
        })",
                      b, &ts);
    ASSERT_TRUE(r.errors.empty()) << r.errors[0];
    ASSERT_EQ(r.warnings.size(), 2u);
    EXPECT_NE(r.warnings[0].find("no/such/a.tx"), std::string::npos) << r.warnings[0];
    EXPECT_NE(r.warnings[1].find("no/such/b.tx"), std::string::npos) << r.warnings[1];
    for (size_t i = 0; i < 4; ++i)
        EXPECT_EQ(b.find("Ci")->at(0, i), 0.25f);
}

TEST(InterpTexture, WithoutAServiceWarnsAndFills) {
    Batch b = make_points();
    RunResult r = run(R"(
        surface n() {
            Ci = texture("a.tx", s, t, "fill", 0.5) + environment("a.tx", N);
            Oi = shadow("b.tx", P);
        })",
                      b, nullptr);
    ASSERT_TRUE(r.errors.empty()) << r.errors[0];
    ASSERT_EQ(r.warnings.size(), 2u); // once per name, over 4 lanes and two calls
    EXPECT_NE(r.warnings[0].find("no texture service"), std::string::npos) << r.warnings[0];
    for (size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(b.find("Ci")->at(0, i), 0.5f);
        EXPECT_EQ(b.find("Oi")->at(0, i), 0.f);
    }
}

TEST(InterpTexture, BadParametersWarn) {
    OiioTextureService ts;
    Batch b = make_points();
    RunResult r =
        run("surface p(string map = \"\") { Ci = texture(map, s, t, \"filter\", \"sinc\", "
            "\"wobble\", 1); }",
            b, &ts, {{"map", interp::ParamValue(texture_path("checker.tx"))}});
    ASSERT_TRUE(r.errors.empty()) << r.errors[0];
    ASSERT_EQ(r.warnings.size(), 2u);
    EXPECT_NE(r.warnings[0].find("sinc"), std::string::npos);
    EXPECT_NE(r.warnings[1].find("wobble"), std::string::npos);
    EXPECT_NEAR(b.find("Ci")->at(0, 0), 1.f, 1e-6f); // the lookup still happened
}

} // namespace
} // namespace sljit::tex
