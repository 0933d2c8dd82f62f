// Shared by the x86 backend tests: compile SL through the real pipeline, run a batch through
// the float interpreter and a JIT target, compare every output lane by lane.
#pragma once

#include "frontend/pipeline.h"
#include "jit/interp/interpreter.h"
#include "jit/x86/x86_jit.h"
#include "tools/grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

namespace sljit::x86::testing {

inline constexpr Target kTargets[] = {Target::Avx2, Target::Avx512};

// The first shader of `source` after the full pass pipeline; fails the test on a diagnostic.
inline ir::Function compile_shader(const std::string& source) {
    CompileOptions opts;
    auto c = compile_source("test.sl", source, opts);
    if (!c->ok() || c->module.functions.empty()) {
        ADD_FAILURE() << "compile failed:\n" << c->diags.render(false);
        return ir::Function();
    }
    return c->module.functions[0];
}

inline bool same_bits(float a, float b) {
    if (std::isnan(a) && std::isnan(b)) return true;
    uint32_t x, y;
    std::memcpy(&x, &a, 4);
    std::memcpy(&y, &b, 4);
    return x == y;
}

// Every variable of `want` is in `got` with the same size, each value within `tolerance`
// (0: the same bits, NaN matching any NaN; else |a - b| <= tolerance * max(1, |a|)).
// Returns a description of the first few differences, empty when they agree.
inline std::string compare_batches(const Batch& want, const Batch& got, double tolerance) {
    std::string diffs;
    int shown = 0;
    for (const auto& [name, var] : want) {
        const auto* g = got.find(name);
        if (!g || g->components != var.components) {
            diffs += "variable " + name + " missing or resized\n";
            continue;
        }
        for (int c = 0; c < var.components; ++c)
            for (size_t i = 0; i < want.count(); ++i) {
                float a = var.at(c, i), b = g->at(c, i);
                bool ok = tolerance == 0 ? same_bits(a, b)
                                         : (std::isnan(a) && std::isnan(b)) ||
                                               std::fabs(double(a) - double(b)) <= tolerance * std::max(1.0, std::fabs(double(a)));
                if (!ok && shown++ < 6)
                    diffs += name + "[" + std::to_string(c) + "] point " + std::to_string(i) + ": interp " +
                             std::to_string(a) + " jit " + std::to_string(b) + "\n";
            }
    }
    for (const auto& [name, var] : got)
        if (!want.find(name)) diffs += "extra variable " + name + "\n";
    return diffs;
}

inline std::vector<std::string> sorted_lines(const std::string& text) {
    std::vector<std::string> lines;
    size_t at = 0;
    while (at < text.size()) {
        size_t end = text.find('\n', at);
        if (end == std::string::npos) end = text.size();
        lines.push_back(text.substr(at, end - at));
        at = end + 1;
    }
    std::sort(lines.begin(), lines.end());
    return lines;
}

// Runs fn through the interpreter and target t on copies of `batch`; returns the
// differences (or the errors of either side), empty when they agree.
inline std::string differential(const ir::Function& fn, Target t, const Batch& batch, const interp::RunOptions& opts,
                                double tolerance) {
    Batch a = batch, b = batch;
    std::string out_a, out_b;
    interp::RunOptions oa = opts, ob = opts;
    oa.print_output = &out_a;
    ob.print_output = &out_b;
    std::vector<std::string> ea = interp::run(fn, a, oa);
    std::vector<std::string> eb = run(fn, t, b, ob);
    if (ea != eb) {
        std::string s = "errors differ:\n interp:";
        for (auto& e : ea) s += " [" + e + "]";
        s += "\n jit:";
        for (auto& e : eb) s += " [" + e + "]";
        return s;
    }
    if (!ea.empty()) return "";
    std::string d = compare_batches(a, b, tolerance);
    // Every backend writes printf's text point by point (jit/interp/print_order.h): exactly.
    if (out_a != out_b) d += "printf output differs:\n interp: " + out_a.substr(0, 200) + "\n jit: " + out_b.substr(0, 200) + "\n";
    return d;
}

// Each shader of `sources` on `batch` through the interpreter and target t, bit for bit; skips
// the test when this CPU lacks t.
template <size_t N> void expect_bit_exact(const char* const (&sources)[N], Target t, const Batch& batch) {
    if (!cpu_has(t)) GTEST_SKIP() << "this CPU has no " << target_name(t);
    for (const char* src : sources) {
        ir::Function fn = compile_shader(src);
        EXPECT_EQ(differential(fn, t, batch, {}, 0), "") << src;
    }
}

// Each shader of `sources` through the interpreter and every target this CPU has, bit for
// bit, on 91 points (a tail of 3 lanes on AVX2, 11 on AVX-512) and on 48 (whole blocks).
template <size_t N> void expect_shaders_match_interpreter(const char* const (&sources)[N]) {
    for (const char* source : sources) {
        ir::Function fn = compile_shader(source);
        for (Target t : kTargets) {
            if (!cpu_has(t)) continue;
            for (cli::GridSize size : {cli::GridSize{13, 7}, cli::GridSize{16, 3}}) {
                Batch grid = cli::make_grid<float>(size);
                EXPECT_EQ(differential(fn, t, grid, {}, 0), "")
                    << fn.name << " on " << target_name(t) << ", " << size.width << "x" << size.height;
            }
        }
    }
}

} // namespace sljit::x86::testing
