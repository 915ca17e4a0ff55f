// .fis reader: line by line, `[Section]` headers and `Key=Value` lines, then the [Rules] matrix.
#include <stiffis/ruleformat/fis.h>
#include <stiffis/ruleformat/text.h>

#include <array>
#include <cinttypes>
#include <cmath>
#include <cstdint>

#include "capacity_names.h"
#include "echo.h"
#include "fis_spelling.h"
#include "reserved_words.h"
#include "system_reset.h"

namespace stiffis::ruleformat {
namespace {

using fuzzy::Scalar;
using fuzzy::SourceLocation;

enum class Section : std::uint8_t { kNone, kSystem, kInput, kOutput, kRules };

/// A cursor over one line, for column-accurate messages.
struct Cursor {
  std::string_view line;
  std::uint32_t line_number = 0;
  std::size_t at = 0;

  [[nodiscard]] SourceLocation where() const {
    return {line_number, static_cast<std::uint32_t>(at + 1)};
  }
  [[nodiscard]] SourceLocation where(std::size_t offset) const {
    return {line_number, static_cast<std::uint32_t>(offset + 1)};
  }
  void skip_space() {
    while (at < line.size() && (line[at] == ' ' || line[at] == '\t')) ++at;
  }
  [[nodiscard]] bool done() const { return at >= line.size(); }
  [[nodiscard]] char peek() const { return at < line.size() ? line[at] : '\0'; }
};

bool is_number_char(char c) {
  return (c >= '0' && c <= '9') || c == '.' || c == '-' || c == '+' || c == 'e' || c == 'E';
}

struct SystemKeys {
  bool name = false, type = false, inputs = false, outputs = false, rules = false;
  bool and_method = false, or_method = false, imp = false, agg = false, defuzz = false;
  std::uint32_t rule_count = 0;
  SourceLocation rules_where{};
  fuzzy::Defuzzifier defuzzifier = fuzzy::Defuzzifier::kCentroid;
};

struct VariableKeys {
  bool seen = false, name = false, range = false, mf_count = false;
  std::uint32_t declared_mfs = 0;
  SourceLocation where{};
  SourceLocation mf_count_where{};
  std::array<bool, fuzzy::kMaxTermsPerVariable> mf_seen{};
};

class Reader {
 public:
  Reader(std::string_view text, fuzzy::System& system, fuzzy::Diagnostic& error)
      : text_(text), system_(system), error_(error) {}
  bool read();

 private:
  bool fail(SourceLocation at, const char* message) {
    error_.set(at, "%s", message);
    return false;
  }
  bool header(Cursor& c);
  bool system_key(Cursor& c, std::string_view key, std::size_t value_at);
  bool variable_key(Cursor& c, std::string_view key, std::size_t value_at);
  bool rule_line(Cursor& c);
  bool read_quoted(Cursor& c, std::string_view& value);
  bool read_number(Cursor& c, Scalar& value, const char* what);
  bool read_count(Cursor& c, std::uint32_t& value, std::size_t limit, const char* what,
                  const char* limit_name);
  bool read_name(Cursor& c, fuzzy::Name& name, bool allow_empty = false);
  bool read_mf(Cursor& c, fuzzy::Term& term, std::size_t key_at);
  bool end_of_line(Cursor& c);
  bool check_bytes(const Cursor& c);
  bool finish_variables(SourceLocation at);
  bool finish();

  std::string_view text_;
  fuzzy::System& system_;
  fuzzy::Diagnostic& error_;
  Section section_ = Section::kNone;
  std::size_t variable_ = 0;  // current [InputN]/[OutputN], 0-based
  SystemKeys keys_{};
  bool system_seen_ = false;
  bool rules_seen_ = false;
  std::uint32_t declared_inputs_ = 0;
  std::uint32_t declared_outputs_ = 0;
  std::array<VariableKeys, fuzzy::kMaxInputs> input_keys_{};
  std::array<VariableKeys, fuzzy::kMaxOutputs> output_keys_{};
  SourceLocation end_{};
};

bool Reader::check_bytes(const Cursor& c) {
  // By index, not by address: the column must count from the line's own first byte.
  for (std::size_t i = 0; i < c.line.size(); ++i) {
    const auto byte = static_cast<unsigned char>(c.line[i]);
    if (byte == '\r') {
      return fail(c.where(i),
                  "carriage return inside a line: lines end in LF or CR LF, not CR alone");
    }
    if ((byte < 0x20 && byte != '\t') || byte == 0x7f) {
      error_.set(c.where(i), "unexpected control character 0x%02x", static_cast<unsigned>(byte));
      return false;
    }
  }
  return true;
}

bool Reader::end_of_line(Cursor& c) {
  c.skip_space();
  if (c.done()) return true;
  error_.set(c.where(), "unexpected '%s' at the end of the line",
             echo(slice(c.line, c.at)).c_str());
  return false;
}

bool Reader::read_quoted(Cursor& c, std::string_view& value) {
  c.skip_space();
  if (c.peek() != '\'') return fail(c.where(), "expected a quoted value such as 'min'");
  const std::size_t start = ++c.at;
  while (!c.done() && c.peek() != '\'') ++c.at;
  if (c.done()) return fail(c.where(start - 1), "unterminated quoted value");
  value = slice(c.line, start, c.at - start);
  ++c.at;
  return true;
}

bool Reader::read_number(Cursor& c, Scalar& value, const char* what) {
  c.skip_space();
  const std::size_t start = c.at;
  while (!c.done() && is_number_char(c.peek())) ++c.at;
  const std::string_view text = slice(c.line, start, c.at - start);
  if (text.empty()) {
    error_.set(c.where(start), "expected %s", what);
    return false;
  }
  const NumberStatus status = parse_number(text, value);
  if (status != NumberStatus::kOk) {
    set_number_error(error_, c.where(start), text, status);
    return false;
  }
  return true;
}

bool Reader::read_count(Cursor& c, std::uint32_t& value, std::size_t limit, const char* what,
                        const char* limit_name) {
  c.skip_space();
  const SourceLocation at = c.where();
  Scalar number = 0;
  if (!read_number(c, number, what)) return false;
  if (number < 0 || number != std::floor(number)) {
    error_.set(at, "%s must be a whole number", what);
    return false;
  }
  // Compared as a Scalar: a count beyond 2^32 must say "too many", not wrap.
  if (number > static_cast<Scalar>(limit)) {
    error_.set(at, "too many %s: the engine holds at most %zu (%s)", what, limit, limit_name);
    return false;
  }
  value = static_cast<std::uint32_t>(number);
  return end_of_line(c);
}

bool Reader::read_name(Cursor& c, fuzzy::Name& name, bool allow_empty) {
  const std::size_t start = c.at;
  std::string_view value;
  if (!read_quoted(c, value)) return false;
  if (value.empty()) {
    if (allow_empty) return true;
    return fail(c.where(start), "empty name");
  }
  for (const char ch : value) {
    const bool ok = (ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z') ||
                    (ch >= '0' && ch <= '9') || ch == '_';
    if (!ok) {
      error_.set(c.where(start), "name '%s' has a character FCL names cannot hold ('%c')",
                 echo(value).c_str(), ch);
      return false;
    }
  }
  if (value[0] >= '0' && value[0] <= '9') {
    return fail(c.where(start), "names must not begin with a digit");
  }
  if (const char* reserved = detail::reserved_as(value)) {
    error_.set(c.where(start), "'%s' is %s and cannot be a name", echo(value).c_str(), reserved);
    return false;
  }
  if (!name.assign(value)) {
    error_.set(c.where(start), "name '%s' is too long: names have at most %zu characters",
               echo(value).c_str(), fuzzy::kMaxNameLength);
    return false;
  }
  return true;
}

bool Reader::header(Cursor& c) {
  const std::size_t close = c.line.find(']');
  if (close == std::string_view::npos) return fail(c.where(), "unterminated section header");
  const std::string_view name = slice(c.line, c.at + 1, close - c.at - 1);
  const SourceLocation at = c.where();
  c.at = close + 1;
  if (!end_of_line(c)) return false;
  if (rules_seen_) return fail(at, "no section may follow [Rules]");
  if (iequals(name, "System")) {
    if (system_seen_) return fail(at, "second [System] section");
    system_seen_ = true;
    section_ = Section::kSystem;
    return true;
  }
  if (!system_seen_) return fail(at, "expected [System] first");
  if (iequals(name, "Rules")) {
    rules_seen_ = true;
    section_ = Section::kRules;
    return finish_variables(at);
  }
  const bool input = name.size() > 5 && iequals(slice(name, 0, 5), "Input");
  const bool output = name.size() > 6 && iequals(slice(name, 0, 6), "Output");
  if (!input && !output) {
    error_.set(at, "unknown section [%s] (expected [System], [InputN], [OutputN] or [Rules])",
               echo(name).c_str());
    return false;
  }
  Scalar number = 0;
  const std::string_view digits = slice(name, input ? 5 : 6);
  if (!parse_scalar(digits, number) || number < 1 || number != std::floor(number) ||
      digits.find_first_not_of("0123456789") != std::string_view::npos) {
    return fail(at, "section number must be a whole number from 1");
  }
  const std::uint32_t declared = input ? declared_inputs_ : declared_outputs_;
  if (number > static_cast<Scalar>(declared)) {
    error_.set(at, "[%s] but NumInputs=%" PRIu32 ", NumOutputs=%" PRIu32 "", echo(name).c_str(),
               declared_inputs_, declared_outputs_);
    return false;
  }
  variable_ = static_cast<std::size_t>(number) - 1;
  VariableKeys& keys = input ? input_keys_[variable_] : output_keys_[variable_];
  if (keys.seen) return fail(at, "second section for this variable");
  keys.seen = true;
  keys.where = at;
  section_ = input ? Section::kInput : Section::kOutput;
  return true;
}

bool Reader::system_key(Cursor& c, std::string_view key, std::size_t value_at) {
  const SourceLocation at = c.where(value_at);
  auto once = [&](bool& seen) {
    if (seen) {
      error_.set(c.where(0), "second %s in [System]", echo(key).c_str());
      return false;
    }
    seen = true;
    return true;
  };
  std::string_view value;
  if (iequals(key, "Name")) {
    if (!once(keys_.name)) return false;
    return read_name(c, system_.name, /*allow_empty=*/true) && end_of_line(c);
  }
  if (iequals(key, "Type")) {
    if (!once(keys_.type) || !read_quoted(c, value)) return false;
    if (!iequals(value, "mamdani")) {
      error_.set(at, "unsupported Type '%s': the engine is Mamdani only", echo(value).c_str());
      return false;
    }
    return end_of_line(c);
  }
  if (iequals(key, "Version")) {
    c.at = c.line.size();  // informational
    return true;
  }
  if (iequals(key, "NumInputs")) {
    if (!once(keys_.inputs)) return false;
    return read_count(c, declared_inputs_, fuzzy::kMaxInputs, "input variables",
                      detail::kInputsLimit);
  }
  if (iequals(key, "NumOutputs")) {
    if (!once(keys_.outputs)) return false;
    return read_count(c, declared_outputs_, fuzzy::kMaxOutputs, "output variables",
                      detail::kOutputsLimit);
  }
  if (iequals(key, "NumRules")) {
    if (!once(keys_.rules)) return false;
    keys_.rules_where = at;
    return read_count(c, keys_.rule_count, fuzzy::kMaxRules, "rules", detail::kRulesLimit);
  }
  fuzzy::RuleBlock& block = system_.blocks[0];
  // The value of a method key as one of `table`'s words, else "unknown KEY (expected ...)".
  auto method = [&](const char* name, const auto& table, auto& target) {
    const auto* found = detail::find_spelling(table, value);
    if (found == nullptr) {
      error_.set(at, "unknown %s (expected %s)", name,
                 detail::word_list(table, detail::Aliases::kList, "'").c_str());
      return false;
    }
    target = found->value;
    return end_of_line(c);
  };
  if (iequals(key, "AndMethod")) {
    if (!once(keys_.and_method) || !read_quoted(c, value)) return false;
    return method("AndMethod", detail::kFisAnd, block.and_operator);
  }
  if (iequals(key, "OrMethod")) {
    if (!once(keys_.or_method) || !read_quoted(c, value)) return false;
    return method("OrMethod", detail::kFisOr, block.or_operator);
  }
  if (iequals(key, "ImpMethod")) {
    if (!once(keys_.imp) || !read_quoted(c, value)) return false;
    return method("ImpMethod", detail::kFisImp, block.implication);
  }
  if (iequals(key, "AggMethod")) {
    if (!once(keys_.agg) || !read_quoted(c, value)) return false;
    if (iequals(value, "sum")) {
      return fail(at,
                  "AggMethod 'sum' (unbounded) is not supported by the engine: use "
                  "'bounded_sum' or 'normalized_sum'");
    }
    return method("AggMethod", detail::kFisAgg, block.aggregation);
  }
  if (iequals(key, "DefuzzMethod")) {
    if (!once(keys_.defuzz) || !read_quoted(c, value)) return false;
    return method("DefuzzMethod", detail::kFisDefuzz, keys_.defuzzifier);
  }
  error_.set(c.where(0), "unknown key '%s' in [System]", echo(key).c_str());
  return false;
}

bool Reader::read_mf(Cursor& c, fuzzy::Term& term, std::size_t key_at) {
  term.where = c.where(key_at);
  if (!read_name(c, term.name)) return false;
  c.skip_space();
  if (c.peek() != ':') return fail(c.where(), "expected ':' between the MF name and its type");
  ++c.at;
  c.skip_space();
  const std::size_t type_at = c.at;
  std::string_view type;
  if (!read_quoted(c, type)) return false;
  c.skip_space();
  if (c.peek() != ',') return fail(c.where(), "expected ',' before the MF parameters");
  ++c.at;
  c.skip_space();
  if (c.peek() != '[') return fail(c.where(), "expected '[' to open the MF parameters");
  ++c.at;
  std::array<Scalar, 2 * fuzzy::kMaxPoints> raw{};
  std::size_t count = 0;
  for (;;) {
    c.skip_space();
    if (c.peek() == ']') {
      ++c.at;
      break;
    }
    if (c.done()) return fail(c.where(), "expected ']' to close the MF parameters");
    if (count >= raw.size()) {
      error_.set(c.where(),
                 "too many points: the engine holds at most %zu in the whole system (%s)",
                 fuzzy::kMaxPoints, detail::kPointsLimit);
      return false;
    }
    if (!read_number(c, raw[count], "a parameter or ']'")) return false;
    ++count;
  }
  if (!end_of_line(c)) return false;
  if (iequals(type, "discretemf")) {
    if (count % 2 != 0 || count < 4) {
      return fail(c.where(type_at), "'discretemf' takes pairs x y, at least two points");
    }
    term.mf.kind = fuzzy::MembershipKind::kPointList;
    term.mf.first_point = system_.point_count;
    term.mf.point_count = 0;
    for (std::size_t i = 0; i < count; i += 2) {
      if (system_.point_count >= fuzzy::kMaxPoints) {
        error_.set(c.where(type_at),
                   "too many points: the engine holds at most %zu in the whole system (%s)",
                   fuzzy::kMaxPoints, detail::kPointsLimit);
        return false;
      }
      system_.points[system_.point_count++] = {raw[i], raw[i + 1]};
      ++term.mf.point_count;
    }
    return true;
  }
  const detail::ShapeSpelling* mf = nullptr;
  for (const auto& m : detail::kFisMfs) {
    if (iequals(type, m.name)) mf = &m;
  }
  if (mf == nullptr) {
    error_.set(c.where(type_at),
               "unsupported membership function '%s' (the engine has trimf, trapmf, gaussmf, "
               "gauss2mf, gbellmf, sigmf and discretemf)",
               echo(type).c_str());
    return false;
  }
  if (count != mf->arity) {
    error_.set(c.where(type_at), "'%s' takes %u parameters %s, found %zu", mf->name,
               static_cast<unsigned>(mf->arity), mf->parameters, count);
    return false;
  }
  term.mf.kind = mf->kind;
  for (std::size_t i = 0; i < count; ++i) term.mf.params[mf->to_param[i]] = raw[i];
  return true;
}

bool Reader::variable_key(Cursor& c, std::string_view key, std::size_t value_at) {
  const bool input = section_ == Section::kInput;
  VariableKeys& keys = input ? input_keys_[variable_] : output_keys_[variable_];
  fuzzy::Name& name = input ? system_.inputs[variable_].name : system_.outputs[variable_].name;
  fuzzy::Range& range = input ? system_.inputs[variable_].range : system_.outputs[variable_].range;
  auto& terms = input ? system_.inputs[variable_].terms : system_.outputs[variable_].terms;
  const SourceLocation at = c.where(value_at);
  if (iequals(key, "Name")) {
    if (keys.name) return fail(c.where(0), "second Name in this section");
    keys.name = true;
    if (!read_name(c, name)) return false;
    for (std::size_t i = 0; i < system_.inputs.size(); ++i) {
      if ((input && i == variable_) || !input_keys_[i].name) continue;
      if (system_.inputs[i].name.equals(name.view())) {
        error_.set(at, "duplicate variable '%s' (first declared at line %" PRIu32 ")",
                   name.text.data(), input_keys_[i].where.line);
        return false;
      }
    }
    for (std::size_t i = 0; i < system_.outputs.size(); ++i) {
      if ((!input && i == variable_) || !output_keys_[i].name) continue;
      if (system_.outputs[i].name.equals(name.view())) {
        error_.set(at, "duplicate variable '%s' (first declared at line %" PRIu32 ")",
                   name.text.data(), output_keys_[i].where.line);
        return false;
      }
    }
    return end_of_line(c);
  }
  if (iequals(key, "Range")) {
    if (keys.range) return fail(c.where(0), "second Range in this section");
    keys.range = true;
    c.skip_space();
    if (c.peek() != '[') return fail(c.where(), "expected '[' to open the Range");
    ++c.at;
    if (!read_number(c, range.min, "the lower end of the Range")) return false;
    if (!read_number(c, range.max, "the upper end of the Range")) return false;
    c.skip_space();
    if (c.peek() != ']') return fail(c.where(), "expected ']' to close the Range");
    ++c.at;
    if (!(range.min < range.max)) {
      return fail(at, "empty Range: the lower end must be below the upper end");
    }
    return end_of_line(c);
  }
  if (iequals(key, "NumMFs")) {
    if (keys.mf_count) return fail(c.where(0), "second NumMFs in this section");
    keys.mf_count = true;
    keys.mf_count_where = at;
    return read_count(c, keys.declared_mfs, fuzzy::kMaxTermsPerVariable, "terms per variable",
                      detail::kTermsLimit);
  }
  if (key.size() > 2 && iequals(slice(key, 0, 2), "MF")) {
    const std::string_view digits = slice(key, 2);
    Scalar number = 0;
    if (digits.find_first_not_of("0123456789") != std::string_view::npos ||
        !parse_scalar(digits, number) || number < 1) {
      error_.set(c.where(0), "unknown key '%s'", echo(key).c_str());
      return false;
    }
    if (!keys.mf_count) return fail(c.where(0), "MF before NumMFs");
    if (number > static_cast<Scalar>(keys.declared_mfs)) {
      error_.set(c.where(0), {fuzzy::whole_number(static_cast<double>(number))},
                 "MF# but NumMFs=%" PRIu32, keys.declared_mfs);
      return false;
    }
    const std::size_t index = static_cast<std::size_t>(number) - 1;
    if (keys.mf_seen[index]) {
      error_.set(c.where(0), "second MF%zu in this section", index + 1);
      return false;
    }
    keys.mf_seen[index] = true;
    if (!read_mf(c, terms[index], 0)) return false;
    for (std::size_t i = 0; i < keys.mf_seen.size(); ++i) {
      if (i != index && keys.mf_seen[i] && terms[i].name.equals(terms[index].name.view())) {
        error_.set(c.where(value_at), "duplicate term '%s' (first at line %" PRIu32 ")",
                   terms[index].name.text.data(), terms[i].where.line);
        return false;
      }
    }
    return true;
  }
  error_.set(c.where(0), "unknown key '%s'", echo(key).c_str());
  return false;
}

bool Reader::rule_line(Cursor& c) {
  if (system_.rule_count >= keys_.rule_count) {
    error_.set(c.where(0), "more rules than NumRules=%" PRIu32 "", keys_.rule_count);
    return false;
  }
  if (system_.rule_count >= fuzzy::kMaxRules) {  // NumRules is already capped; defensive
    error_.set(c.where(0), "too many rules: the engine holds at most %zu (%s)", fuzzy::kMaxRules,
               detail::kRulesLimit);
    return false;
  }
  fuzzy::Rule& rule = system_.rules[system_.rule_count];
  rule = fuzzy::Rule{};
  rule.where = c.where(0);
  rule.number = static_cast<std::uint16_t>(system_.rule_count + 1);
  rule.block = 0;
  // Codes: integer part = term (1-based), sign = NOT, fraction = hedge; 0 = not used.
  auto decode = [&](Scalar code, std::size_t term_count, std::size_t at, std::uint8_t& term,
                    bool& negated, fuzzy::Hedge& hedge) {
    negated = code < 0;
    const Scalar magnitude = std::fabs(code);
    const Scalar whole = std::floor(magnitude + static_cast<Scalar>(1e-9));
    const Scalar fraction = magnitude - whole;
    auto near = [&](double x) { return std::fabs(static_cast<double>(fraction) - x) < 1e-6; };
    const detail::HedgeCode* found = nullptr;
    for (const detail::HedgeCode& h : detail::kFisHedges) {
      if (near(h.fraction)) found = &h;
    }
    if (found == nullptr) {
      return fail(c.where(at),
                  "unknown hedge code (fractions: .05 somewhat, .2 very, "
                  ".3 extremely, .4 very very)");
    }
    hedge = found->hedge;
    if (whole < 1) {
      return fail(c.where(at), "a hedge or NOT needs a term index (0 alone means not used)");
    }
    if (whole > static_cast<Scalar>(term_count)) {
      error_.set(c.where(at), {fuzzy::whole_number(static_cast<double>(whole))},
                 "term index # exceeds the variable's %zu %s", term_count,
                 plural(term_count, "term", "terms"));
      return false;
    }
    term = static_cast<std::uint8_t>(whole - 1);
    return true;
  };
  for (std::uint8_t i = 0; i < system_.input_count; ++i) {
    c.skip_space();
    const std::size_t at = c.at;
    Scalar code = 0;
    if (!read_number(c, code, "an antecedent index for each input")) return false;
    c.skip_space();
    if (c.peek() == ',' && i + 1 < system_.input_count) {
      return fail(c.where(), "',' after too few antecedent indices (one per input)");
    }
    if (std::fabs(code) < static_cast<Scalar>(0.5) && code != 0) {
      return fail(c.where(at), "unknown hedge code on a don't-care index");
    }
    if (code == 0) continue;
    fuzzy::RuleToken token{fuzzy::TokenKind::kTerm, i, 0, fuzzy::Hedge::kNone};
    bool negated = false;
    if (!decode(code, system_.inputs[i].term_count, at, token.term, negated, token.hedge)) {
      return false;
    }
    std::size_t terms = 0;
    for (std::uint8_t k = 0; k < rule.token_count; ++k) {
      if (rule.tokens[k].kind == fuzzy::TokenKind::kTerm) ++terms;
    }
    if (terms >= fuzzy::kMaxAntecedentsPerRule) {
      error_.set(c.where(at), "too many conditions in rule %u: the engine holds at most %zu (%s)",
                 static_cast<unsigned>(rule.number), fuzzy::kMaxAntecedentsPerRule,
                 detail::kAntecedentsLimit);
      return false;
    }
    rule.tokens[rule.token_count++] = token;
    if (negated) rule.tokens[rule.token_count++] = {fuzzy::TokenKind::kNot, 0, 0, {}};
    if (terms >= 1) rule.tokens[rule.token_count++] = {fuzzy::TokenKind::kAnd, 0, 0, {}};
  }
  c.skip_space();
  if (c.peek() != ',') return fail(c.where(), "expected ',' after one antecedent index per input");
  ++c.at;
  for (std::uint8_t o = 0; o < system_.output_count; ++o) {
    c.skip_space();
    const std::size_t at = c.at;
    Scalar code = 0;
    if (!read_number(c, code, "a consequent index for each output")) return false;
    if (code == 0) continue;
    fuzzy::Consequent& k = rule.consequents[rule.consequent_count];
    k = fuzzy::Consequent{};
    k.variable = o;
    if (!decode(code, system_.outputs[o].term_count, at, k.term, k.negated, k.hedge)) return false;
    ++rule.consequent_count;
  }
  c.skip_space();
  if (c.peek() != '(') return fail(c.where(), "expected '(' and the rule weight");
  ++c.at;
  const SourceLocation weight_at = c.where();
  if (!read_number(c, rule.weight, "the rule weight")) return false;
  if (!(rule.weight >= 0 && rule.weight <= 1))
    return fail(weight_at, "rule weight must be in [0, 1]");
  c.skip_space();
  if (c.peek() != ')') return fail(c.where(), "expected ')' after the rule weight");
  ++c.at;
  c.skip_space();
  if (c.peek() != ':') return fail(c.where(), "expected ':' and the connective (1 AND, 2 OR)");
  ++c.at;
  c.skip_space();
  const SourceLocation connective_at = c.where();
  Scalar connective = 0;
  if (!read_number(c, connective, "the connective (1 AND, 2 OR)")) return false;
  if (connective != 1 && connective != 2) {
    return fail(connective_at, "connective must be 1 (AND) or 2 (OR)");
  }
  if (connective == 2) {
    for (std::uint8_t k = 0; k < rule.token_count; ++k) {
      if (rule.tokens[k].kind == fuzzy::TokenKind::kAnd)
        rule.tokens[k].kind = fuzzy::TokenKind::kOr;
    }
  }
  if (rule.token_count == 0) return fail(rule.where, "rule has no condition (all indices 0)");
  if (rule.consequent_count == 0) return fail(rule.where, "rule concludes no output (all 0)");
  ++system_.rule_count;
  return end_of_line(c);
}

bool Reader::read() {
  detail::reset_system(system_);
  system_.block_count = 1;
  std::uint32_t line_number = 0;
  std::size_t position = 0;
  while (position <= text_.size()) {
    std::size_t end = text_.find('\n', position);
    if (end == std::string_view::npos) end = text_.size();
    ++line_number;
    std::string_view line = slice(text_, position, end - position);
    position = end + 1;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    Cursor c{line, line_number, 0};
    end_ = c.where(line.size());
    c.skip_space();
    if (c.done() || c.peek() == '%' || c.peek() == '#') continue;
    if (!check_bytes(c)) return false;
    if (c.peek() == '[' && section_ != Section::kRules) {
      if (!header(c)) return false;
      continue;
    }
    if (c.peek() == '[') {
      if (!header(c)) return false;
      continue;
    }
    if (section_ == Section::kRules) {
      if (!rule_line(c)) return false;
      continue;
    }
    const std::size_t equals = line.find('=');
    if (equals == std::string_view::npos) return fail(c.where(), "expected Key=Value");
    std::string_view key = slice(line, c.at, equals - c.at);
    while (!key.empty() && (key.back() == ' ' || key.back() == '\t')) key.remove_suffix(1);
    c.at = equals + 1;
    c.skip_space();
    const std::size_t value_at = c.at;
    if (section_ == Section::kNone) return fail(c.where(0), "expected [System] first");
    bool ok = section_ == Section::kSystem ? system_key(c, key, value_at)
                                           : variable_key(c, key, value_at);
    if (!ok) return false;
    if (section_ == Section::kSystem && keys_.inputs)
      system_.input_count = static_cast<std::uint8_t>(declared_inputs_);
    if (section_ == Section::kSystem && keys_.outputs)
      system_.output_count = static_cast<std::uint8_t>(declared_outputs_);
  }
  return finish();
}

bool Reader::finish_variables(SourceLocation at) {
  if (!keys_.inputs) return fail(at, "[System] lacks NumInputs");
  if (!keys_.outputs) return fail(at, "[System] lacks NumOutputs");
  if (!keys_.rules) return fail(at, "[System] lacks NumRules");
  if (!keys_.type) return fail(at, "[System] lacks Type");
  if (declared_inputs_ == 0) return fail(at, "NumInputs is 0");
  if (declared_outputs_ == 0) return fail(at, "NumOutputs is 0");
  for (std::size_t i = 0; i < declared_inputs_ + declared_outputs_; ++i) {
    const bool input = i < declared_inputs_;
    const std::size_t v = input ? i : i - declared_inputs_;
    const VariableKeys& keys = input ? input_keys_[v] : output_keys_[v];
    if (!keys.seen) {
      error_.set(at, "missing section [%s%zu] before [Rules]", input ? "Input" : "Output", v + 1);
      return false;
    }
    const char* missing = !keys.name       ? "Name"
                          : !keys.range    ? "Range"
                          : !keys.mf_count ? "NumMFs"
                                           : nullptr;
    if (missing != nullptr) {
      error_.set(keys.where, "[%s%zu] lacks %s", input ? "Input" : "Output", v + 1, missing);
      return false;
    }
    if (keys.declared_mfs == 0) return fail(keys.mf_count_where, "NumMFs is 0");
    for (std::size_t k = 0; k < keys.declared_mfs; ++k) {
      if (!keys.mf_seen[k]) {
        error_.set(keys.where, "[%s%zu] lacks MF%zu (NumMFs=%" PRIu32 ")",
                   input ? "Input" : "Output", v + 1, k + 1, keys.declared_mfs);
        return false;
      }
    }
    if (input) {
      system_.inputs[v].term_count = static_cast<std::uint8_t>(keys.declared_mfs);
      system_.inputs[v].where = keys.where;
    } else {
      system_.outputs[v].term_count = static_cast<std::uint8_t>(keys.declared_mfs);
      system_.outputs[v].where = keys.where;
      system_.outputs[v].defuzzifier = keys_.defuzzifier;
    }
  }
  return true;
}

bool Reader::finish() {
  if (!system_seen_) return fail(end_, "no [System] section");
  if (!rules_seen_) return fail(end_, "no [Rules] section");
  if (system_.rule_count != keys_.rule_count) {
    error_.set(keys_.rules_where, "NumRules=%" PRIu32 " but [Rules] has %u %s", keys_.rule_count,
               static_cast<unsigned>(system_.rule_count),
               plural(system_.rule_count, "rule", "rules"));
    return false;
  }
  return fuzzy::validate(system_, error_);
}

}  // namespace

bool load_fis(std::string_view text, fuzzy::System& out, fuzzy::Diagnostic& error) {
  if (!text_size_fits(text, error)) return false;
  Reader reader(without_bom(text), out, error);
  return reader.read();
}

}  // namespace stiffis::ruleformat
