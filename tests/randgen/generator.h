// A Csmith-style generator of random, well-typed PRMan 3.6 SL surface shaders whose every
// loop terminates and whose values stay in ranges where float and double agree closely.
#pragma once

#include <cstdint>
#include <string>

namespace sljit::randgen {

struct GenOptions {
    uint64_t seed = 1;
    int statements = 24;    // statements in the shader body, nested ones included
    int max_nesting = 3;    // if/loop nesting below the shader body
    int expr_depth = 3;     // operator nesting of an expression
    int functions = 2;      // user functions at file scope
    int nested_functions = 1; // functions defined inside the shader, reaching it by extern
};

// The shader's text. The shader is named `rand<seed>`; it writes Ci, Oi and its output
// parameters (whose names start with `out_`) so every computed value can be observed.
std::string generate_shader(const GenOptions& options);

} // namespace sljit::randgen
