// The lights of a group as the interpreter runs them: each light shader runs on the lanes
// entering an illuminance loop (or an ambient() call), and its result is cached per position.
#pragma once

#include "jit/interp/executor.h"

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace sljit::interp {

// What a light sees when it runs: a batch of its globals (Ps = P = the illuminated position,
// the other globals as the calling shader holds them) and the caller's reflection direction.
template <typename T> struct LightInputs {
    const Value<T>* position = nullptr;   // varying v3
    const Value<T>* reflection = nullptr; // varying v3: R for solar
    // Builds the globals batch; called only when some light has to run.
    std::function<const BasicBatch<T>&()> globals;
};

template <typename T> class LightSet {
public:
    LightSet(const RunOptions& options, GroupHooks<T>& group) : options_(options), group_(group) {}

    void add(const ir::Function& fn, const ParamMap& params);
    bool empty() const { return lights_.empty(); }

    // The non-ambient lights that match `category`, run on the lanes of `region` unless the
    // last run of that light covered those lanes at the same position and R. Throws ExecError
    // (naming the light) when a light fails.
    std::vector<const LightSample<T>*> visit(const LightInputs<T>& in, const std::string& category,
                                             const std::vector<uint8_t>& region);
    // Adds Σ Cl of the ambient lights on the lanes of `region` to `out` (a varying v3).
    void add_ambient(const LightInputs<T>& in, const std::vector<uint8_t>& region, Value<T>& out);

    std::vector<std::string> warnings; // from the lights' runs

private:
    struct Light {
        const ir::Function* fn = nullptr;
        const ParamMap* params = nullptr;
        bool ambient = false;
        std::optional<std::string> category; // nullopt: known after a run
        // The last run: its executor (its slots are the light's parameters for
        // lightsource()), inputs and result.
        std::unique_ptr<Executor<T>> ex;
        std::vector<uint8_t> lanes;
        Value<T> position, reflection;
        LightSample<T> sample;
    };

    bool covers(const Light& light, const LightInputs<T>& in, const std::vector<uint8_t>& region) const;
    const LightSample<T>& shade(Light& light, const LightInputs<T>& in, const std::vector<uint8_t>& region);

    const RunOptions& options_;
    GroupHooks<T>& group_;
    std::vector<Light> lights_;
};

extern template class LightSet<float>;
extern template class LightSet<double>;

} // namespace sljit::interp
