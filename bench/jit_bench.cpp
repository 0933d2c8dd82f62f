// The x86 JIT: compile time (IR → machine code) and shading throughput against the float
// interpreter on a 1024×1024 grid (points/s in items_per_second).
// Run: build/release/bench/sljit_bench_jit [--benchmark_filter=plastic]
#include "frontend/pipeline.h"
#include "jit/interp/interpreter.h"
#include "jit/x86/x86_jit.h"
#include "tools/grid.h"

#include <benchmark/benchmark.h>

#include <string>

namespace {

using sljit::x86::Target;

const std::string kDir = SLJIT_SOURCE_DIR;

// The first shader of a file after the pass pipeline (null and a skip message on failure).
std::unique_ptr<sljit::Compilation> load(benchmark::State& state, const std::string& path) {
    sljit::CompileOptions opts;
    const std::string dir = path.substr(0, path.find_last_of('/'));
    opts.preprocess.include_dirs.push_back(dir + "/include");
    opts.preprocess.include_dirs.push_back(dir);
    auto c = sljit::compile_file(path, opts);
    if (!c->ok() || c->module.functions.empty()) {
        state.SkipWithError(("cannot compile " + path).c_str());
        return nullptr;
    }
    return c;
}

void compile(benchmark::State& state, const std::string& path, Target t) {
    if (!sljit::x86::cpu_has(t)) return state.SkipWithError("the CPU lacks the target");
    auto c = load(state, path);
    if (!c) return;
    size_t code = 0;
    for (auto _ : state) {
        std::vector<std::string> errors;
        auto shader = sljit::x86::Shader::compile(c->module.functions[0], t, errors);
        if (!shader) return state.SkipWithError(errors.empty() ? "compile failed" : errors[0].c_str());
        code = shader->code_size();
    }
    state.counters["code_bytes"] = double(code);
}

// backend: -1 the float interpreter, else a Target.
void shade(benchmark::State& state, const std::string& path, int backend) {
    if (backend >= 0 && !sljit::x86::cpu_has(Target(backend))) return state.SkipWithError("the CPU lacks the target");
    auto c = load(state, path);
    if (!c) return;
    const sljit::ir::Function& fn = c->module.functions[0];
    const sljit::Batch grid = sljit::cli::make_grid<float>({1024, 1024});
    std::vector<std::string> errors;
    std::unique_ptr<sljit::x86::Shader> shader;
    if (backend >= 0 && !(shader = sljit::x86::Shader::compile(fn, Target(backend), errors)))
        return state.SkipWithError(errors.empty() ? "compile failed" : errors[0].c_str());
    // One batch for every iteration, as a renderer reuses its batches: the outputs exist
    // after the first run.
    sljit::Batch b = grid;
    for (auto _ : state) {
        errors = shader ? shader->run(b, {}) : sljit::interp::run(fn, b, {});
        if (!errors.empty()) return state.SkipWithError(errors[0].c_str());
    }
    state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(grid.count()));
}

const std::string kPlastic = kDir + "/shadeops/shaders/plastic.sl";
const std::string kMarble = kDir + "/tests/shaders/classic/marble.sl";
const std::string kPattern = kDir + "/tests/shaders/examples/pattern.sl";
// Issue 5's race workloads: noise, pnoise and cellnoise kernels behind short shaders.
const std::string kFbmSpline = kDir + "/bench/shaders/race/fbm_spline.sl";
const std::string kFbmPnoise = kDir + "/bench/shaders/race/fbm_pnoise.sl";
const std::string kCellTiles = kDir + "/bench/shaders/race/cell_tiles.sl";

} // namespace

BENCHMARK_CAPTURE(compile, plastic_avx2, kPlastic, Target::Avx2)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(compile, plastic_avx512, kPlastic, Target::Avx512)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(compile, marble_avx2, kMarble, Target::Avx2)->Unit(benchmark::kMicrosecond);

BENCHMARK_CAPTURE(shade, plastic_interp, kPlastic, -1)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK_CAPTURE(shade, plastic_avx2, kPlastic, int(Target::Avx2))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(shade, plastic_avx512, kPlastic, int(Target::Avx512))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(shade, marble_interp, kMarble, -1)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK_CAPTURE(shade, marble_avx2, kMarble, int(Target::Avx2))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(shade, marble_avx512, kMarble, int(Target::Avx512))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(shade, pattern_interp, kPattern, -1)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK_CAPTURE(shade, pattern_avx2, kPattern, int(Target::Avx2))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(shade, pattern_avx512, kPattern, int(Target::Avx512))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(shade, fbm_spline_avx2, kFbmSpline, int(Target::Avx2))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(shade, fbm_spline_avx512, kFbmSpline, int(Target::Avx512))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(shade, fbm_pnoise_avx2, kFbmPnoise, int(Target::Avx2))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(shade, fbm_pnoise_avx512, kFbmPnoise, int(Target::Avx512))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(shade, cell_tiles_avx2, kCellTiles, int(Target::Avx2))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(shade, cell_tiles_avx512, kCellTiles, int(Target::Avx512))->Unit(benchmark::kMillisecond);
