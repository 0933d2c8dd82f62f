// The compile pipeline, in order:
//   preprocess → lex → parse → (prelude) → check → lower → verify → IR passes
#include "frontend/pipeline.h"

#include "frontend/syntax/lexer.h"
#include "frontend/lower/lower.h"
#include "frontend/syntax/parser.h"
#include "frontend/ir/printer.h"
#include "frontend/ir/verifier.h"
#include "frontend/passes/pipeline.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace sljit {

namespace {

// The prelude is always the first file of a compilation, so its AST (built once per
// process) carries the right file index.
constexpr uint32_t kPreludeFile = 1;

// The prelude lexed, parsed and checked once per process; every compilation then reads it
// (never writes it), so threads share it. Its diagnostics are replayed into each
// compilation that would have met them: errors mean a broken build of the library.
struct SharedPrelude {
    Program program;
    std::vector<Diagnostic> errors;

    SharedPrelude() {
        SourceManager sources;
        Diagnostics diags(sources);
        uint32_t file = sources.add("prelude.sl", prelude_source());
        std::vector<Token> tokens = lex(prelude_source(), file, nullptr, diags);
        if (file != kPreludeFile) diags.error(SourceLoc{file, 0, 0}, "the prelude is not file 1");
        if (!diags.has_errors()) program.prelude = parse(tokens, diags);
        if (!diags.has_errors()) check_prelude(program, diags);
        for (const Diagnostic& d : diags.all())
            if (d.severity == Severity::Error) errors.push_back(d);
    }
};

SharedPrelude& shared_prelude() {
    static SharedPrelude prelude; // initialised once, thread-safe (C++11 statics)
    return prelude;
}

} // namespace

std::unique_ptr<Compilation> compile_source(const std::string& name, std::string text,
                                            const CompileOptions& options) {
    auto c = std::make_unique<Compilation>();
    c->sources.add("prelude.sl", prelude_source()); // kPreludeFile
    uint32_t file = c->sources.add(name, std::move(text));

    PreprocessResult pp = preprocess(file, c->sources, c->diags, options.preprocess);
    std::vector<Token> tokens = lex(pp.text, file, &pp.map, c->diags);
    c->program.unit = parse(tokens, c->diags);
    SharedPrelude& prelude = shared_prelude();
    for (const Diagnostic& d : prelude.errors)
        c->diags.error(d.loc, "internal compiler error: in the prelude: " + d.message);
    if (c->diags.too_many() || !prelude.errors.empty()) return c;

    check(c->program, c->diags, prelude.program);
    if (!c->ok() || !options.lower) return c;

    for (const FunctionDecl* shader : c->program.shaders) {
        c->diags.set_context(std::string("shader \"") + shader->name + "\"");
        c->module.functions.push_back(lower_shader(*shader, c->diags));
    }
    c->diags.set_context("");
    if (!c->ok()) return c;

    // dump_after may name several passes ("uniformity,mask"): dump after all, keep those.
    std::vector<std::string> wanted;
    for (size_t start = 0; start < options.dump_after.size();) {
        size_t comma = options.dump_after.find(',', start);
        if (comma == std::string::npos) comma = options.dump_after.size();
        wanted.push_back(options.dump_after.substr(start, comma - start));
        start = comma + 1;
    }
    passes::PipelineOptions passes;
    passes.verify = options.verify;
    passes.times = options.pass_times;
    passes.dump_after = wanted.empty() ? "" : wanted.size() == 1 ? wanted[0] : "all";
    Compilation* out = c.get();
    passes.dump = [out, wanted](std::string_view pass, const std::string& text) {
        if (wanted.size() > 1 && std::find(wanted.begin(), wanted.end(), pass) == wanted.end())
            return;
        out->dumped += "# after " + std::string(pass) + "\n" + text;
    };
    for (ir::Function& fn : c->module.functions) {
        std::vector<std::string> problems;
        if (options.optimize) problems = passes::run_pipeline(fn, passes).errors;
        else if (options.verify) problems = ir::verify(fn);
        for (const std::string& p : problems)
            c->diags.error(SourceLoc{file, 0, 0}, "internal compiler error: " + p);
    }
    return c;
}

std::unique_ptr<Compilation> compile_file(const std::string& path, const CompileOptions& options) {
    auto fail = [&](const char* why) {
        auto c = std::make_unique<Compilation>();
        uint32_t file = c->sources.intern_name(path);
        c->diags.error(SourceLoc{file, 0, 0}, why);
        return c;
    };
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) return fail("is a directory, not a file");
    std::ifstream in(path, std::ios::binary);
    if (!in) return fail("cannot open file");
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) return fail("cannot read file");
    return compile_source(path, text.str(), options);
}

} // namespace sljit
