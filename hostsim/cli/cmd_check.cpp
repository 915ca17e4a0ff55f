// `stiffis check FILE [--trends OUTPUT:+IN,-IN,...]`: load a rule file and lint it.
#include <iostream>

#include "args.h"
#include "commands.h"
#include "lint/lint.h"
#include "lint/trend_spec.h"
#include "rule_file.h"

namespace {

constexpr const char* kEpilog = R"(Every finding is printed compiler style on stdout,
  FILE:LINE:COL: error: MESSAGE          (the file does not load; nothing else is checked)
  FILE:LINE:COL: warning: MESSAGE [CHECK]
and a one-line summary goes to stderr. Checks:
  duplicate, contradiction  rules with the same antecedent (and the same / different conclusion)
  missing-combination       for rule bases of plain AND rules: term combinations no rule covers
  unused-term               terms no rule mentions
  coverage-hole             input intervals where every term's membership is below 0.01
  trend                     with --trends: neighbouring rules (one input one term apart) whose
                            conclusions move against the declared direction; terms are ordered
                            along their axis by centroid
--trends OUTPUT:+IN,-IN,...: OUTPUT rises with each +IN and falls as each -IN rises, e.g.
  stiffis check rules/ur5e_stability.fcl --trends stability:+stiffness,-deformation,-damping
Exit status: 0 no errors (warnings allowed), 1 the file has errors, 2 usage error.)";

}  // namespace

int stiffis::cli::run_check(int argc, char** argv) {
  ArgParser parser("stiffis check", "FILE [--trends OUTPUT:+IN,-IN,...]",
                   "Load a rule file (.fcl or .fis), report its errors, then lint the rule base.");
  parser.positional("FILE", "rule file (.fcl or .fis)")
      .option("trends", "OUTPUT:+IN,-IN,...", "declared monotonic trends to check", Repeat::kMany)
      .epilog(kEpilog);
  return run_command(parser, argc, argv, [](const ParsedArgs& args) {
    const std::string& path = args.positionals()[0];
    RuleFile file;
    try {
      file = load_rule_file(path);
    } catch (const RuleFileError& e) {
      std::cout << e.what();
      std::cout.flush();
      std::cerr << path << ": 1 error\n";
      return 1;
    }
    LintOptions options;
    for (const std::string& spec : args.values("trends")) {
      std::string error;
      if (!parse_trends(spec, *file.system, options.trends, error)) {
        throw UsageError("--trends " + error);
      }
    }
    const std::vector<Finding> findings = lint(*file.system, options);
    for (const Finding& f : findings) {
      std::cout << format_located(path, file.text, f.where, "warning",
                                  f.message + " [" + f.check + "]", /*excerpt=*/false);
    }
    std::cout.flush();
    const fuzzy::System& s = *file.system;
    const auto count = [](std::size_t n, std::string_view noun) {
      return count_of(static_cast<long long>(n), noun);
    };
    std::cerr << path << ": " << count(findings.size(), "warning") << " ("
              << count(s.rule_count, "rule") << ", " << count(s.input_count, "input") << ", "
              << count(s.output_count, "output") << ")\n";
    return 0;
  });
}
