// The numerical-stability table: extreme and stiff inputs of SL's built-ins, each with its
// documented result (SPEC.md, or tests/stability/README.md where SPEC.md is silent), in a form
// every backend can run: runtime/ref directly, the interpreter, later the JIT and SIMD kernels.
#pragma once

#include <span>
#include <string>
#include <vector>

namespace sljit::stability {

enum class Expect {
    kValues,  // each result component equals expected[k] within `tol` (absolute)
    kInRange, // each result component lies in [expected[0], expected[1]]
    kSameAs,  // the same built-in with `expected` as its numeric arguments gives the same bits
};

// A trailing `"name", value` pair of a `params` signature (filterstep's "width", "filter"):
// `text` for a string value, else `number`.
struct NamedArg {
    const char* name;
    const char* text;
    float number;
};

struct StabilityCase {
    const char* name; // unique identifier, used as the test name: "pow_zero_zero"
    // The callee as the IR names it (frontend mangling: name.result.arguments, see
    // frontend/check/symbols.cpp), e.g. "normalize.v.v", "spline.f.sfffff_". An SL operator
    // is named after its IR opcode with an "ir." prefix: "ir.fdiv.f.ff" is a / b.
    const char* builtin;
    std::vector<float> args;          // numeric arguments in order: float 1, triple 3, matrix 16
    std::vector<const char*> strings; // string arguments ('s' in the signature), in order
    std::vector<NamedArg> params;     // trailing name/value pairs ('_p' signatures)
    Expect expect;
    std::vector<double> expected; // see Expect
    double tol;                   // kValues: absolute tolerance, the same in float and double
    const char* why;              // the rule that gives this result, and its source
};

// Every case, in a fixed order.
std::span<const StabilityCase> stability_cases();

// The check every backend applies: "" when `got` (the result's components, widened to double)
// is what the case documents, else what is wrong. Every component must be finite; a kSameAs
// case passes the evaluation at `expected` (as arguments) in `same_as`, compared exactly.
std::string check_result(const StabilityCase& c, const std::vector<double>& got,
                         const std::vector<double>* same_as);

// The signature a mangled callee spells: one type letter for the result and one per
// argument (f float, p point, v vector, n normal, c color, m matrix, s string); a variadic
// tail ('_') repeats the last argument letter as often as the case supplies values.
struct CaseSignature {
    std::string sl_name; // "normalize"; for "ir." operators the SL operator ("/")
    bool is_operator = false;
    char result = 'f';
    std::string arguments; // "ff", "sfffff" (as spelled, before any repetition)
    bool variadic = false;
    bool named_params = false;
};

// False (with a message) for a callee this table cannot express.
bool parse_case_signature(const std::string& builtin, CaseSignature& out, std::string& error);

// Number of numeric values one argument letter takes (0 for 's').
int value_count(char type_letter);

// The argument letters of `c` after expanding a variadic tail to the values supplied.
std::string expanded_arguments(const StabilityCase& c, const CaseSignature& sig);

// An SL surface shader `stability_case` that evaluates the case's call into the output
// parameter `result`. Numeric arguments are parameters a0, a1, … (uniform, or varying when
// `varying_args`), whose values a run sets from `args` (param_values); strings are literals.
std::string shader_source(const StabilityCase& c, bool varying_args);

// The parameter values for a run: a_k → the numbers of argument k (in `args` order).
std::vector<std::pair<std::string, std::vector<float>>>
param_values(const StabilityCase& c, const std::vector<float>& args);

} // namespace sljit::stability
