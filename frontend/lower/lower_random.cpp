// PRMan's uniform random() (checker_random.cpp marks the calls): one value for all points,
// fresh at each call. The value is cellnoise of the lattice point (call site, run count):
// a hash of which call it is and of how many uniform random() calls ran before it in this
// invocation, so every backend, batch size and thread count gives the same numbers.
#include "frontend/lower/lower_impl.h"

#include <unordered_set>

namespace sljit {

using ir::ValueId;

namespace {

struct UniformRandomScan {
    std::unordered_set<const FunctionDecl*> seen;

    bool in(const Expr& e) {
        if (e.uniform_random) return true;
        if (e.kind == ExprKind::Call && e.callee && e.callee->user &&
            seen.insert(e.callee->user).second && e.callee->user->body &&
            in(*e.callee->user->body))
            return true;
        for (const auto& a : e.args)
            if (in(*a)) return true;
        return false;
    }

    bool in(const Stmt& s) {
        for (const ExprPtr* e : {&s.expr, &s.cond, &s.init, &s.step})
            if (*e && in(**e)) return true;
        for (const auto& a : s.args)
            if (in(*a)) return true;
        for (const VarDecl& d : s.decls)
            if (d.init && in(*d.init)) return true;
        for (const auto& b : s.body)
            if (in(*b)) return true;
        return false;
    }
};

} // namespace

// The run count lives in one uniform local, zeroed where the body starts.
void Lowering::begin_uniform_random(const Stmt& body) {
    if (!UniformRandomScan().in(body)) return;
    random_count_ = b_.local("random.count", ir::uniform(ir::Kind::F32));
    b_.store(random_count_, b_.constant_f(0));
}

ValueId Lowering::lower_uniform_random(const Expr& e) {
    ValueId site = b_.constant_f(static_cast<float>(uniform_random_sites_++));
    ValueId count = b_.constant_f(0);
    // A default value runs before the body: count 0. Under a varying if a uniform store is
    // not allowed, so such a call keeps the count it finds (fresh per site, not per run).
    if (random_count_ != ir::kNoSlot && !in_param_init_) {
        count = b_.load(random_count_);
        if (varying_if_depth_ == 0) b_.store(random_count_, b_.fadd(count, b_.constant_f(1)));
    }
    ValueId key = b_.make3(site, count, b_.constant_f(0));
    std::string callee = "cellnoise." + type_code(e.callee->sig.return_type) + ".p";
    return b_.call(ir::uniform(ir_type(e.callee->sig.return_type, false).kind), callee, {key});
}

} // namespace sljit
