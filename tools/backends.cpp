// The command line's backends: the interpreter in float and double, and (when the build has
// the x86 JIT) AVX2 and AVX-512, each only where the CPU runs it.
#include "tools/backends.h"

#if SLJIT_HAVE_X86_JIT
#include "jit/x86/x86_jit.h"
#endif

namespace sljit::cli {

namespace {

const char* kWrongPrecision = "this backend runs the other precision's batch";

class InterpShader final : public CompiledShader {
public:
    InterpShader(const ir::Function& fn, bool dbl) : fn_(fn), double_(dbl) {}
    std::vector<std::string> run(Batch& batch, const interp::RunOptions& options) const override {
        if (double_) return {kWrongPrecision};
        return interp::run(fn_, batch, options);
    }
    std::vector<std::string> run(BatchD& batch, const interp::RunOptions& options) const override {
        if (!double_) return {kWrongPrecision};
        return interp::run(fn_, batch, options);
    }
    bool is_double() const override { return double_; }

private:
    const ir::Function& fn_; // the caller keeps the IR alive
    bool double_;
};

class InterpGroupShader final : public CompiledShader {
public:
    InterpGroupShader(Group g, bool dbl) : group_(std::move(g)), double_(dbl) {}
    std::vector<std::string> run(Batch& batch, const interp::RunOptions& options) const override {
        if (double_) return {kWrongPrecision};
        return interp::run_group(group_, batch, options);
    }
    std::vector<std::string> run(BatchD& batch, const interp::RunOptions& options) const override {
        if (!double_) return {kWrongPrecision};
        return interp::run_group(group_, batch, options);
    }
    bool is_double() const override { return double_; }

private:
    Group group_;
    bool double_;
};

#if SLJIT_HAVE_X86_JIT
bool x86_target(const std::string& name, x86::Target& out) {
    if (name == "avx2") out = x86::Target::Avx2;
    else if (name == "avx512") out = x86::Target::Avx512;
    else return false;
    return true;
}

class X86Shader final : public CompiledShader {
public:
    explicit X86Shader(std::unique_ptr<x86::Shader> s) : shader_(std::move(s)) {}
    std::vector<std::string> run(Batch& batch, const interp::RunOptions& options) const override {
        return shader_->run(batch, options);
    }
    std::vector<std::string> run(BatchD&, const interp::RunOptions&) const override {
        return {kWrongPrecision};
    }
    bool is_jit() const override { return true; }
    size_t code_size() const override { return shader_->code_size(); }
    int spill_count() const override { return shader_->spill_count(); }
    std::map<std::string, uint32_t> fallback_calls() const override { return shader_->fallback_calls(); }

private:
    std::unique_ptr<x86::Shader> shader_;
};
#endif

} // namespace

std::vector<std::string> backend_names() {
    std::vector<std::string> names = {"interp", "interp64"};
#if SLJIT_HAVE_X86_JIT
    names.push_back("avx2");
    names.push_back("avx512");
#endif
    return names;
}

std::string backend_for_target(const std::string& target) {
    if (target != "auto") return target;
    std::string why;
    for (const char* t : {"avx512", "avx2"})
        if (backend_available(t, why)) return t;
    return "interp";
}

bool backend_available(const std::string& name, std::string& why) {
    if (name == "interp" || name == "interp64") return true;
#if SLJIT_HAVE_X86_JIT
    x86::Target t = x86::Target::Avx2;
    if (x86_target(name, t)) {
        if (x86::cpu_has(t)) return true;
        why = "this CPU has no " + name;
        return false;
    }
#endif
    std::string known;
    for (const std::string& n : backend_names()) known += (known.empty() ? "" : ", ") + n;
    why = "unknown backend '" + name + "' (this build has " + known + ")";
    return false;
}

namespace {

// The interpreter names the built-ins it lacks; the shader cannot run on it then.
bool interp_has_builtins(const ir::Function& fn, std::vector<std::string>& errors) {
    bool ok = true;
    for (const std::string& m : interp::missing_builtins(fn)) {
        errors.push_back("the interpreter has no implementation of @" + m);
        ok = false;
    }
    return ok;
}

#if SLJIT_HAVE_X86_JIT
// `compile` turns an x86 target into a shader (one function or a group).
template <class Compile>
std::unique_ptr<CompiledShader> compile_x86(const std::string& name, Compile compile) {
    x86::Target t = x86::Target::Avx2;
    x86_target(name, t);
    std::unique_ptr<x86::Shader> shader = compile(t);
    if (!shader) return nullptr;
    return std::make_unique<X86Shader>(std::move(shader));
}
#endif

} // namespace

std::unique_ptr<CompiledShader> compile_for_backend(const std::string& name, const ir::Function& fn,
                                                    std::vector<std::string>& errors) {
    std::string why;
    if (!backend_available(name, why)) {
        errors.push_back(why);
        return nullptr;
    }
    if (name == "interp" || name == "interp64") {
        if (!interp_has_builtins(fn, errors)) return nullptr;
        return std::make_unique<InterpShader>(fn, name == "interp64");
    }
#if SLJIT_HAVE_X86_JIT
    return compile_x86(name, [&](x86::Target t) { return x86::Shader::compile(fn, t, errors); });
#else
    return nullptr;
#endif
}

std::unique_ptr<CompiledShader> compile_group_for_backend(const std::string& name, const Group& group,
                                                          std::vector<std::string>& errors) {
    std::string why;
    if (!backend_available(name, why)) {
        errors.push_back(why);
        return nullptr;
    }
    for (const std::string& e : check_group(group)) errors.push_back(e);
    if (!errors.empty()) return nullptr;
    if (name == "interp" || name == "interp64") {
        bool ok = true;
        for (const GroupShader* s : {group.displacement ? &*group.displacement : nullptr,
                                     group.surface ? &*group.surface : nullptr,
                                     group.atmosphere ? &*group.atmosphere : nullptr})
            if (s) ok = interp_has_builtins(s->function, errors) && ok;
        for (const GroupShader& l : group.lights) ok = interp_has_builtins(l.function, errors) && ok;
        if (!ok) return nullptr;
        return std::make_unique<InterpGroupShader>(group, name == "interp64");
    }
#if SLJIT_HAVE_X86_JIT
    return compile_x86(name, [&](x86::Target t) { return x86::Shader::compile_group(group, t, errors); });
#else
    return nullptr;
#endif
}

} // namespace sljit::cli
