// The C++ side of a group's lights in the surface's generated code: the calls the inlined
// light code makes (with the light's frame and run state), a category known only at run
// time, random() counters that start afresh with each light run.
#pragma once

#include "jit/interp/group_hooks.h"

#include <cstdint>
#include <memory>

namespace sljit::jit {

struct RunState;

// What a light's surface(), displacement() and atmosphere() find: its caller as it is now
// (the caller's frame is light.caller_frame during the light's run); no lights.
std::unique_ptr<interp::GroupHooks<float>> caller_view(RunState& caller, const RunState& light);

// Moves a light's errors, loop-limit stop and warnings (each once) to the surface's state.
void take_light_messages(RunState& surface, RunState& light);

// call: index into ShaderProgram::light_calls. Runs that helper on the light's frame with
// its run state, then hands the light's errors and warnings to the surface's state.
void light_call(uint8_t* frame, void* state, uint32_t call);
// check: index into ShaderProgram::category_checks.
void category_check(uint8_t* frame, void* state, uint32_t check);
// Through light_call: the light's random() counts of the block's points back to 0, as each
// run of a light in the interpreter is a fresh executor.
void reset_light_random(uint8_t* frame, void* state, uint32_t unused);

} // namespace sljit::jit
