#include <stiffis/fuzzy/term_centroid.h>

#include "aggregate.h"

namespace stiffis::fuzzy {

bool term_centroid(const System& system, const OutputVariable& output, std::size_t term,
                   Scalar& centroid) {
  const MembershipFunction& mf = output.terms[term].mf;
  if (mf.kind == MembershipKind::kSingleton) {
    centroid = mf.params[0];
    return true;
  }
  // The term alone at full strength: the aggregated set a single rule firing at 1 would give.
  detail::AggregatedSet set;
  set.system = &system;
  set.contributions[0] = {&mf, Scalar(1), Implication::kMin, Hedge::kNone, false};
  set.count = 1;
  const detail::Moments m = detail::exact_moments(set, output.range.min, output.range.max);
  if (!(m.area > 0)) return false;
  centroid = m.moment / m.area;
  return true;
}

}  // namespace stiffis::fuzzy
