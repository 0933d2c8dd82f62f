// run() and run_group(): a single shader is a group of one stage; a group adds its shaders
// in pipeline order and its lights.
#include "jit/interp/interpreter.h"

#include "jit/interp/group_runner.h"

#include <set>

namespace sljit::interp {

namespace {

template <typename T>
std::vector<std::string> run_one(const ir::Function& fn, BasicBatch<T>& batch, const RunOptions& opts) {
    GroupRunner<T> runner(batch, opts);
    runner.add_stage(fn, opts.params);
    return runner.run();
}

template <typename T>
std::vector<std::string> run_group_t(const Group& group, BasicBatch<T>& batch, const RunOptions& opts) {
    std::vector<std::string> errors = check_group(group);
    if (!opts.params.empty())
        errors.push_back("run_group takes each shader's overrides from the group, not RunOptions::params");
    if (!errors.empty()) return errors;
    GroupRunner<T> runner(batch, opts);
    for (const std::optional<GroupShader>* stage : {&group.displacement, &group.surface, &group.atmosphere})
        if (*stage) runner.add_stage((*stage)->function, (*stage)->params);
    for (const GroupShader& light : group.lights) runner.add_light(light.function, light.params);
    return runner.run();
}

} // namespace

std::vector<std::string> missing_builtins(const ir::Function& fn) {
    const auto& table = builtin_table<float>();
    std::vector<std::string> out;
    std::set<std::string> seen;
    ir::walk(fn, [&](const ir::Inst& i) {
        if (ir::is_call(i.op) && !table.count(i.name) && seen.insert(i.name).second)
            out.push_back(i.name);
    });
    return out;
}

std::vector<std::string> run(const ir::Function& fn, Batch& batch, const RunOptions& options) {
    return run_one(fn, batch, options);
}

std::vector<std::string> run(const ir::Function& fn, BatchD& batch, const RunOptions& options) {
    return run_one(fn, batch, options);
}

std::vector<std::string> run_group(const Group& group, Batch& batch, const RunOptions& options) {
    return run_group_t(group, batch, options);
}

std::vector<std::string> run_group(const Group& group, BatchD& batch, const RunOptions& options) {
    return run_group_t(group, batch, options);
}

} // namespace sljit::interp
