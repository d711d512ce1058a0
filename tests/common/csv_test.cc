#include "common/csv.h"

#include <gtest/gtest.h>

#include <clocale>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "tests/testing/error_of.h"

namespace mixsim {
namespace {

using test_support::ErrorOf;

TEST(CsvTable, OneRuleForBomCrlfWhitespaceAndTrailingBlankLines) {
  const CsvTable t = CsvTable::Parse("\xEF\xBB\xBF t_s ,v_mps\r\n0, 1.5\r\n 0.1 ,\t2\r\n\r\n  \n", "r.csv");
  ASSERT_EQ(t.header(), (std::vector<std::string>{"t_s", "v_mps"}));
  ASSERT_EQ(t.num_rows(), 2u);
  EXPECT_EQ(t.Find("v_mps"), 1);
  EXPECT_EQ(t.Find("x"), -1);
  EXPECT_EQ(t.Text(1, 0), "0.1");
  EXPECT_DOUBLE_EQ(t.Number(1, 1), 2.0);
  EXPECT_EQ(t.Line(1), 3);
  const SourceMark m = t.Mark(1, 1);
  EXPECT_EQ(m.line, 3);
  EXPECT_EQ(m.col, 8);  // after " 0.1 ,\t"
}

TEST(CsvTable, NumbersAreLocaleIndependentAndFinite) {
  // A locale with a decimal comma must not change how "1.5" reads.
  const char* old = std::setlocale(LC_NUMERIC, nullptr);
  const std::string saved = old ? old : "C";
  std::setlocale(LC_NUMERIC, "de_DE.UTF-8");  // may not exist; C is fine too
  const CsvTable t = CsvTable::Parse("a,b,c\n1.5,+2,-3e2\n", "n.csv");
  EXPECT_DOUBLE_EQ(t.Number(0, 0), 1.5);
  EXPECT_DOUBLE_EQ(t.Number(0, 1), 2.0);
  EXPECT_DOUBLE_EQ(t.Number(0, 2), -300.0);
  std::setlocale(LC_NUMERIC, saved.c_str());
}

TEST(CsvTable, ExactErrors) {
  EXPECT_EQ(ErrorOf([] { CsvTable::Parse("", "e.csv"); }),
            "e.csv:1:1: expected a header line, got an empty file");
  EXPECT_EQ(ErrorOf([] { CsvTable::Parse("\n\n", "e.csv"); }),
            "e.csv:1:1: expected a header line, got an empty file");
  EXPECT_EQ(ErrorOf([] { CsvTable::Parse("a,b\n1,2\n\n3,4\n", "b.csv"); }),
            "b.csv:3:1: expected 2 fields, got an empty line");
  EXPECT_EQ(ErrorOf([] { CsvTable::Parse("a,b\n1\n", "f.csv"); }),
            "f.csv:2:2: expected 2 fields, got 1");
  EXPECT_EQ(ErrorOf([] { CsvTable::Parse("a,b\n1,2,3\n", "f.csv"); }),
            "f.csv:2:5: expected 2 fields, got 3");
  const CsvTable t = CsvTable::Parse("a,b,a\n1,,x\n", "v.csv");
  EXPECT_EQ(ErrorOf([&] { t.Number(0, 1); }), "v.csv:2:3: b: expected a finite number, got ''");
  EXPECT_EQ(ErrorOf([&] { t.Number(0, 2); }), "v.csv:2:4: a: expected a finite number, got 'x'");
  EXPECT_EQ(ErrorOf([&] { t.Integer(0, 0); t.Integer(0, 2); }),
            "v.csv:2:4: a: expected an integer, got 'x'");
  EXPECT_EQ(ErrorOf([&] { t.Find("a"); }), "v.csv:1:5: duplicate column 'a'");
  EXPECT_EQ(ErrorOf([&] { t.Require("t_s", "t_s,v_mps"); }),
            "v.csv:1:1: missing column 't_s'; expected a header with t_s,v_mps");
  const CsvTable inf = CsvTable::Parse("x\ninf\nnan\n1e999\n", "i.csv");
  for (std::size_t r = 0; r < 3; ++r) {
    EXPECT_NE(ErrorOf([&] { inf.Number(r, 0); }).find("expected a finite number"), std::string::npos);
  }
}

TEST(CsvTable, ReadNamesTheFile) {
  EXPECT_EQ(ErrorOf([] { CsvTable::Read("/nonexistent/x.csv"); }),
            "/nonexistent/x.csv: cannot read the file");
  const std::string dir = testing::TempDir();
  EXPECT_EQ(ErrorOf([&] { CsvTable::Read(dir); }), dir + ": expected a CSV file, got a directory");
  const std::string path = dir + "/csv_test_read.csv";
  std::ofstream(path) << "a\n1\n";
  EXPECT_DOUBLE_EQ(CsvTable::Read(path).Number(0, 0), 1.0);
  std::filesystem::remove(path);
}

TEST(ParseFiniteDouble, AcceptsOnlyAWholeFiniteNumber) {
  double v = 0.0;
  EXPECT_TRUE(ParseFiniteDouble("2.5", &v));
  EXPECT_DOUBLE_EQ(v, 2.5);
  EXPECT_FALSE(ParseFiniteDouble("", &v));
  EXPECT_FALSE(ParseFiniteDouble("2.5x", &v));
  EXPECT_FALSE(ParseFiniteDouble("nan", &v));
  EXPECT_FALSE(ParseFiniteDouble("+", &v));
}

}  // namespace
}  // namespace mixsim
