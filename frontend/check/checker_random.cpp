// PRMan's `uniform float random()`: random() whose value goes straight into a uniform
// variable (`uniform float r = random();`, `k = 2 * random() - 1` for a uniform k) is the
// uniform form, one value for all points, instead of an error for a varying value.
#include "frontend/check/checker_impl.h"

#include "shadeops/builtins.h"

namespace sljit {

namespace {

bool is_random(const Expr& e) {
    return e.kind == ExprKind::Call && e.callee && e.callee->is_builtin() &&
           (e.callee->flags & kVaryingResult) && e.args.empty();
}

// Whether e is varying only through random() calls: every other part is uniform.
bool varies_only_by_random(const Expr& e) {
    if (!e.varying || is_random(e)) return true;
    switch (e.kind) {
    case ExprKind::Unary: case ExprKind::Binary: case ExprKind::Ternary:
    case ExprKind::Tuple: case ExprKind::Cast: case ExprKind::Index: break;
    case ExprKind::Call:
        if (!e.callee || !e.callee->is_builtin() ||
            (e.callee->flags & (kVaryingResult | kReadsGlobals | kNeedsLights | kTexture)))
            return false;
        break;
    default: return false; // a varying variable, an assignment
    }
    for (const auto& a : e.args)
        if (!varies_only_by_random(*a)) return false;
    return true;
}

void make_uniform(Expr& e) {
    if (!e.varying) return;
    e.varying = false;
    if (is_random(e)) e.uniform_random = true;
    for (auto& a : e.args) make_uniform(*a);
}

} // namespace

bool Checker::take_uniform_random(Expr& value) {
    if (!value.varying || !varies_only_by_random(value)) return false;
    make_uniform(value);
    if (function_) function_->uses_uniform_random = true;
    return true;
}

} // namespace sljit
