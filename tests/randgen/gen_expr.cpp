// Random expressions: operators, casts, components, array elements and conditions, each
// with a magnitude bound that tame() enforces so float and double stay comparable.
#include "tests/randgen/gen_impl.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sljit::randgen {

const char* ty_name(Ty t) {
    switch (t) {
    case Ty::Float: return "float";
    case Ty::Point: return "point";
    case Ty::Vector: return "vector";
    case Ty::Normal: return "normal";
    case Ty::Color: return "color";
    case Ty::Matrix: return "matrix";
    case Ty::String: return "string";
    case Ty::Bool: return "void";
    }
    return "float";
}

namespace {

Expr op2(const Expr& a, const char* op, const Expr& b, Ty ty, double bound) {
    return {"(" + a.text + " " + op + " " + b.text + ")", ty, a.varying || b.varying, bound};
}

bool same_group(Ty a, Ty b) {
    return a == b || (is_point_like(a) && is_point_like(b));
}

} // namespace

std::string Generator::number(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", x);
    std::string s = buf;
    return x < 0 ? "(" + s + ")" : s;
}

Expr Generator::constant_float(double lo, double hi) {
    double x = std::round(rng_.uniform(lo, hi) * 100) / 100;
    return {number(x), Ty::Float, false, std::abs(x)};
}

Expr Generator::constant_triple(Ty ty, double lo, double hi) {
    Expr a = constant_float(lo, hi), b = constant_float(lo, hi), c = constant_float(lo, hi);
    return {std::string(ty_name(ty)) + " (" + a.text + ", " + b.text + ", " + c.text + ")", ty,
            false, std::max({a.bound, b.bound, c.bound})};
}

// The squashes have slope 1 at 0: a steeper one would amplify rounding residue (a spline
// at its end knot is that knot plus a few ulps) by its slope each time a loop feeds it back.
// Long operands are clamped, not squashed, so that the text does not repeat them.
Expr Generator::tame(Expr e, double limit) {
    if (e.bound <= limit) return e;
    std::string L = number(limit), nL = number(-limit);
    bool long_text = e.text.size() > 120;
    if (e.ty == Ty::Float) {
        switch (long_text ? 0 : rng_.below(4)) {
        case 0: return {"clamp(" + e.text + ", " + nL + ", " + L + ")", e.ty, e.varying, limit};
        case 1: // smooth: no kink for the two precisions to land on either side of
            return {"(" + e.text + " / (1 + abs(" + e.text + ") / " + L + "))", e.ty, e.varying, limit};
        case 2: return {"(" + L + " * sin(" + e.text + " / " + L + "))", e.ty, e.varying, limit};
        default:
            return {"min(max(" + e.text + ", " + nL + "), " + L + ")", e.ty, e.varying, limit};
        }
    }
    if (is_triple(e.ty)) {
        std::string t = ty_name(e.ty);
        if (long_text || rng_.chance(0.5))
            return {"clamp(" + e.text + ", " + t + " (" + nL + "), " + t + " (" + L + "))", e.ty,
                    e.varying, limit};
        // x / (1 + x² / L²) per component: at most L / 2 in magnitude, smooth everywhere.
        return {"(" + e.text + " / (1 + " + e.text + " * " + e.text + " / " + number(limit * limit) + "))",
                e.ty, e.varying, limit};
    }
    return e; // matrices are kept small where they are built (gen_matrix)
}

Expr Generator::in_range(int depth, bool uniform, double lo, double hi) {
    Expr e = gen_float(depth, uniform);
    std::string a = number(lo), b = number(hi), w = number(hi - lo);
    std::string text;
    switch (rng_.below(3)) {
    case 0: text = "clamp(" + e.text + ", " + a + ", " + b + ")"; break;
    case 1: text = "(" + a + " + " + w + " * (0.5 + 0.5 * sin(" + e.text + ")))"; break;
    default:
        text = "mix(" + a + ", " + b + ", smoothstep(" + number(-e.bound - 0.01) + ", " +
               number(e.bound + 0.01) + ", " + e.text + "))";
        break;
    }
    return {text, Ty::Float, e.varying, std::max(std::abs(lo), std::abs(hi))};
}

Expr Generator::triple_in_range(Ty ty, int depth, bool uniform, double lo, double hi) {
    Expr e = gen_triple(ty, depth, uniform);
    std::string t = ty_name(ty);
    return {"clamp(" + e.text + ", " + t + " (" + number(lo) + "), " + t + " (" + number(hi) +
                "))",
            ty, e.varying, std::max(std::abs(lo), std::abs(hi))};
}

// An array index: a loop counter or a float variable pushed around (so it may fall outside
// the array: the IR truncates and clamps), or a constant inside the bounds (the checker
// rejects a constant outside them).
Expr Generator::index_expr(int length, bool uniform) {
    auto counters = visible([&](const Var& v) {
        return v.ty == Ty::Float && !v.length && !v.writable && !v.is_global &&
               (v.varying ? !uniform : true) && v.name[0] == 'i';
    });
    switch (rng_.below(3)) {
    case 0:
        if (!counters.empty()) {
            const Var* c = rng_.pick(counters);
            int shift = rng_.between(-1, 2);
            std::string text = shift == 0 ? c->name
                                          : "(" + c->name + " + " + number(shift) + ")";
            return {text, Ty::Float, c->varying, c->bound + 2};
        }
        [[fallthrough]];
    case 1: {
        Expr e = gen_float(1, uniform);
        // Roughly 0 .. length + 1, so the top element and the clamp are both reached.
        std::string text = "(" + number((length + 1) / 2.0) + " + " + number((length + 1) / 2.0) +
                           " * " + e.text + " / (1 + abs(" + e.text + ")))";
        return {text, Ty::Float, e.varying, double(length + 1)};
    }
    default: return {number(double(rng_.between(0, length - 1))), Ty::Float, false, double(length)};
    }
}

Expr Generator::leaf(Ty ty, bool uniform) {
    if (ty == Ty::String) return gen_string(true);
    auto vars = visible([&](const Var& v) {
        return same_group(v.ty, ty) && (!uniform || !v.varying);
    });
    if (!vars.empty() && rng_.chance(0.8)) {
        const Var* v = rng_.pick(vars);
        if (v->length == 0) return {v->name, v->ty, v->varying, v->bound};
        Expr i = index_expr(v->length, uniform);
        return {v->name + "[" + i.text + "]", v->ty, v->varying || i.varying, v->bound};
    }
    if (ty == Ty::Float) return constant_float(-4, 4);
    if (ty == Ty::Matrix) return gen_matrix(0, uniform);
    return constant_triple(ty, -2, 2);
}

Expr Generator::gen(Ty ty, int depth, bool uniform) {
    switch (ty) {
    case Ty::Float: return gen_float(depth, uniform);
    case Ty::Matrix: return gen_matrix(depth, uniform);
    case Ty::String: return gen_string(true);
    case Ty::Bool: return gen_cond(depth, uniform);
    default: return gen_triple(ty, depth, uniform);
    }
}

Expr Generator::gen_float(int depth, bool uniform) {
    if (depth <= 0) return leaf(Ty::Float, uniform);
    Expr e;
    Ty P = rng_.pick({Ty::Point, Ty::Vector, Ty::Normal});
    switch (rng_.weighted({10, 8, 6, 4, 3, 3, 3, 10, 5, 3, 2, 2})) {
    case 0: e = leaf(Ty::Float, uniform); break;
    case 1: {
        Expr a = gen_float(depth - 1, uniform), b = gen_float(depth - 1, uniform);
        e = op2(a, rng_.chance(0.5) ? "+" : "-", b, Ty::Float, a.bound + b.bound);
        break;
    }
    case 2: {
        Expr a = gen_float(depth - 1, uniform), b = gen_float(depth - 1, uniform);
        e = op2(a, "*", b, Ty::Float, a.bound * b.bound);
        break;
    }
    case 3: {
        Expr a = gen_float(depth - 1, uniform), b = gen_float(depth - 1, uniform);
        switch (rng_.below(4)) {
        case 0: { // a positive denominator at least 1
            Expr d{"(1 + " + b.text + " * " + b.text + ")", Ty::Float, b.varying, 0};
            e = op2(a, "/", d, Ty::Float, a.bound);
            break;
        }
        case 1: { // SL defines x / 0 = 0
            Expr z{"(" + b.text + " - " + b.text + ")", Ty::Float, b.varying, 0};
            e = op2(a, "/", z, Ty::Float, a.bound);
            break;
        }
        default: {
            double k = rng_.pick({0.5, 2.0, 3.0, -4.0, 0.25});
            e = op2(a, "/", Expr{number(k), Ty::Float, false, k}, Ty::Float, a.bound / std::abs(k));
            break;
        }
        }
        break;
    }
    case 4: {
        Expr a = gen_float(depth - 1, uniform);
        e = {"-" + a.text, Ty::Float, a.varying, a.bound};
        if (a.text[0] == '-') e.text = "-(" + a.text + ")";
        break;
    }
    case 5: {
        Expr a = gen_triple(P, depth - 1, uniform), b = gen_triple(P, depth - 1, uniform);
        e = op2(a, ".", b, Ty::Float, 3 * a.bound * b.bound);
        break;
    }
    case 6: {
        Expr c = gen_cond(depth - 1, uniform);
        Expr a = gen_float(depth - 1, uniform), b = gen_float(depth - 1, uniform);
        e = {"(" + c.text + " ? " + a.text + " : " + b.text + ")", Ty::Float,
             c.varying || a.varying || b.varying, std::max(a.bound, b.bound)};
        break;
    }
    case 7: e = call_float(depth, uniform); break;
    case 8: { // components: xcomp/ycomp/zcomp, comp of a color (index may vary), of a matrix
        switch (rng_.below(3)) {
        case 0: {
            Expr a = gen_triple(P, depth - 1, uniform);
            e = {std::string(rng_.pick({"xcomp(", "ycomp(", "zcomp("})) + a.text + ")", Ty::Float,
                 a.varying, a.bound};
            break;
        }
        case 1: {
            Expr a = gen_triple(Ty::Color, depth - 1, uniform);
            Expr i = rng_.chance(0.5) ? Expr{number(double(rng_.between(0, 2))), Ty::Float, false, 2}
                                      : index_expr(3, uniform);
            e = {"comp(" + a.text + ", " + i.text + ")", Ty::Float, a.varying || i.varying, a.bound};
            break;
        }
        default: {
            Expr m = gen_matrix(depth - 1, uniform);
            e = {"comp(" + m.text + ", " + std::to_string(rng_.between(0, 3)) + ", " +
                     std::to_string(rng_.between(0, 3)) + ")",
                 Ty::Float, m.varying, m.bound};
            break;
        }
        }
        break;
    }
    case 9: { // a relation used as a number, spelled so RI Spec SL accepts it
        Expr c = gen_cond(depth - 1, uniform);
        e = {"(" + c.text + " ? 1 : 0)", Ty::Float, c.varying, 1};
        break;
    }
    case 10: e = call_user(Ty::Float, depth, uniform); break;
    default: { // a call through a user function's result, or a float from a string
        Expr s = gen_string(true);
        e = {"match(\"^" + std::string(rng_.pick({"w", "o", "c", "sh"})) + "\", " + s.text + ")",
             Ty::Float, false, 1};
        break;
    }
    }
    return tame(e, kExprBound);
}

Expr Generator::gen_triple(Ty ty, int depth, bool uniform) {
    if (depth <= 0) return leaf(ty, uniform);
    bool color = ty == Ty::Color;
    Expr e;
    switch (rng_.weighted({10, 8, 6, 3, 3, color ? 0 : 4, 3, 10, 6, 3, 2})) {
    case 0: e = leaf(ty, uniform); break;
    case 1: {
        Expr a = gen_triple(ty, depth - 1, uniform);
        Expr b = rng_.chance(0.3) ? gen_float(depth - 1, uniform) : gen_triple(ty, depth - 1, uniform);
        e = op2(a, rng_.chance(0.5) ? "+" : "-", b, ty, a.bound + b.bound);
        break;
    }
    case 2: {
        Expr a = gen_triple(ty, depth - 1, uniform);
        Expr b = rng_.chance(0.5) ? gen_float(depth - 1, uniform) : gen_triple(ty, depth - 1, uniform);
        e = rng_.chance(0.5) ? op2(a, "*", b, ty, a.bound * b.bound)
                             : op2(b, "*", a, ty, a.bound * b.bound);
        break;
    }
    case 3: {
        Expr a = gen_triple(ty, depth - 1, uniform);
        Expr b = rng_.chance(0.5) ? gen_float(depth - 1, uniform) : gen_triple(ty, depth - 1, uniform);
        Expr d{"(1 + " + b.text + " * " + b.text + ")", b.ty, b.varying, 0};
        e = op2(a, "/", d, ty, a.bound);
        break;
    }
    case 4: {
        Expr a = gen_triple(ty, depth - 1, uniform);
        e = {"-" + a.text, ty, a.varying, a.bound};
        if (a.text[0] == '-') e.text = "-(" + a.text + ")";
        break;
    }
    case 5: {
        Expr a = gen_triple(ty, depth - 1, uniform), b = gen_triple(ty, depth - 1, uniform);
        e = op2(a, "^", b, ty, 2 * a.bound * b.bound);
        break;
    }
    case 6: {
        Expr c = gen_cond(depth - 1, uniform);
        Expr a = gen_triple(ty, depth - 1, uniform), b = gen_triple(ty, depth - 1, uniform);
        e = {"(" + c.text + " ? " + a.text + " : " + b.text + ")", ty,
             c.varying || a.varying || b.varying, std::max(a.bound, b.bound)};
        break;
    }
    case 7: e = call_triple(ty, depth, uniform); break;
    case 8: { // a cast of three floats, maybe from a named space
        Expr x = gen_float(depth - 1, uniform), y = gen_float(depth - 1, uniform),
             z = gen_float(depth - 1, uniform);
        double b = std::max({x.bound, y.bound, z.bound});
        if (color) {
            if (rng_.chance(0.5)) return call_color_space(depth, uniform);
            e = {"color (" + x.text + ", " + y.text + ", " + z.text + ")", ty,
                 x.varying || y.varying || z.varying, b};
            break;
        }
        std::string space;
        double grow = 1, shift = 0;
        if (rng_.chance(0.5)) {
            space = "\"" + std::string(rng_.pick({"object", "world", "shader", "camera", "current"})) + "\" ";
            grow = ty == Ty::Normal ? 8 : 5; // see kSpaceGrowth in differential.cpp
            shift = ty == Ty::Point ? 3 : 0;
        }
        e = {std::string(ty_name(ty)) + " " + space + "(" + x.text + ", " + y.text + ", " + z.text +
                 ")",
             ty, x.varying || y.varying || z.varying, b * grow + shift};
        break;
    }
    case 9: { // a float promoted by a cast
        Expr x = gen_float(depth - 1, uniform);
        e = {std::string(ty_name(ty)) + " (" + x.text + ")", ty, x.varying, x.bound};
        break;
    }
    default: e = call_user(ty, depth, uniform); break;
    }
    return tame(e, kExprBound);
}

// Matrices stay affine (last column 0, 0, 0, 1) so transform() never divides by a w near 0,
// and small: a product that would grow past kVarBound is replaced by a fresh literal.
Expr Generator::gen_matrix(int depth, bool uniform) {
    auto literal = [&]() {
        std::string t = "matrix (";
        double b = 0;
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c) {
                double x = c == 3 ? (r == 3 ? 1 : 0) : std::round(rng_.uniform(-1, 1) * 10) / 10;
                if (r == c && c < 3 && rng_.chance(0.7)) x = rng_.pick({1.0, 0.5, 2.0});
                b = std::max(b, std::abs(x));
                t += number(x) + (r == 3 && c == 3 ? ")" : ", ");
            }
        return Expr{t, Ty::Matrix, false, b};
    };
    if (depth <= 0) {
        auto vars = visible([&](const Var& v) {
            return v.ty == Ty::Matrix && !v.length && (!uniform || !v.varying);
        });
        if (!vars.empty() && rng_.chance(0.7)) {
            const Var* v = rng_.pick(vars);
            return {v->name, Ty::Matrix, v->varying, v->bound};
        }
        if (rng_.chance(0.3)) {
            std::string space = rng_.pick({"object", "world", "shader", "camera"});
            return {"matrix \"" + space + "\" 1", Ty::Matrix, false, 3};
        }
        return literal();
    }
    Expr m = gen_matrix(depth - 1, uniform);
    Expr e;
    switch (rng_.below(5)) {
    case 0: {
        Expr v = tame(gen_triple(Ty::Vector, depth - 1, uniform), 2);
        e = {"translate(" + m.text + ", " + v.text + ")", Ty::Matrix, m.varying || v.varying,
             m.bound * (1 + 3 * v.bound)};
        break;
    }
    case 1: {
        Expr a = gen_float(depth - 1, uniform);
        Expr axis = constant_triple(Ty::Vector, 0.2, 1);
        e = {"rotate(" + m.text + ", " + a.text + ", " + axis.text + ")", Ty::Matrix,
             m.varying || a.varying, 3 * m.bound};
        break;
    }
    case 2: {
        Expr s = triple_in_range(Ty::Point, depth - 1, uniform, 0.5, 1.5);
        e = {"scale(" + m.text + ", " + s.text + ")", Ty::Matrix, m.varying || s.varying,
             1.5 * m.bound};
        break;
    }
    case 3: {
        Expr b = gen_matrix(depth - 1, uniform);
        e = op2(m, "*", b, Ty::Matrix, 4 * m.bound * b.bound);
        break;
    }
    default: { // the inverse of a scale-and-translate: determinant at least 1/8
        Expr s = triple_in_range(Ty::Point, depth - 1, uniform, 0.5, 2);
        Expr v = constant_triple(Ty::Vector, -1, 1);
        e = {"(1 / scale(translate(matrix 1, " + v.text + "), " + s.text + "))", Ty::Matrix,
             s.varying, 2 * (1 + 3 * v.bound)};
        break;
    }
    }
    if (e.bound > kVarBound) return literal();
    return e;
}

Expr Generator::gen_string(bool allow_vars) {
    auto vars = visible([&](const Var& v) { return v.ty == Ty::String && !v.length; });
    if (allow_vars && !vars.empty() && rng_.chance(0.6))
        return {rng_.pick(vars)->name, Ty::String, false, 0};
    std::string space = rng_.pick({"object", "world", "shader", "camera", "current"});
    switch (rng_.below(4)) {
    case 0: return {"concat(\"" + space.substr(0, 2) + "\", \"" + space.substr(2) + "\")",
                    Ty::String, false, 0};
    case 1: return {"format(\"%s\", \"" + space + "\")", Ty::String, false, 0};
    default: return {"\"" + space + "\"", Ty::String, false, 0};
    }
}

Expr Generator::gen_cond(int depth, bool uniform) {
    int d = std::max(depth - 1, 0);
    switch (rng_.weighted({12, 3, 2, 3, 3, 2})) {
    case 0: {
        Expr a = gen_float(d, uniform), b = gen_float(d, uniform);
        if (rng_.chance(0.15)) {
            // Equality only where both precisions are exact: a counter against an integer.
            // Of computed values it is a rounding coincidence (length(normalize(N)) == 1
            // holds in float and not in double).
            auto counters = visible([&](const Var& v) {
                return v.name[0] == 'i' && !v.writable && !v.is_global && (!uniform || !v.varying);
            });
            if (!counters.empty()) {
                const Var* c = rng_.pick(counters);
                return {"(" + c->name + (rng_.chance(0.5) ? " == " : " != ") +
                            std::to_string(rng_.between(0, 4)) + ")",
                        Ty::Bool, c->varying, 1};
            }
        }
        return op2(a, rng_.pick({"<", "<=", ">", ">="}), b, Ty::Bool, 1);
    }
    case 1: { // triples compared as they are, not as computed (see above)
        Ty t = rng_.pick({Ty::Point, Ty::Color});
        Expr a = gen_triple(t, 0, uniform), b = gen_triple(t, 0, uniform);
        return op2(a, rng_.chance(0.5) ? "==" : "!=", b, Ty::Bool, 1);
    }
    case 2: {
        Expr a = gen_string(true), b = gen_string(true);
        return op2(a, rng_.chance(0.5) ? "==" : "!=", b, Ty::Bool, 1);
    }
    case 3: {
        Expr a = gen_cond(d, uniform);
        return {"!" + a.text, Ty::Bool, a.varying, 1};
    }
    default: {
        Expr a = gen_cond(d, uniform), b = gen_cond(d, uniform);
        return op2(a, rng_.chance(0.5) ? "&&" : "||", b, Ty::Bool, 1);
    }
    }
}

} // namespace sljit::randgen
