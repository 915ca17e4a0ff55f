#pragma once
// The one command-line parser of the three programs (`stiffis`, `stiffis-hostsim`,
// `stiffis-firmware`), so that they accept the same syntax and word their usage errors alike.
// Host code: std::string and std::vector, no exceptions (the firmware and the simulator do not
// use them; `stiffis` wraps the error in its UsageError).
//
//   static constexpr hostio::OptionSpec kOptions[] = {{"config", "FILE"}, {"check", ""}};
//   const hostio::CommandLine line = hostio::parse_command_line(kOptions, argc, argv);
//   if (!line.ok()) fail(line.error);          // "unknown flag '--bogus'"
//   for (const hostio::Argument& a : line.arguments) ...
//
// Syntax: `--name value` and `--name=value` for an option, `--name` for a flag, `--help`/`-h`
// (sets `help` and stops), `--` (everything after it is a positional), `-` (a positional, by
// convention stdin/stdout). An option's value may start with '-' (`--offset -3`). Anything else
// that begins with '-' is an unknown flag.
// Usage errors, each naming the argument: "unknown flag '--x'", "option '--x' needs a value
// (N)", "flag '--x' takes no value", "option '--x' given more than once".
// Cost: O(arguments x options) comparisons; allocates the result's strings. Re-entrant.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace stiffis::hostio {

/// One option a program takes.
struct OptionSpec {
  std::string_view name;        ///< without the dashes: "config"
  std::string_view value_name;  ///< "FILE"; empty: a flag, which takes no value
  /// False: a second occurrence of an option is a usage error. Flags may always repeat.
  bool repeatable = false;
};

/// One argument as given: an option or flag with its value, or a positional.
struct Argument {
  const OptionSpec* option = nullptr;  ///< into the caller's table; nullptr for a positional
  std::string value;                   ///< the option's value, "" for a flag, or the positional
  /// True when this is option `name`.
  [[nodiscard]] bool is(std::string_view name) const {
    return option != nullptr && option->name == name;
  }
};

/// The result of parse_command_line().
struct CommandLine {
  std::vector<Argument> arguments;  ///< in command-line order, up to --help or the error
  bool help = false;                ///< --help or -h was given (parsing stopped there)
  std::string error;                ///< the usage error; empty when there is none
  [[nodiscard]] bool ok() const { return error.empty(); }
};

/// Parse `args` (no program name) against `options`. Never throws; on a usage error `error` is
/// set and `arguments` holds what came before it.
[[nodiscard]] CommandLine parse_command_line(std::span<const OptionSpec> options,
                                             std::span<const std::string_view> args);
/// The same over main()'s argv[1 .. argc).
[[nodiscard]] CommandLine parse_command_line(std::span<const OptionSpec> options, int argc,
                                             const char* const* argv);

/// `text` without leading blanks and tabs and without trailing blanks, tabs and '\r'.
[[nodiscard]] std::string_view trim_blanks(std::string_view text);

/// The whole of `text` as a finite double: optional surrounding blanks and sign, decimal or
/// exponent notation; no hex, no inf/nan, nothing after it. nullopt otherwise.
[[nodiscard]] std::optional<double> to_finite_double(std::string_view text);
/// The whole of `text` as a decimal integer in [min, max]; nullopt otherwise.
[[nodiscard]] std::optional<long long> to_integer(std::string_view text, long long min,
                                                  long long max);
/// The whole of `text` as a decimal integer in [0, max] (no sign); nullopt otherwise.
[[nodiscard]] std::optional<std::uint64_t> to_unsigned(std::string_view text, std::uint64_t max);

}  // namespace stiffis::hostio
