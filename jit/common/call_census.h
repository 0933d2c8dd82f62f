// Which calls of a compiled shader run through call_fallback (the interpreter's built-in,
// once per block) instead of inline code or a runtime kernel: what `sljit --bench` lists, so
// that a user sees why a shader runs slower than its neighbours.
#pragma once

#include "jit/common/program.h"

#include <cstdint>
#include <map>
#include <string>

namespace sljit::jit {

// callee → its call sites in the program and in the lights compiled into it, added to
// `census`. Synthetic operations ($string_eq, $solar_direction) count like built-ins.
void count_fallback_sites(const ShaderProgram& program, std::map<std::string, uint32_t>& census);

} // namespace sljit::jit
