// Differential test: every shader of the repository that compiles (tests/shaders,
// shadeops/shaders, tests/filetests) runs through the float interpreter and each JIT target
// on grids whose sizes are not multiples of W (13×7, 1×1, 16×3), compared lane by lane.
//
// Tolerance: none. Arithmetic is emitted in the IR's order without fusing, cheap built-ins
// inline with the reference's formulas, and every other built-in runs the interpreter's own
// implementation on the block's lanes, so each output must have the interpreter's bits.
#include "jit/x86/test_support.h"
#include "tools/grid.h"

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace sljit::x86::testing {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> shader_files() {
    const fs::path root = SLJIT_SOURCE_DIR;
    std::vector<std::string> files;
    for (const char* dir : {"tests/shaders", "shadeops/shaders", "tests/filetests"})
        for (const auto& e : fs::recursive_directory_iterator(root / dir))
            if (e.is_regular_file() && e.path().extension() == ".sl" &&
                e.path().string().find("/include/") == std::string::npos)
                files.push_back(fs::relative(e.path(), root).string());
    std::sort(files.begin(), files.end());
    return files;
}

// `//! args: -I dir` lines of a filetest name include directories relative to the file.
CompileOptions options_for(const fs::path& file) {
    CompileOptions opts;
    opts.preprocess.include_dirs.push_back((file.parent_path() / "include").string());
    opts.preprocess.include_dirs.push_back(file.parent_path().string());
    return opts;
}

// One test per folder and target (a test per file would be 600 processes under ctest).
struct Case {
    Target target;
    std::string folder;
    std::vector<std::string> files;
};

class DifferentialTest : public ::testing::TestWithParam<Case> {};

TEST_P(DifferentialTest, MatchesInterpreter) {
    const Case& c = GetParam();
    if (!cpu_has(c.target)) GTEST_SKIP() << "this CPU has no " << target_name(c.target);
    int ran = 0;
    for (const std::string& file : c.files) {
        const fs::path path = fs::path(SLJIT_SOURCE_DIR) / file;
        auto compiled = compile_file(path.string(), options_for(path));
        if (!compiled->ok()) continue; // an error test: nothing to run
        for (const ir::Function& fn : compiled->module.functions) {
            if (!interp::missing_builtins(fn).empty()) continue; // the interpreter cannot run it either
            for (cli::GridSize size : {cli::GridSize{13, 7}, cli::GridSize{1, 1}, cli::GridSize{16, 3}}) {
                Batch grid = cli::make_grid<float>(size);
                interp::RunOptions opts;
                opts.seed = 7;
                EXPECT_EQ(differential(fn, c.target, grid, opts, 0), "")
                    << file << " @" << fn.name << " on " << size.width << "x" << size.height;
                ++ran;
            }
        }
    }
    if (ran == 0) GTEST_SKIP() << "no shader of this folder compiles and runs";
}

std::vector<Case> cases() {
    std::vector<Case> out;
    for (Target t : kTargets)
        for (const std::string& f : shader_files()) {
            const std::string folder = fs::path(f).parent_path().string();
            if (out.empty() || out.back().target != t || out.back().folder != folder) out.push_back({t, folder, {}});
            out.back().files.push_back(f);
        }
    return out;
}

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
    std::string n = std::string(target_name(info.param.target)) + "_" + info.param.folder;
    for (char& ch : n)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
    return n;
}

INSTANTIATE_TEST_SUITE_P(Shaders, DifferentialTest, ::testing::ValuesIn(cases()), case_name);

} // namespace
} // namespace sljit::x86::testing
