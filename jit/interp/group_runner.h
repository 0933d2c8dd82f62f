// Runs the shaders of a group on one batch in order, and answers their questions about the
// group: the other shaders' parameters, the lights of an illuminance loop, ambient light.
#pragma once

#include "jit/interp/light_set.h"

#include <memory>
#include <string>
#include <vector>

namespace sljit::interp {

template <typename T> class GroupRunner final : public GroupHooks<T> {
public:
    GroupRunner(BasicBatch<T>& batch, const RunOptions& options)
        : batch_(batch), options_(options), lights_(options, *this) {}

    // Shaders that run on the batch, in the order added (displacement, surface, atmosphere;
    // or one shader of any kind run alone). They must outlive the runner.
    void add_stage(const ir::Function& fn, const ParamMap& params);
    void add_light(const ir::Function& fn, const ParamMap& params);

    // Checks every shader, binds the parameters of the stages (so that a shader that has not
    // run yet shows its bound values), then runs the stages, each reading the globals the
    // one before wrote back and writing its own. Returns the errors; empty: success.
    std::vector<std::string> run();

    ShaderView<T> shader(ir::ShaderKind kind) const override;
    std::vector<const LightSample<T>*> lights(const ShaderView<T>& caller, const Value<T>& position,
                                              const std::string& category,
                                              const std::vector<uint8_t>& region) override;
    void ambient(const ShaderView<T>& caller, const std::vector<uint8_t>& region,
                 Value<T>& out) override;

private:
    struct Stage {
        const ir::Function* fn = nullptr;
        const ParamMap* params = nullptr;
        std::unique_ptr<Executor<T>> ex;
    };
    struct Light {
        const ir::Function* fn = nullptr;
        const ParamMap* params = nullptr;
    };

    // The inputs of the lights for `caller` at `position`: R from the caller's I and N, the
    // globals batch built on demand into light_globals_.
    LightInputs<T> light_inputs(const ShaderView<T>& caller, const Value<T>& position);
    bool bind(Stage& stage, std::vector<std::string>& errors);

    BasicBatch<T>& batch_;
    const RunOptions& options_;
    std::vector<Stage> stages_;
    std::vector<Light> light_list_;
    LightSet<T> lights_;
    // Per lights()/ambient() call: the caller's R, its position, the lights' globals.
    Value<T> reflection_, position_;
    BasicBatch<T> light_globals_;
    bool light_globals_ready_ = false;
};

extern template class GroupRunner<float>;
extern template class GroupRunner<double>;

} // namespace sljit::interp
