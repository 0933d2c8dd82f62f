// Dead frame stores: the table on a Builder's nodes (covered whole, partly, read between), the
// emitter's use of it (what reads the frame keeps a store), and shaders that overwrite slots
// in straight-line code, bit for bit against the float interpreter.
#include "jit/x86/dead_stores.h"

#include "jit/x86/ops_on_builder.h"
#include "jit/x86/test_support.h"
#include "jit/x86/x86_ops.h"
#include "tools/grid.h"

namespace sljit::x86::testing {
namespace {

using asmjit::x86::ptr;
using asmjit::x86::rbx;
using asmjit::x86::ymm0;

class DeadStoreTable : public ::testing::Test {
protected:
    DeadStoreTable() {
        code_.init(asmjit::Environment::host());
        code_.attach(&cc_);
    }
    // A 32-byte store at `offset`, noted in the table.
    asmjit::BaseNode* store(int32_t offset) {
        cc_.vmovups(ptr(rbx, offset), ymm0);
        table_.stored(cc_, cc_.cursor(), offset, 32);
        return cc_.cursor();
    }
    size_t nodes() const {
        size_t n = 0;
        for (const asmjit::BaseNode* node = cc_.firstNode(); node; node = node->next()) ++n;
        return n;
    }
    asmjit::CodeHolder code_;
    asmjit::x86::Builder cc_;
    DeadStores table_{32};
};

TEST_F(DeadStoreTable, StoreCoveredWholeIsRemoved) {
    const size_t before = nodes();
    asmjit::BaseNode* first = store(64);
    store(64);
    EXPECT_FALSE(first->isActive());
    EXPECT_EQ(nodes(), before + 1);
    EXPECT_EQ(table_.removed(), 1u);
}

TEST_F(DeadStoreTable, PartlyCoveredOrReadStoresStay) {
    asmjit::BaseNode* partly = store(0);
    store(16); // covers bytes 16..31 of it only
    asmjit::BaseNode* read = store(128);
    table_.read(144, 4);
    store(128);
    asmjit::BaseNode* before_join = store(256);
    table_.read_anywhere();
    store(256);
    EXPECT_TRUE(partly->isActive());
    EXPECT_TRUE(read->isActive());
    EXPECT_TRUE(before_join->isActive());
    EXPECT_EQ(table_.removed(), 0u);
}

TEST_F(DeadStoreTable, PointerSizedAccessesFindTheirSlot) {
    asmjit::BaseNode* read = store(32);
    table_.read(40, 8); // a pointer inside the slot
    store(32);
    asmjit::BaseNode* first = store(64);
    cc_.mov(ptr(rbx, 64), asmjit::x86::rax);
    table_.stored(cc_, cc_.cursor(), 64, 8); // never removed itself, and covers the slot in part
    store(64);
    EXPECT_TRUE(read->isActive());
    EXPECT_TRUE(first->isActive());
    EXPECT_EQ(table_.removed(), 0u);
}

TEST_F(DeadStoreTable, ReadOfOtherBytesKeepsItDead) {
    asmjit::BaseNode* first = store(0);
    table_.read(32, 32); // the next slot: not this store's bytes
    store(0);
    EXPECT_FALSE(first->isActive());
}

// The emitter on a real Builder, for each target.
class X86OpsDeadStores : public X86OpsOnBuilder {};

TEST_P(X86OpsDeadStores, OverwrittenSlotsLoseTheirStores) {
    const int32_t slot = ops_.width() * 4;
    jit::Vec a = ops_.load(0);
    ops_.store(slot, ops_.broadcast(0.0f));
    ops_.store(slot, a); // the zero is never read
    EXPECT_EQ(ops_.removed_stores(), 1u);
    jit::Mask m = ops_.compare(jit::CmpOp::Lt, a, ops_.broadcast(1.0f));
    ops_.store(2 * slot, ops_.broadcast(0.0f));
    ops_.store_masked(2 * slot, a, m); // merges the zero from its register, then stores
    EXPECT_EQ(ops_.removed_stores(), 2u);
    ops_.store_ptr(3 * slot, ops_.const_ptr(this));
    ops_.store_ptr(3 * slot, ops_.const_ptr(&code_));
    EXPECT_EQ(ops_.removed_stores(), 2u); // pointers are not vector slots: kept
}

TEST_P(X86OpsDeadStores, WhatReadsTheFrameKeepsTheStore) {
    const int32_t slot = ops_.width() * 4;
    jit::Vec a = ops_.load(0);
    ops_.store(slot, a);
    ops_.call_kernel([](const float*, float*) {}, slot, 2 * slot);
    ops_.store(slot, a);
    jit::Label next = ops_.new_label();
    ops_.branch_if_none(ops_.compare(jit::CmpOp::Lt, a, a), next);
    ops_.store(slot, a);
    ops_.bind(next);
    ops_.store(slot, a);
    jit::Vec offsets = ops_.elem_offsets(a, 4, uint32_t(slot));
    ops_.gather(slot, offsets);
    ops_.store(slot, a);
    EXPECT_EQ(ops_.removed_stores(), 0u);
}

INSTANTIATE_TEST_SUITE_P(Targets, X86OpsDeadStores, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& info) { return info.param ? "avx512" : "avx2"; });

// Slots written again before they are read, in straight-line code, around joins, array
// writes and calls. Bit for bit on every target and tail.
const char* const kShaders[] = {
    R"(surface overwritten(float k = 2) {
        color c = 0;
        c = Cs * s;
        float x = t;
        x = x * k;
        if (s > 0.5) c = c * x;       // masked store of a value just stored
        x = s - t;
        Ci = c + x;
    })",
    R"(surface overwritten_arrays() {
        float a[3] = {0, 0, 0};
        a[0] = s; a[1] = t; a[2] = s * t;
        float i = floor(s * 3);
        a[i] = 1;                      // varying index: reads and writes the whole array
        a[0] = a[0] + 1;
        Ci = color(a[0], a[1], a[2]);
    })",
    R"(surface overwritten_around_calls() {
        float n = 0;
        n = noise(P * 2);
        float m = n * 2;
        m = noise(P * 3 + m);
        Ci = color(n, m, n + m);
    })",
};

TEST(DeadStoreShaders, MatchTheInterpreter) {
    expect_shaders_match_interpreter(kShaders);
}

} // namespace
} // namespace sljit::x86::testing
