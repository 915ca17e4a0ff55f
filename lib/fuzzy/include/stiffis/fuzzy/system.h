#pragma once
// The read-only description of a fuzzy inference system (the "Model" of the Model/Data split):
// variables, terms, rule blocks and rules, all in fixed-size arrays. Filled once by a loader
// (ruleformat/fcl.h, ruleformat/fis.h) or a test, checked by validate(), then shared read-only by
// any number of Workspaces and threads.
//
// Memory: every array is sized by capacity.h; sizeof(System) is a compile-time constant and no
// member allocates. Loaders fill a caller-owned System (large: keep it static or on the heap of
// the host program, not on a small stack). Thread-safety: nothing here has state; a System that
// no one writes may be read from any number of threads. Cost: find_input / find_output compare
// names, O(variables x kMaxNameLength); validate() is O(size of the System).

#include <stiffis/fuzzy/capacity.h>
#include <stiffis/fuzzy/diagnostic.h>

#include <array>
#include <cstdint>
#include <string_view>

namespace stiffis::fuzzy {

/// A bounded identifier, compared case-insensitively (FCL keywords and names are).
struct Name {
  std::array<char, kMaxNameLength + 1> text{};  ///< NUL-terminated
  std::uint8_t length = 0;                      ///< characters in `text`

  [[nodiscard]] std::string_view view() const { return {text.data(), length}; }
  /// Store `s`; false (and unchanged) if it is longer than kMaxNameLength.
  bool assign(std::string_view s);
  /// Case-insensitive ASCII equality.
  [[nodiscard]] bool equals(std::string_view s) const;
};

/// Membership function shapes. Parameter meaning per kind (params[0..3]):
enum class MembershipKind : std::uint8_t {
  kTriangle,   ///< a, b, c: feet a and c, peak b (a <= b <= c)
  kTrapezoid,  ///< a, b, c, d: feet a and d, shoulders b and c
  kGaussian,   ///< mean, sigma
  kGaussian2,  ///< mean1, sigma1, mean2, sigma2 (left flank, right flank; 1 between the means)
  kBell,       ///< width a, slope b, centre c: 1 / (1 + |(x - c) / a|^(2b))
  kSigmoid,    ///< slope a, inflection c: 1 / (1 + exp(-a (x - c)))
  kSingleton,  ///< value: 1 at x == value, 0 elsewhere (weighted-average outputs)
  kPointList,  ///< piecewise linear through System::points[first_point .. first_point+point_count)
};

struct MembershipFunction {
  MembershipKind kind = MembershipKind::kTriangle;  ///< shape
  std::array<Scalar, 4> params{};                   ///< shape parameters, see MembershipKind
  std::uint16_t first_point = 0;                    ///< kPointList: index into System::points
  std::uint16_t point_count = 0;                    ///< kPointList: vertices (>= 2, x ascending)
};

struct Point {
  Scalar x = 0;  ///< abscissa, in the variable's unit
  Scalar y = 0;  ///< membership in [0, 1]
};

struct Term {
  Name name;               ///< e.g. "low"
  MembershipFunction mf;   ///< shape
  SourceLocation where{};  ///< where the term was declared
};

/// Largest magnitude of a range end or a term's location (vertex, mean, centre, inflection,
/// singleton, point x), in the variable's unit. Within it every width, sample and moment stays
/// finite: the exact centroid integrates x^2 (linear pieces give x^3 terms), and 1e12 cubed is
/// 1e36, below even float's 3.4e38. No quantity the rules take (N/mm, um, a damping ratio) comes
/// near it.
inline constexpr double kMaxMagnitude = 1e12;

struct Range {
  Scalar min = 0;  ///< lower end of the universe
  Scalar max = 1;  ///< upper end of the universe (> min)
};

struct InputVariable {
  Name name;                                       ///< e.g. "stiffness"
  Range range;                                     ///< universe; inputs outside are clamped
  std::array<Term, kMaxTermsPerVariable> terms{};  ///< terms[0 .. term_count)
  std::uint8_t term_count = 0;                     ///< terms in use
  SourceLocation where{};                          ///< declaration
};

enum class Defuzzifier : std::uint8_t {
  kCentroid,       ///< centroid over `sample_count` evenly spaced points incl. both ends
  kCentroidExact,  ///< centroid by analytic integration of the aggregated set
  /// First sample where the cumulative (point or trapezoid) area reaches half (MATLAB's
  /// defuzz); SampleWeighting::kMidpoint: fuzzylite's two-sided sweep.
  kBisector,
  /// Mean of every sample of greatest membership (MATLAB); kMidpoint: fuzzylite's first plateau.
  kMeanOfMaximum,
  /// Smallest x among those samples (IEC 61131-7 LM; MATLAB's som takes the smallest |x|,
  /// the same on a range with min >= 0).
  kSmallestOfMaximum,
  kLargestOfMaximum,  ///< largest x among them (IEC RM; MATLAB's lom: largest |x|, see above)
  /// sum(w_r z_r) / sum(w_r) over the rules' singleton conclusions, w_r the firing strength:
  /// per rule, as MATLAB's Sugeno wtaver and fuzzylite's WeightedAverage (FCL COGS).
  kWeightedAverage,
};

/// How sampled centroid/bisector weigh the samples.
enum class SampleWeighting : std::uint8_t {
  kPoint,      ///< sum(x_i mu_i) / sum(mu_i): MATLAB evalfis / fis.c (default)
  kTrapezoid,  ///< trapezoid-rule integrals, as Octave's fuzzy-logic-toolkit 0.4
  /// fuzzylite 6.0's integral defuzzifiers: `sample_count` cells of width (max - min) / N, each
  /// sampled at its midpoint (fuzzylite's resolution; it defaults to 100); its bisector sweep
  /// and first-plateau mean of maximum. With fuzzylite's macheps set to 0 the results agree.
  kMidpoint,
};

/// What an output reads when no rule fires.
enum class DefaultPolicy : std::uint8_t {
  kRangeMidpoint,  ///< (min + max) / 2, MATLAB's behaviour when the file gives no default
  kValue,          ///< OutputVariable::default_value (FCL `DEFAULT := v`)
  kKeepLast,       ///< the previous evaluation's value (FCL `DEFAULT := NC`)
};

struct OutputVariable {
  Name name;                                            ///< e.g. "stability"
  Range range;                                          ///< universe
  std::array<Term, kMaxTermsPerVariable> terms{};       ///< terms[0 .. term_count)
  std::uint8_t term_count = 0;                          ///< terms in use
  Defuzzifier defuzzifier = Defuzzifier::kCentroid;     ///< method
  SampleWeighting weighting = SampleWeighting::kPoint;  ///< for sampled methods
  /// Sampled methods: points (kMidpoint: cells), 2 .. kMaxOutputSamples.
  std::uint32_t sample_count = 101;
  DefaultPolicy default_policy = DefaultPolicy::kRangeMidpoint;  ///< when no rule fires
  Scalar default_value = 0;                                      ///< for DefaultPolicy::kValue
  SourceLocation where{};                                        ///< declaration
};

/// T-norm of AND.
enum class AndOperator : std::uint8_t {
  kMin,                ///< min(a, b)
  kProduct,            ///< a b
  kBoundedDifference,  ///< max(0, a + b - 1)
};
/// S-norm of OR.
enum class OrOperator : std::uint8_t {
  kMax,              ///< max(a, b)
  kProbabilisticOr,  ///< a + b - a b
  kBoundedSum,       ///< min(1, a + b)
};
/// ACT: how a rule's strength shapes its consequent term.
enum class Implication : std::uint8_t {
  kMin,      ///< clip the term at the strength
  kProduct,  ///< scale the term by the strength
};
/// ACCU. kNormalizedSum is IEC 61131-7 NSUM, the sum divided by max(1, its supremum): that
/// constant cancels in every defuzzifier, so the engine accumulates the plain sum.
enum class Aggregation : std::uint8_t { kMax, kBoundedSum, kNormalizedSum, kProbabilisticOr };

struct RuleBlock {
  Name name;                                     ///< FCL RULEBLOCK name (may be empty)
  AndOperator and_operator = AndOperator::kMin;  ///< AND
  OrOperator or_operator = OrOperator::kMax;     ///< OR
  Implication implication = Implication::kMin;   ///< ACT
  Aggregation aggregation = Aggregation::kMax;   ///< ACCU
  SourceLocation where{};                        ///< declaration
};

/// Hedge on a term reference: membership raised to a power (Octave's .fis fractional codes). In a
/// conclusion it shapes the output term (MATLAB/Octave), not the firing strength (fuzzylite).
enum class Hedge : std::uint8_t {
  kNone,       ///< mu
  kSomewhat,   ///< mu^0.5  (.fis x.05)
  kVery,       ///< mu^2    (.fis x.20)
  kExtremely,  ///< mu^3    (.fis x.30)
  kVeryVery,   ///< mu^4    (.fis x.40)
};

/// One step of a rule's antecedent in reverse Polish notation.
enum class TokenKind : std::uint8_t {
  kTerm,  ///< push mu(input, term) with hedge
  kAnd,   ///< pop two, push AND
  kOr,    ///< pop two, push OR
  kNot,   ///< pop one, push 1 - x
};

struct RuleToken {
  TokenKind kind = TokenKind::kTerm;  ///< operation
  std::uint8_t variable = 0;          ///< kTerm: input index
  std::uint8_t term = 0;              ///< kTerm: term index within that input
  Hedge hedge = Hedge::kNone;         ///< kTerm: hedge
};

struct Consequent {
  std::uint8_t variable = 0;   ///< output index
  std::uint8_t term = 0;       ///< term index within that output
  bool negated = false;        ///< `IS NOT term`: 1 - mu
  Hedge hedge = Hedge::kNone;  ///< hedge on the consequent term
};

struct Rule {
  std::array<RuleToken, kMaxRuleTokens> tokens{};  ///< antecedent in RPN, tokens[0 .. token_count)
  std::uint8_t token_count = 0;                    ///< tokens in use (>= 1)
  std::array<Consequent, kMaxOutputs> consequents{};  ///< consequents[0 .. consequent_count)
  std::uint8_t consequent_count = 0;                  ///< >= 1
  std::uint8_t block = 0;                             ///< index into System::blocks
  Scalar weight = 1;                                  ///< WITH w, in [0, 1]
  std::uint16_t number = 0;                           ///< FCL `RULE n`, 0 when unnumbered
  SourceLocation where{};                             ///< position of the rule
};

struct System {
  Name name;                                          ///< FUNCTION_BLOCK / [System] Name
  std::array<InputVariable, kMaxInputs> inputs{};     ///< inputs[0 .. input_count)
  std::uint8_t input_count = 0;                       ///< inputs in use
  std::array<OutputVariable, kMaxOutputs> outputs{};  ///< outputs[0 .. output_count)
  std::uint8_t output_count = 0;                      ///< outputs in use
  std::array<RuleBlock, kMaxRuleBlocks> blocks{};     ///< blocks[0 .. block_count)
  std::uint8_t block_count = 0;                       ///< rule blocks in use (>= 1)
  std::array<Rule, kMaxRules> rules{};                ///< rules[0 .. rule_count), file order
  std::uint16_t rule_count = 0;                       ///< rules in use
  std::array<Point, kMaxPoints> points{};             ///< vertex pool of kPointList terms
  std::uint16_t point_count = 0;                      ///< vertices in use

  /// Index of the input / output named `n` (case-insensitive), or -1.
  [[nodiscard]] int find_input(std::string_view n) const;
  [[nodiscard]] int find_output(std::string_view n) const;
};

/// Semantic check of a filled System (ranges and locations within kMaxMagnitude, parameters,
/// indices, sample counts, RPN well formed, all blocks agree on each output's aggregation). On
/// failure fills `error` with the location of the offending construct and returns false. Loaders
/// call it last. No heap.
[[nodiscard]] bool validate(const System& system, Diagnostic& error);

}  // namespace stiffis::fuzzy
