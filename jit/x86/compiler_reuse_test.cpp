// Each thread keeps one asmjit CodeHolder and Builder between compiles (x86_jit.cpp): the
// shaders compiled one after another, or on several threads at once, must stay independent,
// and a compile that fails must leave nothing behind for the next one.
#include "jit/x86/test_support.h"
#include "tools/grid.h"

#include <thread>

namespace sljit::x86::testing {
namespace {

const char* const kSources[] = {
    "surface first(float k = 2) { Ci = Cs * (s * k + t); }",
    R"(surface second() {
        float x = 0, i;
        for (i = 0; i < 4; i += 1) if (s > i / 8) x += noise(P * i);
        Ci = color(x, s / t, abs(t - s));
    })",
};

// What the interpreter gives for `fn` on the 13x7 grid.
Batch expected(const ir::Function& fn) {
    Batch want = cli::make_grid<float>({13, 7});
    EXPECT_TRUE(interp::run(fn, want, {}).empty());
    return want;
}

// Compiles fn for t and runs it on the 13x7 grid: the differences from `want`, or the errors.
std::string compile_and_compare(const ir::Function& fn, Target t, const Batch& want) {
    std::vector<std::string> errors;
    std::unique_ptr<Shader> shader = Shader::compile(fn, t, errors);
    if (!shader) return "compile failed: " + (errors.empty() ? std::string() : errors.front());
    Batch got = cli::make_grid<float>({13, 7});
    errors = shader->run(got, {});
    return errors.empty() ? compare_batches(want, got, 0) : errors.front();
}

class CompilerReuseTest : public ::testing::TestWithParam<Target> {
protected:
    void SetUp() override {
        if (!cpu_has(GetParam())) GTEST_SKIP() << "this CPU has no " << target_name(GetParam());
    }
};

TEST_P(CompilerReuseTest, AlternatingCompilesOnSeveralThreads) {
    std::vector<ir::Function> fns;
    std::vector<Batch> wants;
    for (const char* source : kSources) {
        fns.push_back(compile_shader(source));
        wants.push_back(expected(fns.back()));
    }
    std::vector<std::string> diffs(3);
    std::vector<std::thread> threads;
    for (size_t k = 0; k < diffs.size(); ++k)
        threads.emplace_back([&, k] {
            for (size_t i = 0; i < 20 && diffs[k].empty(); ++i) {
                const size_t which = (i + k) % fns.size();
                diffs[k] = compile_and_compare(fns[which], GetParam(), wants[which]);
            }
        });
    for (std::thread& t : threads) t.join();
    for (const std::string& d : diffs) EXPECT_EQ(d, "");
}

TEST_P(CompilerReuseTest, AFailedCompileLeavesNothingBehind) {
    const ir::Function good = compile_shader(kSources[1]);
    const Batch want = expected(good);
    std::vector<std::string> errors;
    const size_t good_size = Shader::compile(good, GetParam(), errors)->code_size();
    // The same shader with an operand naming no value: the lowering fails halfway through
    // its body, with the Builder holding an unfinished function.
    ir::Function bad = good;
    for (ir::Inst& inst : bad.body.insts)
        if (!inst.ops.empty()) {
            inst.ops[0] = bad.next_value + 100;
            break;
        }
    errors.clear();
    EXPECT_EQ(Shader::compile(bad, GetParam(), errors), nullptr);
    EXPECT_FALSE(errors.empty());
    errors.clear();
    auto again = Shader::compile(good, GetParam(), errors);
    ASSERT_TRUE(again);
    EXPECT_TRUE(errors.empty());
    EXPECT_EQ(again->code_size(), good_size);
    EXPECT_EQ(compile_and_compare(good, GetParam(), want), "");
}

INSTANTIATE_TEST_SUITE_P(Targets, CompilerReuseTest, ::testing::ValuesIn(kTargets),
                         [](const auto& info) { return std::string(target_name(info.param)); });

} // namespace
} // namespace sljit::x86::testing
