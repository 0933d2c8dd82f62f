// Every IR -> IR pass, one file each. Each returns whether it changed the function.
// The order they run in is in pipeline.cpp; what each needs and guarantees is noted
// above its run_ function.
#pragma once

#include "frontend/ir/ir.h"

namespace sljit::passes {

bool run_derivatives(ir::Function& fn); // derivatives*.cpp: Du, Dv, area, … as plain IR
bool run_fold(ir::Function& fn);       // fold.cpp: constant folding, constant branches
bool run_cse(ir::Function& fn);        // cse.cpp: common subexpressions, by region scope
bool run_dce(ir::Function& fn);        // dce.cpp: unused values, dead stores, empty regions
bool run_uniformity(ir::Function& fn); // uniformity.cpp: uniform/varying analysis
bool run_hoist(ir::Function& fn);      // hoist.cpp: uniform values out of varying loops
bool run_mask(ir::Function& fn);       // mask.cpp: varying control flow to lane masks

} // namespace sljit::passes
