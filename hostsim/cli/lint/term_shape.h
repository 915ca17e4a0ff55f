#pragma once
// Host-side view of a term's membership function: its value at x (the engine's own
// fuzzy::membership, in double), and where it sits on its axis (for ranking terms low -> high).
// Used by `check` and `surface --mf`.

#include <stiffis/fuzzy/system.h>

namespace stiffis::cli {

/// Membership of `x` in `mf` (fuzzy::membership; point lists read `system.points`). In [0, 1].
[[nodiscard]] double membership_at(const fuzzy::System& system, const fuzzy::MembershipFunction& mf,
                                   double x);

/// Where a term sits on [range.min, range.max]: the centroid of its membership restricted to the
/// range (1001 samples), or the value for a singleton. Orders terms "low" to "high" even when
/// declared in another order or when shoulders make peaks ambiguous.
[[nodiscard]] double term_position(const fuzzy::System& system, const fuzzy::MembershipFunction& mf,
                                   fuzzy::Range range);

/// How wide a term is on its axis: where it is above 0 for the piecewise-linear shapes (c - a,
/// d - a, the point list's span), +-3 sigma for gaussians (above 0.011), 2 a for a bell (above
/// 0.5); infinite for a sigmoid, 0 for a singleton. For telling a term that can fall between
/// the output's samples.
[[nodiscard]] double term_width(const fuzzy::System& system, const fuzzy::MembershipFunction& mf);

}  // namespace stiffis::cli
