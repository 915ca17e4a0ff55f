// Messages that must name the real cause: a BOM is not an invisible bad token, a huge token is
// quoted cut with "...", numbers out of a double's range say so whatever their spelling.
#include <gtest/gtest.h>

#include <string>

#include <stiffis/ruleformat/ruleformat.h>
#include <stiffis/ruleformat/text.h>
#include "ruleformat/src/echo.h"
#include "ruleformat_test_util.h"

namespace stiffis::ruleformat {
namespace {

using test::make_system;
using test::read_source_file;

TEST(ReaderMessages, AUtf8BomIsAcceptedByBothReadersAndColumnsStartAfterIt) {
  const std::string bom = "\xEF\xBB\xBF";
  auto s = make_system();
  fuzzy::Diagnostic error;
  EXPECT_TRUE(load_fis(bom + read_source_file("rules/ur5e_stability.fis"), *s, error))
      << error.where.line << ":" << error.where.column << ": " << error.message();
  EXPECT_TRUE(load_fcl(bom + read_source_file("rules/ur5e_stability.fcl"), *s, error))
      << error.where.line << ":" << error.where.column << ": " << error.message();
  EXPECT_FALSE(load_fis(bom + "[Sistem]\n", *s, error));
  EXPECT_EQ(error.where.column, 1u);
  EXPECT_EQ(error.message(), "expected [System] first");
}

TEST(ReaderMessages, AHugeTokenIsQuotedCutToTheEchoLimit) {
  auto s = make_system();
  fuzzy::Diagnostic error;
  const std::string digits(100'000, '1');
  const std::string cut = std::string(kMaxEchoChars, '1') + "...";
  EXPECT_FALSE(load_fcl("FUNCTION_BLOCK " + digits + "x", *s, error));
  EXPECT_EQ(error.message(), "malformed number '" + cut + "'");
  EXPECT_FALSE(load_fcl("FUNCTION_BLOCK f VAR_INPUT " + digits, *s, error));
  EXPECT_EQ(error.message(), "expected a variable name or END_VAR, found '" + cut + "'");
  EXPECT_FALSE(load_fis("[System]\nNumInputs=" + digits + "\n", *s, error));
  EXPECT_EQ(error.message(), "number '" + cut +
                                 "' is out of range (overflow): its magnitude is above the "
                                 "largest double, 1.8e308");
  EXPECT_FALSE(load_fis("[System]\nName='x' " + std::string(50'000'000, 'z') + "\n", *s, error));
  EXPECT_EQ(error.message(),
            "unexpected '" + std::string(kMaxEchoChars, 'z') + "...' at the end of the line");
}

TEST(ReaderMessages, EchoShowsControlAndNonAsciiBytesAsHex) {
  EXPECT_STREQ(echo(std::string("a\0b\x7f\xC3\xA9", 6)).c_str(), "a\\x00b\\x7f\\xc3\\xa9");
  std::string hex;
  for (std::size_t i = 0; i < kMaxEchoChars; ++i) hex += "\\x01";
  EXPECT_EQ(echo(std::string(kMaxEchoChars + 1, '\x01')).c_str(), hex + "...");
}

TEST(ReaderMessages, OutOfRangeNumbersAreToldFromMalformedOnes) {
  fuzzy::Scalar v = 7;
  EXPECT_EQ(parse_number("1e-400", v), NumberStatus::kUnderflow);
  EXPECT_EQ(parse_number("-0.00000123e-330", v), NumberStatus::kUnderflow);
  EXPECT_EQ(parse_number("1e400", v), NumberStatus::kOverflow);
  EXPECT_EQ(parse_number("-123456e99999999999999", v), NumberStatus::kOverflow);
  EXPECT_EQ(parse_number("0.000001e310", v), NumberStatus::kOk);
  EXPECT_EQ(v, 1e304);
  EXPECT_EQ(parse_number("0e-99999", v), NumberStatus::kOk);
  EXPECT_EQ(v, 0);
  EXPECT_EQ(parse_number("1e-3x", v), NumberStatus::kMalformed);
  EXPECT_EQ(parse_number("inf", v), NumberStatus::kMalformed);
}

TEST(ReaderMessages, CountsUseTheRightNumber) {
  EXPECT_STREQ(plural(1, "rule", "rules"), "rule");
  EXPECT_STREQ(plural(0, "rule", "rules"), "rules");
  EXPECT_STREQ(plural(2, "rule", "rules"), "rules");
}

}  // namespace
}  // namespace stiffis::ruleformat
