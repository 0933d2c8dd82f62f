// The SL preprocessor: C-style directives and macros, turning a main file (and what it
// includes) into one text whose every position maps back to where it came from.
#pragma once

#include "frontend/diagnostics.h"
#include "frontend/source.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace sljit {

struct PreprocessOptions {
    std::vector<std::string> include_dirs; // -I, searched in order
    // -D name[=value]; the driver passes "1" when the value is omitted. The name may carry
    // a parameter list ("F(x)"). Applied in order, before the undefines.
    std::vector<std::pair<std::string, std::string>> defines;
    std::vector<std::string> undefines; // -U name
    // Reads a file for #include; returns false when it cannot be read. Default: the filesystem.
    std::function<bool(const std::string& path, std::string& text)> read_file;
    int max_include_depth = 64;
    // Past this much output (text plus line map) the run stops with an error.
    size_t max_output_bytes = size_t{64} << 20;
};

// Maps each line of the preprocessed text back to where it came from.
struct LineMap {
    // A run of output text starting at (out_line, out_column). An exact span is a verbatim
    // copy: column k of it comes from loc.column + k. Any other span is macro output, and
    // all of it maps to loc, the macro invocation.
    struct Span {
        uint32_t out_line = 0;
        uint32_t out_column = 0;
        SourceLoc loc;
        bool exact = true;
    };

    // lines[i] = origin of output line i+1: the original line it starts on, column 1.
    std::vector<SourceLoc> lines;
    // Sorted by (out_line, out_column); every output line has a span at column 1.
    std::vector<Span> spans;

    // The original position of one output position (both 1-based). A line out of range
    // gives the last entry of `lines`; an empty map gives SourceLoc{}.
    SourceLoc origin(uint32_t out_line, uint32_t out_column) const;

    // origin() for positions asked in increasing order, as the lexer does: it resumes
    // from the span of the previous answer instead of searching all spans each time.
    // Any order gives origin()'s answers (a position before the last one, as after a
    // `#line` in the lexed text, is searched for).
    class Cursor {
    public:
        explicit Cursor(const LineMap& map) : map_(map) {}
        SourceLoc origin(uint32_t out_line, uint32_t out_column);

    private:
        const LineMap& map_;
        size_t next_ = 0; // the first span after the previous position
    };

private:
    // The answer for a position given `next`, the index of the first span after it.
    SourceLoc origin_before(size_t next, uint32_t out_line, uint32_t out_column) const;
};

struct PreprocessResult {
    std::string text; // every output line ends with '\n'
    LineMap map;
};

// `file` is the SourceManager index of the main file (already added with its text).
// Included files are added to `sources`; problems are reported to `diags` and never stop
// the run early except past the size and error limits.
PreprocessResult preprocess(uint32_t file, SourceManager& sources, Diagnostics& diags,
                            const PreprocessOptions& options);

} // namespace sljit
