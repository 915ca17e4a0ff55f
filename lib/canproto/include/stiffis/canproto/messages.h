#pragma once
// Encoders and decoders for the nine protocol messages (layout: protocol.h, stiffis.dbc).
//
// Encoding quantizes with round-to-nearest (ties away from zero) and SATURATES at the field's
// range, never wraps. A NaN value encodes as raw 0 and sets kEncodeNotFinite; +inf/-inf
// saturate to the field's max/min and set kEncodeClamped. Encoders always produce a complete,
// sealed frame (dlc 8, sequence in byte 6, CRC in byte 7).
//
// Decoding checks, in this order, and returns the first failure (the output is untouched then):
//   ID not the expected message -> kUnknownId, dlc != 8 -> kWrongDlc, CRC -> kBadCrc,
//   reserved bytes/bits nonzero -> kReservedNonzero, field outside its legal set -> kOutOfRange.
//
// Scalar: the physical fields and the (de)quantising arithmetic are in the core's Scalar
// (stiffis/scalar/scalar.h). Decode -> encode gives back the raw value, checked for every raw
// value of every field: always in double; in float for every field but JOINTS at |q| >= 8 rad
// (raw >= 8,000,011 urad, beyond the default limit of 2 pi, reached only by raising
// max_abs_joint_urad), where float's ulp of 0.95 urad brings a value back at most 1 urad off
// (and raw -2^23 comes back flagged kEncodeClamped). A value not decoded from a frame may quantise
// one unit apart in the two builds when it lies within float rounding of a half unit.
//
// Units: as named per field (rad, deg, N, N/mm, um, ns; damping, stability and condition number are
// dimensionless). Cost: O(1), constant work per field plus one frame CRC; no OS calls.
// Memory: no heap; messages and frames are caller-owned values. Errors: encoders never fail
// (they saturate and report EncodeFlag bits); decoders return a DecodeStatus and leave the
// output untouched on failure. Re-entrant (pure functions of their arguments).

#include <array>
#include <cstdint>

#include <stiffis/canproto/frame.h>
#include <stiffis/canproto/protocol.h>

namespace stiffis::canproto {

/// Bits returned by the encoders.
enum EncodeFlag : std::uint8_t {
  kEncodeClamped = 1u << 0,    ///< at least one value saturated at its field's range
  kEncodeNotFinite = 1u << 1,  ///< at least one value was NaN (sent as raw 0)
};

/// Why a frame was not accepted. One counter per value in DecodeCounters.
enum class DecodeStatus : std::uint8_t {
  kOk,
  kUnknownId,        ///< ID is not the message asked for (or not ours at all)
  kWrongDlc,         ///< dlc != 8
  kBadCrc,           ///< byte 7 != frame_crc()
  kReservedNonzero,  ///< a byte or bit the protocol reserves as 0 is not 0
  kOutOfRange,       ///< a field holds a value outside its legal set (joint limit, enum)
};

/// Static name of a DecodeStatus ("ok", "unknown id", "wrong dlc", ...).
[[nodiscard]] const char* to_string(DecodeStatus status);

/// Which JOINTS frame: pair 0 carries q1,q2; 1 carries q3,q4; 2 carries q5,q6.
enum class JointPair : std::uint8_t { k12 = 0, k34 = 1, k56 = 2 };

/// JOINTS_12/34/56: two joint angles.
struct JointsMessage {
  JointPair pair = JointPair::k12;  ///< which two joints
  std::array<Scalar, 2> q_rad{};    ///< angles of joints 2*pair+1, 2*pair+2 (rad)
  std::uint8_t sequence = 0;        ///< joint sample counter
};

/// LOAD: external force at the flange in the base frame.
struct LoadMessage {
  std::array<Scalar, 3> force_n{};  ///< Fx, Fy, Fz (N), +-327.67 N representable
  std::uint8_t sequence = 0;        ///< sender's counter (not checked by the assembler)
};

/// PROCESS: process parameters.
struct ProcessMessage {
  Scalar damping_ratio = 0;   ///< dimensionless, 0 .. 0.65535 representable
  std::uint8_t sequence = 0;  ///< sender's counter (not checked by the assembler)
};

/// RESULT: the cycle's main answer.
struct ResultMessage {
  Scalar working_stiffness_n_per_mm = 0;  ///< 0 .. 6553.5 N/mm representable
  Scalar deformation_um = 0;              ///< 0 .. 6553.5 um representable
  Scalar stability = 0;                   ///< 0 .. 65.535 representable (engine output)
  std::uint8_t sequence = 0;              ///< sequence of the joint sample answered
};

/// STATUS byte 0.
enum class State : std::uint8_t {
  kOk = 0,           ///< result computed from fresh input
  kStaleInput = 1,   ///< no complete joint sample within the stale timeout
  kSingular = 2,     ///< posture singular: stiffness not defined
  kNoRuleFired = 3,  ///< fuzzy engine fired no rule (default output sent)
  kFault = 4,        ///< anything else
};

/// STATUS byte 1: output term of greatest membership at the crisp stability value.
enum class StabilityClass : std::uint8_t { kLess = 0, kModerate = 1, kHigh = 2 };

/// STATUS byte 2 bits: events since the previous STATUS that went out (a STATUS the bus refused
/// passes its flags on to the next one).
enum StatusFlag : std::uint8_t {
  kFlagRulesReloaded = 1u << 0,    ///< a rule file was swapped in
  kFlagReloadRejected = 1u << 1,   ///< a rule file was rejected (old rules keep running)
  kFlagDeadlineOverrun = 1u << 2,  ///< a cycle exceeded its deadline
  kFlagCrcError = 1u << 3,         ///< an input frame failed its CRC
  kFlagSequenceGap = 1u << 4,      ///< a sequence gap or an incomplete sample
  kFlagInputClamped = 1u << 5,     ///< an input was out of range and clamped
  kFlagForeignSender = 1u << 6,    ///< a valid JOINTS frame fit no sample: another node on our IDs
  kFlagLinkWasDown = 1u << 7,      ///< the CAN link went down and came back (input was cut off)
};
/// Mask of the STATUS flag bits that may be set.
inline constexpr std::uint8_t kStatusFlagMask = 0xFF;

/// STATUS: health of the controller, published every supervision period.
struct StatusMessage {
  State state = State::kOk;                                ///< byte 0
  StabilityClass stability_class = StabilityClass::kLess;  ///< byte 1
  std::uint8_t flags = 0;                                  ///< byte 2: StatusFlag bits
  std::uint32_t compute_time_ns = 0;  ///< bytes 4-5 in 10 ns units; saturates at 655350 ns
  std::uint8_t sequence = 0;          ///< sequence of the last joint sample answered
};

/// INDICES: posture indices.
struct IndicesMessage {
  Scalar normal_stiffness_n_per_mm = 0;             ///< 0 .. 6553.5 N/mm
  Scalar min_translational_stiffness_n_per_mm = 0;  ///< 0 .. 6553.5 N/mm
  Scalar condition_number = 0;                      ///< Frobenius, 0 .. 655.35
  std::uint8_t sequence = 0;                        ///< sequence of the joint sample answered
};

/// Largest |rotation| ADVICE carries, in its 0.01 deg units: +-180.00 deg, the farthest a
/// rotation about the tool axis can be from the current one within a full turn centred on it.
inline constexpr std::int32_t kAdviceMaxAbsRotationRaw = 18000;

/// ADVICE: the posture hint, the best rotation about the tool axis that the in-loop search found
/// for one joint sample (same IK branch, same TCP). Sent only when the search succeeded: a
/// sender must not put a frame on the bus whose encode() reported kEncodeNotFinite (a NaN
/// advice is no advice; the encoder still returns a sealed frame, as every encoder does).
struct AdviceMessage {
  Scalar rotation_deg = 0;  ///< best rotation relative to the current one, +-180.00 deg
  /// The objective at that rotation (the configured stiffness objective), 0 .. 6553.5 N/mm.
  Scalar objective_n_per_mm = 0;
  Scalar gain_n_per_mm = 0;   ///< objective there minus objective now, +-3276.7 N/mm
  std::uint8_t sequence = 0;  ///< sequence of the joint sample the search started from
};

// Encoders: write a complete frame into `out`; return EncodeFlag bits (0 = exact up to
// quantization). STATUS: state > 4 is sent as kFault, class > 2 as kHigh, reserved flag bits
// are dropped; each sets kEncodeClamped.
[[nodiscard]] std::uint8_t encode(const JointsMessage& m, const ProtocolConfig& c, Frame& out);
[[nodiscard]] std::uint8_t encode(const LoadMessage& m, const ProtocolConfig& c, Frame& out);
[[nodiscard]] std::uint8_t encode(const ProcessMessage& m, const ProtocolConfig& c, Frame& out);
[[nodiscard]] std::uint8_t encode(const ResultMessage& m, const ProtocolConfig& c, Frame& out);
[[nodiscard]] std::uint8_t encode(const StatusMessage& m, const ProtocolConfig& c, Frame& out);
[[nodiscard]] std::uint8_t encode(const IndicesMessage& m, const ProtocolConfig& c, Frame& out);
[[nodiscard]] std::uint8_t encode(const AdviceMessage& m, const ProtocolConfig& c, Frame& out);

// Decoders: check `f` as described at the top; on kOk fill `out` (for JOINTS, out.pair comes
// from the frame's ID: any of the three JOINTS IDs is accepted; ADVICE refuses a rotation
// beyond kAdviceMaxAbsRotationRaw as kOutOfRange).
[[nodiscard]] DecodeStatus decode(const Frame& f, const ProtocolConfig& c, JointsMessage& out);
[[nodiscard]] DecodeStatus decode(const Frame& f, const ProtocolConfig& c, LoadMessage& out);
[[nodiscard]] DecodeStatus decode(const Frame& f, const ProtocolConfig& c, ProcessMessage& out);
[[nodiscard]] DecodeStatus decode(const Frame& f, const ProtocolConfig& c, ResultMessage& out);
[[nodiscard]] DecodeStatus decode(const Frame& f, const ProtocolConfig& c, StatusMessage& out);
[[nodiscard]] DecodeStatus decode(const Frame& f, const ProtocolConfig& c, IndicesMessage& out);
[[nodiscard]] DecodeStatus decode(const Frame& f, const ProtocolConfig& c, AdviceMessage& out);

// Raw quantizers (used by the encoders; public so that a checker can compare "after
// quantization" without building frames). Same rounding/saturation/NaN rules as above.
/// value/scale rounded and saturated to [lo, hi]; NaN -> 0 (sets kEncodeNotFinite in *flags).
[[nodiscard]] std::int32_t quantize(Scalar value, Scalar scale, std::int32_t lo, std::int32_t hi,
                                    std::uint8_t* flags);

}  // namespace stiffis::canproto
