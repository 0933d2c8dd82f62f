// Walks a batch W lanes at a time through a compiled shader: globals into the block frame
// (the tail through the same W-lane frame, so nothing is read or written past the end),
// the generated functions, outputs back; interp::run's contract for everything else.
#pragma once

#include "jit/common/program.h"
#include "jit/interp/interpreter.h"
#include "sljit/batch.h"

#include <cstdint>
#include <string>
#include <vector>

namespace sljit::jit {

// A generated function: void f(uint8_t* frame, RunState* state).
using BlockFn = void (*)(uint8_t* frame, void* state);

// What every block of `program` copies and clears (ShaderProgram::io); after lowering, which
// decides the call sites.
BlockIo plan_block_io(const ShaderProgram& program);

// Runs `init` (the parameter initializers) and `body` on every block of the batch. A surface
// with lights also gives each light's initializers when they run once per batch (else null:
// they are inlined with the light's code).
std::vector<std::string> run_program(const ShaderProgram& program, BlockFn init, BlockFn body, Batch& batch,
                                     const interp::RunOptions& options, const std::vector<BlockFn>& light_inits = {});

} // namespace sljit::jit
