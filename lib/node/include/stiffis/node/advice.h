#pragma once
// The node's posture hint: on every k-th published sample, the tool-axis search of
// stiffis::planner at the sample's posture, mapped to an ADVICE frame (docs/protocol.md). The
// firmware's receive cycle and the host simulator both call advise_sample() after
// answer_sample(), so the simulator's expected ADVICE is the node's own.
//
//   node::AdviceWorkspace advice_ws;                  // once per cycle instance
//   ...per sample that answer_sample() published, with the same cycle::Workspace:
//   canproto::Frame advice;
//   if (node::advise_sample(setup, cycle_ws, sample, protocol, advice_ws, advice) ==
//       node::AdviceStatus::kReady) ...send advice after RESULT and INDICES...
//
// Schedule: the published samples are counted from 1; the 1st, the k+1st, the 2k+1st, ...
// (k = AdviceSetup::every_n_cycles) are searched. A search that fails, or one whose values are
// not finite, sends nothing for that sample and leaves the last good advice as it was; the next
// search is the next scheduled sample (no retry: the schedule depends on the count alone).
//
// Units: rotation rad in the planner, 0.01 deg on the wire; objective and gain N/mm.
// Cost: a sample not due costs a counter increment; a search costs what
// planner::search_tool_axis costs (O(samples) IK + kernel calls) plus one encode.
// Memory: no heap; AdviceWorkspace is a caller-owned fixed-size value.
// Errors: an AdviceStatus and counters, never thrown. Re-entrancy: one AdviceWorkspace per
// thread (with the cycle::Workspace it follows).

#include <cstdint>

#include <stiffis/canproto/frame.h>
#include <stiffis/canproto/protocol.h>
#include <stiffis/cycle/pipeline.h>
#include <stiffis/node/sample_assembler.h>
#include <stiffis/planner/tool_axis_search.h>

namespace stiffis::node {

/// Whether and how the node publishes ADVICE (from the firmware config's advice.* keys).
struct AdviceSetup {
  bool enabled = false;                      ///< off: advise_sample() always says kOff
  std::uint32_t every_n_cycles = 1;          ///< search on every k-th published sample (>= 1)
  planner::ToolAxisSearchSettings search{};  ///< samples, range and objective of the search
};

/// What advise_sample() did.
enum class AdviceStatus : std::uint8_t {
  kOff,           ///< advice is not enabled
  kNotDue,        ///< enabled, but this sample is not a scheduled one
  kReady,         ///< the frame holds ADVICE: send it after the sample's RESULT and INDICES
  kSearchFailed,  ///< the search refused (AdviceWorkspace::last_search says why): send nothing
  kNotFinite,     ///< the search returned a NaN or infinite value: send nothing
};

/// Static English text of an AdviceStatus.
[[nodiscard]] const char* to_string(AdviceStatus status);

/// Counters of one AdviceWorkspace (64-bit: a firmware runs for months).
struct AdviceCounters {
  std::uint64_t published_samples = 0;  ///< samples passed in (the schedule's count)
  std::uint64_t searches = 0;           ///< scheduled samples searched
  std::uint64_t ready = 0;              ///< ADVICE frames built
  std::uint64_t search_failed = 0;      ///< searches the planner refused
  std::uint64_t not_finite = 0;         ///< searches with a non-finite result
  std::uint64_t saturated = 0;          ///< ADVICE frames with a value saturated at its range
};

/// Per-instance memory of the advice path.
struct AdviceWorkspace {
  stiffness::Workspace kernel{};   ///< the search's own kernel workspace (the cycle's untouched)
  planner::ToolAxisAdvice last{};  ///< the last good advice (valid when have_last)
  std::uint8_t last_sequence = 0;  ///< the sample counter it was searched for
  bool have_last = false;          ///< a search has succeeded at least once
  planner::SearchStatus last_search = planner::SearchStatus::kOk;  ///< the latest search's verdict
  AdviceCounters counters{};                                       ///< see AdviceCounters
};

/// The ADVICE frame of `advice` for the sample with counter `sequence`. Returns the
/// canproto::EncodeFlag bits (kEncodeNotFinite: do not send it).
[[nodiscard]] std::uint8_t encode_advice(const planner::ToolAxisAdvice& advice,
                                         std::uint8_t sequence,
                                         const canproto::ProtocolConfig& protocol,
                                         canproto::Frame& frame);

/// Count `sample` as published and, when it is due, search the tool axis at its joints and
/// build its ADVICE in `frame` (written only on kReady). Call once per sample that
/// answer_sample() published, right after it and with the same `cycle_ws`: the search uses the
/// kernel model that call loaded for the sample's latched force (cycle_ws.loaded_kernel).
[[nodiscard]] AdviceStatus advise_sample(const AdviceSetup& setup, const cycle::Workspace& cycle_ws,
                                         const JointSample& sample,
                                         const canproto::ProtocolConfig& protocol,
                                         AdviceWorkspace& ws, canproto::Frame& frame);

}  // namespace stiffis::node
