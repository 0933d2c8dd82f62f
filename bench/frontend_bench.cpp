// Frontend compile time: preprocess + parse + check + lower (+ IR passes) of whole shaders.
// Run: build/release/bench/sljit_bench_frontend [--benchmark_repetitions=10]
#include "frontend/pipeline.h"

#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>
#include <string>

namespace {

std::string read(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

enum class Stage { Check, Lower, Optimize }; // how far a compile goes

void compile(benchmark::State& state, const std::string& path, Stage stage) {
    std::string text = read(path);
    if (text.empty()) {
        state.SkipWithError(("cannot read " + path).c_str());
        return;
    }
    sljit::CompileOptions opts;
    opts.lower = stage != Stage::Check;
    opts.optimize = stage == Stage::Optimize;
    opts.verify = false;
    size_t dir = path.find_last_of('/');
    opts.preprocess.include_dirs.push_back(path.substr(0, dir));
    for (auto _ : state) {
        auto c = sljit::compile_source(path, text, opts);
        if (!c->ok()) {
            state.SkipWithError("the benchmark shader does not compile");
            return;
        }
        benchmark::DoNotOptimize(c->module.functions.data());
    }
}

const std::string kDir = SLJIT_SOURCE_DIR;

} // namespace

// The fixed cost of a compile: the setup, nothing else (the prelude is built once).
BENCHMARK_CAPTURE(compile, to_ir_empty, kDir + "/bench/shaders/empty.sl", Stage::Optimize)
    ->Unit(benchmark::kMicrosecond);
// A 100-line shader in the style of the classic collections (bench/shaders/frontend100.sl):
// checked only, lowered without the IR passes, and the whole way.
BENCHMARK_CAPTURE(compile, check_100_lines, kDir + "/bench/shaders/frontend100.sl", Stage::Check)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(compile, lower_100_lines, kDir + "/bench/shaders/frontend100.sl", Stage::Lower)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(compile, to_ir_100_lines, kDir + "/bench/shaders/frontend100.sl", Stage::Optimize)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(compile, to_ir_plastic, kDir + "/shadeops/shaders/plastic.sl", Stage::Optimize)
    ->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
