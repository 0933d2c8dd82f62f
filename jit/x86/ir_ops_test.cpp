// Operators the SL frontend seldom emits, written as IR text (frontend/ir/IR.md): fma (one
// rounding), blend and select of every kind, mask algebra, any/all, b2f, string selects,
// string arrays, booleans stored in slots. Bit-exact against the float interpreter. any/all
// look at masks that are the same in every block (all(entry) is true in a partial block
// too): a mask that differs between blocks gives per-block answers (README.md).
#include "frontend/ir/parser.h"
#include "frontend/ir/verifier.h"
#include "jit/x86/test_support.h"
#include "tools/grid.h"

namespace sljit::x86::testing {
namespace {

const char* const kFunction = R"(surface @ir_ops masked {
    param $names u.[3 x str] {
        %0 = const u.str "zero"
        %1 = const u.f32 0
        store.elem $names, %1, %0
        %2 = const u.str "one"
        %3 = const u.f32 1
        store.elem $names, %3, %2
    }
    global readonly $s v.f32
    global readonly $t v.f32
    global $Ci v.v3
    global $Oi v.v3
    local $flag v.b
    local $label u.str

    %10 = mask.entry v.b
    %11 = load v.f32 $s
    %12 = load v.f32 $t
    %13 = const u.f32 0.5
    %14 = fma v.f32 %11, %12, %13
    %15 = fmul v.f32 %11, %12
    %16 = fadd v.f32 %15, %13
    %17 = fsub v.f32 %14, %16
    %18 = fcmp.lt v.b %11, %13
    %19 = fcmp.gt v.b %12, %13
    %20 = mask.and v.b %18, %19
    %21 = mask.or v.b %18, %19
    %22 = mask.andnot v.b %10, %20
    %23 = mask.not v.b %21
    %24 = blend v.b %20, %22, %23
    store $flag, %24, mask %21
    %25 = load v.b $flag
    %26 = b2f v.f32 %25
    %27 = select v.f32 %19, %17, %26
    %50 = mask.andnot v.b %10, %10
    %51 = any u.b %50
    %52 = all u.b %10
    %28 = mask.andnot u.b %52, %51
    %29 = all u.b %10
    %30 = const u.str "some"
    %31 = const u.str "none"
    %32 = select u.str %28, %30, %31
    store $label, %32
    %33 = load u.str $label
    %34 = fcmp.eq u.b %33, %30
    %35 = b2f u.f32 %34
    %36 = b2f u.f32 %29
    %37 = load.elem u.str $names, %35
    %38 = const u.str "one"
    %39 = fcmp.ne u.b %37, %38
    %40 = b2f u.f32 %39
    %41 = make3 v.v3 %27, %35, %36
    %42 = splat v.v3 %40
    %43 = blend v.v3 %18, %41, %42
    store $Ci, %43
    %44 = fma v.v3 %41, %42, %43
    store $Oi, %44, mask %22
}
)";

class IrOpsTest : public ::testing::TestWithParam<Target> {};

TEST_P(IrOpsTest, RareOperatorsMatchTheInterpreter) {
    if (!cpu_has(GetParam())) GTEST_SKIP() << "this CPU has no " << target_name(GetParam());
    ir::Function fn;
    std::string error;
    ASSERT_TRUE(ir::parse_function(kFunction, fn, error)) << error;
    std::vector<std::string> problems = ir::verify(fn);
    ASSERT_TRUE(problems.empty()) << problems[0];
    for (cli::GridSize size : {cli::GridSize{13, 7}, cli::GridSize{3, 1}, cli::GridSize{16, 2}}) {
        Batch grid = cli::make_grid<float>(size);
        EXPECT_EQ(differential(fn, GetParam(), grid, {}, 0), "") << size.width << "x" << size.height;
    }
}

INSTANTIATE_TEST_SUITE_P(Targets, IrOpsTest, ::testing::ValuesIn(kTargets),
                         [](const auto& info) { return std::string(target_name(info.param)); });

} // namespace
} // namespace sljit::x86::testing
