// `stiffis eval FILE [--samples N | --exact] [--set NAME=VALUE ...] [--explain]`: evaluate a rule
// file once (--set) or over CSV on stdin.
#include <cstdio>
#include <iostream>
#include <vector>

#include <stiffis/fuzzy/engine.h>
#include <stiffis/fuzzy/membership.h>
#include <stiffis/text/diagnostic.h>
#include "args.h"
#include "commands.h"
#include "csv.h"
#include "lint/rule_view.h"
#include "rule_file.h"

namespace stiffis::cli {

namespace {

constexpr const char* kEpilog =
    R"(With --set (every input once), prints NAME=VALUE per output (%.17g); --explain adds
each input's term memberships and each rule's firing strength (antecedent x weight), as
MATLAB's rule viewer shows them. Notes about clamped inputs or outputs no rule reached go to
stderr.

Without --set, reads CSV on stdin: a header naming the inputs (any order, any case; other
columns are passed through untouched), one row per evaluation. Writes CSV on stdout: every input
column as read, one column per output (%.17g), then `flags`: '|'-separated words, empty when
none:
  clamped:INPUT        INPUT was outside its range and was clamped to it (as evalfis)
  no-rule-fired:OUTPUT no rule fired; OUTPUT is its DEFAULT (range midpoint when none; the
                       previous row's value for DEFAULT := NC)
  zero-area:OUTPUT     rules fired, but their set is 0 at every sample (a term narrower than
                       the sample step): OUTPUT is its DEFAULT as above; try --exact
With --explain, one more column per rule, `rule_N`, its firing strength. Rows are written as
they are computed; a bad row stops the run with its line and column (exit 1), the rows before
it already written.

--samples N  sample points of every sampled defuzzifier (centroid, bisector, maxima); default
             the file's (101 as MATLAB)
--exact      centroid by exact integration instead of sampling
Exit status: 0 ok, 1 bad rule file or bad input row, 2 usage error.
Example:
  printf 'stiffness,deformation,damping\n1200,0.04,0.05\n' |
    stiffis eval rules/ur5e_stability.fcl)";

std::string name_of(const fuzzy::Name& n) {
  return std::string(n.view());
}

void apply_defuzzifier_options(const ParsedArgs& args, RuleFile& file) {
  fuzzy::System& s = *file.system;
  if (args.has("samples") && args.has("exact")) {
    throw UsageError("--samples and --exact exclude each other");
  }
  if (auto text = args.value("samples")) {
    const auto n = static_cast<std::uint32_t>(
        parse_integer_arg(*text, "--samples", 2, static_cast<long long>(fuzzy::kMaxOutputSamples)));
    for (std::size_t o = 0; o < s.output_count; ++o) s.outputs[o].sample_count = n;
  }
  if (args.has("exact")) {
    bool any = false;
    for (std::size_t o = 0; o < s.output_count; ++o) {
      auto& out = s.outputs[o];
      if (out.defuzzifier == fuzzy::Defuzzifier::kCentroid) {
        out.defuzzifier = fuzzy::Defuzzifier::kCentroidExact;
        any = true;
      } else if (out.defuzzifier != fuzzy::Defuzzifier::kCentroidExact) {
        std::cerr << "stiffis eval: note: --exact: output '" << name_of(out.name)
                  << "' is not defuzzified by centroid; left as it is\n";
      }
    }
    (void)any;
  }
  fuzzy::Diagnostic error;
  if (!fuzzy::validate(s, error)) {
    text::render_numbers(error);
    throw UsageError(std::string("the options make the system invalid: ") +
                     std::string(error.message()));
  }
}

std::string flags_text(const fuzzy::System& s, const fuzzy::Workspace& ws) {
  std::string flags;
  const auto add = [&](const std::string& word) { flags += (flags.empty() ? "" : "|") + word; };
  for (std::size_t i = 0; i < s.input_count; ++i) {
    if (ws.report().input_flags[i] & fuzzy::kInputClamped)
      add("clamped:" + name_of(s.inputs[i].name));
  }
  for (std::size_t o = 0; o < s.output_count; ++o) {
    if (ws.report().output_flags[o] & fuzzy::kOutputNoRuleFired) {
      add("no-rule-fired:" + name_of(s.outputs[o].name));
    }
    if (ws.report().output_flags[o] & fuzzy::kOutputZeroArea) {
      add("zero-area:" + name_of(s.outputs[o].name));
    }
  }
  return flags;
}

void explain(const fuzzy::System& s, const fuzzy::Workspace& ws, const std::vector<double>& in,
             const std::vector<double>& out) {
  std::printf("\ninputs (term memberships):\n");
  for (std::size_t i = 0; i < s.input_count; ++i) {
    const auto& v = s.inputs[i];
    std::printf(
        "  %s = %.17g%s\n   ", name_of(v.name).c_str(), in[i],
        (ws.report().input_flags[i] & fuzzy::kInputClamped) ? " (clamped to its range)" : "");
    for (std::size_t t = 0; t < v.term_count; ++t) {
      std::printf(" %s %.6f", name_of(v.terms[t].name).c_str(),
                  static_cast<double>(ws.report().input_membership[i][t]));
    }
    std::printf("\n");
  }
  std::printf("\nrules (firing strength = antecedent x weight):\n");
  std::printf("  %4s %5s  %-9s %s\n", "rule", "line", "strength", "");
  for (std::size_t r = 0; r < s.rule_count; ++r) {
    std::printf("  %4d %5u  %.6f  %s\n", rule_label(s, r), s.rules[r].where.line,
                static_cast<double>(ws.report().rule_strength[r]),
                rule_text(s, s.rules[r]).c_str());
  }
  std::printf("\noutputs:\n");
  for (std::size_t o = 0; o < s.output_count; ++o) {
    const auto& v = s.outputs[o];
    const int dominant = fuzzy::dominant_term(v, s, static_cast<fuzzy::Scalar>(out[o]));
    std::printf("  %s = %.17g", name_of(v.name).c_str(), out[o]);
    if (dominant >= 0) {
      std::printf("  (mostly '%s')",
                  name_of(v.terms[static_cast<std::size_t>(dominant)].name).c_str());
    }
    if (ws.report().output_flags[o] & fuzzy::kOutputNoRuleFired)
      std::printf("  [no rule fired: default]");
    if (ws.report().output_flags[o] & fuzzy::kOutputZeroArea) {
      std::printf("  [rules fired, but zero area at the samples: default]");
    }
    std::printf("\n");
  }
}

int eval_once(const ParsedArgs& args, const fuzzy::System& s) {
  std::vector<double> in(s.input_count, 0.0);
  std::vector<bool> given(s.input_count, false);
  for (const std::string& a : args.values("set")) {
    const auto [name, value] = parse_numeric_assignment(a, "--set");
    const int i = s.find_input(name);
    if (i < 0) {
      std::string names;
      for (std::size_t k = 0; k < s.input_count; ++k) {
        names += (k ? ", " : "") + name_of(s.inputs[k].name);
      }
      throw UsageError("--set " + name + ": no such input (inputs: " + names + ")");
    }
    const auto idx = static_cast<std::size_t>(i);
    if (given[idx]) throw UsageError("--set " + name + ": given twice");
    given[idx] = true;
    in[idx] = value;
  }
  for (std::size_t i = 0; i < s.input_count; ++i) {
    if (!given[i])
      throw UsageError("input '" + name_of(s.inputs[i].name) + "' not set (--set " +
                       name_of(s.inputs[i].name) + "=VALUE)");
  }
  fuzzy::Workspace ws;
  fuzzy::reset(s, ws);
  std::vector<fuzzy::Scalar> x(in.begin(), in.end());
  std::vector<fuzzy::Scalar> y(s.output_count);
  if (fuzzy::evaluate(s, ws, x, y) != fuzzy::EvalStatus::kOk) {
    throw std::runtime_error("evaluation refused the inputs");
  }
  std::vector<double> out(y.begin(), y.end());
  for (std::size_t o = 0; o < s.output_count; ++o) {
    std::printf("%s=%.17g\n", name_of(s.outputs[o].name).c_str(), out[o]);
  }
  for (std::size_t i = 0; i < s.input_count; ++i) {
    if (ws.report().input_flags[i] & fuzzy::kInputClamped) {
      std::fprintf(stderr, "stiffis eval: note: %s=%.17g is outside [%.17g, %.17g]; clamped\n",
                   name_of(s.inputs[i].name).c_str(), in[i],
                   static_cast<double>(s.inputs[i].range.min),
                   static_cast<double>(s.inputs[i].range.max));
    }
  }
  for (std::size_t o = 0; o < s.output_count; ++o) {
    if (ws.report().output_flags[o] & fuzzy::kOutputNoRuleFired) {
      std::fprintf(stderr, "stiffis eval: note: no rule fired for %s; it is its default\n",
                   name_of(s.outputs[o].name).c_str());
    }
    if (ws.report().output_flags[o] & fuzzy::kOutputZeroArea) {
      std::fprintf(stderr,
                   "stiffis eval: note: rules fired for %s, but its set is 0 at every sample (a "
                   "term narrower than the sample step?); it is its default\n",
                   name_of(s.outputs[o].name).c_str());
    }
  }
  if (args.has("explain")) explain(s, ws, in, out);
  std::fflush(stdout);
  return 0;
}

int eval_csv(const ParsedArgs& args, const fuzzy::System& s) {
  const bool with_rules = args.has("explain");
  CsvReader reader(std::cin, "stdin");
  std::vector<std::size_t> column(s.input_count);
  for (std::size_t i = 0; i < s.input_count; ++i) {
    column[i] = reader.require_column(name_of(s.inputs[i].name));
  }
  std::vector<std::string> added;
  for (std::size_t o = 0; o < s.output_count; ++o) added.push_back(name_of(s.outputs[o].name));
  added.push_back("flags");
  if (with_rules) {
    for (std::size_t r = 0; r < s.rule_count; ++r) {
      added.push_back("rule_" + std::to_string(rule_label(s, r)));
    }
  }
  for (const std::string& name : added) {
    if (reader.find_column(name)) {
      throw CsvError("stdin:1: the header already has a column '" + name +
                     "', which eval would add; drop or rename it");
    }
  }
  CsvWriter writer(std::cout, /*flush_each_row=*/true);
  std::vector<std::string> header = reader.header();
  header.insert(header.end(), added.begin(), added.end());
  writer.row(header);

  fuzzy::Workspace ws;
  fuzzy::reset(s, ws);
  std::vector<fuzzy::Scalar> x(s.input_count);
  std::vector<fuzzy::Scalar> y(s.output_count);
  CsvRow row;
  std::size_t written = 0;
  try {
    while (reader.next(row)) {
      for (std::size_t i = 0; i < s.input_count; ++i) {
        x[i] = static_cast<fuzzy::Scalar>(reader.number(row, column[i]));
      }
      if (fuzzy::evaluate(s, ws, x, y) != fuzzy::EvalStatus::kOk) {
        throw CsvError("stdin:" + std::to_string(row.line) + ": evaluation refused the inputs");
      }
      for (const std::string& f : row.fields) writer.field(f);
      for (std::size_t o = 0; o < s.output_count; ++o) writer.field(static_cast<double>(y[o]));
      writer.field(flags_text(s, ws));
      if (with_rules) {
        for (std::size_t r = 0; r < s.rule_count; ++r) {
          writer.field(static_cast<double>(ws.report().rule_strength[r]));
        }
      }
      writer.end_row();
      ++written;
    }
  } catch (const CsvError& e) {
    writer.flush();
    throw CsvError(std::string(e.what()) + " (" + std::to_string(written) +
                   (written == 1 ? " row" : " rows") + " written before it)");
  }
  return 0;
}

}  // namespace

int run_eval(int argc, char** argv) {
  ArgParser parser("stiffis eval",
                   "FILE [--samples N | --exact] [--set NAME=VALUE ...] [--explain]",
                   "Evaluate a rule file: once for the --set inputs, or for every row of CSV on "
                   "stdin.");
  parser.positional("FILE", "rule file (.fcl or .fis)")
      .option("set", "NAME=VALUE", "an input value; every input once", Repeat::kMany)
      .option("samples", "N", "sample points of sampled defuzzifiers (2..10001)")
      .flag("exact", "exact centroid (analytic integration)")
      .flag("explain", "show memberships and every rule's firing strength")
      .epilog(kEpilog);
  return run_command(parser, argc, argv, [](const ParsedArgs& args) {
    RuleFile file;
    try {
      file = load_rule_file(args.positionals()[0]);
    } catch (const RuleFileError& e) {
      std::cerr << e.what();
      return 1;
    }
    apply_defuzzifier_options(args, file);
    return args.has("set") ? eval_once(args, *file.system) : eval_csv(args, *file.system);
  });
}

}  // namespace stiffis::cli
