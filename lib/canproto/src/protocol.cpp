#include <stiffis/canproto/protocol.h>

#include <stiffis/canproto/frame.h>

namespace stiffis::canproto {

ConfigStatus validate(const ProtocolConfig& config) {
  const unsigned in_lo = config.input_base_id;
  const unsigned in_hi = in_lo + kInputMessageCount - 1u;
  const unsigned out_lo = config.output_base_id;
  const unsigned out_hi = out_lo + kOutputMessageCount - 1u;
  if (in_hi > kMaxStandardId) return ConfigStatus::kInputIdsOutOfRange;
  if (out_hi > kMaxStandardId) return ConfigStatus::kOutputIdsOutOfRange;
  if (in_lo <= out_hi && out_lo <= in_hi) return ConfigStatus::kIdsOverlap;
  if (config.max_abs_joint_urad < 1 || config.max_abs_joint_urad > kInt24Max) {
    return ConfigStatus::kBadJointLimit;
  }
  return ConfigStatus::kOk;
}

const char* to_string(ConfigStatus status) {
  switch (status) {
    case ConfigStatus::kOk:
      return "ok";
    case ConfigStatus::kInputIdsOutOfRange:
      return "input base id + 4 exceeds 0x7FF";
    case ConfigStatus::kOutputIdsOutOfRange:
      return "output base id + 3 exceeds 0x7FF";
    case ConfigStatus::kIdsOverlap:
      return "input and output id ranges overlap";
    case ConfigStatus::kBadJointLimit:
      return "joint limit not in 1 .. 8388607 urad";
  }
  return "?";
}

MessageKind classify(std::uint16_t id, const ProtocolConfig& config) {
  if (id > kMaxStandardId) return MessageKind::kUnknown;
  if (id >= config.input_base_id && id < config.input_base_id + kInputMessageCount) {
    return static_cast<MessageKind>(id - config.input_base_id);
  }
  if (id >= config.output_base_id && id < config.output_base_id + kOutputMessageCount) {
    return static_cast<MessageKind>(static_cast<unsigned>(MessageKind::kResult) +
                                    (id - config.output_base_id));
  }
  return MessageKind::kUnknown;
}

std::uint16_t id_of(MessageKind kind, const ProtocolConfig& config) {
  const auto k = static_cast<unsigned>(kind);
  if (is_input(kind)) return static_cast<std::uint16_t>(config.input_base_id + k);
  if (kind == MessageKind::kUnknown) return 0xFFFF;
  return static_cast<std::uint16_t>(config.output_base_id +
                                    (k - static_cast<unsigned>(MessageKind::kResult)));
}

const char* to_string(MessageKind kind) {
  switch (kind) {
    case MessageKind::kJoints12:
      return "JOINTS_12";
    case MessageKind::kJoints34:
      return "JOINTS_34";
    case MessageKind::kJoints56:
      return "JOINTS_56";
    case MessageKind::kLoad:
      return "LOAD";
    case MessageKind::kProcess:
      return "PROCESS";
    case MessageKind::kResult:
      return "RESULT";
    case MessageKind::kStatus:
      return "STATUS";
    case MessageKind::kIndices:
      return "INDICES";
    case MessageKind::kAdvice:
      return "ADVICE";
    case MessageKind::kUnknown:
      return "UNKNOWN";
  }
  return "UNKNOWN";
}

}  // namespace stiffis::canproto
