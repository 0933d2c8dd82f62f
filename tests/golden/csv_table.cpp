// Parsing and comparing the golden tests' CSV value tables (see csv_table.h).
#include "tests/golden/csv_table.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace sljit::golden {
namespace {

std::vector<std::string> split_fields(const std::string& line) {
    std::vector<std::string> out;
    std::size_t start = 0;
    for (std::size_t i = 0; i <= line.size(); ++i)
        if (i == line.size() || line[i] == ',') {
            out.push_back(line.substr(start, i - start));
            start = i + 1;
        }
    return out;
}

bool parse_number(const std::string& field, double& out) {
    if (field.empty()) return false;
    char* end = nullptr;
    errno = 0;
    out = std::strtod(field.c_str(), &end);
    return *end == '\0' && errno != ERANGE;
}

std::string format_value(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    return buf;
}

// "row 12 (x=3, y=1)" when the table starts with x and y columns, else "row 12".
std::string row_label(const CsvTable& t, std::size_t r) {
    std::string s = "row " + std::to_string(r + 1);
    if (t.columns.size() >= 2 && t.columns[0] == "x" && t.columns[1] == "y")
        s += " (x=" + format_value(t.rows[r][0]) + ", y=" + format_value(t.rows[r][1]) + ")";
    return s;
}

std::string join(const std::vector<std::string>& names) {
    std::string s;
    for (const std::string& n : names)
        s += (s.empty() ? "" : ",") + n;
    return s;
}

} // namespace

bool parse_csv(const std::string& text, CsvTable& out, std::string& error) {
    out = CsvTable{};
    std::size_t line_no = 0, pos = 0;
    while (pos < text.size()) {
        std::size_t eol = text.find('\n', pos);
        std::string line =
            text.substr(pos, eol == std::string::npos ? std::string::npos : eol - pos);
        pos = eol == std::string::npos ? text.size() : eol + 1;
        ++line_no;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.empty()) continue;
        std::vector<std::string> fields = split_fields(line);
        if (out.columns.empty()) {
            out.columns = std::move(fields);
            continue;
        }
        if (fields.size() != out.columns.size()) {
            error = "line " + std::to_string(line_no) + " has " + std::to_string(fields.size()) +
                    " fields, the header " + std::to_string(out.columns.size());
            return false;
        }
        std::vector<double> row(fields.size());
        for (std::size_t i = 0; i < fields.size(); ++i)
            if (!parse_number(fields[i], row[i])) {
                error =
                    "line " + std::to_string(line_no) + ": \"" + fields[i] + "\" is not a number";
                return false;
            }
        out.rows.push_back(std::move(row));
    }
    if (out.columns.empty()) {
        error = "the table is empty (no header line)";
        return false;
    }
    return true;
}

bool values_match(double got, double want, Tolerance tol) {
    if (std::isnan(got) || std::isnan(want)) return std::isnan(got) && std::isnan(want);
    if (std::isinf(got) || std::isinf(want)) return got == want;
    return std::fabs(got - want) <= tol.relative * std::max(std::fabs(want), 1.0);
}

Comparison compare_tables(const CsvTable& got, const CsvTable& want, Tolerance tol,
                          std::size_t max_listed) {
    Comparison c;
    if (got.columns != want.columns) {
        c.same_shape = false;
        c.report += "columns differ:\n  got  " + join(got.columns) + "\n  want " +
                    join(want.columns) + "\n";
        return c;
    }
    if (got.rows.size() != want.rows.size()) {
        c.same_shape = false;
        c.report += "got " + std::to_string(got.rows.size()) + " rows, want " +
                    std::to_string(want.rows.size()) + "\n";
    }
    const std::size_t rows = std::min(got.rows.size(), want.rows.size());
    for (std::size_t r = 0; r < rows; ++r)
        for (std::size_t k = 0; k < want.columns.size(); ++k) {
            double g = got.rows[r][k], w = want.rows[r][k];
            if (std::isfinite(g) && std::isfinite(w))
                c.worst = std::max(c.worst, std::fabs(g - w) / std::max(std::fabs(w), 1.0));
            if (values_match(g, w, tol)) continue;
            if (++c.mismatches <= max_listed)
                c.report += "  " + row_label(want, r) + " " + want.columns[k] + ": got " +
                            format_value(g) + ", want " + format_value(w) + ", |diff| " +
                            format_value(std::fabs(g - w)) + "\n";
        }
    if (c.mismatches > max_listed)
        c.report += "  … and " + std::to_string(c.mismatches - max_listed) + " more\n";
    if (c.mismatches)
        c.report = std::to_string(c.mismatches) + " value(s) outside the tolerance " +
                   format_value(tol.relative) + " · max(|want|, 1):\n" + c.report;
    return c;
}

} // namespace sljit::golden
