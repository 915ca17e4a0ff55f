// FCL reader: a single pass, recursive-descent parser over fcl_detail::Lexer tokens, writing
// straight into the caller's System. Declarations must come before use (VAR before FUZZIFY,
// FUZZIFY/DEFUZZIFY before the RULEBLOCKs that name their terms), as IEC 61131-7 orders them.
#include <stiffis/ruleformat/fcl.h>
#include <stiffis/ruleformat/text.h>

#include <array>
#include <cinttypes>
#include <cstdint>

#include "capacity_names.h"
#include "echo.h"
#include "fcl_lexer.h"
#include "fcl_spelling.h"
#include "reserved_words.h"
#include "system_reset.h"

namespace stiffis::ruleformat {
namespace {

using fcl_detail::Lexer;
using fcl_detail::Token;
using fcl_detail::TokenKind;
using fuzzy::Scalar;
using fuzzy::SourceLocation;

constexpr int kMaxConditionDepth = 32;  // parentheses / NOT nesting; bounds the recursion

/// What the parser has seen of one variable beyond what System stores.
struct VariableState {
  bool has_block = false;  // FUZZIFY / DEFUZZIFY met
  SourceLocation block_where{};
  bool has_range = false;
  SourceLocation range_where{};
  bool range_in_block = false;
  bool has_method = false;
  SourceLocation method_where{};
  bool has_default = false;
  SourceLocation default_where{};
  bool has_resolution = false;
  SourceLocation resolution_where{};
  bool has_weighting = false;
  SourceLocation weighting_where{};
  bool has_accu = false;  // ACCU inside DEFUZZIFY (fuzzylite)
  SourceLocation accu_where{};
  fuzzy::Aggregation accu = fuzzy::Aggregation::kMax;
};

struct BlockState {
  bool has_and = false;
  bool has_or = false;
  bool has_act = false;
  bool has_accu = false;
  SourceLocation and_where{}, or_where{}, act_where{}, accu_where{};
};

using detail::Aliases;
using detail::kFclShapes;
using detail::ShapeSpelling;

class Parser {
 public:
  Parser(std::string_view text, fuzzy::System& system, fuzzy::Diagnostic& error)
      : lexer_(text, error), system_(system), error_(error) {}

  bool parse();

 private:
  // ---- tokens
  bool advance() {
    // Tokens never span lines, so the previous one ends on its own line.
    previous_end_ = {token_.where.line,
                     token_.where.column + static_cast<std::uint32_t>(token_.text.size())};
    token_ = lexer_.next();
    return token_.kind != TokenKind::kError;
  }
  [[nodiscard]] bool at_keyword(const char* keyword) const {
    return token_.kind == TokenKind::kIdentifier && iequals(token_.text, keyword);
  }
  [[nodiscard]] Token peek_next() const {
    Lexer copy = lexer_;
    return copy.next();
  }
  bool fail_expected(const char* what) {
    Echo found;
    fcl_detail::describe(token_, found);
    error_.set(token_.where, "expected %s, found %s", what, found.c_str());
    return false;
  }
  bool expect(TokenKind kind, const char* what) {
    if (token_.kind != kind) return fail_expected(what);
    return advance();
  }
  bool expect_keyword(const char* keyword) {
    if (!at_keyword(keyword)) return fail_expected(keyword);
    return advance();
  }
  /// The current token as one of `table`'s words into `value`, without consuming it; else the
  /// error "expected WHAT (the words)".
  template <class Enum, std::size_t N>
  bool read_word(const std::array<detail::Spelling<Enum>, N>& table, Enum& value,
                 const char* what) {
    const auto* found =
        token_.kind == TokenKind::kIdentifier ? detail::find_spelling(table, token_.text) : nullptr;
    if (found == nullptr) {
      detail::WordList expected;
      expected.append(what);
      expected.append(" (");
      expected.append(detail::word_list(table, Aliases::kList).c_str());
      expected.append(")");
      return fail_expected(expected.c_str());
    }
    value = found->value;
    return true;
  }
  bool read_name(fuzzy::Name& name, const char* what);
  bool read_number(Scalar& value, const char* what);
  bool read_range(fuzzy::Range& range);
  bool end_of_file_in(const char* closer, const char* opener, std::string_view name,
                      SourceLocation opened) {
    error_.set(token_.where, "unexpected end of file: missing %s for %s '%s' (line %" PRIu32 ")",
               closer, opener, echo(name).c_str(), opened.line);
    return false;
  }

  // ---- sections
  bool parse_var(bool inputs);
  bool parse_fuzzify();
  bool parse_defuzzify();
  bool parse_term(std::array<fuzzy::Term, fuzzy::kMaxTermsPerVariable>& terms,
                  std::uint8_t& term_count, const fuzzy::Name& variable);
  bool parse_shape(fuzzy::MembershipFunction& mf, const fuzzy::Name& term);
  bool parse_block_range(fuzzy::Range& range, VariableState& state, const fuzzy::Name& variable);
  bool parse_ruleblock();
  bool parse_rule(std::uint8_t block);
  bool parse_or(fuzzy::Rule& rule, int depth);
  bool parse_and(fuzzy::Rule& rule, int depth);
  bool parse_unary(fuzzy::Rule& rule, int depth);
  bool parse_condition(fuzzy::Rule& rule);
  bool parse_hedge(fuzzy::Hedge& hedge);
  bool parse_conclusions(fuzzy::Rule& rule);
  bool push_token(fuzzy::Rule& rule, const fuzzy::RuleToken& step, SourceLocation at);
  bool derive_range(fuzzy::Range& range,
                    const std::array<fuzzy::Term, fuzzy::kMaxTermsPerVariable>& terms,
                    std::uint8_t term_count, const fuzzy::Name& variable, SourceLocation at);
  bool finish();

  [[nodiscard]] int find_input_term(int variable, std::string_view term) const;
  [[nodiscard]] int find_output_term(int variable, std::string_view term) const;
  bool check_new_variable_name(const fuzzy::Name& name, SourceLocation at);

  Lexer lexer_;
  Token token_{};
  fuzzy::System& system_;
  fuzzy::Diagnostic& error_;
  std::array<VariableState, fuzzy::kMaxInputs> input_state_{};
  std::array<VariableState, fuzzy::kMaxOutputs> output_state_{};
  std::array<BlockState, fuzzy::kMaxRuleBlocks> block_state_{};
  std::uint16_t current_rule_number_ = 0;
  SourceLocation previous_end_{};  // just after the token before token_
  // The first rule that ends with ';' and the first that does not (line 0: none yet): a file
  // ends all its rules with ';' (IEC 61131-7) or none (fuzzylite), so a mix is a forgotten ';'.
  SourceLocation terminated_rule_where_{};
  std::uint16_t terminated_rule_ = 0;
  SourceLocation unterminated_rule_end_{};
  std::uint16_t unterminated_rule_ = 0;
  bool semicolon_missing(SourceLocation end, std::uint16_t rule) {
    error_.set(end,
               "expected ';' at the end of rule %u, as rule %u (line %" PRIu32
               ") has one: end every "
               "rule with ';', or none as fuzzylite writes them",
               static_cast<unsigned>(rule), static_cast<unsigned>(terminated_rule_),
               terminated_rule_where_.line);
    return false;
  }
};

bool Parser::read_name(fuzzy::Name& name, const char* what) {
  if (token_.kind != TokenKind::kIdentifier) return fail_expected(what);
  if (const char* reserved = detail::reserved_as(token_.text)) {
    error_.set(token_.where, "'%s' is %s and cannot be a name (expected %s)",
               echo(token_.text).c_str(), reserved, what);
    return false;
  }
  if (!name.assign(token_.text)) {
    error_.set(token_.where, "name '%s' is too long: names have at most %zu characters",
               echo(token_.text).c_str(), fuzzy::kMaxNameLength);
    return false;
  }
  return advance();
}

bool Parser::read_number(Scalar& value, const char* what) {
  if (token_.kind != TokenKind::kNumber) return fail_expected(what);
  const NumberStatus status = parse_number(token_.text, value);
  if (status != NumberStatus::kOk) {
    set_number_error(error_, token_.where, token_.text, status);
    return false;
  }
  return advance();
}

bool Parser::read_range(fuzzy::Range& range) {
  const SourceLocation at = token_.where;
  if (!advance()) return false;  // RANGE
  if (!expect(TokenKind::kAssign, "':=' after RANGE")) return false;
  if (!expect(TokenKind::kLeftParen, "'(' to open the RANGE")) return false;
  if (!read_number(range.min, "the lower end of the RANGE")) return false;
  if (!expect(TokenKind::kDotDot, "'..' between the ends of the RANGE")) return false;
  if (!read_number(range.max, "the upper end of the RANGE")) return false;
  if (!expect(TokenKind::kRightParen, "')' to close the RANGE")) return false;
  if (!(range.min < range.max)) {
    error_.set(at,
               {fuzzy::shortest_number(static_cast<double>(range.min)),
                fuzzy::shortest_number(static_cast<double>(range.max))},
               "empty RANGE (# .. #): the lower end must be below the upper end");
    return false;
  }
  return true;
}

bool Parser::check_new_variable_name(const fuzzy::Name& name, SourceLocation at) {
  for (std::uint8_t i = 0; i < system_.input_count; ++i) {
    if (system_.inputs[i].name.equals(name.view())) {
      error_.set(at, "duplicate variable '%s' (first declared at line %" PRIu32 ")",
                 name.text.data(), system_.inputs[i].where.line);
      return false;
    }
  }
  for (std::uint8_t i = 0; i < system_.output_count; ++i) {
    if (system_.outputs[i].name.equals(name.view())) {
      error_.set(at, "duplicate variable '%s' (first declared at line %" PRIu32 ")",
                 name.text.data(), system_.outputs[i].where.line);
      return false;
    }
  }
  return true;
}

bool Parser::parse() {
  detail::reset_system(system_);
  if (!advance()) return false;
  if (!at_keyword("FUNCTION_BLOCK")) return fail_expected("FUNCTION_BLOCK");
  const SourceLocation opened = token_.where;
  if (!advance()) return false;
  if (token_.kind == TokenKind::kIdentifier && !at_keyword("VAR_INPUT") &&
      !at_keyword("VAR_OUTPUT") && !at_keyword("FUZZIFY") && !at_keyword("DEFUZZIFY") &&
      !at_keyword("RULEBLOCK") && !at_keyword("END_FUNCTION_BLOCK")) {
    if (!read_name(system_.name, "the function block's name")) return false;
  }
  for (;;) {
    bool ok = true;
    if (at_keyword("VAR_INPUT")) {
      ok = parse_var(true);
    } else if (at_keyword("VAR_OUTPUT")) {
      ok = parse_var(false);
    } else if (at_keyword("FUZZIFY")) {
      ok = parse_fuzzify();
    } else if (at_keyword("DEFUZZIFY")) {
      ok = parse_defuzzify();
    } else if (at_keyword("RULEBLOCK")) {
      ok = parse_ruleblock();
    } else if (at_keyword("END_FUNCTION_BLOCK")) {
      if (!advance()) return false;
      break;
    } else if (token_.kind == TokenKind::kEnd) {
      return end_of_file_in("END_FUNCTION_BLOCK", "FUNCTION_BLOCK", system_.name.view(), opened);
    } else {
      return fail_expected(
          "VAR_INPUT, VAR_OUTPUT, FUZZIFY, DEFUZZIFY, RULEBLOCK or "
          "END_FUNCTION_BLOCK");
    }
    if (!ok) return false;
  }
  if (token_.kind != TokenKind::kEnd) {
    return fail_expected("end of file after END_FUNCTION_BLOCK (one function block per file)");
  }
  return finish();
}

bool Parser::parse_var(bool inputs) {
  const char* closer = "END_VAR";
  const SourceLocation opened = token_.where;
  if (!advance()) return false;
  for (;;) {
    if (at_keyword(closer)) return advance();
    if (token_.kind == TokenKind::kEnd) {
      return end_of_file_in(closer, inputs ? "VAR_INPUT" : "VAR_OUTPUT", "", opened);
    }
    const SourceLocation at = token_.where;
    if (token_.kind != TokenKind::kIdentifier) return fail_expected("a variable name or END_VAR");
    // The next section's keyword: END_VAR is missing (say so, not "bad variable name").
    if (at_keyword("VAR_INPUT") || at_keyword("VAR_OUTPUT") || at_keyword("FUZZIFY") ||
        at_keyword("DEFUZZIFY") || at_keyword("RULEBLOCK") || at_keyword("END_FUNCTION_BLOCK")) {
      return fail_expected(closer);
    }
    const std::size_t count = inputs ? system_.input_count : system_.output_count;
    const std::size_t limit = inputs ? fuzzy::kMaxInputs : fuzzy::kMaxOutputs;
    if (count >= limit) {
      error_.set(at, "too many %s variables: the engine holds at most %zu (%s)",
                 inputs ? "input" : "output", limit,
                 inputs ? detail::kInputsLimit : detail::kOutputsLimit);
      return false;
    }
    fuzzy::Name name;
    if (!read_name(name, "a variable name")) return false;
    if (!check_new_variable_name(name, at)) return false;
    if (!expect(TokenKind::kColon, "':' after the variable name")) return false;
    if (!at_keyword("REAL")) {
      if (token_.kind == TokenKind::kIdentifier) {
        error_.set(token_.where, "unsupported type '%s': fuzzy variables are REAL",
                   echo(token_.text).c_str());
        return false;
      }
      return fail_expected("REAL");
    }
    if (!advance()) return false;
    fuzzy::Range range;
    VariableState state;
    if (at_keyword("RANGE")) {
      state.range_where = token_.where;
      if (!read_range(range)) return false;
      state.has_range = true;
    }
    if (!expect(TokenKind::kSemicolon, "';' after the variable declaration")) return false;
    if (inputs) {
      auto& v = system_.inputs[system_.input_count];
      v.name = name;
      v.range = range;
      v.where = at;
      input_state_[system_.input_count++] = state;
    } else {
      auto& v = system_.outputs[system_.output_count];
      v.name = name;
      v.range = range;
      v.where = at;
      output_state_[system_.output_count++] = state;
    }
  }
}

bool Parser::parse_block_range(fuzzy::Range& range, VariableState& state,
                               const fuzzy::Name& variable) {
  const SourceLocation at = token_.where;
  fuzzy::Range read;
  if (!read_range(read)) return false;
  if (!expect(TokenKind::kSemicolon, "';' after the RANGE")) return false;
  if (state.has_range) {
    if (state.range_in_block) {
      error_.set(at, "second RANGE for '%s' (first at line %" PRIu32 ")", variable.text.data(),
                 state.range_where.line);
      return false;
    }
    if (read.min != range.min || read.max != range.max) {
      error_.set(at, "RANGE of '%s' differs from the one declared at line %" PRIu32 "",
                 variable.text.data(), state.range_where.line);
      return false;
    }
  }
  range = read;
  state.has_range = true;
  state.range_in_block = true;
  state.range_where = at;
  return true;
}

bool Parser::parse_fuzzify() {
  const SourceLocation opened = token_.where;
  if (!advance()) return false;
  const SourceLocation at = token_.where;
  if (token_.kind != TokenKind::kIdentifier) return fail_expected("an input variable name");
  const int index = system_.find_input(token_.text);
  if (index < 0) {
    if (system_.find_output(token_.text) >= 0) {
      error_.set(at, "'%s' is an output variable: use DEFUZZIFY", echo(token_.text).c_str());
    } else {
      error_.set(at, "unknown input variable '%s' (declare it in VAR_INPUT first)",
                 echo(token_.text).c_str());
    }
    return false;
  }
  auto& variable = system_.inputs[static_cast<std::size_t>(index)];
  auto& state = input_state_[static_cast<std::size_t>(index)];
  if (state.has_block) {
    error_.set(at, "second FUZZIFY block for '%s' (first at line %" PRIu32 ")",
               variable.name.text.data(), state.block_where.line);
    return false;
  }
  state.has_block = true;
  state.block_where = at;
  if (!advance()) return false;
  for (;;) {
    if (at_keyword("END_FUZZIFY")) return advance();
    if (at_keyword("TERM")) {
      if (!parse_term(variable.terms, variable.term_count, variable.name)) return false;
    } else if (at_keyword("RANGE")) {
      if (!parse_block_range(variable.range, state, variable.name)) return false;
    } else if (token_.kind == TokenKind::kEnd) {
      return end_of_file_in("END_FUZZIFY", "FUZZIFY", variable.name.view(), opened);
    } else {
      return fail_expected("TERM, RANGE or END_FUZZIFY");
    }
  }
}

bool Parser::parse_term(std::array<fuzzy::Term, fuzzy::kMaxTermsPerVariable>& terms,
                        std::uint8_t& term_count, const fuzzy::Name& variable) {
  if (!advance()) return false;  // TERM
  const SourceLocation at = token_.where;
  fuzzy::Name name;
  if (token_.kind == TokenKind::kIdentifier) {
    for (std::uint8_t i = 0; i < term_count; ++i) {
      if (terms[i].name.equals(token_.text)) {
        error_.set(at, "duplicate term '%s' in '%s' (first at line %" PRIu32 ")",
                   terms[i].name.text.data(), variable.text.data(), terms[i].where.line);
        return false;
      }
    }
  }
  if (!read_name(name, "a term name")) return false;
  if (term_count >= fuzzy::kMaxTermsPerVariable) {
    error_.set(at, "too many terms in '%s': the engine holds at most %zu per variable (%s)",
               variable.text.data(), fuzzy::kMaxTermsPerVariable, detail::kTermsLimit);
    return false;
  }
  if (!expect(TokenKind::kAssign, "':=' after the term name")) return false;
  fuzzy::Term& term = terms[term_count];
  term = fuzzy::Term{};
  term.name = name;
  term.where = at;
  if (!parse_shape(term.mf, name)) return false;
  if (!expect(TokenKind::kSemicolon, "';' after the term")) return false;
  ++term_count;
  return true;
}

bool Parser::parse_shape(fuzzy::MembershipFunction& mf, const fuzzy::Name& term) {
  if (token_.kind == TokenKind::kNumber) {
    mf.kind = fuzzy::MembershipKind::kSingleton;
    return read_number(mf.params[0], "the singleton's value");
  }
  const bool discrete = at_keyword("Discrete");
  if (token_.kind == TokenKind::kLeftParen || discrete) {
    const SourceLocation at = token_.where;
    mf.kind = fuzzy::MembershipKind::kPointList;
    mf.first_point = system_.point_count;
    mf.point_count = 0;
    if (discrete && !advance()) return false;
    while (discrete ? token_.kind == TokenKind::kNumber : token_.kind == TokenKind::kLeftParen) {
      if (system_.point_count >= fuzzy::kMaxPoints) {
        error_.set(token_.where,
                   "too many points: the engine holds at most %zu in the whole system (%s)",
                   fuzzy::kMaxPoints, detail::kPointsLimit);
        return false;
      }
      fuzzy::Point& p = system_.points[system_.point_count];
      if (discrete) {
        if (!read_number(p.x, "the point's x")) return false;
        if (!read_number(p.y, "the point's membership (y)")) return false;
      } else {
        if (!advance()) return false;
        if (!read_number(p.x, "the point's x")) return false;
        if (!expect(TokenKind::kComma, "',' between the point's x and y")) return false;
        if (!read_number(p.y, "the point's membership (y)")) return false;
        if (!expect(TokenKind::kRightParen, "')' to close the point")) return false;
      }
      ++system_.point_count;
      ++mf.point_count;
    }
    if (mf.point_count < 2) {
      error_.set(at, "point list of term '%s' needs at least 2 points", term.text.data());
      return false;
    }
    return true;
  }
  if (token_.kind != TokenKind::kIdentifier) {
    return fail_expected("a membership function (number, point list or shape)");
  }
  const SourceLocation at = token_.where;
  if (at_keyword("Constant")) {
    if (!advance()) return false;
    mf.kind = fuzzy::MembershipKind::kSingleton;
    return read_number(mf.params[0], "the constant's value");
  }
  const ShapeSpelling* shape = nullptr;
  for (const auto& s : kFclShapes) {
    if (iequals(token_.text, s.name)) shape = &s;
  }
  if (shape == nullptr) {
    error_.set(at,
               "unknown membership function '%s' (the engine has trian, trape, gauss, gbell, "
               "sigm, Triangle, Trapezoid, Gaussian, GaussianProduct, Bell, Sigmoid, Discrete, "
               "points and singletons)",
               echo(token_.text).c_str());
    return false;
  }
  if (!advance()) return false;
  mf.kind = shape->kind;
  for (std::uint8_t i = 0; i < shape->arity; ++i) {
    if (token_.kind != TokenKind::kNumber) {
      Echo found;
      fcl_detail::describe(token_, found);
      error_.set(token_.where, "'%s' takes %u parameters (%s), found %s", shape->name,
                 static_cast<unsigned>(shape->arity), shape->parameters, found.c_str());
      return false;
    }
    if (!read_number(mf.params[shape->to_param[i]], "a parameter")) return false;
  }
  if (token_.kind == TokenKind::kNumber) {
    error_.set(token_.where, "too many parameters: '%s' takes %u (%s)", shape->name,
               static_cast<unsigned>(shape->arity), shape->parameters);
    return false;
  }
  return true;
}

bool Parser::parse_defuzzify() {
  const SourceLocation opened = token_.where;
  if (!advance()) return false;
  const SourceLocation at = token_.where;
  if (token_.kind != TokenKind::kIdentifier) return fail_expected("an output variable name");
  const int index = system_.find_output(token_.text);
  if (index < 0) {
    if (system_.find_input(token_.text) >= 0) {
      error_.set(at, "'%s' is an input variable: use FUZZIFY", echo(token_.text).c_str());
    } else {
      error_.set(at, "unknown output variable '%s' (declare it in VAR_OUTPUT first)",
                 echo(token_.text).c_str());
    }
    return false;
  }
  auto& variable = system_.outputs[static_cast<std::size_t>(index)];
  auto& state = output_state_[static_cast<std::size_t>(index)];
  if (state.has_block) {
    error_.set(at, "second DEFUZZIFY block for '%s' (first at line %" PRIu32 ")",
               variable.name.text.data(), state.block_where.line);
    return false;
  }
  state.has_block = true;
  state.block_where = at;
  if (!advance()) return false;
  // A statement may appear once per block; `seen`/`where` track it for the message.
  auto once = [&](bool& seen, SourceLocation& where, const char* what) {
    if (seen) {
      error_.set(token_.where, "second %s for '%s' (first at line %" PRIu32 ")", what,
                 variable.name.text.data(), where.line);
      return false;
    }
    seen = true;
    where = token_.where;
    return advance();
  };
  for (;;) {
    if (at_keyword("END_DEFUZZIFY")) return advance();
    if (at_keyword("TERM")) {
      if (!parse_term(variable.terms, variable.term_count, variable.name)) return false;
    } else if (at_keyword("RANGE")) {
      if (!parse_block_range(variable.range, state, variable.name)) return false;
    } else if (at_keyword("METHOD")) {
      if (!once(state.has_method, state.method_where, "METHOD")) return false;
      if (!expect(TokenKind::kColon, "':' after METHOD")) return false;
      const auto* found = token_.kind == TokenKind::kIdentifier
                              ? detail::find_spelling(detail::kFclMethod, token_.text)
                              : nullptr;
      if (found == nullptr) {
        if (token_.kind != TokenKind::kIdentifier) return fail_expected("a METHOD");
        error_.set(token_.where, "unknown METHOD '%s' (expected %s)", echo(token_.text).c_str(),
                   detail::word_list(detail::kFclMethod, Aliases::kLeaveOut).c_str());
        return false;
      }
      variable.defuzzifier = found->value;
      if (!advance()) return false;
      if (!expect(TokenKind::kSemicolon, "';' after the METHOD")) return false;
    } else if (at_keyword("DEFAULT")) {
      if (!once(state.has_default, state.default_where, "DEFAULT")) return false;
      if (!expect(TokenKind::kAssign, "':=' after DEFAULT")) return false;
      if (at_keyword("NC")) {
        variable.default_policy = fuzzy::DefaultPolicy::kKeepLast;
        if (!advance()) return false;
      } else if (at_keyword("nan")) {
        variable.default_policy = fuzzy::DefaultPolicy::kRangeMidpoint;
        if (!advance()) return false;
      } else {
        variable.default_policy = fuzzy::DefaultPolicy::kValue;
        if (!read_number(variable.default_value, "a DEFAULT value or NC")) return false;
      }
      if (!expect(TokenKind::kSemicolon, "';' after the DEFAULT")) return false;
    } else if (at_keyword("ACCU")) {
      if (!once(state.has_accu, state.accu_where, "ACCU")) return false;
      if (!expect(TokenKind::kColon, "':' after ACCU")) return false;
      if (!read_word(detail::kFclAccu, state.accu, "an ACCU method")) return false;
      if (!advance()) return false;
      if (!expect(TokenKind::kSemicolon, "';' after the ACCU")) return false;
    } else if (at_keyword("RESOLUTION")) {
      if (!once(state.has_resolution, state.resolution_where, "RESOLUTION")) return false;
      if (!expect(TokenKind::kAssign, "':=' after RESOLUTION")) return false;
      const SourceLocation value_at = token_.where;
      Scalar samples = 0;
      if (!read_number(samples, "the number of sample points")) return false;
      if (samples > static_cast<Scalar>(fuzzy::kMaxOutputSamples)) {
        error_.set(value_at, "too many sample points: the engine holds at most %zu (%s)",
                   fuzzy::kMaxOutputSamples, detail::kSamplesLimit);
        return false;
      }
      if (samples < 2 || samples != static_cast<Scalar>(static_cast<std::uint32_t>(samples))) {
        error_.set(value_at, "RESOLUTION must be a whole number of sample points, at least 2");
        return false;
      }
      variable.sample_count = static_cast<std::uint32_t>(samples);
      if (!expect(TokenKind::kSemicolon, "';' after the RESOLUTION")) return false;
    } else if (at_keyword("WEIGHTING")) {
      if (!once(state.has_weighting, state.weighting_where, "WEIGHTING")) return false;
      if (!expect(TokenKind::kAssign, "':=' after WEIGHTING")) return false;
      if (!read_word(detail::kFclWeighting, variable.weighting, "a WEIGHTING")) return false;
      if (!advance()) return false;
      if (!expect(TokenKind::kSemicolon, "';' after the WEIGHTING")) return false;
    } else if (token_.kind == TokenKind::kEnd) {
      return end_of_file_in("END_DEFUZZIFY", "DEFUZZIFY", variable.name.view(), opened);
    } else {
      return fail_expected(
          "TERM, RANGE, METHOD, DEFAULT, ACCU, RESOLUTION, WEIGHTING or END_DEFUZZIFY");
    }
  }
}

bool Parser::parse_ruleblock() {
  const SourceLocation opened = token_.where;
  if (system_.block_count >= fuzzy::kMaxRuleBlocks) {
    error_.set(opened, "too many rule blocks: the engine holds at most %zu (%s)",
               fuzzy::kMaxRuleBlocks, detail::kBlocksLimit);
    return false;
  }
  if (!advance()) return false;
  const std::uint8_t index = system_.block_count++;
  fuzzy::RuleBlock& block = system_.blocks[index];
  BlockState& state = block_state_[index];
  block.where = opened;
  if (token_.kind == TokenKind::kIdentifier && !at_keyword("AND") && !at_keyword("OR") &&
      !at_keyword("ACT") && !at_keyword("ACCU") && !at_keyword("RULE") &&
      !at_keyword("END_RULEBLOCK")) {
    for (std::uint8_t i = 0; i < index; ++i) {
      if (system_.blocks[i].name.equals(token_.text)) {
        error_.set(token_.where, "duplicate RULEBLOCK '%s' (first at line %" PRIu32 ")",
                   system_.blocks[i].name.text.data(), system_.blocks[i].where.line);
        return false;
      }
    }
    if (!read_name(block.name, "the rule block's name")) return false;
  }
  auto once = [&](bool& seen, SourceLocation& where, const char* what) {
    if (seen) {
      error_.set(token_.where, "second %s in RULEBLOCK '%s' (first at line %" PRIu32 ")", what,
                 block.name.text.data(), where.line);
      return false;
    }
    seen = true;
    where = token_.where;
    if (!advance()) return false;
    return expect(TokenKind::kColon, "':'");
  };
  for (;;) {
    if (at_keyword("END_RULEBLOCK")) {
      if (!advance()) return false;
      break;
    }
    if (at_keyword("AND")) {
      if (!once(state.has_and, state.and_where, "AND")) return false;
      if (!read_word(detail::kFclAnd, block.and_operator, "an AND method")) return false;
    } else if (at_keyword("OR")) {
      if (!once(state.has_or, state.or_where, "OR")) return false;
      if (!read_word(detail::kFclOr, block.or_operator, "an OR method")) return false;
    } else if (at_keyword("ACT")) {
      if (!once(state.has_act, state.act_where, "ACT")) return false;
      if (!read_word(detail::kFclAct, block.implication, "an ACT method")) return false;
    } else if (at_keyword("ACCU")) {
      if (!once(state.has_accu, state.accu_where, "ACCU")) return false;
      if (!read_word(detail::kFclAccu, block.aggregation, "an ACCU method")) return false;
    } else if (at_keyword("RULE")) {
      if (!parse_rule(index)) return false;
      continue;
    } else if (token_.kind == TokenKind::kEnd) {
      return end_of_file_in("END_RULEBLOCK", "RULEBLOCK", block.name.view(), opened);
    } else {
      return fail_expected("AND, OR, ACT, ACCU, RULE or END_RULEBLOCK");
    }
    if (!advance()) return false;
    if (!expect(TokenKind::kSemicolon, "';'")) return false;
  }
  // IEC 61131-7: AND and OR come as De Morgan pairs; one given implies the other.
  if (state.has_and && !state.has_or) {
    block.or_operator = block.and_operator == fuzzy::AndOperator::kMin ? fuzzy::OrOperator::kMax
                        : block.and_operator == fuzzy::AndOperator::kProduct
                            ? fuzzy::OrOperator::kProbabilisticOr
                            : fuzzy::OrOperator::kBoundedSum;
  } else if (state.has_or && !state.has_and) {
    block.and_operator = block.or_operator == fuzzy::OrOperator::kMax ? fuzzy::AndOperator::kMin
                         : block.or_operator == fuzzy::OrOperator::kProbabilisticOr
                             ? fuzzy::AndOperator::kProduct
                             : fuzzy::AndOperator::kBoundedDifference;
  }
  return true;
}

bool Parser::push_token(fuzzy::Rule& rule, const fuzzy::RuleToken& step, SourceLocation at) {
  if (step.kind == fuzzy::TokenKind::kTerm) {
    std::size_t terms = 0;
    for (std::uint8_t i = 0; i < rule.token_count; ++i) {
      if (rule.tokens[i].kind == fuzzy::TokenKind::kTerm) ++terms;
    }
    if (terms >= fuzzy::kMaxAntecedentsPerRule) {
      error_.set(at, "too many conditions in rule %u: the engine holds at most %zu (%s)",
                 static_cast<unsigned>(current_rule_number_), fuzzy::kMaxAntecedentsPerRule,
                 detail::kAntecedentsLimit);
      return false;
    }
  }
  if (rule.token_count >= fuzzy::kMaxRuleTokens) {
    error_.set(at,
               "rule %u is too long: the engine holds at most %zu steps (terms, AND/OR, NOT) "
               "per rule (3 x %s)",
               static_cast<unsigned>(current_rule_number_), fuzzy::kMaxRuleTokens,
               detail::kAntecedentsLimit);
    return false;
  }
  rule.tokens[rule.token_count++] = step;
  return true;
}

bool Parser::parse_rule(std::uint8_t block) {
  const SourceLocation at = token_.where;
  if (system_.rule_count >= fuzzy::kMaxRules) {
    error_.set(at, "too many rules: the engine holds at most %zu (%s)", fuzzy::kMaxRules,
               detail::kRulesLimit);
    return false;
  }
  if (!advance()) return false;
  const SourceLocation number_at = token_.where;
  Scalar number = 0;
  if (!read_number(number, "a rule number")) return false;
  if (number < 1 || number > 65535 ||
      number != static_cast<Scalar>(static_cast<std::uint32_t>(number))) {
    error_.set(number_at, "rule number must be a whole number from 1 to 65535");
    return false;
  }
  current_rule_number_ = static_cast<std::uint16_t>(number);
  for (std::uint16_t i = 0; i < system_.rule_count; ++i) {
    if (system_.rules[i].number == current_rule_number_) {
      error_.set(number_at, "duplicate rule number %u (first at line %" PRIu32 ")",
                 static_cast<unsigned>(current_rule_number_), system_.rules[i].where.line);
      return false;
    }
  }
  if (!expect(TokenKind::kColon, "':' after the rule number")) return false;
  if (!expect_keyword("IF")) return false;
  fuzzy::Rule& rule = system_.rules[system_.rule_count];
  rule = fuzzy::Rule{};
  rule.number = current_rule_number_;
  rule.block = block;
  rule.where = at;
  if (!parse_or(rule, 0)) return false;
  if (!at_keyword("THEN")) return fail_expected("AND, OR or THEN");
  if (!advance()) return false;
  if (!parse_conclusions(rule)) return false;
  if (at_keyword("WITH")) {
    if (!advance()) return false;
    const SourceLocation weight_at = token_.where;
    if (!read_number(rule.weight, "the rule weight after WITH")) return false;
    if (!(rule.weight >= 0 && rule.weight <= 1)) {
      error_.set(weight_at, "rule weight must be in [0, 1]");
      return false;
    }
  }
  ++system_.rule_count;
  if (token_.kind == TokenKind::kSemicolon) {
    if (terminated_rule_ == 0) {
      terminated_rule_ = current_rule_number_;
      terminated_rule_where_ = at;
    }
    if (unterminated_rule_ != 0)
      return semicolon_missing(unterminated_rule_end_, unterminated_rule_);
    return advance();
  }
  // fuzzylite writes rules without the closing ';': allowed when no rule in the file has one.
  if (at_keyword("RULE") || at_keyword("END_RULEBLOCK")) {
    if (terminated_rule_ != 0) return semicolon_missing(previous_end_, current_rule_number_);
    if (unterminated_rule_ == 0) {
      unterminated_rule_ = current_rule_number_;
      unterminated_rule_end_ = previous_end_;
    }
    return true;
  }
  return expect(TokenKind::kSemicolon, "';' at the end of the rule");
}

bool Parser::parse_or(fuzzy::Rule& rule, int depth) {
  if (!parse_and(rule, depth)) return false;
  while (at_keyword("OR")) {
    const SourceLocation at = token_.where;
    if (!advance()) return false;
    if (!parse_and(rule, depth)) return false;
    if (!push_token(rule, {fuzzy::TokenKind::kOr, 0, 0, fuzzy::Hedge::kNone}, at)) return false;
  }
  return true;
}

bool Parser::parse_and(fuzzy::Rule& rule, int depth) {
  if (!parse_unary(rule, depth)) return false;
  while (at_keyword("AND")) {
    const SourceLocation at = token_.where;
    if (!advance()) return false;
    if (!parse_unary(rule, depth)) return false;
    if (!push_token(rule, {fuzzy::TokenKind::kAnd, 0, 0, fuzzy::Hedge::kNone}, at)) return false;
  }
  return true;
}

bool Parser::parse_unary(fuzzy::Rule& rule, int depth) {
  if (depth >= kMaxConditionDepth) {
    error_.set(token_.where, "condition nested too deeply (more than %d levels of NOT and '(')",
               kMaxConditionDepth);
    return false;
  }
  if (at_keyword("NOT")) {
    const SourceLocation at = token_.where;
    if (!advance()) return false;
    if (!parse_unary(rule, depth + 1)) return false;
    return push_token(rule, {fuzzy::TokenKind::kNot, 0, 0, fuzzy::Hedge::kNone}, at);
  }
  if (token_.kind == TokenKind::kLeftParen) {
    if (!advance()) return false;
    if (!parse_or(rule, depth + 1)) return false;
    if (token_.kind != TokenKind::kRightParen) return fail_expected("AND, OR or ')'");
    return advance();
  }
  return parse_condition(rule);
}

bool Parser::parse_hedge(fuzzy::Hedge& hedge) {
  // A hedge word is a hedge only when a term name follows it (names cannot be hedges, but a
  // missing term must still read as "expected a term name", not as an unknown hedge).
  auto followed_by_name = [&] {
    const Token next = peek_next();
    return next.kind == TokenKind::kIdentifier && !iequals(next.text, "THEN") &&
           !iequals(next.text, "AND") && !iequals(next.text, "OR") && !iequals(next.text, "WITH");
  };
  auto hedge_word = [&]() -> const detail::Spelling<fuzzy::Hedge>* {
    if (token_.kind != TokenKind::kIdentifier || !followed_by_name()) return nullptr;
    return detail::find_spelling(detail::kFclHedges, token_.text);
  };
  hedge = fuzzy::Hedge::kNone;
  const auto* word = hedge_word();
  if (word == nullptr) return true;
  hedge = word->value;
  if (!advance()) return false;
  // `very very` is the one hedge of two words.
  if (hedge == fuzzy::Hedge::kVery && at_keyword("very") && followed_by_name()) {
    hedge = fuzzy::Hedge::kVeryVery;
    if (!advance()) return false;
  } else if (hedge == fuzzy::Hedge::kVery) {
    return true;
  }
  if (hedge_word() != nullptr) {
    error_.set(token_.where, "hedges cannot be combined (the engine has %s)",
               detail::word_list(detail::kFclHedges, Aliases::kLeaveOut, "", " and ").c_str());
    return false;
  }
  return true;
}

int Parser::find_input_term(int variable, std::string_view term) const {
  const auto& v = system_.inputs[static_cast<std::size_t>(variable)];
  for (std::uint8_t i = 0; i < v.term_count; ++i) {
    if (v.terms[i].name.equals(term)) return i;
  }
  return -1;
}

int Parser::find_output_term(int variable, std::string_view term) const {
  const auto& v = system_.outputs[static_cast<std::size_t>(variable)];
  for (std::uint8_t i = 0; i < v.term_count; ++i) {
    if (v.terms[i].name.equals(term)) return i;
  }
  return -1;
}

bool Parser::parse_condition(fuzzy::Rule& rule) {
  const SourceLocation at = token_.where;
  if (token_.kind != TokenKind::kIdentifier) return fail_expected("an input variable, NOT or '('");
  const int variable = system_.find_input(token_.text);
  if (variable < 0) {
    if (system_.find_output(token_.text) >= 0) {
      error_.set(at, "'%s' is an output variable: conditions test inputs",
                 echo(token_.text).c_str());
    } else {
      error_.set(at, "unknown input variable '%s'", echo(token_.text).c_str());
    }
    return false;
  }
  if (!advance()) return false;
  if (!expect_keyword("IS")) return false;
  bool negated = false;
  if (at_keyword("NOT") && peek_next().kind == TokenKind::kIdentifier) {
    negated = true;
    if (!advance()) return false;
  }
  fuzzy::Hedge hedge = fuzzy::Hedge::kNone;
  if (!parse_hedge(hedge)) return false;
  if (token_.kind != TokenKind::kIdentifier) return fail_expected("a term name");
  const int term = find_input_term(variable, token_.text);
  const auto& input = system_.inputs[static_cast<std::size_t>(variable)];
  if (term < 0) {
    error_.set(token_.where, "unknown term '%s' of input '%s'", echo(token_.text).c_str(),
               input.name.text.data());
    return false;
  }
  const SourceLocation term_at = token_.where;
  if (!advance()) return false;
  if (!push_token(rule,
                  {fuzzy::TokenKind::kTerm, static_cast<std::uint8_t>(variable),
                   static_cast<std::uint8_t>(term), hedge},
                  at)) {
    return false;
  }
  if (negated) {
    return push_token(rule, {fuzzy::TokenKind::kNot, 0, 0, fuzzy::Hedge::kNone}, term_at);
  }
  return true;
}

bool Parser::parse_conclusions(fuzzy::Rule& rule) {
  for (;;) {
    const SourceLocation at = token_.where;
    if (token_.kind != TokenKind::kIdentifier) return fail_expected("an output variable");
    const int variable = system_.find_output(token_.text);
    if (variable < 0) {
      if (system_.find_input(token_.text) >= 0) {
        error_.set(at, "'%s' is an input variable: THEN assigns outputs",
                   echo(token_.text).c_str());
      } else {
        error_.set(at, "unknown output variable '%s'", echo(token_.text).c_str());
      }
      return false;
    }
    for (std::uint8_t i = 0; i < rule.consequent_count; ++i) {
      if (rule.consequents[i].variable == variable) {
        error_.set(at, "output '%s' is concluded twice in rule %u",
                   system_.outputs[static_cast<std::size_t>(variable)].name.text.data(),
                   static_cast<unsigned>(rule.number));
        return false;
      }
    }
    if (rule.consequent_count >= fuzzy::kMaxOutputs) {  // unreachable while outputs are unique
      error_.set(at, "too many conclusions in rule %u: the engine holds at most %zu (%s)",
                 static_cast<unsigned>(rule.number), fuzzy::kMaxOutputs, detail::kOutputsLimit);
      return false;
    }
    if (!advance()) return false;
    if (!expect_keyword("IS")) return false;
    fuzzy::Consequent& c = rule.consequents[rule.consequent_count];
    c = fuzzy::Consequent{};
    c.variable = static_cast<std::uint8_t>(variable);
    if (at_keyword("NOT") && peek_next().kind == TokenKind::kIdentifier) {
      c.negated = true;
      if (!advance()) return false;
    }
    if (!parse_hedge(c.hedge)) return false;
    if (token_.kind != TokenKind::kIdentifier) return fail_expected("a term name");
    const int term = find_output_term(variable, token_.text);
    if (term < 0) {
      error_.set(token_.where, "unknown term '%s' of output '%s'", echo(token_.text).c_str(),
                 system_.outputs[static_cast<std::size_t>(variable)].name.text.data());
      return false;
    }
    c.term = static_cast<std::uint8_t>(term);
    ++rule.consequent_count;
    if (!advance()) return false;
    // IEC separates conclusions with ','; fuzzylite writes 'and'.
    if (token_.kind == TokenKind::kComma || at_keyword("AND")) {
      if (!advance()) return false;
      continue;
    }
    return true;
  }
}

// No RANGE (IEC 61131-7 makes it optional; jFuzzyLogic's examples omit it): the universe is the
// hull of the terms' supports, which is exact for point lists, triangles, trapezoids and
// singletons. Shapes with unbounded support would need a guessed cut-off, so they need a RANGE.
bool Parser::derive_range(fuzzy::Range& range,
                          const std::array<fuzzy::Term, fuzzy::kMaxTermsPerVariable>& terms,
                          std::uint8_t term_count, const fuzzy::Name& variable, SourceLocation at) {
  bool first = true;
  for (std::uint8_t t = 0; t < term_count; ++t) {
    const fuzzy::MembershipFunction& mf = terms[t].mf;
    Scalar lo = 0;
    Scalar hi = 0;
    switch (mf.kind) {
      case fuzzy::MembershipKind::kTriangle:
        lo = mf.params[0];
        hi = mf.params[2];
        break;
      case fuzzy::MembershipKind::kTrapezoid:
        lo = mf.params[0];
        hi = mf.params[3];
        break;
      case fuzzy::MembershipKind::kSingleton:
        lo = hi = mf.params[0];
        break;
      case fuzzy::MembershipKind::kPointList:
        lo = system_.points[mf.first_point].x;
        hi = system_.points[mf.first_point + mf.point_count - 1u].x;
        break;
      default:
        error_.set(at,
                   "'%s' has no RANGE, and term '%s' has no finite support to take it from "
                   "(give RANGE := (min .. max))",
                   variable.text.data(), terms[t].name.text.data());
        return false;
    }
    if (first || lo < range.min) range.min = lo;
    if (first || hi > range.max) range.max = hi;
    first = false;
  }
  if (!(range.min < range.max)) {
    error_.set(at, "'%s' has no RANGE, and its terms span no interval (give RANGE := (min .. max))",
               variable.text.data());
    return false;
  }
  return true;
}

bool Parser::finish() {
  for (std::uint8_t i = 0; i < system_.input_count; ++i) {
    const auto& v = system_.inputs[i];
    if (!input_state_[i].has_block) {
      error_.set(v.where, "input '%s' has no FUZZIFY block", v.name.text.data());
      return false;
    }
    if (v.term_count == 0) {
      error_.set(input_state_[i].block_where, "FUZZIFY '%s' defines no TERM", v.name.text.data());
      return false;
    }
    if (!input_state_[i].has_range &&
        !derive_range(system_.inputs[i].range, v.terms, v.term_count, v.name, v.where)) {
      return false;
    }
  }
  for (std::uint8_t i = 0; i < system_.output_count; ++i) {
    const auto& v = system_.outputs[i];
    if (!output_state_[i].has_block) {
      error_.set(v.where, "output '%s' has no DEFUZZIFY block", v.name.text.data());
      return false;
    }
    if (v.term_count == 0) {
      error_.set(output_state_[i].block_where, "DEFUZZIFY '%s' defines no TERM",
                 v.name.text.data());
      return false;
    }
    if (!output_state_[i].has_range &&
        !derive_range(system_.outputs[i].range, v.terms, v.term_count, v.name, v.where)) {
      return false;
    }
  }
  if (system_.input_count == 0) {
    error_.set(token_.where, "no input variable (VAR_INPUT) in the function block");
    return false;
  }
  if (system_.output_count == 0) {
    error_.set(token_.where, "no output variable (VAR_OUTPUT) in the function block");
    return false;
  }
  if (system_.block_count == 0) {
    error_.set(token_.where, "no RULEBLOCK in the function block");
    return false;
  }
  // ACCU given in DEFUZZIFY (fuzzylite) applies to the blocks that conclude that output.
  for (std::uint8_t b = 0; b < system_.block_count; ++b) {
    fuzzy::RuleBlock& block = system_.blocks[b];
    BlockState& state = block_state_[b];
    for (std::uint16_t r = 0; r < system_.rule_count; ++r) {
      const fuzzy::Rule& rule = system_.rules[r];
      if (rule.block != b) continue;
      for (std::uint8_t c = 0; c < rule.consequent_count; ++c) {
        const VariableState& out = output_state_[rule.consequents[c].variable];
        if (!out.has_accu) continue;
        if (!state.has_accu) {
          block.aggregation = out.accu;
          state.has_accu = true;
          state.accu_where = out.accu_where;
        } else if (block.aggregation != out.accu) {
          error_.set(out.accu_where,
                     "ACCU %s of '%s' disagrees with ACCU %s of RULEBLOCK '%s' (line %" PRIu32 ")",
                     detail::written_spelling(detail::kFclAccu, out.accu).data(),
                     system_.outputs[rule.consequents[c].variable].name.text.data(),
                     detail::written_spelling(detail::kFclAccu, block.aggregation).data(),
                     block.name.text.data(), state.accu_where.line);
          return false;
        }
      }
    }
  }
  return fuzzy::validate(system_, error_);
}

}  // namespace

bool load_fcl(std::string_view text, fuzzy::System& out, fuzzy::Diagnostic& error) {
  if (!text_size_fits(text, error)) return false;
  Parser parser(without_bom(text), out, error);
  return parser.parse();
}

}  // namespace stiffis::ruleformat
