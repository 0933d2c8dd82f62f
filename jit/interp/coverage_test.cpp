// Which built-ins of shadeops/builtins.cpp the interpreter implements: every overload that
// is not an SL prelude function is either in the table or in the list of those not done yet.
#include "jit/interp/builtins.h"

#include "frontend/check/symbols.h"
#include "shadeops/builtins.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

namespace sljit::interp {
namespace {

// Not in the table, by reason. Keep in step with it: the test fails both when a name here
// gains an implementation and when a new overload has neither.
const std::set<std::string> kNotYet = {
    // derivatives: the derivatives pass (frontend/passes/derivatives.cpp) rewrites these into
    // plain IR, so they never reach the interpreter or a backend
    "Du.f.f", "Du.c.c", "Du.p.p", "Du.v.v", "Du.n.n", "Dv.f.f", "Dv.c.c", "Dv.p.p", "Dv.v.v",
    "Dv.n.n", "Deriv.f.ff", "Deriv.c.cf", "Deriv.p.pf", "Deriv.v.vf", "Deriv.n.nf", "area.f.p",
    "calculatenormal.n.p", "filterstep.f.ff_p",
};

TEST(Coverage, EveryBuiltinIsImplementedOrListed) {
    const auto& table = builtin_table<float>();
    std::vector<std::string> missing, stale;
    size_t checked = 0;
    for (const auto& [name, overloads] : builtin_overloads())
        for (const Overload& o : overloads) {
            if (o.flags & kPrelude) continue;
            ++checked;
            bool have = table.count(o.mangled) > 0, listed = kNotYet.count(o.mangled) > 0;
            if (!have && !listed) missing.push_back(o.mangled);
            if (have && listed) stale.push_back(o.mangled);
        }
    std::sort(missing.begin(), missing.end());
    std::string m, s;
    for (auto& x : missing) m += " " + x;
    for (auto& x : stale) s += " " + x;
    EXPECT_GT(checked, 200u); // 220 when written
    EXPECT_TRUE(missing.empty()) << "neither implemented nor listed:" << m;
    EXPECT_TRUE(stale.empty()) << "implemented but listed as not yet:" << s;
}

} // namespace
} // namespace sljit::interp
