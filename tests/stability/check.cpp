// The one check every backend applies to a stability case's result (see cases.h).
#include "tests/stability/cases.h"

#include <cmath>
#include <sstream>

namespace sljit::stability {

std::string check_result(const StabilityCase& c, const std::vector<double>& got,
                         const std::vector<double>* same_as) {
    std::ostringstream why;
    why.precision(9);
    for (size_t k = 0; k < got.size(); ++k) {
        const double g = got[k];
        if (!std::isfinite(g)) {
            why << "component " << k << " is " << g << ", the table promises a number; ";
            continue;
        }
        switch (c.expect) {
        case Expect::kValues:
            if (k >= c.expected.size() || !(std::fabs(g - c.expected[k]) <= c.tol))
                why << "component " << k << " is " << g << ", want "
                    << (k < c.expected.size() ? c.expected[k] : NAN) << " ± " << c.tol << "; ";
            break;
        case Expect::kInRange:
            if (!(g >= c.expected[0] && g <= c.expected[1]))
                why << "component " << k << " is " << g << ", outside [" << c.expected[0] << ", "
                    << c.expected[1] << "]; ";
            break;
        case Expect::kSameAs:
            if (!same_as || k >= same_as->size() || !(g == (*same_as)[k]))
                why << "component " << k << " is " << g
                    << ", the same call at the reference arguments gives "
                    << (same_as && k < same_as->size() ? (*same_as)[k] : NAN) << "; ";
            break;
        }
    }
    if (c.expect == Expect::kValues && got.size() != c.expected.size())
        why << got.size() << " components, the table has " << c.expected.size() << "; ";
    return why.str();
}

} // namespace sljit::stability
