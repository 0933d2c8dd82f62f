// The sljit command: compile, inspect, run and benchmark RenderMan shaders.
#include "tools/cli_options.h"

#include <cstdio>
#include <cstring>

namespace {

void usage(std::FILE* out) {
    std::fputs("usage: sljit COMMAND [options] FILE.sl...\n"
               "\n"
               "commands:\n"
               "  check   report the diagnostics of each file; exit 0 when none has errors\n"
               "  ir      print the SSA IR of a shader (--no-opt, --dump-ir=after:PASS)\n"
               "  run     shade a grid of points with the reference interpreter, write CSV\n"
               "  bench   compile time and shading throughput on every backend (also --bench)\n"
               "\n"
               "options of every command:\n"
               "  -I DIR            search DIR for #include files\n"
               "  -D NAME[=VALUE]   define a preprocessor macro\n"
               "  -U NAME           undefine a preprocessor macro\n"
               "  -q, --quiet       diagnostics without the source line\n",
               out);
}

} // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        usage(stderr);
        return 2;
    }
    const char* cmd = argv[1];
    if (!std::strcmp(cmd, "check")) return sljit::cli::cmd_check(argc, argv);
    if (!std::strcmp(cmd, "ir")) return sljit::cli::cmd_ir(argc, argv);
    if (!std::strcmp(cmd, "run")) return sljit::cli::cmd_run(argc, argv);
    if (!std::strcmp(cmd, "bench") || !std::strcmp(cmd, "--bench"))
        return sljit::cli::cmd_bench(argc, argv);
    if (!std::strcmp(cmd, "-h") || !std::strcmp(cmd, "--help") || !std::strcmp(cmd, "help")) {
        usage(stdout);
        return 0;
    }
    std::fprintf(stderr, "sljit: unknown command '%s'\n", cmd);
    usage(stderr);
    return 2;
}
