// The link step: bound parameters fold, unread outputs go, pow by small integers becomes
// multiplies — and the linked shader computes what the generic one computes.
#include "frontend/link/link.h"

#include "frontend/ir/printer.h"
#include "frontend/pipeline.h"
#include "jit/interp/interpreter.h"
#include "runtime/ref/math.h"
#include "tools/grid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

namespace sljit::link {
namespace {

ir::Function compile(const std::string& source) {
    auto c = compile_source("link_test.sl", source, CompileOptions{});
    EXPECT_TRUE(c->ok()) << c->diags.render(false);
    return c->ok() ? c->module.functions.at(0) : ir::Function();
}

Batch shade(const ir::Function& fn, const interp::RunOptions& opts = {}) {
    Batch b = cli::make_grid<float>({13, 7});
    std::vector<std::string> errors = interp::run(fn, b, opts);
    EXPECT_TRUE(errors.empty()) << (errors.empty() ? "" : errors.front());
    return b;
}

void expect_same(const Batch& a, const Batch& b, const char* var) {
    const auto* x = a.find(var);
    const auto* y = b.find(var);
    ASSERT_TRUE(x && y) << var;
    ASSERT_EQ(x->data.size(), y->data.size());
    for (size_t k = 0; k < x->data.size(); ++k) ASSERT_EQ(x->data[k], y->data[k]) << var << " [" << k << "]";
}

bool loads(const ir::Function& fn, const char* slot) {
    ir::SlotId s = fn.find_slot(slot);
    bool found = false;
    ir::walk(fn, [&](const ir::Inst& i) {
        if ((i.op == ir::Opcode::Load || i.op == ir::Opcode::LoadElem) && i.slot == s) found = true;
    });
    return found;
}

bool calls(const ir::Function& fn, const char* callee) {
    bool found = false;
    ir::walk(fn, [&](const ir::Inst& i) {
        if (ir::is_call(i.op) && i.name == callee) found = true;
    });
    return found;
}

const char* kPattern = R"(
surface pattern(float Kd = 0.5, freq = 4; color tint = color(1, 0.5, 0.25); string mode = "stripes") {
    float x = mod(s * freq, 1);
    if (mode == "stripes") x = step(0.5, x);
    Ci = Kd * tint * x * Cs;
    Oi = Os;
}
)";

TEST(Link, BoundParameterFoldsToTheSameResultAsTheOverride) {
    ir::Function generic = compile(kPattern);
    ir::Function linked = generic;
    LinkOptions lo;
    lo.params["Kd"] = Binding{{0.25f}, "", false};
    lo.params["mode"] = Binding{{}, "flat", true};
    LinkReport r = link_shader(linked, lo);
    ASSERT_TRUE(r.errors.empty()) << r.errors.front();
    EXPECT_FALSE(loads(linked, "Kd"));
    EXPECT_FALSE(loads(linked, "mode"));
    EXPECT_FALSE(loads(linked, "freq")); // a constant default folds too
    EXPECT_LT(r.insts_after, r.insts_before);

    interp::RunOptions opts;
    opts.params["Kd"] = interp::ParamValue(std::vector<float>{0.25f});
    opts.params["mode"] = interp::ParamValue("flat");
    expect_same(shade(generic, opts), shade(linked), "Ci");
}

TEST(Link, ParameterAssignedInTheBodyStaysAParameter) {
    ir::Function fn = compile("surface a(float k = 2) { k += time; Ci = k; }");
    LinkReport r = link_shader(fn, LinkOptions{});
    ASSERT_TRUE(r.errors.empty());
    EXPECT_TRUE(loads(fn, "k"));
    EXPECT_TRUE(std::find(r.folded_params.begin(), r.folded_params.end(), "k") == r.folded_params.end());
}

TEST(Link, BindingOfTheWrongShapeIsAnError) {
    ir::Function fn = compile(kPattern);
    LinkOptions lo;
    lo.params["tint"] = Binding{{1.0f}, "", false};
    lo.params["nosuch"] = Binding{{1.0f}, "", false};
    LinkReport r = link_shader(fn, lo);
    ASSERT_EQ(r.errors.size(), 2u);
    EXPECT_NE(r.errors[0].find("no parameter \"nosuch\""), std::string::npos);
    EXPECT_NE(r.errors[1].find("\"tint\" is u.v3"), std::string::npos);
}

TEST(Link, WriteOnlyOutputsNobodyReadsAreDropped) {
    const char* src = R"(
surface o(output varying float aov = 0) {
    aov = noise(P * 3);
    Oi = Os * 0.5;
    Ci = color(s, t, 0);
})";
    ir::Function fn = compile(src);
    LinkOptions lo;
    lo.outputs = std::vector<std::string>{"Ci"};
    LinkReport r = link_shader(fn, lo);
    ASSERT_TRUE(r.errors.empty()) << r.errors.front();
    EXPECT_EQ(r.dropped_outputs, (std::vector<std::string>{"aov", "Oi"}));
    EXPECT_FALSE(calls(fn, "noise.f.p"));
    Batch b = shade(fn);
    EXPECT_EQ(b.find("aov"), nullptr);
    EXPECT_EQ(b.find("Oi"), nullptr);
    ASSERT_NE(b.find("Ci"), nullptr);
}

TEST(Link, PowBySmallIntegersBecomesMultipliesWithinTheirRoundings) {
    for (int n : {-3, -1, 0, 1, 2, 5, 10, 16}) {
        std::string src = "surface p() { Ci = pow(s * 1.5, " + std::to_string(n) + "); }";
        ir::Function generic = compile(src);
        ir::Function linked = generic;
        LinkReport r = link_shader(linked, LinkOptions{});
        ASSERT_TRUE(r.errors.empty()) << r.errors.front();
        EXPECT_EQ(r.pow_rewrites, 1) << n;
        EXPECT_FALSE(calls(linked, "pow.f.ff")) << n;
        Batch g = shade(generic), l = shade(linked);
        const auto& gc = g.find("Ci")->data;
        const auto& lc = l.find("Ci")->data;
        for (size_t k = 0; k < gc.size(); ++k) {
            // Each of the at most 2·log2|n| + 1 multiplies (and the final divide) rounds once:
            // a relative error of at most (2·log2(16) + 2)·2^-24 ≈ 6e-7; 2e-6 leaves margin.
            float tol = 2e-6f * std::fabs(gc[k]);
            ASSERT_NEAR(lc[k], gc[k], tol) << "n = " << n << " lane " << k;
        }
    }
}

// The exponent is constant only once the bound parameter folds: plastic's specular takes
// pow(…, 1 / roughness), and 1 / 0.1 rounds to 10 in float.
TEST(Link, PowByAnExponentComputedFromBoundParametersBecomesMultiplies) {
    ir::Function fn = compile("surface p(float roughness = 0.1) { Ci = pow(s, 1 / roughness); }");
    LinkReport r = link_shader(fn, LinkOptions{});
    ASSERT_TRUE(r.errors.empty()) << r.errors.front();
    EXPECT_EQ(r.pow_rewrites, 1);
    EXPECT_FALSE(calls(fn, "pow.f.ff"));
}

TEST(Link, PowWithANonIntegerOrLargeExponentStays) {
    ir::Function fn = compile("surface p(float e = 2.5) { Ci = pow(s, e) + pow(t, 40); }");
    LinkReport r = link_shader(fn, LinkOptions{});
    EXPECT_EQ(r.pow_rewrites, 0);
    EXPECT_TRUE(calls(fn, "pow.f.ff"));
}

TEST(Link, EveryStandardShaderLinksAndVerifies) {
    std::filesystem::path dir = std::filesystem::path(SLJIT_SOURCE_DIR) / "shadeops" / "shaders";
    int n = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
        if (e.path().extension() != ".sl") continue;
        auto c = compile_file(e.path().string(), CompileOptions{});
        ASSERT_TRUE(c->ok()) << e.path();
        for (ir::Function fn : c->module.functions) {
            LinkOptions lo;
            lo.outputs = std::vector<std::string>{"Ci", "Oi", "P", "N", "Cl", "Ol"};
            LinkReport r = link_shader(fn, lo);
            EXPECT_TRUE(r.errors.empty()) << e.path() << ": " << (r.errors.empty() ? "" : r.errors[0]);
            ++n;
        }
    }
    EXPECT_GT(n, 10);
}

} // namespace
} // namespace sljit::link
