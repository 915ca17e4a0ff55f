#include "loop/rule_exchange.h"

namespace stiffis::firmware {

RuleExchange::RuleExchange(const cycle::RuleSet& initial) {
  slots_[0] = std::make_unique<cycle::RuleSet>(initial);
  slots_[1] = std::make_unique<cycle::RuleSet>();
  slots_[0]->generation = generation_;
  current_ = slots_[0].get();
  cycle_owned_ = slots_[0].get();
}

cycle::RuleSet& RuleExchange::spare() {
  cycle::RuleSet* reclaimed = pending_.exchange(nullptr, std::memory_order_acq_rel);
  if (reclaimed == nullptr && published_ != nullptr) {
    // The cycle took the published slot; it left the other one when it did.
    cycle_owned_ = published_;
  }
  published_ = nullptr;
  spare_ = cycle_owned_ == slots_[0].get() ? slots_[1].get() : slots_[0].get();
  return *spare_;
}

void RuleExchange::publish() {
  if (spare_ == nullptr) return;
  spare_->generation = ++generation_;
  published_ = spare_;
  spare_ = nullptr;
  pending_.store(published_, std::memory_order_release);
}

}  // namespace stiffis::firmware
