// The stability table through the SIMD kernels (runtime/simd): every case whose built-in has
// a kernel, on every target this CPU runs and in both precision tiers, on every lane of a
// block, gives the documented result — the same check the reference and the interpreter pass.
#include "tests/stability/cases.h"

#include "runtime/simd/kernels.h"

#include <gtest/gtest.h>

#include <vector>

namespace sljit::stability {
namespace {

constexpr int kMaxValues = 64; // numeric values of one call (arguments or result), at most

struct alignas(64) Block {
    float v[kMaxValues * 16] = {};
};

// Runs `kernel` on a block whose every lane holds `args`; the result components of lane i.
std::vector<std::vector<double>> run_kernel(rt::Kernel kernel, int w, const std::vector<float>& args,
                                            int result_values) {
    Block in, out;
    for (size_t j = 0; j < args.size(); ++j)
        for (int i = 0; i < w; ++i) in.v[j * w + i] = args[j];
    kernel(in.v, out.v);
    std::vector<std::vector<double>> lanes(static_cast<size_t>(w));
    for (int i = 0; i < w; ++i)
        for (int k = 0; k < result_values; ++k) lanes[i].push_back(out.v[k * w + i]);
    return lanes;
}

TEST(KernelStability, EveryCaseWithAKernelOnEveryTargetAndTier) {
    int checked = 0;
    for (rt::Target t : {rt::Target::Avx2, rt::Target::Avx512, rt::Target::Neon}) {
        if (!rt::target_supported(t)) continue;
        const int w = rt::width(t);
        for (const StabilityCase& c : stability_cases()) {
            if (!c.strings.empty() || !c.params.empty()) continue; // no string/params kernels
            CaseSignature sig;
            std::string error;
            if (!parse_case_signature(c.builtin, sig, error) || sig.is_operator) continue;
            const int result_values = value_count(sig.result);
            ASSERT_LE(int(c.args.size()), kMaxValues);
            for (rt::Precision p : {rt::Precision::Exact, rt::Precision::Fast}) {
                rt::Kernel k = rt::find_kernel(t, c.builtin, p);
                if (!k) continue;
                auto got = run_kernel(k, w, c.args, result_values);
                std::vector<std::vector<double>> same;
                if (c.expect == Expect::kSameAs)
                    same = run_kernel(k, w, std::vector<float>(c.expected.begin(), c.expected.end()),
                                      result_values);
                for (int i = 0; i < w; ++i) {
                    std::string bad = check_result(c, got[i], same.empty() ? nullptr : &same[i]);
                    EXPECT_EQ(bad, "") << c.name << " (" << c.builtin << ") on " << rt::target_name(t)
                                       << (p == rt::Precision::Fast ? " fast" : " exact")
                                       << ", lane " << i << ": " << c.why;
                }
                ++checked;
            }
        }
    }
    if (checked == 0) GTEST_SKIP() << "no SIMD target runs on this CPU";
    RecordProperty("kernel_case_runs", checked);
}

} // namespace
} // namespace sljit::stability
