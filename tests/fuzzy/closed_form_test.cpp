// The closed-form centroid of max-aggregated piecewise-linear terms (fuzzy/linear_envelope.h)
// against straightforward references: the sampled sums against summing every one of the N
// samples (the MATLAB definition itself), the exact-centroid table against the engine's
// independent breakpoint integrator (aggregate.h), and that integrator against aligned midpoint
// sums. Random systems of triangles (degenerate ones included),
// trapezoids and point lists, partly outside the range, on grids whose points hit vertices.
//
// Tolerance 1e-12 relative unless a test says otherwise: both sides compute the same definition and
// differ only in the order of rounding (~1e-16 per operation, N <= 10001 terms in the reference
// sum).

#include <gtest/gtest.h>
#include <stiffis/fuzzy/engine.h>
#include <stiffis/fuzzy/membership.h>
#include <stiffis/fuzzy/operators.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>

#include "allocation_counter.h"
#include "fuzzy/src/aggregate.h"
#include "fuzzy/src/linear_envelope.h"
#include "fuzzy/src/workspace_access.h"
#include "test_systems.h"

namespace stiffis::fuzzy {
namespace {

using detail::LinearTerm;
using detail::SampleGrid;

struct OutputCase {
  System system{};
  std::array<LinearTerm, kMaxTermsPerVariable> terms{};
  std::size_t count = 0;
  Implication implication = Implication::kMin;
  Scalar lo = 0, hi = 1;
};

// A random output over [lo, hi] = [0, 1] or [-2, 3]: vertices on a coarse lattice (so that
// they coincide with sample points and with each other), some outside the range.
void random_case(std::mt19937_64& rng, OutputCase& c) {
  std::uniform_int_distribution<int> pick(0, 99);
  const bool unit = pick(rng) < 50;
  c.lo = unit ? 0 : -2;
  c.hi = unit ? 1 : 3;
  const Scalar width = c.hi - c.lo;
  auto vertex = [&]() {
    // Quarter steps of a tenth of the range, from 0.2 below to 0.2 above it.
    const int k = std::uniform_int_distribution<int>(-8, 48)(rng);
    return c.lo + width * static_cast<Scalar>(k) / Scalar(40);
  };
  auto sorted = [&](std::size_t n, std::array<Scalar, 4>& v) {
    for (std::size_t i = 0; i < n; ++i) v[i] = vertex();
    // One in four vertex pairs collapses: vertical flanks.
    for (std::size_t i = 1; i < n; ++i) {
      if (pick(rng) < 25) v[i] = v[i - 1];
    }
    for (std::size_t i = 1; i < n; ++i) {
      for (std::size_t j = i; j > 0 && v[j - 1] > v[j]; --j) std::swap(v[j - 1], v[j]);
    }
  };
  c.implication = pick(rng) < 70 ? Implication::kMin : Implication::kProduct;
  c.count = 1 + static_cast<std::size_t>(pick(rng)) % kMaxTermsPerVariable;
  OutputVariable& out = c.system.outputs[0];
  out.range = {c.lo, c.hi};
  out.term_count = static_cast<std::uint8_t>(c.count);
  for (std::size_t t = 0; t < c.count; ++t) {
    MembershipFunction& mf = out.terms[t].mf;
    const int kind = pick(rng);
    if (kind < 50) {
      mf.kind = MembershipKind::kTriangle;
      sorted(3, mf.params);
      if (mf.params[0] == mf.params[2]) mf.params[2] += width / 40;  // never empty
    } else if (kind < 80) {
      mf.kind = MembershipKind::kTrapezoid;
      sorted(4, mf.params);
      if (mf.params[0] == mf.params[3]) mf.params[3] += width / 40;
    } else {
      mf.kind = MembershipKind::kPointList;
      const std::size_t n = 2 + static_cast<std::size_t>(pick(rng)) % 4;
      if (c.system.point_count + n > kMaxPoints) {
        mf.kind = MembershipKind::kTriangle;
        mf.params = {c.lo, c.lo + width / 2, c.hi, 0};
      } else {
        mf.first_point = c.system.point_count;
        mf.point_count = static_cast<std::uint16_t>(n);
        std::array<Scalar, 4> xs{};
        sorted(n < 4 ? n : 4, xs);
        for (std::size_t i = 0; i < n; ++i) {
          const Scalar x = i < 4 ? xs[i] : xs[3] + width / 8;
          const Scalar y = static_cast<Scalar>(pick(rng) % 5) / Scalar(4);
          c.system.points[c.system.point_count++] = {x, y};
        }
      }
    }
    // Levels on a lattice too (so clip crossings hit samples), 1 included.
    const int level = pick(rng) % 9;
    c.terms[t] = {&mf, level == 8 ? Scalar(1) : Scalar(level + 1) / Scalar(8), nullptr};
  }
}

Scalar implied_at(const OutputCase& c, Scalar x) {
  Scalar mu = 0;
  for (std::size_t t = 0; t < c.count; ++t) {
    mu = max_of(mu, apply_implication(c.implication, c.terms[t].level,
                                      membership(c.system, *c.terms[t].mf, x)));
  }
  return mu;
}

SampleGrid grid_of(const OutputCase& c, std::size_t n, SampleWeighting weighting) {
  SampleGrid g;
  g.lo = c.lo;
  g.n = n;
  g.trapezoid = weighting == SampleWeighting::kTrapezoid;
  if (weighting == SampleWeighting::kMidpoint) {
    g.step = (c.hi - c.lo) / static_cast<Scalar>(n);
    g.offset = Scalar(0.5);
  } else {
    g.step = (c.hi - c.lo) / static_cast<Scalar>(n - 1);
  }
  return g;
}

// The definition: every sample, in order, with the same grid expression as the engine.
detail::SampleSums reference_sums(const OutputCase& c, const SampleGrid& g) {
  detail::SampleSums s;
  for (std::size_t i = 0; i < g.n; ++i) {
    const Scalar x = g.lo + (static_cast<Scalar>(i) + g.offset) * g.step;
    Scalar mu = implied_at(c, x);
    if (g.trapezoid && (i == 0 || i + 1 == g.n)) mu *= Scalar(0.5);
    s.area += mu;
    s.moment += static_cast<Scalar>(i) * mu;
  }
  return s;
}

void expect_close(Scalar got, Scalar want, Scalar scale, const char* what, int seed,
                  std::size_t n) {
  EXPECT_LE(std::abs(got - want), Scalar(1e-12) * scale)
      << what << ": closed form " << got << " vs reference " << want << " (case " << seed
      << ", N = " << n << ")";
}

TEST(ClosedForm, SampledSumsAgreeWithEverySampleSummed) {
  std::mt19937_64 rng(20261213);
  const std::array<std::size_t, 5> counts = {2, 3, 101, 1000, 10001};
  int checked = 0, empty = 0;
  for (int k = 0; k < 400; ++k) {
    OutputCase c;
    random_case(rng, c);
    for (std::size_t n : counts) {
      for (SampleWeighting w :
           {SampleWeighting::kPoint, SampleWeighting::kTrapezoid, SampleWeighting::kMidpoint}) {
        const SampleGrid g = grid_of(c, n, w);
        const detail::SampleSums want = reference_sums(c, g);
        stiffis::test::AllocationScope scope;
        const detail::SampleSums got =
            detail::linear_sample_sums(c.system, c.terms.data(), c.count, c.implication, g, c.hi);
        EXPECT_EQ(scope.count(), 0u);
        // Scale: the total mass (every sample is at most 1, so also N when it is tiny).
        const Scalar scale = max_of(want.area, Scalar(1));
        expect_close(got.area, want.area, scale, "area", k, n);
        expect_close(got.moment, want.moment, scale * static_cast<Scalar>(n), "moment", k, n);
        if (want.area == 0) {
          EXPECT_EQ(got.area, 0) << "an empty aggregated set must stay empty (case " << k << ")";
          ++empty;
        } else {
          EXPECT_NEAR(got.moment / got.area, want.moment / want.area,
                      1e-12 * static_cast<double>(n))
              << "centroid index, case " << k << ", N = " << n;
        }
        ++checked;
      }
    }
  }
  std::printf("closed form: %d sampled cases checked, %d with an empty aggregated set\n", checked,
              empty);
  EXPECT_GT(empty, 0) << "the generator should produce some all-zero sample sets";
}

// The breakpoint integrator (the exact centroid's general strategy; the piece walk that was
// checked against it here is gone, its one caller now being this integrator) against midpoint
// sums on cells aligned with the cases' lattice: vertices sit on multiples of a 40th of the
// range and clip levels on eighths, so every vertex and clip crossing is a cell boundary when
// the cell count is a multiple of 320. On a cell without a breakpoint inside, the midpoint rule
// is exact for a line; only the pairwise crossings of two implied terms (continuous kinks) fall
// inside cells, each costing at most h^2 |slope change| / 4 <= 20 h^2 / width (slopes up to 40
// / width). With 64,000 cells and at most 91 crossings that is below 5e-7 of the range: the
// tolerance.
TEST(ClosedForm, BreakpointIntegratorAgreesWithAlignedMidpointSums) {
  std::mt19937_64 rng(7);
  constexpr std::size_t kCells = 320 * 200;
  double worst = 0;
  // readme-tests: fast-strategies 400
  for (int k = 0; k < 400; ++k) {
    OutputCase c;
    random_case(rng, c);
    detail::AggregatedSet set;
    set.system = &c.system;
    set.aggregation = Aggregation::kMax;
    for (std::size_t t = 0; t < c.count; ++t) {
      set.contributions[set.count++] = {c.terms[t].mf, c.terms[t].level, c.implication,
                                        Hedge::kNone, false};
    }
    const detail::Moments got = detail::exact_moments(set, c.lo, c.hi);
    const SampleGrid g = grid_of(c, kCells, SampleWeighting::kMidpoint);
    const detail::SampleSums fine = reference_sums(c, g);
    // sum over cells of h mu_i and of h x_i mu_i, x_i = lo + (i + 1/2) h.
    const Scalar area = fine.area * g.step;
    const Scalar moment = g.step * (c.lo * fine.area + g.step * (fine.moment + fine.area / 2));
    const Scalar scale = c.hi - c.lo;
    const Scalar reach = std::max(std::abs(c.lo), std::abs(c.hi));
    worst = std::max(worst, static_cast<double>(std::abs(got.area - area) / scale));
    // readme-tests: fast-strategies 5e-7
    EXPECT_NEAR(got.area, area, 5e-7 * scale) << "case " << k;
    EXPECT_NEAR(got.moment, moment, 5e-7 * scale * reach) << "case " << k;
  }
  std::printf("worst area difference %.3g of the range\n", worst);
}

// The exact-centroid table (max-min inclusion-exclusion over fixed polylines, prepared once)
// against the independent breakpoint integrator, on the same random outputs, levels drawn per
// evaluation with some terms inactive (level 0); clip implication only (the table's domain).
// Tolerance 1e-12 of the range as above; the signed subset sums add at most a few roundings per
// subset, each bounded by the aggregated set's own integrals.
TEST(ExactTable, AgreesWithTheBreakpointIntegrator) {
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<int> pick(0, 99);
  std::array<Scalar, kSampleCacheScalars> table{};
  int tabled = 0, too_big = 0, empty = 0, max_groups = 0;
  for (int k = 0; k < 400; ++k) {
    OutputCase c;
    random_case(rng, c);
    const OutputVariable& out = c.system.outputs[0];
    std::size_t groups = 0;
    const std::size_t used =
        detail::prepare_exact_table(c.system, out, table.data(), table.size(), groups);
    if (used == 0) {
      ++too_big;
      continue;
    }
    ++tabled;
    max_groups = std::max(max_groups, static_cast<int>(groups));
    for (int draw = 0; draw < 8; ++draw) {
      std::array<Scalar, kMaxTermsPerVariable> level{};
      detail::AggregatedSet set;
      set.system = &c.system;
      set.aggregation = Aggregation::kMax;
      for (std::size_t t = 0; t < c.count; ++t) {
        const int l = pick(rng) % 10;  // 0: inactive; 9: 1
        level[t] = l == 9 ? Scalar(1) : Scalar(l) / Scalar(9) + (draw > 3 ? Scalar(0.013) : 0);
        if (level[t] > 0) {
          set.contributions[set.count++] = {&out.terms[t].mf, level[t], Implication::kMin,
                                            Hedge::kNone, false};
        }
      }
      const detail::Moments want = detail::exact_moments(set, c.lo, c.hi);
      stiffis::test::AllocationScope scope;
      const detail::Moments got = detail::exact_table_moments(table.data(), groups, level.data());
      EXPECT_EQ(scope.count(), 0u);
      const Scalar scale = c.hi - c.lo;
      EXPECT_NEAR(got.area, want.area, 1e-12 * scale) << "case " << k << " draw " << draw;
      EXPECT_NEAR(got.moment, want.moment, 1e-12 * scale * 3) << "case " << k << " draw " << draw;
      if (want.area == 0) {
        EXPECT_LE(got.area, 0) << "an empty set must not read as mass (case " << k << ")";
        ++empty;
      }
    }
  }
  std::printf(
      "exact table: %d outputs tabled (up to %d subsets), %d too big for the cache, %d "
      "empty draws\n",
      tabled, max_groups, too_big, empty);
  // Up to 7 terms with random vertices overlap far more than a fuzzy partition does: many of
  // them need more than the cache (the engine then takes the breakpoint integrator).
  EXPECT_GT(tabled, 150) << "many random outputs should fit the cache";
  EXPECT_GT(too_big, 0) << "the generator should also reach the capacity";
  EXPECT_GT(max_groups, 7) << "the generator should produce subsets of three or more terms";
}

// Hand-computed cases: overlapping clipped terms, a vertical flank, three terms over one
// support (a subset of three), a zero-height point list, and a capacity too small.
TEST(ExactTable, HandComputedCases) {
  test::Builder b;
  const int o = b.output("y", 0, 1, Defuzzifier::kCentroidExact);
  b.term(true, o, "falling", MembershipKind::kTriangle, {0, 0, 1});  // 1 - x, vertical at 0
  b.term(true, o, "rising", MembershipKind::kTriangle, {0, 1, 1});   // x, vertical at 1
  const System& s = b.get();
  std::array<Scalar, kSampleCacheScalars> table{};
  std::size_t groups = 0;
  ASSERT_GT(detail::prepare_exact_table(s, s.outputs[0], table.data(), table.size(), groups), 0u);
  EXPECT_EQ(groups, 3u) << "two terms and their overlap";
  // max(1 - x, x): area 3/4, moment 3/8.
  std::array<Scalar, kMaxTermsPerVariable> level{1, 1};
  detail::Moments m = detail::exact_table_moments(table.data(), groups, level.data());
  EXPECT_NEAR(m.area, 0.75, 1e-15);
  EXPECT_NEAR(m.moment, 0.375, 1e-15);
  // max(1 - x, min(0.5, x)): 1 - x up to 0.5, then 0.5: area 5/8, moment 13/48.
  level = {1, 0.5};
  m = detail::exact_table_moments(table.data(), groups, level.data());
  EXPECT_NEAR(m.area, 0.625, 1e-15);
  EXPECT_NEAR(m.moment, 13.0 / 48.0, 1e-15);
  // Only the rising term: min(0.25, x): area 1/4 - 1/32, moment 1/192 + 15/128.
  level = {0, 0.25};
  m = detail::exact_table_moments(table.data(), groups, level.data());
  EXPECT_NEAR(m.area, 0.25 - 1.0 / 32.0, 1e-15);
  EXPECT_NEAR(m.moment, 1.0 / 192.0 + 15.0 / 128.0, 1e-15);
  level = {0, 0};
  m = detail::exact_table_moments(table.data(), groups, level.data());
  EXPECT_EQ(m.area, 0);
  EXPECT_EQ(m.moment, 0);

  // Three equal triangles clipped at 0.2, 0.6, 0.4: the set is min(0.6, tent), area
  // 0.5 - 0.08, centroid 0.5; a zero-height point list adds no subset at all.
  test::Builder b3;
  const int o3 = b3.output("y", 0, 1, Defuzzifier::kCentroidExact);
  for (const char* name : {"a", "b", "c"}) {
    b3.term(true, o3, name, MembershipKind::kTriangle, {0, 0.5, 1});
  }
  b3.points(true, o3, "nothing", {{0.1, 0}, {0.9, 0}});
  const System& s3 = b3.get();
  ASSERT_GT(detail::prepare_exact_table(s3, s3.outputs[0], table.data(), table.size(), groups), 0u);
  EXPECT_EQ(groups, 7u) << "every non-empty subset of the three triangles";
  level = {0.2, 0.6, 0.4, 1};
  m = detail::exact_table_moments(table.data(), groups, level.data());
  EXPECT_NEAR(m.area, 0.42, 1e-15);
  EXPECT_NEAR(m.moment / m.area, 0.5, 1e-15);

  // A table that does not fit the capacity is refused, never truncated.
  EXPECT_EQ(detail::prepare_exact_table(s3, s3.outputs[0], table.data(), 20, groups), 0u);
  EXPECT_EQ(groups, 0u);
}

// A grid whose samples sit exactly on vertical flanks: the formula's own value must be taken
// there (a == b: 1 at a; b == c: 1 at c), not the line's limit.
TEST(ClosedForm, SamplesOnVerticalFlanksTakeTheFormulaValue) {
  OutputCase c;
  c.lo = 0;
  c.hi = 1;
  OutputVariable& out = c.system.outputs[0];
  out.range = {0, 1};
  out.term_count = 3;
  out.terms[0].mf = {MembershipKind::kTriangle, {0.25, 0.25, 0.5, 0}, 0, 0};
  out.terms[1].mf = {MembershipKind::kTriangle, {0.5, 0.75, 0.75, 0}, 0, 0};
  out.terms[2].mf = {MembershipKind::kTrapezoid, {0.75, 0.75, 1, 1}, 0, 0};
  c.count = 3;
  for (Implication imp : {Implication::kMin, Implication::kProduct}) {
    c.implication = imp;
    for (Scalar level : {Scalar(1), Scalar(0.5)}) {
      for (std::size_t t = 0; t < 3; ++t) c.terms[t] = {&out.terms[t].mf, level, nullptr};
      for (std::size_t n : {std::size_t{5}, std::size_t{101}, std::size_t{1001}}) {
        const SampleGrid g = grid_of(c, n, SampleWeighting::kPoint);
        const detail::SampleSums want = reference_sums(c, g);
        const detail::SampleSums got =
            detail::linear_sample_sums(c.system, c.terms.data(), 3, imp, g, c.hi);
        expect_close(got.area, want.area, want.area, "area", 0, n);
        expect_close(got.moment, want.moment, want.moment, "moment", 0, n);
      }
    }
  }
}

// Through evaluate(): sample counts that the cache cannot hold (closed form) against the same
// centroid computed from the implied terms sample by sample; no rule firing reads the default.
TEST(ClosedForm, EngineCentroidMatchesPerSampleDefinition) {
  System s;
  test::build_shipped(s);
  Diagnostic error;
  ASSERT_TRUE(validate(s, error)) << error.message();
  Workspace ws;
  const OutputVariable& out = s.outputs[0];
  std::mt19937_64 rng(3);
  for (std::uint32_t n : {2u, 3u, 101u, 1000u, 10001u}) {
    s.outputs[0].sample_count = n;
    reset(s, ws);
    for (int k = 0; k < 50; ++k) {
      std::array<Scalar, 3> x{};
      for (std::size_t i = 0; i < 3; ++i) {
        const Range& r = s.inputs[i].range;
        x[i] = r.min + (r.max - r.min) * std::uniform_real_distribution<Scalar>(0, 1)(rng);
      }
      std::array<Scalar, 1> y{};
      stiffis::test::AllocationScope scope;
      ASSERT_EQ(evaluate(s, ws, x, y), EvalStatus::kOk);
      EXPECT_EQ(scope.count(), 0u);
      const Scalar step = (out.range.max - out.range.min) / static_cast<Scalar>(n - 1);
      Scalar area = 0, moment = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const Scalar xi = out.range.min + static_cast<Scalar>(i) * step;
        Scalar mu = 0;
        for (std::size_t t = 0; t < out.term_count; ++t) {
          mu = max_of(
              mu, min_of(ws.report().term_activation[0][t], membership(s, out.terms[t].mf, xi)));
        }
        area += mu;
        moment += xi * mu;
      }
      ASSERT_GT(area, 0);
      EXPECT_NEAR(y[0], moment / area, 1e-12 * out.range.max) << "N = " << n;
    }
  }
  // 256 samples of one term fit the cache: the closed form reads its end samples from there.
  // Then no rule fires (all memberships 0): the default, flagged.
  test::Builder b;
  const int in = b.input("x", 0, 1);
  b.term(false, in, "near_one", MembershipKind::kTriangle, {0.9, 1, 1});
  const int o = b.output("y", 0, 10, Defuzzifier::kCentroid, 256);
  b.term(true, o, "t", MembershipKind::kTriangle, {2, 5, 8});
  b.block();
  Rule& r = b.rule();
  test::Builder::is(r, in, 0);
  test::Builder::then(r, o, 0);
  System& z = b.get();
  ASSERT_TRUE(validate(z, error)) << error.message();
  reset(z, ws);
  ASSERT_EQ(detail::WorkspaceAccess::plan(ws).samples_count[0], 256u) << "expected the cached grid";
  std::array<Scalar, 1> x{0.95}, y{};
  ASSERT_EQ(evaluate(z, ws, x, y), EvalStatus::kOk);
  {
    const OutputVariable& zo = z.outputs[0];
    const Scalar level = ws.report().term_activation[0][0];
    EXPECT_NEAR(level, 0.5, 1e-12);
    Scalar area = 0, moment = 0;
    for (std::size_t i = 0; i < 256; ++i) {
      const Scalar xi = static_cast<Scalar>(i) * (Scalar(10) / Scalar(255));
      const Scalar mu = min_of(level, membership(z, zo.terms[0].mf, xi));
      area += mu;
      moment += xi * mu;
    }
    EXPECT_NEAR(y[0], moment / area, 1e-12 * 10);
  }
  x[0] = 0.2;
  ASSERT_EQ(evaluate(z, ws, x, y), EvalStatus::kOk);
  EXPECT_EQ(y[0], 5);
  EXPECT_NE(ws.report().output_flags[0] & kOutputNoRuleFired, 0);
}

}  // namespace
}  // namespace stiffis::fuzzy
