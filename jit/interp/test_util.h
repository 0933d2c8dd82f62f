// Helpers for the interpreter's tests: compile SL (text or a file of the source tree) through
// the real pipeline, fill batches, make group members.
#pragma once

#include "frontend/pipeline.h"
#include "jit/interp/interpreter.h"
#include "runtime/ref/types.h"

#include <gtest/gtest.h>

#include <string>

namespace sljit::interp::testing {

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

// A batch of n points with P = (i, 2i, 3i)/n, s = i/n, t = 1 - s, N = (0, 0, 1), I = (0, 0, -1).
template <typename T> BasicBatch<T> make_batch(size_t n) {
    BasicBatch<T> b(n);
    auto& P = b.add("P", 3);
    auto& s = b.add("s", 1);
    auto& t = b.add("t", 1);
    auto& N = b.add("N", 3);
    auto& I = b.add("I", 3);
    for (size_t i = 0; i < n; ++i) {
        T x = T(i) / T(n);
        P.at(0, i) = x;
        P.at(1, i) = 2 * x;
        P.at(2, i) = 3 * x;
        s.at(0, i) = x;
        t.at(0, i) = 1 - x;
        N.at(2, i) = 1;
        I.at(2, i) = -1;
    }
    return b;
}

inline constexpr size_t kSizes[] = {1, 7, 13, 100};

// The first shader of a file under the source tree (tests/shaders/…, shadeops/shaders/…).
inline ir::Function compile_tree_file(const std::string& relative) {
    CompileOptions opts;
    auto c = compile_file(std::string(SLJIT_SOURCE_DIR) + "/" + relative, opts);
    if (!c->ok() || c->module.functions.empty()) {
        ADD_FAILURE() << relative << " failed to compile:\n" << c->diags.render(false);
        return ir::Function();
    }
    return c->module.functions[0];
}

// A numeric parameter value: num(0.5), num(1, 0.5, 0).
template <typename... F> ParamValue num(F... components) {
    return ParamValue(std::vector<float>{float(components)...});
}

inline GroupShader tree_shader(const std::string& relative, ParamMap params = {}) {
    return {compile_tree_file(relative), std::move(params)};
}

inline GroupShader text_shader(const std::string& source, ParamMap params = {}) {
    return {compile_shader(source), std::move(params)};
}

// A w×h grid facing the eye, as `sljit run` makes it: P = (2u − 1, 1 − 2v, 1) with
// u = (x + ½)/w, v = (y + ½)/h, s = u, t = v, N = Ng = (0, 0, −1), I = P, E = 0, Cs = Os = 1.
template <typename T> BasicBatch<T> facing_grid(size_t w, size_t h) {
    BasicBatch<T> b(w * h);
    auto& P = b.add("P", 3);
    auto& N = b.add("N", 3);
    auto& Ng = b.add("Ng", 3);
    auto& I = b.add("I", 3);
    auto& Cs = b.add("Cs", 3);
    auto& Os = b.add("Os", 3);
    auto& s = b.add("s", 1);
    auto& t = b.add("t", 1);
    b.add("E", 3);
    for (size_t y = 0; y < h; ++y)
        for (size_t x = 0; x < w; ++x) {
            size_t i = y * w + x;
            T u = (T(x) + T(0.5)) / T(w), v = (T(y) + T(0.5)) / T(h);
            T p[3] = {2 * u - 1, 1 - 2 * v, 1};
            for (int c = 0; c < 3; ++c) {
                P.at(c, i) = I.at(c, i) = p[c];
                N.at(c, i) = Ng.at(c, i) = c == 2 ? T(-1) : T(0);
                Cs.at(c, i) = Os.at(c, i) = 1;
            }
            s.at(0, i) = u;
            t.at(0, i) = v;
        }
    return b;
}

template <typename T> ref::Vec3<T> var3(const BasicBatch<T>& b, const char* name, size_t i) {
    const auto* v = b.find(name);
    if (!v || v->components != 3) {
        ADD_FAILURE() << "no triple " << name << " in the batch";
        return {0, 0, 0};
    }
    return {v->at(0, i), v->at(1, i), v->at(2, i)};
}

} // namespace sljit::interp::testing
