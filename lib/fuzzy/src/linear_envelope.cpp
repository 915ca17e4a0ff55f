// Closed-form sampled centroid sums and exact-centroid tables of max-aggregated piecewise-linear
// terms (see linear_envelope.h).

#include "linear_envelope.h"

#include <stiffis/fuzzy/membership.h>
#include <stiffis/fuzzy/operators.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "breakpoints.h"

namespace stiffis::fuzzy::detail {
namespace {

// Per term at most 4 breakpoints for a triangle or trapezoid (feet and either the peak/shoulders
// or the two clip crossings), and per point-list vertex the vertex and one clip crossing.
constexpr std::size_t kMaxBreakpoints = 4 * kMaxTermsPerVariable + 2 * kMaxPoints;

// The bound above holds every point, so Breakpoints::overflow never rises here.
using Breaks = Breakpoints<kMaxBreakpoints>;

[[gnu::always_inline]] inline void add_breakpoints(const System& system, const LinearTerm& term,
                                                   bool clip, Breaks& bp) {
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

// Where two of n lines on [u, v] (values fu, fv at the ends) cross, as fractions t of the
// interval, ascending, between 0 and 1 (both included): between two cuts one line is lowest
// and one highest throughout. Returns the cuts written.
constexpr std::size_t kMaxCuts = kMaxTermsPerVariable * (kMaxTermsPerVariable - 1) / 2 + 2;
using Cuts = std::array<Scalar, kMaxCuts>;
[[gnu::always_inline]] inline std::size_t crossings(const Scalar* fu, const Scalar* fv,
                                                    std::size_t n, Cuts& cuts) {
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
  return cut_count;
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
  Cuts cuts;
  const std::size_t cut_count = crossings(fu, fv, n, cuts);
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
  Breaks bp;
  bp.lo = lo;
  bp.hi = hi;
  const bool clip_all = implication == Implication::kMin;
  for (std::size_t t = 0; t < count; ++t) {
    add_breakpoints(system, terms[t], clip_all && terms[t].level < 1, bp);
  }
  bp.sort_unique();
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

// ---- Exact-centroid table (reset() time, then one pass per evaluation) ----------------------

// A linear piece of a fixed polyline: from (p, fp) to (q, fq), p < q.
struct Piece {
  Scalar p, fp, q, fq;
};

// Pieces of one subset's g_S = min of its terms: at most one per interval between the members'
// vertices, plus one per crossing of two members inside an interval. A subset needing more
// leaves the output without a table (the walk serves it), never a truncated one.
constexpr std::size_t kMaxSubsetPieces = 96;
static_assert(kMaxTermsPerVariable <= 8, "the table header holds the term mask in 8 bits");

// The lower envelope of n lines on [u, v] (values fu, fv at the ends): kinks only where two
// lines cross. Appends its non-zero pieces; false when `pieces` is full.
bool append_lower_envelope(const Scalar* fu, const Scalar* fv, std::size_t n, Scalar u, Scalar v,
                           Piece* pieces, std::size_t& count) {
  Cuts cuts;
  const std::size_t cut_count = crossings(fu, fv, n, cuts);
  auto lowest = [&](Scalar t) {
    Scalar m = fu[0] + t * (fv[0] - fu[0]);
    for (std::size_t i = 1; i < n; ++i) m = min_of(m, fu[i] + t * (fv[i] - fu[i]));
    return max_of(m, Scalar(0));
  };
  Scalar x_prev = u, f_prev = lowest(0);
  for (std::size_t i = 1; i < cut_count; ++i) {
    const bool last = i + 1 == cut_count;
    Scalar x = v, f = fv[0];
    if (last) {
      for (std::size_t k = 1; k < n; ++k) f = min_of(f, fv[k]);
    } else {
      x = u + cuts[i] * (v - u);
      f = lowest(cuts[i]);
    }
    if (!(x > x_prev)) continue;
    if (f_prev != 0 || f != 0) {
      if (count == kMaxSubsetPieces) return false;
      pieces[count++] = {x_prev, f_prev, x, f};
    }
    x_prev = x;
    f_prev = f;
  }
  return true;
}

// The non-zero pieces of min over the terms in `mask` of out's memberships on its range;
// false when there are more than kMaxSubsetPieces.
bool subset_pieces(const System& system, const OutputVariable& out, std::uint32_t mask,
                   std::array<Piece, kMaxSubsetPieces>& pieces, std::size_t& count) {
  Breaks bp;
  bp.lo = out.range.min;
  bp.hi = out.range.max;
  for (std::size_t t = 0; t < out.term_count; ++t) {
    if ((mask >> t & 1u) != 0) add_breakpoints(system, {&out.terms[t].mf, 1, nullptr}, false, bp);
  }
  bp.sort_unique();
  count = 0;
  std::array<Scalar, kMaxTermsPerVariable> fu, fv;
  Scalar u = bp.lo;
  for (std::size_t i = 0; i <= bp.count; ++i) {
    const Scalar v = i < bp.count ? bp.x[i] : bp.hi;
    if (!(v > u)) continue;
    std::size_t n = 0;
    bool zero = false;
    for (std::size_t t = 0; t < out.term_count && !zero; ++t) {
      if ((mask >> t & 1u) == 0) continue;
      term_line(system, out.terms[t].mf, u, v, fu[n], fv[n]);
      zero = fu[n] == 0 && fv[n] == 0;
      ++n;
    }
    if (!zero && !append_lower_envelope(fu.data(), fv.data(), n, u, v, pieces.data(), count)) {
      return false;
    }
    u = v;
  }
  return true;
}

// Coefficients of one piece, oriented from its lower end (x_l, f_l) to its upper end
// (x_h, f_h), w = |x_h - x_l|, times the subset's sign. Clipped at s the piece follows the line
// over the fraction t of its width next to x_l and is s beyond, so
//   area   = t (w f_l + t w df / 2) + s (1 - t) w
//   moment = t (w x_l f_l + t (w (x_l df + dx f_l) / 2 + t w dx df / 3))
//            + s (1 - t) (w (x_l + x_h) / 2 + t w dx / 2),
// dx = x_h - x_l (signed), df = f_h - f_l >= 0. A flat piece (df = 0) gets the largest finite
// slope inverse, so t is 0 or 1 (or exactly 0 when s = f_l, where both forms agree).
void write_piece(const Piece& piece, Scalar sign, Scalar* c) {
  const bool rising = piece.fp <= piece.fq;
  const Scalar xl = rising ? piece.p : piece.q, xh = rising ? piece.q : piece.p;
  const Scalar fl = rising ? piece.fp : piece.fq, fh = rising ? piece.fq : piece.fp;
  const Scalar dx = xh - xl, df = fh - fl, sw = sign * (piece.q - piece.p);
  constexpr Scalar kHuge = std::numeric_limits<Scalar>::max();
  c[0] = fl;
  c[1] = df > 0 ? min_of(Scalar(1) / df, kHuge) : kHuge;
  c[2] = sw * fl;
  c[3] = sw * df / Scalar(2);
  c[4] = sw;
  c[5] = sw * xl * fl;
  c[6] = sw * (xl * df + dx * fl) / Scalar(2);
  c[7] = sw * dx * df / Scalar(3);
  c[8] = sw * (xl + xh) / Scalar(2);
  c[9] = sw * dx / Scalar(2);
}

}  // namespace

std::size_t prepare_exact_table(const System& system, const OutputVariable& out, Scalar* table,
                                std::size_t capacity, std::size_t& groups) {
  groups = 0;
  const std::size_t terms = out.term_count;
  for (std::size_t t = 0; t < terms; ++t) {
    if (!is_piecewise_linear(out.terms[t].mf.kind)) return 0;
  }
  std::array<Piece, kMaxSubsetPieces> pieces;
  std::size_t count = 0;
  // Each term's support hull: a subset whose hulls share no interval has g_S = 0.
  std::array<Scalar, kMaxTermsPerVariable> hull_lo{}, hull_hi{};
  for (std::size_t t = 0; t < terms; ++t) {
    if (!subset_pieces(system, out, std::uint32_t{1} << t, pieces, count)) return 0;
    hull_lo[t] = count > 0 ? pieces[0].p : out.range.max;
    hull_hi[t] = count > 0 ? pieces[count - 1].q : out.range.min;
  }
  std::size_t used = 0;
  for (std::uint32_t mask = 1; mask < (std::uint32_t{1} << terms); ++mask) {
    Scalar lo = out.range.min, hi = out.range.max;
    for (std::size_t t = 0; t < terms; ++t) {
      if ((mask >> t & 1u) == 0) continue;
      lo = max_of(lo, hull_lo[t]);
      hi = min_of(hi, hull_hi[t]);
    }
    if (!(lo < hi)) continue;
    if (!subset_pieces(system, out, mask, pieces, count)) return 0;
    if (count == 0) continue;
    const std::size_t need = 1 + count * kExactPieceScalars;
    if (need > capacity - used) return 0;
    const Scalar sign = std::popcount(mask) % 2 == 1 ? Scalar(1) : Scalar(-1);
    table[used++] = static_cast<Scalar>(mask | static_cast<std::uint32_t>(count) << 8);
    for (std::size_t k = 0; k < count; ++k, used += kExactPieceScalars) {
      write_piece(pieces[k], sign, table + used);
    }
    ++groups;
  }
  if (groups == 0) return 0;
  return used;
}

Moments exact_table_moments(const Scalar* table, std::size_t groups, const Scalar* level) {
  Scalar area = 0, moment = 0;
  for (std::size_t g = 0; g < groups; ++g) {
    const auto header = static_cast<std::uint32_t>(*table++);
    const std::size_t pieces = header >> 8;
    std::uint32_t mask = header & 0xffu;
    Scalar s = level[std::countr_zero(mask)];
    for (mask &= mask - 1; mask != 0; mask &= mask - 1) {
      s = min_of(s, level[std::countr_zero(mask)]);
    }
    if (s > 0) {
      for (std::size_t k = 0; k < pieces; ++k) {
        const Scalar* c = table + k * kExactPieceScalars;
        const Scalar t = min_of(max_of((s - c[0]) * c[1], Scalar(0)), Scalar(1));
        const Scalar rest = s * (Scalar(1) - t);
        area += t * (c[2] + t * c[3]) + rest * c[4];
        moment += t * (c[5] + t * (c[6] + t * c[7])) + rest * (c[8] + t * c[9]);
      }
    }
    table += pieces * kExactPieceScalars;
  }
  return {area, moment};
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
