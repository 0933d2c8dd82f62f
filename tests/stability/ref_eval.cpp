// The stability table's callees mapped to runtime/ref (see ref_eval.h). Only the callees the
// table uses are here; an unknown one is an error, so a new case cannot pass unchecked.
#include "tests/stability/ref_eval.h"

#include <cstring>
#include <functional>
#include <map>
#include <span>

#include "runtime/ref/filterstep.h"
#include "runtime/ref/math.h"
#include "runtime/ref/noise.h"
#include "runtime/ref/spline.h"
#include "runtime/ref/transform.h"

namespace sljit::stability {
namespace {

using ref::Mat4;
using ref::Vec3;

// Reads the flattened numeric arguments in order.
template <typename T> struct ArgReader {
    const std::vector<float>& values;
    size_t at = 0;
    bool overrun = false;

    T f() {
        if (at >= values.size()) {
            overrun = true;
            return T(0);
        }
        return T(values[at++]);
    }
    Vec3<T> v() {
        T x = f(), y = f(), z = f();
        return {x, y, z};
    }
    Mat4<T> m() {
        Mat4<T> r;
        for (auto& row : r.m)
            for (T& e : row)
                e = f();
        return r;
    }
    std::vector<T> rest() {
        std::vector<T> out;
        while (at < values.size())
            out.push_back(f());
        return out;
    }
    std::vector<Vec3<T>> rest_vec() {
        std::vector<Vec3<T>> out;
        while (at + 3 <= values.size())
            out.push_back(v());
        return out;
    }
};

template <typename T> std::vector<T> one(T x) {
    return {x};
}
template <typename T> std::vector<T> three(const Vec3<T>& v) {
    return {v.x, v.y, v.z};
}
template <typename T> std::vector<T> sixteen(const Mat4<T>& m) {
    std::vector<T> out;
    for (const auto& row : m.m)
        for (T e : row)
            out.push_back(e);
    return out;
}

ref::SplineBasis basis_of(const StabilityCase& c) {
    if (c.strings.empty()) return ref::kDefaultSplineBasis;
    return ref::find_spline_basis(c.strings[0]).value_or(ref::kDefaultSplineBasis);
}

// filterstep's optional "filter" and "width" pairs.
void filter_options(const StabilityCase& c, ref::StepFilter& filter, float& width) {
    for (const NamedArg& p : c.params) {
        if (std::strcmp(p.name, "width") == 0) width = p.number;
        if (std::strcmp(p.name, "filter") == 0 && p.text)
            filter = ref::find_step_filter(p.text).value_or(ref::kDefaultStepFilter);
    }
}

// shadeops/prelude.sl's specularbrdf, step by step: H = normalize(L + V);
// pow(max(0, N·H), 1 / roughness), with SL's x / 0 = 0 and max as the IR's fmax.
template <typename T> T specularbrdf(const Vec3<T>& l, const Vec3<T>& n, const Vec3<T>& v, T r) {
    Vec3<T> h = ref::normalize(l + v);
    T nh = ref::dot(n, h);
    T base = nh < T(0) ? T(0) : nh;
    return ref::safe_pow(base, ref::safe_div(T(1), r));
}

template <typename T>
using Evaluator = std::function<std::vector<T>(ArgReader<T>&, const StabilityCase&)>;

template <typename T> const std::map<std::string, Evaluator<T>>& evaluators() {
    using R = ArgReader<T>;
    using C = const StabilityCase&;
    static const std::map<std::string, Evaluator<T>> table = {
        {"noise.f.f", [](R& a, C) { return one(ref::noise(a.f())); }},
        {"noise.f.ff",
         [](R& a, C) {
             T x = a.f();
             return one(ref::noise(x, a.f()));
         }},
        {"noise.f.p", [](R& a, C) { return one(ref::noise(a.v())); }},
        {"noise.f.pf",
         [](R& a, C) {
             auto p = a.v();
             return one(ref::noise(p, a.f()));
         }},
        {"noise.c.p", [](R& a, C) { return three(ref::noise_vec3(a.v())); }},
        {"noise.v.pf",
         [](R& a, C) {
             auto p = a.v();
             return three(ref::noise_vec3(p, a.f()));
         }},
        {"pnoise.f.ff",
         [](R& a, C) {
             T x = a.f();
             return one(ref::pnoise(x, a.f()));
         }},
        {"pnoise.f.pp",
         [](R& a, C) {
             auto p = a.v();
             return one(ref::pnoise(p, a.v()));
         }},
        {"cellnoise.f.f", [](R& a, C) { return one(ref::cellnoise(a.f())); }},
        {"cellnoise.f.ff",
         [](R& a, C) {
             T x = a.f();
             return one(ref::cellnoise(x, a.f()));
         }},
        {"cellnoise.c.p", [](R& a, C) { return three(ref::cellnoise_vec3(a.v())); }},
        {"normalize.v.v", [](R& a, C) { return three(ref::normalize(a.v())); }},
        {"normalize.n.n", [](R& a, C) { return three(ref::normalize(a.v())); }},
        {"normalize.p.p", [](R& a, C) { return three(ref::normalize(a.v())); }},
        {"inversesqrt.f.f", [](R& a, C) { return one(ref::safe_inversesqrt(a.f())); }},
        {"sqrt.f.f", [](R& a, C) { return one(ref::safe_sqrt(a.f())); }},
        {"log.f.f", [](R& a, C) { return one(ref::safe_log(a.f())); }},
        {"log.f.ff",
         [](R& a, C) {
             T x = a.f();
             return one(ref::safe_log(x, a.f()));
         }},
        {"pow.f.ff",
         [](R& a, C) {
             T x = a.f();
             return one(ref::safe_pow(x, a.f()));
         }},
        {"acos.f.f", [](R& a, C) { return one(ref::safe_acos(a.f())); }},
        {"asin.f.f", [](R& a, C) { return one(ref::safe_asin(a.f())); }},
        {"atan.f.ff",
         [](R& a, C) {
             T y = a.f();
             return one(ref::safe_atan2(y, a.f()));
         }},
        {"ir.fdiv.f.ff",
         [](R& a, C) {
             T x = a.f();
             return one(ref::safe_div(x, a.f()));
         }},
        {"ir.fdiv.v.vv",
         [](R& a, C) {
             Vec3<T> x = a.v(), y = a.v();
             return three(Vec3<T>{ref::safe_div(x.x, y.x), ref::safe_div(x.y, y.y),
                                  ref::safe_div(x.z, y.z)});
         }},
        {"mod.f.ff",
         [](R& a, C) {
             T x = a.f();
             return one(ref::safe_mod(x, a.f()));
         }},
        {"clamp.f.fff",
         [](R& a, C) {
             T x = a.f(), lo = a.f();
             return one(ref::clamp(x, lo, a.f()));
         }},
        {"smoothstep.f.fff",
         [](R& a, C) {
             T e0 = a.f(), e1 = a.f();
             return one(ref::smoothstep(e0, e1, a.f()));
         }},
        {"spline.f.fffff_",
         [](R& a, C c) {
             T v = a.f();
             auto k = a.rest();
             return one(ref::spline<T>(basis_of(c), v, std::span<const T>(k)));
         }},
        {"spline.f.sfffff_",
         [](R& a, C c) {
             T v = a.f();
             auto k = a.rest();
             return one(ref::spline<T>(basis_of(c), v, std::span<const T>(k)));
         }},
        {"spline.c.fcccc_",
         [](R& a, C c) {
             T v = a.f();
             auto k = a.rest_vec();
             return three(ref::spline<T>(basis_of(c), v, std::span<const Vec3<T>>(k)));
         }},
        {"filterstep.f.fff_p",
         [](R& a, C c) {
             T e = a.f(), s1 = a.f(), s2 = a.f();
             ref::StepFilter filter = ref::kDefaultStepFilter;
             float width = 1;
             filter_options(c, filter, width);
             return one(ref::filterstep_interval(e, s1, s2, filter, T(width)));
         }},
        {"ptlined.f.ppp",
         [](R& a, C) {
             auto p0 = a.v(), p1 = a.v();
             return one(ref::ptlined(p0, p1, a.v()));
         }},
        {"rotate.p.pfpp",
         [](R& a, C) {
             auto q = a.v();
             T angle = a.f();
             auto p0 = a.v();
             return three(ref::rotate(q, angle, p0, a.v()));
         }},
        {"inverse.m.m", [](R& a, C) { return sixteen(ref::inverse(a.m())); }},
        {"transform.p.mp",
         [](R& a, C) {
             auto m = a.m();
             return three(ref::transform_point(m, a.v()));
         }},
        {"vtransform.v.mv",
         [](R& a, C) {
             auto m = a.m();
             return three(ref::transform_vector(m, a.v()));
         }},
        {"determinant.f.m", [](R& a, C) { return one(ref::determinant(a.m())); }},
        {"ntransform.n.mn",
         [](R& a, C) {
             auto m = a.m();
             return three(ref::transform_normal(m, a.v()));
         }},
        {"specularbrdf.c.vnvf",
         [](R& a, C) {
             auto l = a.v(), n = a.v(), v = a.v();
             T s = specularbrdf(l, n, v, a.f());
             return three(Vec3<T>{s, s, s});
         }},
    };
    return table;
}

} // namespace

template <typename T>
std::optional<std::vector<T>> eval_ref(const StabilityCase& c, const std::vector<float>& args,
                                       std::string& error) {
    const auto& table = evaluators<T>();
    auto it = table.find(c.builtin);
    if (it == table.end()) {
        error = std::string("no runtime/ref evaluation for ") + c.builtin;
        return std::nullopt;
    }
    ArgReader<T> reader{args};
    std::vector<T> result = it->second(reader, c);
    if (reader.overrun || reader.at != args.size()) {
        error = std::string(c.name) + ": " + std::to_string(args.size()) +
                " numbers do not fit the signature of " + c.builtin;
        return std::nullopt;
    }
    return result;
}

template std::optional<std::vector<float>> eval_ref<float>(const StabilityCase&,
                                                           const std::vector<float>&, std::string&);
template std::optional<std::vector<double>>
eval_ref<double>(const StabilityCase&, const std::vector<float>&, std::string&);

} // namespace sljit::stability
