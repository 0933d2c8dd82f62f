// Type names, codes and the assignment rules of SL.
#include "frontend/check/types.h"

namespace sljit {

const char* base_type_name(BaseType b) {
    switch (b) {
    case BaseType::Error: return "<error>";
    case BaseType::Void: return "void";
    case BaseType::Bool: return "boolean";
    case BaseType::Float: return "float";
    case BaseType::Point: return "point";
    case BaseType::Vector: return "vector";
    case BaseType::Normal: return "normal";
    case BaseType::Color: return "color";
    case BaseType::String: return "string";
    case BaseType::Matrix: return "matrix";
    }
    return "<error>";
}

std::string type_name(Type t) {
    std::string s = base_type_name(t.base);
    if (t.array_length == 0) s += "[]";
    else if (t.array_length > 0) s += "[" + std::to_string(t.array_length) + "]";
    return s;
}

std::string type_code(Type t) {
    static const char kCodes[] = {'?', 'x', 'b', 'f', 'p', 'v', 'n', 'c', 's', 'm'};
    std::string s = t.is_array() ? "A" : "";
    s += kCodes[size_t(t.base)];
    return s;
}

bool is_assignable(Type to, Type from) {
    if (to.is_error() || from.is_error()) return true; // already diagnosed
    if (to.is_array() || from.is_array()) {
        if (to.base != from.base &&
            !(Type(to.base).is_point_like() && Type(from.base).is_point_like()))
            return false;
        return to.array_length == 0 || from.array_length == 0 ||
               to.array_length == from.array_length;
    }
    if (to == from) return true;
    // A relation is 1 or 0, and like a float fills a triple (Oi = (alpha > 0.5)).
    if (from.is_bool()) return to.is_float() || to.is_triple();
    if (from.is_float()) return to.is_triple() || to.is_matrix();
    return to.is_point_like() && from.is_point_like();
}

} // namespace sljit
