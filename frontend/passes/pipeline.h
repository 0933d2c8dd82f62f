// The IR pass pipeline: every pass, in order, in one straight run (pipeline.cpp), with
// verification after each pass and IR dumps on request (--dump-ir=after:PASS).
#pragma once

#include "frontend/ir/ir.h"

#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace sljit::passes {

#ifdef NDEBUG
constexpr bool kVerifyByDefault = false;
#else
constexpr bool kVerifyByDefault = true;
#endif

// The wall time of one pass of the pipeline, summed over the functions it ran on.
struct PassTime {
    const char* pass;
    double microseconds = 0;
};

struct PipelineOptions {
    // Run the verifier on the input and after every pass; stop at the first failure.
    bool verify = kVerifyByDefault;
    // Dump the function after each run of the pass with this name ("all": after every
    // pass, "input": before the first). Empty: no dumps.
    std::string dump_after;
    // Where dumps go: (pass name, IR text). Default: stderr, headed "# after PASS".
    std::function<void(std::string_view pass, const std::string& text)> dump;
    // Renumber values 0, 1, 2, ... at the end (tidier dumps; ids change).
    bool renumber = false;
    // When set, each pass's time is added to its entry, one per pass run in pipeline order
    // (dce twice), appended on first use: pass the same vector to many runs to sum them.
    std::vector<PassTime>* times = nullptr;
};

struct PipelineResult {
    bool ok = true;
    // Verifier messages, each prefixed "after PASS: " (or "input: ").
    std::vector<std::string> errors;
};

// Runs derivatives, fold, cse, dce, uniformity, hoist, mask, dce on the function.
PipelineResult run_pipeline(ir::Function& fn, const PipelineOptions& options = {});
PipelineResult run_pipeline(ir::Module& m, const PipelineOptions& options = {});

// The pass names in pipeline order (dce appears twice).
std::span<const char* const> pipeline_pass_names();

// Reads "--dump-ir=after:PASS" into options.dump_after. Returns false with a message for
// a malformed option or an unknown pass.
bool parse_dump_ir_option(std::string_view arg, PipelineOptions& options, std::string& error);

} // namespace sljit::passes
