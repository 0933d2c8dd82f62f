// Scopes, overload descriptions, and the parsed built-in table.
#include "frontend/check/symbols.h"

#include "shadeops/builtins.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace sljit {

std::string Overload::describe() const {
    std::string s = type_name(sig.return_type) + " " + name + "(";
    for (size_t i = 0; i < sig.params.size(); ++i) {
        if (i) s += ", ";
        if (sig.params[i].is_output) s += "output ";
        s += sig.params[i].any ? "any" : type_name(sig.params[i].type);
    }
    if (sig.variadic == Variadic::RepeatLast) s += ", ...";
    if (sig.variadic == Variadic::AnyTail) s += sig.params.empty() ? "..." : ", ...";
    if (sig.param_list) s += sig.params.empty() ? "parameters" : ", parameters";
    return s + ")";
}

Symbol* Scope::find_variable(const std::string& name) {
    for (Scope* s = this; s; s = s->parent_)
        if (Symbol* sym = s->find_local_variable(name)) return sym;
    return nullptr;
}

Symbol* Scope::find_local_variable(const std::string& name) {
    // Most block scopes declare nothing: a lookup through them should not hash the name.
    if (variables_.empty()) return nullptr;
    auto it = variables_.find(std::string_view(name));
    return it == variables_.end() ? nullptr : it->second;
}

// An inner function hides an outer one of the same signature (ARMan's locillum.h nests a
// float sqr(float) in a function while patterns.h defines one at file scope).
void Scope::collect_functions(const std::string& name, std::vector<Overload*>& out) const {
    size_t first = out.size();
    for (const Scope* s = this; s; s = s->parent_) {
        auto it = s->functions_.find(name);
        if (it == s->functions_.end()) continue;
        size_t inner_end = out.size();
        for (Overload* o : it->second) {
            bool hidden = std::any_of(out.begin() + first, out.begin() + inner_end,
                                      [o](const Overload* in) { return in->mangled == o->mangled; });
            if (!hidden) out.push_back(o);
        }
    }
}

FunctionDecl* Scope::function() const {
    for (const Scope* s = this; s; s = s->parent_)
        if (s->function_) return s->function_;
    return nullptr;
}

std::string mangle(const std::string& name, const Signature& sig) {
    std::string s = name + "." + type_code(sig.return_type) + ".";
    for (const SignatureParam& p : sig.params) s += p.any ? "a" : type_code(p.type);
    if (sig.variadic == Variadic::RepeatLast) s += "_";
    if (sig.variadic == Variadic::AnyTail) s += "_a";
    if (sig.param_list) s += "_p";
    return s;
}

namespace {

bool parse_type_word(const std::string& word, Type& out) {
    static const std::pair<const char*, BaseType> kWords[] = {
        {"float", BaseType::Float},   {"point", BaseType::Point},   {"vector", BaseType::Vector},
        {"normal", BaseType::Normal}, {"color", BaseType::Color},   {"string", BaseType::String},
        {"matrix", BaseType::Matrix}, {"void", BaseType::Void},
    };
    for (const auto& [name, base] : kWords)
        if (word == name) {
            out = Type(base);
            return true;
        }
    return false;
}

// Parses "float min(float, float, ...)" etc.; aborts on a malformed table entry, which is
// a programming error caught by the first test run.
Overload parse_prototype(const char* proto, int index, uint32_t flags) {
    auto fail = [&](const char* why) {
        std::fprintf(stderr, "sljit: bad built-in prototype \"%s\": %s\n", proto, why);
        std::abort();
    };
    std::vector<std::string> words;
    std::string cur;
    for (const char* p = proto; *p; ++p) {
        char c = *p;
        if (c == '(' || c == ')' || c == ',' || c == '[' || c == ']') {
            if (!cur.empty()) words.push_back(cur);
            cur.clear();
            words.emplace_back(1, c);
        } else if (c == ' ') {
            if (!cur.empty()) words.push_back(cur);
            cur.clear();
        } else {
            cur += c;
        }
    }
    if (!cur.empty()) words.push_back(cur);
    Overload o;
    o.builtin_index = index;
    o.flags = flags;
    size_t i = 0;
    if (words.size() < 4 || !parse_type_word(words[0], o.sig.return_type)) fail("return type");
    o.name = words[1];
    if (words[2] != "(") fail("expected (");
    i = 3;
    while (i < words.size() && words[i] != ")") {
        SignatureParam param;
        if (words[i] == "...") {
            o.sig.variadic = Variadic::RepeatLast;
            ++i;
        } else if (words[i] == "...any") {
            o.sig.variadic = Variadic::AnyTail;
            ++i;
        } else if (words[i] == "params") {
            o.sig.param_list = true;
            ++i;
        } else {
            if (words[i] == "output") {
                param.is_output = true;
                ++i;
            }
            if (i < words.size() && (words[i] == "uniform" || words[i] == "varying")) ++i;
            if (i >= words.size()) fail("truncated");
            if (words[i] == "any") {
                param.any = true;
                param.type = Type(BaseType::Error);
            } else if (!parse_type_word(words[i], param.type)) {
                fail("unknown parameter type");
            }
            ++i;
            if (i + 1 < words.size() && words[i] == "[" && words[i + 1] == "]") {
                param.type.array_length = 0;
                i += 2;
            }
            o.sig.params.push_back(param);
        }
        if (i < words.size() && words[i] == ",") ++i;
    }
    if (i >= words.size()) fail("expected )");
    o.mangled = mangle(o.name, o.sig);
    return o;
}

} // namespace

const std::unordered_map<std::string, std::vector<Overload>>& builtin_overloads() {
    static const auto table = [] {
        std::unordered_map<std::string, std::vector<Overload>> t;
        std::span<const BuiltinSpec> specs = builtin_specs();
        for (size_t i = 0; i < specs.size(); ++i) {
            Overload o = parse_prototype(specs[i].prototype, static_cast<int>(i), specs[i].flags);
            t[o.name].push_back(std::move(o));
        }
        return t;
    }();
    return table;
}

} // namespace sljit
