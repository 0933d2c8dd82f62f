// Writes to function parameters that take their argument's detail (polymorphic ones): the
// facts the lowering needs to copy such a parameter into a uniform local when its call
// passes uniform values, so `uniform float k = inc(1)` stays uniform, and the facts that
// make such a call's result varying whatever its arguments are.
#include "frontend/check/checker_impl.h"

#include <algorithm>

namespace sljit {

namespace {

void add_source(std::vector<const Symbol*>& out, const Symbol* s) {
    if (std::find(out.begin(), out.end(), s) == out.end()) out.push_back(s);
}

void collect_polymorphic(const Expr& e, std::vector<const Symbol*>& out) {
    if (e.kind == ExprKind::Ident && e.symbol && e.symbol->polymorphic) add_source(out, e.symbol);
    // A nested function reads its enclosing function's parameters through its externs.
    if (e.kind == ExprKind::Call && e.callee && e.callee->user)
        for (const Symbol* x : e.callee->user->externs)
            if (x->polymorphic) add_source(out, x);
    for (const auto& a : e.args) collect_polymorphic(*a, out);
}

void collect_polymorphic(const Stmt& s, std::vector<const Symbol*>& out) {
    for (const ExprPtr* e : {&s.expr, &s.cond, &s.init, &s.step})
        if (*e) collect_polymorphic(**e, out);
    for (const auto& a : s.args) collect_polymorphic(*a, out);
    for (const VarDecl& d : s.decls)
        if (d.init) collect_polymorphic(*d.init, out);
    for (const auto& b : s.body) collect_polymorphic(*b, out);
}

void mark_written_varying(Symbol& s) {
    s.written_varying = true;
    if (s.owner) s.owner->writes_params_varying = true;
}

} // namespace

void Checker::note_param_write(Symbol& s, const Expr& value) {
    if (value.varying || varying_depth_ > s.varying_depth) mark_written_varying(s);
    std::vector<const Symbol*> sources;
    collect_polymorphic(value, sources);
    for (const Expr* c : conditions_) collect_polymorphic(*c, sources);
    for (const Symbol* src : sources)
        if (src != &s) add_source(s.write_sources, src);
    for (LoopFrame& loop : loops_) loop.written.push_back(&s);
}

void Checker::note_varying_control() {
    if (function_) function_->has_varying_control = true;
    for (LoopFrame& loop : loops_) loop.varying = true;
}

// A loop runs its body again after any of its conditions, so a parameter written anywhere
// in it depends on every condition of it: some lanes may leave it earlier than others.
void Checker::end_loop_frame(const Stmt& loop) {
    LoopFrame frame = std::move(loops_.back());
    loops_.pop_back();
    if (frame.written.empty()) return;
    std::vector<const Symbol*> sources;
    collect_polymorphic(loop, sources);
    for (Symbol* s : frame.written) {
        if (frame.varying) mark_written_varying(*s);
        for (const Symbol* src : sources)
            if (src != s) add_source(s->write_sources, src);
    }
}

} // namespace sljit
