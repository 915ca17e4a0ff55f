#include "reserved_words.h"

#include <stiffis/ruleformat/text.h>

#include <array>

#include "fcl_spelling.h"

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
  // Besides the engine's hedges, fuzzylite's other two, which its importer would read as hedges.
  static constexpr std::array<std::string_view, 2> kOtherHedges{{"seldom", "any"}};
  for (const std::string_view k : kKeywords) {
    if (iequals(name, k)) return "an FCL keyword";
  }
  if (find_spelling(kFclHedges, name) != nullptr) return "a hedge";
  for (const std::string_view h : kOtherHedges) {
    if (iequals(name, h)) return "a hedge";
  }
  return nullptr;
}

}  // namespace stiffis::ruleformat::detail
