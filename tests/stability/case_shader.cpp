// A stability case as SL: parsing its mangled callee and writing the one-call shader that
// evaluates it (see cases.h).
#include "tests/stability/cases.h"

#include <cstdio>

namespace sljit::stability {
namespace {

const char* type_word(char letter) {
    switch (letter) {
    case 'f':
        return "float";
    case 'p':
        return "point";
    case 'v':
        return "vector";
    case 'n':
        return "normal";
    case 'c':
        return "color";
    case 'm':
        return "matrix";
    case 's':
        return "string";
    default:
        return nullptr;
    }
}

// IR opcodes that are SL operators, and the operator.
const char* operator_for(const std::string& opcode) {
    if (opcode == "fdiv") return "/";
    if (opcode == "fmul") return "*";
    if (opcode == "fadd") return "+";
    if (opcode == "fsub") return "-";
    return nullptr;
}

// %.9g round-trips a float; SL has no literal for NaN or infinity, so those go through
// parameters and never appear here.
std::string float_literal(float v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", double(v));
    return buf;
}

std::string quoted(const char* s) {
    return std::string("\"") + s + "\"";
}

} // namespace

int value_count(char type_letter) {
    switch (type_letter) {
    case 'f':
        return 1;
    case 'm':
        return 16;
    case 's':
        return 0;
    default:
        return 3;
    }
}

bool parse_case_signature(const std::string& builtin, CaseSignature& out, std::string& error) {
    out = CaseSignature{};
    std::string name = builtin;
    if (name.rfind("ir.", 0) == 0) {
        out.is_operator = true;
        name = name.substr(3);
    }
    size_t dot1 = name.find('.');
    size_t dot2 = dot1 == std::string::npos ? dot1 : name.find('.', dot1 + 1);
    if (dot2 == std::string::npos || dot2 != dot1 + 2) {
        error = "\"" + builtin + "\" is not name.R.ARGS";
        return false;
    }
    out.sl_name = name.substr(0, dot1);
    out.result = name[dot1 + 1];
    std::string args = name.substr(dot2 + 1);
    if (args.size() >= 2 && args.compare(args.size() - 2, 2, "_p") == 0) {
        out.named_params = true;
        args.resize(args.size() - 2);
    }
    if (!args.empty() && args.back() == '_') {
        out.variadic = true;
        args.pop_back();
    }
    out.arguments = args;
    if (out.is_operator) {
        const char* op = operator_for(out.sl_name);
        if (!op || args.size() != 2) {
            error = "\"" + builtin + "\" is not a binary operator this table knows";
            return false;
        }
        out.sl_name = op;
    }
    if (!type_word(out.result) || out.result == 's') {
        error = "\"" + builtin + "\": result type '" + out.result + "' is not numeric";
        return false;
    }
    for (char a : args)
        if (!type_word(a)) {
            error = "\"" + builtin + "\": unknown argument type '" + a + "'";
            return false;
        }
    return true;
}

std::string expanded_arguments(const StabilityCase& c, const CaseSignature& sig) {
    std::string letters = sig.arguments;
    size_t used = 0;
    for (char a : letters)
        used += size_t(value_count(a));
    if (sig.variadic && !letters.empty() && value_count(letters.back()) > 0)
        while (used < c.args.size()) {
            letters += letters.back();
            used += size_t(value_count(letters.back()));
        }
    return letters;
}

std::string shader_source(const StabilityCase& c, bool varying_args) {
    CaseSignature sig;
    std::string error;
    if (!parse_case_signature(c.builtin, sig, error)) return "// " + error + "\n";
    const std::string letters = expanded_arguments(c, sig);
    std::string params, call_args;
    size_t next_string = 0;
    for (size_t k = 0; k < letters.size(); ++k) {
        if (!call_args.empty()) call_args += ", ";
        if (letters[k] == 's') {
            call_args += next_string < c.strings.size() ? quoted(c.strings[next_string++]) : "\"\"";
            continue;
        }
        std::string a = "a" + std::to_string(k);
        params += std::string("    ") + (varying_args ? "varying " : "uniform ") +
                  type_word(letters[k]) + " " + a + " = 0;\n";
        call_args += a;
    }
    for (const NamedArg& p : c.params)
        call_args +=
            ", " + quoted(p.name) + ", " + (p.text ? quoted(p.text) : float_literal(p.number));
    std::string call = sig.sl_name + "(" + call_args + ")";
    if (sig.is_operator) call = "(a0 " + sig.sl_name + " a1)";
    // SL has no inverse(): RI 3.2 spells a matrix inverse 1 / m, which lowers to inverse.m.m.
    if (sig.sl_name == "inverse" && letters == "m") call = "(1 / a0)";
    return "// Stability case " + std::string(c.name) + ": " + c.why + "\n" +
           "surface stability_case(\n" + params + "    output varying " + type_word(sig.result) +
           " result = 0)\n{\n    result = " + call + ";\n}\n";
}

std::vector<std::pair<std::string, std::vector<float>>>
param_values(const StabilityCase& c, const std::vector<float>& args) {
    std::vector<std::pair<std::string, std::vector<float>>> out;
    CaseSignature sig;
    std::string error;
    if (!parse_case_signature(c.builtin, sig, error)) return out;
    const std::string letters = expanded_arguments(c, sig);
    size_t at = 0;
    for (size_t k = 0; k < letters.size(); ++k) {
        size_t n = size_t(value_count(letters[k]));
        if (n == 0) continue;
        std::vector<float> v;
        for (size_t i = 0; i < n && at < args.size(); ++i)
            v.push_back(args[at++]);
        out.emplace_back("a" + std::to_string(k), std::move(v));
    }
    return out;
}

} // namespace sljit::stability
