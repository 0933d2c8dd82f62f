// The matrices of named coordinate systems (RunOptions::spaces), shared by the interpreter's
// transforms and the JIT, which computes them once per run: both get the same bits and the
// same "unknown coordinate system" warning by construction.
#pragma once

#include "jit/interp/interpreter.h"
#include "runtime/ref/transform.h"

#include <string>
#include <vector>

namespace sljit::interp {

// The matrix from `space` to current. "current" and "camera" are the identity unless the
// options name them; an unknown space is the identity and warns into `warnings` (if given).
template <typename T>
ref::Mat4<T> space_to_current(const RunOptions& options, const std::string& space, std::vector<std::string>* warnings);

// transform(to, x)'s matrix: from current to `to`.
template <typename T>
ref::Mat4<T> current_to_space(const RunOptions& options, const std::string& to, std::vector<std::string>* warnings);

// transform(from, to, x)'s matrix. Points are row vectors: from → current → to.
template <typename T>
ref::Mat4<T> space_to_space(const RunOptions& options, const std::string& from, const std::string& to,
                            std::vector<std::string>* warnings);

} // namespace sljit::interp
