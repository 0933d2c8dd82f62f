// Space transforms: transform/vtransform/ntransform in every form and `matrix "space"`, with
// the named spaces of RunOptions::spaces (each a matrix from that space to "current").
#include "jit/interp/builtins.h"
#include "jit/interp/spaces.h"

#include "runtime/ref/transform.h"

namespace sljit::interp {

template <typename T>
ref::Mat4<T> space_to_current(const RunOptions& options, const std::string& space, std::vector<std::string>* warnings) {
    auto it = options.spaces.find(space);
    if (it != options.spaces.end()) {
        ref::Mat4<T> m;
        for (int k = 0; k < 16; ++k) m.m[k / 4][k % 4] = T(it->second[k]);
        return m;
    }
    if (space != "current" && space != "camera" && warnings)
        warnings->push_back("unknown coordinate system \"" + space + "\"");
    return ref::identity_matrix<T>();
}

template <typename T>
ref::Mat4<T> current_to_space(const RunOptions& options, const std::string& to, std::vector<std::string>* warnings) {
    return ref::inverse(space_to_current<T>(options, to, warnings));
}

template <typename T>
ref::Mat4<T> space_to_space(const RunOptions& options, const std::string& from, const std::string& to,
                            std::vector<std::string>* warnings) {
    // Both looked up first, in argument order, so warnings come in that order.
    ref::Mat4<T> from_current = space_to_current<T>(options, from, warnings);
    return ref::multiply(from_current, ref::inverse(space_to_current<T>(options, to, warnings)));
}

template ref::Mat4<float> space_to_current(const RunOptions&, const std::string&, std::vector<std::string>*);
template ref::Mat4<float> current_to_space(const RunOptions&, const std::string&, std::vector<std::string>*);
template ref::Mat4<float> space_to_space(const RunOptions&, const std::string&, const std::string&,
                                      std::vector<std::string>*);
template ref::Mat4<double> space_to_current(const RunOptions&, const std::string&, std::vector<std::string>*);
template ref::Mat4<double> current_to_space(const RunOptions&, const std::string&, std::vector<std::string>*);
template ref::Mat4<double> space_to_space(const RunOptions&, const std::string&, const std::string&,
                                      std::vector<std::string>*);

namespace {

// The named spaces' warnings go where the call's go.
template <typename T> ref::Mat4<T> to_current(const CallCtx<T>& c, const std::string& space) {
    return space_to_current<T>(*c.options, space, c.warnings);
}

enum class How { Point, Vector, Normal };

template <typename T> ref::Vec3<T> apply(How how, const ref::Mat4<T>& m, const ref::Vec3<T>& p) {
    switch (how) {
    case How::Point: return ref::transform_point(m, p);
    case How::Vector: return ref::transform_vector(m, p);
    default: return ref::transform_normal(m, p);
    }
}

// The four forms of one transform: (to, x), (from, to, x), (m, x), (from, m, x). Points are
// row vectors, so "from space then m" is M_from · m.
template <typename T> void add_forms(BuiltinTable<T>& t, const std::string& fn, char k, How how) {
    std::string r(1, k);
    t[fn + "." + r + ".s" + r] = [how](CallCtx<T>& c) {
        ref::Mat4<T> m = current_to_space<T>(*c.options, c.s(0), c.warnings);
        for (uint32_t i = 0; i < c.width(); ++i) c.result->set3(i, apply(how, m, c.v(1, i)));
    };
    t[fn + "." + r + ".ss" + r] = [how](CallCtx<T>& c) {
        ref::Mat4<T> m = space_to_space<T>(*c.options, c.s(0), c.s(1), c.warnings);
        for (uint32_t i = 0; i < c.width(); ++i) c.result->set3(i, apply(how, m, c.v(2, i)));
    };
    t[fn + "." + r + ".m" + r] = [how](CallCtx<T>& c) {
        for (uint32_t i = 0; i < c.width(); ++i) c.result->set3(i, apply(how, c.m(0, i), c.v(1, i)));
    };
    t[fn + "." + r + ".sm" + r] = [how](CallCtx<T>& c) {
        ref::Mat4<T> from = to_current(c, c.s(0));
        for (uint32_t i = 0; i < c.width(); ++i)
            c.result->set3(i, apply(how, ref::multiply(from, c.m(1, i)), c.v(2, i)));
    };
}

} // namespace

template <typename T> void add_transform_builtins(BuiltinTable<T>& t) {
    add_forms(t, "transform", 'p', How::Point);
    add_forms(t, "vtransform", 'v', How::Vector);
    add_forms(t, "ntransform", 'n', How::Normal);
    // matrix "space" m: m is given in that space; in current it is m · M_space.
    t["matrix_in_space.m.sm"] = [](CallCtx<T>& c) {
        ref::Mat4<T> s = to_current(c, c.s(0));
        for (uint32_t i = 0; i < c.width(); ++i) c.result->set_m44(i, ref::multiply(c.m(1, i), s));
    };
}

template void add_transform_builtins<float>(BuiltinTable<float>&);
template void add_transform_builtins<double>(BuiltinTable<double>&);

} // namespace sljit::interp
