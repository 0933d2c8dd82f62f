// From command-line settings to the link step: `--set` values become bindings, `--vars`
// the outputs kept; and the one-line account of what the link left out.
#pragma once

#include "frontend/link/link.h"
#include "jit/group.h"
#include "jit/interp/interpreter.h"

#include <map>
#include <string>
#include <vector>

namespace sljit::cli {

// Bindings from typed parameter values (those `parse_param_value` made). Varying and output
// parameters are left to the run: the link folds only uniform inputs.
link::LinkOptions link_options(const ir::Function& fn,
                               const std::map<std::string, interp::ParamValue>& params,
                               const std::vector<std::string>* outputs);

// Links `fn` for `params`, keeping `outputs` (null: every output); prints the errors after
// `command` and returns false when there are any. `report`, when given, receives the account.
bool link_shader_for(ir::Function& fn, const std::map<std::string, interp::ParamValue>& params,
                     const std::vector<std::string>* outputs, const char* command,
                     link::LinkReport* report = nullptr);

// Links every shader of a group for its own instance values. Every output stays: another
// member of the group may read it by message passing.
bool link_group(Group& group, const char* command);

// What the renderer reads after a shader of this kind ran: Ci, Oi for surfaces and volumes,
// P and N for displacements, Cl, Ol (and L) for lights.
std::vector<std::string> default_outputs(ir::ShaderKind kind);

// "folded Kd, Ks; dropped Oi; 1 pow as multiplies; 57 -> 40 instructions".
std::string describe(const link::LinkReport& r);

} // namespace sljit::cli
