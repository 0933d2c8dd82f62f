// The golden tests' value tables: parsing the CSV that `sljit run --csv` writes, and comparing
// a run's table with the stored one under a stated tolerance, with a readable report.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace sljit::golden {

// A header line of column names, then rows of numbers (`x,y,Ci[0],…`). Numbers keep the
// precision of the text (`%.9g` round-trips a float exactly); "nan" and "inf" parse as such.
struct CsvTable {
    std::vector<std::string> columns;
    std::vector<std::vector<double>> rows;
};

// Parses `text`; on a malformed table returns false with `error` naming the line.
bool parse_csv(const std::string& text, CsvTable& out, std::string& error);

// A value matches its reference when |got − want| ≤ relative · max(|want|, 1), or when both
// are NaN, or both the same infinity. The scale floor of 1 is there because shading results
// are colours and positions of order 1: a rounding difference in an intermediate of that size
// moves a small result by an absolute amount, not by a fraction of the result.
struct Tolerance {
    double relative = 0;
};

bool values_match(double got, double want, Tolerance tol);

struct Comparison {
    bool same_shape = true;     // same columns, same number of rows
    std::size_t mismatches = 0; // values outside the tolerance
    double worst = 0;           // max |got − want| / max(|want|, 1) over finite pairs
    std::string report;         // what differs (shape, then up to `max_listed` values)
    bool ok() const { return same_shape && mismatches == 0; }
};

// Compares `got` with the reference `want`. The report lists the first `max_listed`
// differing values as "row N (x=…, y=…) column: got G, want W, |diff| D".
Comparison compare_tables(const CsvTable& got, const CsvTable& want, Tolerance tol,
                          std::size_t max_listed = 12);

} // namespace sljit::golden
