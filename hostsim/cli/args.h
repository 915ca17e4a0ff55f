#pragma once
// Command-line parsing shared by every `stiffis` subcommand (host tool: std::string, exceptions):
// the help text and positionals of a subcommand over the programs' one parser
// (hostio/command_line.h), whose usage errors it throws as UsageError.
//
//   ArgParser p("stiffis eval", "FILE [--set NAME=VALUE ...]", "Evaluate a rule file.");
//   p.positional("FILE", "rule file (.fcl or .fis)");
//   p.option("set", "NAME=VALUE", "input value (repeatable)", Repeat::kMany);
//   p.flag("explain", "print each rule's firing strength");
//   return run_command(p, argc, argv, [&](const ParsedArgs& a) { ...; return 0; });
//
// Accepted syntax: `--name value`, `--name=value`, `--flag`, `--help`/`-h` (prints the help of
// this subcommand and exits 0), `--` (everything after is positional), `-` (a positional, by
// convention stdin/stdout). A value may start with '-' (`--fix x=-1`, `--offset -3`). Anything
// else beginning with '-' is an unknown flag: a usage error naming it (exit 2).
//
// Exit-code contract of run_command (matches hostsim/cli/commands.h): the body's return value;
// 2 on UsageError (message + "try --help"); 1 on any other std::exception (message only).

#include <stiffis/ruleformat/text.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "hostio/command_line.h"

namespace stiffis::cli {

/// A mistake in how the command was invoked (unknown flag, missing value, bad number): exit 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// How many times an option may be given.
enum class Repeat : std::uint8_t {
  kOnce,  ///< at most once; a second occurrence is a usage error
  kMany,  ///< any number of times; values are kept in command-line order
};

/// The result of ArgParser::parse().
class ParsedArgs {
 public:
  /// True if flag or option `name` (without dashes) was given at least once.
  [[nodiscard]] bool has(std::string_view name) const;
  /// The (last) value of option `name`, or nullopt when absent.
  [[nodiscard]] std::optional<std::string> value(std::string_view name) const;
  /// The value of option `name`, or `fallback` when absent.
  [[nodiscard]] std::string value_or(std::string_view name, std::string_view fallback) const;
  /// Every value of option `name`, in command-line order (empty when absent).
  [[nodiscard]] const std::vector<std::string>& values(std::string_view name) const;
  /// Positional arguments in order.
  [[nodiscard]] const std::vector<std::string>& positionals() const { return positionals_; }
  /// True when --help / -h was given (the parser has already printed the help).
  [[nodiscard]] bool help_requested() const { return help_; }

 private:
  friend class ArgParser;
  std::map<std::string, std::vector<std::string>, std::less<>> values_;
  std::vector<std::string> positionals_;
  bool help_ = false;
};

/// Declares one subcommand's flags, options and positionals; parses argv against them.
class ArgParser {
 public:
  /// `command` e.g. "stiffis eval"; `synopsis` the text after it in the usage line;
  /// `description` one paragraph printed under the usage line by --help.
  ArgParser(std::string command, std::string synopsis, std::string description);

  /// A boolean switch `--name` (giving it twice is harmless).
  ArgParser& flag(std::string name, std::string help);
  /// An option `--name VALUE` / `--name=VALUE`.
  ArgParser& option(std::string name, std::string value_name, std::string help,
                    Repeat repeat = Repeat::kOnce);
  /// A positional argument, documented in --help. `required` ones must be present; at most
  /// `max_positionals()` are accepted (see allow_extra_positionals()).
  ArgParser& positional(std::string name, std::string help, bool required = true);
  /// Accept any number of positionals beyond the declared ones (e.g. several input files).
  ArgParser& allow_extra_positionals();
  /// Free text appended to --help (examples, formats, exit codes).
  ArgParser& epilog(std::string text);

  /// Parse argv[1 .. argc) (argv[0] is the subcommand name). Throws UsageError. On --help
  /// prints help_text() to stdout and returns with help_requested() set.
  [[nodiscard]] ParsedArgs parse(int argc, char** argv) const;
  /// The same over a vector of arguments (no argv[0]); for tests.
  [[nodiscard]] ParsedArgs parse(const std::vector<std::string>& args) const;

  /// Full help: usage line, description, flags, positionals, epilog.
  [[nodiscard]] std::string help_text() const;
  /// "usage: <command> <synopsis>".
  [[nodiscard]] std::string usage_line() const;
  /// The command name given to the constructor (for messages).
  [[nodiscard]] const std::string& command() const { return command_; }

 private:
  struct Option {
    std::string name;
    std::string value_name;  // empty for a flag
    std::string help;
    Repeat repeat = Repeat::kOnce;
  };
  struct Positional {
    std::string name;
    std::string help;
    bool required = true;
  };

  std::string command_;
  std::string synopsis_;
  std::string description_;
  std::string epilog_;
  std::vector<Option> options_;
  std::vector<Positional> positionals_;
  bool extra_positionals_ = false;
};

/// Parse and run a subcommand: `body` gets the parsed arguments (not called after --help).
/// Returns body's exit code, 0 after --help, 2 on UsageError, 1 on other exceptions; messages
/// go to stderr prefixed with the command name. Flushes stdout before printing an error so
/// output already produced precedes the message.
int run_command(const ArgParser& parser, int argc, char** argv,
                const std::function<int(const ParsedArgs&)>& body);

/// The number parsers of every program (hostio/command_line.h).
using hostio::to_finite_double;
using hostio::to_integer;

/// to_finite_double() or UsageError "<what>: not a finite number: 'text'".
[[nodiscard]] double parse_double_arg(std::string_view text, std::string_view what);
/// to_integer() or UsageError "<what>: expected an integer in [min, max], got 'text'".
[[nodiscard]] long long parse_integer_arg(std::string_view text, std::string_view what,
                                          long long min, long long max);

/// A `NAME=VALUE` argument split at the first '='; UsageError naming `what` if there is no '='
/// or NAME is empty.
struct Assignment {
  std::string name;   ///< text before '=' (blanks trimmed)
  std::string value;  ///< text after '='
};
[[nodiscard]] Assignment parse_assignment(std::string_view text, std::string_view what);
/// parse_assignment() whose VALUE must be a finite number.
[[nodiscard]] std::pair<std::string, double> parse_numeric_assignment(std::string_view text,
                                                                      std::string_view what);

/// "1 rule", "3 rules": `count` and `noun`, plural by an 's' unless count is 1.
[[nodiscard]] std::string count_of(long long count, std::string_view noun);

/// ASCII case-insensitive equality (rule-file names are case-insensitive), the readers' own.
using ruleformat::iequals;
/// True if `text` ends with `suffix`, ignoring ASCII case (file extensions).
[[nodiscard]] bool iends_with(std::string_view text, std::string_view suffix);

}  // namespace stiffis::cli
