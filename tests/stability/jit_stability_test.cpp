// Every case of the stability table through each x86 JIT target this CPU runs, with its
// arguments uniform and varying: the documented result, and the float interpreter's bits on
// every lane (19 points: a full block and a tail on both widths).
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>

#include "frontend/pipeline.h"
#include "jit/interp/interpreter.h"
#include "tests/stability/cases.h"
#include "tools/backends.h"

namespace sljit::stability {
namespace {

constexpr size_t kPoints = 19;

std::string case_name(const ::testing::TestParamInfo<size_t>& info) {
    std::string name = stability_cases()[info.param].name;
    for (char& ch : name)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
    return name;
}

// The case's shader run on `batch` by `run`; the result variable, or null with `error`.
template <typename Run>
const Batch::Variable* run_case(const StabilityCase& c, Batch& batch, Run run, std::string& error) {
    batch.add("P", 3);
    interp::RunOptions opts;
    for (auto& [name, numbers] : param_values(c, c.args)) opts.params[name] = numbers;
    std::vector<std::string> errors = run(batch, opts);
    if (!errors.empty()) {
        error = errors[0];
        return nullptr;
    }
    const auto* result = batch.find("result");
    if (!result) error = "the run wrote no result";
    return result;
}

bool same_bits(float a, float b) { return a == b || (std::isnan(a) && std::isnan(b)); }

class StabilityJit : public ::testing::TestWithParam<size_t> {};

TEST_P(StabilityJit, Case) {
    const StabilityCase& c = stability_cases()[GetParam()];
    size_t targets_run = 0;
    for (bool varying : {false, true}) {
        SCOPED_TRACE(varying ? "varying arguments" : "uniform arguments");
        const std::string source = shader_source(c, varying);
        auto compiled = compile_source("stability.sl", source, CompileOptions{});
        ASSERT_TRUE(compiled->ok() && !compiled->module.functions.empty()) << source;
        const ir::Function& fn = compiled->module.functions[0];
        std::string error;
        Batch want(kPoints);
        const auto* reference = run_case(
            c, want, [&](Batch& b, const interp::RunOptions& o) { return interp::run(fn, b, o); }, error);
        ASSERT_TRUE(reference) << error;
        for (const std::string& target : cli::backend_names()) {
            if (target.rfind("interp", 0) == 0) continue;
            std::string why;
            if (!cli::backend_available(target, why)) continue;
            SCOPED_TRACE(target);
            std::vector<std::string> errors;
            auto shader = cli::compile_for_backend(target, fn, errors);
            ASSERT_TRUE(shader) << (errors.empty() ? "" : errors[0]) << "\n" << source;
            Batch got(kPoints);
            const auto* result = run_case(
                c, got, [&](Batch& b, const interp::RunOptions& o) { return shader->run(b, o); }, error);
            ASSERT_TRUE(result) << error;
            ASSERT_EQ(result->components, reference->components);
            for (int k = 0; k < result->components; ++k)
                for (size_t i = 0; i < kPoints; ++i)
                    EXPECT_TRUE(same_bits(result->at(k, i), reference->at(k, i)))
                        << "component " << k << " lane " << i << ": " << target << " " << result->at(k, i)
                        << ", interpreter " << reference->at(k, i) << " (" << c.why << ")";
            ++targets_run;
        }
    }
    if (targets_run == 0) GTEST_SKIP() << "this CPU runs no x86 JIT target";
}

INSTANTIATE_TEST_SUITE_P(Stability, StabilityJit, ::testing::Range(size_t(0), stability_cases().size()),
                         case_name);

} // namespace
} // namespace sljit::stability
