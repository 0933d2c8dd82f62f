// Random statements: assignments in every operator form, component and element stores,
// if/else under uniform and varying conditions, bounded while and for loops, break and
// continue N, return, calls with output arguments, and stores that make values observable.
#include "tests/randgen/gen_impl.h"

#include <tuple>

namespace sljit::randgen {

void Generator::line(const std::string& text) {
    out_ += std::string(size_t(indent_) * 4, ' ') + text + "\n";
}

std::string Generator::fresh(const char* prefix) {
    return prefix + std::to_string(++next_name_);
}

// A uniform variable may only be stored where no more varying ifs surround the store than
// its declaration (the checker's rule, README "The language accepted").
bool Generator::may_store(const Var& v) const {
    if (!v.writable || v.is_global) return false;
    return v.varying || varying_if_depth_ <= v.if_depth;
}

const Var* Generator::store_target(Ty ty, bool varying_only) {
    auto vars = visible([&](const Var& v) {
        return v.ty == ty && v.length == 0 && may_store(v) && (!varying_only || v.varying);
    });
    return vars.empty() ? nullptr : rng_.pick(vars);
}

void Generator::block(int depth, int count) {
    if (rng_.chance(0.3) && statements_left_ > 1) { // a block-local variable
        bool uniform = rng_.chance(0.4);
        Ty ty = rng_.pick({Ty::Float, Ty::Float, Ty::Color, Ty::Point});
        Var v{fresh("b"), ty};
        v.varying = !uniform;
        v.if_depth = varying_if_depth_;
        Expr init = tame(gen(ty, options_.expr_depth - 1, uniform), kVarBound);
        line(std::string(uniform ? "uniform " : "") + ty_name(ty) + " " + v.name + " = " + init.text + ";");
        declare(v);
    }
    for (int i = 0; i < count && statements_left_ > 0; ++i) statement(depth);
}

void Generator::statement(int depth) {
    --statements_left_;
    bool nest = depth < options_.max_nesting && statements_left_ > 2;
    // The weights of illuminance and lightsource() are 0 without lights, so such programs
    // draw the same random numbers as before lights existed.
    bool lit = options_.lights && !in_illuminance_;
    switch (rng_.weighted({40, 6, nest ? 14 : 0, nest ? 10 : 0, 5, 6, in_function_ ? 0 : 8, nest ? 3 : 0,
                           lit && nest && !in_function_ ? 7 : 0, in_illuminance_ ? 4 : 0})) {
    case 0: assign_stmt(); break;
    case 1: component_stmt(); break;
    case 2: if_stmt(depth); break;
    case 3: loop_stmt(depth); break;
    case 4: escape_stmt(); break;
    case 5: call_stmt(); break;
    case 6: observe_stmt(); break;
    case 8: illuminance_stmt(depth); break;
    case 9: lightsource_stmt(); break;
    case 7: {
        line("{");
        ++indent_;
        push_scope();
        block(depth + 1, rng_.between(1, 3));
        pop_scope();
        --indent_;
        line("}");
        break;
    }
    }
}

void Generator::assign_stmt() {
    int depth = options_.expr_depth;
    if (rng_.chance(0.1)) { // an array element, the index possibly out of range (clamped)
        auto arrays = visible([&](const Var& v) { return v.length > 0 && may_store(v); });
        if (!arrays.empty()) {
            const Var& a = *rng_.pick(arrays);
            bool u = !a.varying;
            Expr i = index_expr(a.length, u);
            Expr e = tame(gen(a.ty, depth, u), kVarBound);
            line(a.name + "[" + i.text + "] = " + e.text + ";");
            return;
        }
    }
    Ty ty = rng_.pick({Ty::Float, Ty::Float, Ty::Float, Ty::Point, Ty::Vector, Ty::Normal, Ty::Color,
                       Ty::Color, Ty::Matrix, Ty::String});
    const Var* v = store_target(ty);
    if (!v) return;
    bool u = !v->varying;
    if (ty == Ty::String) {
        line(v->name + " = " + gen_string(true).text + ";");
        return;
    }
    if (ty == Ty::Matrix) {
        line(v->name + " = " + (rng_.chance(0.1) ? std::string("1") : gen_matrix(2, u).text) + ";");
        return;
    }
    std::string k = number(rng_.pick({0.25, 0.5, 0.75, 1.0}));
    switch (rng_.below(is_triple(ty) ? 6 : 5)) {
    case 0: line(v->name + " = " + tame(gen(ty, depth, u), kVarBound).text + ";"); break;
    case 1: // moves x toward a bounded value, so the bound holds however often it runs
        line(v->name + " += " + k + " * (" + tame(gen(ty, depth, u), kVarBound).text + " - " +
             v->name + ");");
        break;
    case 2:
        line(v->name + " -= " + k + " * (" + v->name + " - " + tame(gen(ty, depth, u), kVarBound).text +
             ");");
        break;
    case 3: {
        Expr f = is_triple(ty) && rng_.chance(0.5) ? triple_in_range(ty, depth - 1, u, -1, 1)
                                                   : in_range(depth - 1, u, -1, 1);
        line(v->name + " *= " + f.text + ";");
        break;
    }
    case 4: {
        Expr f = gen_float(depth - 1, u);
        line(v->name + " /= 1 + " + f.text + " * " + f.text + ";");
        break;
    }
    default: { // a bare tuple takes the target's type
        Expr a = tame(gen_float(depth - 1, u), kVarBound), b = tame(gen_float(depth - 1, u), kVarBound),
             c = tame(gen_float(depth - 1, u), kVarBound);
        line(v->name + " = (" + a.text + ", " + b.text + ", " + c.text + ");");
        break;
    }
    }
}

void Generator::component_stmt() {
    int depth = options_.expr_depth - 1;
    switch (rng_.below(3)) {
    case 0: {
        Ty ty = rng_.pick({Ty::Point, Ty::Vector, Ty::Normal});
        if (const Var* v = store_target(ty)) {
            Expr f = tame(gen_float(depth, !v->varying), kVarBound);
            line(std::string(rng_.pick({"setxcomp(", "setycomp(", "setzcomp("})) + v->name + ", " +
                 f.text + ");");
        }
        break;
    }
    case 1:
        if (const Var* v = store_target(Ty::Color)) {
            bool u = !v->varying;
            Expr i = rng_.chance(0.5) ? Expr{number(double(rng_.between(0, 2))), Ty::Float, false, 2}
                                      : index_expr(3, u);
            Expr f = tame(gen_float(depth, u), kVarBound);
            line("setcomp(" + v->name + ", " + i.text + ", " + f.text + ");");
        }
        break;
    default:
        // Column 3 stays (0, 0, 0, 1): transform() of an affine matrix never divides by ~0.
        if (const Var* v = store_target(Ty::Matrix)) {
            Expr f = tame(gen_float(depth, !v->varying), 2);
            line("setcomp(" + v->name + ", " + std::to_string(rng_.between(0, 3)) + ", " +
                 std::to_string(rng_.between(0, 2)) + ", " + f.text + ");");
        }
        break;
    }
}

void Generator::if_stmt(int depth) {
    bool uniform = rng_.chance(0.4);
    Expr c = gen_cond(options_.expr_depth - 1, uniform);
    line("if (" + c.text + ") {");
    varying_if_depth_ += c.varying;
    ++indent_;
    push_scope();
    block(depth + 1, rng_.between(1, 4));
    pop_scope();
    --indent_;
    if (rng_.chance(0.5) && statements_left_ > 0) {
        line("} else {");
        ++indent_;
        push_scope();
        block(depth + 1, rng_.between(1, 3));
        pop_scope();
        --indent_;
    }
    varying_if_depth_ -= c.varying;
    line("}");
}

// Every loop counts with its own counter, which nothing else writes: a while loop steps it
// first thing in the body so that `continue` cannot skip it; a for loop steps it in the step.
void Generator::loop_stmt(int depth) {
    line("{");
    ++indent_;
    push_scope();
    bool uniform_counter = rng_.chance(0.6);
    int n = rng_.between(1, 4);
    Var counter{fresh("i"), Ty::Float};
    counter.varying = !uniform_counter;
    counter.writable = false;
    counter.bound = n + 2;
    counter.if_depth = varying_if_depth_;
    std::string limit = std::to_string(n);
    if (rng_.chance(0.3)) // a per-point trip count
        limit = "(" + limit + " + floor(" + in_range(1, false, 0, 2.5).text + "))";
    std::string extra;
    if (rng_.chance(0.4)) extra = " && " + gen_cond(options_.expr_depth - 1, rng_.chance(0.3)).text;
    declare(counter);
    const std::string& i = counter.name;
    bool is_while = rng_.chance(0.5);
    line(std::string(uniform_counter ? "uniform " : "") + "float " + i + (is_while ? " = 0;" : ";"));
    if (is_while) {
        line("while (" + i + " < " + limit + extra + ") {");
        ++indent_;
        line(i + " += 1;");
    } else {
        line("for (" + i + " = 0; " + i + " < " + limit + extra + "; " + i + " += 1) {");
        ++indent_;
    }
    ++loop_depth_;
    push_scope();
    block(depth + 1, rng_.between(1, 4));
    pop_scope();
    --loop_depth_;
    --indent_;
    line("}");
    pop_scope();
    --indent_;
    line("}");
}

void Generator::escape_stmt() {
    std::string cond = gen_cond(options_.expr_depth - 1, rng_.chance(0.3)).text;
    std::string text;
    if (loop_depth_ > 0 && rng_.chance(0.85)) {
        int n = rng_.between(1, loop_depth_);
        text = rng_.chance(0.5) ? "break" : "continue";
        if (n > 1 || rng_.chance(0.3)) text += " " + std::to_string(n);
        text += ";";
    } else {
        if (in_illuminance_) return; // the body of a lighting loop does not return
        if (!rng_.chance(in_function_ ? 0.5 : 0.25)) return; // returns stay rare in the shader
        text = function_result_ == Ty::Bool || !in_function_
                   ? "return;"
                   : "return " + tame(gen(function_result_, options_.expr_depth - 1, false), kVarBound).text + ";";
    }
    if (rng_.chance(0.9)) line("if (" + cond + ") " + text);
    else line(text);
}

void Generator::call_stmt() {
    std::vector<const FuncInfo*> voids;
    for (const FuncInfo& f : functions_)
        if (f.result == Ty::Bool && callable_here(f)) voids.push_back(&f);
    int depth = options_.expr_depth - 1;
    if (!voids.empty() && rng_.chance(0.6)) {
        const FuncInfo& fn = *rng_.pick(voids);
        lights_used_ = lights_used_ || fn.lights;
        std::string text = fn.name + "(";
        std::vector<std::string> used; // no variable passed twice as an output
        for (size_t i = 0; i < fn.params.size(); ++i) {
            const FuncParam& p = fn.params[i];
            std::string arg;
            if (p.output) {
                const Var* v = store_target(p.ty, true);
                if (!v) return;
                for (const std::string& u : used)
                    if (u == v->name) return;
                used.push_back(v->name);
                arg = v->name;
            } else {
                arg = tame(gen(p.ty, depth, false), kVarBound).text;
            }
            text += (i ? ", " : "") + arg;
        }
        line(text + ");");
        return;
    }
    // fresnel(I, N, eta, Kr, Kt [, R, T]) on unit vectors: Kr, Kt in [0, 1], R and T short.
    const Var* kr = store_target(Ty::Float, true);
    const Var* kt = store_target(Ty::Float, true);
    if (!kr || !kt || kr == kt) return;
    std::string text = "fresnel(normalize(" + gen_triple(Ty::Vector, depth, false).text + "), normalize(" +
                       gen_triple(Ty::Normal, depth, false).text + "), " + constant_float(0.5, 1.6).text +
                       ", " + kr->name + ", " + kt->name;
    const Var* r = store_target(Ty::Vector, true);
    const Var* t = store_target(Ty::Vector, true);
    if (r && t && r != t && rng_.chance(0.5)) text += ", " + r->name + ", " + t->name;
    line(text + ");");
}

// illuminance([category,] position [, axis, angle]) { … }: the body sees L (surface to
// light) and Cl. It is varying control flow (each light lights its own lanes), and break or
// continue may not leave it, so the loops around it are out of reach inside.
void Generator::illuminance_stmt(int depth) {
    int d = options_.expr_depth - 1;
    std::string args;
    if (rng_.chance(0.3)) // the harness's lights have categories "key", "spot,key", "fill"
        args = "\"" + std::string(rng_.pick({"key", "spot", "fill", "-spot", "key,fill", "-key", "nosuch"})) + "\", ";
    args += rng_.chance(0.7) ? std::string("P") : "P + " + tame(gen_triple(Ty::Vector, d, false), 0.25).text;
    if (rng_.chance(0.7)) {
        std::string axis = rng_.chance(0.6) ? std::string("N") : tame(gen_triple(Ty::Normal, d, false), 2).text;
        std::string angle = rng_.chance(0.5) ? std::string("PI / 2") : constant_float(0.3, 3.1).text;
        args += ", " + axis + ", " + angle;
    }
    line("illuminance (" + args + ") {");
    ++indent_;
    push_scope();
    for (auto [name, ty, bound] : {std::tuple{"L", Ty::Vector, 4.0}, std::tuple{"Cl", Ty::Color, kLightBound}}) {
        Var v{name, ty};
        v.writable = false;
        v.is_global = true;
        v.bound = bound;
        declare(v);
    }
    ++varying_if_depth_;
    int saved_loops = loop_depth_;
    loop_depth_ = 0;
    in_illuminance_ = true;
    block(depth + 1, rng_.between(1, 4));
    in_illuminance_ = false;
    loop_depth_ = saved_loops;
    --varying_if_depth_;
    pop_scope();
    --indent_;
    line("}");
}

// lightsource("name", v) inside illuminance: the light's parameter when it has one of that
// name (and v is then set), else 0 and v unchanged. The harness's values are in [0, 1].
void Generator::lightsource_stmt() {
    const Var* v = store_target(Ty::Float, true);
    if (!v) return;
    std::string name = rng_.pick({"__nondiffuse", "__nonspecular", "intensity", "coneangle", "nosuch"});
    if (rng_.chance(0.5)) {
        line("lightsource(\"" + name + "\", " + v->name + ");");
        return;
    }
    const Var* target = store_target(Ty::Color, true);
    if (!target) return;
    line("if (lightsource(\"" + name + "\", " + v->name + ") != 0) " + target->name + " += 0.5 * (Cl * " +
         v->name + " - " + target->name + ");");
}

// Moves an output (a shader output parameter, Ci, Oi, or P and N, which a surface may
// change) toward a value computed here.
void Generator::observe_stmt() {
    auto outs = visible([&](const Var& v) {
        return v.name.rfind("out_", 0) == 0 && may_store(v);
    });
    int depth = options_.expr_depth;
    if (!outs.empty() && rng_.chance(0.7)) {
        const Var& o = *rng_.pick(outs);
        Expr e = tame(gen(o.ty, depth, !o.varying), kVarBound);
        if (o.ty == Ty::Matrix) line(o.name + " = " + gen_matrix(1, !o.varying).text + ";");
        else line(o.name + " += 0.5 * (" + e.text + " - " + o.name + ");");
        return;
    }
    switch (rng_.below(5)) {
    case 0: line("P += 0.25 * (" + tame(gen_triple(Ty::Point, depth, false), 2).text + " - P);"); break;
    case 1: line("N = normalize(N + 0.5 * " + tame(gen_triple(Ty::Normal, depth, false), 1).text + ");"); break;
    case 2: line("Oi += 0.5 * (" + tame(gen_triple(Ty::Color, depth, false), kVarBound).text + " - Oi);"); break;
    default: line("Ci += 0.5 * (" + tame(gen_triple(Ty::Color, depth, false), kVarBound).text + " - Ci);"); break;
    }
}

} // namespace sljit::randgen
