#include "args.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

namespace stiffis::cli {

namespace {

std::string_view trim_blanks(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) {
    s.remove_suffix(1);
  }
  return s;
}

const std::vector<std::string>& empty_values() {
  static const std::vector<std::string> kEmpty;
  return kEmpty;
}

}  // namespace

bool ParsedArgs::has(std::string_view name) const {
  return values_.find(name) != values_.end();
}

std::optional<std::string> ParsedArgs::value(std::string_view name) const {
  const auto it = values_.find(name);
  if (it == values_.end() || it->second.empty()) return std::nullopt;
  return it->second.back();
}

std::string ParsedArgs::value_or(std::string_view name, std::string_view fallback) const {
  auto v = value(name);
  return v ? *v : std::string(fallback);
}

const std::vector<std::string>& ParsedArgs::values(std::string_view name) const {
  const auto it = values_.find(name);
  return it == values_.end() ? empty_values() : it->second;
}

ArgParser::ArgParser(std::string command, std::string synopsis, std::string description)
    : command_(std::move(command)),
      synopsis_(std::move(synopsis)),
      description_(std::move(description)) {}

ArgParser& ArgParser::flag(std::string name, std::string help) {
  options_.push_back({std::move(name), {}, std::move(help), Repeat::kMany});
  return *this;
}

ArgParser& ArgParser::option(std::string name, std::string value_name, std::string help,
                             Repeat repeat) {
  options_.push_back({std::move(name), std::move(value_name), std::move(help), repeat});
  return *this;
}

ArgParser& ArgParser::positional(std::string name, std::string help, bool required) {
  positionals_.push_back({std::move(name), std::move(help), required});
  return *this;
}

ArgParser& ArgParser::allow_extra_positionals() {
  extra_positionals_ = true;
  return *this;
}

ArgParser& ArgParser::epilog(std::string text) {
  epilog_ = std::move(text);
  return *this;
}

const ArgParser::Option* ArgParser::find(std::string_view name) const {
  for (const auto& o : options_) {
    if (o.name == name) return &o;
  }
  return nullptr;
}

ParsedArgs ArgParser::parse(int argc, char** argv) const {
  std::vector<std::string> args;
  for (int i = 1; i < argc; ++i) args.emplace_back(argv[i]);
  ParsedArgs parsed = parse(args);
  if (parsed.help_requested()) {
    std::cout << help_text();
    std::cout.flush();
  }
  return parsed;
}

ParsedArgs ArgParser::parse(const std::vector<std::string>& args) const {
  ParsedArgs out;
  bool only_positionals = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (only_positionals || arg == "-" || arg.empty() || arg[0] != '-') {
      out.positionals_.push_back(arg);
      continue;
    }
    if (arg == "--") {
      only_positionals = true;
      continue;
    }
    if (arg == "--help" || arg == "-h") {
      out.help_ = true;
      return out;  // help wins over anything else on the line, as in most tools
    }
    if (arg.size() < 3 || arg[1] != '-') {
      throw UsageError("unknown flag '" + arg + "'");
    }
    const std::string_view body = std::string_view(arg).substr(2);
    const std::size_t eq = body.find('=');
    const std::string name(body.substr(0, eq));
    const Option* opt = find(name);
    if (opt == nullptr) throw UsageError("unknown flag '--" + name + "'");
    std::vector<std::string>& slot = out.values_[name];
    if (opt->value_name.empty()) {
      if (eq != std::string_view::npos) {
        throw UsageError("flag '--" + name + "' takes no value");
      }
      slot.emplace_back();
      continue;
    }
    std::string value;
    if (eq != std::string_view::npos) {
      value = std::string(body.substr(eq + 1));
    } else {
      if (i + 1 >= args.size()) {
        throw UsageError("option '--" + name + "' needs a value (" + opt->value_name + ")");
      }
      value = args[++i];
    }
    if (opt->repeat == Repeat::kOnce && !slot.empty()) {
      throw UsageError("option '--" + name + "' given more than once");
    }
    slot.push_back(std::move(value));
  }
  std::size_t required = 0;
  for (const auto& p : positionals_) required += p.required ? 1 : 0;
  if (out.positionals_.size() < required) {
    const auto& missing = positionals_[out.positionals_.size()];
    throw UsageError("missing argument " + missing.name);
  }
  if (!extra_positionals_ && out.positionals_.size() > positionals_.size()) {
    throw UsageError("unexpected argument '" + out.positionals_[positionals_.size()] + "'");
  }
  return out;
}

std::string ArgParser::usage_line() const {
  return "usage: " + command_ + " " + synopsis_;
}

std::string ArgParser::help_text() const {
  std::ostringstream s;
  s << usage_line() << "\n\n" << description_ << "\n";
  if (!positionals_.empty()) {
    s << "\narguments:\n";
    for (const auto& p : positionals_) {
      char line[64];
      std::snprintf(line, sizeof line, "  %-22s ", p.name.c_str());
      s << line << p.help << (p.required ? "" : " (optional)") << "\n";
    }
  }
  s << "\noptions:\n";
  for (const auto& o : options_) {
    std::string left = "--" + o.name + (o.value_name.empty() ? "" : " " + o.value_name);
    char line[64];
    std::snprintf(line, sizeof line, "  %-22s ", left.c_str());
    s << line;
    if (left.size() > 22) s << "\n" << std::string(25, ' ');
    s << o.help << (o.repeat == Repeat::kMany && !o.value_name.empty() ? " (repeatable)" : "")
      << "\n";
  }
  s << "  --help                 show this help and exit\n";
  if (!epilog_.empty()) s << "\n" << epilog_ << (epilog_.back() == '\n' ? "" : "\n");
  return s.str();
}

int run_command(const ArgParser& parser, int argc, char** argv,
                const std::function<int(const ParsedArgs&)>& body) {
  try {
    const ParsedArgs parsed = parser.parse(argc, argv);
    if (parsed.help_requested()) return 0;
    return body(parsed);
  } catch (const UsageError& e) {
    std::cout.flush();
    std::cerr << parser.command() << ": " << e.what() << "\n"
              << parser.usage_line() << "\n(try '" << parser.command() << " --help')\n";
    return 2;
  } catch (const std::exception& e) {
    std::cout.flush();
    std::cerr << parser.command() << ": " << e.what() << "\n";
    return 1;
  }
}

std::string count_of(long long count, std::string_view noun) {
  std::string text = std::to_string(count);
  text.append(" ").append(noun);
  if (count != 1) text.append("s");
  return text;
}

std::optional<double> to_finite_double(std::string_view text) {
  std::string_view s = trim_blanks(text);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty() || s.front() == '+') return std::nullopt;
  // from_chars also accepts "inf"/"nan" and hex with a format flag; only plain decimals here.
  for (char c : s) {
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
  std::string_view s = trim_blanks(text);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty() || s.front() == '+') return std::nullopt;
  long long value = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc() || end != s.data() + s.size() || value < min || value > max) {
    return std::nullopt;
  }
  return value;
}

double parse_double_arg(std::string_view text, std::string_view what) {
  const auto v = to_finite_double(text);
  if (!v)
    throw UsageError(std::string(what) + ": not a finite number: '" + std::string(text) + "'");
  return *v;
}

long long parse_integer_arg(std::string_view text, std::string_view what, long long min,
                            long long max) {
  const auto v = to_integer(text, min, max);
  if (!v) {
    throw UsageError(std::string(what) + ": expected an integer in [" + std::to_string(min) + ", " +
                     std::to_string(max) + "], got '" + std::string(text) + "'");
  }
  return *v;
}

Assignment parse_assignment(std::string_view text, std::string_view what) {
  const std::size_t eq = text.find('=');
  if (eq == std::string_view::npos) {
    throw UsageError(std::string(what) + ": expected NAME=VALUE, got '" + std::string(text) + "'");
  }
  const std::string_view name = trim_blanks(text.substr(0, eq));
  if (name.empty()) {
    throw UsageError(std::string(what) + ": empty NAME in '" + std::string(text) + "'");
  }
  return {std::string(name), std::string(text.substr(eq + 1))};
}

std::pair<std::string, double> parse_numeric_assignment(std::string_view text,
                                                        std::string_view what) {
  Assignment a = parse_assignment(text, what);
  const double v = parse_double_arg(a.value, std::string(what) + " " + a.name);
  return {std::move(a.name), v};
}

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i]))) {
      return false;
    }
  }
  return true;
}

bool iends_with(std::string_view text, std::string_view suffix) {
  return text.size() >= suffix.size() && iequals(text.substr(text.size() - suffix.size()), suffix);
}

}  // namespace stiffis::cli
