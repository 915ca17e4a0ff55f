// Golden test against Octave's fuzzy-logic-toolkit 0.4.6, an implementation of evalfis
// independent of ours: each system in tests/fuzzy/octave/ (and the shipped
// rules/ur5e_stability.fis) is loaded with our .fis reader and evaluated at the inputs of its
// golden, which tests/fuzzy/octave/regenerate wrote from Octave (write_golden.m defines every
// column). CI does not install Octave; it reads the committed goldens.
//
// What the toolkit does differently from MATLAB (whose semantics the engine follows), and how
// each difference is handled here rather than by a looser tolerance:
// - Centroid: the toolkit integrates with trapz (trapezoid weights), MATLAB sums the 101 points.
//   Its evalfis result is compared with the engine in SampleWeighting::kTrapezoid; the default
//   kPoint mode is compared with sum(x mu) / sum(mu) computed by the script from the toolkit's
//   aggregated set (evalfis's fourth result) at the same samples.
// - Bisector: the toolkit's bisector returns the sample index, not x, and its binary search
//   counts a sample's whole right half-cell. kPoint and kTrapezoid are compared with MATLAB's
//   rule (point) and the cumulative trapezoid rule applied by the script to the toolkit's
//   aggregated set; the toolkit's own index is only checked to be the engine's trapezoid sample
//   or the one before it, which its criterion implies.
// - Out-of-range inputs: the toolkit refuses them; MATLAB clamps. The script clamps before
//   evalfis and stores the raw input, which the engine must clamp itself (and flag).
// - No rule fired (aggregated set zero at every sample, column `nonzero` 0): the toolkit returns
//   NaN (centroid), the range mean (MoM), its ends (SoM, LoM) or an index (bisector); MATLAB
//   returns the range midpoint. Those rows are not compared with the toolkit: the engine must
//   return the midpoint and flag kOutputNoRuleFired or kOutputZeroArea.
// - MoM, SoM, LoM do not depend on the weighting; they are checked in both modes.
// - The toolkit refuses vertical flanks (trimf/trapmf a == b or c == d) and fractional gbellmf
//   slopes, so the systems put shoulder feet beyond the range; it names probor algebraic_sum
//   (the script maps it).
//
// Tolerance: 1e-12 x the output range. Both sides sample the same formulas at the same 101
// abscissae (linspace and lo + i step agree to an ulp); what differs is rounding: the order of
// the sums (we add in 16 lanes, trapz left to right), t-norm folds and the membership formulas'
// operation order, about 101 x 2^-52 ~ 2e-14 of the range at most. Worst seen (printed by the
// test, per column): centroid 1.64e-15 of the range (the shipped system, point weights; 1.2e-15
// trapezoid), bisector 8.9e-17, MoM/SoM/LoM 0. The one exception is a bisector tie, where half
// the area lies exactly at a sample (a clipped plateau of an even number of equal samples in the
// point rule, a lone symmetric term in the trapezoid rule): there rounding, not the definition,
// picks that sample or the next. The script marks those rows (`-tie` columns: cumulative area
// within 1e-12 of the total from half; 25 of the 4,000 bisector comparisons) and only they
// may be one sample (1/100 of the range) off.

#include <gtest/gtest.h>
#include <stiffis/fuzzy/engine.h>
#include <stiffis/ruleformat/fis.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace stiffis::fuzzy {
namespace {

constexpr double kRelativeTolerance = 1e-12;  // readme-tests: default 1e-12

struct Golden {
  std::vector<std::string> columns;
  long declared_rows = -1;
  std::vector<std::vector<double>> rows;
};

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// `# ...` comments, `columns NAME...`, `rows N`, then N rows of one number per column.
::testing::AssertionResult read_golden(const std::string& path, Golden& g) {
  std::ifstream in(path);
  if (!in) return ::testing::AssertionFailure() << "cannot open " << path;
  std::string line;
  std::size_t line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    if (g.columns.empty()) {
      std::string key, name;
      words >> key;
      if (key != "columns") return ::testing::AssertionFailure() << path << ": no columns line";
      while (words >> name) g.columns.push_back(name);
      continue;
    }
    if (g.declared_rows < 0) {
      std::string key;
      words >> key >> g.declared_rows;
      if (key != "rows") return ::testing::AssertionFailure() << path << ": no rows line";
      continue;
    }
    std::vector<double> row;
    std::string word;
    while (words >> word) {
      char* end = nullptr;
      row.push_back(std::strtod(word.c_str(), &end));
      if (end == word.c_str() || *end != '\0') {
        return ::testing::AssertionFailure()
               << path << ":" << line_number << ": bad number '" << word << "'";
      }
    }
    if (row.size() != g.columns.size()) {
      return ::testing::AssertionFailure() << path << ":" << line_number << ": " << row.size()
                                           << " numbers for " << g.columns.size() << " columns";
    }
    g.rows.push_back(std::move(row));
  }
  return ::testing::AssertionSuccess();
}

int column_of(const Golden& g, const std::string& name) {
  for (std::size_t c = 0; c < g.columns.size(); ++c) {
    if (g.columns[c] == name) return static_cast<int>(c);
  }
  return -1;
}

struct Mode {
  Defuzzifier defuzzifier;
  SampleWeighting weighting;
  const char* column;  // golden column kind compared with this mode
};

// Every golden column kind the engine reproduces directly, with the mode that must match it.
constexpr Mode kModes[] = {
    {Defuzzifier::kCentroid, SampleWeighting::kTrapezoid, "centroid"},
    {Defuzzifier::kCentroid, SampleWeighting::kPoint, "centroid/point"},
    {Defuzzifier::kBisector, SampleWeighting::kTrapezoid, "bisector/trapezoid"},
    {Defuzzifier::kBisector, SampleWeighting::kPoint, "bisector/point"},
    {Defuzzifier::kMeanOfMaximum, SampleWeighting::kPoint, "mom"},
    {Defuzzifier::kMeanOfMaximum, SampleWeighting::kTrapezoid, "mom"},
    {Defuzzifier::kSmallestOfMaximum, SampleWeighting::kPoint, "som"},
    {Defuzzifier::kSmallestOfMaximum, SampleWeighting::kTrapezoid, "som"},
    {Defuzzifier::kLargestOfMaximum, SampleWeighting::kPoint, "lom"},
    {Defuzzifier::kLargestOfMaximum, SampleWeighting::kTrapezoid, "lom"},
};

const char* weighting_name(SampleWeighting w) {
  return w == SampleWeighting::kPoint ? "point" : "trapezoid";
}

struct GoldenCase {
  const char* fis;             // relative to the source tree
  const char* golden;          // in STIFFIS_OCTAVE_GOLDEN_DIR
  std::size_t rows;            // as regenerate writes them: a missing or cut golden fails
  std::size_t min_empty_rows;  // rows where no rule fires, which the system was built to have
};

void check_system(const GoldenCase& c) {
  SCOPED_TRACE(c.golden);
  auto system = std::make_unique<System>();
  Diagnostic error;
  const std::string fis_path = std::string(STIFFIS_SOURCE_DIR) + "/" + c.fis;
  ASSERT_TRUE(ruleformat::load_fis(read_text(fis_path), *system, error))
      << fis_path << ":" << error.where.line << ":" << error.where.column << ": "
      << error.message();
  Golden g;
  ASSERT_TRUE(read_golden(std::string(STIFFIS_OCTAVE_GOLDEN_DIR) + "/" + c.golden, g));
  ASSERT_EQ(g.declared_rows, static_cast<long>(c.rows));
  ASSERT_EQ(g.rows.size(), c.rows);

  const std::size_t inputs = system->input_count;
  for (std::size_t i = 0; i < inputs; ++i) {
    ASSERT_EQ(g.columns[i], "in:" + std::string(system->inputs[i].name.view()));
  }
  // The default mode is what the default-mode columns check: the reader must leave it so.
  for (std::size_t o = 0; o < system->output_count; ++o) {
    ASSERT_EQ(system->outputs[o].weighting, SampleWeighting::kPoint);
    ASSERT_EQ(system->outputs[o].sample_count, 101u);
  }
  auto column = [&](std::size_t o, const std::string& kind) {
    return column_of(g, std::string(system->outputs[o].name.view()) + ":" + kind);
  };

  // Rows where an input is out of range, and where each output has an empty aggregated set.
  std::size_t clamped_rows = 0;
  std::vector<std::size_t> empty_rows(system->output_count, 0);
  for (const auto& row : g.rows) {
    bool outside = false;
    for (std::size_t i = 0; i < inputs; ++i) {
      outside =
          outside || row[i] < system->inputs[i].range.min || row[i] > system->inputs[i].range.max;
    }
    if (outside) ++clamped_rows;
    for (std::size_t o = 0; o < system->output_count; ++o) {
      const int nonzero = column(o, "nonzero");
      ASSERT_GE(nonzero, 0) << "no nonzero column for output " << o;
      if (row[static_cast<std::size_t>(nonzero)] == 0) ++empty_rows[o];
    }
  }
  EXPECT_GT(clamped_rows, c.rows / 20) << "the golden should exercise clamping";
  std::size_t most_empty = 0;
  for (std::size_t e : empty_rows) most_empty = e > most_empty ? e : most_empty;
  EXPECT_GE(most_empty, c.min_empty_rows);

  std::size_t compared_columns = 0;
  auto ws = std::make_unique<Workspace>();
  std::vector<Scalar> in(inputs), out(system->output_count);
  for (const Mode& mode : kModes) {
    bool present = false;
    for (std::size_t o = 0; o < system->output_count; ++o)
      present = present || column(o, mode.column) >= 0;
    // The toolkit's bisector index rides on the trapezoid bisector run.
    const bool octave_bisector =
        mode.defuzzifier == Defuzzifier::kBisector && mode.weighting == SampleWeighting::kTrapezoid;
    if (!present) continue;
    auto variant = std::make_unique<System>(*system);
    for (std::size_t o = 0; o < variant->output_count; ++o) {
      variant->outputs[o].defuzzifier = mode.defuzzifier;
      variant->outputs[o].weighting = mode.weighting;
    }
    reset(*variant, *ws);
    std::vector<double> worst(system->output_count, 0);
    std::vector<std::size_t> worst_row(system->output_count, 0);
    std::vector<std::size_t> tie_rows(system->output_count, 0);
    for (std::size_t r = 0; r < g.rows.size(); ++r) {
      const auto& row = g.rows[r];
      for (std::size_t i = 0; i < inputs; ++i) in[i] = static_cast<Scalar>(row[i]);
      ASSERT_EQ(evaluate(*variant, *ws, in, out), EvalStatus::kOk) << "row " << r;
      for (std::size_t i = 0; i < inputs; ++i) {
        const bool outside =
            row[i] < system->inputs[i].range.min || row[i] > system->inputs[i].range.max;
        EXPECT_EQ((ws->report().input_flags[i] & kInputClamped) != 0, outside) << "row " << r;
      }
      for (std::size_t o = 0; o < system->output_count; ++o) {
        const OutputVariable& ov = system->outputs[o];
        const int at = column(o, mode.column);
        if (at < 0) continue;
        const double width = static_cast<double>(ov.range.max - ov.range.min);
        const double expected = row[static_cast<std::size_t>(at)];
        const bool empty = row[static_cast<std::size_t>(column(o, "nonzero"))] == 0;
        const bool flagged =
            (ws->report().output_flags[o] & (kOutputNoRuleFired | kOutputZeroArea)) != 0;
        EXPECT_EQ(flagged, empty) << "row " << r << " output " << o;
        if (empty) {
          // MATLAB's value where the toolkit's is undefined (see the top of the file).
          EXPECT_EQ(out[o], (ov.range.min + ov.range.max) / 2) << "row " << r;
          if (std::string_view(mode.column) == "centroid") {
            EXPECT_TRUE(std::isnan(expected)) << "row " << r;
          }
          continue;
        }
        const double diff = std::abs(static_cast<double>(out[o]) - expected) / width;
        if (mode.defuzzifier == Defuzzifier::kBisector) {
          // At a tie (half the area exactly at a sample) rounding picks that sample or the
          // next, on either side: only there may we stand one sample (1/100 of the range) off.
          const int tie = column(o, std::string(mode.column) + "-tie");
          ASSERT_GE(tie, 0) << "no tie column for " << mode.column;
          if (row[static_cast<std::size_t>(tie)] != 0) {
            ++tie_rows[o];
            EXPECT_LE(diff, 0.01 + kRelativeTolerance) << mode.column << " row " << r;
            continue;
          }
        }
        if (diff > worst[o] || std::isnan(diff)) {
          worst[o] = std::isnan(diff) ? std::numeric_limits<double>::infinity() : diff;
          worst_row[o] = r;
        }
        EXPECT_LE(diff, kRelativeTolerance)
            << mode.column << " (" << weighting_name(mode.weighting) << ") row " << r
            << ": stiffis " << out[o] << ", golden " << expected;
        if (octave_bisector && column(o, "bisector") >= 0) {
          // The toolkit's 1-based index: our sample index + 1, or one more (it counts the
          // sample's right half-cell into the left area, so it may stop one sample early).
          const double index = row[static_cast<std::size_t>(column(o, "bisector"))];
          const double ours =
              std::round((static_cast<double>(out[o]) - ov.range.min) / (width / 100)) + 1;
          EXPECT_TRUE(ours == index || ours == index + 1)
              << "row " << r << ": toolkit index " << index << ", ours " << ours;
        }
      }
    }
    for (std::size_t o = 0; o < system->output_count; ++o) {
      if (column(o, mode.column) < 0) continue;
      ++compared_columns;
      const std::string ties = mode.defuzzifier == Defuzzifier::kBisector
                                   ? ", ties " + std::to_string(tie_rows[o])
                                   : std::string();
      std::printf(
          "[ octave   ] %s %s:%s (%s): worst |stiffis - octave| / range = %.3g (row %zu)%s\n",
          c.golden, system->outputs[o].name.view().data(), mode.column,
          weighting_name(mode.weighting), worst[o], worst_row[o], ties.c_str());
    }
  }
  EXPECT_GT(compared_columns, 0u);
}

TEST(OctaveGolden, ShippedSystem) {
  // readme-tests: default count:systems 1,200
  check_system({"rules/ur5e_stability.fis", "ur5e_stability.golden", 1200, 0});
}

TEST(OctaveGolden, EveryShapeProductAndProbabilisticOr) {
  // readme-tests: default count:systems 1,000
  check_system({"tests/fuzzy/octave/octave_shapes.fis", "octave_shapes.golden", 1000, 20});
}

TEST(OctaveGolden, MaximaBisectorAndCentroidOfOneSet) {
  // readme-tests: default count:systems 1,000
  check_system({"tests/fuzzy/octave/octave_maxima.fis", "octave_maxima.golden", 1000, 20});
}

TEST(OctaveGolden, BoundedSumAggregation) {
  // readme-tests: default count:systems 1,000
  check_system({"tests/fuzzy/octave/octave_bounded.fis", "octave_bounded.golden", 1000, 20});
}

}  // namespace
}  // namespace stiffis::fuzzy
