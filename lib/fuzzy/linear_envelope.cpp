// Closed-form centroid moments of max-aggregated piecewise-linear terms (see linear_envelope.h).

#include "fuzzy/linear_envelope.h"

#include <array>
#include <cmath>

#include "fuzzy/membership.h"
#include "fuzzy/operators.h"

namespace stiffis::fuzzy::detail {
namespace {

// Per term at most 4 breakpoints for a triangle or trapezoid (feet and either the peak/shoulders
// or the two clip crossings), and per point-list vertex the vertex and one clip crossing.
constexpr std::size_t kMaxBreakpoints = 4 * kMaxTermsPerVariable + 2 * kMaxPoints;

struct Breakpoints {
  std::array<Scalar, kMaxBreakpoints> x;  // [0, count) in use; not zeroed (hot path)
  std::size_t count = 0;
  Scalar lo = 0, hi = 0;
  void add(Scalar v) {
    // Only interior points split the range; the bound above makes the guard unreachable.
    if (v > lo && v < hi && count < kMaxBreakpoints) x[count++] = v;
  }
};

[[gnu::always_inline]] inline void add_breakpoints(const System& system, const LinearTerm& term,
                                                   bool clip, Breakpoints& bp) {
  const auto& p = term.mf->params;
  const Scalar s = term.level;
  switch (term.mf->kind) {
    case MembershipKind::kTriangle:
      bp.add(p[0]);
      if (clip) {
        // The peak lies on the clipped plateau: only the crossings are kinks.
        bp.add(p[0] + s * (p[1] - p[0]));
        bp.add(p[2] - s * (p[2] - p[1]));
      } else {
        bp.add(p[1]);
      }
      bp.add(p[2]);
      break;
    case MembershipKind::kTrapezoid:
      bp.add(p[0]);
      if (clip) {
        bp.add(p[0] + s * (p[1] - p[0]));
        bp.add(p[3] - s * (p[3] - p[2]));
      } else {
        bp.add(p[1]);
        bp.add(p[2]);
      }
      bp.add(p[3]);
      break;
    case MembershipKind::kPointList: {
      const Point* pts = system.points.data() + term.mf->first_point;
      for (std::size_t i = 0; i < term.mf->point_count; ++i) {
        bp.add(pts[i].x);
        if (clip && i + 1 < term.mf->point_count) {
          const Scalar y0 = pts[i].y - s, y1 = pts[i + 1].y - s;
          if ((y0 < 0 && y1 > 0) || (y0 > 0 && y1 < 0)) {
            bp.add(pts[i].x + y0 / (y0 - y1) * (pts[i + 1].x - pts[i].x));
          }
        }
      }
      break;
    }
    default:
      break;
  }
}

void sort_unique(Breakpoints& bp) {
  // Insertion sort: the terms of a variable are usually declared in order, so the input is
  // nearly sorted.
  for (std::size_t i = 1; i < bp.count; ++i) {
    const Scalar v = bp.x[i];
    std::size_t j = i;
    for (; j > 0 && bp.x[j - 1] > v; --j) bp.x[j] = bp.x[j - 1];
    bp.x[j] = v;
  }
  std::size_t out = 0;
  for (std::size_t i = 0; i < bp.count; ++i) {
    if (out == 0 || bp.x[i] != bp.x[out - 1]) bp.x[out++] = bp.x[i];
  }
  bp.count = out;
}

// The line of the term's membership on (u, v), an interval without a vertex inside, as its
// values at both ends. The piece is chosen at the midpoint, so a vertical flank at u or v is
// never read: the values are the one-sided limits. The strict comparisons keep every divisor
// positive (a degenerate flank has no interior, so its branch is never taken).
[[gnu::always_inline]] inline void term_line(const System& system, const MembershipFunction& mf,
                                             Scalar u, Scalar v, Scalar& fu, Scalar& fv) {
  const auto& p = mf.params;
  const Scalar m = u + (v - u) / Scalar(2);
  fu = 0;
  fv = 0;
  switch (mf.kind) {
    case MembershipKind::kTriangle:
      if (m > p[0] && m < p[1]) {
        const Scalar inv = Scalar(1) / (p[1] - p[0]);
        fu = (u - p[0]) * inv;
        fv = (v - p[0]) * inv;
      } else if (m >= p[1] && m < p[2]) {
        const Scalar inv = Scalar(1) / (p[2] - p[1]);
        fu = (p[2] - u) * inv;
        fv = (p[2] - v) * inv;
      }
      return;
    case MembershipKind::kTrapezoid:
      if (m > p[0] && m < p[1]) {
        const Scalar inv = Scalar(1) / (p[1] - p[0]);
        fu = (u - p[0]) * inv;
        fv = (v - p[0]) * inv;
      } else if (m >= p[1] && m <= p[2]) {
        fu = 1;
        fv = 1;
      } else if (m > p[2] && m < p[3]) {
        const Scalar inv = Scalar(1) / (p[3] - p[2]);
        fu = (p[3] - u) * inv;
        fv = (p[3] - v) * inv;
      }
      return;
    case MembershipKind::kPointList: {
      const Point* pts = system.points.data() + mf.first_point;
      const std::size_t n = mf.point_count;
      if (n == 0) return;
      if (m <= pts[0].x) {
        fu = fv = pts[0].y;
        return;
      }
      if (m >= pts[n - 1].x) {
        fu = fv = pts[n - 1].y;
        return;
      }
      std::size_t j = 0;
      while (j + 2 < n && pts[j + 1].x <= m) ++j;
      const Point& a = pts[j];
      const Point& b = pts[j + 1];
      const Scalar slope = (b.y - a.y) / (b.x - a.x);
      fu = a.y + slope * (u - a.x);
      fv = a.y + slope * (v - a.x);
      return;
    }
    default:
      return;
  }
}

// The upper envelope of n lines on [u, v] (values fu, fv at the ends), piece by piece: kinks
// only where two lines cross.
template <class Sink>
void emit_envelope(const Scalar* fu, const Scalar* fv, std::size_t n, Scalar u, Scalar v,
                   Sink& sink) {
  if (n == 0) {
    sink.piece(u, 0, v, 0);
    return;
  }
  if (n == 1) {
    sink.piece(u, fu[0], v, fv[0]);
    return;
  }
  if (n == 2) {
    const Scalar d0 = fu[0] - fu[1], d1 = fv[0] - fv[1];
    if ((d0 < 0 && d1 > 0) || (d0 > 0 && d1 < 0)) {
      const Scalar t = d0 / (d0 - d1);
      const Scalar x = u + t * (v - u);
      const Scalar f = fu[0] + t * (fv[0] - fu[0]);
      if (x > u && x < v) {
        sink.piece(u, max_of(fu[0], fu[1]), x, f);
        sink.piece(x, f, v, max_of(fv[0], fv[1]));
        return;
      }
    }
    sink.piece(u, max_of(fu[0], fu[1]), v, max_of(fv[0], fv[1]));
    return;
  }
  constexpr std::size_t kMaxCuts = kMaxTermsPerVariable * (kMaxTermsPerVariable - 1) / 2 + 2;
  std::array<Scalar, kMaxCuts> cuts;
  std::size_t cut_count = 0;
  cuts[cut_count++] = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const Scalar d0 = fu[i] - fu[j], d1 = fv[i] - fv[j];
      if ((d0 < 0 && d1 > 0) || (d0 > 0 && d1 < 0)) cuts[cut_count++] = d0 / (d0 - d1);
    }
  }
  cuts[cut_count++] = 1;
  for (std::size_t i = 2; i + 1 < cut_count; ++i) {
    const Scalar t = cuts[i];
    std::size_t j = i;
    for (; j > 1 && cuts[j - 1] > t; --j) cuts[j] = cuts[j - 1];
    cuts[j] = t;
  }
  auto envelope = [&](Scalar t) {
    Scalar m = 0;
    for (std::size_t i = 0; i < n; ++i) m = max_of(m, fu[i] + t * (fv[i] - fu[i]));
    return m;
  };
  auto envelope_end = [&]() {
    Scalar m = 0;
    for (std::size_t i = 0; i < n; ++i) m = max_of(m, fv[i]);
    return m;
  };
  const Scalar h = v - u;
  Scalar t_prev = 0, x_prev = u, f_prev = envelope(0);
  for (std::size_t i = 1; i < cut_count; ++i) {
    const Scalar t = cuts[i];
    if (!(t > t_prev)) continue;
    const bool last = i + 1 == cut_count;
    const Scalar x = last ? v : u + t * h;
    const Scalar f = last ? envelope_end() : envelope(t);
    if (x > x_prev) {
      sink.piece(x_prev, f_prev, x, f);
      x_prev = x;
    }
    t_prev = t;
    f_prev = f;
  }
}

// Walk [lo, hi] interval by interval, handing every piece of the aggregated set (zero pieces
// included) to the sink in ascending order.
template <class Sink>
void walk(const System& system, const LinearTerm* terms, std::size_t count, Implication implication,
          Scalar lo, Scalar hi, Sink& sink) {
  Breakpoints bp;
  bp.lo = lo;
  bp.hi = hi;
  const bool clip_all = implication == Implication::kMin;
  for (std::size_t t = 0; t < count; ++t) {
    add_breakpoints(system, terms[t], clip_all && terms[t].level < 1, bp);
  }
  sort_unique(bp);
  std::array<Scalar, kMaxTermsPerVariable> fu, fv, support_lo, support_hi;
  for (std::size_t t = 0; t < count; ++t) {
    const MembershipFunction& mf = *terms[t].mf;
    const bool bounded = mf.kind != MembershipKind::kPointList;
    support_lo[t] = bounded ? mf.params[0] : lo;
    support_hi[t] = bounded ? mf.params[mf.kind == MembershipKind::kTriangle ? 2 : 3] : hi;
  }
  Scalar u = lo;
  for (std::size_t i = 0; i <= bp.count; ++i) {
    const Scalar v = i < bp.count ? bp.x[i] : hi;
    if (!(v > u)) continue;
    std::size_t n = 0;
    for (std::size_t t = 0; t < count; ++t) {
      // Outside a triangle's or trapezoid's feet the term is zero: no line to build.
      if (!(v > support_lo[t] && u < support_hi[t])) continue;
      Scalar a, b;
      term_line(system, *terms[t].mf, u, v, a, b);
      const Scalar s = terms[t].level;
      if (clip_all) {
        a = min_of(s, a);
        b = min_of(s, b);
      } else {
        a *= s;
        b *= s;
      }
      if (a != 0 || b != 0) {
        fu[n] = a;
        fv[n] = b;
        ++n;
      }
    }
    emit_envelope(fu.data(), fv.data(), n, u, v, sink);
    u = v;
  }
}

struct IntegralSink {
  Moments total;
  void piece(Scalar p, Scalar fp, Scalar q, Scalar fq) {
    if (fp == 0 && fq == 0) return;
    const Scalar h = q - p;
    total.area += h * (fp + fq) / Scalar(2);
    total.moment += h * (fp * (Scalar(2) * p + q) + fq * (p + Scalar(2) * q)) / Scalar(6);
  }
};

struct SampleSink {
  const System* system = nullptr;
  const LinearTerm* terms = nullptr;
  std::size_t count = 0;
  bool clip = true;
  SampleGrid g;
  Scalar inv_step = 0;
  // Pieces cover the samples [1, n - 1); the end samples are evaluated pointwise.
  std::size_t first = 1, end = 1;
  Scalar x_prev = 0;
  std::size_t k_prev = 1;
  bool have_prev = false;
  SampleSums sums;

  [[nodiscard]] Scalar x(std::size_t i) const {
    return g.lo + (static_cast<Scalar>(i) + g.offset) * g.step;
  }

  // mu(x_i) exactly as the per-sample path computes it.
  [[nodiscard]] Scalar pointwise(std::size_t i) const {
    Scalar mu = 0;
    for (std::size_t t = 0; t < count; ++t) {
      const LinearTerm& term = terms[t];
      const Scalar m = term.row != nullptr ? term.row[i] : membership(*system, *term.mf, x(i));
      mu = max_of(mu, clip ? min_of(term.level, m) : term.level * m);
    }
    return mu;
  }

  // First i in [first, end) with x(i) >= v, or end: the estimate is off by at most one sample
  // (rounding), the bounded correction uses the very expression x(i) of the per-sample path.
  [[nodiscard]] std::size_t index_at(Scalar v) const {
    const Scalar r = (v - g.lo) * inv_step - g.offset;
    std::size_t i;
    if (!(r > static_cast<Scalar>(first))) {
      i = first;
    } else if (!(r < static_cast<Scalar>(end))) {
      i = end;
    } else {
      i = static_cast<std::size_t>(std::ceil(r));
    }
    if (i > first && x(i - 1) >= v) {
      --i;
      if (i > first && x(i - 1) >= v) --i;
    } else if (i < end && x(i) < v) {
      ++i;
      if (i < end && x(i) < v) ++i;
    }
    return i;
  }

  void add_sample(std::size_t i, Scalar mu) {
    sums.area += mu;
    sums.moment += static_cast<Scalar>(i) * mu;
  }

  // Samples with x_i in [p, q) on the line through (p, fp), (q, fq).
  void piece(Scalar p, Scalar fp, Scalar q, Scalar fq) {
    std::size_t k0 = have_prev && p == x_prev ? k_prev : index_at(p);
    const std::size_t k1 = index_at(q);
    x_prev = q;
    k_prev = k1;
    have_prev = true;
    // A sample on a boundary may sit on a vertical flank: take the formula's own value there.
    if (k0 < k1 && x(k0) == p) {
      add_sample(k0, pointwise(k0));
      ++k0;
    }
    if (k0 >= k1 || (fp == 0 && fq == 0)) return;
    const Scalar slope = (fq - fp) / (q - p);
    // Line values at the piece's first and last sample (memberships are never negative).
    const Scalar f_first = max_of(Scalar(0), fp + slope * (x(k0) - p));
    const Scalar f_last = max_of(Scalar(0), fp + slope * (x(k1 - 1) - p));
    const Scalar c = static_cast<Scalar>(k1 - k0);
    const Scalar area = c * (f_first + f_last) / Scalar(2);
    // sum_{j < c} (k0 + j) (f_first + j (f_last - f_first) / (c - 1)), in closed form.
    sums.area += area;
    sums.moment += static_cast<Scalar>(k0) * area + f_first * c * (c - Scalar(1)) / Scalar(2) +
                   (f_last - f_first) * c * (Scalar(2) * c - Scalar(1)) / Scalar(6);
  }
};

}  // namespace

bool all_piecewise_linear(const LinearTerm* terms, std::size_t count) {
  for (std::size_t t = 0; t < count; ++t) {
    if (!is_piecewise_linear(terms[t].mf->kind)) return false;
  }
  return true;
}

Moments linear_exact_moments(const System& system, const LinearTerm* terms, std::size_t count,
                             Implication implication, Scalar lo, Scalar hi) {
  IntegralSink sink;
  walk(system, terms, count, implication, lo, hi, sink);
  return sink.total;
}

SampleSums linear_sample_sums(const System& system, const LinearTerm* terms, std::size_t count,
                              Implication implication, const SampleGrid& grid, Scalar hi) {
  SampleSink sink;
  sink.system = &system;
  sink.terms = terms;
  sink.count = count;
  sink.clip = implication == Implication::kMin;
  sink.g = grid;
  sink.inv_step = Scalar(1) / grid.step;
  sink.end = grid.n - 1;
  if (grid.n > 2) walk(system, terms, count, implication, grid.lo, hi, sink);
  const Scalar end_weight = grid.trapezoid ? Scalar(0.5) : Scalar(1);
  const Scalar mu_first = sink.pointwise(0), mu_last = sink.pointwise(grid.n - 1);
  sink.sums.area += end_weight * (mu_first + mu_last);
  sink.sums.moment += end_weight * static_cast<Scalar>(grid.n - 1) * mu_last;
  return sink.sums;
}

}  // namespace stiffis::fuzzy::detail
