#pragma once
// Where the receive cycle takes its rules from at every wake-up, passed in: the firmware's
// lock-free two-slot exchange (hot reload), or a single fixed rule set on a target without
// reload.
//
// Contract for implementations: adopt() is called by the cycle's thread only, between samples;
// O(1), no heap, no blocking, no lock. It returns the rule set to use until the next adopt()
// (never null) and sets `changed` when that is a newly published one. The returned rules (and
// their prepared engine memory) stay valid and untouched by others until a later adopt()
// returns another one.

#include <stiffis/cycle/pipeline.h>

namespace stiffis::node {

class RuleSource {
 public:
  virtual ~RuleSource() = default;
  /// The rules for this wake-up; `changed` is set when they differ from the previous ones.
  virtual cycle::PreparedRules* adopt(bool& changed) = 0;
};

}  // namespace stiffis::node
