// The decimal fallback of the rule formats (lib/ruleformat/src/decimal_fallback.h), used where
// the C++ library has no floating-point <charconv> (the studio's WebAssembly build), against
// std::to_chars / std::from_chars here, which the native build uses: the same text for every
// double and the same double for every text, exactly (no tolerance: a rule file converted in
// the browser must be the file `stiffis convert` writes).
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include "ruleformat/src/decimal_fallback.h"
#include "text/src/shortest_fallback.h"

namespace {

using stiffis::ruleformat::detail::decimal_to_double;
using stiffis::ruleformat::detail::DecimalParse;
using stiffis::ruleformat::detail::double_to_shortest;

std::string std_text(double v) {
  char buffer[400];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, r.ptr);
}

std::string fallback_text(double v) {
  char buffer[400];
  return std::string(buffer, double_to_shortest(v, buffer, sizeof buffer));
}

void expect_same_text(double v) {
  ASSERT_EQ(fallback_text(v), std_text(v)) << std::hexfloat << v;
}

void expect_same_parse(const std::string& text) {
  double expected = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), expected);
  double got = -1;
  const DecimalParse status = decimal_to_double(text, got);
  if (r.ec == std::errc() && r.ptr == text.data() + text.size()) {
    ASSERT_EQ(status, DecimalParse::kOk) << text;
    std::uint64_t a = 0;
    std::uint64_t b = 0;
    std::memcpy(&a, &expected, sizeof a);
    std::memcpy(&b, &got, sizeof b);
    ASSERT_EQ(a, b) << text;
  } else if (r.ec == std::errc::result_out_of_range) {
    ASSERT_TRUE(status == DecimalParse::kUnderflow || status == DecimalParse::kOverflow) << text;
  }
}

// Under qemu-user (STIFFIS_EMULATED) a fifth of the patterns: all of them took 52 s of the
// aarch64 suite's 1,058 s; the x86-64 builds check every one.
#ifdef STIFFIS_EMULATED
constexpr int kRandomPatterns = 40000;  // readme-tests: decimal-text 40,000
#else
constexpr int kRandomPatterns = 200000;  // readme-tests: decimal-text 200,000
#endif

TEST(DecimalFallback, ShortestTextIsToCharsForRandomBitPatterns) {
  std::mt19937_64 random(20261222);
  for (int i = 0; i < kRandomPatterns; ++i) {
    const std::uint64_t bits = random();
    double v = 0;
    std::memcpy(&v, &bits, sizeof v);
    if (!std::isfinite(v)) continue;
    expect_same_text(v);
    expect_same_parse(std_text(v));
  }
}

TEST(DecimalFallback, ShortestTextIsToCharsForRuleFileNumbers) {
  // Decimal values like the ones rule files hold, where %f and %e lengths tie or cross.
  for (long long m = -20000; m <= 20000; m += 7) {
    for (int e = -12; e <= 12; ++e) {
      const double v = static_cast<double>(m) * std::pow(10.0, e);
      expect_same_text(v);
      expect_same_parse(std_text(v));
    }
  }
  for (const double v :
       {0.0, 1.0, 1200.0, 100000.0, 1e21, 1e22, 1e-5, 1e-7, 0.0361, 271.78, -12.99346, 5e-324,
        std::numeric_limits<double>::min(), std::numeric_limits<double>::max(), 0.1 + 0.2}) {
    expect_same_text(v);
    expect_same_text(-v);
  }
}

TEST(DecimalFallback, ParsesAsFromChars) {
  for (const char* text : {"0", "-0", "1", "1.", ".5", "0.1", "1e5", "1E-5", "2.5e+3", "4.9e-324",
                           "2.4e-324", "1.7976931348623157e308", "123456789012345678901234567890",
                           "0.000000000000000000000000000001", "0e-999"}) {
    expect_same_parse(text);
  }
  double v = 0;
  EXPECT_EQ(decimal_to_double("1e-400", v), DecimalParse::kUnderflow);
  EXPECT_EQ(decimal_to_double("1e400", v), DecimalParse::kOverflow);
  EXPECT_EQ(decimal_to_double("0e-999", v), DecimalParse::kOk);
  for (const char* bad :
       {"", "-", ".", "e5", "1e", "1e+", "0x10", "inf", "nan", "1.2.3", "+1", " 1", "1 ", "1f"}) {
    EXPECT_EQ(decimal_to_double(bad, v), DecimalParse::kMalformed) << "'" << bad << "'";
  }
  EXPECT_EQ(decimal_to_double(std::string(2000, '1'), v), DecimalParse::kMalformed)
      << "longer than kMaxDecimalChars: refused, not cut";
}

TEST(DecimalFallback, TooSmallABufferWritesNothing) {
  char buffer[4];
  EXPECT_EQ(double_to_shortest(271.78, buffer, sizeof buffer), 0u);
  EXPECT_EQ(double_to_shortest(2.5, buffer, sizeof buffer), 3u);
}

}  // namespace
