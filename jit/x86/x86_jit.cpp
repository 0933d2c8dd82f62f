// Shader::compile and run: lay out the frame, lower the IR onto X86Ops inside one asmjit
// Compiler (an initializer function and a body function), finalize into executable memory.
#include "jit/x86/x86_jit.h"

#include "jit/common/batch_runner.h"
#include "jit/common/lowering.h"
#include "jit/common/program.h"
#include "jit/x86/x86_ops.h"

#include <asmjit/x86.h>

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

// Initializers may run once per batch (ShaderProgram::init_once).
bool initializers_run_once(const ir::Function& fn) {
    bool once = true;
    for (const ir::Slot& s : fn.slots) {
        if (s.kind != ir::SlotKind::Param) continue;
        if (s.type.varying) once = false;
        ir::walk(s.init, [&](const ir::Inst& i) {
            if (i.op == ir::Opcode::CallSe || (ir::is_call(i.op) && (i.imm & ir::kCallVarying))) once = false;
        });
    }
    auto is_param = [&](ir::SlotId id) { return id < fn.slots.size() && fn.slots[id].kind == ir::SlotKind::Param; };
    ir::walk(fn.body, [&](const ir::Inst& i) {
        if ((i.op == ir::Opcode::Store || i.op == ir::Opcode::StoreElem) && is_param(i.slot)) once = false;
        for (const ir::SlotArg& a : i.slot_args)
            if (a.out && is_param(a.slot)) once = false;
    });
    return once;
}

} // namespace

struct Shader::Code {
    void* base = nullptr;
    jit::BlockFn init = nullptr;
    jit::BlockFn body = nullptr;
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

std::unique_ptr<Shader> Shader::compile(const ir::Function& fn, Target t, std::vector<std::string>& errors,
                                        const JitOptions& options) {
    const size_t first_error = errors.size();
    if (!fn.masked) errors.push_back("@" + fn.name + " has not been through the mask pass");
    for (const std::string& m : interp::missing_builtins(fn))
        errors.push_back("@" + fn.name + ": no interpreter implementation of built-in @" + m);
    if (!cpu_has(t)) errors.push_back(std::string("this CPU cannot run ") + target_name(t) + " code");
    if (errors.size() > first_error) return nullptr;

    std::unique_ptr<Shader> shader(new Shader());
    shader->target_ = t;
    shader->program_ = std::make_unique<jit::ShaderProgram>();
    jit::ShaderProgram& program = *shader->program_;
    program.fn = fn;
    program.init_once = initializers_run_once(fn);
    std::string error;
    if (!jit::layout_frame(program.fn, t == Target::Avx512 ? 16 : 8, program.layout, error)) {
        errors.push_back(error);
        return nullptr;
    }

    asmjit::CodeHolder code;
    code.init(runtime().environment());
    ErrorCollector collector;
    code.setErrorHandler(&collector);
    asmjit::x86::Compiler cc(&code);
    X86Ops ops(cc, t == Target::Avx512);
    jit::Lowering lowering(program, ops, t == Target::Avx512 ? rt::Target::Avx512 : rt::Target::Avx2,
                           options.approximate_math);
    lowering.lower_init();
    lowering.lower_body();
    if (!lowering.errors().empty()) {
        errors.insert(errors.end(), lowering.errors().begin(), lowering.errors().end());
        return nullptr;
    }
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
    shader->code_size_ = code.codeSize();
    shader->spill_count_ = ops.stack_bytes() / (ops.width() * 4);
    shader->code_ = std::move(c);
    return shader;
}

std::vector<std::string> Shader::run(Batch& batch, const interp::RunOptions& options) const {
    return jit::run_program(*program_, code_->init, code_->body, batch, options);
}

std::vector<std::string> run(const ir::Function& fn, Target t, Batch& batch, const interp::RunOptions& options) {
    std::vector<std::string> errors;
    std::unique_ptr<Shader> shader = Shader::compile(fn, t, errors);
    if (!shader) return errors;
    return shader->run(batch, options);
}

} // namespace sljit::x86
