// The backends a shader can run on from the command line — the reference interpreter in
// float and double, and the x86 JIT targets this CPU has — behind one small interface, so
// `sljit run` and `sljit --bench` treat them alike.
#pragma once

#include "frontend/ir/ir.h"
#include "jit/group.h"
#include "jit/interp/interpreter.h"
#include "sljit/batch.h"

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace sljit::cli {

// A shader compiled for one backend. Immutable: run() may be called from several threads.
class CompiledShader {
public:
    virtual ~CompiledShader() = default;
    // Float backends run a Batch; the double interpreter runs a BatchD. The other form fails.
    virtual std::vector<std::string> run(Batch& batch, const interp::RunOptions& options) const = 0;
    virtual std::vector<std::string> run(BatchD& batch, const interp::RunOptions& options) const = 0;
    virtual bool is_double() const { return false; }
    virtual bool is_jit() const { return false; }
    virtual size_t code_size() const { return 0; } // bytes of machine code (JIT only)
    virtual int spill_count() const { return 0; }  // register-allocator spills (JIT only)
    // JIT only: callee → its sites that run the interpreter's built-in block by block.
    virtual std::map<std::string, uint32_t> fallback_calls() const { return {}; }
};

// Every backend name this build knows, in the order --bench reports them.
std::vector<std::string> backend_names();
// `--target auto|avx2|avx512`: the backend of a JIT target. auto is the widest target this
// CPU runs (avx512, then avx2), or the float interpreter where it runs none; any other name
// comes back as given, for backend_available to judge.
std::string backend_for_target(const std::string& target);
// Whether `name` can run here; when not, `why` says so (unknown name, CPU lacks the target).
bool backend_available(const std::string& name, std::string& why);
// Compiles `fn` for the backend; null with messages in `errors` on failure.
std::unique_ptr<CompiledShader> compile_for_backend(const std::string& name, const ir::Function& fn,
                                                    std::vector<std::string>& errors);
// The same for a shader group (a surface with lights, displacement, atmosphere). The x86
// backends run the stages one after the other and refuse message passing between them (an
// error says so).
std::unique_ptr<CompiledShader> compile_group_for_backend(const std::string& name, const Group& group,
                                                          std::vector<std::string>& errors);

} // namespace sljit::cli
