#pragma once
// The stiffis CAN wire protocol: message identities, base IDs and the bit layout constants
// (which lib/canproto/stiffis.dbc mirrors; tests/canproto checks the two agree).
//
// Every frame is 8 bytes: bytes 0..5 payload (little-endian fields), byte 6 the sequence
// counter, byte 7 the CRC-8 of crc8.h. Input messages sit at input_base_id + 0..4, output
// messages at output_base_id + 0..3.
//
// Cost: constants and O(1) functions. Memory: no heap; ProtocolConfig is a caller-owned value.
// Errors: validate() names the first problem of a config; id_of() returns 0xFFFF for kUnknown.
// Re-entrant (pure functions).

#include <cstdint>

#include <stiffis/scalar/scalar.h>

namespace stiffis::canproto {

/// Every message of the protocol, with its offset from its direction's base ID.
enum class MessageKind : std::uint8_t {
  kJoints12,  ///< input base + 0: q1, q2 (int24, 1 urad/bit)
  kJoints34,  ///< input base + 1: q3, q4
  kJoints56,  ///< input base + 2: q5, q6
  kLoad,      ///< input base + 3: Fx, Fy, Fz (int16, 0.01 N/bit)
  kProcess,   ///< input base + 4: damping ratio (uint16, 1e-5/bit), bytes 2..5 zero
  kResult,    ///< output base + 0: working stiffness, deformation, stability (uint16 each)
  kStatus,    ///< output base + 1: state, class, flags, reserved, compute time
  kIndices,   ///< output base + 2: normal stiffness, min translational stiffness, condition
  kAdvice,    ///< output base + 3: best tool-axis rotation, objective there, gain over now
  kUnknown,   ///< not one of ours
};

/// Default ID of JOINTS_12; the other input messages follow at +1 .. +4.
inline constexpr std::uint16_t kDefaultInputBaseId = 0x110;
/// Default ID of RESULT; STATUS, INDICES and ADVICE follow at +1, +2, +3.
inline constexpr std::uint16_t kDefaultOutputBaseId = 0x190;
/// Number of consecutive IDs used from the input base.
inline constexpr std::uint16_t kInputMessageCount = 5;
/// Number of consecutive IDs used from the output base.
/// (ADVICE's ID is reserved even when the firmware does not publish it, so that enabling it
/// never moves an ID or makes a working ID plan overlap.)
inline constexpr std::uint16_t kOutputMessageCount = 4;

/// Every protocol frame has exactly this DLC.
inline constexpr std::uint8_t kFrameDlc = 8;
/// Byte index of the sequence counter.
inline constexpr std::uint8_t kSequenceByte = 6;
/// Byte index of the CRC.
inline constexpr std::uint8_t kCrcByte = 7;

// Scales: physical value = raw * scale (offset 0 for every signal), in the core's Scalar.
inline constexpr Scalar kJointRadPerBit = Scalar(1e-6);        ///< JOINTS: 1 urad per bit
inline constexpr Scalar kForceNPerBit = Scalar(0.01);          ///< LOAD: 0.01 N per bit
inline constexpr Scalar kDampingPerBit = Scalar(1e-5);         ///< PROCESS: damping ratio per bit
inline constexpr Scalar kStiffnessNPerMmPerBit = Scalar(0.1);  ///< RESULT/INDICES/ADVICE: 0.1 N/mm
inline constexpr Scalar kDeformationUmPerBit = Scalar(0.1);  ///< RESULT deformation: 0.1 um per bit
inline constexpr Scalar kStabilityPerBit = Scalar(0.001);    ///< RESULT stability: 0.001 per bit
inline constexpr Scalar kConditionPerBit = Scalar(0.01);     ///< INDICES condition number: 0.01
inline constexpr std::uint32_t kComputeTimeNsPerBit = 10;    ///< STATUS compute time: 10 ns
inline constexpr Scalar kAdviceRotationDegPerBit = Scalar(0.01);  ///< ADVICE rotation: 0.01 deg

/// int24 range of a joint field.
inline constexpr std::int32_t kInt24Min = -(1 << 23);
/// int24 range of a joint field.
inline constexpr std::int32_t kInt24Max = (1 << 23) - 1;
/// Default decode limit for joint angles: |q| <= 2*pi rad (UR joints turn +-360 deg), in urad.
inline constexpr std::int32_t kDefaultMaxAbsJointUrad = 6'283'186;

/// Where the protocol lives on the bus and what the decoder accepts. Validate with validate().
struct ProtocolConfig {
  std::uint16_t input_base_id = kDefaultInputBaseId;    ///< ID of JOINTS_12 (11-bit)
  std::uint16_t output_base_id = kDefaultOutputBaseId;  ///< ID of RESULT (11-bit)
  /// JOINTS fields with |raw| above this (urad) decode as DecodeStatus::kOutOfRange.
  std::int32_t max_abs_joint_urad = kDefaultMaxAbsJointUrad;
};

/// Result of validate().
enum class ConfigStatus : std::uint8_t {
  kOk,
  kInputIdsOutOfRange,   ///< input_base_id + 4 > 0x7FF
  kOutputIdsOutOfRange,  ///< output_base_id + 3 > 0x7FF
  kIdsOverlap,           ///< the input and output ID ranges share an ID
  kBadJointLimit,        ///< max_abs_joint_urad not in 1 .. 2^23 - 1
};

/// Check a configuration before use (O(1)).
[[nodiscard]] ConfigStatus validate(const ProtocolConfig& config);

/// Human-readable name of a ConfigStatus (static string).
[[nodiscard]] const char* to_string(ConfigStatus status);

/// Which message `id` carries under `config` (kUnknown when none).
[[nodiscard]] MessageKind classify(std::uint16_t id, const ProtocolConfig& config);

/// The ID `kind` uses under `config` (kind must not be kUnknown; returns 0xFFFF then).
[[nodiscard]] std::uint16_t id_of(MessageKind kind, const ProtocolConfig& config);

/// True for the five robot -> controller messages.
[[nodiscard]] constexpr bool is_input(MessageKind kind) {
  return kind <= MessageKind::kProcess;
}

/// Message name as in the DBC and the issue ("JOINTS_12", ..., "UNKNOWN"); static string.
[[nodiscard]] const char* to_string(MessageKind kind);

}  // namespace stiffis::canproto
