#include <stiffis/node/answer.h>

namespace stiffis::node {
namespace {

template <typename Rules>
cycle::CycleStatus answer_with(const cycle::Model& model, Rules& rules, cycle::Workspace& ws,
                               const JointSample& sample, const std::array<Scalar, 3>& force_n,
                               Scalar damping_ratio, const canproto::ProtocolConfig& protocol,
                               cycle::Result& result, ResultFrames& frames,
                               std::uint8_t& encode_flags) {
  kinematics::JointVector q_rad;
  for (std::size_t j = 0; j < kinematics::kJointCount; ++j) {
    q_rad[static_cast<Eigen::Index>(j)] = sample.q_rad[j];
  }
  const cycle::CycleStatus status =
      cycle::process(model, rules, ws, q_rad, force_n, damping_ratio, result);
  encode_flags = status == cycle::CycleStatus::kPublished
                     ? encode_answer(result, sample.sequence, protocol, frames)
                     : std::uint8_t{0};
  return status;
}

}  // namespace

canproto::State to_wire(cycle::State state) {
  switch (state) {
    case cycle::State::kOk:
      return canproto::State::kOk;
    case cycle::State::kSingular:
      return canproto::State::kSingular;
    case cycle::State::kNoRuleFired:
      return canproto::State::kNoRuleFired;
    case cycle::State::kFault:
      return canproto::State::kFault;
  }
  return canproto::State::kFault;
}

canproto::StabilityClass to_wire(cycle::StabilityClass stability_class) {
  switch (stability_class) {
    case cycle::StabilityClass::kLess:
      return canproto::StabilityClass::kLess;
    case cycle::StabilityClass::kModerate:
      return canproto::StabilityClass::kModerate;
    case cycle::StabilityClass::kHigh:
      return canproto::StabilityClass::kHigh;
  }
  return canproto::StabilityClass::kLess;
}

std::uint8_t status_flags(const cycle::Result& result) {
  return result.inputs_clamped ? std::uint8_t{canproto::kFlagInputClamped} : std::uint8_t{0};
}

std::uint8_t encode_answer(const cycle::Result& result, std::uint8_t sequence,
                           const canproto::ProtocolConfig& protocol, ResultFrames& frames) {
  canproto::ResultMessage message;
  message.working_stiffness_n_per_mm = result.working_stiffness_n_per_mm;
  message.deformation_um = result.deformation_um;
  message.stability = result.stability;
  message.sequence = sequence;
  canproto::IndicesMessage indices;
  indices.normal_stiffness_n_per_mm = result.normal_stiffness_n_per_mm;
  indices.min_translational_stiffness_n_per_mm = result.min_stiffness_n_per_mm;
  indices.condition_number = result.condition_number;
  indices.sequence = sequence;
  const std::uint8_t flags = canproto::encode(message, protocol, frames.result);
  return static_cast<std::uint8_t>(flags | canproto::encode(indices, protocol, frames.indices));
}

cycle::CycleStatus answer_sample(const cycle::Model& model, cycle::PreparedRules& rules,
                                 cycle::Workspace& ws, const JointSample& sample,
                                 const std::array<Scalar, 3>& force_n, Scalar damping_ratio,
                                 const canproto::ProtocolConfig& protocol, cycle::Result& result,
                                 ResultFrames& frames, std::uint8_t& encode_flags) {
  return answer_with(model, rules, ws, sample, force_n, damping_ratio, protocol, result, frames,
                     encode_flags);
}

cycle::CycleStatus answer_sample(const cycle::Model& model, const cycle::RuleSet& rules,
                                 cycle::Workspace& ws, const JointSample& sample,
                                 const std::array<Scalar, 3>& force_n, Scalar damping_ratio,
                                 const canproto::ProtocolConfig& protocol, cycle::Result& result,
                                 ResultFrames& frames, std::uint8_t& encode_flags) {
  return answer_with(model, rules, ws, sample, force_n, damping_ratio, protocol, result, frames,
                     encode_flags);
}

canproto::StatusMessage status_for(const cycle::Result& result, std::uint8_t sequence) {
  canproto::StatusMessage status;
  status.state = to_wire(result.state);
  status.stability_class = to_wire(result.stability_class);
  status.flags = status_flags(result);
  status.sequence = sequence;
  return status;
}

}  // namespace stiffis::node
