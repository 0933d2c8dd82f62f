// sljit_filetest FILE.sl…: runs compiler filetests; SLJIT_BLESS=1 rewrites expectations.
#include "tests/filetests/filetest.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: sljit_filetest FILE.sl... (SLJIT_BLESS=1 to rewrite)\n");
        return 2;
    }
    const char* bless_env = std::getenv("SLJIT_BLESS");
    bool bless = bless_env && std::strcmp(bless_env, "0") != 0 && *bless_env;
    int failed = 0;
    for (int i = 1; i < argc; ++i) {
        sljit::filetest::Outcome o = sljit::filetest::run_file(argv[i], bless);
        if (!o.notes.empty()) std::printf("%s: %s", argv[i], o.notes.c_str());
        if (!o.passed) {
            ++failed;
            std::fprintf(stderr, "FAIL %s\n%s", argv[i], o.report.c_str());
        } else if (bless) {
            std::printf("blessed %s\n", argv[i]);
        }
    }
    return failed ? 1 : 0;
}
