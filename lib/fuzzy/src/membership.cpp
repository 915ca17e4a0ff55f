#include <stiffis/fuzzy/membership.h>

#include <cmath>

#include <stiffis/fuzzy/operators.h>

namespace stiffis::fuzzy {
namespace {

// MATLAB trimf / fuzzylite Triangle: 0 outside [a, c], 1 at b, linear flanks; a == b or b == c
// give a vertical flank (never a division by zero: that branch is not taken).
Scalar triangle(const std::array<Scalar, 4>& p, Scalar x) {
  const Scalar a = p[0], b = p[1], c = p[2];
  if (x < a || x > c) return 0;
  if (x == b) return 1;
  if (x < b) return (x - a) / (b - a);
  return (c - x) / (c - b);
}

// MATLAB trapmf / fuzzylite Trapezoid.
Scalar trapezoid(const std::array<Scalar, 4>& p, Scalar x) {
  const Scalar a = p[0], b = p[1], c = p[2], d = p[3];
  if (x < a || x > d) return 0;
  if (x < b) return (x - a) / (b - a);
  if (x <= c) return 1;
  if (x < d) return (d - x) / (d - c);
  return 0;
}

Scalar gaussian(Scalar mean, Scalar sigma, Scalar x) {
  return std::exp((-(x - mean) * (x - mean)) / (Scalar(2) * sigma * sigma));
}

// Piecewise linear through the vertices, flat beyond the first and last (IEC 61131-7).
Scalar point_list(const System& system, const MembershipFunction& mf, Scalar x) {
  const Point* pts = system.points.data() + mf.first_point;
  const std::size_t n = mf.point_count;
  if (n == 0) return 0;
  if (x <= pts[0].x) return pts[0].y;
  if (x >= pts[n - 1].x) return pts[n - 1].y;
  // Largest lo with pts[lo].x <= x (bounded: log2(kMaxPoints) steps).
  std::size_t lo = 0, hi = n - 1;
  while (hi - lo > 1) {
    const std::size_t mid = (lo + hi) / 2;
    if (pts[mid].x <= x) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  if (x == pts[lo].x) return pts[lo].y;
  const Point& p0 = pts[lo];
  const Point& p1 = pts[hi];
  return (p1.y - p0.y) / (p1.x - p0.x) * (x - p0.x) + p0.y;
}

}  // namespace

Scalar membership(const System& system, const MembershipFunction& mf, Scalar x) {
  if (x != x) return x;
  const auto& p = mf.params;
  switch (mf.kind) {
    case MembershipKind::kTriangle:
      return triangle(p, x);
    case MembershipKind::kTrapezoid:
      return trapezoid(p, x);
    case MembershipKind::kGaussian:
      return gaussian(p[0], p[1], x);
    case MembershipKind::kGaussian2: {
      const Scalar left = x < p[0] ? gaussian(p[0], p[1], x) : Scalar(1);
      const Scalar right = x > p[2] ? gaussian(p[2], p[3], x) : Scalar(1);
      return left * right;
    }
    case MembershipKind::kBell:
      return Scalar(1) / (Scalar(1) + std::pow(std::abs((x - p[2]) / p[0]), Scalar(2) * p[1]));
    case MembershipKind::kSigmoid:
      return Scalar(1) / (Scalar(1) + std::exp(-p[0] * (x - p[1])));
    case MembershipKind::kSingleton:
      return x == p[0] ? Scalar(1) : Scalar(0);
    case MembershipKind::kPointList:
      return point_list(system, mf, x);
  }
  return 0;
}

Scalar consequent_membership(const System& system, const Consequent& c, Scalar x) {
  const Scalar mu = membership(system, system.outputs[c.variable].terms[c.term].mf, x);
  const Scalar hedged = apply_hedge(c.hedge, mu);
  return c.negated ? Scalar(1) - hedged : hedged;
}

int dominant_term(const OutputVariable& output, const System& system, Scalar x) {
  int best = -1;
  Scalar best_mu = -1;
  for (std::size_t t = 0; t < output.term_count && t < kMaxTermsPerVariable; ++t) {
    const Scalar mu = membership(system, output.terms[t].mf, x);
    if (mu > best_mu) {
      best_mu = mu;
      best = static_cast<int>(t);
    }
  }
  return best;
}

}  // namespace stiffis::fuzzy
