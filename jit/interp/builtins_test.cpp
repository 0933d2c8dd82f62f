// Built-in calls through the real pipeline, checked lane by lane against runtime/ref called
// directly: math, noise family, spline, filterstep, transforms, color, fresnel, random, strings.
#include "jit/interp/test_util.h"

#include "jit/interp/builtins.h"
#include "runtime/ref/color.h"
#include "runtime/ref/filterstep.h"
#include "runtime/ref/math.h"
#include "runtime/ref/noise.h"
#include "runtime/ref/spline.h"
#include "runtime/ref/transform.h"

#include <cmath>
#include <functional>

// Ci = the triple expression e (point, vector or normal), copied componentwise.
#define TRIPLE(e) "vector q = " e "; Ci = color(xcomp(q), ycomp(q), zcomp(q));"

namespace sljit::interp {
namespace {

using testing::compile_shader;
using testing::kSizes;
using testing::make_batch;
using V = ref::Vec3<float>;

// Runs `body` (SL statements setting Ci) on batches of every size and compares Ci with
// want(P, s, t) per lane, exactly.
void check_ci(const std::string& body, const std::function<V(V, float, float)>& want,
              const RunOptions& opts = {}) {
    ir::Function fn = compile_shader("surface t() { " + body + " }");
    if (::testing::Test::HasFailure()) return;
    ASSERT_TRUE(missing_builtins(fn).empty()) << missing_builtins(fn)[0];
    for (size_t n : kSizes) {
        Batch b = make_batch<float>(n);
        auto errors = run(fn, b, opts);
        ASSERT_TRUE(errors.empty()) << errors[0];
        const auto& P = *b.find("P");
        for (size_t i = 0; i < n; ++i) {
            V p{P.at(0, i), P.at(1, i), P.at(2, i)};
            V w = want(p, b.find("s")->at(0, i), b.find("t")->at(0, i));
            V got{b.find("Ci")->at(0, i), b.find("Ci")->at(1, i), b.find("Ci")->at(2, i)};
            EXPECT_EQ(got, w) << body << "\n n " << n << " lane " << i << ": (" << got.x << ", "
                              << got.y << ", " << got.z << ") want (" << w.x << ", " << w.y
                              << ", " << w.z << ")";
        }
    }
}

TEST(Builtins, Math) {
    check_ci("Ci = color(sqrt(s - 0.5), pow(s - 0.5, t), log(s));", [](V, float s, float t) {
        return V{ref::safe_sqrt(s - 0.5f), ref::safe_pow(s - 0.5f, t), ref::safe_log(s)};
    });
    check_ci("Ci = color(mod(s * 7, 0.3), atan(s - 0.5, t - 0.5), acos(s * 3));", [](V, float s, float t) {
        return V{ref::safe_mod(s * 7, 0.3f), ref::safe_atan2(s - 0.5f, t - 0.5f), ref::safe_acos(s * 3)};
    });
    check_ci("Ci = color(round(s * 5 - 2.5), sign(s - 0.5), smoothstep(0.2, 0.7, s));", [](V, float s, float) {
        return V{ref::round_half_away(s * 5 - 2.5f), ref::sign(s - 0.5f), ref::smoothstep(0.2f, 0.7f, s)};
    });
    check_ci("Ci = color(inversesqrt(s), log(t + 2, 3), clamp(s * 3 - 1, 0, 1));", [](V, float s, float t) {
        return V{ref::safe_inversesqrt(s), ref::safe_log(t + 2, 3.0f), ref::clamp(s * 3 - 1, 0.0f, 1.0f)};
    });
    check_ci("Ci = mix(color(1, 0, 0), color(0, 0, 1), s) + color(step(0.5, s), 0, 0);", [](V, float s, float) {
        V m = ref::mix(V{1, 0, 0}, V{0, 0, 1}, s);
        return V{m.x + ref::step(0.5f, s), m.y + 0.0f, m.z + 0.0f};
    });
}

TEST(Builtins, NoiseFamily) {
    check_ci("Ci = color(float noise(P * 3), float noise(s * 5, t * 5), float cellnoise(P * 4));",
             [](V p, float s, float t) {
                 return V{ref::noise(p * 3.0f), ref::noise(s * 5, t * 5), ref::cellnoise(p * 4.0f)};
             });
    check_ci("Ci = color noise(P * 3, s);", [](V p, float s, float) { return ref::noise_vec3(p * 3.0f, s); });
    check_ci("Ci = color pnoise(P * 9, point(4, 4, 4));",
             [](V p, float, float) { return ref::pnoise_vec3(p * 9.0f, V{4, 4, 4}); });
    check_ci("Ci = color(float pnoise(s * 9, 3), float pnoise(s * 9, t * 9, 2, 5), float noise(s * 7));",
             [](V, float s, float t) {
                 return V{ref::pnoise(s * 9, 3.0f), ref::pnoise(s * 9, t * 9, 2.0f, 5.0f), ref::noise(s * 7)};
             });
    check_ci("Ci = color cellnoise(s * 10, t * 10);",
             [](V, float s, float t) { return ref::cellnoise_vec3(s * 10, t * 10); });
}

TEST(Builtins, SplineAndFilterstep) {
    check_ci("Ci = color(spline(s, 0, 1, 4, 2, 3), spline(\"bezier\", s, 0, 1, 4, 2), spline(\"linear\", t, 5, 1, 2, 0));",
             [](V, float s, float t) {
                 float a[] = {0, 1, 4, 2, 3}, b[] = {0, 1, 4, 2}, c[] = {5, 1, 2, 0};
                 return V{ref::spline<float>(ref::SplineBasis::kCatmullRom, s, a),
                          ref::spline<float>(ref::SplineBasis::kBezier, s, b),
                          ref::spline<float>(ref::SplineBasis::kLinear, t, c)};
             });
    check_ci("float k[5] = {0, 2, 1, 3, 5}; Ci = spline(\"bspline\", s, k);", [](V, float s, float) {
        float k[] = {0, 2, 1, 3, 5};
        float x = ref::spline<float>(ref::SplineBasis::kBspline, s, k);
        return V{x, x, x};
    });
    check_ci("Ci = spline(\"hermite\", s, color(0), color(1, 0, 0), color(1), color(0, 1, 0));", [](V, float s, float) {
        V k[] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 1}, {0, 1, 0}};
        return ref::spline<float>(ref::SplineBasis::kHermite, s, k);
    });
    check_ci("Ci = color(filterstep(0.5, s, s + 0.1), filterstep(0.5, s, s + 0.2, \"filter\", \"box\", \"width\", 2), 0);",
             [](V, float s, float) {
                 return V{ref::filterstep_interval(0.5f, s, s + 0.1f, ref::StepFilter::kCatmullRom, 1.0f),
                          ref::filterstep_interval(0.5f, s, s + 0.2f, ref::StepFilter::kBox, 2.0f), 0};
             });
}

TEST(Builtins, GeometryAndFresnel) {
    check_ci(TRIPLE("normalize(P) + rotate(P, s, point(0), point(0, 0, 1))"), [](V p, float s, float) {
        return ref::normalize(p) + ref::rotate(p, s, V{0, 0, 0}, V{0, 0, 1});
    });
    check_ci("Ci = color(length(P), distance(P, point(1, 0, 0)), ptlined(point(0), point(1, 1, 0), P));",
             [](V p, float, float) {
                 return V{ref::length(p), ref::distance(p, V{1, 0, 0}), ref::ptlined(V{0, 0, 0}, V{1, 1, 0}, p)};
             });
    check_ci("vector i = normalize(vector(s - 0.5, 0.2, -1));" TRIPLE("reflect(i, N) + refract(i, N, 1 / 1.5)"),
             [](V, float s, float) {
                 V i = ref::normalize(V{s - 0.5f, 0.2f, -1});
                 return ref::reflect(i, V{0, 0, 1}) + ref::refract(i, V{0, 0, 1}, 1 / 1.5f);
             });
    check_ci("float kr, kt; vector R, T; vector i = normalize(vector(s, 0, -1));"
             "fresnel(i, N, 1 / 1.3, kr, kt, R, T); Ci = color(kr, kt, xcomp(R) + zcomp(T));",
             [](V, float s, float) {
                 auto f = ref::fresnel(ref::normalize(V{s, 0, -1}), V{0, 0, 1}, 1 / 1.3f);
                 return V{f.kr, f.kt, f.r.x + f.t.z};
             });
    check_ci(TRIPLE("faceforward(vector(0, 0, -1), vector(0, s - 0.5, 1), vector(0, 1, 0))"),
             [](V, float s, float) { return ref::faceforward(V{0, 0, -1}, V{0, s - 0.5f, 1}, V{0, 1, 0}); });
}

TEST(Builtins, TransformsWithNamedSpaces) {
    RunOptions opts;
    // "world" to current: scale by 2, then translate by (1, 2, 3).
    opts.spaces["world"] = {2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 1, 2, 3, 1};
    ref::Mat4<float> w{{{2, 0, 0, 0}, {0, 2, 0, 0}, {0, 0, 2, 0}, {1, 2, 3, 1}}};
    ref::Mat4<float> inv = ref::inverse(w);
    check_ci(TRIPLE("transform(\"world\", P)"), [&](V p, float, float) { return ref::transform_point(inv, p); }, opts);
    check_ci(TRIPLE("transform(\"world\", \"current\", P)"),
             [&](V p, float, float) { return ref::transform_point(w, p); }, opts);
    check_ci(TRIPLE("vtransform(\"world\", vector(P)) + vector ntransform(\"world\", normal(P))"), [&](V p, float, float) {
        return ref::transform_vector(inv, p) + ref::transform_normal(inv, p);
    }, opts);
    check_ci(TRIPLE("point \"world\" (1, 2, 3)"),
             [&](V, float, float) { return ref::transform_point(w, V{1, 2, 3}); }, opts);
}

TEST(Builtins, Color) {
    check_ci("Ci = color \"hsv\" (s, t, 0.5);", [](V, float s, float t) {
        return ref::ctransform(ref::ColorSpace::kHsv, ref::ColorSpace::kRgb, V{s, t, 0.5f});
    });
    check_ci("Ci = ctransform(\"xyz\", color(s, t, 0.25));",
             [](V, float s, float t) { return ref::ctransform(ref::ColorSpace::kXyz, V{s, t, 0.25f}); });
}

TEST(Builtins, RandomIsKeyedBySeedPointSiteAndCount) {
    ir::Function fn = compile_shader(R"(
        surface r() { float a = random(); float b = random(); float c = 0, i;
                      for (i = 0; i < 2; i += 1) c = random();
                      Ci = color(a, b, c); })");
    Batch b = make_batch<float>(13);
    RunOptions opts;
    opts.seed = 42;
    ASSERT_TRUE(run(fn, b, opts).empty());
    for (uint32_t i = 0; i < 13; ++i) {
        EXPECT_EQ(b.find("Ci")->at(0, i), ref::random_value<float>(42, i, 0, 0));
        EXPECT_EQ(b.find("Ci")->at(1, i), ref::random_value<float>(42, i, 1, 0));
        EXPECT_EQ(b.find("Ci")->at(2, i), ref::random_value<float>(42, i, 2, 1)); // second run
    }
}

TEST(Builtins, Strings) {
    ir::Function fn = compile_shader(R"(
        surface p(string a = "ab";) {
            string c = concat(a, "c", "d");
            printf("%s %g %d|", c, match("^abc", c), 7.9);
            if (s > 0.5) printf("[%.2f %p]", s, P);
            Ci = match("x", c);
            printf("<%s|%s|%s>", shadername(), shadername("surface"), shadername("light"));
        })");
    Batch b = make_batch<float>(3);
    std::string text;
    RunOptions opts;
    opts.print_output = &text;
    ASSERT_TRUE(run(fn, b, opts).empty());
    // Point by point (print_order.h): the uniform printfs are point 0's, the varying one
    // only point 2's.
    EXPECT_EQ(text, "abcd 1 7|<p|p|>[0.67 0.666667 1.33333 2]");
    EXPECT_EQ(b.find("Ci")->at(0, 1), 0.0f);
}

TEST(Builtins, TableCoversTheRequiredNames) {
    const auto& t = builtin_table<float>();
    for (const char* name : {"sin.f.f", "atan.f.ff", "log.f.ff", "noise.c.pf", "pnoise.v.pfpf",
                             "cellnoise.p.ff", "random.p.", "spline.n.sfAn", "spline.c.fcccc_",
                             "filterstep.f.fff_p", "ctransform.c.ssc", "ntransform.n.smn",
                             "fresnel.x.vnfff", "format.s.s_a", "faceforward.v.vv"})
        EXPECT_TRUE(t.count(name)) << name;
    EXPECT_EQ(t.size(), builtin_table<double>().size());
}

} // namespace
} // namespace sljit::interp

namespace sljit::interp {
namespace {

// The double interpreter computes in double: results equal runtime/ref's double functions.
TEST(BuiltinsDouble, UseTheDoubleReference) {
    ir::Function fn = compile_shader(
        "surface d() { Ci = color(float noise(P * 3), pow(s, 1.7), spline(\"bspline\", t, 0, 3, 1, 2, 5)); }");
    for (size_t n : kSizes) {
        BatchD b = make_batch<double>(n);
        ASSERT_TRUE(run(fn, b, {}).empty());
        for (size_t i = 0; i < n; ++i) {
            const auto& P = *b.find("P");
            ref::Vec3<double> p{P.at(0, i), P.at(1, i), P.at(2, i)};
            double s = b.find("s")->at(0, i), t = b.find("t")->at(0, i);
            double k[] = {0, 3, 1, 2, 5};
            EXPECT_EQ(b.find("Ci")->at(0, i), ref::noise(p * 3.0));
            EXPECT_EQ(b.find("Ci")->at(1, i), ref::safe_pow(s, double(1.7f)));
            EXPECT_EQ(b.find("Ci")->at(2, i), ref::spline<double>(ref::SplineBasis::kBspline, t, k));
        }
    }
}

// Float and double runs of the same shader agree within 1e-4 (the values here are O(1)).
TEST(BuiltinsDouble, FloatAndDoubleAgree) {
    ir::Function fn = compile_shader(R"(
        surface fd() {
            float kr, kt; vector i = normalize(vector(s - 0.5, t, -1));
            fresnel(i, N, 1 / 1.33, kr, kt);
            color c = color "hsl" (s, 0.5, t) + ctransform("YIQ", color(s, t, 0.5));
            point q = rotate(P, 1.3, point(0), point(1, 1, 1));
            Ci = c * kr + color(kt, filterstep(0.3, s, t), spline(s, xcomp(q), 1, 0.3, ycomp(q), zcomp(q)))
                 + color cellnoise(P * 7) + color(pnoise(s * 13, 5), random() * 0, atan(t, s - 0.5));
        })");
    for (size_t n : kSizes) {
        Batch bf = make_batch<float>(n);
        BatchD bd = make_batch<double>(n);
        ASSERT_TRUE(run(fn, bf, {}).empty());
        ASSERT_TRUE(run(fn, bd, {}).empty());
        for (size_t i = 0; i < n; ++i)
            for (int c = 0; c < 3; ++c)
                EXPECT_NEAR(bf.find("Ci")->at(c, i), bd.find("Ci")->at(c, i), 1e-4)
                    << "n " << n << " lane " << i << " comp " << c;
    }
}

TEST(BuiltinsDouble, EmptyBatchRuns) {
    ir::Function fn = compile_shader("surface e() { Ci = noise(P); }");
    Batch b(0);
    b.add("P", 3);
    EXPECT_TRUE(run(fn, b, {}).empty());
    EXPECT_EQ(b.find("Ci")->data.size(), 0u);
}

} // namespace
} // namespace sljit::interp
