// PRMan's uniform random() (checker_random.cpp marks the calls): one value for all points,
// fresh at each call. The value is cellnoise of the lattice point (call site, run count):
// a hash of which call it is and of how many uniform random() calls ran before it in this
// invocation, so every backend, batch size and thread count gives the same numbers.
#include "frontend/lower/lower_impl.h"

namespace sljit {

using ir::ValueId;

// The run count lives in one uniform local, zeroed where the body starts (the checker notes
// which functions reach a uniform random(), through their calls too).
void Lowering::begin_uniform_random() {
    if (!shader_.uses_uniform_random) return;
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
