#include "loop/rule_exchange.h"

namespace stiffis::firmware {

RuleExchange::RuleExchange(const cycle::RuleSet& initial) {
  slots_[0] = std::make_unique<cycle::PreparedRules>();
  slots_[1] = std::make_unique<cycle::PreparedRules>();
  slots_[0]->rules = initial;
  slots_[0]->rules.generation = generation_;
  cycle::prepare_rules(*slots_[0]);
  current_ = slots_[0].get();
  cycle_owned_ = slots_[0].get();
}

cycle::RuleSet& RuleExchange::spare() {
  cycle::PreparedRules* reclaimed = pending_.exchange(nullptr, std::memory_order_acq_rel);
  if (reclaimed == nullptr && published_ != nullptr) {
    // The cycle took the published slot; it left the other one when it did.
    cycle_owned_ = published_;
  }
  published_ = nullptr;
  spare_ = cycle_owned_ == slots_[0].get() ? slots_[1].get() : slots_[0].get();
  return spare_->rules;
}

void RuleExchange::publish() {
  if (spare_ == nullptr) return;
  spare_->rules.generation = ++generation_;
  cycle::prepare_rules(*spare_);
  published_ = spare_;
  spare_ = nullptr;
  pending_.store(published_, std::memory_order_release);
}

}  // namespace stiffis::firmware
