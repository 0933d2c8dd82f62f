// The report driver end to end on one small case, and its usage errors.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "bench/runtime/runtime_report.h"

namespace sljit::bench {
namespace {

int run(std::vector<std::string> args) {
    args.insert(args.begin(), "sljit_runtime_report");
    std::vector<char*> argv;
    for (std::string& a : args)
        argv.push_back(a.data());
    return runtime_report(int(argv.size()), argv.data());
}

// cellnoise is integer-exact in float, so the scalar reference and every kernel have zero
// error against the double reference, and the JSON says so.
TEST(RuntimeReport, JsonForOneCase) {
    testing::internal::CaptureStdout();
    const int status =
        run({"--json", "--filter", "cellnoise 1-D", "--points", "256", "--repetitions", "1"});
    const std::string out = testing::internal::GetCapturedStdout();
    EXPECT_EQ(status, 0);
    EXPECT_NE(out.find("\"name\": \"cellnoise 1-D\""), std::string::npos);
    EXPECT_NE(out.find("\"target\": \"scalar\", \"tier\": \"ref\", \"max_abs\": 0,"),
              std::string::npos);
    EXPECT_EQ(out.find("\"name\": \"noise 3-D\""), std::string::npos);
}

TEST(RuntimeReport, BadUsageIsExitStatusTwo) {
    testing::internal::CaptureStderr();
    EXPECT_EQ(run({"--points", "many"}), 2);
    EXPECT_EQ(run({"--filter", "no such kernel"}), 2);
    EXPECT_EQ(run({"--plot"}), 2);
    EXPECT_EQ(run({"--frobnicate"}), 2);
    testing::internal::GetCapturedStderr();
}

} // namespace
} // namespace sljit::bench
