#include "reserved_words.h"

#include <array>

#include <stiffis/ruleformat/text.h>

namespace stiffis::ruleformat::detail {

const char* reserved_as(std::string_view name) {
  // Every word fcl_reader.cpp tests with at_keyword() where a name could also stand.
  static constexpr std::array<std::string_view, 28> kKeywords{{
      "FUNCTION_BLOCK",
      "END_FUNCTION_BLOCK",
      "VAR_INPUT",
      "VAR_OUTPUT",
      "END_VAR",
      "FUZZIFY",
      "END_FUZZIFY",
      "DEFUZZIFY",
      "END_DEFUZZIFY",
      "RULEBLOCK",
      "END_RULEBLOCK",
      "TERM",
      "RANGE",
      "METHOD",
      "DEFAULT",
      "ACCU",
      "ACT",
      "RESOLUTION",
      "WEIGHTING",
      "REAL",
      "RULE",
      "IF",
      "THEN",
      "IS",
      "AND",
      "OR",
      "NOT",
      "WITH",
  }};
  // The engine's hedges, and fuzzylite's other two, which its importer would read as hedges.
  static constexpr std::array<std::string_view, 5> kHedges{
      {"very", "somewhat", "extremely", "seldom", "any"}};
  for (const std::string_view k : kKeywords) {
    if (iequals(name, k)) return "an FCL keyword";
  }
  for (const std::string_view h : kHedges) {
    if (iequals(name, h)) return "a hedge";
  }
  return nullptr;
}

}  // namespace stiffis::ruleformat::detail
