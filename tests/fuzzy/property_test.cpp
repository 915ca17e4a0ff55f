// Property tests over random valid systems and random inputs: validate() accepts what the
// generator builds, every output is finite and inside its range, evaluation is deterministic
// (two workspaces agree bit for bit), the reset() fast paths agree with the on-the-fly path,
// and nothing allocates.

#include <gtest/gtest.h>
#include <stiffis/fuzzy/engine.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "allocation_counter.h"
#include "fuzzy/src/workspace_access.h"
#include "test_systems.h"

namespace stiffis::fuzzy {
namespace {

using test::Builder;

class Generator {
 public:
  /// With `extreme`, every range is one of the extremes validate() accepts (kMaxMagnitude at
  /// either end, widths from 2e12 down to 1e-300) instead of a moderate one.
  explicit Generator(std::uint64_t seed, bool extreme = false) : rng_(seed), extreme_(extreme) {}

  // Where term() places terms: the range itself, or (extreme) its middle 40 %, so that no term
  // location (which reaches 0.6 widths past it) leaves the range, nor kMaxMagnitude.
  Range term_range(Range r) const {
    if (!extreme_) return r;
    const Scalar w = r.max - r.min;
    return {r.min + Scalar(0.3) * w, r.max - Scalar(0.3) * w};
  }

  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng_);
  }
  int pick(int n) { return static_cast<int>(rng_() % static_cast<std::uint64_t>(n)); }

  void term(Builder& b, bool is_output, int var, Range r, int index, bool singleton) {
    const double w = r.max - r.min;
    const double c = uniform(r.min, r.max);
    char name[16];
    std::snprintf(name, sizeof name, "t%d", index);
    if (singleton) {
      b.term(is_output, var, name, MembershipKind::kSingleton, {c});
      return;
    }
    switch (pick(is_output ? 5 : 7)) {
      case 0: {
        const double a = c - uniform(0, 0.6 * w), d = c + uniform(0.01, 0.6 * w);
        b.term(is_output, var, name, MembershipKind::kTriangle, {a, c, pick(4) == 0 ? c : d});
        break;
      }
      case 1: {
        const double a = c - uniform(0.01, 0.5 * w), s = uniform(0, 0.3 * w);
        b.term(is_output, var, name, MembershipKind::kTrapezoid,
               {a, c, c + s, c + s + uniform(0, 0.4 * w)});
        break;
      }
      case 2:
        b.term(is_output, var, name, MembershipKind::kGaussian, {c, uniform(0.02, 0.4) * w});
        break;
      case 3: {
        const double c2 = c + uniform(-0.1, 0.3) * w;
        b.term(is_output, var, name, MembershipKind::kGaussian2,
               {c, uniform(0.02, 0.3) * w, c2, uniform(0.02, 0.3) * w});
        break;
      }
      case 4: {
        const double x0 = r.min + uniform(-0.1, 0.3) * w;
        const double x1 = x0 + uniform(0.05, 0.4) * w;
        const double x2 = x1 + uniform(0.05, 0.4) * w;
        b.points(is_output, var, name, {{x0, uniform(0, 1)}, {x1, 1}, {x2, uniform(0, 1)}});
        break;
      }
      case 5:
        b.term(is_output, var, name, MembershipKind::kBell,
               {uniform(0.05, 0.4) * w, uniform(0.5, 4), c});
        break;
      default:
        b.term(is_output, var, name, MembershipKind::kSigmoid,
               {(pick(2) == 0 ? 1 : -1) * uniform(2, 30) / w, c});
        break;
    }
  }

  // One of the extreme ranges validate() accepts, drawn after the moderate one so that the
  // moderate systems stay those the seed always gave.
  std::pair<double, double> extreme_range(double lo, double hi) {
    if (!extreme_) return {lo, hi};
    static constexpr std::pair<double, double> kExtremes[] = {
        {-kMaxMagnitude, kMaxMagnitude},
        {kMaxMagnitude - 1, kMaxMagnitude},
        {-kMaxMagnitude, -kMaxMagnitude + 1e3},
        {0, 1e-300},
        {5, 5 + 1e-9},
        {-1e-12, 0}};
    return kExtremes[static_cast<std::size_t>(pick(static_cast<int>(std::size(kExtremes))))];
  }

  System system() {
    Builder b;
    const int inputs = 1 + pick(static_cast<int>(kMaxInputs));
    for (int i = 0; i < inputs; ++i) {
      char name[16];
      std::snprintf(name, sizeof name, "in%d", i);
      const double moderate_lo = uniform(-100, 100);
      const auto [lo, hi] = extreme_range(moderate_lo, moderate_lo + uniform(0.1, 200));
      const int v = b.input(name, lo, hi);
      const int terms = 1 + pick(5);
      for (int t = 0; t < terms; ++t)
        term(b, false, v, term_range(b.get().inputs[static_cast<std::size_t>(v)].range), t, false);
    }
    const int outputs = 1 + pick(static_cast<int>(kMaxOutputs));
    for (int o = 0; o < outputs; ++o) {
      char name[16];
      std::snprintf(name, sizeof name, "out%d", o);
      const double moderate_lo = uniform(-50, 50);
      const auto method = static_cast<Defuzzifier>(pick(7));
      const auto weighting = static_cast<SampleWeighting>(pick(3));
      const std::uint32_t samples = pick(3) == 0 ? 101u : static_cast<std::uint32_t>(2 + pick(400));
      const auto [lo, hi] = extreme_range(moderate_lo, moderate_lo + uniform(0.1, 100));
      const int v = b.output(name, lo, hi, method, samples, weighting);
      OutputVariable& out = b.get().outputs[static_cast<std::size_t>(v)];
      out.default_policy = static_cast<DefaultPolicy>(pick(3));
      out.default_value = uniform(out.range.min, out.range.max);
      const int terms = 1 + pick(5);
      for (int t = 0; t < terms; ++t)
        term(b, true, v, term_range(out.range), t, method == Defuzzifier::kWeightedAverage);
    }
    const auto aggregation = static_cast<Aggregation>(pick(4));
    const int blocks = 1 + pick(2);
    for (int k = 0; k < blocks; ++k) {
      b.block(static_cast<AndOperator>(pick(3)), static_cast<OrOperator>(pick(3)),
              static_cast<Implication>(pick(2)), aggregation);
    }
    const int rules = 1 + pick(static_cast<int>(kMaxRules));
    for (int r = 0; r < rules; ++r) {
      Rule& rule = b.rule(pick(blocks), pick(3) == 0 ? uniform(0, 1) : 1.0);
      const int antecedents = 1 + pick(static_cast<int>(kMaxAntecedentsPerRule));
      for (int a = 0; a < antecedents; ++a) {
        const int var = pick(inputs);
        Builder::is(rule, var, pick(b.get().inputs[static_cast<std::size_t>(var)].term_count),
                    pick(4) == 0 ? static_cast<Hedge>(pick(5)) : Hedge::kNone);
        if (pick(6) == 0) Builder::op(rule, TokenKind::kNot);
        if (a > 0) Builder::op(rule, pick(2) == 0 ? TokenKind::kAnd : TokenKind::kOr);
      }
      if (pick(8) == 0) Builder::op(rule, TokenKind::kNot);
      const int first = pick(outputs);
      for (int o = 0; o < outputs; ++o) {
        const int out = (first + o) % outputs;
        if (o > 0 && pick(2) == 0) continue;
        const OutputVariable& ov = b.get().outputs[static_cast<std::size_t>(out)];
        const bool plain = ov.defuzzifier == Defuzzifier::kWeightedAverage || pick(3) != 0;
        Builder::then(rule, out, pick(ov.term_count), !plain && pick(2) == 0,
                      plain ? Hedge::kNone : static_cast<Hedge>(pick(5)));
      }
    }
    return b.get();
  }

 private:
  std::mt19937_64 rng_;
  bool extreme_ = false;
};

// The property over random systems of moderate ranges and, with `extreme`, of ranges at the
// edges of what validate() accepts (issue 9 item 7: RANGE (-1e308 .. 1e308) gave 0 flagged "no
// rule fired", (0 .. 1e308) inf; kMaxMagnitude keeps every width and moment finite).
void expect_finite_in_range_deterministic(bool extreme) {
  Generator gen(2026, extreme);
  std::size_t evaluations = 0, defaults = 0;
  // The extreme ranges make the exact centroid's quadrature use its whole budget: fewer systems.
  // The sanitizer build looks for memory errors and undefined behaviour on the same paths, at
  // about 20 times the release build's cost per evaluation; a fifth of the systems keeps it to
  // a minute of a CI run, and the release build checks the property on all of them. The same
  // fifth under qemu-user (STIFFIS_EMULATED): all of them took 401 s of the aarch64 suite's
  // 1,058 s there.
#if defined(STIFFIS_SANITIZED) || defined(STIFFIS_EMULATED)
  const int systems = extreme ? 6 : 60;
#else
  const int systems = extreme ? 24 : 300;
#endif
  for (int n = 0; n < systems; ++n) {
    const System s = gen.system();
    Diagnostic error;
    ASSERT_TRUE(validate(s, error)) << "system " << n << ": " << error.message();
    Workspace a, b, cold;
    reset(s, a);
    reset(s, b);
    detail::reset_reference(s, cold);
    for (int k = 0; k < 40; ++k) {
      std::array<Scalar, kMaxInputs> x{};
      for (std::size_t i = 0; i < s.input_count; ++i) {
        const Range& r = s.inputs[i].range;
        const double w = r.max - r.min;
        x[i] = gen.uniform(r.min - 0.1 * w, r.max + 0.1 * w);  // some clamped
      }
      std::array<Scalar, kMaxOutputs> ya{}, yb{}, yc{};
      const auto in = std::span<const Scalar>(x.data(), s.input_count);
      std::size_t allocations = 0;
      {
        stiffis::test::AllocationScope scope;
        ASSERT_EQ(evaluate(s, a, in, std::span<Scalar>(ya.data(), s.output_count)),
                  EvalStatus::kOk);
        allocations = scope.count();
      }
      EXPECT_EQ(allocations, 0u);
      ASSERT_EQ(evaluate(s, b, in, std::span<Scalar>(yb.data(), s.output_count)), EvalStatus::kOk);
      ASSERT_EQ(evaluate(s, cold, in, std::span<Scalar>(yc.data(), s.output_count)),
                EvalStatus::kOk);
      for (std::size_t o = 0; o < s.output_count; ++o) {
        const Range& r = s.outputs[o].range;
        ++evaluations;
        defaults +=
            (a.report().output_flags[o] & (kOutputNoRuleFired | kOutputZeroArea)) != 0 ? 1u : 0u;
        ASSERT_TRUE(std::isfinite(ya[o])) << "system " << n << " output " << o;
        // Sums and the exact integral may round a hair past an end of the range (or, at 1e12,
        // a few units in the last place of its ends).
        const double ends = std::max(std::abs(double{r.min}), std::abs(double{r.max}));
        const double slack = 1e-9 * (r.max - r.min) + 8 * 2.3e-16 * ends;
        EXPECT_GE(ya[o], r.min - slack) << "system " << n << " output " << o;
        EXPECT_LE(ya[o], r.max + slack) << "system " << n << " output " << o;
        EXPECT_EQ(ya[o], yb[o]) << "not deterministic: system " << n;
        // The prepared fast paths sum i * mu_i where the cold path sums x_i * mu_i; a maximum
        // method may pick a different sample when two are equal to within rounding.
        // DEFAULT := NC reads the previous value: the midpoint after reset(), 0 in a workspace
        // never reset.
        const bool kept_last =
            s.outputs[o].default_policy == DefaultPolicy::kKeepLast &&
            (a.report().output_flags[o] & (kOutputNoRuleFired | kOutputZeroArea)) != 0;
        if (!kept_last && (s.outputs[o].defuzzifier == Defuzzifier::kCentroid ||
                           s.outputs[o].defuzzifier == Defuzzifier::kCentroidExact ||
                           s.outputs[o].defuzzifier == Defuzzifier::kWeightedAverage)) {
          EXPECT_NEAR(ya[o], yc[o], slack) << "system " << n << " output " << o;
        }
      }
    }
  }
  std::printf("%zu outputs evaluated over %d random%s systems, %zu via the default policy\n",
              evaluations, systems, extreme ? " extreme-range" : "", defaults);
}

TEST(Property, RandomSystemsGiveFiniteInRangeDeterministicOutputs) {
  expect_finite_in_range_deterministic(false);
}

TEST(Property, RangesAtTheAcceptedExtremesGiveFiniteInRangeOutputs) {
  expect_finite_in_range_deterministic(true);
}

}  // namespace
}  // namespace stiffis::fuzzy
