// `sljit check FILE.sl…`: diagnostics only; exit 0 when no file has errors.
#include "tools/cli_options.h"

#include <cstdio>

namespace sljit::cli {

int cmd_check(int argc, char** argv) {
    CommonOptions opts;
    if (!parse_common(argc, argv, 2, opts)) return 2;
    if (opts.files.empty()) {
        std::fprintf(stderr, "usage: sljit check [-I dir] [-D name[=value]] [-U name] FILE.sl...\n");
        return 2;
    }
    // Lowered too (without the passes): some errors show only once calls are inlined, such
    // as diffuse() inside an illuminance body (lighting loops cannot nest).
    opts.compile.optimize = false;
    int failed = 0;
    for (const std::string& file : opts.files) {
        auto c = compile_file(file, opts.compile);
        print_diagnostics(*c, opts.quiet);
        failed += !c->ok();
    }
    return failed ? 1 : 0;
}

} // namespace sljit::cli
