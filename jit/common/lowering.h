// IR → vector ops: lowers one masked ir::Function onto a VectorOps emitter, W lanes of one
// block at a time. Values become virtual registers, slots live in the block frame, uniform
// control flow becomes branches, calls go inline (inline_builtins.cpp) or to C++.
#pragma once

#include "jit/common/program.h"
#include "jit/common/vector_ops.h"
#include "runtime/simd/kernels.h"

#include <array>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace sljit::jit {

class Lowering {
public:
    // program.fn and program.layout are set; lowering adds call sites and strings.
    // kernels: the runtime/simd target whose kernels the calls may use (W lanes);
    // approximate_math: also the SLEEF ones, within their ULP bounds (runtime/ABI.md).
    Lowering(ShaderProgram& program, VectorOps& ops, rt::Target kernels, bool approximate_math = false);

    // Each emits one function `void f(uint8_t* frame, RunState* state)`: every parameter
    // initializer in slot order, each followed by its override, then the body's values that
    // run once per batch (FrameLayout::once); then the body, which loads those.
    void lower_init();
    void lower_body();

    // What went wrong (IR the verifier would reject); empty when fine.
    const std::vector<std::string>& errors() const { return errors_; }

private:
    // An SSA value: numeric components, a mask, or a string pointer. Constants stay
    // immediate and are materialized at each use (no register lives across calls for them).
    struct ValueRegs {
        ir::Kind kind = ir::Kind::Void;
        ir::Type type;
        bool is_const = false;
        bool is_entry = false; // mask.entry: the block's live lanes
        std::array<float, 16> constant{};
        bool const_bool = false;
        const std::string* const_string = nullptr;
        std::vector<Vec> comps;
        Mask mask;
        Ptr ptr;
    };
    struct LoopLabels {
        Label step, end;
    };

    // lowering.cpp: values and pure operators
    void lower_region(const ir::Region& r);
    void lower_inst(const ir::Inst& inst);
    // The once-per-batch part of the body, each copy stored where the block code loads it.
    void lower_once_values();
    // In the block code: true when `inst` is a value computed once per batch, now loaded
    // from its copy (or not needed here).
    bool lower_once_in_block(const ir::Inst& inst);
    void lower_pure(const ir::Inst& inst);
    void lower_equal(const ir::Inst& inst);
    ValueRegs& def(const ir::Inst& inst);
    Vec comp(ir::ValueId v, int c);
    Mask mask(ir::ValueId v);
    Ptr ptr(ir::ValueId v);
    const ValueRegs& regs(ir::ValueId v);
    void set_vecs(const ir::Inst& inst, std::vector<Vec> comps);
    Mask entry_mask();
    void fail(const std::string& message);

    // lower_memory.cpp: slots
    void lower_load(const ir::Inst& inst);
    void lower_store(const ir::Inst& inst);
    void lower_load_elem(const ir::Inst& inst);
    void lower_store_elem(const ir::Inst& inst);
    // The mask a store to `slot` honours: invalid for none (uniform slot, or no mask).
    Mask store_mask(const ir::Inst& inst, const ir::Slot& slot);
    // A numeric slot's components stored whole, or on the lanes of `m` when it is valid.
    void store_slot(ir::SlotId slot, const std::vector<Vec>& comps, Mask m);

    // lower_control.cpp: structured control flow and lighting regions
    void lower_if(const ir::Inst& inst);
    void lower_loop(const ir::Inst& inst);
    void lower_lighting(const ir::Inst& inst);

    // lower_lights.cpp: a group's lights (ShaderProgram::lights) in illuminance, ambient()
    // and lightsource()
    void lower_illuminance(const ir::Inst& inst);
    bool lower_group_call(const ir::Inst& inst); // true when it lowered the call
    void lower_lightsource(const ir::Inst& inst);
    void lower_ambient(const ir::Inst& inst);
    // Light l's code on `region` at `position` (and R when it is part of the cache key);
    // region_live: the caller branched past it when no lane is live.
    void run_light(uint32_t l, const std::vector<Vec>& position, const std::vector<Vec>& reflection, Mask region,
                   bool region_live);
    std::vector<Vec> reflection_for_lights();
    // solar(axis, angle)'s L: inline when the angle is a constant (light_geometry_ops.h), else
    // the interpreter's formula on `lanes`. The cone test of illuminate and illuminance:
    // inline, with the angle's cosine computed at compile time when it is a constant.
    std::vector<Vec> solar_light_direction(const std::vector<Vec>& reflection, ir::ValueId axis, ir::ValueId angle,
                                           Mask lanes);
    Mask in_light_cone(const std::vector<Vec>& dir, ir::ValueId axis, ir::ValueId angle);
    Vec cone_cosine(ir::ValueId angle); // interp::in_cone's cosine of a cone's angle
    // Whether fn reads L, Cl or Ol only inside illuminance bodies.
    static bool light_values_read_in_bodies_only(const ir::Function& fn);
    // Whether light l matches the selector (uniform); `known`: its category when fixed.
    Mask check_category(Ptr selector, uint32_t light, const std::string* known);

    // lower_calls.cpp: built-in calls
    void lower_call(const ir::Inst& inst);
    // Spills the operands to scratch, calls `site` through call_fallback, reloads the result.
    void emit_fallback(const ir::Inst& inst, CallSite site);
    void spill_value(ir::ValueId v, ir::Type t, int32_t offset);
    // A call to a synthetic built-in on varying arguments given as registers; returns the
    // frame offset of its result.
    struct SyntheticArg {
        ir::Kind kind;
        std::vector<Vec> comps;
    };
    int32_t emit_synthetic(CallSite site, const std::vector<SyntheticArg>& args, ir::Kind result, Mask lanes);
    void reload_result(const ir::Inst& inst, int32_t offset);
    // A pure call with a runtime kernel (runtime/simd/kernels.h): true when emitted.
    bool lower_kernel_call(const ir::Inst& inst);
    // noise(P) (pnoise(P, period)) grouped with one or two later independent calls of the same
    // of its region in one noise2/noise3 (pnoise2/pnoise3) kernel call (fBm octaves): the
    // partners' arguments computed ahead, their results too.
    bool lower_noise_pair(const ir::Inst& inst);
    // transform/vtransform/ntransform to a space, or from one to another, named by
    // constants: the matrix once per run (broadcast_run_matrix), then the matrix form's kernel.
    bool lower_space_transform(const ir::Inst& inst);
    // spline with knots as arguments and a basis known now: the runtime's spline kernel.
    bool lower_spline_kernel(const ir::Inst& inst);
    // filterstep(edge, s1, s2, ["filter", name,] ["width", w]) with constant parameter names
    // and filter: the runtime's filterstep kernel.
    bool lower_filterstep_kernel(const ir::Inst& inst);
    // surface(), displacement() or atmosphere() asking another kind of shader: the group's
    // answer (ShaderProgram::stage_messages, stage_messages.h), else, outside a light, 0 with
    // the variable unchanged, as the interpreter gives for an absent shader or parameter.
    bool lower_stage_message(const ir::Inst& inst);
    // inline_builtins.cpp: true when the callee was emitted inline.
    bool lower_inline_builtin(const ir::Inst& inst);
    bool lower_fresnel(const ir::Inst& inst);
    // Geometry built-ins composed of inline arithmetic (inline_geometry.cpp): ptlined.
    bool lower_inline_geometry(const ir::Inst& inst);
    // ctransform to rgb from rgb or hsv named by constants (inline_color.cpp).
    bool lower_inline_color(const ir::Inst& inst);
    // normalize() of a light's L inside its illuminance body: the unit L the cone test
    // computed (lower_illuminance), the same bits. True when it answered the call.
    bool lower_known_unit(const ir::Inst& inst);
    // A load of L, Cl or Ol in that body read in place (lower_lights.cpp). True when it answered it.
    bool lower_light_value_load(const ir::Inst& inst);

    ShaderProgram& program_;
    const ir::Function& fn_;
    const FrameLayout& layout_;
    VectorOps& ops_;
    rt::Target kernel_target_;
    bool approximate_math_;
    std::vector<ValueRegs> values_;
    bool block_code_ = false;    // lowering the body, which the once-per-batch values leave
    std::vector<LoopLabels> loops_;
    std::vector<Label> fnblock_ends_;
    Mask light_mask_;            // mask.light of the lighting body being lowered
    int current_light_ = -1;     // the light whose illuminance body is being lowered
    // In that body: the registers of the light's L and of normalize(L), when its cone test
    // computed it (before the body, so it is valid everywhere in it).
    std::vector<Vec> light_dir_, unit_light_dir_;
    // L, Cl and Ol are read only inside illuminance bodies (on the lanes each light sets),
    // so illuminance may store them on every lane.
    bool light_values_local_ = false;
    // In the body: L, Cl and Ol are read where the light left them (lower_light_value_load).
    bool light_values_in_place_ = false;
    ir::ValueId cond_ = ir::kNoValue; // operand of the last `cond`
    Label loop_limit_;           // reached when a loop runs too long
    bool uses_loop_limit_ = false;
    // random(): the interpreter's call-site index (ir::walk order, lighting bodies included).
    std::unordered_map<const ir::Inst*, int> random_sites_;
    // lower_noise_pair: each first call's partners and the instructions between them that the
    // partners' arguments need (found on first use). What went ahead is skipped once, in its
    // place: a region lowered again (an illuminance body, once per light) pairs again.
    struct NoisePair {
        std::vector<const ir::Inst*> partners; // one or two, in order
        std::vector<const ir::Inst*> ahead;
    };
    std::unordered_map<const ir::Inst*, NoisePair> noise_pairs_;
    bool noise_pairs_found_ = false;
    std::unordered_set<const ir::Inst*> lowered_ahead_;
    std::vector<std::string> errors_;
};

} // namespace sljit::jit
