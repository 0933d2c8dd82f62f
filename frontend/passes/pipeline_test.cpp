// The pipeline: pass order, verification after each pass, dumps, and a whole run.
#include "frontend/passes/pipeline.h"
#include "frontend/passes/test_util.h"

namespace sljit::passes {
namespace {

TEST(PassPipeline, NamesEveryPassInOrder) {
    std::vector<std::string> names;
    for (const char* n : pipeline_pass_names()) names.push_back(n);
    EXPECT_EQ(names, (std::vector<std::string>{"derivatives", "fold", "cse", "dce", "uniformity",
                                               "hoist", "mask", "dce"}));
}

TEST(PassPipeline, WholeRunOnATypicalLowering) {
    ir::Function fn = testing::parse_ok(R"(surface @matte {
    param $Kd u.f32 {
        %0 = const u.f32 1
        store $Kd, %0
    }
    global readonly $s v.f32
    global readonly $time u.f32
    global $Ci v.v3
    local $x v.f32
    local $scale v.f32
    local $unused v.f32

    %1 = const u.f32 2
    %2 = const u.f32 3
    %3 = fmul v.f32 %1, %2
    store $scale, %3
    %4 = load v.f32 $s
    store $x, %4
    store $unused, %4
    loop {
        %5 = load v.f32 $x
        %6 = const u.f32 10
        %7 = fcmp.lt v.b %5, %6
        cond %7
    } body {
        %8 = load v.f32 $x
        %9 = load v.f32 $scale
        %10 = load u.f32 $time
        %11 = fmul v.f32 %9, %10
        %12 = fadd v.f32 %8, %11
        store $x, %12
    }
    %13 = load v.f32 $x
    %14 = load u.f32 $Kd
    %15 = fmul v.f32 %13, %14
    %16 = splat v.v3 %15
    store $Ci, %16
}
)");
    PipelineOptions o;
    o.verify = true;
    o.renumber = true;
    PipelineResult r = run_pipeline(fn, o);
    EXPECT_TRUE(r.ok);
    EXPECT_TRUE(r.errors.empty());
    EXPECT_EQ(ir::print(fn), R"(surface @matte masked {
    param $Kd u.f32 {
        %0 = const u.f32 1
        store $Kd, %0
    }
    global readonly $s v.f32
    global readonly $time u.f32
    global $Ci v.v3
    local $x v.f32
    mask $loop1.run

    %1 = mask.entry v.b
    %2 = const u.f32 6
    %3 = load v.f32 $s
    store $x, %3
    %4 = const u.f32 10
    %5 = load u.f32 $time
    %6 = fmul u.f32 %2, %5
    store $loop1.run, %1
    loop {
        %7 = load v.b $loop1.run
        %8 = load v.f32 $x
        %9 = fcmp.lt v.b %8, %4
        %10 = mask.and v.b %7, %9
        store $loop1.run, %10
        %11 = any u.b %10
        cond %11
    } body {
        %12 = load v.b $loop1.run
        %13 = load v.f32 $x
        %14 = fadd v.f32 %13, %6
        store $x, %14, mask %12
    }
    %15 = load v.f32 $x
    %16 = load u.f32 $Kd
    %17 = fmul v.f32 %15, %16
    %18 = splat v.v3 %17
    store $Ci, %18
}
)");
}

TEST(PassPipeline, DumpsAfterANamedPass) {
    ir::Function fn = testing::parse_ok(R"(surface @t {
    global readonly $s v.f32
    global $out v.f32
    local $x v.f32

    %0 = const u.f32 1
    store $x, %0
    %1 = load v.f32 $s
    store $out, %1
}
)");
    PipelineOptions o;
    std::string error;
    ASSERT_TRUE(parse_dump_ir_option("--dump-ir=after:dce", o, error)) << error;
    std::vector<std::string> dumped;
    o.dump = [&](std::string_view pass, const std::string& text) {
        dumped.push_back(std::string(pass) + "\n" + text);
    };
    run_pipeline(fn, o);
    ASSERT_EQ(dumped.size(), 2u); // dce runs twice
    EXPECT_EQ(dumped[0], R"(dce
surface @t {
    global readonly $s v.f32
    global $out v.f32

    %1 = load v.f32 $s
    store $out, %1
}
)");
    EXPECT_EQ(dumped[1], "dce\n" + ir::print(fn));
    EXPECT_TRUE(fn.masked);

    o.dump_after = "all";
    dumped.clear();
    ir::Function again = testing::parse_ok("surface @e {\n}\n");
    run_pipeline(again, o);
    EXPECT_EQ(dumped.size(), 8u);
}

TEST(PassPipeline, DumpOptionErrors) {
    PipelineOptions o;
    std::string error;
    EXPECT_FALSE(parse_dump_ir_option("--dump-ir=after:nosuch", o, error));
    EXPECT_NE(error.find("unknown pass 'nosuch'"), std::string::npos) << error;
    EXPECT_FALSE(parse_dump_ir_option("--dump-ir=before:fold", o, error));
    EXPECT_TRUE(parse_dump_ir_option("--dump-ir=after:input", o, error));
    EXPECT_EQ(o.dump_after, "input");
}

TEST(PassPipeline, VerifierFailuresNameThePassAndStopTheRun) {
    // bad input: a varying value stored into a uniform local
    ir::Function fn;
    std::string err;
    ASSERT_TRUE(ir::parse_function(R"(surface @bad {
    global readonly $s v.f32
    local $u u.f32

    %0 = load v.f32 $s
    store $u, %0
}
)", fn, err));
    PipelineOptions o;
    o.verify = true;
    PipelineResult r = run_pipeline(fn, o);
    EXPECT_FALSE(r.ok);
    ASSERT_FALSE(r.errors.empty());
    EXPECT_EQ(r.errors[0], "input: @bad: store $u, %0: stores a varying value to uniform slot $u");
    EXPECT_FALSE(fn.masked); // no pass ran
}

TEST(PassPipeline, RunsEveryFunctionOfAModule) {
    ir::Module m;
    std::string err;
    ASSERT_TRUE(ir::parse_module("surface @a {\n}\n\nlight @b {\n}\n", m, err)) << err;
    PipelineResult r = run_pipeline(m);
    EXPECT_TRUE(r.ok);
    EXPECT_TRUE(m.functions[0].masked && m.functions[1].masked);
}

} // namespace
} // namespace sljit::passes
