// The x86-64 JIT backends: a masked ir::Function compiled to AVX2 (8 lanes) or AVX-512 (16
// lanes) machine code with asmjit, run on a sljit::Batch with interp::run's contract.
#pragma once

#include "frontend/ir/ir.h"
#include "jit/group.h"
#include "jit/interp/interpreter.h"
#include "sljit/batch.h"

#include <cstddef>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace sljit::jit {
struct ShaderProgram;
class StageMessages;
} // namespace sljit::jit

namespace sljit::x86 {

enum class Target { Avx2, Avx512 };

// Whether this CPU runs code for the target (cpuid): AVX2 needs AVX2 and FMA; AVX-512
// needs AVX-512 F, DQ, BW and VL. Code for a target the CPU lacks is never run.
bool cpu_has(Target t);
const char* target_name(Target t); // "avx2", "avx512"

// What a compile may trade for speed.
struct JitOptions {
    // Also call runtime/simd's SLEEF kernels (sin, cos, tan, asin, acos, atan, exp, log, pow:
    // within 2 ULP of the reference, 3 for tan and log(x, base), runtime/ABI.md) instead of the
    // interpreter's bit-identical implementations.
    bool approximate_math = false;
};

// A compiled shader. Immutable once compiled; run() is thread-safe (each run has its own
// frame and state). The machine code is released when the Shader is destroyed.
class Shader {
public:
    // Null, with messages in `errors`, when the function cannot be compiled (not masked, a
    // built-in without implementation, a frame too large, the CPU lacks the target).
    static std::unique_ptr<Shader> compile(const ir::Function& fn, Target t, std::vector<std::string>& errors,
                                           const JitOptions& options = {});
    // A group (jit/group.h) as interp::run_group runs it: displacement, surface, atmosphere,
    // each over the whole batch in turn; each illuminance runs the lights' code, compiled
    // into the stage's. Message passing between stages is answered when the group compiles
    // (jit/common/stage_messages.h); what it cannot answer is an error that says so.
    static std::unique_ptr<Shader> compile_group(const Group& group, Target t, std::vector<std::string>& errors,
                                                 const JitOptions& options = {});
    ~Shader();
    Shader(const Shader&) = delete;
    Shader& operator=(const Shader&) = delete;

    // interp::run's contract: globals from the batch (missing P an error, Cs/Os default 1,
    // others 0), parameter overrides after each initializer, stored globals and numeric
    // output parameters written back, random() keyed as the interpreter keys it, the loop
    // limit. Returns the errors; empty means success. A group takes each shader's overrides
    // from the group (RunOptions::params must be empty, as for interp::run_group).
    std::vector<std::string> run(Batch& batch, const interp::RunOptions& options) const;

    Target target() const { return target_; }
    size_t code_size() const { return code_size_; } // bytes of machine code
    int spill_count() const { return spill_count_; } // stack slots the allocator used
    // The call sites that run the interpreter's built-in block by block (jit/common/call_census.h),
    // by callee, over every stage and light.
    std::map<std::string, uint32_t> fallback_calls() const;

private:
    Shader() = default;
    struct Code;
    // Compiles fn; a group's member with its overrides, the group's lights and its stages'
    // messages, when given.
    static std::unique_ptr<Shader> build(const ir::Function& fn, const ParamMap* params,
                                         const std::vector<GroupShader>* lights,
                                         const jit::StageMessages* messages, Target t,
                                         std::vector<std::string>& errors, const JitOptions& options);
    bool group_ = false;
    ParamMap group_params_;                      // a group member's overrides
    std::vector<std::unique_ptr<Shader>> stages_; // a group of several stages: each, in order
    std::shared_ptr<const jit::StageMessages> messages_; // what the stages pass each other, if anything
    Target target_ = Target::Avx2;
    std::unique_ptr<jit::ShaderProgram> program_;
    std::unique_ptr<Code> code_;
    size_t code_size_ = 0;
    int spill_count_ = 0;
};

// Convenience for differential tests: compile + run, errors from either.
std::vector<std::string> run(const ir::Function& fn, Target t, Batch& batch, const interp::RunOptions& options);

} // namespace sljit::x86
