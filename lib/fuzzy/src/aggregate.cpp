// The aggregated set evaluated pointwise, and its exact moments for the exact centroid.

#include "aggregate.h"

#include <stiffis/fuzzy/membership.h>
#include <stiffis/fuzzy/operators.h>

#include <cmath>

#include "breakpoints.h"

namespace stiffis::fuzzy::detail {
namespace {

Scalar shaped(const Contribution& c, Scalar mu) {
  const Scalar hedged = apply_hedge(c.hedge, mu);
  return c.negated ? Scalar(1) - hedged : hedged;
}

Scalar contribution_at(const System& system, const Contribution& c, Scalar x) {
  return apply_implication(c.implication, c.strength, shaped(c, membership(system, *c.mf, x)));
}

constexpr std::size_t kMaxBreakpoints = 256;

using Breaks = Breakpoints<kMaxBreakpoints>;

// Where a membership function of this kind reaches `level` (0 < level < 1), analytically.
void add_level_crossings(const System& system, const MembershipFunction& mf, Scalar level,
                         Breaks& bp) {
  const auto& p = mf.params;
  switch (mf.kind) {
    case MembershipKind::kTriangle:
      bp.add(p[0] + level * (p[1] - p[0]));
      bp.add(p[2] - level * (p[2] - p[1]));
      break;
    case MembershipKind::kTrapezoid:
      bp.add(p[0] + level * (p[1] - p[0]));
      bp.add(p[3] - level * (p[3] - p[2]));
      break;
    case MembershipKind::kGaussian: {
      const Scalar w = p[1] * std::sqrt(Scalar(-2) * std::log(level));
      bp.add(p[0] - w);
      bp.add(p[0] + w);
      break;
    }
    case MembershipKind::kGaussian2: {
      // Each flank alone; where the flanks overlap (mean1 > mean2) the quadrature refines.
      bp.add(p[0] - p[1] * std::sqrt(Scalar(-2) * std::log(level)));
      bp.add(p[2] + p[3] * std::sqrt(Scalar(-2) * std::log(level)));
      break;
    }
    case MembershipKind::kBell: {
      const Scalar w =
          p[0] * std::pow(Scalar(1) / level - Scalar(1), Scalar(1) / (Scalar(2) * p[1]));
      bp.add(p[2] - w);
      bp.add(p[2] + w);
      break;
    }
    case MembershipKind::kSigmoid:
      bp.add(p[1] - std::log(Scalar(1) / level - Scalar(1)) / p[0]);
      break;
    case MembershipKind::kSingleton:
      break;
    case MembershipKind::kPointList: {
      const Point* pts = system.points.data() + mf.first_point;
      for (std::size_t i = 0; i + 1 < mf.point_count; ++i) {
        const Scalar y0 = pts[i].y - level, y1 = pts[i + 1].y - level;
        if ((y0 < 0 && y1 > 0) || (y0 > 0 && y1 < 0)) {
          bp.add(pts[i].x + y0 / (y0 - y1) * (pts[i + 1].x - pts[i].x));
        }
      }
      break;
    }
  }
}

void add_shape_points(const System& system, const MembershipFunction& mf, Breaks& bp) {
  const auto& p = mf.params;
  switch (mf.kind) {
    case MembershipKind::kTriangle:
      for (std::size_t i = 0; i < 3; ++i) bp.add(p[i]);
      break;
    case MembershipKind::kTrapezoid:
      for (std::size_t i = 0; i < 4; ++i) bp.add(p[i]);
      break;
    case MembershipKind::kGaussian:
      bp.add(p[0]);
      break;
    case MembershipKind::kGaussian2:
      bp.add(p[0]);
      bp.add(p[2]);
      break;
    case MembershipKind::kBell:
      bp.add(p[2]);
      break;
    case MembershipKind::kSigmoid:
      bp.add(p[1]);
      break;
    case MembershipKind::kSingleton:
      break;
    case MembershipKind::kPointList:
      for (std::size_t i = 0; i < mf.point_count; ++i) bp.add(system.points[mf.first_point + i].x);
      break;
  }
}

// Closed-form moments of the linear function through (p, fp), (q, fq).
void add_linear(Moments& m, Scalar p, Scalar fp, Scalar q, Scalar fq) {
  const Scalar h = q - p;
  m.area += h * (fp + fq) / Scalar(2);
  m.moment += h * (fp * (Scalar(2) * p + q) + fq * (p + Scalar(2) * q)) / Scalar(6);
}

// Gauss-Kronrod 7/15 nodes and weights (QUADPACK qk15).
constexpr std::array<Scalar, 8> kKronrodNodes = {
    Scalar(0.991455371120812639206854697526329), Scalar(0.949107912342758524526189684047851),
    Scalar(0.864864423359769072789712788640926), Scalar(0.741531185599394439863864773280788),
    Scalar(0.586087235467691130294144845693013), Scalar(0.405845151377397166906606412076961),
    Scalar(0.207784955007898467600689403773245), Scalar(0)};
constexpr std::array<Scalar, 8> kKronrodWeights = {
    Scalar(0.022935322010529224963732008058970), Scalar(0.063092092629978553290700663189204),
    Scalar(0.104790010322250183839876322541518), Scalar(0.140653259715525918745189590510238),
    Scalar(0.169004726639267902826583426598550), Scalar(0.190350578064785409913256402421014),
    Scalar(0.204432940075298892414161999234649), Scalar(0.209482141084727828012999174891714)};
// Gauss weights of the 7-point rule at Kronrod nodes 1, 3, 5, 7.
constexpr std::array<Scalar, 4> kGaussWeights = {
    Scalar(0.129484966168869693270611432679082), Scalar(0.279705391489276667901467771423780),
    Scalar(0.381830050505118944950369775488975), Scalar(0.417959183673469387755102040816327)};

struct Estimate {
  Moments kronrod;
  Scalar error = 0;  // |Kronrod - Gauss| on area plus moment / scale
};

Estimate gauss_kronrod(const AggregatedSet& set, Scalar a, Scalar b, Scalar moment_scale) {
  const Scalar centre = (a + b) / Scalar(2);
  const Scalar half = (b - a) / Scalar(2);
  Moments k, g;
  for (std::size_t i = 0; i < 8; ++i) {
    const Scalar dx = half * kKronrodNodes[i];
    const int sides = i == 7 ? 1 : 2;
    for (int side = 0; side < sides; ++side) {
      const Scalar x = side == 0 ? centre - dx : centre + dx;
      const Scalar f = set.at(x);
      k.area += kKronrodWeights[i] * f;
      k.moment += kKronrodWeights[i] * x * f;
      if (i % 2 == 1) {
        g.area += kGaussWeights[i / 2] * f;
        g.moment += kGaussWeights[i / 2] * x * f;
      }
    }
  }
  Estimate e;
  e.kronrod.area = k.area * half;
  e.kronrod.moment = k.moment * half;
  e.error =
      std::abs((k.area - g.area) * half) + std::abs((k.moment - g.moment) * half) / moment_scale;
  return e;
}

// Adaptive quadrature of [a, b], depth-first with an explicit bounded stack.
constexpr std::size_t kMaxQuadratureDepth = 40;
constexpr std::size_t kQuadratureBudget = 2000;  // Gauss-Kronrod panels per exact_moments call

void integrate_adaptive(const AggregatedSet& set, Scalar a, Scalar b, Scalar tolerance_per_unit,
                        Scalar moment_scale, std::size_t& budget, Moments& total) {
  struct Panel {
    Scalar a, b;
    std::size_t depth;
  };
  std::array<Panel, kMaxQuadratureDepth + 1> stack{};
  std::size_t top = 0;
  stack[top++] = {a, b, 0};
  while (top > 0) {
    const Panel p = stack[--top];
    const Estimate e = gauss_kronrod(set, p.a, p.b, moment_scale);
    if (budget > 0) --budget;
    const bool converged = e.error <= tolerance_per_unit * (p.b - p.a);
    if (converged || p.depth >= kMaxQuadratureDepth || budget == 0 || top + 2 > stack.size()) {
      total.area += e.kronrod.area;
      total.moment += e.kronrod.moment;
      continue;
    }
    const Scalar mid = (p.a + p.b) / Scalar(2);
    stack[top++] = {mid, p.b, p.depth + 1};
    stack[top++] = {p.a, mid, p.depth + 1};
  }
}

// Triangles and trapezoids inline (the engine's common output shapes), others via membership().
Scalar linear_contribution_at(const System& system, const Contribution& c, Scalar x) {
  const auto& p = c.mf->params;
  Scalar m;
  if (c.mf->kind == MembershipKind::kTriangle) {
    m = x <= p[0] || x >= p[2] ? Scalar(0)
        : x <= p[1]            ? (x - p[0]) / (p[1] - p[0])
                               : (p[2] - x) / (p[2] - p[1]);
  } else if (c.mf->kind == MembershipKind::kTrapezoid) {
    m = x <= p[0] || x >= p[3] ? Scalar(0)
        : x < p[1]             ? (x - p[0]) / (p[1] - p[0])
        : x <= p[2]            ? Scalar(1)
                               : (p[3] - x) / (p[3] - p[2]);
  } else {
    m = membership(system, *c.mf, x);
  }
  if (c.negated) m = Scalar(1) - m;
  return c.implication == Implication::kMin ? min_of(c.strength, m) : c.strength * m;
}

// True when a contribution jumps somewhere (a vertical flank): its values at interval ends are
// then not the limits of its lines, and the quarter-point evaluation is used instead.
bool has_vertical_flank(const System& system, const MembershipFunction& mf) {
  const auto& p = mf.params;
  if (mf.kind == MembershipKind::kTriangle) return p[0] == p[1] || p[1] == p[2];
  if (mf.kind == MembershipKind::kTrapezoid) return p[0] == p[1] || p[2] == p[3];
  if (mf.kind == MembershipKind::kPointList) {
    // Two vertices at one abscissa: a step.
    const Point* pts = system.points.data() + mf.first_point;
    for (std::size_t i = 0; i + 1 < mf.point_count; ++i) {
      if (pts[i].x == pts[i + 1].x) return true;
    }
  }
  return false;
}

// One interval [u, v] on which every contribution is linear, given each one's value at both
// ends (fu, fv; n of them): aggregate the lines exactly.
void integrate_lines(Aggregation aggregation, const Scalar* fu_all, const Scalar* fv_all,
                     std::size_t count, Scalar u, Scalar v, Moments& total) {
  const Scalar h = v - u;
  std::array<Scalar, kMaxRules> fu, fv;
  std::size_t n = 0;
  for (std::size_t c = 0; c < count; ++c) {
    if (fu_all[c] == 0 && fv_all[c] == 0) continue;
    fu[n] = fu_all[c];
    fv[n] = fv_all[c];
    ++n;
  }
  if (n == 0) return;
  if (aggregation != Aggregation::kMax) {
    Scalar su = 0, sv = 0;
    for (std::size_t i = 0; i < n; ++i) {
      su += fu[i];
      sv += fv[i];
    }
    if (aggregation == Aggregation::kBoundedSum && (su > 1) != (sv > 1) && su != sv) {
      const Scalar t = (Scalar(1) - su) / (sv - su);
      const Scalar xm = u + t * h;
      add_linear(total, u, min_of(su, Scalar(1)), xm, Scalar(1));
      add_linear(total, xm, Scalar(1), v, min_of(sv, Scalar(1)));
      return;
    }
    if (aggregation == Aggregation::kBoundedSum) {
      su = min_of(su, Scalar(1));
      sv = min_of(sv, Scalar(1));
    }
    add_linear(total, u, su, v, sv);
    return;
  }
  if (n == 1) {
    add_linear(total, u, fu[0], v, fv[0]);
    return;
  }
  // Upper envelope of n lines: piecewise linear with kinks only where two lines cross.
  constexpr std::size_t kMaxCrossings = 64;
  std::array<Scalar, kMaxCrossings + 2> cuts;
  std::size_t cut_count = 0;
  cuts[cut_count++] = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const Scalar d0 = fu[i] - fu[j], d1 = fv[i] - fv[j];
      if ((d0 < 0 && d1 > 0) || (d0 > 0 && d1 < 0)) {
        if (cut_count < kMaxCrossings + 1) cuts[cut_count++] = d0 / (d0 - d1);
      }
    }
  }
  cuts[cut_count++] = 1;
  for (std::size_t i = 1; i < cut_count; ++i) {
    const Scalar t = cuts[i];
    std::size_t j = i;
    for (; j > 0 && cuts[j - 1] > t; --j) cuts[j] = cuts[j - 1];
    cuts[j] = t;
  }
  auto envelope = [&](Scalar t) {
    Scalar m = 0;
    for (std::size_t i = 0; i < n; ++i) m = max_of(m, fu[i] + t * (fv[i] - fu[i]));
    return m;
  };
  Scalar t_prev = 0, f_prev = envelope(0);
  for (std::size_t i = 1; i < cut_count; ++i) {
    const Scalar t = cuts[i];
    if (t <= t_prev) continue;
    const Scalar f = i + 1 == cut_count ? envelope(1) : envelope(t);
    add_linear(total, u + t_prev * h, f_prev, u + t * h, f);
    t_prev = t;
    f_prev = f;
  }
}

// Values of every contribution's line at both ends of [u, v], from two interior points (robust
// to a vertical flank sitting on an interval end).
void integrate_linear_quarters(const AggregatedSet& set, Scalar u, Scalar v, Moments& total) {
  const Scalar h = v - u;
  std::array<Scalar, kMaxRules> fu, fv;
  for (std::size_t c = 0; c < set.count; ++c) {
    const Scalar qa = linear_contribution_at(*set.system, set.contributions[c], u + h / Scalar(4));
    const Scalar qb =
        linear_contribution_at(*set.system, set.contributions[c], u + Scalar(3) * h / Scalar(4));
    fu[c] = (Scalar(3) * qa - qb) / Scalar(2);
    fv[c] = (Scalar(3) * qb - qa) / Scalar(2);
  }
  integrate_lines(set.aggregation, fu.data(), fv.data(), set.count, u, v, total);
}

}  // namespace

Scalar AggregatedSet::at(Scalar x) const {
  Scalar mu = 0;
  for (std::size_t c = 0; c < count; ++c) {
    mu = apply_aggregation(aggregation, mu, contribution_at(*system, contributions[c], x));
  }
  return mu;
}

Moments exact_moments(const AggregatedSet& set, Scalar lo, Scalar hi) {
  Breaks bp;
  bp.lo = lo;
  bp.hi = hi;
  bool linear = set.aggregation != Aggregation::kProbabilisticOr;
  for (std::size_t c = 0; c < set.count; ++c) {
    const Contribution& con = set.contributions[c];
    linear = linear && is_piecewise_linear(con.mf->kind) && con.hedge == Hedge::kNone;
    add_shape_points(*set.system, *con.mf, bp);
    if (con.implication == Implication::kMin && con.strength < 1) {
      // Where the shaped membership meets the clip level: membership^p = s, or 1 - ... = s.
      Scalar level = con.negated ? Scalar(1) - con.strength : con.strength;
      switch (con.hedge) {
        case Hedge::kNone:
          break;
        case Hedge::kSomewhat:
          level = level * level;
          break;
        case Hedge::kVery:
          level = std::sqrt(level);
          break;
        case Hedge::kExtremely:
          level = std::cbrt(level);
          break;
        case Hedge::kVeryVery:
          level = std::sqrt(std::sqrt(level));
          break;
      }
      if (level > 0 && level < 1) add_level_crossings(*set.system, *con.mf, level, bp);
    }
  }
  linear = linear && !bp.overflow;
  bp.sort_unique();
  Moments total;
  const Scalar width = hi - lo;
  const Scalar moment_scale = max_of(std::abs(lo), std::abs(hi));
  const Scalar tolerance_per_unit = Scalar(1e-14);
  std::size_t budget = kQuadratureBudget;
  bool continuous = true;
  for (std::size_t c = 0; c < set.count; ++c) {
    continuous = continuous && !has_vertical_flank(*set.system, *set.contributions[c].mf);
  }
  if (linear && continuous) {
    // Continuous lines: each breakpoint's values serve the intervals on both sides.
    std::array<Scalar, kMaxRules> values_a, values_b;
    Scalar* fa = values_a.data();
    Scalar* fb = values_b.data();
    for (std::size_t c = 0; c < set.count; ++c) {
      fa[c] = linear_contribution_at(*set.system, set.contributions[c], lo);
    }
    Scalar u = lo;
    for (std::size_t i = 0; i <= bp.count; ++i) {
      const Scalar v = i < bp.count ? bp.x[i] : hi;
      if (!(v > u)) continue;
      for (std::size_t c = 0; c < set.count; ++c) {
        fb[c] = linear_contribution_at(*set.system, set.contributions[c], v);
      }
      integrate_lines(set.aggregation, fa, fb, set.count, u, v, total);
      Scalar* swap = fa;
      fa = fb;
      fb = swap;
      u = v;
    }
    return total;
  }
  Scalar u = lo;
  for (std::size_t i = 0; i <= bp.count; ++i) {
    const Scalar v = i < bp.count ? bp.x[i] : hi;
    if (v > u) {
      if (linear) {
        integrate_linear_quarters(set, u, v, total);
      } else {
        integrate_adaptive(set, u, v, tolerance_per_unit * (width > 1 ? Scalar(1) : width),
                           moment_scale > 0 ? moment_scale : Scalar(1), budget, total);
      }
    }
    u = v;
  }
  return total;
}

}  // namespace stiffis::fuzzy::detail
