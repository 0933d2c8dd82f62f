// Filetest format (tests/filetests/README.md):
//   //! test check            diagnostics only (the default when no test line is given)
//   //! test ir [PASS[,PASS]] the IR after those passes (default: after all; "lowered": none)
//   //! args: -DNAME -I dir   compile options
//   //! expect: <diagnostic>  one expected diagnostic, file name as the basename
//   //| <ir line>             the expected IR, one line each
//   //! test run             shade a grid (filetest_run.h: grid, set, vars, tol, targets, at)
// Tests with no expect lines must compile with no diagnostics at all.
#include "tests/filetests/filetest.h"
#include "tests/filetests/filetest_run.h"

#include "frontend/ir/printer.h"
#include "frontend/pipeline.h"

#include <fstream>
#include <sstream>

namespace sljit::filetest {

namespace {

std::vector<std::string> split_lines(const std::string& text) {
    std::vector<std::string> lines;
    std::string cur;
    for (char c : text) {
        if (c == '\n') {
            lines.push_back(cur);
            cur.clear();
        } else {
            cur += c;
        }
    }
    if (!cur.empty()) lines.push_back(cur);
    return lines;
}

std::string trim(std::string s) {
    size_t b = s.find_first_not_of(" \t\r");
    size_t e = s.find_last_not_of(" \t\r");
    return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

bool starts_with(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

struct Spec {
    std::string mode = "check";
    std::string pass; // for ir
    std::vector<std::string> args;
    std::vector<std::string> expected_diags;
    std::vector<std::string> expected_ir;
    RunSpec run;
    std::string error; // a malformed //! line
};

Spec read_spec(const std::vector<std::string>& lines) {
    Spec spec;
    for (const std::string& raw : lines) {
        std::string line = trim(raw);
        if (starts_with(line, "//! test ")) {
            std::istringstream words(line.substr(9));
            words >> spec.mode >> spec.pass;
        } else if (starts_with(line, "//! args:")) {
            std::istringstream words(line.substr(9));
            for (std::string w; words >> w;) spec.args.push_back(w);
        } else if (starts_with(line, "//! expect:")) {
            spec.expected_diags.push_back(trim(line.substr(11)));
        } else if (starts_with(raw, "//|")) {
            spec.expected_ir.push_back(raw.size() > 4 ? raw.substr(4) : "");
        } else if (starts_with(line, "//! ") && spec.error.empty()) {
            bool handled = false;
            if (!parse_run_line(line.substr(4), spec.run, handled, spec.error)) continue;
            if (!handled) spec.error = "unknown filetest line: " + line;
        }
    }
    return spec;
}

std::string dir_of(const std::string& path) {
    size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? "." : path.substr(0, slash);
}
std::string base_of(const std::string& path) {
    size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

bool apply_args(const std::vector<std::string>& args, const std::string& dir,
                CompileOptions& opts, std::string& error) {
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        std::string value = a.size() > 2 ? a.substr(2) : (i + 1 < args.size() ? args[++i] : "");
        if (starts_with(a, "-D")) {
            size_t eq = value.find('=');
            opts.preprocess.defines.emplace_back(value.substr(0, eq),
                                                 eq == std::string::npos ? "1" : value.substr(eq + 1));
        } else if (starts_with(a, "-I")) {
            opts.preprocess.include_dirs.push_back(value[0] == '/' ? value : dir + "/" + value);
        } else {
            error = "unknown argument in //! args: " + a;
            return false;
        }
    }
    return true;
}

void bless_file(const std::string& path, const std::vector<std::string>& lines,
                const std::vector<std::string>& diags, const std::vector<std::string>& ir) {
    std::vector<std::string> kept;
    for (const std::string& l : lines) {
        std::string t = trim(l);
        if (starts_with(t, "//! expect:") || starts_with(l, "//|")) continue;
        kept.push_back(l);
    }
    while (!kept.empty() && trim(kept.back()).empty()) kept.pop_back();
    std::string out;
    for (const std::string& l : kept) out += l + "\n";
    if (!diags.empty() || !ir.empty()) out += "\n";
    for (const std::string& d : diags) out += "//! expect: " + d + "\n";
    for (const std::string& l : ir) out += l.empty() ? "//|\n" : "//| " + l + "\n";
    std::string tmp = path + ".bless.tmp";
    {
        std::ofstream f(tmp, std::ios::binary);
        f << out;
    }
    std::rename(tmp.c_str(), path.c_str());
}

} // namespace

std::string diff_lines(const std::vector<std::string>& a, const std::vector<std::string>& b) {
    // Longest common subsequence; the tests are small.
    size_t n = a.size(), m = b.size();
    std::vector<std::vector<uint32_t>> lcs(n + 1, std::vector<uint32_t>(m + 1, 0));
    for (size_t i = n; i-- > 0;)
        for (size_t j = m; j-- > 0;)
            lcs[i][j] = a[i] == b[j] ? lcs[i + 1][j + 1] + 1 : std::max(lcs[i + 1][j], lcs[i][j + 1]);
    std::string out;
    size_t i = 0, j = 0;
    while (i < n || j < m) {
        if (i < n && j < m && a[i] == b[j]) {
            out += "  " + a[i] + "\n";
            ++i, ++j;
        } else if (j < m && (i == n || lcs[i][j + 1] >= lcs[i + 1][j])) {
            out += "+ " + b[j++] + "\n";
        } else {
            out += "- " + a[i++] + "\n";
        }
    }
    return out;
}

Outcome run_file(const std::string& path, bool bless) {
    Outcome outcome;
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        outcome.report = "cannot read " + path;
        return outcome;
    }
    std::ostringstream buf;
    buf << in.rdbuf();
    std::string text = buf.str();
    std::vector<std::string> lines = split_lines(text);
    Spec spec = read_spec(lines);
    if (spec.mode != "check" && spec.mode != "ir" && spec.mode != "run") {
        outcome.report = "unknown test mode '" + spec.mode + "'";
        return outcome;
    }
    if (!spec.error.empty()) {
        outcome.report = spec.error + "\n";
        return outcome;
    }

    CompileOptions opts;
    std::string dir = dir_of(path);
    opts.preprocess.include_dirs.push_back(dir);
    if (!apply_args(spec.args, dir, opts, outcome.report)) return outcome;
    // check lowers too, as `sljit check` does: some errors show only once calls are inlined.
    opts.optimize = spec.mode != "check" && spec.pass != "lowered";
    if (spec.mode == "ir" && !spec.pass.empty() && spec.pass != "lowered") opts.dump_after = spec.pass;

    auto c = compile_source(base_of(path), text, opts);
    std::vector<std::string> diags;
    for (const Diagnostic& d : c->diags.all()) diags.push_back(c->diags.format(d, true));
    std::vector<std::string> ir;
    if (spec.mode == "ir" && c->ok()) {
        if (!opts.dump_after.empty() && c->dumped.empty()) {
            outcome.report = "no IR was dumped after '" + opts.dump_after + "' (unknown pass?)";
            return outcome;
        }
        std::string dumped = c->dumped.empty() ? ir::print(c->module) : c->dumped;
        ir = split_lines(dumped);
    }

    if (bless) {
        bless_file(path, lines, diags, ir);
        outcome.passed = true;
        return outcome;
    }
    if (diags != spec.expected_diags)
        outcome.report += "diagnostics differ (- expected, + actual):\n" +
                          diff_lines(spec.expected_diags, diags);
    if (spec.mode == "ir" && ir != spec.expected_ir)
        outcome.report += "IR differs (- expected, + actual):\n" + diff_lines(spec.expected_ir, ir);
    if (spec.mode == "run" && c->ok()) {
        if (c->module.functions.empty()) {
            outcome.report += "the file defines no shader to run\n";
        } else {
            outcome.report += run_shader_test(c->module, spec.run, outcome.notes);
        }
    }
    outcome.passed = outcome.report.empty();
    return outcome;
}

} // namespace sljit::filetest
