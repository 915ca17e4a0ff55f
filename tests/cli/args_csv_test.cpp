// The shared CLI helpers (hostsim/cli/args, hostsim/cli/csv): flag syntax, usage errors, strict
// number parsing, CSV quoting and the row/column in every CSV error.
#include <gtest/gtest.h>

#include <sstream>

#include "args.h"
#include "csv.h"

namespace cli = stiffis::cli;

namespace {

cli::ArgParser make_parser() {
  cli::ArgParser p("stiffis test", "FILE [options]", "A parser for tests.");
  p.positional("FILE", "a file");
  p.option("samples", "N", "sample count");
  p.option("set", "NAME=VALUE", "an input", cli::Repeat::kMany);
  p.flag("explain", "explain");
  return p;
}

std::string usage_error(const std::vector<std::string>& args) {
  try {
    (void)make_parser().parse(args);
  } catch (const cli::UsageError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(Args, BothValueSpellingsRepeatsAndPositionals) {
  const auto a =
      make_parser().parse({"f.fcl", "--samples", "11", "--set=x=1", "--set", "y=-2", "--explain"});
  ASSERT_EQ(a.positionals().size(), 1u);
  EXPECT_EQ(a.positionals()[0], "f.fcl");
  EXPECT_EQ(a.value("samples").value(), "11");
  ASSERT_EQ(a.values("set").size(), 2u);
  EXPECT_EQ(a.values("set")[0], "x=1");
  EXPECT_EQ(a.values("set")[1], "y=-2");  // a value may start with '-'
  EXPECT_TRUE(a.has("explain"));
  EXPECT_FALSE(a.has("nothing"));
  EXPECT_TRUE(a.values("nothing").empty());
}

TEST(Args, DoubleDashAndStdinArePositionals) {
  const auto a = make_parser().allow_extra_positionals().parse({"-", "--", "--explain"});
  ASSERT_EQ(a.positionals().size(), 2u);
  EXPECT_EQ(a.positionals()[1], "--explain");
  EXPECT_FALSE(a.has("explain"));
}

TEST(Args, UsageErrorsNameTheProblem) {
  EXPECT_EQ(usage_error({"f", "--bogus"}), "unknown flag '--bogus'");
  EXPECT_EQ(usage_error({"f", "--bogus=3"}), "unknown flag '--bogus'");
  EXPECT_EQ(usage_error({"f", "-x"}), "unknown flag '-x'");
  EXPECT_EQ(usage_error({"f", "--samples"}), "option '--samples' needs a value (N)");
  EXPECT_EQ(usage_error({"f", "--samples=1", "--samples=2"}),
            "option '--samples' given more than once");
  EXPECT_EQ(usage_error({"f", "--explain=yes"}), "flag '--explain' takes no value");
  EXPECT_EQ(usage_error({}), "missing argument FILE");
  EXPECT_EQ(usage_error({"a", "b"}), "unexpected argument 'b'");
}

TEST(Args, HelpWinsAndListsEveryOption) {
  const auto p = make_parser();
  EXPECT_TRUE(p.parse(std::vector<std::string>{"--help", "--bogus"}).help_requested());
  const std::string help = p.help_text();
  for (const char* word : {"usage: stiffis test FILE [options]", "--samples N", "--set NAME=VALUE",
                           "(repeatable)", "--explain", "--help", "FILE"}) {
    EXPECT_NE(help.find(word), std::string::npos) << word << "\n" << help;
  }
}

TEST(Args, NumbersAreParsedStrictly) {
  EXPECT_EQ(cli::to_finite_double("1.5").value(), 1.5);
  EXPECT_EQ(cli::to_finite_double(" -2e3 ").value(), -2000.0);
  EXPECT_EQ(cli::to_finite_double("+0.25").value(), 0.25);
  for (const char* bad :
       {"", " ", "1.5x", "abc", "nan", "inf", "-inf", "1e999", "0x10", "1,5", "++1", "1 2"}) {
    EXPECT_FALSE(cli::to_finite_double(bad).has_value()) << bad;
  }
  EXPECT_EQ(cli::to_integer("101", 2, 10001).value(), 101);
  EXPECT_FALSE(cli::to_integer("1", 2, 10001).has_value());
  EXPECT_FALSE(cli::to_integer("10.5", 2, 10001).has_value());
  EXPECT_FALSE(cli::to_integer("99999999999999999999", 2, 10001).has_value());
  try {
    (void)cli::parse_integer_arg("abc", "--samples", 2, 10001);
    FAIL();
  } catch (const cli::UsageError& e) {
    EXPECT_STREQ(e.what(), "--samples: expected an integer in [2, 10001], got 'abc'");
  }
}

TEST(Args, Assignments) {
  const auto [name, value] = cli::parse_numeric_assignment("stiffness=1200.5", "--set");
  EXPECT_EQ(name, "stiffness");
  EXPECT_EQ(value, 1200.5);
  EXPECT_THROW((void)cli::parse_assignment("stiffness", "--set"), cli::UsageError);
  EXPECT_THROW((void)cli::parse_assignment("=3", "--set"), cli::UsageError);
  try {
    (void)cli::parse_numeric_assignment("x=1e", "--set");
    FAIL();
  } catch (const cli::UsageError& e) {
    EXPECT_STREQ(e.what(), "--set x: not a finite number: '1e'");
  }
  EXPECT_TRUE(cli::iequals("Stiffness", "stiffNESS"));
  EXPECT_TRUE(cli::iends_with("a/B.FCL", ".fcl"));
  EXPECT_FALSE(cli::iends_with("fcl", ".fcl"));
}

TEST(Csv, HeaderLookupAndRowColumnInErrors) {
  std::istringstream in("q1,q2,note\n1,2,ok\n3,abc,x\n4\n");
  cli::CsvReader r(in, "stdin");
  EXPECT_EQ(r.require_column("q2"), 1u);
  EXPECT_EQ(r.find_column("Q2").value(), 1u);  // one header rule: case is ignored
  try {
    (void)r.require_column("q3");
    FAIL();
  } catch (const cli::CsvError& e) {
    EXPECT_STREQ(e.what(), "stdin:1: no column 'q3' in the header (columns: q1, q2, note)");
  }
  cli::CsvRow row;
  ASSERT_TRUE(r.next(row));
  EXPECT_EQ(row.line, 2u);
  EXPECT_EQ(r.number(row, 1), 2.0);
  ASSERT_TRUE(r.next(row));
  EXPECT_EQ(row.line, 3u);
  try {
    (void)r.number(row, 1);
    FAIL();
  } catch (const cli::CsvError& e) {
    EXPECT_STREQ(e.what(), "stdin:3: column 2 'q2': not a number: 'abc'");
  }
  try {
    (void)r.next(row);
    FAIL();
  } catch (const cli::CsvError& e) {
    EXPECT_STREQ(e.what(), "stdin:4: 1 field, the header has 3");
  }
}

// A decimal number beyond double's range is named as out of range, not as "not a number".
TEST(Csv, NumbersBeyondDoubleRangeAreOutOfRange) {
  std::istringstream in("q1\n1e-400\n-1e400\n0e-999\n");
  cli::CsvReader r(in, "stdin");
  cli::CsvRow row;
  const auto message = [&] {
    try {
      (void)r.number(row, 0);
    } catch (const cli::CsvError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  ASSERT_TRUE(r.next(row));
  EXPECT_EQ(message(),
            "stdin:2: column 1 'q1': out of range (underflow: nonzero magnitude below 2.2e-308): "
            "'1e-400'");
  ASSERT_TRUE(r.next(row));
  EXPECT_EQ(message(),
            "stdin:3: column 1 'q1': out of range (overflow: magnitude above 1.8e308): '-1e400'");
  ASSERT_TRUE(r.next(row));
  EXPECT_EQ(message(), "accepted");  // a zero mantissa is zero at any exponent
}

TEST(Csv, QuotedFieldsAndLineCounting) {
  std::istringstream in("a,b\n\"x,1\",\"say \"\"hi\"\"\"\r\n\n\"two\nlines\",2\n3,\n");
  cli::CsvReader r(in, "f.csv");
  cli::CsvRow row;
  ASSERT_TRUE(r.next(row));
  EXPECT_EQ(row.fields[0], "x,1");
  EXPECT_EQ(row.fields[1], "say \"hi\"");
  ASSERT_TRUE(r.next(row));
  EXPECT_EQ(row.line, 4u);
  EXPECT_EQ(row.fields[0], "two\nlines");
  ASSERT_TRUE(r.next(row));
  EXPECT_EQ(row.line, 6u);  // the quoted newline counts as a line
  try {
    (void)r.number(row, 1);
    FAIL();
  } catch (const cli::CsvError& e) {
    EXPECT_STREQ(e.what(), "f.csv:6: column 2 'b': empty field");
  }
  EXPECT_FALSE(r.next(row));
}

TEST(Csv, HeaderProblems) {
  std::istringstream empty("");
  EXPECT_THROW(cli::CsvReader(empty, "stdin"), cli::CsvError);
  std::istringstream dup("a,b,a\n");
  try {
    cli::CsvReader r(dup, "stdin");
    FAIL();
  } catch (const cli::CsvError& e) {
    EXPECT_STREQ(e.what(), "stdin:1: header column 3: duplicate column name 'a'");
  }
  std::istringstream unterminated("a\n\"open\n");
  cli::CsvReader r(unterminated, "stdin");
  cli::CsvRow row;
  try {
    (void)r.next(row);
    FAIL();
  } catch (const cli::CsvError& e) {
    EXPECT_STREQ(e.what(), "stdin:2: unterminated quoted field (opened on this line)");
  }
}

TEST(Csv, WriterQuotesOnlyWhenNeededAndRoundTripsDoubles) {
  std::ostringstream out;
  {
    cli::CsvWriter w(out);
    w.field("plain").field("a,b").field("q\"").field(0.1).end_row();
    w.row({" lead", ""});
  }
  EXPECT_EQ(out.str(), "plain,\"a,b\",\"q\"\"\",0.10000000000000001\n\" lead\",\n");
  const double x = 16.323049999999999;
  EXPECT_EQ(std::stod(cli::format_double(x)), x);
}
