// A delta minimizer for failing programs: drops lines (and runs of lines) while the
// failure persists, so a report shows a shader of a few lines instead of a hundred.
#pragma once

#include <functional>
#include <string>

namespace sljit::randgen {

// Returns a subset of `source`'s lines, in order, for which `still_fails` holds (it holds
// for `source`). Candidates that do not compile are the predicate's business: it should
// say false for them, or the result may not compile either.
std::string minimize(const std::string& source, const std::function<bool(const std::string&)>& still_fails);

} // namespace sljit::randgen
