#pragma once
// Compile-time capacities of a loaded fuzzy system. Every array in System and Workspace is sized
// by these; a rule file that needs more is refused at load time with a diagnostic naming the
// limit (never truncated). Override with -DSTIFFIS_FUZZY_<NAME>=N for a bigger or smaller build.
//
// The defaults are chosen so that sizeof(System) + sizeof(Workspace) stays under 16 KiB with
// double (the measured sizes are in docs/performance.md), while the shipped ur5e_stability
// system (3 inputs x 3 terms, 27 rules of 3 antecedents, one output of 3 terms, 101 samples =
// 303 cached Scalars) uses under half of each limit but inputs. A complete 4-input x 3-term
// grid needs 81 rules: build with STIFFIS_FUZZY_MAX_RULES=81+. Every cost bound in engine.h is
// in terms of these constants.

#include <cstddef>

#include <stiffis/scalar/scalar.h>

namespace stiffis::fuzzy {

using Scalar = stiffis::Scalar;  ///< arithmetic type of the engine: the core's (scalar.h)

#ifndef STIFFIS_FUZZY_MAX_INPUTS
#define STIFFIS_FUZZY_MAX_INPUTS 4
#endif
#ifndef STIFFIS_FUZZY_MAX_OUTPUTS
#define STIFFIS_FUZZY_MAX_OUTPUTS 2
#endif
#ifndef STIFFIS_FUZZY_MAX_TERMS
#define STIFFIS_FUZZY_MAX_TERMS 7
#endif
#ifndef STIFFIS_FUZZY_MAX_RULES
#define STIFFIS_FUZZY_MAX_RULES 64
#endif
#ifndef STIFFIS_FUZZY_MAX_ANTECEDENTS
#define STIFFIS_FUZZY_MAX_ANTECEDENTS 4
#endif
#ifndef STIFFIS_FUZZY_MAX_RULE_BLOCKS
#define STIFFIS_FUZZY_MAX_RULE_BLOCKS 2
#endif
#ifndef STIFFIS_FUZZY_MAX_POINTS
#define STIFFIS_FUZZY_MAX_POINTS 32
#endif
#ifndef STIFFIS_FUZZY_MAX_SAMPLES
#define STIFFIS_FUZZY_MAX_SAMPLES 10001
#endif

inline constexpr std::size_t kMaxInputs = STIFFIS_FUZZY_MAX_INPUTS;    ///< input variables
inline constexpr std::size_t kMaxOutputs = STIFFIS_FUZZY_MAX_OUTPUTS;  ///< output variables
inline constexpr std::size_t kMaxTermsPerVariable =
    STIFFIS_FUZZY_MAX_TERMS;                                       ///< terms per variable
inline constexpr std::size_t kMaxRules = STIFFIS_FUZZY_MAX_RULES;  ///< rules in all blocks
inline constexpr std::size_t kMaxAntecedentsPerRule =
    STIFFIS_FUZZY_MAX_ANTECEDENTS;  ///< `x IS t` per rule
/// RPN tokens per rule: every antecedent, every connective between them, and a NOT on each.
inline constexpr std::size_t kMaxRuleTokens = 3 * kMaxAntecedentsPerRule;
inline constexpr std::size_t kMaxRuleBlocks = STIFFIS_FUZZY_MAX_RULE_BLOCKS;  ///< FCL RULEBLOCKs
inline constexpr std::size_t kMaxPoints =
    STIFFIS_FUZZY_MAX_POINTS;  ///< point-list vertices, whole system
inline constexpr std::size_t kMaxOutputSamples =
    STIFFIS_FUZZY_MAX_SAMPLES;  ///< centroid sample points
#ifndef STIFFIS_FUZZY_SAMPLE_CACHE
#define STIFFIS_FUZZY_SAMPLE_CACHE 512
#endif
/// Scalars of Workspace::term_samples: output-term samples precomputed by reset() (an output
/// whose terms x padded N do not fit is sampled on the fly, same result, slower).
inline constexpr std::size_t kSampleCacheScalars = STIFFIS_FUZZY_SAMPLE_CACHE;
/// Samples per vector block of the sampled defuzzifiers (cache rows are padded to a multiple).
inline constexpr std::size_t kSampleBlock = 16;
inline constexpr std::size_t kMaxNameLength = 23;  ///< characters in a variable, term or block name

}  // namespace stiffis::fuzzy
