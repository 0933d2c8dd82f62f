// What lowering a shader produces besides machine code, arch-neutral: the frame layout, the
// call sites the generated code hands to C++ (call_fallback.h), the string constants.
#pragma once

#include "frontend/ir/ir.h"
#include "jit/common/frame_layout.h"
#include "jit/common/vector_ops.h"
#include "jit/group.h"
#include "jit/interp/builtins.h"

#include <deque>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace sljit::jit {

struct LightProgram;

// One argument position of a call handed to C++.
struct CallArgument {
    bool is_slot = false;        // a by-reference slot ($a) or an out slot (out $x)
    bool out = false;
    ir::SlotId slot = ir::kNoSlot;
    ir::Type type;               // a value argument: its type
    int32_t offset = 0;          // a value argument: where it was spilled in the frame
};

// A call the generated code makes through call_fallback: the interpreter's own built-in
// (or one of synthetic_builtins.h) run on the block's W lanes.
struct CallSite {
    std::string callee;
    interp::BuiltinFn<float> fn;
    std::vector<CallArgument> args; // in call order
    ir::Type result;                // void: no result
    int32_t result_offset = 0;
    int32_t mask_offset = 0;        // the lanes to run (the call's mask, else the entry mask)
    int random_site = -1;           // random(): its call-site index in ir::walk order
    bool reads_globals = false;     // CallCtx::global is used (faceforward's Ng)
    bool reads_shader = false;      // message passing: CallCtx::group, every slot
    // printf with only uniform arguments prints once per batch in the interpreter, which
    // runs every point at once: see call_fallback.cpp.
    bool uniform_print = false;
    // A call without side effects whose result does not vary by lane (IR Call, no
    // kCallVarying): with uniform arguments, a block may reuse the last block's results.
    bool pure = false;
    // texture, environment or shadow: without a texture service its result is the fill
    // value on every lane whatever the coordinates (call_memo.h).
    bool texture_lookup = false;
    // trace(), transmission(), occlusion(), indirectdiffuse(): the empty world's answer
    // (black, white, 0) on every lane whatever the rays (call_memo.h).
    bool empty_world_ray = false;
    // broadcast_run_matrix's site (a named space's matrix, once per run), not a fallback.
    bool once_per_run = false;
};

// A helper call made by a light's code inlined in the surface's: run `fn` with the light's
// frame and run state (batch_runner's light states).
struct LightCall {
    HelperFn fn = nullptr;
    uint32_t site = 0;
    uint32_t light = 0;
};

// A global of the calling shader that it has no slot for, copied from the batch each block
// (0 when the batch lacks it); `present` is a mask, all set when the batch has it.
struct StagedGlobal {
    std::string name;
    int comps = 3;
    int32_t offset = 0, present = 0;
};

// Where one numeric global of a light comes from before it runs (group_runner.cpp's
// light_globals_ in jit/interp): the illuminated position (P, Ps), the caller's slot (as the
// caller holds it now; zero when the batch lacks the variable and the caller wrote it), a
// staged batch variable, or nothing (zero: L, Cl, Ol, and what the caller cannot give).
struct LightGlobal {
    enum class Source { Position, CallerSlot, Staged, Zero };
    ir::SlotId slot = ir::kNoSlot; // the light's
    Source source = Source::Zero;
    int32_t from = 0;     // the caller's slot offset or the staged copy
    int32_t present = -1; // a mask to select with (caller slot that the caller writes), or -1
};

// A global of the caller as the lights see it: its slot, or a staged copy of the batch's
// variable with a presence mask; offset -1 when neither exists.
struct CallerGlobal {
    int32_t offset = -1;
    int32_t present = -1; // -1: always there
};

// surface(), displacement() or atmosphere() asking another stage of the group for parameter
// `param` (stage_messages.h), answered when the group compiles: `exists` with the
// parameter's type, whose assignability to the call's variable the lowering checks; then
// its value is `constant` (numbers of every element and component, or text), or is
// copied each block to `staged` from what the stage that ran before left (W lanes per
// component; a uniform parameter's value is lane 0's).
struct StageMessage {
    ir::ShaderKind source = ir::ShaderKind::Surface;
    std::string param;
    bool exists = false;
    ir::Type type;
    bool is_constant = false;
    ParamValue constant;
    int32_t staged = -1;
};

// illuminance(category, …) decided at run time: the selector's string pointer at
// `selector` against light `light`'s category (`known`, else what its last run left in
// __category); a uniform mask at `result`.
struct CategoryCheck {
    int32_t selector = 0;
    uint32_t light = 0;
    const std::string* known = nullptr;
    int32_t result = 0;
};

// One numeric slot a block copies between the batch (component-major, SoA) and the frame
// (W floats per component): a global the code can read, or an output written back.
struct BlockCopy {
    ir::SlotId slot = ir::kNoSlot;
    int32_t offset = 0;
    int comps = 1;
    bool uniform = false;  // a global read from point 0 into every lane
    float missing = 0.0f;  // a global the batch lacks: Cs and Os are (1, 1, 1)
};

// What run_program does around each block, planned once per compiled shader (immutable, so
// runs on several threads share it): the globals to read (those the code or a call can see),
// the outputs to copy back, and the frame bytes past the parameters to zero, i.e. what the
// code may read before it writes (locals start at 0); the copied globals and the entry mask
// are written whole every block instead.
struct BlockIo {
    std::vector<BlockCopy> inputs, outputs;
    std::vector<std::pair<uint32_t, uint32_t>> clears; // [begin, end) byte ranges
    bool has_loop = false;      // the loop limit can stop a run midway
    bool writes_uniform = false; // an output is a uniform global
};

struct ShaderProgram {
    ir::Function fn; // a copy: call contexts read the shader's name, kind and slot names
    FrameLayout layout;
    std::vector<CallSite> sites;
    std::deque<std::string> strings; // string constants (stable addresses)
    // Parameter initializers can run once per batch: every parameter is uniform, no
    // initializer has a side effect or a per-lane call, and the body stores no parameter.
    // Then the function that runs them also computes the body's uniform values that only
    // depend on them, on constants and on uniform globals (FrameLayout::once).
    bool init_once = false;
    // The code only runs with a live entry lane (a light inlined in its surface runs on a
    // region its caller found live), so a region of the entry mask needs no emptiness test.
    bool entry_lanes_live = false;
    BlockIo io; // batch_runner.h plan_block_io, after lowering

    // A surface compiled with its group's lights (light_program.h): the lights, whose frames
    // are nested in this shader's frame; the helper calls their inlined code makes; the
    // caller's globals staged from the batch; the frame's size with all of these.
    std::vector<LightProgram> lights;
    std::vector<LightCall> light_calls;
    std::vector<StagedGlobal> staged;
    std::vector<CategoryCheck> category_checks;
    CallerGlobal caller_I, caller_N, caller_Ng, caller_P; // R's inputs, ambient()'s position
    // Its message passing to the other stages of its group; none for a shader run alone.
    std::vector<StageMessage> stage_messages;
    uint32_t frame_bytes = 0;   // layout.total plus the lights' frames
};

// One light of a group as the surface's code runs it: the light compiled alone (its layout's
// offsets are relative to `base`), its instance parameters, and where the surface's frame
// keeps its last run (the per-position cache of jit/interp/light_set.cpp).
struct LightProgram {
    ShaderProgram program;
    ParamMap params;
    int32_t base = 0;            // its frame within the surface's
    bool ambient = false;        // no illuminate or solar: ambient() sums it
    std::optional<std::string> category; // nullopt: computed, known after a run
    ir::SlotId category_slot = ir::kNoSlot; // its string parameter __category
    bool uses_solar = false;
    size_t random_sites = 0;
    // The last run: the lanes it ran on, its position and R (cache key).
    int32_t cache_lanes = 0, cache_position = 0, cache_reflection = 0;
    std::vector<LightGlobal> globals; // how each of its globals is set before a run
};

} // namespace sljit::jit
