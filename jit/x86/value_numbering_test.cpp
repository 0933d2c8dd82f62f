// Local value numbering: the table on its own (reuse, reach, invalidation of frame places),
// the emitter's use of it (identical ops give one register, joins and calls forget, frame
// writes of every kind invalidate), and shaders that lean on both, bit for bit against the
// float interpreter.
#include "jit/x86/value_numbering.h"

#include "jit/x86/ops_on_builder.h"
#include "jit/x86/test_support.h"
#include "jit/x86/x86_ops.h"
#include "tools/grid.h"

namespace sljit::x86::testing {
namespace {

constexpr uint32_t kWindow = 4;

TEST(ValueNumbering, IdenticalOpReusesItsResult) {
    ValueNumbering vn(kWindow);
    vn.defined(ValueKind::Vec, 0);
    vn.defined(ValueKind::Vec, 1);
    vn.defined(ValueKind::Vec, 2);
    vn.remember(OpKey{7, 0, 1}, ValueKind::Vec, 2);
    EXPECT_EQ(vn.find(OpKey{7, 0, 1}), 2u);
    EXPECT_EQ(vn.find(OpKey{7, 1, 0}), std::nullopt); // operands in another order
    EXPECT_EQ(vn.find(OpKey{8, 0, 1}), std::nullopt); // another operation
    EXPECT_EQ(vn.reuses(), 1u);
    vn.forget_all();
    EXPECT_EQ(vn.find(OpKey{7, 0, 1}), std::nullopt);
}

TEST(ValueNumbering, ReachCountsFromTheLastUse) {
    ValueNumbering vn(kWindow);
    vn.defined(ValueKind::Vec, 0);
    vn.remember(OpKey{1}, ValueKind::Vec, 0);
    for (uint32_t id = 1; id < kWindow; ++id) vn.defined(ValueKind::Vec, id);
    EXPECT_EQ(vn.find(OpKey{1}), 0u); // kWindow - 1 ops back: in reach, and used again now
    for (uint32_t id = kWindow; id < 2 * kWindow; ++id) vn.defined(ValueKind::Vec, id);
    vn.used(ValueKind::Vec, 0);
    vn.defined(ValueKind::Vec, 2 * kWindow);
    EXPECT_EQ(vn.find(OpKey{1}), 0u); // an operand use keeps it in reach
    for (uint32_t id = 2 * kWindow + 1; id <= 3 * kWindow; ++id) vn.defined(ValueKind::Vec, id);
    EXPECT_EQ(vn.find(OpKey{1}), std::nullopt); // kWindow ops since its last use
}

TEST(ValueNumbering, WindowZeroReusesNothing) {
    ValueNumbering vn(0);
    vn.defined(ValueKind::Vec, 0);
    vn.remember(OpKey{1}, ValueKind::Vec, 0);
    vn.stored(0, 32, ValueKind::Vec, 0);
    EXPECT_EQ(vn.find(OpKey{1}), std::nullopt);
    EXPECT_EQ(vn.slot(0, 32, ValueKind::Vec), std::nullopt);
}

TEST(ValueNumbering, FramePlaceHoldsTheLastValueWrittenOrRead) {
    ValueNumbering vn(kWindow);
    vn.defined(ValueKind::Vec, 0);
    vn.stored(64, 32, ValueKind::Vec, 0);
    EXPECT_EQ(vn.slot(64, 32, ValueKind::Vec), 0u);
    EXPECT_EQ(vn.slot(64, 32, ValueKind::Mask), std::nullopt); // another kind
    EXPECT_EQ(vn.slot(64, 8, ValueKind::Vec), std::nullopt);   // another size
    vn.defined(ValueKind::Mask, 0);
    vn.loaded(96, 32, ValueKind::Mask, 0);
    EXPECT_EQ(vn.slot(96, 32, ValueKind::Mask), 0u);
    vn.defined(ValueKind::Vec, 1);
    vn.stored(64, 32, ValueKind::Vec, 1); // the newer store replaces the older
    EXPECT_EQ(vn.slot(64, 32, ValueKind::Vec), 1u);
    EXPECT_EQ(vn.slot(96, 32, ValueKind::Mask), 0u); // adjacent: untouched
}

TEST(ValueNumbering, OverlappingWritesInvalidate) {
    ValueNumbering vn(kWindow);
    vn.defined(ValueKind::Vec, 0);
    vn.stored(0, 32, ValueKind::Vec, 0);
    vn.stored(32, 32, ValueKind::Vec, 0);
    vn.stored(64, 32, ValueKind::Vec, 0);
    vn.clobbered(60, 8); // straddles the second and third
    EXPECT_EQ(vn.slot(0, 32, ValueKind::Vec), 0u);
    EXPECT_EQ(vn.slot(32, 32, ValueKind::Vec), std::nullopt);
    EXPECT_EQ(vn.slot(64, 32, ValueKind::Vec), std::nullopt);
    vn.defined(ValueKind::Ptr, 0);
    vn.stored(16, 8, ValueKind::Ptr, 0); // inside the first
    EXPECT_EQ(vn.slot(0, 32, ValueKind::Vec), std::nullopt);
    EXPECT_EQ(vn.slot(16, 8, ValueKind::Ptr), 0u);
    vn.remember(OpKey{3}, ValueKind::Ptr, 0);
    vn.frame_clobbered(); // the frame only: computed values stay
    EXPECT_EQ(vn.slot(16, 8, ValueKind::Ptr), std::nullopt);
    EXPECT_EQ(vn.find(OpKey{3}), 0u);
}

TEST(ValueNumbering, FramePlaceOutOfReachIsReloaded) {
    ValueNumbering vn(kWindow);
    vn.defined(ValueKind::Vec, 0);
    vn.stored(0, 32, ValueKind::Vec, 0);
    for (uint32_t id = 1; id <= kWindow; ++id) vn.defined(ValueKind::Vec, id);
    EXPECT_EQ(vn.slot(0, 32, ValueKind::Vec), std::nullopt);
}

// The emitter on a real Builder, for each target.
class X86OpsNumbering : public X86OpsOnBuilder {};

TEST_P(X86OpsNumbering, IdenticalOpsAndConstantsShareARegister) {
    jit::Vec a = ops_.load(0), b = ops_.load(64);
    EXPECT_EQ(ops_.broadcast(2.0f).id, ops_.broadcast(2.0f).id);
    EXPECT_NE(ops_.broadcast(0.0f).id, ops_.broadcast(-0.0f).id);
    EXPECT_EQ(ops_.binary(jit::BinaryOp::Div, a, b).id, ops_.binary(jit::BinaryOp::Div, a, b).id);
    EXPECT_NE(ops_.binary(jit::BinaryOp::Sub, a, b).id, ops_.binary(jit::BinaryOp::Sub, b, a).id);
    EXPECT_EQ(ops_.compare(jit::CmpOp::Eq, a, b).id, ops_.compare(jit::CmpOp::Eq, b, a).id);
    EXPECT_NE(ops_.compare(jit::CmpOp::Lt, a, b).id, ops_.compare(jit::CmpOp::Lt, b, a).id);
    EXPECT_EQ(ops_.unary(jit::UnaryOp::Abs, a).id, ops_.unary(jit::UnaryOp::Abs, a).id);
    EXPECT_EQ(ops_.load(0).id, a.id);
    EXPECT_GT(ops_.reused_values(), 0u);
}

TEST_P(X86OpsNumbering, JoinsAndCallsForget) {
    jit::Vec a = ops_.load(0);
    jit::Vec sum = ops_.binary(jit::BinaryOp::Add, a, a);
    jit::Label join = ops_.new_label();
    ops_.bind(join);
    EXPECT_NE(ops_.load(0).id, a.id);
    EXPECT_NE(ops_.binary(jit::BinaryOp::Add, a, a).id, sum.id);
    jit::Vec c = ops_.broadcast(3.0f);
    ops_.call_helper([](uint8_t*, void*, uint32_t) {}, 0);
    EXPECT_NE(ops_.broadcast(3.0f).id, c.id); // re-materialized: no register lives across the call
}

TEST_P(X86OpsNumbering, FrameWritesOfEveryKindInvalidate) {
    const int32_t lane_bytes = ops_.width() * 4;
    jit::Vec a = ops_.load(0);
    jit::Vec v = ops_.broadcast(1.0f);
    ops_.store(0, v);
    EXPECT_EQ(ops_.load(0).id, v.id); // forwarded from the store
    jit::Mask m = ops_.compare(jit::CmpOp::Lt, a, v);
    ops_.store_masked(0, a, m);
    jit::Vec merged = ops_.load(0);
    EXPECT_NE(merged.id, v.id);
    EXPECT_NE(merged.id, a.id);
    EXPECT_EQ(ops_.load(0).id, merged.id); // the blend is what the slot holds
    ops_.store_mask(lane_bytes, m);
    EXPECT_EQ(ops_.load_mask(lane_bytes).id, m.id);
    ops_.store_mask_masked(lane_bytes, ops_.mask_const(true), m);
    EXPECT_NE(ops_.load_mask(lane_bytes).id, m.id);
    jit::Vec offsets = ops_.elem_offsets(a, 4, uint32_t(lane_bytes));
    jit::Vec held = ops_.load(0);
    ops_.scatter(0, offsets, v, jit::Mask());
    EXPECT_NE(ops_.load(0).id, held.id);
    held = ops_.load(0);
    ops_.call_kernel([](const float*, float*) {}, 2 * lane_bytes, 0);
    EXPECT_NE(ops_.load(0).id, held.id);
    jit::Ptr p = ops_.const_ptr(this);
    ops_.store_ptr(3 * lane_bytes, p);
    EXPECT_EQ(ops_.load_ptr(3 * lane_bytes).id, p.id);
    ops_.store_ptr_indexed(3 * lane_bytes, offsets, ops_.const_ptr(&code_));
    EXPECT_NE(ops_.load_ptr(3 * lane_bytes).id, p.id);
}

INSTANTIATE_TEST_SUITE_P(Targets, X86OpsNumbering, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& info) { return info.param ? "avx512" : "avx2"; });

// Shaders whose straight-line code repeats work and rereads what it just stored, around
// joins, loops, array stores at varying indices and calls. Bit for bit on every target.
const char* const kShaders[] = {
    R"(surface repeated_work(float k = 3) {
        color c = Cs / s;                   // three divisions by s, three zero checks
        color d = Cs / s + color(s / t);
        float a = s * t + s * t;
        if (t > 0.5) a = a + s * t;
        else a = a - s * t;
        Ci = c * d + a + abs(s - t) + abs(s - t) * k;
    })",
    R"(surface slot_rewrites() {
        float x = s, i;
        for (i = 0; i < 3; i += 1) {
            x = x * 2;
            if (t > 0.4) x = x + 1;    // masked store, then reread
            x = x - t;
        }
        Ci = color(x, x * x, x + s);
    })",
    R"(surface array_writes() {
        float a[4] = {1, 2, 3, 4};
        float i = floor(s * 4);
        a[0] = t;
        a[i] = s * 10;                 // scatter: a[0] may change under it
        float first = a[0];
        a[i] = first + 1;
        Ci = color(a[0], a[1] + first, a[3]);
    })",
    R"(surface around_calls() {
        float n = noise(P * 3);
        float m = s * 2 + n;
        float n2 = noise(P * 3 + m);
        Ci = color(n, s * 2 + n2, m);
    })",
};

TEST(ValueNumberingShaders, MatchTheInterpreter) {
    expect_shaders_match_interpreter(kShaders);
}

} // namespace
} // namespace sljit::x86::testing
