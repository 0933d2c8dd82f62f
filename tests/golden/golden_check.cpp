// golden_check: one golden test. Runs `sljit run …` as a user would, with `--csv` into the
// build tree, and compares the table with the stored reference; with SLJIT_BLESS=1 (and
// --may-bless) it stores the new table as the reference instead.
//
//   golden_check --ref REF.csv --out OUT.csv --tol REL [--may-bless] -- SLJIT run ARGS…
#include "tests/golden/csv_table.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace {

using sljit::golden::Comparison;
using sljit::golden::CsvTable;

struct Args {
    std::string ref, out;
    double tol = -1;
    bool may_bless = false;
    std::vector<std::string> command;
};

const char* kUsage = "usage: golden_check --ref REF.csv --out OUT.csv --tol REL [--may-bless] -- "
                     "SLJIT run ARGS...\n";

bool parse_args(int argc, char** argv, Args& a) {
    int i = 1;
    for (; i < argc; ++i) {
        std::string arg = argv[i];
        if (arg == "--") break;
        bool has_value = i + 1 < argc;
        if (arg == "--ref" && has_value)
            a.ref = argv[++i];
        else if (arg == "--out" && has_value)
            a.out = argv[++i];
        else if (arg == "--tol" && has_value)
            a.tol = std::strtod(argv[++i], nullptr);
        else if (arg == "--may-bless")
            a.may_bless = true;
        else
            return false;
    }
    for (++i; i < argc; ++i)
        a.command.push_back(argv[i]);
    return !a.ref.empty() && !a.out.empty() && a.tol >= 0 && !a.command.empty();
}

bool read_file(const std::string& path, std::string& text) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    std::ostringstream ss;
    ss << in.rdbuf();
    text = ss.str();
    return true;
}

// Runs the command (no shell, so nothing needs quoting) and returns its exit status; its
// diagnostics go to our stderr, where ctest shows them.
int run_command(const std::vector<std::string>& command) {
    std::vector<char*> argv;
    for (const std::string& s : command)
        argv.push_back(const_cast<char*>(s.c_str()));
    argv.push_back(nullptr);
    pid_t pid = fork();
    if (pid < 0) return -1;
    if (pid == 0) {
        execv(argv[0], argv.data());
        std::fprintf(stderr, "golden_check: cannot run %s: %s\n", argv[0], std::strerror(errno));
        _exit(127);
    }
    int status = 0;
    while (waitpid(pid, &status, 0) < 0)
        if (errno != EINTR) return -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string shell_line(const std::vector<std::string>& command) {
    std::string s;
    for (const std::string& w : command)
        s += (s.empty() ? "" : " ") + w;
    return s;
}

bool bless(const std::string& table, const std::string& ref) {
    std::ofstream out(ref, std::ios::binary | std::ios::trunc);
    out << table;
    out.close();
    if (!out) {
        std::fprintf(stderr, "golden_check: cannot write %s\n", ref.c_str());
        return false;
    }
    std::printf("golden_check: blessed %s\n", ref.c_str());
    return true;
}

} // namespace

int main(int argc, char** argv) {
    Args a;
    if (!parse_args(argc, argv, a)) {
        std::fputs(kUsage, stderr);
        return 2;
    }
    std::vector<std::string> command = a.command;
    command.insert(command.end(), {"--csv", a.out});
    std::remove(a.out.c_str()); // a stale table must not pass for this run's
    int status = run_command(command);
    std::string got_text;
    if (status != 0 || !read_file(a.out, got_text)) {
        std::fprintf(stderr, "golden_check: `%s` failed (exit status %d)\n",
                     shell_line(command).c_str(), status);
        return 1;
    }
    const char* bless_env = std::getenv("SLJIT_BLESS");
    const bool blessing = a.may_bless && bless_env && std::strcmp(bless_env, "1") == 0;
    if (blessing) return bless(got_text, a.ref) ? 0 : 1;

    std::string want_text, error;
    if (!read_file(a.ref, want_text)) {
        std::fprintf(stderr, "golden_check: no reference %s (make it with SLJIT_BLESS=1)\n",
                     a.ref.c_str());
        return 1;
    }
    CsvTable got, want;
    if (!sljit::golden::parse_csv(got_text, got, error)) {
        std::fprintf(stderr, "golden_check: %s: %s\n", a.out.c_str(), error.c_str());
        return 1;
    }
    if (!sljit::golden::parse_csv(want_text, want, error)) {
        std::fprintf(stderr, "golden_check: %s: %s\n", a.ref.c_str(), error.c_str());
        return 1;
    }
    Comparison c = sljit::golden::compare_tables(got, want, {a.tol});
    std::printf("golden_check: %zu values, worst |diff| / max(|want|, 1) = %.3g (tolerance %.3g)\n",
                want.rows.size() * want.columns.size(), c.worst, a.tol);
    if (c.ok()) return 0;
    std::fprintf(stderr, "golden_check: `%s` differs from %s\n%s", shell_line(command).c_str(),
                 a.ref.c_str(), c.report.c_str());
    return 1;
}
