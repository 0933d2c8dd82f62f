// One compiler filetest: a .sl file whose `//!` comments say what to run and what to expect.
#pragma once

#include <string>
#include <vector>

namespace sljit::filetest {

struct Outcome {
    bool passed = false;
    std::string report; // what differed (a diff), or why the test could not run
    std::string notes;  // what was skipped (a backend this CPU cannot run)
};

// Runs the test in `path`. With `bless`, rewrites the file's expectations to match what the
// compiler does now, and passes.
Outcome run_file(const std::string& path, bool bless);

// A line diff of two texts, '-' for expected lines and '+' for actual ones.
std::string diff_lines(const std::vector<std::string>& expected,
                       const std::vector<std::string>& actual);

} // namespace sljit::filetest
