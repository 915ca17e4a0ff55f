#pragma once
// Hands a freshly loaded RuleSet from the reloading (non-real-time) thread to the real-time
// cycle without a lock: two slots, one owned by the cycle, one spare; the reloader fills the
// spare and publishes it; the cycle adopts it at the top of its next wake-up, between samples.
//
//   reloader (one thread)                cycle (one thread)
//   RuleSet& s = ex.spare();             cycle::PreparedRules* r = ex.adopt(changed);  // wake-up
//   ...load into s; on success:          ...process samples with *r...
//   ex.publish();                        // prepares the engine for s, then hands it over
//
// Why it is safe: adopt() takes the pending slot with one atomic exchange, at a point where the
// cycle no longer holds any reference from its previous wake-up; spare() reclaims with an
// exchange too, so a slot is handed to the reloader only when the cycle has either never seen it
// or provably moved off it. A reload that the cycle has not adopted yet is simply replaced.
// Each slot carries the fuzzy engine memory prepared for its rules (cycle::PreparedRules), and
// publish() prepares it on the reloader's thread (fuzzy::reset: term sampling, exact-centroid
// tables), so adopting new rules costs the cycle a pointer swap and nothing else.
// Cost: adopt() is one atomic exchange; no heap after construction, no syscalls.

#include <atomic>
#include <cstdint>
#include <memory>

#include <stiffis/cycle/pipeline.h>
#include <stiffis/cycle/rule_set.h>
#include <stiffis/node/rule_source.h>

namespace stiffis::firmware {

class RuleExchange final : public node::RuleSource {
 public:
  /// Allocates both slots (start-up only). `initial` becomes the cycle's first rule set.
  explicit RuleExchange(const cycle::RuleSet& initial);

  // --- reloader side (one thread) ---
  /// A slot the cycle does not use and will not use until publish(); contents unspecified.
  cycle::RuleSet& spare();
  /// Give the spare (filled since spare()) to the cycle: assigns it the next generation and
  /// prepares the engine for it here, on the reloader's thread.
  void publish();
  /// Generation of the last published (or initial) rule set.
  [[nodiscard]] std::uint32_t published_generation() const { return generation_; }

  // --- cycle side (one thread) ---
  /// The rule set to use for this wake-up; `changed` is set when a newly published one was just
  /// adopted.
  cycle::PreparedRules* adopt(bool& changed) override {
    cycle::PreparedRules* fresh = pending_.exchange(nullptr, std::memory_order_acq_rel);
    changed = fresh != nullptr;
    if (changed) current_ = fresh;
    return current_;
  }

 private:
  std::unique_ptr<cycle::PreparedRules> slots_[2];
  std::atomic<cycle::PreparedRules*> pending_{nullptr};
  cycle::PreparedRules* current_ = nullptr;      // cycle thread only
  cycle::PreparedRules* cycle_owned_ = nullptr;  // reloader's view: the slot the cycle may hold
  cycle::PreparedRules* published_ = nullptr;    // reloader's view: published, maybe not adopted
  cycle::PreparedRules* spare_ = nullptr;        // reloader's view: handed out by spare()
  std::uint32_t generation_ = 1;
};

}  // namespace stiffis::firmware
