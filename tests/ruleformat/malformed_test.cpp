// The malformed-file corpus: every tests/ruleformat/malformed/*.fcl|*.fis names its expected
// diagnostic on its first line, `(* expect: LINE:COL: error: MESSAGE *)` (or `// expect:`) or
// `% expect: LINE:COL: error: MESSAGE`; loading must fail with exactly that text.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <stiffis/ruleformat/ruleformat.h>
#include <stiffis/text/diagnostic.h>
#include "ruleformat_test_util.h"

namespace stiffis::ruleformat {
namespace {

std::string expectation(const std::string& text) {
  const std::string first = text.substr(0, text.find('\n'));
  const std::size_t at = first.find("expect: ");
  if (at == std::string::npos) return {};
  std::string rest = first.substr(at + 8);
  if (rest.size() >= 3 && rest.compare(rest.size() - 3, 3, " *)") == 0)
    rest.resize(rest.size() - 3);
  return rest;
}

TEST(MalformedCorpus, EveryFileFailsWithItsExactDiagnostic) {
  const std::filesystem::path dir =
      std::filesystem::path(STIFFIS_SOURCE_DIR) / "tests/ruleformat/malformed";
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  std::size_t checked = 0;
  auto system = test::make_system();
  for (const auto& path : files) {
    const std::string name = path.filename().string();
    const RuleFormat format = format_of(name);
    ASSERT_NE(format, RuleFormat::kUnknown) << name << ": neither .fcl nor .fis";
    const std::string text = test::read_source_file("tests/ruleformat/malformed/" + name);
    const std::string expected = expectation(text);
    ASSERT_FALSE(expected.empty()) << name << ": first line lacks 'expect: '";
    fuzzy::Diagnostic error;
    EXPECT_FALSE(load(format, text, *system, error)) << name << " loaded";
    char buffer[400];
    const std::string got(format_diagnostic("", error, buffer));
    EXPECT_EQ(got.substr(1), expected) << name;  // drop the ':' after the empty file name
    ++checked;
  }
  // docs/testing.md's test table states the corpus size; a file lost or added must show here.
  EXPECT_EQ(checked, 98u);  // readme-tests: rule-file 98
}

}  // namespace
}  // namespace stiffis::ruleformat
