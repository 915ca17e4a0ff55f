#include "args.h"

#include <cstdio>
#include <iostream>
#include <sstream>

namespace stiffis::cli {

namespace {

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
  std::vector<hostio::OptionSpec> specs;
  specs.reserve(options_.size());
  for (const auto& o : options_) {
    specs.push_back({o.name, o.value_name, o.repeat == Repeat::kMany});
  }
  const std::vector<std::string_view> views(args.begin(), args.end());
  const hostio::CommandLine line = hostio::parse_command_line(specs, views);
  if (!line.ok()) throw UsageError(line.error);
  ParsedArgs out;
  out.help_ = line.help;
  if (out.help_) return out;
  for (const hostio::Argument& a : line.arguments) {
    if (a.option == nullptr) {
      out.positionals_.push_back(a.value);
    } else {
      out.values_[std::string(a.option->name)].push_back(a.value);
    }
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
  const std::string_view name = hostio::trim_blanks(text.substr(0, eq));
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

bool iends_with(std::string_view text, std::string_view suffix) {
  return text.size() >= suffix.size() && iequals(text.substr(text.size() - suffix.size()), suffix);
}

}  // namespace stiffis::cli
