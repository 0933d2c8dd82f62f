// Frontend compile time: preprocess + parse + check + lower (+ IR passes) of whole shaders;
// passes_100_lines also reports the time of each IR pass.
// Run: build/release/bench/sljit_bench_frontend [--benchmark_repetitions=10]
#include "frontend/passes/pipeline.h"
#include "frontend/pipeline.h"

#include <benchmark/benchmark.h>

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

std::string read(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

enum class Stage { Check, Lower, Optimize }; // how far a compile goes

// Compiles `path` once per benchmark iteration with `opts`; false when it cannot be read or
// does not compile (the benchmark is then skipped with the reason).
bool compile_repeatedly(benchmark::State& state, const std::string& path, sljit::CompileOptions opts) {
    std::string text = read(path);
    if (text.empty()) {
        state.SkipWithError(("cannot read " + path).c_str());
        return false;
    }
    opts.verify = false;
    std::string dir = path.substr(0, path.find_last_of('/'));
    opts.preprocess.include_dirs.push_back(dir);
    opts.preprocess.include_dirs.push_back(dir + "/include"); // tests/shaders/real's headers
    for (auto _ : state) {
        auto c = sljit::compile_source(path, text, opts);
        if (!c->ok()) {
            state.SkipWithError("the benchmark shader does not compile");
            return false;
        }
        benchmark::DoNotOptimize(c->module.functions.data());
    }
    return true;
}

void compile(benchmark::State& state, const std::string& path, Stage stage) {
    sljit::CompileOptions opts;
    opts.lower = stage != Stage::Check;
    opts.optimize = stage == Stage::Optimize;
    compile_repeatedly(state, path, opts);
}

// The whole way, with the time of each IR pass as a counter (µs per compile; the second
// dce is "dce.2").
void compile_timing_passes(benchmark::State& state, const std::string& path) {
    sljit::CompileOptions opts;
    std::vector<sljit::passes::PassTime> times;
    opts.pass_times = &times;
    if (!compile_repeatedly(state, path, opts)) return;
    std::map<std::string, int> seen;
    for (const sljit::passes::PassTime& t : times) {
        int n = ++seen[t.pass];
        std::string name = n == 1 ? t.pass : t.pass + ("." + std::to_string(n));
        state.counters[name] =
            benchmark::Counter(t.microseconds, benchmark::Counter::kAvgIterations);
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
BENCHMARK_CAPTURE(compile_timing_passes, passes_100_lines,
                  kDir + "/bench/shaders/frontend100.sl")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(compile, to_ir_plastic, kDir + "/shadeops/shaders/plastic.sl", Stage::Optimize)
    ->Unit(benchmark::kMicrosecond);
// The slowest shaders of tests/shaders/real to compile, with their headers (noises.h,
// material.h, patterns.h, ...): the whole way, as compile/to_ir_real_NAME.
const bool kRealShadersRegistered = [] {
    for (const char* name : {"clay", "rust", "oak", "hammered", "ceramictiles"}) {
        const std::string path = kDir + "/tests/shaders/real/" + name + ".sl";
        benchmark::RegisterBenchmark(("compile/to_ir_real_" + std::string(name)).c_str(), compile,
                                     path, Stage::Optimize)
            ->Unit(benchmark::kMicrosecond);
    }
    return true;
}();

BENCHMARK_MAIN();
