// The C++ side of calls from generated code: run a built-in of the interpreter on the W
// lanes of a block, give a matrix computed once per run, apply a parameter override, report
// a runaway loop.
#pragma once

#include <cstdint>

namespace sljit::jit {

// site: index into ShaderProgram::sites. Reads the arguments the lowering spilled into the
// frame's scratch (and the slots passed by reference), runs the built-in with the call's
// lanes, writes the result to scratch and `out` slots back into the frame.
void call_fallback(uint8_t* frame, void* state, uint32_t site);
// site: a call site whose built-in gives a uniform matrix that depends on the run's options
// only (a named space's). Computed at the run's first call, then written to the W lanes of
// each of its 16 components at the site's result_offset, as a matrix kernel reads it.
void broadcast_run_matrix(uint8_t* frame, void* state, uint32_t site);
// site: a parameter's slot id. Applies RunOptions::params[name] to the frame, if given.
void apply_param_override(uint8_t* frame, void* state, uint32_t slot);
// A loop ran more than max_loop_iterations: remembered; the generated code then returns.
void loop_limit_reached(uint8_t* frame, void* state, uint32_t unused);

} // namespace sljit::jit
