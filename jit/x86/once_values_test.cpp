// Values computed once per batch (FrameLayout::once): which body values the plan takes out
// of the block code and which it must leave there, and that shaders where it does agree with
// the float interpreter bit for bit: tails of every length, parameter overrides, uniform
// globals, two threads running one compiled shader. The shaders are compiled without the
// link step, so their parameters stay uniform variables (sljit's --no-specialize).
#include "jit/common/batch_runner.h"
#include "jit/common/frame_layout.h"
#include "jit/x86/test_support.h"
#include "tools/grid.h"

#include <functional>
#include <thread>

namespace sljit::x86::testing {
namespace {

using jit::FrameLayout;

// Uniform work after a varying if, at the top level and inside the if, on parameters and
// the uniform global `time`.
const char* kAfterVaryingIf = R"(
surface after_varying_if(float Kd = 0.5, Ks = 0.25; color tint = color(1, 0.5, 0.25)) {
    float x = s;
    if (s > 0.5) {
        x = t * (Kd / Ks);
    }
    uniform float k = Kd * Ks + 1 / Ks;
    Ci = tint * k * x + sin(Kd * 3) + sqrt(time + 2);
}
)";

// A loop-invariant uniform inside a uniform loop, beside uniforms the loop changes.
const char* kUniformLoop = R"(
surface uniform_loop(float octaves = 4, gain = 0.5, scale = 3) {
    float sum = 0;
    uniform float i, amp = 1;
    for (i = 0; i < octaves; i += 1) {
        uniform float f = gain * scale + 1;
        sum += amp * f * sin(s * (i + 1));
        amp *= gain;
    }
    Ci = sum;
}
)";

// Calls that not every run reaches (under a uniform if, after a uniform return) and a
// string comparison deciding a uniform if.
const char* kGuardedCalls = R"(
surface guarded_calls(float Kd = 0.5, mode = 1; string space = "current") {
    Ci = s;
    if (mode > 0) {
        Ci = pow(Kd, 3.5) * t;
    }
    if (space == "current") {
        Ci += Kd * 2;
    }
    if (mode < 0) {
        return;
    }
    Oi = sqrt(Kd + 1) * s;
}
)";

const char* kVaryingParam = R"(
surface varying_param(varying float k = 1; float Kd = 0.5) {
    Ci = k * (Kd * 2 + 1);
}
)";

FrameLayout layout_of(const ir::Function& fn) {
    FrameLayout layout;
    std::string error;
    EXPECT_TRUE(jit::layout_frame(fn, 8, layout, error)) << error;
    return layout;
}

// The first body instruction that `match` accepts (fails the test when none does).
const ir::Inst& find(const ir::Function& fn, const std::function<bool(const ir::Inst&)>& match) {
    const ir::Inst* found = nullptr;
    ir::walk(fn.body, [&](const ir::Inst& i) {
        if (!found && match(i)) found = &i;
    });
    static const ir::Inst kNone;
    EXPECT_TRUE(found) << "no such instruction in @" << fn.name;
    return found ? *found : kNone;
}

std::function<bool(const ir::Inst&)> call_to(const std::string& prefix) {
    return [prefix](const ir::Inst& i) { return ir::is_call(i.op) && i.name.rfind(prefix, 0) == 0; };
}
std::function<bool(const ir::Inst&)> uniform_op(ir::Opcode op) {
    return [op](const ir::Inst& i) { return i.op == op && !i.type.varying; };
}

// Whether the block code loads v's copy instead of computing it.
bool copied(const FrameLayout& l, const ir::Inst& i) {
    return i.has_result() && i.result < l.once.size() && l.once[i.result].copy >= 0;
}
bool computed_once(const FrameLayout& l, const ir::Inst& i) {
    return i.has_result() && i.result < l.once.size() && l.once[i.result].batch;
}

TEST(OnceValuePlan, TopLevelAndInsideAVaryingIf) {
    const ir::Function fn = compile_shader(kAfterVaryingIf);
    const FrameLayout l = layout_of(fn);
    EXPECT_TRUE(copied(l, find(fn, uniform_op(ir::Opcode::FDiv)))) << "Kd / Ks inside the varying if";
    const ir::Inst& tint_k = find(fn, [](const ir::Inst& i) { return i.op == ir::Opcode::FMul && i.type == ir::uniform(ir::Kind::V3); });
    EXPECT_TRUE(copied(l, tint_k)) << "tint * (Kd * Ks + 1 / Ks) after it";
    EXPECT_TRUE(copied(l, find(fn, call_to("sin.")))) << "sin(Kd * 3) at the top level";
    EXPECT_TRUE(copied(l, find(fn, call_to("sqrt.")))) << "sqrt(time + 2): a uniform global";
    // What only those use is computed once per batch and not in the block code at all.
    for (ir::Opcode op : {ir::Opcode::FMul, ir::Opcode::FAdd}) {
        const ir::Inst& i = find(fn, uniform_op(op));
        EXPECT_TRUE(computed_once(l, i)) << ir::op_name(op);
        EXPECT_FALSE(l.once[i.result].block) << ir::op_name(op);
    }
    // The copies live with the parameters, which the batch runner keeps block after block.
    EXPECT_LT(uint32_t(l.once[find(fn, call_to("sin.")).result].copy), l.params_end);
}

TEST(OnceValuePlan, LoopInvariantInsideAUniformLoop) {
    const ir::Function fn = compile_shader(kUniformLoop);
    const FrameLayout l = layout_of(fn);
    // gain * scale + 1 reads only parameters; amp * f reads $amp, which the loop stores.
    const ir::Inst& invariant = find(fn, [&](const ir::Inst& i) { return i.op == ir::Opcode::FAdd && !i.type.varying && computed_once(l, i); });
    EXPECT_TRUE(copied(l, invariant));
    const ir::SlotId amp = fn.find_slot("amp");
    ASSERT_NE(amp, ir::kNoSlot);
    ir::walk(fn.body, [&](const ir::Inst& i) {
        if (i.op == ir::Opcode::Load && (i.slot == amp || i.slot == fn.find_slot("i"))) {
            EXPECT_FALSE(computed_once(l, i)) << "a load of a slot the loop stores";
        }
    });
}

TEST(OnceValuePlan, CallsNotEveryRunReachesStayInTheBlock) {
    const ir::Function fn = compile_shader(kGuardedCalls);
    const FrameLayout l = layout_of(fn);
    EXPECT_FALSE(computed_once(l, find(fn, call_to("pow.")))) << "under a uniform if";
    EXPECT_FALSE(computed_once(l, find(fn, call_to("sqrt.")))) << "after a uniform return";
    EXPECT_TRUE(copied(l, find(fn, uniform_op(ir::Opcode::FcmpEq)))) << "space == \"current\"";
    EXPECT_TRUE(copied(l, find(fn, uniform_op(ir::Opcode::FcmpGt)))) << "mode > 0";
}

// The batch runner zeroes the frame between blocks but never a copy (they are computed on
// the first block only).
TEST(OnceValuePlan, BlockClearsLeaveTheCopies) {
    for (const char* source : {kAfterVaryingIf, kUniformLoop, kGuardedCalls}) {
        jit::ShaderProgram p;
        p.fn = compile_shader(source);
        p.layout = layout_of(p.fn);
        p.frame_bytes = p.layout.total;
        size_t copies = 0;
        for (const jit::OnceValue& v : p.layout.once) {
            if (v.copy < 0) continue;
            EXPECT_LT(uint32_t(v.copy), p.layout.params_end);
            ++copies;
        }
        EXPECT_GT(copies, 0u) << "@" << p.fn.name;
        for (const auto& [begin, end] : jit::plan_block_io(p).clears)
            EXPECT_GE(begin, p.layout.params_end) << "@" << p.fn.name << " clears [" << begin << ", " << end << ")";
    }
}

TEST(OnceValuePlan, NoneWhenInitializersRunPerBlock) {
    const ir::Function fn = compile_shader(kVaryingParam);
    EXPECT_TRUE(layout_of(fn).once.empty());
}

// Varying inputs on every lane: s, t, and P from the standard grid.
Batch grid(size_t points) {
    return cli::make_grid<float>(cli::GridSize{points, 1});
}

// The differences between the interpreter and target t; an error of the run is one too.
std::string agrees(const ir::Function& fn, Target t, const Batch& batch, const interp::RunOptions& opts) {
    Batch ran = batch;
    std::vector<std::string> errors = interp::run(fn, ran, opts);
    if (!errors.empty()) return "the interpreter fails: " + errors[0];
    return differential(fn, t, batch, opts, 0);
}

class OnceValueRun : public ::testing::TestWithParam<Target> {};

TEST_P(OnceValueRun, MatchesTheInterpreterOnEveryTail) {
    if (!cpu_has(GetParam())) GTEST_SKIP() << "this CPU has no " << target_name(GetParam());
    for (const char* source : {kAfterVaryingIf, kUniformLoop, kGuardedCalls, kVaryingParam}) {
        const ir::Function fn = compile_shader(source);
        for (size_t n = 1; n <= 33; ++n)
            EXPECT_EQ(agrees(fn, GetParam(), grid(n), {}), "") << "@" << fn.name << ", " << n << " points";
        EXPECT_EQ(agrees(fn, GetParam(), grid(1000), {}), "") << "@" << fn.name << ", 1000 points";
    }
}

// Overrides apply in the initializers, before the once-per-batch values read them.
TEST_P(OnceValueRun, SeesParameterOverridesAndUniformGlobals) {
    if (!cpu_has(GetParam())) GTEST_SKIP() << "this CPU has no " << target_name(GetParam());
    interp::RunOptions opts;
    opts.params["Kd"] = std::vector<float>{0.3f};
    opts.params["mode"] = std::vector<float>{-1.0f};
    opts.params["space"] = "world";
    opts.params["octaves"] = std::vector<float>{2.5f};
    for (const char* source : {kAfterVaryingIf, kUniformLoop, kGuardedCalls}) {
        const ir::Function fn = compile_shader(source);
        interp::RunOptions mine = opts;
        for (auto it = mine.params.begin(); it != mine.params.end();)
            it = fn.find_slot(it->first) == ir::kNoSlot ? mine.params.erase(it) : std::next(it);
        Batch b = grid(77);
        b.add("time", 1).at(0, 0) = 0.75f;
        EXPECT_EQ(agrees(fn, GetParam(), b, mine), "") << "@" << fn.name;
    }
}

// Each run has its own frame, so each thread's run computes the once-per-batch values itself.
TEST_P(OnceValueRun, TwoThreadsShareOneCompiledShader) {
    if (!cpu_has(GetParam())) GTEST_SKIP() << "this CPU has no " << target_name(GetParam());
    const ir::Function fn = compile_shader(kAfterVaryingIf);
    std::vector<std::string> errors;
    auto shader = Shader::compile(fn, GetParam(), errors);
    ASSERT_TRUE(shader) << (errors.empty() ? "" : errors[0]);
    interp::RunOptions slow, fast;
    slow.params["Kd"] = std::vector<float>{0.125f};
    fast.params["Kd"] = std::vector<float>{2.0f};
    Batch want_slow = grid(4100), want_fast = grid(4100);
    ASSERT_TRUE(interp::run(fn, want_slow, slow).empty());
    ASSERT_TRUE(interp::run(fn, want_fast, fast).empty());
    for (int round = 0; round < 4; ++round) {
        Batch got_slow = grid(4100), got_fast = grid(4100);
        std::vector<std::string> e1, e2;
        std::thread a([&] { e1 = shader->run(got_slow, slow); });
        std::thread b([&] { e2 = shader->run(got_fast, fast); });
        a.join();
        b.join();
        EXPECT_TRUE(e1.empty() && e2.empty());
        EXPECT_EQ(compare_batches(want_slow, got_slow, 0), "");
        EXPECT_EQ(compare_batches(want_fast, got_fast, 0), "");
    }
}

INSTANTIATE_TEST_SUITE_P(Targets, OnceValueRun, ::testing::ValuesIn(kTargets),
                         [](const ::testing::TestParamInfo<Target>& info) { return std::string(target_name(info.param)); });

} // namespace
} // namespace sljit::x86::testing
