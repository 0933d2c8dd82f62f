// The `//! test run` mode of filetests: shade a grid with the float interpreter, check the
// values the file expects, and compare every other backend with it lane by lane.
#pragma once

#include "frontend/ir/ir.h"
#include "jit/group.h"

#include <string>
#include <vector>

namespace sljit::filetest {

// One `//! at: X,Y VAR = a[, b, c] [tol T]` line: the float interpreter's value there.
struct AtExpectation {
    size_t x = 0, y = 0;
    std::string var;
    std::vector<float> values;
    float tol = 0;
};

struct RunSpec {
    size_t width = 13, height = 7; // not a multiple of any vector width: tails always run
    std::vector<std::pair<std::string, std::string>> sets;
    std::vector<std::string> vars = {"Ci"};
    float tol = 0; // backends against the float interpreter; 0 means bit-exact
    std::vector<std::string> targets; // empty: every backend of this build but interp64
    std::vector<AtExpectation> at;
    // `//! light: NAME [name=value]...`: a light shader of the same file, in the order
    // illuminance visits them; with any, the file's first shader that is not a light runs
    // as the surface of a group and every backend runs the group.
    struct Light {
        std::string shader;
        std::vector<std::pair<std::string, std::string>> sets;
    };
    std::vector<Light> lights;
};

// Reads one `//! grid:`, `set:`, `vars:`, `tol:`, `targets:`, `light:` or `at:` line (the text after
// "//! "); false with `error` when it is one of those but malformed. Other lines: true,
// `handled` false.
bool parse_run_line(const std::string& line, RunSpec& spec, bool& handled, std::string& error);

// Runs the test on `module`'s first shader (or first non-light, with lights; its lights are
// found by name in `module`); returns
// what failed (empty: passed). `notes` collects skipped targets.
std::string run_shader_test(const ir::Module& module, const RunSpec& spec, std::string& notes);

} // namespace sljit::filetest
