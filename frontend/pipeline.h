// The compile entry point: source text to checked AST to IR, every stage named in order.
#pragma once

#include "frontend/check/checker.h"
#include "frontend/diagnostics.h"
#include "frontend/ir/ir.h"
#include "frontend/preprocess/preprocess.h"
#include "frontend/source.h"

#include <memory>
#include <string>
#include <vector>

namespace sljit {

namespace passes {
struct PassTime; // frontend/passes/pipeline.h
}

struct CompileOptions {
    PreprocessOptions preprocess;
    bool lower = true;         // produce IR (off: check only)
    bool optimize = true;      // run the IR passes
    bool verify = true;        // run the IR verifier after lowering and each pass
    // "PASS" or "PASS1,PASS2": keep the IR after those passes in Compilation::dumped.
    std::string dump_after;
    // When set, the time of each IR pass is added to it (passes::PipelineOptions::times).
    std::vector<passes::PassTime>* pass_times = nullptr;
};

// Everything one compilation produced. Diagnostics point into `sources`.
struct Compilation {
    SourceManager sources;
    Diagnostics diags{sources};
    Program program;
    ir::Module module; // one function per shader
    std::string dumped; // the IR after CompileOptions::dump_after, when asked
    bool ok() const { return !diags.has_errors(); }
};

// Compiles SL source text. `name` is the file name diagnostics show.
std::unique_ptr<Compilation> compile_source(const std::string& name, std::string text,
                                            const CompileOptions& options);
// Reads and compiles a file; an unreadable file is a diagnostic.
std::unique_ptr<Compilation> compile_file(const std::string& path, const CompileOptions& options);

// The text of shadeops/prelude.sl, built into the library.
const char* prelude_source();

} // namespace sljit
