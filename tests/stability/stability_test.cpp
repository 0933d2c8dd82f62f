// Runs every case of the stability table through runtime/ref (float and double) and through
// the interpreter (float and double, arguments uniform and varying), checking the documented
// result and that no component is NaN or infinite where the table promises a number.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <set>

#include "frontend/pipeline.h"
#include "jit/interp/interpreter.h"
#include "tests/stability/cases.h"
#include "tests/stability/ref_eval.h"

namespace sljit::stability {
namespace {

template <typename T> std::vector<double> widen(const std::vector<T>& v) {
    return std::vector<double>(v.begin(), v.end());
}

// cases.h's check_result on a float or double evaluation.
template <typename T>
std::string check_widened(const StabilityCase& c, const std::vector<T>& got,
                          const std::vector<T>* same_as) {
    std::vector<double> alt;
    if (same_as) alt = widen(*same_as);
    return check_result(c, widen(got), same_as ? &alt : nullptr);
}

std::vector<float> same_as_args(const StabilityCase& c) {
    return std::vector<float>(c.expected.begin(), c.expected.end());
}

std::string case_name(const ::testing::TestParamInfo<size_t>& info) {
    std::string name = stability_cases()[info.param].name;
    for (char& ch : name)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
    return name;
}

TEST(StabilityTable, WellFormed) {
    std::set<std::string> names;
    for (const StabilityCase& c : stability_cases()) {
        SCOPED_TRACE(c.name);
        EXPECT_TRUE(names.insert(c.name).second) << "duplicate name";
        CaseSignature sig;
        std::string error;
        ASSERT_TRUE(parse_case_signature(c.builtin, sig, error)) << error;
        size_t values = 0;
        for (char a : expanded_arguments(c, sig))
            values += size_t(value_count(a));
        EXPECT_EQ(values, c.args.size()) << "arguments do not fill the signature";
        if (c.expect == Expect::kInRange) {
            EXPECT_EQ(c.expected.size(), 2u);
        }
        if (c.expect == Expect::kSameAs) {
            EXPECT_EQ(c.expected.size(), c.args.size());
        }
        EXPECT_GE(c.tol, 0);
        EXPECT_TRUE(c.why && *c.why);
    }
}

TEST(StabilityTable, ShaderSourceSpellsTheCall) {
    StabilityCase c{"t",
                    "filterstep.f.fff_p",
                    {0, 1, 2},
                    {},
                    {{"filter", "box", 0}, {"width", nullptr, 2}},
                    Expect::kInRange,
                    {0, 1},
                    0,
                    "test"};
    std::string src = shader_source(c, true);
    EXPECT_NE(src.find("varying float a0 = 0;"), std::string::npos) << src;
    EXPECT_NE(src.find("result = filterstep(a0, a1, a2, \"filter\", \"box\", \"width\", 2);"),
              std::string::npos)
        << src;
    StabilityCase div{"d", "ir.fdiv.v.vv", {1, 2, 3, 4, 5, 6}, {}, {}, Expect::kInRange, {0, 1}, 0,
                      "x"};
    src = shader_source(div, false);
    EXPECT_NE(src.find("uniform vector a1 = 0;"), std::string::npos) << src;
    EXPECT_NE(src.find("output varying vector result = 0"), std::string::npos) << src;
    EXPECT_NE(src.find("result = (a0 / a1);"), std::string::npos) << src;
    auto values = param_values(div, div.args);
    ASSERT_EQ(values.size(), 2u);
    EXPECT_EQ(values[1].first, "a1");
    EXPECT_EQ(values[1].second, (std::vector<float>{4, 5, 6}));
}

class StabilityRef : public ::testing::TestWithParam<size_t> {};

template <typename T> void check_ref(const StabilityCase& c) {
    std::string error;
    auto got = eval_ref<T>(c, c.args, error);
    ASSERT_TRUE(got) << error;
    std::optional<std::vector<T>> alt;
    if (c.expect == Expect::kSameAs) {
        alt = eval_ref<T>(c, same_as_args(c), error);
        ASSERT_TRUE(alt) << error;
    }
    EXPECT_EQ(check_widened<T>(c, *got, alt ? &*alt : nullptr), "") << c.why;
}

TEST_P(StabilityRef, Case) {
    const StabilityCase& c = stability_cases()[GetParam()];
    {
        SCOPED_TRACE("float");
        check_ref<float>(c);
    }
    {
        SCOPED_TRACE("double");
        check_ref<double>(c);
    }
}

INSTANTIATE_TEST_SUITE_P(Stability, StabilityRef,
                         ::testing::Range(size_t(0), stability_cases().size()), case_name);

// Three points, so a varying evaluation runs more than one lane; every lane must agree.
constexpr size_t kPoints = 3;

template <typename T>
std::optional<std::vector<T>> run_interp(const ir::Function& fn, const StabilityCase& c,
                                         const std::vector<float>& args, std::string& error) {
    BasicBatch<T> batch(kPoints);
    batch.add("P", 3);
    interp::RunOptions opts;
    for (auto& [name, numbers] : param_values(c, args))
        opts.params[name] = numbers;
    std::vector<std::string> errors = interp::run(fn, batch, opts);
    if (!errors.empty()) {
        error = errors[0];
        return std::nullopt;
    }
    const auto* result = batch.find("result");
    if (!result) {
        error = "the run wrote no result";
        return std::nullopt;
    }
    std::vector<T> out;
    for (int k = 0; k < result->components; ++k) {
        for (size_t i = 1; i < kPoints; ++i)
            if (!(result->at(k, i) == result->at(k, 0)) &&
                !(std::isnan(result->at(k, i)) && std::isnan(result->at(k, 0)))) {
                error = "lanes disagree in component " + std::to_string(k);
                return std::nullopt;
            }
        out.push_back(result->at(k, 0));
    }
    return out;
}

template <typename T> void check_interp(const StabilityCase& c, const ir::Function& fn) {
    std::string error;
    auto got = run_interp<T>(fn, c, c.args, error);
    ASSERT_TRUE(got) << error;
    std::optional<std::vector<T>> alt;
    if (c.expect == Expect::kSameAs) {
        alt = run_interp<T>(fn, c, same_as_args(c), error);
        ASSERT_TRUE(alt) << error;
    }
    EXPECT_EQ(check_widened<T>(c, *got, alt ? &*alt : nullptr), "") << c.why;
    // The interpreter computes what runtime/ref defines: the same bits.
    auto want = eval_ref<T>(c, c.args, error);
    ASSERT_TRUE(want) << error;
    ASSERT_EQ(got->size(), want->size());
    for (size_t k = 0; k < want->size(); ++k)
        EXPECT_TRUE((*got)[k] == (*want)[k] || (std::isnan((*got)[k]) && std::isnan((*want)[k])))
            << "component " << k << ": interpreter " << (*got)[k] << ", runtime/ref " << (*want)[k];
}

class StabilityInterp : public ::testing::TestWithParam<size_t> {};

TEST_P(StabilityInterp, Case) {
    const StabilityCase& c = stability_cases()[GetParam()];
    for (bool varying : {false, true}) {
        SCOPED_TRACE(varying ? "varying arguments" : "uniform arguments");
        const std::string source = shader_source(c, varying);
        auto compiled = compile_source("stability.sl", source, CompileOptions{});
        ASSERT_TRUE(compiled->ok() && !compiled->module.functions.empty())
            << compiled->diags.render(false) << "\n"
            << source;
        const ir::Function& fn = compiled->module.functions[0];
        {
            SCOPED_TRACE("float interpreter");
            check_interp<float>(c, fn);
        }
        {
            SCOPED_TRACE("double interpreter");
            check_interp<double>(c, fn);
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Stability, StabilityInterp,
                         ::testing::Range(size_t(0), stability_cases().size()), case_name);

} // namespace
} // namespace sljit::stability
