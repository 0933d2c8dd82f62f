// Shared by the emitter tests: an X86Ops writing into a real asmjit Builder, one per target
// (the parameter: true for AVX-512). Generating code needs no CPU support; running it does.
#pragma once

#include "jit/x86/x86_ops.h"

#include <gtest/gtest.h>

namespace sljit::x86::testing {

class X86OpsOnBuilder : public ::testing::TestWithParam<bool> {
protected:
    X86OpsOnBuilder() {
        code_.init(asmjit::Environment::host());
        code_.attach(&cc_);
        ops_.begin_function();
    }
    asmjit::CodeHolder code_;
    asmjit::x86::Builder cc_;
    X86Ops ops_{cc_, GetParam()};
};

} // namespace sljit::x86::testing
