// interp::run's contract through the JIT: parameter overrides (uniform, per point, string),
// globals (missing P, Cs/Os defaults, wrong sizes), written-back outputs, arrays with
// garbage indices, random() and printf, and run() from several threads at once.
#include "jit/x86/test_support.h"
#include "tools/grid.h"

#include <limits>
#include <thread>

namespace sljit::x86::testing {
namespace {

class ContractTest : public ::testing::TestWithParam<Target> {
protected:
    void SetUp() override {
        if (!cpu_has(GetParam())) GTEST_SKIP() << "this CPU has no " << target_name(GetParam());
    }
    void same(const std::string& src, const Batch& batch, const interp::RunOptions& opts) {
        ir::Function fn = compile_shader(src);
        EXPECT_EQ(differential(fn, GetParam(), batch, opts, 0), "") << src;
    }
};

const char* const kParams = R"(surface params(float Kd = 0.5; varying float bump = s * 2;
                                 color tint = color(1, 0, 0); string label = "x";
                                 float later = Kd + 1; output varying float seen = 0) {
    seen = bump + later;
    Ci = tint * Kd + color(bump, later, label == "yes" ? 1 : 0);
})";

TEST_P(ContractTest, ParameterOverrides) {
    Batch grid = cli::make_grid<float>({5, 3});
    same(kParams, grid, {});
    interp::RunOptions opts;
    opts.params["Kd"] = std::vector<float>{0.25f};
    opts.params["tint"] = std::vector<float>{0.1f, 0.2f, 0.3f};
    opts.params["label"] = "yes";
    std::vector<float> per_point(grid.count());
    for (size_t i = 0; i < per_point.size(); ++i) per_point[i] = float(i) * 0.5f;
    opts.params["bump"] = per_point;
    same(kParams, grid, opts);
}

TEST_P(ContractTest, BadOverridesAndGlobalsAreTheInterpretersErrors) {
    Batch grid = cli::make_grid<float>({4, 2});
    interp::RunOptions opts;
    opts.params["nope"] = std::vector<float>{1};
    same(kParams, grid, opts);
    opts.params.clear();
    opts.params["tint"] = std::vector<float>{1, 2};
    same(kParams, grid, opts);
    opts.params.clear();
    opts.params["label"] = std::vector<float>{1};
    same(kParams, grid, opts);
    Batch no_p(3);
    no_p.add("s", 1);
    same("surface needs_p() { Ci = color(P); }", no_p, {});
    Batch wrong(3);
    wrong.add("P", 3);
    wrong.add("s", 3);
    same("surface wrong_size() { Ci = s; }", wrong, {});
}

TEST_P(ContractTest, MissingGlobalsDefault) {
    Batch b(9);
    b.add("P", 3).at(1, 4) = 2;
    same("surface defaults() { Ci = Cs + Os + color(s, t, u) + color(P); Oi = color(N); }", b, {});
}

TEST_P(ContractTest, ArraysWithGarbageIndices) {
    const char* src = R"(surface arrays(float k[4] = {1, 2, 3, 4}; string names[2] = {"a", "b"}) {
        float a[5] = {10, 20, 30, 40, 50};
        color c[3] = {color(1), color(2), color(3)};
        float i = (s - 0.3) * 10;            /* negative, fractional and too large */
        a[i] = a[i] + k[t * 8];
        c[i * 0.5] = c[i] * 2;
        if (s > 0.5) a[1 / (t - t) - 1] = -1; /* index -1: clamped to 0 */
        float j = 0, n = 0;
        for (j = 0; j < 5; j += 1) n += a[j] * (j + 1);
        Ci = c[i] + color(n, a[i], names[k[2] - 2.5] == "b" ? 1 : 0);
    })";
    Batch grid = cli::make_grid<float>({11, 3});
    same(src, grid, {});
    auto& s = grid.add("s", 1);
    s.at(0, 2) = std::numeric_limits<float>::quiet_NaN();
    s.at(0, 3) = std::numeric_limits<float>::infinity();
    s.at(0, 4) = -std::numeric_limits<float>::infinity();
    same(src, grid, {});
}

TEST_P(ContractTest, RandomAndPrintf) {
    const char* src = R"(surface noisy() {
        float r = random();
        if (s > 0.5) r += random();
        point q = random();
        printf("%f %p\n", r, q);
        printf("once %f\n", 2.5);
        Ci = color(r, ycomp(q), 0);
    })";
    Batch grid = cli::make_grid<float>({13, 2});
    interp::RunOptions opts;
    opts.seed = 1234;
    opts.first_point_index = 77;
    same(src, grid, opts);
}

TEST_P(ContractTest, ConcurrentRuns) {
    ir::Function fn = compile_shader("surface c() { float i, x = 0; for (i = 0; i < s * 20; i += 1) x += noise(P * i); Ci = x; }");
    std::vector<std::string> errors;
    auto shader = Shader::compile(fn, GetParam(), errors);
    ASSERT_TRUE(shader);
    Batch want = cli::make_grid<float>({37, 5});
    ASSERT_TRUE(interp::run(fn, want, {}).empty());
    std::vector<std::string> diffs(4);
    std::vector<std::thread> threads;
    for (size_t k = 0; k < diffs.size(); ++k)
        threads.emplace_back([&, k] {
            Batch b = cli::make_grid<float>({37, 5});
            std::vector<std::string> e = shader->run(b, {});
            diffs[k] = e.empty() ? compare_batches(want, b, 0) : e[0];
        });
    for (auto& t : threads) t.join();
    for (const std::string& d : diffs) EXPECT_EQ(d, "");
}

INSTANTIATE_TEST_SUITE_P(Targets, ContractTest, ::testing::ValuesIn(kTargets),
                         [](const auto& info) { return std::string(target_name(info.param)); });

} // namespace
} // namespace sljit::x86::testing
