// The table of built-ins, assembled once per precision from the family files.
#include "jit/interp/builtins.h"

namespace sljit::interp {

template <typename T> const BuiltinTable<T>& builtin_table() {
    static const BuiltinTable<T> table = [] {
        BuiltinTable<T> t;
        add_math_builtins(t);
        add_geometry_builtins(t);
        add_noise_builtins(t);
        add_spline_builtins(t);
        add_transform_builtins(t);
        add_color_builtins(t);
        add_string_builtins(t);
        add_light_builtins(t);
        add_message_builtins(t);
        add_renderer_builtins(t);
        add_texture_builtins(t);
        return t;
    }();
    return table;
}

template const BuiltinTable<float>& builtin_table<float>();
template const BuiltinTable<double>& builtin_table<double>();

} // namespace sljit::interp
