#include <stiffis/node/advice.h>

#include <cmath>
#include <numbers>

#include <stiffis/canproto/messages.h>

namespace stiffis::node {

const char* to_string(AdviceStatus status) {
  switch (status) {
    case AdviceStatus::kOff:
      return "advice off";
    case AdviceStatus::kNotDue:
      return "not a scheduled sample";
    case AdviceStatus::kReady:
      return "advice ready";
    case AdviceStatus::kSearchFailed:
      return "tool-axis search refused";
    case AdviceStatus::kNotFinite:
      return "tool-axis search returned a non-finite value";
  }
  return "unknown advice status";
}

std::uint8_t encode_advice(const planner::ToolAxisAdvice& advice, std::uint8_t sequence,
                           const canproto::ProtocolConfig& protocol, canproto::Frame& frame) {
  canproto::AdviceMessage message;
  message.rotation_deg = advice.rotation_rad * (180 / std::numbers::pi_v<Scalar>);
  message.objective_n_per_mm = advice.objective_best;
  message.gain_n_per_mm = advice.objective_best - advice.objective_now;
  message.sequence = sequence;
  return canproto::encode(message, protocol, frame);
}

AdviceStatus advise_sample(const AdviceSetup& setup, const cycle::Workspace& cycle_ws,
                           const JointSample& sample, const canproto::ProtocolConfig& protocol,
                           AdviceWorkspace& ws, canproto::Frame& frame) {
  if (!setup.enabled) return AdviceStatus::kOff;
  const std::uint64_t count = ++ws.counters.published_samples;
  const std::uint64_t every = setup.every_n_cycles == 0 ? 1 : setup.every_n_cycles;
  if ((count - 1) % every != 0) return AdviceStatus::kNotDue;

  ++ws.counters.searches;
  kinematics::JointVector q_rad;
  for (std::size_t j = 0; j < kinematics::kJointCount; ++j) {
    q_rad[static_cast<Eigen::Index>(j)] = sample.q_rad[j];
  }
  planner::ToolAxisAdvice found;
  ws.last_search =
      planner::search_tool_axis(cycle_ws.loaded_kernel, ws.kernel, q_rad, setup.search, found);
  if (ws.last_search != planner::SearchStatus::kOk) {
    ++ws.counters.search_failed;
    return AdviceStatus::kSearchFailed;
  }
  canproto::Frame built;
  const std::uint8_t flags = encode_advice(found, sample.sequence, protocol, built);
  if ((flags & canproto::kEncodeNotFinite) != 0) {
    ++ws.counters.not_finite;
    return AdviceStatus::kNotFinite;
  }
  if ((flags & canproto::kEncodeClamped) != 0) ++ws.counters.saturated;
  ++ws.counters.ready;
  ws.last = found;
  ws.last_sequence = sample.sequence;
  ws.have_last = true;
  frame = built;
  return AdviceStatus::kReady;
}

}  // namespace stiffis::node
