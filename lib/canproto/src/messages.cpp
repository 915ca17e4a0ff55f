#include <stiffis/canproto/messages.h>

#include <cstddef>

#include <stiffis/canproto/crc8.h>

namespace stiffis::canproto {
namespace {

constexpr std::int32_t kU16Max = 0xFFFF;
constexpr std::int32_t kI16Min = -0x8000;
constexpr std::int32_t kI16Max = 0x7FFF;

void put_u16(Frame& f, std::size_t at, std::int32_t raw) {
  const auto v = static_cast<std::uint32_t>(raw);
  f.data[at] = static_cast<std::uint8_t>(v & 0xFFu);
  f.data[at + 1] = static_cast<std::uint8_t>((v >> 8) & 0xFFu);
}

void put_i24(Frame& f, std::size_t at, std::int32_t raw) {
  const auto v = static_cast<std::uint32_t>(raw);  // two's complement bits
  f.data[at] = static_cast<std::uint8_t>(v & 0xFFu);
  f.data[at + 1] = static_cast<std::uint8_t>((v >> 8) & 0xFFu);
  f.data[at + 2] = static_cast<std::uint8_t>((v >> 16) & 0xFFu);
}

std::int32_t get_u16(const Frame& f, std::size_t at) {
  return static_cast<std::int32_t>(static_cast<unsigned>(f.data[at]) |
                                   (static_cast<unsigned>(f.data[at + 1]) << 8));
}

std::int32_t get_i16(const Frame& f, std::size_t at) {
  const std::int32_t u = get_u16(f, at);
  return u >= 0x8000 ? u - 0x10000 : u;
}

std::int32_t get_i24(const Frame& f, std::size_t at) {
  const auto u = static_cast<std::int32_t>(static_cast<unsigned>(f.data[at]) |
                                           (static_cast<unsigned>(f.data[at + 1]) << 8) |
                                           (static_cast<unsigned>(f.data[at + 2]) << 16));
  return u >= 0x800000 ? u - 0x1000000 : u;
}

Frame blank(MessageKind kind, const ProtocolConfig& c) {
  Frame f;
  f.id = id_of(kind, c);
  f.dlc = kFrameDlc;
  return f;
}

// The checks every decoder shares, in the documented order.
DecodeStatus check_envelope(const Frame& f, bool id_matches) {
  if (!id_matches) return DecodeStatus::kUnknownId;
  if (f.dlc != kFrameDlc) return DecodeStatus::kWrongDlc;
  if (f.data[kCrcByte] != frame_crc(f)) return DecodeStatus::kBadCrc;
  return DecodeStatus::kOk;
}

bool is_kind(const Frame& f, const ProtocolConfig& c, MessageKind kind) {
  return classify(f.id, c) == kind;
}

Scalar scaled(std::int32_t raw, Scalar scale) {
  return static_cast<Scalar>(raw) * scale;
}

}  // namespace

std::int32_t quantize(Scalar value, Scalar scale, std::int32_t lo, std::int32_t hi,
                      std::uint8_t* flags) {
  std::uint8_t local = 0;
  std::int32_t raw = 0;
  if (value != value) {  // NaN: the documented stand-in is raw 0 (inside every field's range)
    local = kEncodeNotFinite;
    raw = 0 < lo ? lo : (0 > hi ? hi : 0);
  } else {
    // Division (not multiplication by 1/scale) keeps decode -> encode an exact round trip.
    const Scalar units = value / scale;
    if (units >= static_cast<Scalar>(hi) + Scalar(0.5)) {
      raw = hi;
      local = kEncodeClamped;
    } else if (units <= static_cast<Scalar>(lo) - Scalar(0.5)) {
      raw = lo;
      local = kEncodeClamped;
    } else {
      // Round half away from zero; the range check above keeps the cast defined.
      raw = units >= 0 ? static_cast<std::int32_t>(units + Scalar(0.5))
                       : -static_cast<std::int32_t>(-units + Scalar(0.5));
      if (raw > hi) raw = hi;  // units in [hi+0.5-ulp, hi+0.5) cannot round higher, but be safe
      if (raw < lo) raw = lo;
    }
  }
  if (flags != nullptr) *flags = static_cast<std::uint8_t>(*flags | local);
  return raw;
}

const char* to_string(DecodeStatus status) {
  switch (status) {
    case DecodeStatus::kOk:
      return "ok";
    case DecodeStatus::kUnknownId:
      return "unknown id";
    case DecodeStatus::kWrongDlc:
      return "wrong dlc";
    case DecodeStatus::kBadCrc:
      return "bad crc";
    case DecodeStatus::kReservedNonzero:
      return "reserved bits nonzero";
    case DecodeStatus::kOutOfRange:
      return "value out of range";
  }
  return "?";
}

// ---- encoders ----------------------------------------------------------------------------

std::uint8_t encode(const JointsMessage& m, const ProtocolConfig& c, Frame& out) {
  std::uint8_t flags = 0;
  const auto pair = static_cast<unsigned>(m.pair) > 2u ? 2u : static_cast<unsigned>(m.pair);
  if (pair != static_cast<unsigned>(m.pair)) flags |= kEncodeClamped;
  Frame f = blank(static_cast<MessageKind>(pair), c);
  put_i24(f, 0, quantize(m.q_rad[0], kJointRadPerBit, kInt24Min, kInt24Max, &flags));
  put_i24(f, 3, quantize(m.q_rad[1], kJointRadPerBit, kInt24Min, kInt24Max, &flags));
  seal(f, m.sequence);
  out = f;
  return flags;
}

std::uint8_t encode(const LoadMessage& m, const ProtocolConfig& c, Frame& out) {
  std::uint8_t flags = 0;
  Frame f = blank(MessageKind::kLoad, c);
  for (std::size_t i = 0; i < 3; ++i) {
    put_u16(f, 2 * i, quantize(m.force_n[i], kForceNPerBit, kI16Min, kI16Max, &flags));
  }
  seal(f, m.sequence);
  out = f;
  return flags;
}

std::uint8_t encode(const ProcessMessage& m, const ProtocolConfig& c, Frame& out) {
  std::uint8_t flags = 0;
  Frame f = blank(MessageKind::kProcess, c);
  put_u16(f, 0, quantize(m.damping_ratio, kDampingPerBit, 0, kU16Max, &flags));
  seal(f, m.sequence);
  out = f;
  return flags;
}

std::uint8_t encode(const ResultMessage& m, const ProtocolConfig& c, Frame& out) {
  std::uint8_t flags = 0;
  Frame f = blank(MessageKind::kResult, c);
  put_u16(f, 0, quantize(m.working_stiffness_n_per_mm, kStiffnessNPerMmPerBit, 0, kU16Max, &flags));
  put_u16(f, 2, quantize(m.deformation_um, kDeformationUmPerBit, 0, kU16Max, &flags));
  put_u16(f, 4, quantize(m.stability, kStabilityPerBit, 0, kU16Max, &flags));
  seal(f, m.sequence);
  out = f;
  return flags;
}

std::uint8_t encode(const StatusMessage& m, const ProtocolConfig& c, Frame& out) {
  std::uint8_t flags = 0;
  Frame f = blank(MessageKind::kStatus, c);
  auto state = static_cast<std::uint8_t>(m.state);
  if (state > static_cast<std::uint8_t>(State::kFault)) {
    state = static_cast<std::uint8_t>(State::kFault);
    flags |= kEncodeClamped;
  }
  auto klass = static_cast<std::uint8_t>(m.stability_class);
  if (klass > static_cast<std::uint8_t>(StabilityClass::kHigh)) {
    klass = static_cast<std::uint8_t>(StabilityClass::kHigh);
    flags |= kEncodeClamped;
  }
  if ((m.flags & ~kStatusFlagMask) != 0) flags |= kEncodeClamped;
  f.data[0] = state;
  f.data[1] = klass;
  f.data[2] = static_cast<std::uint8_t>(m.flags & kStatusFlagMask);
  f.data[3] = 0;
  std::uint32_t units = m.compute_time_ns / kComputeTimeNsPerBit;
  if (units > 0xFFFFu) {
    units = 0xFFFFu;
    flags |= kEncodeClamped;
  }
  put_u16(f, 4, static_cast<std::int32_t>(units));
  seal(f, m.sequence);
  out = f;
  return flags;
}

std::uint8_t encode(const IndicesMessage& m, const ProtocolConfig& c, Frame& out) {
  std::uint8_t flags = 0;
  Frame f = blank(MessageKind::kIndices, c);
  put_u16(f, 0, quantize(m.normal_stiffness_n_per_mm, kStiffnessNPerMmPerBit, 0, kU16Max, &flags));
  put_u16(
      f, 2,
      quantize(m.min_translational_stiffness_n_per_mm, kStiffnessNPerMmPerBit, 0, kU16Max, &flags));
  put_u16(f, 4, quantize(m.condition_number, kConditionPerBit, 0, kU16Max, &flags));
  seal(f, m.sequence);
  out = f;
  return flags;
}

std::uint8_t encode(const AdviceMessage& m, const ProtocolConfig& c, Frame& out) {
  std::uint8_t flags = 0;
  Frame f = blank(MessageKind::kAdvice, c);
  put_u16(f, 0,
          quantize(m.rotation_deg, kAdviceRotationDegPerBit, -kAdviceMaxAbsRotationRaw,
                   kAdviceMaxAbsRotationRaw, &flags));
  put_u16(f, 2, quantize(m.objective_n_per_mm, kStiffnessNPerMmPerBit, 0, kU16Max, &flags));
  put_u16(f, 4, quantize(m.gain_n_per_mm, kStiffnessNPerMmPerBit, kI16Min, kI16Max, &flags));
  seal(f, m.sequence);
  out = f;
  return flags;
}

// ---- decoders ----------------------------------------------------------------------------

DecodeStatus decode(const Frame& f, const ProtocolConfig& c, JointsMessage& out) {
  const MessageKind kind = classify(f.id, c);
  const bool joints = kind == MessageKind::kJoints12 || kind == MessageKind::kJoints34 ||
                      kind == MessageKind::kJoints56;
  if (const DecodeStatus s = check_envelope(f, joints); s != DecodeStatus::kOk) return s;
  const std::int32_t a = get_i24(f, 0);
  const std::int32_t b = get_i24(f, 3);
  const std::int32_t limit = c.max_abs_joint_urad;
  if (a > limit || a < -limit || b > limit || b < -limit) return DecodeStatus::kOutOfRange;
  out.pair = static_cast<JointPair>(static_cast<std::uint8_t>(kind));
  out.q_rad = {scaled(a, kJointRadPerBit), scaled(b, kJointRadPerBit)};
  out.sequence = f.data[kSequenceByte];
  return DecodeStatus::kOk;
}

DecodeStatus decode(const Frame& f, const ProtocolConfig& c, LoadMessage& out) {
  if (const DecodeStatus s = check_envelope(f, is_kind(f, c, MessageKind::kLoad));
      s != DecodeStatus::kOk) {
    return s;
  }
  for (std::size_t i = 0; i < 3; ++i) out.force_n[i] = scaled(get_i16(f, 2 * i), kForceNPerBit);
  out.sequence = f.data[kSequenceByte];
  return DecodeStatus::kOk;
}

DecodeStatus decode(const Frame& f, const ProtocolConfig& c, ProcessMessage& out) {
  if (const DecodeStatus s = check_envelope(f, is_kind(f, c, MessageKind::kProcess));
      s != DecodeStatus::kOk) {
    return s;
  }
  if ((f.data[2] | f.data[3] | f.data[4] | f.data[5]) != 0) return DecodeStatus::kReservedNonzero;
  out.damping_ratio = scaled(get_u16(f, 0), kDampingPerBit);
  out.sequence = f.data[kSequenceByte];
  return DecodeStatus::kOk;
}

DecodeStatus decode(const Frame& f, const ProtocolConfig& c, ResultMessage& out) {
  if (const DecodeStatus s = check_envelope(f, is_kind(f, c, MessageKind::kResult));
      s != DecodeStatus::kOk) {
    return s;
  }
  out.working_stiffness_n_per_mm = scaled(get_u16(f, 0), kStiffnessNPerMmPerBit);
  out.deformation_um = scaled(get_u16(f, 2), kDeformationUmPerBit);
  out.stability = scaled(get_u16(f, 4), kStabilityPerBit);
  out.sequence = f.data[kSequenceByte];
  return DecodeStatus::kOk;
}

DecodeStatus decode(const Frame& f, const ProtocolConfig& c, StatusMessage& out) {
  if (const DecodeStatus s = check_envelope(f, is_kind(f, c, MessageKind::kStatus));
      s != DecodeStatus::kOk) {
    return s;
  }
  if (f.data[3] != 0 || (f.data[2] & ~kStatusFlagMask) != 0) {
    return DecodeStatus::kReservedNonzero;
  }
  if (f.data[0] > static_cast<std::uint8_t>(State::kFault) ||
      f.data[1] > static_cast<std::uint8_t>(StabilityClass::kHigh)) {
    return DecodeStatus::kOutOfRange;
  }
  out.state = static_cast<State>(f.data[0]);
  out.stability_class = static_cast<StabilityClass>(f.data[1]);
  out.flags = f.data[2];
  out.compute_time_ns = static_cast<std::uint32_t>(get_u16(f, 4)) * kComputeTimeNsPerBit;
  out.sequence = f.data[kSequenceByte];
  return DecodeStatus::kOk;
}

DecodeStatus decode(const Frame& f, const ProtocolConfig& c, IndicesMessage& out) {
  if (const DecodeStatus s = check_envelope(f, is_kind(f, c, MessageKind::kIndices));
      s != DecodeStatus::kOk) {
    return s;
  }
  out.normal_stiffness_n_per_mm = scaled(get_u16(f, 0), kStiffnessNPerMmPerBit);
  out.min_translational_stiffness_n_per_mm = scaled(get_u16(f, 2), kStiffnessNPerMmPerBit);
  out.condition_number = scaled(get_u16(f, 4), kConditionPerBit);
  out.sequence = f.data[kSequenceByte];
  return DecodeStatus::kOk;
}

DecodeStatus decode(const Frame& f, const ProtocolConfig& c, AdviceMessage& out) {
  if (const DecodeStatus s = check_envelope(f, is_kind(f, c, MessageKind::kAdvice));
      s != DecodeStatus::kOk) {
    return s;
  }
  const std::int32_t rotation = get_i16(f, 0);
  if (rotation > kAdviceMaxAbsRotationRaw || rotation < -kAdviceMaxAbsRotationRaw) {
    return DecodeStatus::kOutOfRange;
  }
  out.rotation_deg = scaled(rotation, kAdviceRotationDegPerBit);
  out.objective_n_per_mm = scaled(get_u16(f, 2), kStiffnessNPerMmPerBit);
  out.gain_n_per_mm = scaled(get_i16(f, 4), kStiffnessNPerMmPerBit);
  out.sequence = f.data[kSequenceByte];
  return DecodeStatus::kOk;
}

}  // namespace stiffis::canproto
