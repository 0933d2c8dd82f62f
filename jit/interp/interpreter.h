// The reference interpreter: runs one masked ir::Function on a batch of shading points, in
// float or in double precision; every backend is tested against it (DESIGN.md).
#pragma once

#include "frontend/ir/ir.h"
#include "jit/group.h"
#include "sljit/batch.h"
#include "sljit/texture.h"

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace sljit::interp {

// Parameter overrides (jit/group.h): numbers or a string, one value or one per point.
using ParamValue = sljit::ParamValue;

struct RunOptions {
    // name → value, applied after the parameter's own initializer (so later defaults that
    // read the parameter see the override). run() only: a group's shaders carry their own.
    ParamMap params;
    // Named spaces: name → the 4×4 matrix (row-major, RenderMan's row-vector convention)
    // from that space to "current". "current" and "camera" are the identity unless given.
    std::map<std::string, std::array<float, 16>> spaces;
    // random() hashes (seed, first_point_index + lane, call site, count): the call site is
    // the index of the call among the function's random() calls in ir::walk order
    // (initializers, then the body), the count how many times that site already ran on the
    // point in this run (runtime/ref/noise.h random_value).
    uint32_t seed = 0;                  // random()'s render seed
    uint32_t first_point_index = 0;     // random()'s index of the batch's point 0
    std::string* print_output = nullptr; // printf's text goes here; null: stdout
    std::vector<std::string>* warnings = nullptr; // run-time warnings (unknown spline basis…)
    uint64_t max_loop_iterations = 1u << 24; // per loop execution; beyond it run() fails
    // texture/environment/shadow/textureinfo; null: each name warns once and gives the fill.
    const TextureService* textures = nullptr;
};

// Runs `fn` (after the pass pipeline: fn.masked) on every point of the batch.
//
// Globals: each global slot is read from the batch variable of the same name at entry
// (uniform globals from point 0). A missing P is an error; a missing Cs or Os defaults to
// (1, 1, 1); every other missing global is 0. Globals the shader stores (or passes as `out`)
// are written back at exit, the variable added when missing.
// Lights: a light run alone takes Ps from the batch's Ps, else its P, and solar()'s R from
// the batch's I and N (R = normalize(reflect(I, faceforward(normalize(N), I)))); L is written
// back. A surface run alone has no lights: its illuminance bodies run zero times.
// Message passing: surface(), displacement(), atmosphere() see the shader itself in its role.
// Arrays: load.elem/store.elem indices are truncated toward zero and clamped to
// [0, N − 1] (NaN gives 0), as IR.md says; comp/setcomp clamp their indices the same way.
// Parameters: initializers run in slot order, each followed by its RunOptions::params
// override; numeric output parameters (not arrays) are written to the batch under their names.
// Returns the error messages; empty means the run succeeded. Errors found before executing
// (a missing built-in, an unmasked function) leave the batch untouched.
std::vector<std::string> run(const ir::Function& fn, Batch& batch, const RunOptions& options);
std::vector<std::string> run(const ir::Function& fn, BatchD& batch, const RunOptions& options);

// Runs a shader group on the batch with run()'s conventions: displacement, then surface, then
// atmosphere, each reading the globals the one before wrote back. The surface's illuminance
// loops run the group's lights on the lanes entering the loop, with Ps = the loop's position,
// and see L (from the surface to the light), Cl and Ol for each light that reaches a lane
// (jit/interp/README.md has the details). Each shader's overrides come from the group;
// options.params must be empty.
std::vector<std::string> run_group(const Group& group, Batch& batch, const RunOptions& options);
std::vector<std::string> run_group(const Group& group, BatchD& batch, const RunOptions& options);

// The callees of `fn` (initializers included) that the interpreter has no implementation
// for, each once, in order of first use.
std::vector<std::string> missing_builtins(const ir::Function& fn);

} // namespace sljit::interp
