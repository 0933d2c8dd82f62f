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

// Whether fn can run a light twice in one block: two lighting sites (illuminance,
// ambient()), or one in a loop. Else no light run is ever found in the light's cache, so
// the code keeps none.
bool lights_may_rerun(const ir::Function& fn);

// Whether fn reads L, Cl and Ol only inside illuminance bodies, where each light sets them
// first (they are read-only there).
bool light_values_only_in_bodies(const ir::Function& fn);

// What a block copies from the batch for a group, by slot id, given `seen`, the globals the
// surface's own code reads: also the slots its lights read when they run (their globals,
// R's I, N and Ng, ambient()'s P; every slot when a light's message passing reads its
// surface), but not L, Cl and Ol when they are light values only in bodies. After lowering,
// which records the lights' call sites.
void add_group_reads(const ShaderProgram& surface, std::vector<bool>& seen);

} // namespace sljit::jit
