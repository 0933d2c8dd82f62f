// sljit_runtime_report: the runtime report as a program of its own.
#include "bench/runtime/runtime_report.h"

int main(int argc, char** argv) {
    return sljit::bench::runtime_report(argc, argv);
}
