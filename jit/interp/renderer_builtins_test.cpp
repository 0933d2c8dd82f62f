// The renderer queries without a scene: names nobody set are not found (0, variable kept),
// rendererinfo knows the renderer, rays escape, depth maps the default clipping range.
#include "jit/interp/test_util.h"

namespace sljit::interp {
namespace {

using testing::compile_shader;
using testing::make_batch;

TEST(RendererBuiltins, LookupsOfUnsetNamesFailAndKeepTheVariable) {
    ir::Function fn = compile_shader(R"(
surface q() {
    float a = 7, o = 8, f = 0;
    string name = "kept";
    f += attribute("identifier:name", name);
    f += attribute("user:a", a);
    f += option("user:o", o);
    f += incident("Ci", a);
    f += opposite("Ci", o);
    Ci = color(a, o, f);
    Oi = name == "kept" ? 1 : 0;
})");
    Batch b = make_batch<float>(5);
    ASSERT_TRUE(run(fn, b, RunOptions{}).empty());
    for (size_t i = 0; i < 5; ++i) {
        EXPECT_EQ(b.find("Ci")->at(0, i), 7.0f);
        EXPECT_EQ(b.find("Ci")->at(1, i), 8.0f);
        EXPECT_EQ(b.find("Ci")->at(2, i), 0.0f);
        EXPECT_EQ(b.find("Oi")->at(0, i), 1.0f);
    }
}

TEST(RendererBuiltins, RendererinfoKnowsTheRendererAndItsVersion) {
    ir::Function fn = compile_shader(R"(
surface r() {
    string who = "", vs = "";
    uniform float v[4] = {9, 9, 9, 9};
    float ok = rendererinfo("renderer", who) + rendererinfo("versionstring", vs) +
               rendererinfo("version", v) + rendererinfo("nosuch", who);
    Ci = color(ok, v[1], who == "sljit" ? 1 : 0);
    Oi = vs == "0.1.0" ? 1 : 0;
})");
    Batch b = make_batch<float>(3);
    ASSERT_TRUE(run(fn, b, RunOptions{}).empty());
    EXPECT_EQ(b.find("Ci")->at(0, 0), 3.0f);
    EXPECT_EQ(b.find("Ci")->at(1, 0), 1.0f);
    EXPECT_EQ(b.find("Ci")->at(2, 0), 1.0f);
    EXPECT_EQ(b.find("Oi")->at(0, 0), 1.0f);
}

TEST(RendererBuiltins, RaysEscapeAnEmptySceneAndDepthUsesTheDefaultClipping) {
    ir::Function fn = compile_shader(R"(
surface t() {
    Ci = trace(P, N) + indirectdiffuse(P, N, 16) + occlusion(P, N, 16);
    Oi = depth(point(0, 0, 1e29));
})");
    Batch b = make_batch<float>(4);
    ASSERT_TRUE(run(fn, b, RunOptions{}).empty());
    for (size_t i = 0; i < 4; ++i)
        for (int c = 0; c < 3; ++c) EXPECT_EQ(b.find("Ci")->at(c, i), 0.0f);
    // (1e29 - 1e-10) / (1e30 - 1e-10) = 0.1 in float.
    EXPECT_FLOAT_EQ(b.find("Oi")->at(0, 0), 0.1f);
}

} // namespace
} // namespace sljit::interp
