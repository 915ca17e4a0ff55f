#pragma once
// The names of the engine's capacity macros, for "too many X: the engine holds at most N (NAME)"
// messages. Internal to ruleformat.

namespace stiffis::ruleformat::detail {

inline constexpr const char* kInputsLimit = "STIFFIS_FUZZY_MAX_INPUTS";
inline constexpr const char* kOutputsLimit = "STIFFIS_FUZZY_MAX_OUTPUTS";
inline constexpr const char* kTermsLimit = "STIFFIS_FUZZY_MAX_TERMS";
inline constexpr const char* kRulesLimit = "STIFFIS_FUZZY_MAX_RULES";
inline constexpr const char* kAntecedentsLimit = "STIFFIS_FUZZY_MAX_ANTECEDENTS";
inline constexpr const char* kBlocksLimit = "STIFFIS_FUZZY_MAX_RULE_BLOCKS";
inline constexpr const char* kPointsLimit = "STIFFIS_FUZZY_MAX_POINTS";
inline constexpr const char* kSamplesLimit = "STIFFIS_FUZZY_MAX_SAMPLES";

}  // namespace stiffis::ruleformat::detail
