// Executes the regions of one masked function over a batch: values, slots, structured
// control flow, masked stores and calls. run() (interpreter.cpp) sets it up and reads it out.
#pragma once

#include "jit/interp/builtins.h"
#include "jit/interp/group_hooks.h"
#include "jit/interp/value.h"

#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

namespace sljit::interp {

// A failure during execution (loop limit, malformed IR the verifier would reject).
struct ExecError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

template <typename T> class Executor {
public:
    Executor(const ir::Function& fn, uint32_t lanes, const RunOptions& options);

    // Slot storage, initialised to zero by type; run() fills globals and params.
    std::vector<Value<T>> slots;
    std::vector<std::string> warnings;
    // The group this shader runs in (message passing, lights); null: none.
    GroupHooks<T>* group = nullptr;
    // Inputs of a light's illuminate and solar: Ps (L = Ps - from; filled by the caller,
    // since a light's IR declares Ps only when the shader reads it) and the surface's
    // reflection direction R (solar's L is -R; zero when unknown).
    Value<T> surface_point;
    Value<T> reflection;
    // What a light's illuminate and solar bodies set: L (light to surface) on the lanes each
    // lit, and those lanes.
    Value<T> light_dir;
    std::vector<uint8_t> lit;

    // The lanes the invocation runs (mask.entry, and what unmasked stores and calls write):
    // every lane unless set; a light runs on the lanes entering an illuminance loop.
    void set_entry(std::vector<uint8_t> lanes);
    // Runs parameter initializer of slot s (its own region).
    void run_init(ir::SlotId s);
    // Runs the body.
    void run_body();
    const ir::Function& function() const { return fn_; }
    ShaderView<T> view() const { return {&fn_, &slots}; }
    uint32_t lanes() const { return lanes_; }

private:
    // How a region ended: normally, or by an escape still travelling outward.
    enum class Flow { Next, Break, Continue, FnRet, Return };
    struct Exit {
        Flow flow = Flow::Next;
        int depth = 0; // break/continue: loops still to leave
    };

    Exit exec(const ir::Region& r);
    Exit exec_loop(const ir::Inst& inst);
    void exec_lighting(const ir::Inst& inst);    // executor_lighting.cpp
    void exec_illuminance(const ir::Inst& inst); // executor_lighting.cpp
    void exec_emission(const ir::Inst& inst);    // illuminate, solar: executor_lighting.cpp
    void exec_call(const ir::Inst& inst);
    void exec_store(const ir::Inst& inst);
    void exec_load(const ir::Inst& inst);
    void exec_const(const ir::Inst& inst);
    Value<T>& def(const ir::Inst& inst); // the result value, initialised by type
    const Value<T>& val(ir::ValueId id) const;
    // The lanes of an instruction's `mask %m` operand: null for none (or a uniform true);
    // masked_off() says whether the mask is a uniform false, which runs nothing.
    LaneMask mask_of(const ir::Inst& inst) const;
    // The lanes an instruction writes: its mask, else the entry lanes when they are not all
    // (null: every lane).
    LaneMask run_mask(const ir::Inst& inst) const;
    bool masked_off(const ir::Inst& inst) const;
    uint32_t elem_index(const Value<T>& slot, const Value<T>& index, uint32_t lane) const;

    const ir::Function& fn_;
    uint32_t lanes_;
    const RunOptions& options_;
    const BuiltinTable<T>& table_;
    std::vector<Value<T>> values_;
    std::vector<uint8_t> entry_;      // mask.entry
    bool partial_entry_ = false;      // some lane of the batch is not in entry_
    std::vector<uint8_t> light_mask_; // mask.light of the running lighting body
    const LightSample<T>* current_light_ = nullptr; // the light of the running illuminance body
    bool cond_ = false;               // the operand of the last `cond`
    // random(): a call-site id per call instruction (pre-order index among random calls)
    // and, per site, how many times it ran on each lane.
    std::unordered_map<const ir::Inst*, uint32_t> sites_;
    std::vector<std::vector<uint32_t>> site_counts_;
};

extern template class Executor<float>;
extern template class Executor<double>;

} // namespace sljit::interp
