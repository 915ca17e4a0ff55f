#include "hostio/command_line.h"

#include <cctype>
#include <charconv>
#include <cmath>

namespace stiffis::hostio {
namespace {

// Blanks trimmed and one leading '+' dropped (from_chars takes none); empty when nothing is
// left or a second '+' follows.
std::string_view number_text(std::string_view text) {
  std::string_view s = trim_blanks(text);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (!s.empty() && s.front() == '+') return {};
  return s;
}

template <class T>
std::optional<T> whole_integer(std::string_view s) {
  T value = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return value;
}

}  // namespace

std::string_view trim_blanks(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) {
    s.remove_suffix(1);
  }
  return s;
}

CommandLine parse_command_line(std::span<const OptionSpec> options,
                               std::span<const std::string_view> args) {
  CommandLine out;
  auto find = [&](std::string_view name) -> const OptionSpec* {
    for (const OptionSpec& o : options) {
      if (o.name == name) return &o;
    }
    return nullptr;
  };
  bool only_positionals = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view arg = args[i];
    if (only_positionals || arg == "-" || arg.empty() || arg[0] != '-') {
      out.arguments.push_back({nullptr, std::string(arg)});
      continue;
    }
    if (arg == "--") {
      only_positionals = true;
      continue;
    }
    if (arg == "--help" || arg == "-h") {
      out.help = true;  // help wins over anything after it, as in most tools
      return out;
    }
    if (arg.size() < 3 || arg[1] != '-') {
      out.error = "unknown flag '" + std::string(arg) + "'";
      return out;
    }
    const std::string_view body = arg.substr(2);
    const std::size_t eq = body.find('=');
    const std::string_view name = body.substr(0, eq);
    const OptionSpec* option = find(name);
    const std::string dashed = "--" + std::string(name);
    if (option == nullptr) {
      out.error = "unknown flag '" + dashed + "'";
      return out;
    }
    if (option->value_name.empty()) {
      if (eq != std::string_view::npos) {
        out.error = "flag '" + dashed + "' takes no value";
        return out;
      }
      out.arguments.push_back({option, {}});
      continue;
    }
    std::string_view value;
    if (eq != std::string_view::npos) {
      value = body.substr(eq + 1);
    } else if (i + 1 < args.size()) {
      value = args[++i];
    } else {
      out.error = "option '" + dashed + "' needs a value (" + std::string(option->value_name) + ")";
      return out;
    }
    if (!option->repeatable) {
      for (const Argument& seen : out.arguments) {
        if (seen.option == option) {
          out.error = "option '" + dashed + "' given more than once";
          return out;
        }
      }
    }
    out.arguments.push_back({option, std::string(value)});
  }
  return out;
}

CommandLine parse_command_line(std::span<const OptionSpec> options, int argc,
                               const char* const* argv) {
  std::vector<std::string_view> args;
  for (int i = 1; i < argc; ++i) args.emplace_back(argv[i]);
  return parse_command_line(options, args);
}

std::optional<double> to_finite_double(std::string_view text) {
  const std::string_view s = number_text(text);
  if (s.empty()) return std::nullopt;
  // from_chars also reads "inf", "nan" and, with a format flag, hex: only plain decimals here.
  for (const char c : s) {
    const bool ok = std::isdigit(static_cast<unsigned char>(c)) != 0 || c == '.' || c == '-' ||
                    c == '+' || c == 'e' || c == 'E';
    if (!ok) return std::nullopt;
  }
  double value = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

std::optional<long long> to_integer(std::string_view text, long long min, long long max) {
  const auto value = whole_integer<long long>(number_text(text));
  if (!value || *value < min || *value > max) return std::nullopt;
  return value;
}

std::optional<std::uint64_t> to_unsigned(std::string_view text, std::uint64_t max) {
  const std::string_view s = number_text(text);
  if (!s.empty() && s.front() == '-') return std::nullopt;
  const auto value = whole_integer<std::uint64_t>(s);
  if (!value || *value > max) return std::nullopt;
  return value;
}

}  // namespace stiffis::hostio
