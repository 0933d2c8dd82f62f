// Whether control can fall off the end of a function body without a return: the checker
// warns about it in a non-void function, and the lowering then gives the result 0.
#pragma once

#include "frontend/syntax/ast.h"

namespace sljit {

// True when some path through `s` reaches its end: the path analysis of a C compiler,
// without evaluating conditions (except a loop written to run forever, `while (1)`).
bool can_complete(const Stmt& s);

} // namespace sljit
