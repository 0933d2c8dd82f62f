// The golden comparer itself: parsing, the tolerance rule, and what a failure report shows.
#include "tests/golden/csv_table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace sljit::golden {
namespace {

CsvTable parse_ok(const std::string& text) {
    CsvTable t;
    std::string error;
    EXPECT_TRUE(parse_csv(text, t, error)) << error;
    return t;
}

TEST(GoldenCsv, ParsesHeaderAndRows) {
    CsvTable t = parse_ok("x,y,Ci[0]\n0,0,0.5\n1,0,-1e-08\n");
    ASSERT_EQ(t.columns, (std::vector<std::string>{"x", "y", "Ci[0]"}));
    ASSERT_EQ(t.rows.size(), 2u);
    EXPECT_EQ(t.rows[1][2], -1e-08);
    // A float printed with %.9g reads back to the same float.
    EXPECT_EQ(float(parse_ok("v\n0.590163946\n").rows[0][0]), 0.590163946f);
    CsvTable special = parse_ok("a,b\nnan,-inf\r\n");
    EXPECT_TRUE(std::isnan(special.rows[0][0]));
    EXPECT_EQ(special.rows[0][1], -std::numeric_limits<double>::infinity());
}

TEST(GoldenCsv, MalformedTablesAreErrorsNamingTheLine) {
    CsvTable t;
    std::string error;
    EXPECT_FALSE(parse_csv("", t, error));
    EXPECT_FALSE(parse_csv("x,y\n1,2\n3\n", t, error));
    EXPECT_NE(error.find("line 3"), std::string::npos) << error;
    EXPECT_FALSE(parse_csv("x,y\n1,zz\n", t, error));
    EXPECT_NE(error.find("\"zz\""), std::string::npos) << error;
    EXPECT_FALSE(parse_csv("x\n1e999\n", t, error)); // out of range is not a number we wrote
}

TEST(GoldenCsv, ToleranceIsRelativeToTheLargerOfValueAndOne) {
    const Tolerance tol{1e-6};
    EXPECT_TRUE(values_match(1.0, 1.0, {0}));
    EXPECT_TRUE(values_match(100.00005, 100.0, tol)); // 5e-7 relative
    EXPECT_FALSE(values_match(100.0002, 100.0, tol));
    EXPECT_TRUE(values_match(1e-7, 0.0, tol)); // small values: absolute 1e-6
    EXPECT_FALSE(values_match(3e-6, 0.0, tol));
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    EXPECT_TRUE(values_match(nan, nan, tol));
    EXPECT_FALSE(values_match(nan, 0.0, tol));
    EXPECT_FALSE(values_match(0.0, nan, tol));
    EXPECT_TRUE(values_match(inf, inf, tol));
    EXPECT_FALSE(values_match(-inf, inf, tol));
    EXPECT_FALSE(values_match(1e308, inf, tol));
}

TEST(GoldenCsv, ReportNamesRowColumnAndBothValues) {
    CsvTable want = parse_ok("x,y,Ci[0],Ci[1]\n0,0,0.5,0.25\n1,0,0.5,0.25\n");
    CsvTable got = parse_ok("x,y,Ci[0],Ci[1]\n0,0,0.5,0.25\n1,0,0.5,0.75\n");
    Comparison c = compare_tables(got, want, {1e-6});
    EXPECT_FALSE(c.ok());
    EXPECT_EQ(c.mismatches, 1u);
    EXPECT_DOUBLE_EQ(c.worst, 0.5);
    EXPECT_NE(c.report.find("row 2 (x=1, y=0) Ci[1]: got 0.75, want 0.25"), std::string::npos)
        << c.report;
    EXPECT_TRUE(compare_tables(want, want, {0}).ok());
}

TEST(GoldenCsv, ShapeDifferencesFail) {
    CsvTable want = parse_ok("x,y,Ci[0]\n0,0,1\n1,0,1\n");
    Comparison cols = compare_tables(parse_ok("x,y,Oi[0]\n0,0,1\n1,0,1\n"), want, {1});
    EXPECT_FALSE(cols.ok());
    EXPECT_NE(cols.report.find("columns differ"), std::string::npos);
    Comparison rows = compare_tables(parse_ok("x,y,Ci[0]\n0,0,1\n"), want, {1});
    EXPECT_FALSE(rows.ok());
    EXPECT_NE(rows.report.find("got 1 rows, want 2"), std::string::npos) << rows.report;
}

TEST(GoldenCsv, LongReportsAreCut) {
    std::string a = "v\n", b = "v\n";
    for (int i = 0; i < 30; ++i)
        a += "0\n", b += "1\n";
    Comparison c = compare_tables(parse_ok(a), parse_ok(b), {0}, 5);
    EXPECT_EQ(c.mismatches, 30u);
    EXPECT_NE(c.report.find("and 25 more"), std::string::npos) << c.report;
}

} // namespace
} // namespace sljit::golden
