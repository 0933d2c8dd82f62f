// The derivatives pass: analytic derivatives checked by running the rewritten shaders in the
// reference interpreter on a grid with known globals (the plane of `sljit run`), the
// rewrite's structure, and that shaders without derivative calls are left untouched.
#include "frontend/passes/derivatives.h"

#include "frontend/ir/parser.h"
#include "frontend/ir/printer.h"
#include "frontend/passes/passes.h"
#include "frontend/pipeline.h"
#include "jit/interp/interpreter.h"
#include "frontend/check/symbols.h"
#include "shadeops/builtins.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

namespace sljit::passes {
namespace {

constexpr size_t kW = 16, kH = 9; // 144 points: not a multiple of any vector width

ir::Function compile(const std::string& source, bool optimize = true) {
    CompileOptions opts;
    opts.optimize = optimize;
    auto c = compile_source("derivs.sl", source, opts);
    if (!c->ok() || c->module.functions.empty()) {
        ADD_FAILURE() << "compile failed:\n" << c->diags.render(false);
        return ir::Function();
    }
    return c->module.functions[0];
}

// The plane of `sljit run`'s grid: u = (x + ½)/W, v = (y + ½)/H, du = 1/W, dv = 1/H,
// P = (2u − 1, 1 − 2v, 1), dPdu = (2, 0, 0), dPdv = (0, −2, 0), N = Ng = (0, 0, −1),
// s = u, t = v (with no dsdu … given: the pass's default parameterization).
template <typename T> BasicBatch<T> grid() {
    BasicBatch<T> b(kW * kH);
    auto& u = b.add("u", 1);
    auto& v = b.add("v", 1);
    auto& du = b.add("du", 1);
    auto& dv = b.add("dv", 1);
    auto& s = b.add("s", 1);
    auto& t = b.add("t", 1);
    auto& P = b.add("P", 3);
    auto& dPdu = b.add("dPdu", 3);
    auto& dPdv = b.add("dPdv", 3);
    auto& N = b.add("N", 3);
    auto& Ng = b.add("Ng", 3);
    for (size_t y = 0; y < kH; ++y)
        for (size_t x = 0; x < kW; ++x) {
            size_t i = y * kW + x;
            u.at(0, i) = (T(x) + T(0.5)) / T(kW);
            v.at(0, i) = (T(y) + T(0.5)) / T(kH);
            du.at(0, i) = T(1) / T(kW);
            dv.at(0, i) = T(1) / T(kH);
            s.at(0, i) = u.at(0, i);
            t.at(0, i) = v.at(0, i);
            P.at(0, i) = 2 * u.at(0, i) - 1;
            P.at(1, i) = 1 - 2 * v.at(0, i);
            P.at(2, i) = 1;
            dPdu.at(0, i) = 2;
            dPdv.at(1, i) = -2;
            N.at(2, i) = -1;
            Ng.at(2, i) = -1;
        }
    return b;
}

template <typename T>
BasicBatch<T> run_on_grid(const ir::Function& fn, BasicBatch<T> b = grid<T>(),
                          const interp::RunOptions& opts = {}) {
    std::vector<std::string> errors = interp::run(fn, b, opts);
    for (const std::string& e : errors) ADD_FAILURE() << e;
    return b;
}

float at(const Batch& b, const char* name, size_t i, int c = 0) { return b.find(name)->at(c, i); }

TEST(Derivatives, DuOfSquareIsTwoU) {
    Batch b = run_on_grid<float>(compile("surface t() { Ci = Du(u * u); }"));
    for (size_t i = 0; i < b.count(); ++i) EXPECT_FLOAT_EQ(at(b, "Ci", i), 2 * at(b, "u", i));
}

TEST(Derivatives, DvOfSineIsCosine) {
    Batch b = run_on_grid<float>(compile("surface t() { Ci = Dv(sin(v)); }"));
    for (size_t i = 0; i < b.count(); ++i)
        EXPECT_NEAR(at(b, "Ci", i), std::cos(at(b, "v", i)), 1e-6);
}

TEST(Derivatives, DuOfPIsdPdu) {
    Batch b = run_on_grid<float>(compile(R"(
        surface t(output varying vector pu = 0, pv = 0) { pu = Du(P); pv = Dv(P); })"));
    for (size_t i = 0; i < b.count(); ++i) {
        EXPECT_EQ(at(b, "pu", i, 0), 2);
        EXPECT_EQ(at(b, "pu", i, 1), 0);
        EXPECT_EQ(at(b, "pv", i, 1), -2);
        EXPECT_EQ(at(b, "pv", i, 2), 0);
    }
}

TEST(Derivatives, AreaOfThePlaneCell) {
    // |dPdu·du × dPdv·dv| = |(2/W, 0, 0) × (0, −2/H, 0)| = 4/(W·H).
    Batch b = run_on_grid<float>(compile("surface t() { Ci = area(P); }"));
    for (size_t i = 0; i < b.count(); ++i) EXPECT_FLOAT_EQ(at(b, "Ci", i), 4.0f / (kW * kH));
}

TEST(Derivatives, CalculatedNormalIsParallelToN) {
    Batch b = run_on_grid<float>(compile(R"(
        surface t(output varying normal n = 0) { n = normalize(calculatenormal(P)); })"));
    for (size_t i = 0; i < b.count(); ++i)
        for (int c = 0; c < 3; ++c) EXPECT_EQ(at(b, "n", i, c), at(b, "N", i, c));
}

TEST(Derivatives, DerivOfSquareByU) {
    // Deriv(u², u) = Du(u²)/Du(u) + Dv(u²)/Dv(u) = 2u + 0 (a zero denominator term is 0).
    Batch b = run_on_grid<float>(compile("surface t() { Ci = Deriv(u * u, u); }"));
    for (size_t i = 0; i < b.count(); ++i) EXPECT_FLOAT_EQ(at(b, "Ci", i), 2 * at(b, "u", i));
}

TEST(Derivatives, ThroughAVaryingIf) {
    Batch b = run_on_grid<float>(compile(R"(
        surface t() {
            float x = 0;
            if (u > 0.5) x = u * u; else x = 3 * u + v;
            Ci = color(Du(x), Dv(x), 0);
        })"));
    for (size_t i = 0; i < b.count(); ++i) {
        float u = at(b, "u", i);
        EXPECT_FLOAT_EQ(at(b, "Ci", i, 0), u > 0.5f ? 2 * u : 3.0f);
        EXPECT_FLOAT_EQ(at(b, "Ci", i, 1), u > 0.5f ? 0.0f : 1.0f);
    }
}

TEST(Derivatives, ThroughAVaryingLoopAccumulation) {
    // An fBm-like sum whose octave count varies per point (a masked loop):
    // Du(Σ sin(u·f)/f) = Σ cos(u·f).
    Batch b = run_on_grid<float>(compile(R"(
        surface t() {
            float sum = 0, f = 1;
            uniform float i;
            for (i = 0; i < 4 && i < 8 * u; i += 1) {
                sum += sin(u * f) / f;
                f *= 2;
            }
            Ci = Du(sum);
        })"));
    for (size_t i = 0; i < b.count(); ++i) {
        float u = at(b, "u", i), want = 0, f = 1;
        for (int k = 0; k < 4 && k < 8 * u; ++k, f *= 2) want += std::cos(u * f);
        EXPECT_NEAR(at(b, "Ci", i), want, 1e-5) << "u = " << u;
    }
}

TEST(Derivatives, ThroughAVaryingBreak) {
    // x = u·1.5^k, k the first count with x > 0.9: Du(x) = 1.5^k, k differing per point.
    Batch b = run_on_grid<float>(compile(R"(
        surface t() {
            float x = u, k = 0;
            while (k < 100) {
                x *= 1.5;
                k += 1;
                if (x > 0.9) break;
            }
            Ci = color(Du(x), k, 0);
        })"));
    for (size_t i = 0; i < b.count(); ++i) {
        float u = at(b, "u", i), x = u, scale = 1;
        do {
            x *= 1.5f;
            scale *= 1.5f;
        } while (!(x > 0.9f));
        EXPECT_FLOAT_EQ(at(b, "Ci", i, 0), scale) << "u = " << u << ", k = " << at(b, "Ci", i, 1);
    }
}

TEST(Derivatives, ThroughAUserFunctionWithEarlyReturn) {
    Batch b = run_on_grid<float>(compile(R"(
        float g(float a) {
            if (a > 0.5) return a * a;
            return 3 * a;
        }
        surface t() { Ci = Du(g(u)); })"));
    for (size_t i = 0; i < b.count(); ++i) {
        float u = at(b, "u", i);
        EXPECT_FLOAT_EQ(at(b, "Ci", i), u > 0.5f ? 2 * u : 3.0f);
    }
}

TEST(Derivatives, StoredThenReloadedLocal) {
    Batch b = run_on_grid<float>(compile(R"(
        surface t() {
            float x = u * u;
            x = x * u;      // u³
            float y = x;    // copied through a second local
            Ci = Du(y);
        })"));
    for (size_t i = 0; i < b.count(); ++i) {
        float u = at(b, "u", i);
        EXPECT_NEAR(at(b, "Ci", i), 3 * u * u, 1e-6);
    }
}

TEST(Derivatives, InAParameterDefaultAndThroughALocalArray) {
    // Initializers see the globals as given; array elements carry companions like scalars.
    Batch b = run_on_grid<float>(compile(R"(
        surface t(varying float w = Du(u * u)) {
            float a[3] = {0, 0, 0};
            uniform float i;
            for (i = 0; i < 3; i += 1) a[i] = u * i;
            Ci = color(w, Du(a[2]), Dv(a[1] + v));
        })"));
    for (size_t i = 0; i < b.count(); ++i) {
        EXPECT_FLOAT_EQ(at(b, "Ci", i, 0), 2 * at(b, "u", i));
        EXPECT_FLOAT_EQ(at(b, "Ci", i, 1), 2);
        EXPECT_FLOAT_EQ(at(b, "Ci", i, 2), 1);
    }
}

TEST(Derivatives, DisplacedPlaneNormal) {
    // P' = P + 0.1u²N with N = (0, 0, −1): ∂P'/∂u = (2, 0, −0.2u), ∂P'/∂v = (0, −2, 0), so
    // calculatenormal(P') = (−0.4u, 0, −4).
    Batch b = run_on_grid<float>(compile(R"(
        displacement t() { P += 0.1 * u * u * N; N = calculatenormal(P); })"));
    for (size_t i = 0; i < b.count(); ++i) {
        float u = at(b, "u", i);
        EXPECT_NEAR(at(b, "N", i, 0), -0.4f * u, 1e-6);
        EXPECT_NEAR(at(b, "N", i, 1), 0, 1e-6);
        EXPECT_NEAR(at(b, "N", i, 2), -4, 1e-6);
    }
}

TEST(Derivatives, FilterstepFromTheDerivatives) {
    // filterstep(edge, s): 0 far left of the edge, 1 far right, ½ at it, monotone in s. Its
    // filter is |Du(s)·du| + |Dv(s)·dv| = one column wide, times "width".
    ir::Function fn = compile(R"(
        surface t(float edge = 0.5) {
            Ci = color(filterstep(edge, s), filterstep(edge, s, "width", 8), 0);
        })");
    interp::RunOptions opts;
    constexpr size_t kEdgeColumn = 7;
    opts.params["edge"] = std::vector<float>{(kEdgeColumn + 0.5f) / kW};
    Batch b = run_on_grid<float>(fn, grid<float>(), opts);
    for (size_t y = 0; y < kH; ++y) {
        size_t row = y * kW;
        for (int c = 0; c < 2; ++c) {
            EXPECT_EQ(at(b, "Ci", row + 0, c), 0);
            EXPECT_EQ(at(b, "Ci", row + kW - 1, c), 1);
            EXPECT_FLOAT_EQ(at(b, "Ci", row + kEdgeColumn, c), 0.5f);
            for (size_t x = 1; x < kW; ++x)
                EXPECT_LE(at(b, "Ci", row + x - 1, c), at(b, "Ci", row + x, c));
        }
        // One column wide: the neighbouring columns lie on the ends of its support.
        EXPECT_EQ(at(b, "Ci", row + kEdgeColumn - 1, 0), 0);
        EXPECT_EQ(at(b, "Ci", row + kEdgeColumn + 1, 0), 1);
        // Eight columns wide: they are well inside it.
        EXPECT_GT(at(b, "Ci", row + kEdgeColumn - 1, 1), 0);
        EXPECT_LT(at(b, "Ci", row + kEdgeColumn + 1, 1), 1);
    }
}

TEST(Derivatives, TextureCoordinatesDefaultToUV) {
    // No dsdu, dsdv, dtdu, dtdv in the batch: s = u, t = v, so Du(s) = 1 and Dv(t) = 1.
    ir::Function fn = compile(R"(
        surface t() { Ci = color(Du(s), Dv(s), Dv(t)) + color(0, 0, Du(t)); })");
    Batch b = run_on_grid<float>(fn);
    for (size_t i = 0; i < b.count(); ++i) {
        EXPECT_EQ(at(b, "Ci", i, 0), 1);
        EXPECT_EQ(at(b, "Ci", i, 1), 0);
        EXPECT_EQ(at(b, "Ci", i, 2), 1);
    }
    // Given ones are used as they are.
    Batch g = grid<float>();
    for (const auto& [name, value] : {std::pair{"dsdu", 0.5f}, {"dsdv", 0.25f}, {"dtdu", -1.0f},
                                      {"dtdv", 2.0f}})
        g.add(name, 1).data.assign(g.count(), value);
    b = run_on_grid<float>(fn, std::move(g));
    for (size_t i = 0; i < b.count(); ++i) {
        EXPECT_EQ(at(b, "Ci", i, 0), 0.5f);
        EXPECT_EQ(at(b, "Ci", i, 1), 0.25f);
        EXPECT_EQ(at(b, "Ci", i, 2), 2.0f - 1.0f);
    }
}

TEST(Derivatives, AUserVariableNamedLikeAHiddenGlobalIsRenamed) {
    ir::Function fn = compile("surface t() { float dsdu = 2; Ci = Du(s) + dsdu; }");
    EXPECT_EQ(fn.slots[fn.find_slot("dsdu")].kind, ir::SlotKind::Global);
    Batch g = grid<float>();
    g.add("dsdu", 1).data.assign(g.count(), 0.5f);
    Batch b = run_on_grid<float>(fn, std::move(g));
    for (size_t i = 0; i < b.count(); ++i) EXPECT_EQ(at(b, "Ci", i), 2.5f);
}

TEST(Derivatives, OtherBuiltinsByForwardDifference) {
    // Other built-ins are differenced over the grid spacing, as a grid renderer does; a
    // matrix argument moves along its own partial too.
    Batch b = run_on_grid<float>(compile(R"(
        surface t(output varying float m = 0, m_diff = 0) {
            Ci = color(Du(noise(u * 4)), (noise((u + du) * 4) - noise(u * 4)) / du, 0);
            m = Du(determinant(matrix(1 + u) * 2));
            m_diff = (determinant(matrix(1 + u + du) * 2) - determinant(matrix(1 + u) * 2)) / du;
        })"));
    for (size_t i = 0; i < b.count(); ++i) {
        EXPECT_NEAR(at(b, "Ci", i, 0), at(b, "Ci", i, 1), 1e-5);
        EXPECT_NEAR(at(b, "m", i), at(b, "m_diff", i), 1e-3 * std::abs(at(b, "m_diff", i)));
        EXPECT_GT(at(b, "m", i), 0);
    }
}

TEST(Derivatives, MathBuiltinsAgreeWithForwardDifferences) {
    // Exact chain rules against (f(u + h) − f(u))/h with a small h, in double precision.
    const char* kExprs[] = {"exp(u)",         "log(u + 1)",       "pow(u + 1, v + 2)",
                            "sqrt(u)",        "inversesqrt(u)",   "atan(u, v + 0.5)",
                            "asin(u - 0.5)",  "tan(u)",           "mod(3 * u, 0.7)",
                            "mix(u, v, u)",   "smoothstep(0.2, 0.8, u)", "abs(u - 0.5)",
                            "length(P)",      "distance(P, point(u, 0, 0))",
                            "clamp(u * 3, 0.5, 2)", "xcomp(normalize(P))",
                            "zcomp(reflect(P, normalize(P + vector(u, 0, 0))))",
                            "comp(color(u, u * u, 1), 2 * u)", "comp(matrix(u * u) * 3, 1, 1)"};
    for (const char* e : kExprs) {
        ir::Function fn = compile(std::string("surface t(output varying float d = 0, f = 0) {"
                                              " float x = ") +
                                  e + "; d = Du(x); f = x; }");
        BatchD b = run_on_grid<double>(fn);
        constexpr double h = 1e-6;
        BatchD moved = grid<double>();
        for (size_t i = 0; i < moved.count(); ++i) {
            moved.find("u")->at(0, i) += h;
            moved.find("s")->at(0, i) += h;
            moved.find("P")->at(0, i) += 2 * h;
        }
        moved = run_on_grid<double>(fn, std::move(moved));
        for (size_t i = 0; i < b.count(); ++i) {
            double want = (moved.find("f")->at(0, i) - b.find("f")->at(0, i)) / h;
            double got = b.find("d")->at(0, i);
            EXPECT_NEAR(got, want, 1e-4 * (1 + std::abs(want))) << e << " at point " << i;
        }
    }
}

// A random smooth expression over u and v (bounded: exp and pow see bounded arguments).
std::string random_smooth(std::mt19937& rng, int depth) {
    std::uniform_int_distribution<int> pick(0, depth <= 0 ? 2 : 11);
    std::uniform_int_distribution<int> digit(1, 9);
    auto sub = [&] { return random_smooth(rng, depth - 1); };
    switch (pick(rng)) {
    case 0: return "u";
    case 1: return "v";
    case 2: return "0." + std::to_string(digit(rng));
    case 3: return "(" + sub() + " + " + sub() + ")";
    case 4: return "(" + sub() + " - " + sub() + ")";
    case 5: return "(" + sub() + " * " + sub() + ")";
    case 6: return "(" + sub() + " / (1.5 + sin(" + sub() + ")))";
    case 7: return "sin(" + sub() + ")";
    case 8: return "exp(cos(" + sub() + "))";
    case 9: return "sqrt(1 + " + sub() + " * " + sub() + ")";
    case 10: return "mix(" + sub() + ", " + sub() + ", " + sub() + ")";
    default: return "pow(1.5 + sin(" + sub() + "), cos(" + sub() + "))";
    }
}

TEST(Derivatives, RandomSmoothProgramsAgreeWithDifferences) {
    // 100 random programs (an expression, a varying if choosing between two more, a loop
    // accumulating a fourth): Du and Dv against forward differences in double precision.
    std::mt19937 rng(1234);
    for (int n = 0; n < 100; ++n) {
        std::string a = random_smooth(rng, 3), b = random_smooth(rng, 3),
                    c = random_smooth(rng, 3), d = random_smooth(rng, 2);
        std::string src = "surface t(output varying float du_ = 0, dv_ = 0, f = 0) {\n"
                          "  float x = " + a + ", y;\n"
                          "  if (x > 0.537) y = " + b + "; else y = " + c + ";\n"
                          "  uniform float i; float acc = 0;\n"
                          "  for (i = 0; i < 3; i += 1) acc += y * " + d + " / (i + 1);\n"
                          "  f = x + acc; du_ = Du(f); dv_ = Dv(f);\n}\n";
        ir::Function fn = compile(src);
        BatchD base = run_on_grid<double>(fn);
        constexpr double h = 1e-7;
        for (int dir = 0; dir < 2; ++dir) {
            BatchD moved = grid<double>();
            for (size_t i = 0; i < moved.count(); ++i) {
                moved.find(dir == 0 ? "u" : "v")->at(0, i) += h;
                moved.find(dir == 0 ? "s" : "t")->at(0, i) += h;
                moved.find("P")->at(dir, i) += dir == 0 ? 2 * h : -2 * h;
            }
            moved = run_on_grid<double>(fn, std::move(moved));
            size_t mismatches = 0;
            for (size_t i = 0; i < base.count(); ++i) {
                double want = (moved.find("f")->at(0, i) - base.find("f")->at(0, i)) / h;
                double got = base.find(dir == 0 ? "du_" : "dv_")->at(0, i);
                mismatches += std::abs(got - want) > 1e-4 * (1 + std::abs(want));
            }
            // No grid point lies within h of the if's threshold (0.537) in these programs;
            // one that did would difference across the jump.
            EXPECT_EQ(mismatches, 0u) << src;
        }
    }
}

TEST(Derivatives, DoubleAgreesWithFloat) {
    // Float and double runs of the same derivative code differ by float rounding only:
    // relative 1e-5 over an fBm-like sum of octaves (a few ulps per operation).
    ir::Function fn = compile(R"(
        surface t() {
            float sum = 0, f = 1, i;
            for (i = 0; i < 5; i += 1) { sum += abs(sin(u * f * 7) * cos(v * f * 3)) / f; f *= 2; }
            Ci = color(Du(sum) * du, Dv(sum) * dv, area(P * (1 + sum)));
        })");
    Batch bf = run_on_grid<float>(fn);
    BatchD bd = run_on_grid<double>(fn);
    for (size_t i = 0; i < bf.count(); ++i)
        for (int c = 0; c < 3; ++c) {
            double d = bd.find("Ci")->at(c, i);
            EXPECT_NEAR(bf.find("Ci")->at(c, i), d, 1e-5 * (1 + std::abs(d)));
        }
}

TEST(Derivatives, NoDerivativeCallsLeaveTheIRAsItWas) {
    ir::Function fn = compile(R"(
        surface t(float Kd = 0.5) {
            float x = s * s;
            if (x > 0.25) x = sin(x);
            Ci = Kd * x * Cs + noise(P);
        })",
                              false);
    std::string before = ir::print(fn);
    EXPECT_FALSE(run_derivatives(fn));
    EXPECT_EQ(ir::print(fn), before);
}

TEST(Derivatives, NoDerivativeCallRemains) {
    ir::Function fn = compile(R"(
        surface t(string map = "m.tx") {
            float f = filterstep(0.5, s) + Du(s) + Deriv(t, s) + area(P);
            color c = texture(map) + texture(map, s, t) + environment(map, I);
            Ci = c * (f + shadow(map, P)) + color(calculatenormal(P));
        })");
    ir::walk(fn, [](const ir::Inst& i) {
        if (ir::is_call(i.op)) {
            EXPECT_EQ(derivs::classify_callee(i.name), derivs::DerivCall::None) << i.name;
        }
    });
}

TEST(Derivatives, MalformedCallsInHandWrittenIRAreLeftAlone) {
    // The verifier does not know built-in signatures; a Du with no argument must not crash.
    ir::Function fn;
    std::string error;
    ASSERT_TRUE(ir::parse_function(R"(surface @t {
    global $Ci v.v3

    %0 = call v.v3 @Du.c.c()
    %1 = call v.f32 @filterstep.f.ff_p(%0)
    store $Ci, %0
}
)",
                                   fn, error))
        << error;
    std::string before = ir::print(fn);
    EXPECT_FALSE(run_derivatives(fn));
    EXPECT_EQ(ir::print(fn), before);
}

TEST(Derivatives, RecognizesExactlyTheBuiltinsFlaggedDerivs) {
    for (const auto& [name, overloads] : builtin_overloads())
        for (const Overload& o : overloads)
            EXPECT_EQ(derivs::classify_callee(o.mangled) != derivs::DerivCall::None,
                      (o.flags & kDerivs) != 0)
                << o.mangled;
}

} // namespace
} // namespace sljit::passes
