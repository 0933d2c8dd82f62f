// Path analysis for "missing return": which statements can complete normally.
#include "frontend/check/returns.h"

namespace sljit {

namespace {

bool contains_break(const Stmt& s) {
    if (s.kind == StmtKind::Break) return true;
    if (s.kind == StmtKind::Function) return false; // a nested function's own loops
    for (const auto& b : s.body)
        if (contains_break(*b)) return true;
    return false;
}

// `while (1)` and `for (;;)`: a loop only a break (or a return) leaves.
bool runs_forever(const Stmt& loop) {
    const Expr* c = loop.cond.get();
    bool always = !c || (c->kind == ExprKind::Number && c->number != 0);
    return always && !contains_break(*loop.body[0]);
}

} // namespace

bool can_complete(const Stmt& s) {
    switch (s.kind) {
    case StmtKind::Return: return false;
    case StmtKind::Block:
        for (const auto& b : s.body)
            if (!can_complete(*b)) return false;
        return true;
    case StmtKind::If:
        return s.body.size() < 2 || can_complete(*s.body[0]) || can_complete(*s.body[1]);
    case StmtKind::While:
    case StmtKind::For: return s.body.empty() || !runs_forever(s);
    default: return true;
    }
}

} // namespace sljit
