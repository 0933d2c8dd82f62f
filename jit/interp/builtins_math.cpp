// Scalar math built-ins (trigonometry, powers, rounding, min/max/clamp/mix, steps), with
// SPEC.md's edge cases from runtime/ref/math.h.
#include "jit/interp/builtins.h"

#include "runtime/ref/explog.h"
#include "runtime/ref/inverse_trig.h"
#include "runtime/ref/math.h"
#include "runtime/ref/trig.h"

#include <cmath>
#include <numbers>
#include <type_traits>

namespace sljit::interp {

namespace {

template <typename T, typename F> void unary(BuiltinTable<T>& t, const char* name, F f) {
    t[name] = per_lane_f<T>([f](CallCtx<T>& c, uint32_t i) { return T(f(c.f(0, i))); });
}
template <typename T, typename F> void binary(BuiltinTable<T>& t, const char* name, F f) {
    t[name] = per_lane_f<T>([f](CallCtx<T>& c, uint32_t i) { return T(f(c.f(0, i), c.f(1, i))); });
}

// min/max over any number of arguments, componentwise, in argument order; the comparison
// is the IR's fmin/fmax (b < a ? b : a).
template <typename T> BuiltinFn<T> fold_minmax(bool is_min) {
    return [is_min](CallCtx<T>& c) {
        const int nc = c.result->comps();
        for (int k = 0; k < nc; ++k)
            for (uint32_t i = 0; i < c.width(); ++i) {
                T a = c.arg(0).get(k, i);
                for (size_t j = 1; j < c.args.size(); ++j) {
                    T b = c.arg(j).get(k, i);
                    a = is_min ? (b < a ? b : a) : (b > a ? b : a);
                }
                c.result->at(k, i) = a;
            }
    };
}

} // namespace

template <typename T> void add_math_builtins(BuiltinTable<T>& t) {
    constexpr T kPi = std::numbers::pi_v<T>;
    unary(t, "radians.f.f", [kPi](T x) { return x * (kPi / T(180)); });
    unary(t, "degrees.f.f", [kPi](T x) { return x * (T(180) / kPi); });
    // Float runs sljit's own sin, cos, tan (runtime/ref/trig.h) and exp (explog.h), which the JIT reproduces
    // bit for bit; double keeps the library's, the accuracy reference.
    if constexpr (std::is_same_v<T, float>) {
        unary(t, "sin.f.f", [](T x) { return ref::sin_f(x); });
        unary(t, "cos.f.f", [](T x) { return ref::cos_f(x); });
        unary(t, "tan.f.f", [](T x) { return ref::tan_f(x); });
        unary(t, "exp.f.f", [](T x) { return ref::exp_f(x); }); // log is ref::safe_log's
    } else {
        unary(t, "sin.f.f", [](T x) { return std::sin(x); });
        unary(t, "cos.f.f", [](T x) { return std::cos(x); });
        unary(t, "tan.f.f", [](T x) { return std::tan(x); });
        unary(t, "exp.f.f", [](T x) { return std::exp(x); });
    }
    unary(t, "asin.f.f", [](T x) { return ref::safe_asin(x); });
    unary(t, "acos.f.f", [](T x) { return ref::safe_acos(x); });
    if constexpr (std::is_same_v<T, float>) unary(t, "atan.f.f", [](T x) { return ref::atan_f(x); }); // inverse_trig.h
    else unary(t, "atan.f.f", [](T x) { return std::atan(x); });
    binary(t, "atan.f.ff", [](T y, T x) { return ref::safe_atan2(y, x); });
    binary(t, "pow.f.ff", [](T x, T y) { return ref::safe_pow(x, y); });
    unary(t, "sqrt.f.f", [](T x) { return ref::safe_sqrt(x); });
    unary(t, "inversesqrt.f.f", [](T x) { return ref::safe_inversesqrt(x); });
    unary(t, "log.f.f", [](T x) { return ref::safe_log(x); });
    binary(t, "log.f.ff", [](T x, T b) { return ref::safe_log(x, b); });
    binary(t, "mod.f.ff", [](T a, T b) { return ref::safe_mod(a, b); });
    unary(t, "abs.f.f", [](T x) { return std::fabs(x); });
    unary(t, "sign.f.f", [](T x) { return ref::sign(x); });
    unary(t, "floor.f.f", [](T x) { return std::floor(x); });
    unary(t, "ceil.f.f", [](T x) { return std::ceil(x); });
    unary(t, "round.f.f", [](T x) { return ref::round_half_away(x); });
    binary(t, "step.f.ff", [](T e, T x) { return ref::step(e, x); });
    t["smoothstep.f.fff"] = per_lane_f<T>(
        [](CallCtx<T>& c, uint32_t i) { return ref::smoothstep(c.f(0, i), c.f(1, i), c.f(2, i)); });
    t["clamp.f.fff"] = per_lane_f<T>(
        [](CallCtx<T>& c, uint32_t i) { return ref::clamp(c.f(0, i), c.f(1, i), c.f(2, i)); });
    t["mix.f.fff"] = per_lane_f<T>(
        [](CallCtx<T>& c, uint32_t i) { return ref::mix(c.f(0, i), c.f(1, i), c.f(2, i)); });
    for (const char* k : {"p", "v", "n", "c"}) {
        std::string x = k;
        t["clamp." + x + "." + x + x + x] = per_lane_v<T>(
            [](CallCtx<T>& c, uint32_t i) { return ref::clamp(c.v(0, i), c.v(1, i), c.v(2, i)); });
        t["mix." + x + "." + x + x + "f"] = per_lane_v<T>(
            [](CallCtx<T>& c, uint32_t i) { return ref::mix(c.v(0, i), c.v(1, i), c.f(2, i)); });
        t["min." + x + "." + x + x + "_"] = fold_minmax<T>(true);
        t["max." + x + "." + x + x + "_"] = fold_minmax<T>(false);
    }
    t["mix.c.ccc"] = per_lane_v<T>(
        [](CallCtx<T>& c, uint32_t i) { return ref::mix(c.v(0, i), c.v(1, i), c.v(2, i)); });
    t["min.f.ff_"] = fold_minmax<T>(true);
    t["max.f.ff_"] = fold_minmax<T>(false);
}

template void add_math_builtins<float>(BuiltinTable<float>&);
template void add_math_builtins<double>(BuiltinTable<double>&);

} // namespace sljit::interp
