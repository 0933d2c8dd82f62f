// Checks the built-in table: every prototype parses in the mini-syntax of builtins.h, the
// seed's signatures are all there, and the flags agree with what each function does.
#include "shadeops/builtins.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace sljit {
std::span<const char* const> flag_names(); // defined in builtins.cpp
} // namespace sljit

namespace {

using sljit::builtin_specs;
using sljit::BuiltinSpec;

// ---- a tokenizer and parser for the prototype mini-syntax, independent of the frontend ----

enum class ParamKind { Value, Repeat, RepeatAny, Params }; // T, "...", "...any", "params"

struct Param {
    ParamKind kind = ParamKind::Value;
    bool output = false;
    bool array = false;
    std::string type; // empty unless kind == Value
};

struct Proto {
    std::string result;
    std::string name;
    std::vector<Param> params;
};

const std::set<std::string> kTypes = {"float",  "point",  "vector", "normal", "color",
                                      "string", "matrix", "void",   "any"};

bool is_ident_start(char c) {
    return std::isalpha(static_cast<unsigned char>(c)) || c == '_';
}
bool is_ident_char(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

// Splits into identifiers, "(", ")", ",", "[]", "..." and "...any"; nullopt on anything else.
std::optional<std::vector<std::string>> tokenize(const std::string& s) {
    std::vector<std::string> out;
    size_t i = 0;
    while (i < s.size()) {
        char c = s[i];
        if (c == ' ') {
            ++i;
        } else if (is_ident_start(c)) {
            size_t j = i;
            while (j < s.size() && is_ident_char(s[j]))
                ++j;
            out.push_back(s.substr(i, j - i));
            i = j;
        } else if (c == '(' || c == ')' || c == ',') {
            out.emplace_back(1, c);
            ++i;
        } else if (s.compare(i, 2, "[]") == 0) {
            out.emplace_back("[]");
            i += 2;
        } else if (s.compare(i, 6, "...any") == 0) {
            out.emplace_back("...any");
            i += 6;
        } else if (s.compare(i, 3, "...") == 0) {
            out.emplace_back("...");
            i += 3;
        } else {
            return std::nullopt;
        }
    }
    return out;
}

// Parses one prototype; on failure `why` says what is wrong.
std::optional<Proto> parse(const std::string& text, std::string& why) {
    auto toks = tokenize(text);
    if (!toks) {
        why = "bad character";
        return std::nullopt;
    }
    const auto& t = *toks;
    size_t i = 0;
    auto at = [&](size_t k) -> std::string { return k < t.size() ? t[k] : std::string(); };

    Proto p;
    p.result = at(i++);
    if (!kTypes.count(p.result) || p.result == "any") {
        why = "bad result type '" + p.result + "'";
        return std::nullopt;
    }
    p.name = at(i++);
    if (p.name.empty() || !is_ident_start(p.name[0]) || kTypes.count(p.name)) {
        why = "bad function name";
        return std::nullopt;
    }
    if (at(i++) != "(") {
        why = "missing '('";
        return std::nullopt;
    }
    int depth = 1;
    if (at(i) == ")") {
        ++i;
        depth = 0;
    }
    while (depth > 0) {
        Param prm;
        std::string tok = at(i++);
        if (tok == "...") {
            prm.kind = ParamKind::Repeat;
        } else if (tok == "...any") {
            prm.kind = ParamKind::RepeatAny;
        } else if (tok == "params") {
            prm.kind = ParamKind::Params;
        } else {
            if (tok == "output") {
                prm.output = true;
                tok = at(i++);
            }
            if (!kTypes.count(tok) || tok == "void") {
                why = "bad parameter type '" + tok + "'";
                return std::nullopt;
            }
            if (tok == "any" && !prm.output) {
                why = "'any' only as 'output any'";
                return std::nullopt;
            }
            prm.type = tok;
            if (at(i) == "[]") {
                prm.array = true;
                ++i;
            }
        }
        p.params.push_back(prm);
        std::string sep = at(i++);
        if (sep == ")") {
            depth = 0;
        } else if (sep != ",") {
            why = "expected ',' or ')' but found '" + sep + "'";
            return std::nullopt;
        }
    }
    if (i != t.size()) {
        why = "text after ')'";
        return std::nullopt;
    }
    // Placement rules for the special parameters.
    for (size_t k = 0; k < p.params.size(); ++k) {
        const Param& prm = p.params[k];
        bool last = k + 1 == p.params.size();
        if (prm.kind == ParamKind::Params && !last) {
            why = "'params' must be last";
            return std::nullopt;
        }
        if (prm.kind == ParamKind::Repeat || prm.kind == ParamKind::RepeatAny) {
            if (k == 0) {
                why = "'...' needs at least one argument before it";
                return std::nullopt;
            }
            if (!last) {
                why = "'...' must be last";
                return std::nullopt;
            }
            if (prm.kind == ParamKind::Repeat && p.params[k - 1].kind != ParamKind::Value) {
                why = "'...' must follow a typed argument";
                return std::nullopt;
            }
        }
    }
    return p;
}

// A canonical spelling, so that spacing differences do not hide duplicates.
std::string canonical(const Proto& p) {
    std::string s = p.result + " " + p.name + "(";
    for (size_t k = 0; k < p.params.size(); ++k) {
        const Param& prm = p.params[k];
        if (k) s += ", ";
        switch (prm.kind) {
        case ParamKind::Repeat:
            s += "...";
            break;
        case ParamKind::RepeatAny:
            s += "...any";
            break;
        case ParamKind::Params:
            s += "params";
            break;
        case ParamKind::Value:
            s += (prm.output ? "output " : "") + prm.type + (prm.array ? "[]" : "");
            break;
        }
    }
    return s + ")";
}

// The entries that parse (EveryPrototypeIsWellFormed reports the others), parsed once.
const std::vector<std::pair<Proto, uint32_t>>& parsed_table() {
    static const auto table = [] {
        std::vector<std::pair<Proto, uint32_t>> out;
        for (const BuiltinSpec& b : builtin_specs()) {
            std::string why;
            if (auto p = parse(b.prototype, why)) out.emplace_back(*p, b.flags);
        }
        return out;
    }();
    return table;
}

bool has(const std::string& prototype) {
    std::string why;
    auto want = parse(prototype, why);
    if (!want) return false;
    for (const auto& [p, flags] : parsed_table())
        if (canonical(p) == canonical(*want)) return true;
    return false;
}

uint32_t flags_of(const std::string& prototype) {
    std::string why;
    auto want = parse(prototype, why);
    for (const auto& [p, flags] : parsed_table())
        if (want && canonical(p) == canonical(*want)) return flags;
    ADD_FAILURE() << "not in the table: " << prototype;
    return 0;
}

// ---- the parser itself ---------------------------------------------------------------------

TEST(BuiltinPrototypeParser, AcceptsTheForms) {
    std::string why;
    for (const char* ok :
         {"float random()", "float min(float, float, ...)", "void printf(string, ...any)",
          "float surface(string, output any)", "float spline(string, float, float[])",
          "float texture(string, float, float, params)"})
        EXPECT_TRUE(parse(ok, why)) << ok << ": " << why;
}

TEST(BuiltinPrototypeParser, RejectsMalformed) {
    std::string why;
    for (const char* bad :
         {"float f(float", "float f(float))", "float f(...)", "float f(params, float)",
          "float f(floot)", "float f(float ...)", "any f(float)", "float f(void)", "float f(any)",
          "float (float)", "float f(float, ..., float)", "float f(float;)"})
        EXPECT_FALSE(parse(bad, why)) << bad;
}

// ---- the table ---------------------------------------------------------------------------

TEST(Builtins, EveryPrototypeIsWellFormed) {
    for (const BuiltinSpec& b : builtin_specs()) {
        std::string why;
        EXPECT_TRUE(parse(b.prototype, why)) << b.prototype << ": " << why;
    }
}

TEST(Builtins, NoDuplicateOverloads) {
    std::set<std::string> seen;
    for (const auto& [p, flags] : parsed_table())
        EXPECT_TRUE(seen.insert(canonical(p)).second) << "duplicate: " << canonical(p);
}

TEST(Builtins, SizeIsPlausible) {
    EXPECT_GE(builtin_specs().size(), 200u);
    EXPECT_LE(builtin_specs().size(), 450u);
}

TEST(Builtins, FlagsAreKnownBits) {
    uint32_t known = (1u << sljit::flag_names().size()) - 1;
    for (const BuiltinSpec& b : builtin_specs())
        EXPECT_EQ(b.flags & ~known, 0u) << b.prototype;
    EXPECT_EQ(1u << (sljit::flag_names().size() - 1), uint32_t(sljit::kReadsGlobals));
}

// The seed's new and extended built-ins, in the table's syntax. Where the seed says point and
// RI 3.2 made it vector or normal (vtransform, ntransform), point/vector/normal match.
TEST(Builtins, SeedSignaturesPresent) {
    const char* exact[] = {
        "float inversesqrt(float)",
        "float random()",
        "point random()",
        "color ctransform(string, string, color)",
        "color ctransform(string, color)",
        "point rotate(point, float, point, point)",
        "float filterstep(float, float, params)",
        "float filterstep(float, float, float, params)",
        "float min(float, float, ...)",
        "point min(point, point, ...)",
        "color min(color, color, ...)",
        "float max(float, float, ...)",
        "point max(point, point, ...)",
        "color max(color, color, ...)",
        "float clamp(float, float, float)",
        "point clamp(point, point, point)",
        "color clamp(color, color, color)",
        "float mix(float, float, float)",
        "point mix(point, point, float)",
        "color mix(color, color, float)",
        "float spline(float, float, float, float, float, ...)",
        "color spline(float, color, color, color, color, ...)",
        "point spline(float, point, point, point, point, ...)",
        "float spline(string, float, float, float, float, float, ...)",
        "color spline(string, float, color, color, color, color, ...)",
        "point spline(string, float, point, point, point, point, ...)",
        "float noise(point, float)",
        "color noise(point, float)",
        "point noise(point, float)",
        "float shadow(string, point, params)",
        "float texture(string, params)",
        "color texture(string, params)",
        "float texture(string, float, float, params)",
        "color texture(string, float, float, params)",
        "color environment(string, vector, params)",
        "float atmosphere(string, output any)",
        "float displacement(string, output any)",
        "float lightsource(string, output any)",
        "float surface(string, output any)",
        "float ptlined(point, point, point)",
    };
    for (const char* s : exact)
        EXPECT_TRUE(has(s)) << s;

    const char* results[] = {"float", "point", "color", "vector"};
    const char* cell_args[] = {"(float)", "(float, float)", "(point)", "(point, float)"};
    const char* pnoise_args[] = {"(float, float)", "(float, float, float, float)", "(point, point)",
                                 "(point, float, point, float)"};
    int cells = 0, pnoises = 0;
    for (const char* r : results) {
        for (const char* a : cell_args) {
            EXPECT_TRUE(has(std::string(r) + " cellnoise" + a)) << r << " cellnoise" << a;
            EXPECT_TRUE(has(std::string(r) + " noise" + a)) << r << " noise" << a;
            cells += has(std::string(r) + " cellnoise" + a);
        }
        for (const char* a : pnoise_args) {
            EXPECT_TRUE(has(std::string(r) + " pnoise" + a)) << r << " pnoise" << a;
            pnoises += has(std::string(r) + " pnoise" + a);
        }
    }
    EXPECT_EQ(cells, 16); // the seed's 12, plus vector
    EXPECT_EQ(pnoises, 16);

    EXPECT_TRUE(has("vector vtransform(string, vector)"));
    EXPECT_TRUE(has("vector vtransform(string, string, vector)"));
    EXPECT_TRUE(has("normal ntransform(string, normal)"));
    EXPECT_TRUE(has("normal ntransform(string, string, normal)"));
}

TEST(Builtins, Ri32Additions) {
    for (const char* s : {
             "point transform(matrix, point)",
             "point transform(string, matrix, point)",
             "float comp(matrix, float, float)",
             "void setcomp(output matrix, float, float, float)",
             "float determinant(matrix)",
             "matrix rotate(matrix, float, vector)",
             "float spline(string, float, float[])",
             "color spline(float, color[])",
             "void printf(string, ...any)",
             "string format(string, ...any)",
             "string concat(string, string, ...)",
             "float match(string, string)",
             "void fresnel(vector, normal, float, output float, output float, output vector, "
             "output vector)",
             "color mix(color, color, color)",
             "float occlusion(point, normal, float, params)",
             "color indirectdiffuse(point, normal, float, params)",
         })
        EXPECT_TRUE(has(s)) << s;
}

// ---- flags -------------------------------------------------------------------------------

TEST(Builtins, LightingShadeopsAreInlinedPreludeFunctions) {
    std::set<std::string> prelude;
    for (const auto& [p, flags] : parsed_table())
        if (flags & sljit::kPrelude) prelude.insert(p.name);
    // comp and setcomp: only their point, vector and normal overloads (PRMan's additions);
    // then BMRT's ray queries and caustics, 3Delight's isindirectray and PRMan 13's
    // shadingnormal.
    EXPECT_EQ(prelude, (std::set<std::string>{"ambient", "diffuse", "specular", "specularbrdf",
                                              "phong", "comp", "setcomp", "raylevel",
                                              "isshadowray", "visibility", "fulltrace",
                                              "rayhittest", "caustic", "isindirectray",
                                              "shadingnormal"}));
    for (const char* s :
         {"color ambient()", "color diffuse(normal)", "color specular(normal, vector, float)",
          "color phong(normal, vector, float)"})
        EXPECT_EQ(flags_of(s), sljit::kNeedsLights | sljit::kPrelude | sljit::kReadsGlobals) << s;
}

TEST(Builtins, OnlyThePreludeIntrinsicIsReserved) {
    std::set<std::string> reserved;
    for (const auto& [p, flags] : parsed_table())
        if (p.name.rfind("__", 0) == 0) reserved.insert(p.name);
    EXPECT_EQ(reserved, (std::set<std::string>{"__ambientlights"}));
}

TEST(Builtins, PreludeDefinesEveryPreludeFunction) {
    auto path = std::filesystem::path(__FILE__).parent_path() / "prelude.sl";
    std::ifstream in(path);
    if (!in) GTEST_SKIP() << "no " << path << " beside this test's source";
    std::stringstream text;
    text << in.rdbuf();
    for (const auto& [p, flags] : parsed_table()) {
        if (!(flags & sljit::kPrelude)) continue;
        std::string def = p.result + "\n" + p.name + "(";
        std::string def1 = p.result + " " + p.name + "(";
        EXPECT_TRUE(text.str().find(def) != std::string::npos ||
                    text.str().find(def1) != std::string::npos)
            << p.name << " not defined in prelude.sl";
    }
}

TEST(Builtins, FamilyFlags) {
    for (const auto& [p, flags] : parsed_table()) {
        const std::string& n = p.name;
        bool lookup = n == "texture" || n == "environment" || n == "shadow";
        EXPECT_EQ(lookup, (flags & sljit::kTexture) != 0) << canonical(p);
        if (n == "Du" || n == "Dv" || n == "Deriv" || n == "area" || n == "calculatenormal") {
            EXPECT_TRUE(flags & sljit::kDerivs) << canonical(p);
        }
        if (n == "random") {
            EXPECT_EQ(flags, uint32_t(sljit::kVaryingResult)) << canonical(p);
        }
        EXPECT_EQ(n == "printf", (flags & sljit::kSideEffect) != 0) << canonical(p);
        EXPECT_EQ(n == "lightsource", (flags & sljit::kInIlluminance) != 0) << canonical(p);
        bool message = n == "lightsource" || n == "surface" || n == "displacement" ||
                       n == "atmosphere" || n == "incident" || n == "opposite";
        EXPECT_EQ(message, (flags & sljit::kMessage) != 0) << canonical(p);
        if (lookup) {
            // Four corners give the filter region; every other lookup derives it.
            size_t coords = std::count_if(p.params.begin(), p.params.end(), [](const Param& q) {
                return q.kind == ParamKind::Value;
            });
            bool corners = coords == 9 || coords == 5;
            EXPECT_EQ(!corners, (flags & sljit::kDerivs) != 0) << canonical(p);
        }
    }
    EXPECT_TRUE(flags_of("float filterstep(float, float, params)") & sljit::kDerivs);
    EXPECT_FALSE(flags_of("float filterstep(float, float, float, params)") & sljit::kDerivs);
}

TEST(Builtins, MessageFunctionsWriteTheirLastArgument) {
    for (const auto& [p, flags] : parsed_table()) {
        if (!(flags & sljit::kMessage)) continue;
        ASSERT_EQ(p.params.size(), 2u) << canonical(p);
        EXPECT_EQ(p.result, "float");
        EXPECT_TRUE(p.params[1].output && p.params[1].type == "any") << canonical(p);
    }
}

} // namespace
