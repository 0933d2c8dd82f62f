// The runtime report's driver: runs every case on every supported target and tier, then
// prints the table or JSON and draws the plot (see runtime_report.h).
#include "bench/runtime/runtime_report.h"

#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "bench/runtime/cases.h"
#include "bench/runtime/measure.h"
#include "bench/runtime/plot.h"

namespace sljit::bench {
namespace {

struct Options {
    bool json = false;
    std::string plot_path, filter;
    size_t points = 65536;
    int repetitions = 7;
};

struct Row {
    std::string target, tier; // target "scalar" with tier "ref" is the float reference
    ErrorStats errors;        // on the case's domain
    ErrorStats extremes;      // on the domain with one value in 16 extreme
    double ns_per_lane = 0, speedup = 1;
};

struct CaseResult {
    const ReportCase* c;
    std::vector<Row> rows;
};

constexpr size_t kTimingPoints = 4096; // a working set that stays in L1/L2, as a batch does
constexpr rt::Target kTargets[] = {rt::Target::Avx2, rt::Target::Avx512, rt::Target::Neon};

void usage() {
    std::fprintf(stderr, "usage: sljit_runtime_report [--json] [--plot FILE.png] [--points N] "
                         "[--repetitions R] [--filter TEXT]\n");
}

// Parses argv into `o`; false (after a message) on bad usage.
bool parse(int argc, char** argv, Options& o) {
    for (int i = 1; i < argc; ++i) {
        std::string_view a = argv[i];
        auto value = [&](const char* what) -> const char* {
            if (i + 1 >= argc) {
                std::fprintf(stderr, "sljit_runtime_report: %s needs a value\n", what);
                return nullptr;
            }
            return argv[++i];
        };
        auto number = [&](const char* what, long lo, long hi, long& out) {
            const char* v = value(what);
            if (!v) return false;
            char* end = nullptr;
            out = std::strtol(v, &end, 10);
            if (*v == '\0' || *end != '\0' || out < lo || out > hi) {
                std::fprintf(stderr,
                             "sljit_runtime_report: %s wants a number in %ld..%ld, not '%s'\n",
                             what, lo, hi, v);
                return false;
            }
            return true;
        };
        long n = 0;
        if (a == "--json") {
            o.json = true;
        } else if (a == "--plot") {
            const char* v = value("--plot");
            if (!v) return false;
            o.plot_path = v;
        } else if (a == "--filter") {
            const char* v = value("--filter");
            if (!v) return false;
            o.filter = v;
        } else if (a == "--points") {
            if (!number("--points", 64, 1 << 24, n)) return false;
            o.points = size_t(n);
        } else if (a == "--repetitions") {
            if (!number("--repetitions", 1, 1000, n)) return false;
            o.repetitions = int(n);
        } else if (a == "--help" || a == "-h") {
            usage();
            std::exit(0);
        } else {
            std::fprintf(stderr, "sljit_runtime_report: unknown option '%s'\n", argv[i]);
            return false;
        }
    }
    return true;
}

// The inputs of one case: its domain, the domain with extremes, and a timing set from the
// domain (the typical batch; extremes only change the time of pnoise's huge periods).
struct CaseInputs {
    Inputs domain, extremes, timing;
};

CaseResult run_case(const ReportCase& c, const Options& o, uint32_t seed) {
    CaseResult result{&c, {}};
    const CaseInputs in{sample_inputs(c, o.points, seed, false),
                        sample_inputs(c, o.points, seed + 1, true),
                        sample_inputs(c, kTimingPoints, seed + 2, false)};
    const std::vector<double> domain_want = double_reference(c, in.domain);
    const std::vector<double> extremes_want = double_reference(c, in.extremes);
    Row scalar{"scalar",
               "ref",
               errors_of(float_reference_results(c, in.domain), domain_want),
               errors_of(float_reference_results(c, in.extremes), extremes_want),
               scalar_ns_per_point(c, in.timing, o.repetitions),
               1.0};
    result.rows.push_back(scalar);
    for (rt::Target t : kTargets) {
        if (!rt::target_supported(t)) continue;
        for (rt::Precision p : {rt::Precision::Exact, rt::Precision::Fast}) {
            rt::SplineKernel spline = nullptr;
            rt::Kernel k = find_case_kernel(c, t, p, &spline);
            if (!k && !spline) continue;
            Row r{rt::target_name(t),
                  p == rt::Precision::Fast ? "fast" : "exact",
                  errors_of(kernel_results(c, t, k, spline, in.domain), domain_want),
                  errors_of(kernel_results(c, t, k, spline, in.extremes), extremes_want),
                  kernel_ns_per_lane(c, t, k, spline, in.timing, o.repetitions),
                  0.0};
            r.speedup = scalar.ns_per_lane / r.ns_per_lane;
            result.rows.push_back(r);
        }
    }
    return result;
}

void print_table(const std::vector<CaseResult>& results, const Options& o) {
    std::printf(
        "sljit runtime report: error against runtime/ref's double instantiation, %zu points per "
        "case on its\ndomain, and %zu more with one value in 16 extreme (+-1e7, +-1e20, +-Inf, "
        "NaN, denormals, +-0, -3e9);\nthread CPU time per lane over %zu domain points (median of "
        "%d "
        "repetitions). scalar ref = runtime/ref float,\none point per call. ULPs are float ULPs "
        "at the reference value (unbounded near a zero of the\nfunction: read max abs there); "
        "mism = results where exactly one side is Inf or NaN.\n",
        o.points, o.points, kTimingPoints, o.repetitions);
    for (const CaseResult& r : results) {
        std::printf("\n%s  [%s]  %s\n", r.c->name.c_str(), r.c->callee.c_str(),
                    r.c->domain.c_str());
        std::printf("  %-7s %-6s %11s %10s %11s | %11s %6s | %9s %8s\n", "target", "tier",
                    "max abs", "max ulp", "rms", "ext max ulp", "mism", "ns/lane", "speed-up");
        for (const Row& row : r.rows)
            std::printf("  %-7s %-6s %11.3e %10.2f %11.3e | %11.4g %6llu | %9.3f %8.1f\n",
                        row.target.c_str(), row.tier.c_str(), row.errors.max_abs,
                        row.errors.max_ulp, row.errors.rms, row.extremes.max_ulp,
                        static_cast<unsigned long long>(row.extremes.mismatches), row.ns_per_lane,
                        row.speedup);
    }
}

// The goals, stated beside what was measured.
void print_goals(const std::vector<CaseResult>& results) {
    auto find = [&](const char* name, const char* target) -> const Row* {
        for (const CaseResult& r : results)
            if (r.c->name == name)
                for (const Row& row : r.rows)
                    if (row.target == target && (row.tier == "exact" || row.tier == "ref"))
                        return &row;
        return nullptr;
    };
    const Row* avx2 = find("noise 3-D", "avx2");
    const Row* avx512 = find("noise 3-D", "avx512");
    if (!avx2) return;
    std::printf("\ngoals: AVX2 noise 3-D speed-up over the scalar reference %.1f (goal >= 6)",
                avx2->speedup);
    if (avx512)
        std::printf("; AVX-512 over AVX2 %.2f (goal >= 1.6)",
                    avx2->ns_per_lane / avx512->ns_per_lane);
    std::printf("\n");
}

void print_json_string(const std::string& s) {
    std::putchar('"');
    for (char ch : s) {
        if (ch == '"' || ch == '\\')
            std::printf("\\%c", ch);
        else if (static_cast<unsigned char>(ch) < 0x20)
            std::printf("\\u%04x", ch);
        else
            std::putchar(ch);
    }
    std::putchar('"');
}

void print_json(const std::vector<CaseResult>& results, const Options& o) {
    std::printf("{\"points\": %zu, \"timing_points\": %zu, \"repetitions\": %d, \"cases\": [",
                o.points, kTimingPoints, o.repetitions);
    for (size_t i = 0; i < results.size(); ++i) {
        const CaseResult& r = results[i];
        std::printf("%s\n  {\"name\": ", i ? "," : "");
        print_json_string(r.c->name);
        std::printf(", \"callee\": ");
        print_json_string(r.c->callee);
        std::printf(", \"domain\": ");
        print_json_string(r.c->domain);
        std::printf(", \"results\": [");
        for (size_t j = 0; j < r.rows.size(); ++j) {
            const Row& row = r.rows[j];
            std::printf("%s{\"target\": \"%s\", \"tier\": \"%s\", \"max_abs\": %.6g, \"max_ulp\": "
                        "%.6g, \"rms\": %.6g, \"extremes_max_abs\": %.6g, \"extremes_max_ulp\": "
                        "%.6g, \"extremes_rms\": %.6g, \"extremes_mismatches\": %llu, "
                        "\"ns_per_lane\": %.6g, \"speedup\": %.4g}",
                        j ? ", " : "", row.target.c_str(), row.tier.c_str(), row.errors.max_abs,
                        row.errors.max_ulp, row.errors.rms, row.extremes.max_abs,
                        row.extremes.max_ulp, row.extremes.rms,
                        static_cast<unsigned long long>(row.extremes.mismatches), row.ns_per_lane,
                        row.speedup);
        }
        std::printf("]}");
    }
    std::printf("\n]}\n");
}

bool write_report_plot(const std::vector<CaseResult>& results, const std::string& path) {
    std::vector<PlotPanel> panels;
    for (const CaseResult& r : results) {
        PlotPanel panel{r.c->name, {}};
        for (const Row& row : r.rows)
            panel.points.push_back({row.target == "scalar" ? "ref" : row.target, row.tier == "fast",
                                    row.ns_per_lane, row.errors.max_abs});
        panels.push_back(std::move(panel));
    }
    return write_plot(path, panels);
}

} // namespace

int runtime_report(int argc, char** argv) {
    Options o;
    if (!parse(argc, argv, o)) {
        usage();
        return 2;
    }
    std::vector<ReportCase> cases;
    for (auto group : {noise_cases(), math_cases(), geometry_cases()})
        for (ReportCase& c : group)
            if (o.filter.empty() || c.name.find(o.filter) != std::string::npos) cases.push_back(c);
    if (cases.empty()) {
        std::fprintf(stderr, "sljit_runtime_report: no case matches '%s'\n", o.filter.c_str());
        return 2;
    }
    std::vector<CaseResult> results;
    uint32_t seed = 1;
    for (const ReportCase& c : cases)
        results.push_back(run_case(c, o, seed += 2));
    if (o.json) {
        print_json(results, o);
    } else {
        print_table(results, o);
        print_goals(results);
    }
    if (!o.plot_path.empty() && !write_report_plot(results, o.plot_path)) {
        std::fprintf(stderr, "sljit_runtime_report: cannot write '%s'\n", o.plot_path.c_str());
        return 1;
    }
    return 0;
}

} // namespace sljit::bench
