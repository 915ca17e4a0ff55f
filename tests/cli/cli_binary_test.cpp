// The built `stiffis` binary end to end (check, eval, convert, surface): exit codes, golden
// diagnostics, CSV round trips compared with the engine in-process, and the files it writes.
// Each test runs the binary through the shell with files for stdin/stdout/stderr.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <stiffis/fuzzy/engine.h>
#include <stiffis/ruleformat/ruleformat.h>
#include "csv.h"
#include "text_files.h"
#include "tree_paths.h"

namespace fs = std::filesystem;
namespace cli = stiffis::cli;
namespace fuzzy = stiffis::fuzzy;

namespace {

using stiffis::test::kShipped;
using stiffis::test::kSource;
using stiffis::test::kStiffis;
using stiffis::test::scratch;
const std::string kAsPrinted = kSource + "/rules/ur5e_stability_as_printed.fcl";
const std::string kTrends = "stability:+stiffness,-deformation,-damping";

using stiffis::test::Outcome;
using stiffis::test::read_text;
using stiffis::test::write_text;

// The directory of the running test, under the build tree (created, not cleared).
fs::path test_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  fs::path dir = fs::path(STIFFIS_BINARY_DIR) / "tests" / "cli_scratch" /
                 (std::string(info->test_suite_name()) + "." + info->name());
  fs::create_directories(dir);
  return dir;
}

// Runs `stiffis ARGS` from the source directory, stdin from `input`.
Outcome run_stiffis(const std::string& args, const std::string& input = "") {
  const fs::path dir = test_dir() / "run";
  fs::create_directories(dir);
  write_text(dir / "stdin", input);
  const std::string command = "cd '" + kSource + "' && '" + kStiffis + "' " + args + " <'" +
                              (dir / "stdin").string() + "' >'" + (dir / "stdout").string() +
                              "' 2>'" + (dir / "stderr").string() + "'";
  return stiffis::test::run_shell(command, dir);
}

std::unique_ptr<fuzzy::System> load(const std::string& path) {
  auto s = std::make_unique<fuzzy::System>();
  fuzzy::Diagnostic error;
  const std::string text = read_text(path);
  EXPECT_TRUE(stiffis::ruleformat::load(stiffis::ruleformat::format_of(path), text, *s, error))
      << path << ": " << error.message();
  return s;
}

double evaluate_in_process(const fuzzy::System& s, std::vector<double> in) {
  fuzzy::Workspace ws;
  fuzzy::reset(s, ws);
  std::vector<fuzzy::Scalar> x(in.begin(), in.end());
  std::vector<fuzzy::Scalar> y(s.output_count);
  EXPECT_EQ(fuzzy::evaluate(s, ws, x, y), fuzzy::EvalStatus::kOk);
  return static_cast<double>(y[0]);
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

}  // namespace

// ---- check ---------------------------------------------------------------------------------

TEST(CliCheck, AsPrintedFileShowsExactlyItsKnownDefects) {
  const Outcome r = run_stiffis("check rules/ur5e_stability_as_printed.fcl --trends " + kTrends);
  EXPECT_EQ(r.exit_code, 0) << r.err;  // warnings only
  const std::string golden = read_text(kSource + "/tests/cli/golden/check_as_printed.txt");
  ASSERT_FALSE(golden.empty()) << "tests/cli/golden/check_as_printed.txt missing or empty";
  EXPECT_EQ(r.out, golden);
  EXPECT_EQ(r.err,
            "rules/ur5e_stability_as_printed.fcl: 10 warnings (23 rules, 3 inputs, 1 output)\n");
  // The golden file itself names what issue 2 asks for.
  const auto lines = lines_of(r.out);
  ASSERT_EQ(lines.size(), 10u);
  EXPECT_NE(lines[0].find("rule 27 contradicts rule 14 (line 75)"), std::string::npos);
  for (const char* combo : {"medium AND deformation IS high AND damping IS medium",
                            "medium AND deformation IS high AND damping IS high",
                            "high AND deformation IS low AND damping IS low",
                            "high AND deformation IS low AND damping IS medium",
                            "high AND deformation IS low AND damping IS high"}) {
    EXPECT_NE(r.out.find(std::string("no rule covers stiffness IS ") + combo), std::string::npos)
        << combo;
  }
  int trend_lines = 0;
  for (const auto& l : lines) trend_lines += l.find("[trend]") != std::string::npos;
  EXPECT_EQ(trend_lines, 4);
}

// What `check` prints for a clean file, stated here instead of in an empty golden file (which
// a missing file would have matched too): findings go to stdout, one compiler-style line each,
// so there is none; the one-line summary, which is the "ok" a user reads, goes to stderr, as
// a compiler's does, so that stdout stays only findings for tools that parse it.
TEST(CliCheck, ShippedFileIsCleanNoFindingAndTheSummaryLine) {
  const Outcome r = run_stiffis("check rules/ur5e_stability.fcl --trends " + kTrends);
  EXPECT_EQ(r.exit_code, 0);  // readme-tests: cli 0
  EXPECT_EQ(r.out, "") << "no finding expected for the shipped file";
  // readme-tests: cli 0 27
  EXPECT_EQ(r.err, "rules/ur5e_stability.fcl: 0 warnings (27 rules, 3 inputs, 1 output)\n");
}

TEST(CliCheck, WithoutTrendsOnlyTheStructuralFindings) {
  const Outcome r = run_stiffis("check rules/ur5e_stability_as_printed.fcl");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(lines_of(r.out).size(), 6u) << r.out;
  EXPECT_EQ(r.out.find("[trend]"), std::string::npos);
}

TEST(CliCheck, LoadErrorIsCompilerStyleWithTheSourceLineAndExitOne) {
  const fs::path dir = scratch();
  std::string text = read_text(kShipped);
  const std::string from = "RULE 3 : IF stiffness IS low";
  const std::size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, from.size(), "RULE 3 : IF stiffness IS lwo");
  write_text(dir / "typo.fcl", text);
  const Outcome r = run_stiffis("check '" + (dir / "typo.fcl").string() + "'");
  EXPECT_EQ(r.exit_code, 1);
  const auto lines = lines_of(r.out);
  ASSERT_GE(lines.size(), 3u) << r.out;
  const std::string prefix = (dir / "typo.fcl").string() + ":68:";
  EXPECT_EQ(lines[0].rfind(prefix, 0), 0u) << lines[0];
  EXPECT_NE(lines[0].find(": error: "), std::string::npos) << lines[0];
  EXPECT_NE(lines[0].find("lwo"), std::string::npos) << lines[0];
  EXPECT_NE(lines[1].find("RULE 3 : IF stiffness IS lwo"), std::string::npos) << lines[1];
  EXPECT_NE(lines[2].find('^'), std::string::npos) << lines[2];
}

TEST(CliCheck, MissingFileAndUsageErrors) {
  Outcome r = run_stiffis("check rules/no_such_file.fcl");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("rules/no_such_file.fcl: error: cannot read"), std::string::npos) << r.out;
  r = run_stiffis("check rules/ur5e_stability.fcl --trends stability:+stifness");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no input named 'stifness'"), std::string::npos) << r.err;
  r = run_stiffis("check README.md");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown rule-file extension"), std::string::npos) << r.err;
}

// ---- every subcommand: --help, unknown flags -----------------------------------------------

TEST(CliUsage, HelpOnEverySubcommandAndUnknownFlagsAreErrors) {
  for (const char* sub : {"check", "eval", "convert", "surface"}) {
    Outcome r = run_stiffis(std::string(sub) + " --help");
    EXPECT_EQ(r.exit_code, 0) << sub;
    EXPECT_EQ(r.out.rfind(std::string("usage: stiffis ") + sub, 0), 0u) << r.out;
    EXPECT_NE(r.out.find("--help"), std::string::npos);
    r = run_stiffis(std::string(sub) + " rules/ur5e_stability.fcl --frobnicate");
    EXPECT_EQ(r.exit_code, 2) << sub;
    EXPECT_NE(r.err.find("unknown flag '--frobnicate'"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("usage: stiffis"), std::string::npos) << r.err;
  }
  const Outcome r = run_stiffis("check");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing argument FILE"), std::string::npos) << r.err;
}

// ---- eval ----------------------------------------------------------------------------------

TEST(CliEval, SetPrintsTheEngineResultExactly) {
  const auto s = load(kShipped);
  const Outcome r = run_stiffis(
      "eval rules/ur5e_stability.fcl --set stiffness=1200 --set deformation=0.04 --set "
      "damping=0.05");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  char expected[64];
  std::snprintf(expected, sizeof expected, "stability=%.17g\n",
                evaluate_in_process(*s, {1200, 0.04, 0.05}));
  EXPECT_EQ(r.out, expected);
  EXPECT_EQ(r.err, "");
}

TEST(CliEval, ExplainListsEveryRuleWithItsStrength) {
  const Outcome r = run_stiffis(
      "eval rules/ur5e_stability.fcl --set stiffness=1200 --set deformation=0.04 --set "
      "damping=0.05 --explain");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  // rule 14 (MMM) fires with min(mu_medium(1200), mu_medium(0.04), mu_medium(0.05)).
  const double strength = std::min({std::exp(-0.5 * std::pow(400 / 271.78, 2)),
                                    std::exp(-0.5 * std::pow(0.01 / 0.010192, 2)),
                                    std::exp(-0.5 * std::pow(0.0015 / 0.0073042, 2))});
  char line[256];
  std::snprintf(line, sizeof line,
                "    14    79  %.6f  IF stiffness IS medium AND deformation IS medium AND damping "
                "IS medium THEN stability IS moderate",
                strength);
  EXPECT_NE(r.out.find(line), std::string::npos) << line << "\n" << r.out;
  EXPECT_NE(r.out.find("(mostly 'moderate')"), std::string::npos);
}

TEST(CliEval, SetUsageErrors) {
  Outcome r =
      run_stiffis("eval rules/ur5e_stability.fcl --set stiffness=1200 --set deformation=0.04");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("input 'damping' not set"), std::string::npos) << r.err;
  r = run_stiffis(
      "eval rules/ur5e_stability.fcl --set stiffness=12x --set deformation=0 --set damping=0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--set stiffness: not a finite number: '12x'"), std::string::npos) << r.err;
  r = run_stiffis(
      "eval rules/ur5e_stability.fcl --set stiffness=nan --set deformation=0 --set damping=0");
  EXPECT_EQ(r.exit_code, 2);
  r = run_stiffis("eval rules/ur5e_stability.fcl --samples 1 --set stiffness=1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--samples: expected an integer in [2, 10001], got '1'"), std::string::npos)
      << r.err;
  r = run_stiffis("eval rules/ur5e_stability.fcl --samples 11 --exact");
  EXPECT_EQ(r.exit_code, 2);
}

TEST(CliEval, SamplesAndExactChangeTheDefuzzifier) {
  auto s = load(kShipped);
  const std::string set = " --set stiffness=1000 --set deformation=0.02 --set damping=0.04";
  s->outputs[0].sample_count = 1001;
  char expected[64];
  std::snprintf(expected, sizeof expected, "stability=%.17g\n",
                evaluate_in_process(*s, {1000, 0.02, 0.04}));
  EXPECT_EQ(run_stiffis("eval rules/ur5e_stability.fcl --samples 1001" + set).out, expected);
  s->outputs[0].defuzzifier = fuzzy::Defuzzifier::kCentroidExact;
  std::snprintf(expected, sizeof expected, "stability=%.17g\n",
                evaluate_in_process(*s, {1000, 0.02, 0.04}));
  EXPECT_EQ(run_stiffis("eval rules/ur5e_stability.fcl --exact" + set).out, expected);
}

TEST(CliEval, CsvRoundTripMatchesTheEngineBitForBit) {
  const auto s = load(kShipped);
  // Columns in another order and case, an extra text column with a comma, out-of-range rows.
  std::mt19937 rng(20261213);
  std::uniform_real_distribution<double> st(-100, 1700), de(-0.005, 0.065), da(0.02, 0.075);
  std::string input = "note,Damping,STIFFNESS,deformation\n";
  std::vector<std::vector<double>> rows;
  for (int k = 0; k < 300; ++k) {
    const std::vector<double> v = {st(rng), de(rng), da(rng)};
    rows.push_back(v);
    char line[160];
    std::snprintf(line, sizeof line, "\"row %d, kept\",%.17g,%.17g,%.17g\n", k, v[2], v[0], v[1]);
    input += line;
  }
  const Outcome r = run_stiffis("eval rules/ur5e_stability.fcl", input);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream out(r.out);
  cli::CsvReader reader(out, "stdout");
  const std::vector<std::string> header = {"note",        "Damping",   "STIFFNESS",
                                           "deformation", "stability", "flags"};
  EXPECT_EQ(reader.header(), header);
  cli::CsvRow row;
  std::size_t n = 0;
  for (; reader.next(row); ++n) {
    ASSERT_LT(n, rows.size());
    const auto& v = rows[n];
    EXPECT_EQ(row.fields[0], "row " + std::to_string(n) + ", kept");
    EXPECT_EQ(reader.number(row, 2), v[0]);
    const double expected = evaluate_in_process(*s, v);
    EXPECT_EQ(reader.number(row, 4), expected) << "row " << n;  // %.17g round-trips exactly
    std::string flags;
    // Appended piece by piece: g++ 12 reports a false -Wstringop-overflow for `"|" + string`
    // inlined into this test when it shares a unity unit with the other cli tests.
    const auto add = [&](const char* word) {
      if (!flags.empty()) flags += '|';
      flags += word;
    };
    if (v[0] < 0 || v[0] > 1600) add("clamped:stiffness");
    if (v[1] < 0 || v[1] > 0.06) add("clamped:deformation");
    if (v[2] < 0.027 || v[2] > 0.07) add("clamped:damping");
    EXPECT_EQ(row.fields[5], flags) << "row " << n;
  }
  EXPECT_EQ(n, rows.size());
}

TEST(CliEval, BadRowStopsWithRowAndColumnAndKeepsEarlierRows) {
  const Outcome r = run_stiffis("eval rules/ur5e_stability.fcl",
                                "stiffness,deformation,damping\n1000,0.02,0.04\n1100,0.03,0.05\n"
                                "1200,abc,0.05\n1300,0.03,0.05\n");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(lines_of(r.out).size(), 3u) << r.out;  // header + the two good rows
  EXPECT_EQ(r.err,
            "stiffis eval: stdin:4: column 2 'deformation': not a number: 'abc' (2 rows written "
            "before it)\n");
  const Outcome short_row =
      run_stiffis("eval rules/ur5e_stability.fcl", "stiffness,deformation,damping\n1000,0.02\n");
  EXPECT_EQ(short_row.exit_code, 1);
  EXPECT_NE(short_row.err.find("stdin:2: 2 fields, the header has 3"), std::string::npos);
  const Outcome missing =
      run_stiffis("eval rules/ur5e_stability.fcl", "stiffness,deformation\n1,2\n");
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("stdin:1: no column 'damping' in the header"), std::string::npos)
      << missing.err;
}

TEST(CliEval, NoRuleFiredIsFlagged) {
  // A one-rule system: far from `low`, nothing fires and the output is its range midpoint.
  const fs::path dir = scratch();
  write_text(dir / "one.fcl",
             "FUNCTION_BLOCK one\nVAR_INPUT x : REAL; END_VAR\nVAR_OUTPUT y : REAL; END_VAR\n"
             "FUZZIFY x\n RANGE := (0 .. 10);\n TERM low := Triangle 0 0 2;\n TERM high := "
             "Triangle 8 10 10;\nEND_FUZZIFY\nDEFUZZIFY y\n RANGE := (0 .. 1);\n TERM a := "
             "Triangle 0 0 1;\n METHOD : COG;\nEND_DEFUZZIFY\nRULEBLOCK r\n AND : MIN;\n "
             "RULE 1 : IF x IS low THEN y IS a;\nEND_RULEBLOCK\nEND_FUNCTION_BLOCK\n");
  const Outcome r = run_stiffis("eval '" + (dir / "one.fcl").string() + "'", "x\n1\n5\n");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const auto lines = lines_of(r.out);
  ASSERT_EQ(lines.size(), 3u) << r.out;
  EXPECT_EQ(lines[2], "5,0.5,no-rule-fired:y");
}

// ---- convert -------------------------------------------------------------------------------

TEST(CliConvert, FclToFisAndBackGiveIdenticalOutputs) {
  const fs::path dir = scratch();
  const std::string fis = (dir / "twin.fis").string();
  const std::string fcl = (dir / "back.fcl").string();
  Outcome r = run_stiffis("convert rules/ur5e_stability.fcl '" + fis + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_stiffis("convert '" + fis + "' '" + fcl + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto a = load(kShipped);
  const auto b = load(fis);
  const auto c = load(fcl);
  for (double st = 0; st <= 1600; st += 160) {
    for (double de = 0; de <= 0.06; de += 0.0075) {
      for (double da = 0.027; da <= 0.07; da += 0.0086) {
        const double expected = evaluate_in_process(*a, {st, de, da});
        EXPECT_EQ(evaluate_in_process(*b, {st, de, da}), expected);
        EXPECT_EQ(evaluate_in_process(*c, {st, de, da}), expected);
      }
    }
  }
}

// The units that surface labels its axes with (comments, which a reader drops) survive
// FCL -> .fis -> FCL: convert hands them to the writers.
TEST(CliConvert, UnitsStatedInCommentsSurviveTheRoundTrip) {
  const fs::path dir = scratch();
  std::string text = read_text(kShipped);
  const std::string declaration = "  stiffness : REAL;";
  const std::size_t at = text.find(declaration);
  ASSERT_NE(at, std::string::npos);
  text.insert(at + declaration.size(), " (* unit: N/mm *)");
  write_text(dir / "with_units.fcl", text);
  const std::string fis = (dir / "with_units.fis").string();
  const std::string fcl = (dir / "back.fcl").string();
  Outcome r = run_stiffis("convert '" + (dir / "with_units.fcl").string() + "' '" + fis + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(read_text(fis).find("% unit stiffness: N/mm\n"), std::string::npos) << read_text(fis);
  r = run_stiffis("convert '" + fis + "' '" + fcl + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(read_text(fcl).find("(* unit: N/mm *)"), std::string::npos) << read_text(fcl);
  r = run_stiffis("surface '" + fcl + "' --x stiffness --y deformation --grid 11 --out '" +
                  (dir / "s.svg").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(read_text((dir / "s.svg").string()).find("stiffness (N/mm)"), std::string::npos);
}

TEST(CliConvert, BadInputLeavesNoOutputFile) {
  const fs::path dir = scratch();
  write_text(dir / "bad.fcl", "FUNCTION_BLOCK x\nVAR_INPUT a : REAL; END_VAR\nFUZZIFY b\n");
  const Outcome r = run_stiffis("convert '" + (dir / "bad.fcl").string() + "' '" +
                                (dir / "out.fis").string() + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find((dir / "bad.fcl").string() + ":"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out.fis"));
  EXPECT_EQ(run_stiffis("convert rules/ur5e_stability.fcl out.txt").exit_code, 2);
}

// ---- surface -------------------------------------------------------------------------------

namespace {

// Minimal XML well-formedness: every element closed in order, one root <svg>.
bool balanced_xml(const std::string& doc, std::string& why) {
  std::vector<std::string> stack;
  std::size_t pos = doc.find("<svg");
  if (pos == std::string::npos) {
    why = "no <svg";
    return false;
  }
  while ((pos = doc.find('<', pos)) != std::string::npos) {
    const std::size_t end = doc.find('>', pos);
    if (end == std::string::npos) {
      why = "unterminated tag";
      return false;
    }
    const std::string tag = doc.substr(pos + 1, end - pos - 1);
    if (tag.empty()) return false;
    if (tag[0] == '/') {
      if (stack.empty() || stack.back() != tag.substr(1)) {
        why = "mismatched </" + tag.substr(1) + ">";
        return false;
      }
      stack.pop_back();
    } else if (tag.back() != '/') {
      stack.push_back(tag.substr(0, tag.find(' ')));
    }
    pos = end + 1;
  }
  if (!stack.empty()) why = "unclosed <" + stack.back() + ">";
  return stack.empty();
}

std::pair<std::uint32_t, std::uint32_t> png_size(const std::string& bytes) {
  const auto be32 = [&](std::size_t at) {
    return (static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at])) << 24) |
           (static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at + 1])) << 16) |
           (static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at + 2])) << 8) |
           static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at + 3]));
  };
  if (bytes.size() < 24 || bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0 ||
      bytes.compare(12, 4, "IHDR") != 0) {
    return {0, 0};
  }
  return {be32(16), be32(20)};
}

}  // namespace

TEST(CliSurface, SvgIsWellFormedAndLabelled) {
  const fs::path out = scratch() / "s.svg";
  const Outcome r = run_stiffis(
      "surface rules/ur5e_stability.fcl --x stiffness --y deformation --grid 11 "
      "--units stiffness=N/mm --out '" +
      out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string doc = read_text(out);
  std::string why;
  EXPECT_TRUE(balanced_xml(doc, why)) << why;
  EXPECT_EQ(doc.rfind("<?xml", 0), 0u);
  for (const char* text :
       {">stability over stiffness and deformation</text>", ">stiffness (N/mm)</text>",
        ">deformation</text>", ">damping = 0.0485 (mid-range)  |  centroid, 101 samples</text>"}) {
    EXPECT_NE(doc.find(text), std::string::npos) << text;
  }
}

// An output term narrower than the sample step: the rule fires, the set misses every sample.
// eval and surface both name it zero-area, not "no rule fired".
TEST(CliSurface, ZeroAreaIsFlaggedApartFromNoRuleFired) {
  const fs::path dir = scratch();
  write_text(dir / "narrow.fcl",
             "FUNCTION_BLOCK narrow\nVAR_INPUT x : REAL; END_VAR\nVAR_INPUT y : REAL; END_VAR\n"
             "VAR_OUTPUT z : REAL; END_VAR\n"
             "FUZZIFY x\n TERM a := (0, 1) (1, 1);\n RANGE := (0 .. 1);\nEND_FUZZIFY\n"
             "FUZZIFY y\n TERM b := (0, 1) (1, 1);\n RANGE := (0 .. 1);\nEND_FUZZIFY\n"
             "DEFUZZIFY z\n TERM lo := TRIAN 10.2 10.5 10.8;\n METHOD : COG;\n DEFAULT := 50;\n"
             " RANGE := (0 .. 100);\nEND_DEFUZZIFY\n"
             "RULEBLOCK r\n RULE 1 : IF x IS a AND y IS b THEN z IS lo;\nEND_RULEBLOCK\n"
             "END_FUNCTION_BLOCK\n");
  const std::string file = (dir / "narrow.fcl").string();
  Outcome r = run_stiffis("eval '" + file + "' --set x=0.5 --set y=0.5");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("z=50"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("but its set is 0 at every sample"), std::string::npos) << r.err;
  const fs::path csv = dir / "grid.csv";
  r = run_stiffis("surface '" + file + "' --x x --y y --grid 3 --out '" + csv.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("output set is zero at every sample at 9 grid points"), std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("no rule fired"), std::string::npos) << r.err;
  EXPECT_NE(read_text(csv).find("zero-area:z"), std::string::npos) << read_text(csv);
}

TEST(CliSurface, PngHasTheRequestedSize) {
  const fs::path out = scratch() / "s.png";
  const Outcome r = run_stiffis(
      "surface rules/ur5e_stability.fcl --x stiffness --y damping --fix "
      "deformation=0.04 --grid 15 --size 640x480 --out '" +
      out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(png_size(read_text(out)), (std::pair<std::uint32_t, std::uint32_t>{640, 480}));
}

TEST(CliSurface, CsvGridMatchesTheEngine) {
  const auto s = load(kShipped);
  const fs::path out = scratch() / "s.csv";
  const Outcome r = run_stiffis(
      "surface rules/ur5e_stability.fcl --x deformation --y damping --fix "
      "stiffness=1100 --grid 7 --out '" +
      out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(out);
  cli::CsvReader reader(in, out.string());
  const std::vector<std::string> header = {"deformation", "damping", "stability", "flags"};
  EXPECT_EQ(reader.header(), header);
  cli::CsvRow row;
  int n = 0;
  for (; reader.next(row); ++n) {
    const double de = reader.number(row, 0);
    const double da = reader.number(row, 1);
    EXPECT_DOUBLE_EQ(de, 0.06 * (n % 7) / 6);
    EXPECT_EQ(reader.number(row, 2), evaluate_in_process(*s, {1100, de, da}));
    EXPECT_EQ(row.fields[3], "");
  }
  EXPECT_EQ(n, 49);
}

TEST(CliSurface, MembershipPlotsAndUsageErrors) {
  const fs::path dir = scratch();
  Outcome r = run_stiffis("surface rules/ur5e_stability.fcl --mf stability --out '" +
                          (dir / "mf.svg").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::string why;
  EXPECT_TRUE(balanced_xml(read_text(dir / "mf.svg"), why)) << why;
  r = run_stiffis("surface rules/ur5e_stability.fcl --mf damping --grid 5 --out '" +
                  (dir / "mf.csv").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_text(dir / "mf.csv").substr(0, 25), "damping,low,medium,high\n0");
  EXPECT_EQ(lines_of(read_text(dir / "mf.csv")).size(), 6u);
  for (const char* bad :
       {"--x stiffness --out a.png", "--x stiffness --y stiffness --out a.png",
        "--x stiffness --y damping --out a.jpg",
        "--x stiffness --y damping --fix damping=1 --out a.png", "--x nope --y damping --out a.png",
        "--mf nope --out a.png", "--mf damping --x stiffness --out a.png",
        "--x stiffness --y damping --grid 1 --out a.png"}) {
    r = run_stiffis(std::string("surface rules/ur5e_stability.fcl ") + bad);
    EXPECT_EQ(r.exit_code, 2) << bad << "\n" << r.err;
  }
}
