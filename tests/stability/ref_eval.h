// Evaluates a stability case's callee with the scalar reference built-ins (runtime/ref), in
// float or double: what every backend's result is held to.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "tests/stability/cases.h"

namespace sljit::stability {

// The result components of c.builtin applied to `args` (c.args, or a kSameAs case's
// alternative arguments; each number converted to T), or nothing with `error` set when the
// callee has no reference here.
template <typename T>
std::optional<std::vector<T>> eval_ref(const StabilityCase& c, const std::vector<float>& args,
                                       std::string& error);

} // namespace sljit::stability
