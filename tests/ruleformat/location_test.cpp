// Every diagnostic of both readers points inside its input: the line exists and the column is at
// most one past the line's end (tests/fuzz/location_within_input.h, the fuzz targets' check).
// Pins the cases that once reported a garbage column (control bytes, CR-only files, binary).
#include <gtest/gtest.h>

#include <random>
#include <string>

#include <stiffis/ruleformat/ruleformat.h>
#include <stiffis/text/diagnostic.h>
#include "../fuzz/location_within_input.h"
#include "ruleformat_test_util.h"

namespace stiffis::ruleformat {
namespace {

using test::make_system;
using test::read_source_file;

struct Outcome {
  bool loaded = false;
  fuzzy::Diagnostic error;
};

Outcome load_text(RuleFormat format, const std::string& text) {
  static auto system = make_system();
  Outcome out;
  out.loaded = load(format, text, *system, out.error);
  return out;
}

std::string replace_all(std::string text, char from, char to) {
  for (char& c : text) {
    if (c == from) c = to;
  }
  return text;
}

TEST(DiagnosticLocation, ControlCharacterInAFisLineIsReportedAtItsColumn) {
  const Outcome got = load_text(RuleFormat::kFis, "[System]\nName='a\tb\x01'\n");
  ASSERT_FALSE(got.loaded);
  EXPECT_EQ(got.error.where.line, 2u);
  EXPECT_EQ(got.error.where.column, 10u);
  EXPECT_EQ(got.error.message(), "unexpected control character 0x01");
  char line[256];  // what stiffis-firmware --check prints
  EXPECT_EQ(format_diagnostic("ctl.fis", got.error, line),
            "ctl.fis:2:10: error: unexpected control character 0x01");
}

TEST(DiagnosticLocation, EveryControlByteIsReportedWhereItStandsInBothFormats) {
  for (int byte = 0; byte < 0x20; ++byte) {
    if (byte == '\t' || byte == '\n') continue;
    SCOPED_TRACE(byte);
    std::string fis = "[System]\nName='ab'\n";
    fis[16] = static_cast<char>(byte);  // the 'b'
    const Outcome f = load_text(RuleFormat::kFis, fis);
    ASSERT_FALSE(f.loaded);
    EXPECT_EQ(f.error.where.line, 2u);
    EXPECT_EQ(f.error.where.column, 8u);
    std::string fcl = "FUNCTION_BLOCK a\nVAR_INPUT x : REAL; END_VAR\n";
    fcl[35] = static_cast<char>(byte);  // the ';' after REAL
    const Outcome l = load_text(RuleFormat::kFcl, fcl);
    ASSERT_FALSE(l.loaded);
    if (byte == '\r' || byte == '\f' || byte == '\v') continue;  // blanks in FCL
    EXPECT_EQ(l.error.where.line, 2u);
    EXPECT_EQ(l.error.where.column, 19u);
  }
}

TEST(DiagnosticLocation, CrOnlyFisIsRefusedAtTheFirstCarriageReturn) {
  const Outcome got = load_text(
      RuleFormat::kFis, replace_all(read_source_file("rules/ur5e_stability.fis"), '\n', '\r'));
  ASSERT_FALSE(got.loaded);
  EXPECT_EQ(got.error.where.line, 1u);
  EXPECT_EQ(got.error.where.column, 9u);  // after "[System]"
  EXPECT_EQ(got.error.message(),
            "carriage return inside a line: lines end in LF or CR LF, not CR alone");
}

TEST(DiagnosticLocation, CrOnlyFclLoadsAndALineCommentEndsAtTheCarriageReturn) {
  const std::string text =
      "// written on a classic Mac\n" + read_source_file("rules/ur5e_stability.fcl");
  const Outcome got = load_text(RuleFormat::kFcl, replace_all(text, '\n', '\r'));
  EXPECT_TRUE(got.loaded) << got.error.where.line << ":" << got.error.where.column << ": "
                          << got.error.message();
}

// Binary input and shipped files with bytes overwritten: whatever fails, fails in bounds.
TEST(DiagnosticLocation, BinaryAndCorruptedInputsReportLocationsInsideTheInput) {
  const std::string fcl = read_source_file("rules/ur5e_stability.fcl");
  const std::string fis = read_source_file("rules/ur5e_stability.fis");
  std::mt19937 random(9);
  std::uniform_int_distribution<int> byte(0, 255);
  std::size_t failures = 0;
  for (int run = 0; run < 3000; ++run) {
    const bool as_fis = run % 2 == 0;
    std::string text;
    if (run % 3 == 0) {
      text.resize(static_cast<std::size_t>(byte(random)) * 4);
      for (char& c : text) c = static_cast<char>(byte(random));
    } else {
      text = as_fis ? fis : fcl;
      for (int k = 0; k < 1 + run % 5; ++k) {
        const std::size_t at = static_cast<std::size_t>(random()) % text.size();
        text[at] = static_cast<char>(byte(random));
      }
    }
    const Outcome got = load_text(as_fis ? RuleFormat::kFis : RuleFormat::kFcl, text);
    if (got.loaded) continue;
    ++failures;
    ASSERT_TRUE(fuzz::location_within_input(text, got.error.where))
        << "run " << run << " at " << got.error.where.line << ":" << got.error.where.column << ": "
        << got.error.message();
  }
  EXPECT_GT(failures, 1000u);
}

}  // namespace
}  // namespace stiffis::ruleformat
