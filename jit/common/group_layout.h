// A surface compiled with its group's lights: the lights' programs and where everything the
// group adds lives in the surface's frame — each light's frame, its per-position cache, the
// caller's globals staged from the batch (light_program in program.h).
#pragma once

#include "jit/common/program.h"
#include "jit/group.h"

#include <string>
#include <vector>

namespace sljit::jit {

// `surface` has its fn and layout; adds the lights (each laid out for the same width) and
// sets frame_bytes. False with a message when a frame would be too large.
bool layout_group(ShaderProgram& surface, const std::vector<GroupShader>& lights, std::string& error);

} // namespace sljit::jit
