// The link step: specializes one compiled shader for the instance that will run it (its
// bound parameter values, the outputs anyone reads) and re-optimizes. OSL does the same by
// default, so the throughput race is only fair with it; `--no-specialize` skips it.
#pragma once

#include "frontend/ir/ir.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace sljit::link {

// A bound parameter value: 1, 3 or 16 numbers (per element, elements in order), or a string.
struct Binding {
    std::vector<float> numbers;
    std::string text;
    bool is_string = false;
};

struct LinkOptions {
    // Instance values; a uniform parameter without one folds its default when that is a
    // constant.
    std::map<std::string, Binding> params;
    // The globals and output parameters someone reads after the shader ran (the renderer's
    // AOVs, other shaders of the group); nullopt keeps them all. A write-only output not in
    // the list becomes a local, and dead-code elimination removes what only it needed.
    std::optional<std::vector<std::string>> outputs;
    // pow(x, n) with a constant integer n, |n| <= kMaxPowMultiplies, becomes multiplies.
    bool pow_to_multiplies = true;
};

inline constexpr int kMaxPowMultiplies = 16;

// What the link left out, for `sljit --bench` and `sljit ir --after link`.
struct LinkReport {
    std::vector<std::string> folded_params;   // loads replaced by the bound constant
    std::vector<std::string> dropped_outputs; // write-only outputs nobody reads
    int pow_rewrites = 0;                     // pow calls that became multiplies
    size_t insts_before = 0;
    size_t insts_after = 0;
    std::vector<std::string> errors; // a binding of the wrong size, or the verifier's findings
};

// Specializes a masked function in place. Needs: the pass pipeline ran (fn.masked).
// Guarantees: the function stays well formed (verified when `verify`), and running it with
// the bound values gives what the generic function gives, except that pow(x, n) by
// multiplies may differ from pow in the last bits (2·|n| roundings instead of one).
LinkReport link_shader(ir::Function& fn, const LinkOptions& options, bool verify = true);

// Instructions in the function (initializers included), as the report counts them.
size_t instruction_count(const ir::Function& fn);

} // namespace sljit::link
