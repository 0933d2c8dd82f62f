// Moving one shader's data in and out of an executor: the checks before it runs, globals
// from a batch, parameter binding with overrides, and the write-back of what it produced.
#pragma once

#include "jit/interp/executor.h"

#include <string>
#include <vector>

namespace sljit::interp {

// What stops `fn` before it runs on `count` points: not masked, a built-in without
// implementation, an override of something that is not a parameter or does not fit it.
std::vector<std::string> check_shader(const ir::Function& fn, const ParamMap& params, size_t count);

// Reads each numeric global slot from the batch variable of its name (uniform ones from
// point 0): a missing P is an error, a missing Cs or Os is (1, 1, 1), any other missing
// global keeps its value (zero in a fresh executor).
template <typename T>
void load_globals(Executor<T>& ex, const BasicBatch<T>& batch, std::vector<std::string>& errors);

// The batch (or caller's) variable a global reads: a light's Ns, the lit surface's shading
// normal, is the N of the batch it runs on; every other global its own name. The JIT's inputs
// resolve the same way.
inline const std::string& batch_name_of_global(const std::string& global) {
    static const std::string kN = "N";
    return global == "Ns" ? kN : global;
}

// Runs the parameter initializers in slot order, each followed by its override. Throws
// ExecError from the initializers; override mismatches are errors.
template <typename T>
void bind_params(Executor<T>& ex, const ParamMap& params, std::vector<std::string>& errors);

// Writes the globals the shader stores (or passes as `out`, or L for illuminate/solar) and
// its numeric non-array output parameters to the batch, adding variables as needed.
template <typename T> void write_back(const Executor<T>& ex, BasicBatch<T>& batch);

// A light's inputs from the batch when it runs alone: Ps (else P) for illuminate, and
// solar's R from I, N and Ng (N when there is no Ng) when the batch has I and N.
template <typename T> void light_inputs_from_batch(Executor<T>& ex, const BasicBatch<T>& batch);

// The value of the numeric global `name` that `view`'s shader holds when it has that slot,
// else the batch's variable, else nothing (false).
template <typename T>
bool current_global(const ShaderView<T>& view, const BasicBatch<T>& batch, const char* name,
                    Value<T>& out);

} // namespace sljit::interp
