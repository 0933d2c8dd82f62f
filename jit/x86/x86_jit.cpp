// Shader::compile and run: lay out the frame, lower the IR onto X86Ops inside one asmjit
// Builder (an initializer function and a body function, each register-allocated as it
// ends), encode into executable memory.
#include "jit/x86/x86_jit.h"

#include "jit/common/batch_runner.h"
#include "jit/common/call_census.h"
#include "jit/common/group_layout.h"
#include "jit/common/group_stages.h"
#include "jit/common/lowering.h"
#include "jit/common/program.h"
#include "jit/common/stage_messages.h"
#include "jit/x86/x86_ops.h"

#include <asmjit/x86.h>

#include <optional>

namespace sljit::x86 {

namespace {

// One runtime for the process; never destroyed, so no Shader outlives it. Dual mapping:
// the code is written through a read-write view of memory that is executed through a
// separate read-execute view, so no page is ever writable and executable at once.
asmjit::JitRuntime& runtime() {
    static auto* rt = [] {
        asmjit::JitAllocator::CreateParams params{};
        params.options = asmjit::JitAllocatorOptions::kUseDualMapping;
        return new asmjit::JitRuntime(&params);
    }();
    return *rt;
}

// Collects asmjit's errors instead of letting it abort.
class ErrorCollector : public asmjit::ErrorHandler {
public:
    void handleError(asmjit::Error, const char* message, asmjit::BaseEmitter*) override {
        if (messages.size() < 5) messages.push_back(message);
    }
    std::vector<std::string> messages;
};

// A CodeHolder and a Builder for one compile, kept per thread between compiles: asmjit's
// zones keep their memory blocks when they are reset softly (as detaching does), so a
// compile does not allocate, fault in and free them again. A nested compile on the same
// thread gets a fresh pair. Nothing of a compile survives into the next: the reset detaches
// the Builder (its nodes and error handler go) and drops the code.
class CompilerLease {
public:
    CompilerLease(const asmjit::Environment& environment, asmjit::ErrorHandler* errors)
        : pair_(idle_ ? std::move(idle_) : std::make_unique<Pair>()) {
        pair_->code.init(environment);
        pair_->code.setErrorHandler(errors);
        pair_->code.attach(&pair_->cc);
    }
    ~CompilerLease() {
        pair_->code.reset();
        idle_ = std::move(pair_);
    }
    CompilerLease(const CompilerLease&) = delete;
    CompilerLease& operator=(const CompilerLease&) = delete;

    asmjit::CodeHolder& code() { return pair_->code; }
    asmjit::x86::Builder& builder() { return pair_->cc; }

private:
    struct Pair {
        asmjit::CodeHolder code;
        asmjit::x86::Builder cc;
    };
    static thread_local std::unique_ptr<Pair> idle_;
    std::unique_ptr<Pair> pair_;
};

thread_local std::unique_ptr<CompilerLease::Pair> CompilerLease::idle_;

} // namespace

struct Shader::Code {
    void* base = nullptr;
    jit::BlockFn init = nullptr;
    jit::BlockFn body = nullptr;
    std::vector<jit::BlockFn> light_inits; // null: inlined with the light's code
    ~Code() {
        if (base) runtime().release(base);
    }
};

bool cpu_has(Target t) {
    const auto& f = asmjit::CpuInfo::host().features().x86();
    if (t == Target::Avx2) return f.hasAVX2() && f.hasFMA();
    return f.hasAVX2() && f.hasFMA() && f.hasAVX512_F() && f.hasAVX512_DQ() && f.hasAVX512_BW() && f.hasAVX512_VL();
}

const char* target_name(Target t) { return t == Target::Avx2 ? "avx2" : "avx512"; }

Shader::~Shader() = default;

namespace {

void check_function(const ir::Function& fn, std::vector<std::string>& errors) {
    if (!fn.masked) errors.push_back("@" + fn.name + " has not been through the mask pass");
    for (const std::string& m : interp::missing_builtins(fn))
        errors.push_back("@" + fn.name + ": no interpreter implementation of built-in @" + m);
}

} // namespace

std::unique_ptr<Shader> Shader::compile(const ir::Function& fn, Target t, std::vector<std::string>& errors,
                                        const JitOptions& options) {
    return build(fn, nullptr, nullptr, nullptr, t, errors, options);
}

std::unique_ptr<Shader> Shader::compile_group(const Group& group, Target t, std::vector<std::string>& errors,
                                              const JitOptions& options) {
    const size_t first_error = errors.size();
    for (const std::string& e : check_group(group)) errors.push_back(e);
    for (const std::string& e : jit::unsupported_stage_features(group)) errors.push_back(e);
    auto messages = std::make_shared<const jit::StageMessages>(group, errors);
    for (const GroupShader& light : group.lights) check_function(light.function, errors);
    if (errors.size() > first_error) return nullptr;
    // The stages in run_group's order, each compiled with the lights when it uses them (the
    // surface always: lights are what a group's surface is for).
    std::vector<std::unique_ptr<Shader>> stages;
    for (const std::optional<GroupShader>* stage : {&group.displacement, &group.surface, &group.atmosphere}) {
        if (!*stage) continue;
        const GroupShader& s = **stage;
        const bool lit = s.function.kind == ir::ShaderKind::Surface || jit::uses_lights(s.function);
        auto shader = build(s.function, &s.params, lit ? &group.lights : nullptr, messages.get(), t, errors, options);
        if (!shader) return nullptr;
        stages.push_back(std::move(shader));
    }
    if (stages.size() == 1) return std::move(stages.front());
    std::unique_ptr<Shader> shader(new Shader());
    shader->target_ = t;
    shader->group_ = true;
    for (const auto& s : stages) {
        shader->code_size_ += s->code_size_;
        shader->spill_count_ += s->spill_count_;
    }
    shader->stages_ = std::move(stages);
    if (messages->carries_values()) shader->messages_ = std::move(messages);
    return shader;
}

std::unique_ptr<Shader> Shader::build(const ir::Function& fn, const ParamMap* params,
                                      const std::vector<GroupShader>* lights, const jit::StageMessages* messages,
                                      Target t, std::vector<std::string>& errors, const JitOptions& options) {
    const size_t first_error = errors.size();
    check_function(fn, errors);
    if (!cpu_has(t)) errors.push_back(std::string("this CPU cannot run ") + target_name(t) + " code");
    if (errors.size() > first_error) return nullptr;

    std::unique_ptr<Shader> shader(new Shader());
    shader->target_ = t;
    shader->program_ = std::make_unique<jit::ShaderProgram>();
    jit::ShaderProgram& program = *shader->program_;
    program.fn = fn;
    program.init_once = jit::initializers_run_once(fn);
    std::string error;
    if (!jit::layout_frame(program.fn, t == Target::Avx512 ? 16 : 8, program.layout, error)) {
        errors.push_back(error);
        return nullptr;
    }
    program.frame_bytes = program.layout.total;
    if (params) {
        shader->group_ = true;
        shader->group_params_ = *params;
    }
    if (lights && !lights->empty()) {
        if (!jit::layout_group(program, *lights, error)) {
            errors.push_back(error);
            return nullptr;
        }
    }
    if (messages && !messages->add_answers(program, error)) {
        errors.push_back(error);
        return nullptr;
    }

    ErrorCollector collector;
    CompilerLease lease(runtime().environment(), &collector);
    asmjit::CodeHolder& code = lease.code();
    asmjit::x86::Builder& cc = lease.builder();
    X86Ops ops(cc, t == Target::Avx512);
    const rt::Target kernels = t == Target::Avx512 ? rt::Target::Avx512 : rt::Target::Avx2;
    jit::Lowering lowering(program, ops, kernels, options.approximate_math);
    lowering.lower_init();
    lowering.lower_body();
    errors.insert(errors.end(), lowering.errors().begin(), lowering.errors().end());
    // The lights whose initializers run once per batch: a function each, after the body.
    std::vector<int> light_init_index;
    for (jit::LightProgram& lp : program.lights) {
        light_init_index.push_back(-1);
        if (!lp.program.init_once) continue;
        jit::Lowering light(lp.program, ops, kernels, options.approximate_math);
        light.lower_init();
        errors.insert(errors.end(), light.errors().begin(), light.errors().end());
        light_init_index.back() = int(ops.function_labels().size()) - 1;
    }
    if (errors.size() > first_error) return nullptr;
    program.io = jit::plan_block_io(program);
    if (messages) messages->add_exports(program);
    ops.finish();
    cc.finalize();
    for (const std::string& m : collector.messages) errors.push_back("@" + fn.name + ": asmjit: " + m);
    if (!collector.messages.empty()) return nullptr;

    auto c = std::make_unique<Code>();
    if (runtime().add(&c->base, &code) != asmjit::kErrorOk) {
        errors.push_back("@" + fn.name + ": cannot map the machine code");
        return nullptr;
    }
    auto at = [&](const asmjit::Label& l) {
        return reinterpret_cast<jit::BlockFn>(static_cast<uint8_t*>(c->base) + code.labelOffsetFromBase(l));
    };
    c->init = at(ops.function_labels()[0]);
    c->body = at(ops.function_labels()[1]);
    for (int index : light_init_index)
        c->light_inits.push_back(index < 0 ? nullptr : at(ops.function_labels()[size_t(index)]));
    shader->code_size_ = code.codeSize();
    shader->spill_count_ = ops.stack_bytes() / (ops.width() * 4);
    shader->code_ = std::move(c);
    return shader;
}

std::map<std::string, uint32_t> Shader::fallback_calls() const {
    std::map<std::string, uint32_t> census;
    if (stages_.empty()) jit::count_fallback_sites(*program_, census);
    for (const auto& stage : stages_) jit::count_fallback_sites(*stage->program_, census);
    return census;
}

std::vector<std::string> Shader::run(Batch& batch, const interp::RunOptions& options) const {
    if (!group_) return jit::run_program(*program_, code_->init, code_->body, batch, options);
    if (!options.params.empty())
        return {"a group takes each shader's overrides from the group, not RunOptions::params"};
    // Stage by stage, each on the globals the one before wrote back (run_group's order), and
    // on the parameters it left for message passing.
    std::optional<jit::StageMessages::Run> carried;
    if (messages_) carried.emplace(*messages_, batch);
    for (const auto& stage : stages_) {
        const ir::ShaderKind kind = stage->program_->fn.kind;
        if (carried) carried->before(kind);
        std::vector<std::string> errors = stage->run(batch, options);
        if (!errors.empty()) return errors;
        if (carried) carried->after(kind);
    }
    if (!stages_.empty()) return {};
    interp::RunOptions with_params = options;
    with_params.params = group_params_;
    return jit::run_program(*program_, code_->init, code_->body, batch, with_params, code_->light_inits);
}

std::vector<std::string> run(const ir::Function& fn, Target t, Batch& batch, const interp::RunOptions& options) {
    std::vector<std::string> errors;
    std::unique_ptr<Shader> shader = Shader::compile(fn, t, errors);
    if (!shader) return errors;
    return shader->run(batch, options);
}

} // namespace sljit::x86
