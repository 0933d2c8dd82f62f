// The type checker: resolves names and overloads, types every expression, decides what is
// uniform and what varying, and reports SL's errors and warnings.
#pragma once

#include "frontend/syntax/ast.h"
#include "frontend/diagnostics.h"
#include "frontend/check/symbols.h"

#include <memory>
#include <vector>

namespace sljit {

// A checked program: the AST (annotated in place) and the symbols and overloads it refers to.
struct Program {
    TranslationUnit prelude; // shadeops/prelude.sl: ambient, diffuse, specular, phong, …
    TranslationUnit unit;
    std::vector<std::unique_ptr<Symbol>> symbols;
    std::vector<std::unique_ptr<Overload>> user_functions;
    std::vector<FunctionDecl*> shaders; // the shader definitions of `unit`, in order
};

// Checks `program.prelude` then `program.unit`. Returns false when there were errors.
bool check(Program& program, Diagnostics& diags);

// Checks `prelude.prelude` whole, every function as if called (a prelude body does not
// depend on its caller), so that compilations can share it: check(program, diags, prelude).
bool check_prelude(Program& prelude, Diagnostics& diags);
// Checks `program.unit` against a prelude checked by check_prelude, which it only reads
// (threads may share it); `program.prelude` stays empty.
bool check(Program& program, Diagnostics& diags, Program& checked_prelude);

} // namespace sljit
