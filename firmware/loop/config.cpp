#include "loop/config.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <initializer_list>

#include "hostio/read_file.h"

namespace stiffis::firmware {
namespace {

constexpr std::string_view kWhitespace = " \t\r";

// Joins message parts (GCC 12 warns falsely on chains of `"literal" + std::string`).
std::string cat(std::initializer_list<std::string_view> parts) {
  std::string out;
  for (const std::string_view part : parts) out.append(part);
  return out;
}

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(kWhitespace);
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(kWhitespace);
  return s.substr(first, last - first + 1);
}

// Splits a list value on spaces, tabs and commas ("1, 2, 3" and "1 2 3" both work).
std::vector<std::string_view> split_list(std::string_view s) {
  std::vector<std::string_view> parts;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == ',')) ++i;
    const std::size_t start = i;
    while (i < s.size() && s[i] != ' ' && s[i] != '\t' && s[i] != ',') ++i;
    if (i > start) parts.push_back(s.substr(start, i - start));
  }
  return parts;
}

std::optional<double> parse_double(std::string_view s) {
  double value = 0.0;
  const char* end = s.data() + s.size();
  const auto [ptr, ec] = std::from_chars(s.data(), end, value);
  if (ec != std::errc{} || ptr != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

// Decimal or 0x-prefixed hexadecimal, no sign.
std::optional<long long> parse_integer(std::string_view s) {
  int base = 10;
  if (s.size() > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) {
    base = 16;
    s.remove_prefix(2);
  }
  // from_chars takes a '-' for signed types; a sign after "0x" or a '+' is not a number here.
  if (s.empty() || s[0] == '+' || (base == 16 && s[0] == '-')) return std::nullopt;
  long long value = 0;
  const char* end = s.data() + s.size();
  const auto [ptr, ec] = std::from_chars(s.data(), end, value, base);
  if (ec != std::errc{} || ptr != end) return std::nullopt;
  return value;
}

bool is_identifier(std::string_view s) {
  if (s.empty()) return false;
  for (const char c : s) {
    const bool ok =
        (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
    if (!ok) return false;
  }
  return !(s[0] >= '0' && s[0] <= '9');
}

class Parser {
 public:
  Parser(const std::string& file, FirmwareConfig& config) : file_(file), config_(config) {}

  // Returns false and fills error_ on the first problem.
  bool parse(std::string_view text) {
    // Editors on Windows start UTF-8 files with a byte-order mark; it is not part of a key.
    if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
    std::uint32_t line_number = 0;
    std::size_t pos = 0;
    while (pos <= text.size()) {
      const auto newline = text.find('\n', pos);
      const auto end = newline == std::string_view::npos ? text.size() : newline;
      ++line_number;
      line_ = line_number;
      if (!parse_line(text.substr(pos, end - pos))) return false;
      if (newline == std::string_view::npos) break;
      pos = newline + 1;
    }
    return finish();
  }

  [[nodiscard]] const std::string& error() const { return error_; }

 private:
  bool fail(const std::string& message) {
    error_ = cat({file_, ":", std::to_string(line_), ": error: ", message});
    return false;
  }
  bool bad_value(std::string_view key, std::string_view value, const std::string& expected) {
    return fail(cat({"invalid value '", value, "' for '", key, "': expected ", expected}));
  }

  bool parse_line(std::string_view raw) {
    const auto hash = raw.find('#');
    const std::string_view line = trim(raw.substr(0, hash));
    if (line.empty()) return true;
    const auto equals = line.find('=');
    if (equals == std::string_view::npos) {
      return fail(cat({"expected 'key = value', got '", line, "'"}));
    }
    const std::string_view key = trim(line.substr(0, equals));
    const std::string_view value = trim(line.substr(equals + 1));
    if (key.empty()) return fail("missing key before '='");
    if (value.empty()) return fail(cat({"missing value for '", key, "'"}));
    for (const auto& [seen, seen_line] : config_.set_keys) {
      if (seen == key) {
        return fail(
            cat({"'", key, "' is set twice (first on line ", std::to_string(seen_line), ")"}));
      }
    }
    if (!apply(key, value)) return false;
    config_.set_keys.emplace_back(std::string(key), line_);
    return true;
  }

  std::string resolve_path(std::string_view value) const {
    std::filesystem::path path{std::string(value)};
    if (path.is_absolute()) return path.lexically_normal().string();
    const auto directory = std::filesystem::path(file_).parent_path();
    return (directory / path).lexically_normal().string();
  }

  bool read_vector(std::string_view key, std::string_view value, std::size_t count, double* out,
                   const char* what) {
    const auto parts = split_list(value);
    const std::string expected =
        cat({std::to_string(count), " ", what, " separated by spaces or commas"});
    if (parts.size() != count) return bad_value(key, value, expected);
    for (std::size_t i = 0; i < count; ++i) {
      const auto number = parse_double(parts[i]);
      if (!number) return bad_value(key, value, expected);
      out[i] = *number;
    }
    return true;
  }

  bool read_uint(std::string_view key, std::string_view value, long long min, long long max,
                 const std::string& expected, long long& out) {
    const auto number = parse_integer(value);
    if (!number || *number < min || *number > max) return bad_value(key, value, expected);
    out = *number;
    return true;
  }

  bool apply(std::string_view key, std::string_view value) {
    long long integer = 0;
    if (key == "can_interface") {
      // IFNAMSIZ is 16 including the terminator.
      if (value.size() > 15 || value.find_first_of(" \t/:") != std::string_view::npos) {
        return bad_value(key, value,
                         "an interface name of 1..15 characters without spaces, "
                         "'/' or ':' (e.g. can0, vcan0)");
      }
      config_.can_interface = std::string(value);
      return true;
    }
    if (key == "input_base_id") {
      if (!read_uint(key, value, 0, 0x7FF - 4,
                     "an 11-bit CAN ID 0x000..0x7FB (the 5 input IDs start here)", integer)) {
        return false;
      }
      config_.input_base_id = static_cast<std::uint16_t>(integer);
      return true;
    }
    if (key == "output_base_id") {
      if (!read_uint(key, value, 0, 0x7FF - 3,
                     "an 11-bit CAN ID 0x000..0x7FC (the 4 output IDs start here)", integer)) {
        return false;
      }
      config_.output_base_id = static_cast<std::uint16_t>(integer);
      return true;
    }
    if (key == "can_receive_buffer_bytes") {
      if (!read_uint(key, value, 0, 1 << 28, "bytes 0..268435456 (0 = the kernel's default)",
                     integer)) {
        return false;
      }
      config_.can_receive_buffer_bytes = static_cast<std::uint32_t>(integer);
      return true;
    }
    if (key == "robot_model") {
      if (!is_identifier(value)) return bad_value(key, value, "a preset name such as ur5e");
      config_.robot_model = std::string(value);
      return true;
    }
    if (key == "robot_file") {
      config_.robot_file = resolve_path(value);
      return true;
    }
    if (key == "joint_stiffness_nm_per_rad") {
      std::array<double, 6> k{};
      if (!read_vector(key, value, 6, k.data(), "positive numbers (N m/rad)")) return false;
      for (const double ki : k) {
        if (!(ki > 0.0)) {
          return bad_value(key, value,
                           "6 positive numbers (N m/rad) separated by spaces or "
                           "commas");
        }
      }
      config_.joint_stiffness_nm_per_rad = k;
      return true;
    }
    if (key == "rule_file") {
      config_.rule_file = resolve_path(value);
      return true;
    }
    if (key == "working_load_n") {
      std::array<double, 3> f{};
      if (!read_vector(key, value, 3, f.data(), "numbers (Fx Fy Fz in N, base frame)")) {
        return false;
      }
      if (std::hypot(f[0], f[1], f[2]) <= 0.0) {
        return bad_value(key, value, "a non-zero force (the working stiffness is |F| / |dp|)");
      }
      config_.working_load_n = f;
      return true;
    }
    if (key == "damping_ratio") {
      const auto number = parse_double(value);
      if (!number || *number < 0.0 || *number > 0.65535) {
        return bad_value(key, value, "a damping ratio 0..0.65535 (the PROCESS frame's range)");
      }
      config_.damping_ratio = *number;
      return true;
    }
    if (key == "surface_normal") {
      std::array<double, 3> n{};
      if (!read_vector(key, value, 3, n.data(), "numbers (nx ny nz, base frame)")) return false;
      const double norm = std::hypot(n[0], n[1], n[2]);
      if (!(norm > 0.0)) return bad_value(key, value, "a non-zero vector (it is normalised)");
      for (double& ni : n) ni /= norm;
      config_.surface_normal = n;
      return true;
    }
    if (key == "stale_timeout_us") {
      if (!read_uint(key, value, 100, 60'000'000, "microseconds 100..60000000", integer)) {
        return false;
      }
      config_.stale_timeout_us = static_cast<std::uint32_t>(integer);
      return true;
    }
    if (key == "sample_span_us") {
      if (!read_uint(key, value, 10, 1'000'000, "microseconds 10..1000000", integer)) {
        return false;
      }
      config_.sample_span_us = static_cast<std::uint32_t>(integer);
      return true;
    }
    if (key == "supervision_period_us") {
      if (!read_uint(key, value, 100, 1'000'000, "microseconds 100..1000000", integer)) {
        return false;
      }
      config_.supervision_period_us = static_cast<std::uint32_t>(integer);
      return true;
    }
    if (key == "deadline_us") {
      if (!read_uint(key, value, 1, 1'000'000, "microseconds 1..1000000", integer)) return false;
      config_.deadline_us = static_cast<std::uint32_t>(integer);
      return true;
    }
    if (key == "stats_interval_s") {
      if (!read_uint(key, value, 0, 86'400, "seconds 0..86400 (0 = off)", integer)) return false;
      config_.stats_interval_s = static_cast<std::uint32_t>(integer);
      return true;
    }
    if (key == "cpu") {
      if (value == "any") {
        config_.cpu = -1;
        return true;
      }
      if (!read_uint(key, value, 0, 1023, "'any' or a CPU number 0..1023", integer)) return false;
      config_.cpu = static_cast<int>(integer);
      return true;
    }
    if (key == "priority") {
      if (!read_uint(key, value, 0, 99, "a SCHED_FIFO priority 1..99, or 0 for normal scheduling",
                     integer)) {
        return false;
      }
      config_.priority = static_cast<int>(integer);
      return true;
    }
    if (key == "stability_output") {
      if (!is_identifier(value)) return bad_value(key, value, "an output variable name");
      config_.stability_output = std::string(value);
      return true;
    }
    if (key.starts_with("advice.")) return apply_advice(key, value);
    if (key.starts_with("input.")) {
      const std::string_view name = key.substr(6);
      if (!is_identifier(name)) {
        return fail(cat({"invalid key '", key,
                         "': expected 'input.NAME' with NAME a fuzzy input variable name"}));
      }
      const auto quantity = cycle::parse_quantity(value);
      if (!quantity) {
        return bad_value(key, value, cat({"one of ", cycle::quantity_list()}));
      }
      if (!explicit_bindings_) config_.bindings.clear();
      explicit_bindings_ = true;
      config_.bindings.push_back({std::string(name), *quantity, line_});
      return true;
    }
    return fail(cat({"unknown key '", key, "' (valid keys: see firmware/stiffis.conf)"}));
  }

  bool apply_advice(std::string_view key, std::string_view value) {
    AdviceConfig& advice = config_.advice;
    long long integer = 0;
    if (key == "advice.enabled") {
      if (value != "true" && value != "false") return bad_value(key, value, "true or false");
      advice.enabled = value == "true";
      return true;
    }
    if (key == "advice.samples") {
      if (!read_uint(key, value, 1, kMaxAdviceSamples,
                     cat({"a count of rotations 1..", std::to_string(kMaxAdviceSamples)}),
                     integer)) {
        return false;
      }
      advice.samples = static_cast<std::uint16_t>(integer);
      return true;
    }
    if (key == "advice.every_n_cycles") {
      if (!read_uint(key, value, 1, 1'000'000,
                     "a count of published samples 1..1000000 (1 = every sample)", integer)) {
        return false;
      }
      advice.every_n_cycles = static_cast<std::uint32_t>(integer);
      return true;
    }
    if (key == "advice.objective") {
      const auto quantity = cycle::parse_quantity(value);
      if (!quantity || (*quantity != cycle::Quantity::kWorkingStiffness &&
                        *quantity != cycle::Quantity::kNormalStiffness &&
                        *quantity != cycle::Quantity::kMinStiffness)) {
        return bad_value(key, value,
                         "working_stiffness, normal_stiffness or min_stiffness (the stiffness "
                         "objectives the search ranks in the loop)");
      }
      advice.objective = *quantity;
      return true;
    }
    if (key == "advice.range_deg") {
      const auto number = parse_double(value);
      if (!number || !(*number > 0.0) || *number > 360.0) {
        return bad_value(key, value,
                         "degrees in (0, 360], the span centred on the current rotation");
      }
      advice.range_deg = *number;
      return true;
    }
    return fail(cat({"unknown key '", key,
                     "' (the advice keys are advice.enabled, advice.samples, "
                     "advice.every_n_cycles, advice.objective, advice.range_deg)"}));
  }

  std::uint32_t line_of(std::string_view key) const {
    for (const auto& [seen, seen_line] : config_.set_keys) {
      if (seen == key) return seen_line;
    }
    return 0;
  }

  // Checks that involve more than one key; reported at the later of the lines involved.
  bool finish() {
    const std::uint32_t model_line = line_of("robot_model");
    const std::uint32_t file_line = line_of("robot_file");
    if (model_line != 0 && file_line != 0) {
      line_ = std::max(model_line, file_line);
      return fail(cat({"'robot_model' (line ", std::to_string(std::min(model_line, file_line)),
                       ") and 'robot_file' exclude each other: give one"}));
    }
    const unsigned in_first = config_.input_base_id;
    const unsigned out_first = config_.output_base_id;
    if (in_first <= out_first + 3 && out_first <= in_first + 4) {
      line_ = std::max(line_of("input_base_id"), line_of("output_base_id"));
      char text[160];
      std::snprintf(text, sizeof text,
                    "input IDs 0x%03X..0x%03X and output IDs 0x%03X..0x%03X overlap", in_first,
                    in_first + 4, out_first, out_first + 3);
      if (line_ == 0) line_ = 1;
      return fail(text);
    }
    if (config_.deadline_us > config_.supervision_period_us) {
      line_ = std::max(line_of("deadline_us"), line_of("supervision_period_us"));
      return fail(cat({"'deadline_us' (", std::to_string(config_.deadline_us),
                       ") exceeds 'supervision_period_us' (",
                       std::to_string(config_.supervision_period_us), ")"}));
    }
    // The supervision tick is what notices staleness: a shorter timeout could never be met.
    if (config_.stale_timeout_us < config_.supervision_period_us) {
      line_ = std::max(line_of("stale_timeout_us"), line_of("supervision_period_us"));
      if (line_ == 0) line_ = 1;
      return fail(cat({"'stale_timeout_us' (", std::to_string(config_.stale_timeout_us),
                       ") is below 'supervision_period_us' (",
                       std::to_string(config_.supervision_period_us),
                       "): staleness is checked once a period"}));
    }
    if (config_.rule_file.empty()) {
      error_ = cat({file_, ": error: required key 'rule_file' is missing"});
      return false;
    }
    return true;
  }

  const std::string& file_;
  FirmwareConfig& config_;
  std::uint32_t line_ = 0;
  bool explicit_bindings_ = false;
  std::string error_;
};

}  // namespace

std::string FirmwareConfig::where(std::string_view key) const {
  for (const auto& [seen, seen_line] : set_keys) {
    if (seen == key) return cat({source_file, ":", std::to_string(seen_line)});
  }
  return source_file;
}

ConfigResult parse_config(std::string_view text, const std::string& file_name) {
  FirmwareConfig config;
  config.source_file = file_name;
  config.bindings = {
      {"stiffness", cycle::Quantity::kWorkingStiffness, 0},
      {"deformation", cycle::Quantity::kDeformation, 0},
      {"damping", cycle::Quantity::kDamping, 0},
  };
  Parser parser(file_name, config);
  if (!parser.parse(text)) return {std::nullopt, parser.error()};
  return {std::move(config), {}};
}

ConfigResult load_config(const std::string& path) {
  std::string text;
  std::string reason;
  if (!hostio::read_file(path, hostio::kConfigFileLimit, text, reason)) {
    return {std::nullopt, cat({path, ": error: cannot read config file: ", reason})};
  }
  return parse_config(text, path);
}

const char* config_key_summary() {
  return "  can_interface = NAME                 SocketCAN interface (default vcan0)\n"
         "  input_base_id = ID                   JOINTS_12 ID, 4 more follow (default 0x110)\n"
         "  output_base_id = ID                  RESULT ID, 3 more follow (default 0x190)\n"
         "  can_receive_buffer_bytes = BYTES     receive socket buffer (1048576; 0 = kernel's)\n"
         "  robot_model = PRESET                 ur3 ur5 ur10 ur3e ur5e ur10e ur16e (default "
         "ur5e)\n"
         "  robot_file = PATH                    6R robot file instead of a preset\n"
         "  joint_stiffness_nm_per_rad = K1..K6  override the model's joint stiffness\n"
         "  rule_file = PATH                     FCL or .fis rules (required; SIGHUP reloads)\n"
         "  working_load_n = FX FY FZ            default load until a LOAD frame (0 -50 0)\n"
         "  damping_ratio = D                    default damping until a PROCESS frame (0.05)\n"
         "  surface_normal = NX NY NZ            normal for the normal stiffness (0 1 0)\n"
         "  sample_span_us = US                  JOINTS frames of one sample within (1000)\n"
         "  stale_timeout_us = US                no sample for this long: stale (10000)\n"
         "  supervision_period_us = US           STATUS period (2000)\n"
         "  deadline_us = US                     compute time that flags an overrun (1000)\n"
         "  stats_interval_s = S                 one stats line on stderr every S s (0 = off)\n"
         "  cpu = N|any                          CPU of the real-time threads (any)\n"
         "  priority = P                         SCHED_FIFO 1..99, 0 = normal (80)\n"
         "  stability_output = NAME              fuzzy output sent as RESULT stability\n"
         "  input.NAME = QUANTITY                bind fuzzy input NAME to a kernel quantity\n"
         "  advice.enabled = true|false          publish ADVICE, the posture hint (false)\n"
         "  advice.samples = N                   tool-axis rotations per search, 1..720 (36)\n"
         "  advice.every_n_cycles = K            search on every K-th published sample (1)\n"
         "  advice.objective = QUANTITY          working_stiffness, normal_stiffness, "
         "min_stiffness\n"
         "  advice.range_deg = D                 span searched, centred on now, (0, 360] (360)\n";
}

}  // namespace stiffis::firmware
