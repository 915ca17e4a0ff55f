// `stiffis convert IN OUT`: FCL <-> MATLAB .fis, by the files' extensions.
#include <iostream>

#include <stiffis/text/diagnostic.h>

#include "args.h"
#include "commands.h"
#include "hostio/replace_file.h"
#include "rule_file.h"

namespace stiffis::cli {

int run_convert(int argc, char** argv) {
  ArgParser parser("stiffis convert", "IN OUT",
                   "Convert a rule file between IEC 61131-7 FCL (.fcl) and MATLAB .fis (.fis); "
                   "the formats are taken from the extensions (the same format on both sides "
                   "rewrites the file in the tool's canonical layout).");
  parser.positional("IN", "rule file to read (.fcl or .fis)")
      .positional("OUT", "file to write (.fcl or .fis); replaced only when all went well")
      .epilog(
          "The written text is loaded back before OUT is replaced, so OUT always loads.\n"
          "OUT is replaced atomically: the text goes to a private temporary file in OUT's\n"
          "folder, then is renamed over OUT, which keeps its permission bits. OUT is left\n"
          "untouched and the command fails when OUT is a symbolic link (it is not followed:\n"
          "give the link's target), has several hard links (the rename would split them),\n"
          "is read-only, or is not a regular file.\n"
          "A System the target format cannot express (e.g. NOT on a group, singletons or\n"
          "DEFAULT values in .fis) is refused with a message naming what; nothing is dropped.\n"
          "Exit status: 0 written, 1 IN has errors or cannot be expressed, 2 usage error.");
  return run_command(parser, argc, argv, [](const ParsedArgs& args) {
    const std::string& in_path = args.positionals()[0];
    const std::string& out_path = args.positionals()[1];
    const ruleformat::RuleFormat out_format = rule_format_for(out_path);
    try {
      const RuleFile in = load_rule_file(in_path);
      const std::string text = write_rules(in, out_format, out_path);
      // Prove the output loads before touching OUT: a writer bug must not leave a broken file.
      auto check = std::make_unique<fuzzy::System>();
      fuzzy::Diagnostic error;
      if (!ruleformat::load(out_format, text, *check, error)) {
        text::render_numbers(error);
        throw RuleFileError(format_located(out_path + " (as written)", text, error.where, "error",
                                           error.message(), true));
      }
      std::string reason;
      if (!hostio::replace_file(out_path, text, reason)) {
        throw RuleFileError(out_path + ": error: cannot write: " + reason + "\n");
      }
      std::cerr << "stiffis convert: wrote " << out_path << " ("
                << count_of(static_cast<long long>(in.system->rule_count), "rule") << ")\n";
    } catch (const RuleFileError& e) {
      std::cerr << e.what();
      return 1;
    }
    return 0;
  });
}

}  // namespace stiffis::cli
