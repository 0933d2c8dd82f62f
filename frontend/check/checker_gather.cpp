// Checking PRMan 11's gather loop: gather(category, P, dir, angle, samples, "name", var…)
// hit [else miss]. The renderer's world is empty (SPEC.md: every ray misses), so the lowering
// runs only the miss statement; the hit statement is checked all the same, so a shader that
// is wrong there is reported here rather than in the renderer it was written for.
#include "frontend/check/checker_impl.h"

#include "frontend/check/constant_eval.h"

namespace sljit {

namespace {

bool is_lvalue(const Expr& e) {
    return e.kind == ExprKind::Ident || (e.kind == ExprKind::Index && !e.is_channel);
}

bool has_prefix(const std::string& s, const char* prefix) {
    size_t n = std::char_traits<char>::length(prefix);
    return s.size() > n && s.compare(0, n, prefix) == 0;
}

// The type an output named in the parameter list must have: a hit's "ray:…" values have
// fixed types; "surface:Ci", "attribute:…" and the like take any variable (the hit shader's
// own output decides). Error means the name is not an output.
struct GatherParam {
    bool known = false;
    bool output = false;
    Type type = Type(BaseType::Error);
};

GatherParam gather_param(const std::string& name) {
    if (name == "ray:length") return {true, true, Type(BaseType::Float)};
    if (name == "ray:direction") return {true, true, Type(BaseType::Vector)};
    if (name == "ray:origin") return {true, true, Type(BaseType::Point)};
    // A missed ray's lookup in "environmentmap" (PRMan 13): with no ray directions traced
    // here they keep their values, like the hit outputs.
    if (name == "environment:color") return {true, true, Type(BaseType::Color)};
    if (name == "environment:direction") return {true, true, Type(BaseType::Vector)};
    for (const char* prefix : {"surface:", "displacement:", "primitive:", "attribute:"})
        if (has_prefix(name, prefix)) return {true, true, Type(BaseType::Error)};
    // Inputs that shape the rays (PRMan 11 to 13).
    for (const char* input : {"bias", "maxdist", "samplebase", "distribution", "label",
                              "subset", "hitmode", "hitsides", "environmentmap",
                              "environmentspace"})
        if (name == input) return {true, false, Type(BaseType::Error)};
    return {};
}

} // namespace

void Checker::check_gather(Stmt& s, Scope& scope) {
    auto& args = s.args;
    struct Role {
        const char* name;
        BaseType type;
        const char* kind; // what fits, for the message
    };
    static const Role kRoles[] = {{"category", BaseType::String, "a string"},
                                  {"position", BaseType::Point, "a point or vector"},
                                  {"direction", BaseType::Vector, "a point or vector"},
                                  {"cone angle", BaseType::Float, "a float"},
                                  {"sample count", BaseType::Float, "a float"}};
    if (args.size() < 5 || (args.size() - 5) % 2 != 0) {
        error(s.loc, "gather takes (category, position, direction, angle, samples) and then "
                     "\"name\", variable pairs");
    }
    for (size_t i = 0; i < args.size() && i < 5; ++i) {
        Expr& a = *args[i];
        const Role& role = kRoles[i];
        check_expr(a, scope, Type(role.type));
        bool fits = role.type == BaseType::String ? a.type.is_string()
                    : role.type == BaseType::Float ? a.type.is_float()
                                                   : a.type.is_point_like();
        if (!fits && !a.type.is_error())
            error(a.loc, std::string("the ") + role.name + " of gather must be " + role.kind +
                             ", not " + type_name(a.type));
    }
    std::string category;
    if (!args.empty() && constant_string(*args[0], category)) {
        if (category == "samplepattern")
            error(args[0]->loc, "gather's \"samplepattern\" category (PRMan 13: every sample "
                                "runs the hit statement, untraced) is not supported");
        else if (category != "illuminance" && category != "environment")
            warning(args[0]->loc, "unknown gather category \"" + category +
                                      "\" (known: illuminance, environment); its rays miss too");
    }
    for (size_t i = 5; i + 1 < args.size(); i += 2) {
        Expr& name = *args[i];
        Expr& value = *args[i + 1];
        check_expr(name, scope);
        check_expr(value, scope);
        if (!name.type.is_string()) {
            error(name.loc, "expected a gather parameter name (a string), not " +
                                type_name(name.type));
            continue;
        }
        if (!is_string_constant(name)) continue; // known only when the shader runs
        GatherParam p = gather_param(name.name);
        if (!p.known) {
            warning(name.loc, "unknown gather parameter \"" + name.name +
                                  "\" (known: surface:…, displacement:…, primitive:…, "
                                  "attribute:…, ray:length, ray:direction, ray:origin, "
                                  "environment:color, environment:direction, bias, maxdist, "
                                  "samplebase, distribution, label, subset, hitmode, hitsides, "
                                  "environmentmap, environmentspace)");
            continue;
        }
        if (!p.output || value.type.is_error()) continue;
        if (!is_lvalue(value))
            error(value.loc, "gather output \"" + name.name + "\" needs a variable to set");
        else if (!p.type.is_error() && !(value.type == p.type) &&
                 !(value.type.is_point_like() && p.type.is_point_like()))
            error(value.loc, "gather output \"" + name.name + "\" is " + type_name(p.type) +
                                 ", not " + type_name(value.type));
    }
    // A loop over the rays: uniform when the sample count is, like a loop's condition.
    // break and continue inside it leave or restart it, as in a for loop.
    Expr* samples = args.size() > 4 ? args[4].get() : nullptr;
    ++loop_depth_;
    loops_.emplace_back();
    if (samples && samples->varying) note_varying_control();
    if (samples) conditions_.push_back(samples);
    for (auto& b : s.body) check_statement(*b, scope);
    if (samples) conditions_.pop_back();
    end_loop_frame(s);
    --loop_depth_;
}

} // namespace sljit
