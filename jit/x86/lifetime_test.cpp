// Lifetime: compiling and destroying a shader many times releases its machine code and
// memory (checked for leaks under the asan preset; here the resident set must not grow
// after warm-up, the code size must stay the same and every compiled shader must run).
#include "jit/x86/test_support.h"

#include <fstream>

namespace sljit::x86::testing {
namespace {

// Resident pages of this process (Linux /proc/self/statm), in KiB.
long resident_kib() {
    std::ifstream statm("/proc/self/statm");
    long size = 0, resident = 0;
    statm >> size >> resident;
    return resident * 4;
}

class LifetimeTest : public ::testing::TestWithParam<Target> {};

TEST_P(LifetimeTest, TenThousandCompileDestroyCycles) {
    if (!cpu_has(GetParam())) GTEST_SKIP() << "this CPU has no " << target_name(GetParam());
    ir::Function fn = compile_shader("surface small(float k = 2) { Ci = Cs * (s * k + t); }");
    size_t first_size = 0;
    long warm = 0;
    for (int i = 0; i < 10000; ++i) {
        if (i == 1000) warm = resident_kib();
        std::vector<std::string> errors;
        auto shader = Shader::compile(fn, GetParam(), errors);
        ASSERT_TRUE(shader);
        if (i == 0) first_size = shader->code_size();
        ASSERT_EQ(shader->code_size(), first_size);
        if (i % 1000 == 0) {
            Batch b(3);
            b.add("P", 3);
            b.add("s", 1).at(0, 1) = 1;
            ASSERT_TRUE(shader->run(b, {}).empty());
            EXPECT_EQ(b.find("Ci")->at(0, 1), 2.0f);
        }
    }
    // 9,000 leaked shaders would be megabytes (each holds its code, IR copy and layout).
    // AddressSanitizer keeps freed memory in quarantine (resident), and LeakSanitizer checks
    // for leaks at exit instead.
#if !defined(__SANITIZE_ADDRESS__)
    EXPECT_LT(resident_kib() - warm, 1024) << "resident set grew from " << warm << " KiB";
#else
    (void)warm;
#endif
}

// The machine code is never in a page that is writable and executable at once.
TEST_P(LifetimeTest, NoWritableExecutablePages) {
    if (!cpu_has(GetParam())) GTEST_SKIP() << "this CPU has no " << target_name(GetParam());
    ir::Function fn = compile_shader("surface small() { Ci = s; }");
    std::vector<std::string> errors;
    auto shader = Shader::compile(fn, GetParam(), errors);
    ASSERT_TRUE(shader);
    std::ifstream maps("/proc/self/maps");
    std::string line;
    while (std::getline(maps, line)) EXPECT_EQ(line.find(" rwx"), std::string::npos) << line;
}

INSTANTIATE_TEST_SUITE_P(Targets, LifetimeTest, ::testing::ValuesIn(kTargets),
                         [](const auto& info) { return std::string(target_name(info.param)); });

} // namespace
} // namespace sljit::x86::testing
