#include "hoikit/io/base/csv.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "hoikit/testing/errors.h"

namespace hoikit {
namespace {

using testing::ErrorMessage;

TEST(CsvTable, SkipsBlankLinesAndCommentsAndCountsLines) {
  const CsvTable t = CsvTable::Parse(
      "# a comment\n\n  id , name ,value\n1,a,0.5\n\n   # another\n2, \"b, c\" "
      ",-3e-2\r\n",
      "t.csv");
  EXPECT_EQ(t.header(), (std::vector<std::string>{"id", "name", "value"}));
  EXPECT_EQ(t.header_line(), 3);
  ASSERT_EQ(t.num_rows(), 2u);
  EXPECT_EQ(t.Line(0), 4);
  EXPECT_EQ(t.Line(1), 7);
  EXPECT_EQ(t.Int(1, "id"), 2);
  EXPECT_EQ(t.String(1, "name"), "b, c");
  EXPECT_EQ(t.Double(1, "value"), -3e-2);
  EXPECT_EQ(t.ColumnIndex("value"), 2);
  EXPECT_EQ(t.ColumnIndex("nope"), -1);
}

TEST(CsvTable, NumberForms) {
  const CsvTable t = CsvTable::Parse("v\n.5\n1.\n+2\n1E3\n-0\n 7 \n", "n.csv");
  EXPECT_EQ(t.Double(0, "v"), 0.5);
  EXPECT_EQ(t.Double(1, "v"), 1.0);
  EXPECT_EQ(t.Double(2, "v"), 2.0);
  EXPECT_EQ(t.Double(3, "v"), 1000.0);
  EXPECT_EQ(t.Double(4, "v"), 0.0);
  EXPECT_EQ(t.Int(5, "v"), 7);
  EXPECT_EQ(t.Int(2, "v"), 2);
  EXPECT_EQ(ErrorMessage([&] { t.Int(0, "v"); }), "n.csv:2: v: not an integer: '.5'");
}

TEST(CsvTable, QuotedQuotes) {
  const CsvTable t = CsvTable::Parse("a,b\n\"say \"\"hi\"\"\",\"\"\n", "q.csv");
  EXPECT_EQ(t.String(0, "a"), "say \"hi\"");
  EXPECT_EQ(t.String(0, "b"), "");
}

TEST(CsvTable, ErrorsNameFileLineAndColumn) {
  const CsvTable t =
      CsvTable::Parse("id,x\n1,0.5\n\n2,0.1.2\nx3,1\n4,nan\n5,1e999\n", "m.csv");
  EXPECT_EQ(ErrorMessage([&] { t.Double(1, "x"); }), "m.csv:4: x: not a number: '0.1.2'");
  EXPECT_EQ(ErrorMessage([&] { t.Int(2, "id"); }), "m.csv:5: id: not an integer: 'x3'");
  EXPECT_EQ(ErrorMessage([&] { t.Double(3, "x"); }),
            "m.csv:6: x: value is not finite: 'nan'");
  EXPECT_EQ(ErrorMessage([&] { t.Double(4, "x"); }),
            "m.csv:7: x: number out of the range of a double: '1e999'");
  EXPECT_EQ(ErrorMessage([&] { t.Double(0, "y"); }), "m.csv:2: y: missing column");
  EXPECT_EQ(ErrorMessage([&] {
              t.RequireColumns({"id", "z"});
            }),
            "m.csv:1: z: missing column");
}

TEST(CsvTable, StructuralErrors) {
  EXPECT_EQ(ErrorMessage([] { CsvTable::Parse("a,b\n1,2\n1,2,3\n", "s.csv"); }),
            "s.csv:3: expected 2 fields (as the header), found 3");
  EXPECT_EQ(
      ErrorMessage([] { CsvTable::Parse("# only\n\n", "e.csv"); }),
      "e.csv: the file has no header line (hint: the first line that is not blank or "
      "a # comment names the columns)");
  EXPECT_EQ(ErrorMessage([] { CsvTable::Parse("a,,b\n", "h.csv"); }),
            "h.csv:1: empty column name (column 2)");
  EXPECT_EQ(ErrorMessage([] { CsvTable::Parse("a,b,a\n", "h.csv"); }),
            "h.csv:1: column 'a' appears twice");
  EXPECT_NE(ErrorMessage([] {
              CsvTable::Parse("a,b\n\"x,1\n", "u.csv");
            }).find("u.csv:2: malformed quoted field"),
            std::string::npos);
}

TEST(CsvTable, MissingFileIsBadInput) {
  EXPECT_EQ(ErrorMessage([] { CsvTable::Read("/nonexistent/hoikit.csv"); },
                         ErrorKind::kBadInput),
            "/nonexistent/hoikit.csv: no such file (hint: check the path)");
}

TEST(CsvWriter, QuotesWhatNeedsQuotingAndParsesBack) {
  CsvWriter w({"name", "note"});
  w.AddComment("generated");
  const std::vector<std::string> row = {"#tag", "a, \"b\" "};
  w.AddRow(row);
  w.AddRow({"plain", ""});
  const CsvTable t = CsvTable::Parse(w.str(), "w.csv");
  ASSERT_EQ(t.num_rows(), 2u);
  EXPECT_EQ(t.Row(0), row);
  EXPECT_EQ(t.String(1, "name"), "plain");
}

TEST(FormatDouble, ShortestTextThatRoundTripsExactly) {
  EXPECT_EQ(FormatDouble(0.1), "0.1");
  EXPECT_EQ(FormatDouble(-2.0), "-2");
  EXPECT_EQ(FormatDouble(1e-20), "1e-20");
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-300, 300);
  for (int i = 0; i < 10000; ++i) {
    const double v = std::ldexp(mantissa(rng), exponent(rng));
    const CsvTable t = CsvTable::Parse("v\n" + FormatDouble(v) + "\n", "r.csv");
    ASSERT_EQ(t.Double(0, "v"), v) << FormatDouble(v);
  }
  const double tiny = std::numeric_limits<double>::denorm_min();
  EXPECT_EQ(CsvTable::Parse("v\n" + FormatDouble(tiny) + "\n", "d.csv").Double(0, "v"),
            tiny);
}

}  // namespace
}  // namespace hoikit
