// `sljit --bench FILE.sl`: compile time (source → IR, IR → machine code) and shading
// throughput of one shader on every backend that runs here, as a table or JSON.
#include "tools/backends.h"
#include "tools/bench/stats.h"
#include "tools/bench/parallel_shade.h"
#include "tools/cli_options.h"
#include "tools/grid.h"
#include "tools/group_options.h"
#include "tools/link_options.h"
#include "tools/run_output.h"

#if SLJIT_HAVE_RUNTIME_REPORT
#include "bench/runtime/runtime_report.h"
#endif

#include <cstring>
#include <map>
#include <optional>
#include <cstdio>
#include <cstdlib>

namespace sljit::cli {

namespace {

struct BenchArgs {
    CommonOptions common;
    std::string shader;
    GridSize grid{1024, 1024};
    std::vector<std::string> backends; // empty: every one that runs here
    std::vector<std::pair<std::string, std::string>> sets;
    GroupSpecs group;
    int compile_repeats = 25;
    int runs = 3;
    int threads = 1;
    size_t batch_points = 4096;
    bool specialize = true; // the link step (--no-specialize keeps the generic code)
    bool json = false;
    bool bad = false;
};

bool parse_size(const std::string& text, size_t lo, size_t hi, size_t& out) {
    char* end = nullptr;
    unsigned long long v = std::strtoull(text.c_str(), &end, 10);
    if (text.empty() || *end || v < lo || v > hi) return false;
    out = static_cast<size_t>(v);
    return true;
}

bool bench_option(void* ctx, int argc, char** argv, int& i, int) {
    auto& a = *static_cast<BenchArgs*>(ctx);
    std::string arg = argv[i];
    auto value = [&] { return option_value("sljit --bench", argc, argv, i, a.bad); };
    auto number = [&](size_t lo, size_t hi, size_t& out) {
        std::string v = value();
        if (!a.bad && !parse_size(v, lo, hi, out)) {
            std::fprintf(stderr, "sljit --bench: %s wants a whole number in [%zu, %zu], not '%s'\n",
                         arg.c_str(), lo, hi, v.c_str());
            a.bad = true;
        }
    };
    size_t n = 0;
    if (arg == "--bench") {
        // the command itself, when given as `sljit --bench`
    } else if (arg == "--grid") {
        std::string g = value();
        if (!a.bad && !parse_grid(g, a.grid)) {
            std::fprintf(stderr, "sljit --bench: --grid wants WxH (1..16384 each), not '%s'\n",
                         g.c_str());
            a.bad = true;
        }
    } else if (arg == "--backend") {
        a.backends.push_back(value());
    } else if (arg == "--target") {
        a.backends.push_back(backend_for_target(value()));
    } else if (arg == "--shader") {
        a.shader = value();
    } else if (arg == "--set") {
        std::string s = value();
        size_t eq = s.find('=');
        if (!a.bad && (eq == std::string::npos || eq == 0)) {
            std::fprintf(stderr, "sljit --bench: --set wants name=value, not '%s'\n", s.c_str());
            a.bad = true;
        } else if (!a.bad) {
            a.sets.emplace_back(s.substr(0, eq), s.substr(eq + 1));
        }
    } else if (arg == "--light" || arg == "--displacement" || arg == "--atmosphere") {
        std::string text = value();
        take_group_option(arg, text, "sljit --bench", a.group, a.bad);
    } else if (arg == "--repeat") {
        number(1, 100000, n);
        a.compile_repeats = int(n);
    } else if (arg == "--runs") {
        number(1, 1000, n);
        a.runs = int(n);
    } else if (arg == "--threads") {
        number(1, 1024, n);
        a.threads = int(n);
    } else if (arg == "--batch") {
        number(1, size_t(1) << 26, a.batch_points);
    } else if (arg == "--no-specialize") {
        a.specialize = false;
    } else if (arg == "--json") {
        a.json = true;
    } else {
        return false;
    }
    return true;
}

const char* kUsage =
    "usage: sljit --bench FILE.sl [-I dir] [-D name[=value]] [--shader NAME] [--grid WxH]\n"
    "                     [--set name=value]... [--light L.sl[:name=value,...]]...\n"
    "                     [--displacement D.sl[:...]] [--atmosphere A.sl[:...]]\n"
    "                     [--backend NAME | --target auto|avx2|avx512]... [--threads N]\n"
    "                     [--repeat N] [--runs N] [--batch POINTS] [--no-specialize] [--json]\n";

struct BackendFigures {
    std::string name;
    TimingSummary compile_us;       // IR → runnable (machine code for the JIT)
    double points_per_s = 0;        // single thread, best of the runs
    double points_per_s_threads = 0; // with --threads (0 when 1)
    size_t code_bytes = 0;
    int spills = 0;
    std::map<std::string, uint32_t> fallback_calls; // callee → sites (JIT only)
    std::string error;
};

// "name xN, …": the calls the JIT hands to the interpreter's built-ins, which run block by
// block and are what makes a shader slow on the JIT.
std::string describe_fallbacks(const std::map<std::string, uint32_t>& calls) {
    std::string text;
    for (const auto& [callee, sites] : calls)
        text += (text.empty() ? "" : ", ") + callee + (sites > 1 ? " x" + std::to_string(sites) : "");
    return text;
}

template <typename T>
void measure_throughput(const CompiledShader& shader, const BenchArgs& a,
                        const interp::RunOptions& opts, BackendFigures& f) {
    auto slices = slice_batch(make_grid<T>(a.grid), a.batch_points);
    double points = double(a.grid.width * a.grid.height);
    double best = 0;
    for (int r = 0; r < a.runs && f.error.empty(); ++r) {
        double s = shade_slices(shader, slices, opts, 1, f.error);
        if (s > 0) best = std::max(best, points / s);
    }
    f.points_per_s = best;
    if (a.threads > 1 && f.error.empty()) {
        best = 0;
        for (int r = 0; r < a.runs && f.error.empty(); ++r) {
            double s = shade_slices(shader, slices, opts, a.threads, f.error);
            if (s > 0) best = std::max(best, points / s);
        }
        f.points_per_s_threads = best;
    }
}

// The link step's cost and account (left out of the code every backend compiles).
struct LinkFigures {
    bool done = false;
    TimingSummary us;
    std::string left_out;
};

void print_table(const BenchArgs& a, const std::string& file, const TimingSummary& front,
                 const LinkFigures& link, const std::vector<BackendFigures>& figs) {
    std::printf("%s: %zux%zu grid, batches of %zu points, %d compiles, best of %d runs\n",
                file.c_str(), a.grid.width, a.grid.height, a.batch_points, a.compile_repeats, a.runs);
    std::printf("source -> IR: median %.1f us, min %.1f us\n", front.median, front.min);
    if (link.done)
        std::printf("link: median %.1f us (%s)\n", link.us.median, link.left_out.c_str());
    else
        std::printf("link: off (--no-specialize)\n");
    std::printf("%-9s %14s %14s %12s", "backend", "IR->code med", "src->code med", "Mpts/s 1t");
    if (a.threads > 1) std::printf(" %9s%-3d", "Mpts/s ", a.threads);
    std::printf(" %10s %6s\n", "code bytes", "spills");
    for (const BackendFigures& f : figs) {
        if (!f.error.empty()) {
            std::printf("%-9s %s\n", f.name.c_str(), f.error.c_str());
            continue;
        }
        std::printf("%-9s %11.1f us %11.1f us %12.3f", f.name.c_str(), f.compile_us.median,
                    front.median + link.us.median + f.compile_us.median, f.points_per_s * 1e-6);
        if (a.threads > 1) std::printf(" %12.3f", f.points_per_s_threads * 1e-6);
        std::printf(" %10zu %6d\n", f.code_bytes, f.spills);
    }
    for (const BackendFigures& f : figs)
        if (f.error.empty() && !f.fallback_calls.empty())
            std::printf("%s calls through the interpreter: %s\n", f.name.c_str(),
                        describe_fallbacks(f.fallback_calls).c_str());
}

std::string json_escape(const std::string& s) {
    std::string out;
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        if (static_cast<unsigned char>(c) < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", c);
            out += buf;
        } else {
            out += c;
        }
    }
    return out;
}

void print_json(const BenchArgs& a, const std::string& file, const TimingSummary& front,
                const LinkFigures& link, const std::vector<BackendFigures>& figs) {
    std::printf("{\"shader\": \"%s\", \"grid\": [%zu, %zu], \"batch_points\": %zu, "
                "\"threads\": %d,\n \"source_to_ir_us\": {\"median\": %.3f, \"min\": %.3f},\n"
                " \"link\": {\"specialized\": %s, \"median_us\": %.3f, \"left_out\": \"%s\"},\n"
                " \"backends\": [",
                json_escape(file).c_str(), a.grid.width, a.grid.height, a.batch_points, a.threads,
                front.median, front.min, link.done ? "true" : "false", link.us.median,
                json_escape(link.left_out).c_str());
    for (size_t k = 0; k < figs.size(); ++k) {
        const BackendFigures& f = figs[k];
        std::printf("%s\n  {\"name\": \"%s\"", k ? "," : "", f.name.c_str());
        if (!f.error.empty()) {
            std::printf(", \"error\": \"%s\"}", json_escape(f.error).c_str());
            continue;
        }
        std::printf(", \"ir_to_code_us\": {\"median\": %.3f, \"min\": %.3f}"
                    ", \"source_to_code_us\": {\"median\": %.3f, \"min\": %.3f}"
                    ", \"points_per_s\": %.1f, \"points_per_s_threads\": %.1f"
                    ", \"code_bytes\": %zu, \"spills\": %d, \"fallback_calls\": {",
                    f.compile_us.median, f.compile_us.min,
                    front.median + link.us.median + f.compile_us.median,
                    front.min + link.us.min + f.compile_us.min, f.points_per_s, f.points_per_s_threads,
                    f.code_bytes, f.spills);
        const char* sep = "";
        for (const auto& [callee, sites] : f.fallback_calls) {
            std::printf("%s\"%s\": %u", sep, json_escape(callee).c_str(), sites);
            sep = ", ";
        }
        std::printf("}}");
    }
    std::printf("\n]}\n");
}

} // namespace

// `sljit --bench --runtime [options]`: the runtime kernels' error and time (bench/runtime).
int runtime_bench(int argc, char** argv) {
    std::vector<char*> args = {argv[0]};
    for (int i = 2; i < argc; ++i)
        if (std::strcmp(argv[i], "--runtime") != 0 && std::strcmp(argv[i], "--bench") != 0)
            args.push_back(argv[i]);
    args.push_back(nullptr);
#if SLJIT_HAVE_RUNTIME_REPORT
    return bench::runtime_report(int(args.size()) - 1, args.data());
#else
    std::fputs("sljit --bench --runtime: this build has no runtime report "
               "(configure with -DSLJIT_BUILD_BENCH=ON)\n", stderr);
    return 2;
#endif
}

int cmd_bench(int argc, char** argv) {
    for (int i = 2; i < argc; ++i)
        if (!std::strcmp(argv[i], "--runtime")) return runtime_bench(argc, argv);
    BenchArgs a;
    if (!parse_common(argc, argv, 2, a.common, bench_option, &a) || a.bad) return 2;
    if (a.common.files.size() != 1) {
        std::fputs(kUsage, stderr);
        return 2;
    }
    const std::string& file = a.common.files[0];

    // Compile time of the frontend: the whole source → IR path, repeated. Like the link below,
    // the timing leaves out the IR verifier (off in NDEBUG builds of a renderer); the IR used
    // afterwards comes from one more compile with it.
    std::vector<double> front_us;
    std::unique_ptr<Compilation> c;
    CompileOptions timed = a.common.compile;
    timed.verify = false;
    for (int r = 0; r < a.compile_repeats; ++r) {
        double t0 = now_seconds();
        c = compile_file(file, timed);
        front_us.push_back((now_seconds() - t0) * 1e6);
        if (!c->ok()) break;
    }
    if (c->ok()) c = compile_file(file, a.common.compile);
    print_diagnostics(*c, a.common.quiet);
    if (!c->ok()) return 1;
    const ir::Function* fn = nullptr;
    for (const ir::Function& f : c->module.functions)
        if (a.shader.empty() ? !fn : f.name == a.shader) fn = &f;
    if (!fn) {
        std::fprintf(stderr, "sljit --bench: %s\n",
                     a.shader.empty() ? "the file defines no shader"
                                      : ("no shader named '" + a.shader + "' in the file").c_str());
        return 1;
    }
    interp::RunOptions opts;
    std::string error;
    for (const auto& [name, text] : a.sets) {
        interp::ParamValue value;
        if (!parse_param_value(*fn, name, text, value, error)) {
            std::fprintf(stderr, "sljit --bench: --set %s: %s\n", name.c_str(), error.c_str());
            return 2;
        }
        opts.params[name] = value;
    }

    // The other shaders of the group, when there are any; the surface is then its surface
    // (with its parameters, once the link below has specialized it).
    std::optional<Group> group;
    if (!a.group.empty() && !load_group(a.group, GroupShader{*fn, {}}, a.common, "sljit --bench",
                                        group.emplace()))
        return 2;

    // The link step, timed over the same repetitions; what it leaves out is reported. In a
    // group the other shaders may read any output (message passing), so all are kept.
    LinkFigures link;
    ir::Function linked = *fn;
    if (a.specialize) {
        std::vector<std::string> outputs = default_outputs(fn->kind);
        link::LinkOptions lo = link_options(*fn, opts.params, group ? nullptr : &outputs);
        std::vector<double> us;
        link::LinkReport report;
        for (int r = 0; r < a.compile_repeats; ++r) {
            linked = *fn;
            double t0 = now_seconds();
            report = link::link_shader(linked, lo, /*verify=*/false);
            us.push_back((now_seconds() - t0) * 1e6);
        }
        linked = *fn; // once more with the verifier, which the timing leaves out
        report = link::link_shader(linked, lo, /*verify=*/true);
        for (const std::string& e : report.errors) std::fprintf(stderr, "sljit --bench: %s\n", e.c_str());
        if (!report.errors.empty()) return 1;
        link.done = true;
        link.us = summarize(us);
        link.left_out = describe(report);
        fn = &linked;
        // The other members (the surface is replaced by the linked one below).
        if (group && !link_group(*group, "sljit --bench")) return 1;
    }
    if (group) {
        group->surface = GroupShader{*fn, std::move(opts.params)};
        opts.params.clear();
    }

    std::vector<std::string> names = a.backends;
    if (names.empty()) {
        for (const std::string& n : backend_names())
            if (backend_available(n, error)) names.push_back(n);
    }
    std::vector<BackendFigures> figs;
    for (const std::string& name : names) {
        BackendFigures f;
        f.name = name;
        std::vector<double> us;
        std::unique_ptr<CompiledShader> shader;
        for (int r = 0; r < a.compile_repeats; ++r) {
            std::vector<std::string> errors;
            double t0 = now_seconds();
            shader = group ? compile_group_for_backend(name, *group, errors)
                           : compile_for_backend(name, *fn, errors);
            us.push_back((now_seconds() - t0) * 1e6);
            if (!shader) {
                f.error = errors.empty() ? "compile failed" : errors.front();
                break;
            }
        }
        if (shader) {
            f.compile_us = summarize(us);
            f.code_bytes = shader->code_size();
            f.spills = shader->spill_count();
            f.fallback_calls = shader->fallback_calls();
            if (shader->is_double()) measure_throughput<double>(*shader, a, opts, f);
            else measure_throughput<float>(*shader, a, opts, f);
        }
        figs.push_back(std::move(f));
    }
    TimingSummary front = summarize(front_us);
    if (a.json) print_json(a, file, front, link, figs);
    else print_table(a, file, front, link, figs);
    for (const BackendFigures& f : figs)
        if (!f.error.empty()) return 1;
    return 0;
}

} // namespace sljit::cli
