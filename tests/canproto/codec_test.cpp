// Message codec: exact byte layouts, round trips, saturation at both ends of every field, NaN,
// and every malformed-frame class for every message.
// readme-tests: can-codec
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include <stiffis/canproto/crc8.h>
#include <stiffis/canproto/messages.h>
#include <stiffis/canproto/protocol.h>

namespace stiffis::canproto {
namespace {

const ProtocolConfig kDefault{};
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

Frame bytes(std::uint16_t id, std::array<std::uint8_t, 6> payload, std::uint8_t seq) {
  Frame f;
  f.id = id;
  f.dlc = 8;
  for (std::size_t i = 0; i < 6; ++i) f.data[i] = payload[i];
  seal(f, seq);
  return f;
}

// ---- layout: hand-computed frames -------------------------------------------------------

TEST(CodecLayout, JointsIsInt24LittleEndianMicroradians) {
  JointsMessage m;
  m.pair = JointPair::k34;
  m.q_rad = {1.0, -1.0};  // 1000000 = 0x0F4240; -1000000 = 0xF0BDC0
  m.sequence = 7;
  Frame f;
  EXPECT_EQ(encode(m, kDefault, f), 0);
  EXPECT_EQ(f, bytes(0x111, {0x40, 0x42, 0x0F, 0xC0, 0xBD, 0xF0}, 7));
}

TEST(CodecLayout, LoadIsThreeInt16InCentinewtons) {
  LoadMessage m;
  m.force_n = {1.5, -50.0, 327.67};  // 150 = 0x0096, -5000 = 0xEC78, 32767 = 0x7FFF
  m.sequence = 1;
  Frame f;
  EXPECT_EQ(encode(m, kDefault, f), 0);
  EXPECT_EQ(f, bytes(0x113, {0x96, 0x00, 0x78, 0xEC, 0xFF, 0x7F}, 1));
}

TEST(CodecLayout, ProcessIsUint16DampingThenZeros) {
  ProcessMessage m;
  m.damping_ratio = 0.0485;  // 4850 = 0x12F2
  Frame f;
  EXPECT_EQ(encode(m, kDefault, f), 0);
  EXPECT_EQ(f, bytes(0x114, {0xF2, 0x12, 0, 0, 0, 0}, 0));
}

TEST(CodecLayout, ResultStatusIndices) {
  Frame f;
  ResultMessage r{1234.5, 12.3, 0.734, 200};  // 12345 = 0x3039, 123 = 0x007B, 734 = 0x02DE
  EXPECT_EQ(encode(r, kDefault, f), 0);
  EXPECT_EQ(f, bytes(0x190, {0x39, 0x30, 0x7B, 0x00, 0xDE, 0x02}, 200));

  StatusMessage s;
  s.state = State::kSingular;
  s.stability_class = StabilityClass::kModerate;
  s.flags = kFlagCrcError | kFlagSequenceGap;
  s.compute_time_ns = 12340;  // 1234 = 0x04D2
  s.sequence = 9;
  EXPECT_EQ(encode(s, kDefault, f), 0);
  EXPECT_EQ(f, bytes(0x191, {2, 1, 0x18, 0, 0xD2, 0x04}, 9));

  IndicesMessage i{100.0, 0.1, 12.34, 3};  // 1000 = 0x03E8, 1, 1234 = 0x04D2
  EXPECT_EQ(encode(i, kDefault, f), 0);
  EXPECT_EQ(f, bytes(0x192, {0xE8, 0x03, 0x01, 0x00, 0xD2, 0x04}, 3));
}

TEST(CodecLayout, AdviceIsInt16CentidegreesThenTwoStiffnessFieldsAtOutputPlusThree) {
  // -12.34 deg = -1234 = 0xFB2E; 1530.5 N/mm = 15305 = 0x3BC9; -0.3 N/mm = -3 = 0xFFFD
  AdviceMessage a{-12.34, 1530.5, -0.3, 77};
  Frame f;
  EXPECT_EQ(encode(a, kDefault, f), 0);
  EXPECT_EQ(f, bytes(0x193, {0x2E, 0xFB, 0xC9, 0x3B, 0xFD, 0xFF}, 77));
  EXPECT_EQ(classify(0x193, kDefault), MessageKind::kAdvice);
  EXPECT_EQ(id_of(MessageKind::kAdvice, kDefault), 0x193);
  EXPECT_FALSE(is_input(MessageKind::kAdvice));
}

TEST(CodecLayout, BaseIdsAreConfigurable) {
  ProtocolConfig c;
  c.input_base_id = 0x300;
  c.output_base_id = 0x020;
  ASSERT_EQ(validate(c), ConfigStatus::kOk);
  Frame f;
  JointsMessage j;
  j.pair = JointPair::k56;
  (void)encode(j, c, f);
  EXPECT_EQ(f.id, 0x302);
  (void)encode(AdviceMessage{}, c, f);
  EXPECT_EQ(f.id, 0x023);
  (void)encode(IndicesMessage{}, c, f);
  EXPECT_EQ(f.id, 0x022);
  IndicesMessage back;
  EXPECT_EQ(decode(f, c, back), DecodeStatus::kOk);
  EXPECT_EQ(decode(f, kDefault, back), DecodeStatus::kUnknownId);
  EXPECT_EQ(classify(0x304, c), MessageKind::kProcess);
  EXPECT_EQ(classify(0x305, c), MessageKind::kUnknown);
  EXPECT_EQ(classify(0x110, c), MessageKind::kUnknown);
}

TEST(CodecConfig, ValidateRefusesBadRanges) {
  ProtocolConfig c;
  EXPECT_EQ(validate(c), ConfigStatus::kOk);
  c.input_base_id = 0x7FC;
  EXPECT_EQ(validate(c), ConfigStatus::kInputIdsOutOfRange);
  c.input_base_id = 0x7FB;
  EXPECT_EQ(validate(c), ConfigStatus::kOk);
  c = {};
  c.output_base_id = 0x7FD;  // ADVICE would be 0x800
  EXPECT_EQ(validate(c), ConfigStatus::kOutputIdsOutOfRange);
  c.output_base_id = 0x7FC;
  EXPECT_EQ(validate(c), ConfigStatus::kOk);
  c = {};
  c.output_base_id = 0x114;  // RESULT on PROCESS
  EXPECT_EQ(validate(c), ConfigStatus::kIdsOverlap);
  c.output_base_id = 0x10E;  // INDICES on JOINTS_12
  EXPECT_EQ(validate(c), ConfigStatus::kIdsOverlap);
  c.output_base_id = 0x10D;  // ADVICE on JOINTS_12: reserved even when not published
  EXPECT_EQ(validate(c), ConfigStatus::kIdsOverlap);
  c.output_base_id = 0x10C;  // adjacent, no overlap
  EXPECT_EQ(validate(c), ConfigStatus::kOk);
  c = {};
  c.max_abs_joint_urad = 0;
  EXPECT_EQ(validate(c), ConfigStatus::kBadJointLimit);
  c.max_abs_joint_urad = kInt24Max + 1;
  EXPECT_EQ(validate(c), ConfigStatus::kBadJointLimit);
  EXPECT_STRNE(to_string(ConfigStatus::kIdsOverlap), "?");
}

// ---- round trips -------------------------------------------------------------------------

TEST(CodecRoundTrip, EveryMessageRandomValuesWithinHalfAnLsb) {
  std::mt19937_64 rng(42);
  auto uni = [&](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  for (int n = 0; n < 5000; ++n) {
    const auto seq = static_cast<std::uint8_t>(n);
    Frame f;
    JointsMessage j;
    j.pair = static_cast<JointPair>(n % 3);
    j.q_rad = {uni(-6.28, 6.28), uni(-6.28, 6.28)};
    j.sequence = seq;
    ASSERT_EQ(encode(j, kDefault, f), 0);
    JointsMessage jb;
    ASSERT_EQ(decode(f, kDefault, jb), DecodeStatus::kOk);
    EXPECT_EQ(jb.pair, j.pair);
    EXPECT_EQ(jb.sequence, seq);
    for (std::size_t k = 0; k < 2; ++k) EXPECT_NEAR(jb.q_rad[k], j.q_rad[k], 0.5e-6 + 1e-12);
    Frame again;  // decode -> encode reproduces the frame bit for bit
    ASSERT_EQ(encode(jb, kDefault, again), 0);
    EXPECT_EQ(again, f);

    LoadMessage l{{uni(-327, 327), uni(-327, 327), uni(-327, 327)}, seq};
    ASSERT_EQ(encode(l, kDefault, f), 0);
    LoadMessage lb;
    ASSERT_EQ(decode(f, kDefault, lb), DecodeStatus::kOk);
    for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(lb.force_n[k], l.force_n[k], 0.005 + 1e-9);
    ASSERT_EQ(encode(lb, kDefault, again), 0);
    EXPECT_EQ(again, f);

    ProcessMessage p{uni(0, 0.655), seq};
    ASSERT_EQ(encode(p, kDefault, f), 0);
    ProcessMessage pb;
    ASSERT_EQ(decode(f, kDefault, pb), DecodeStatus::kOk);
    EXPECT_NEAR(pb.damping_ratio, p.damping_ratio, 0.5e-5 + 1e-12);
    ASSERT_EQ(encode(pb, kDefault, again), 0);
    EXPECT_EQ(again, f);

    ResultMessage r{uni(0, 6553), uni(0, 6553), uni(0, 65.5), seq};
    ASSERT_EQ(encode(r, kDefault, f), 0);
    ResultMessage rb;
    ASSERT_EQ(decode(f, kDefault, rb), DecodeStatus::kOk);
    EXPECT_NEAR(rb.working_stiffness_n_per_mm, r.working_stiffness_n_per_mm, 0.05 + 1e-9);
    EXPECT_NEAR(rb.deformation_um, r.deformation_um, 0.05 + 1e-9);
    EXPECT_NEAR(rb.stability, r.stability, 0.0005 + 1e-12);
    ASSERT_EQ(encode(rb, kDefault, again), 0);
    EXPECT_EQ(again, f);

    StatusMessage s;
    s.state = static_cast<State>(n % 5);
    s.stability_class = static_cast<StabilityClass>(n % 3);
    s.flags = static_cast<std::uint8_t>(n & kStatusFlagMask);
    s.compute_time_ns = static_cast<std::uint32_t>(rng() % 655351) / 10 * 10;
    s.sequence = seq;
    ASSERT_EQ(encode(s, kDefault, f), 0);
    StatusMessage sb;
    ASSERT_EQ(decode(f, kDefault, sb), DecodeStatus::kOk);
    EXPECT_EQ(sb.state, s.state);
    EXPECT_EQ(sb.stability_class, s.stability_class);
    EXPECT_EQ(sb.flags, s.flags);
    EXPECT_EQ(sb.compute_time_ns, s.compute_time_ns);
    EXPECT_EQ(sb.sequence, seq);

    IndicesMessage i{uni(0, 6553), uni(0, 6553), uni(0, 655), seq};
    ASSERT_EQ(encode(i, kDefault, f), 0);
    IndicesMessage ib;
    ASSERT_EQ(decode(f, kDefault, ib), DecodeStatus::kOk);
    EXPECT_NEAR(ib.normal_stiffness_n_per_mm, i.normal_stiffness_n_per_mm, 0.05 + 1e-9);
    EXPECT_NEAR(ib.min_translational_stiffness_n_per_mm, i.min_translational_stiffness_n_per_mm,
                0.05 + 1e-9);
    EXPECT_NEAR(ib.condition_number, i.condition_number, 0.005 + 1e-9);
    ASSERT_EQ(encode(ib, kDefault, again), 0);
    EXPECT_EQ(again, f);

    AdviceMessage a{uni(-180, 180), uni(0, 6553), uni(-3276, 3276), seq};
    ASSERT_EQ(encode(a, kDefault, f), 0);
    AdviceMessage ab;
    ASSERT_EQ(decode(f, kDefault, ab), DecodeStatus::kOk);
    EXPECT_NEAR(ab.rotation_deg, a.rotation_deg, 0.005 + 1e-9);
    EXPECT_NEAR(ab.objective_n_per_mm, a.objective_n_per_mm, 0.05 + 1e-9);
    EXPECT_NEAR(ab.gain_n_per_mm, a.gain_n_per_mm, 0.05 + 1e-9);
    EXPECT_EQ(ab.sequence, seq);
    ASSERT_EQ(encode(ab, kDefault, again), 0);
    EXPECT_EQ(again, f);
  }
}

TEST(CodecRoundTrip, RoundsHalfAwayFromZero) {
  std::uint8_t flags = 0;
  EXPECT_EQ(quantize(0.25, 0.5, -10, 10, &flags), 1);  // 0.5 units -> 1
  EXPECT_EQ(quantize(-0.25, 0.5, -10, 10, &flags), -1);
  EXPECT_EQ(quantize(0.24, 0.5, -10, 10, &flags), 0);
  EXPECT_EQ(quantize(-0.24, 0.5, -10, 10, &flags), 0);
  EXPECT_EQ(flags, 0);
}

// ---- saturation and NaN ------------------------------------------------------------------

TEST(CodecSaturation, JointsSaturateAtInt24BothEnds) {
  Frame f;
  JointsMessage m;
  m.q_rad = {100.0, -100.0};
  EXPECT_EQ(encode(m, kDefault, f), kEncodeClamped);
  EXPECT_EQ(f.data[0], 0xFF);
  EXPECT_EQ(f.data[1], 0xFF);
  EXPECT_EQ(f.data[2], 0x7F);  // +8388607, not wrapped to negative
  EXPECT_EQ(f.data[3], 0x00);
  EXPECT_EQ(f.data[4], 0x00);
  EXPECT_EQ(f.data[5], 0x80);  // -8388608
  m.q_rad = {kInf, -kInf};
  Frame g;
  EXPECT_EQ(encode(m, kDefault, g), kEncodeClamped);
  EXPECT_EQ(g, f);
  // 8.3886075 rad rounds to the maximum without being "clamped".
  m.q_rad = {8.3886070, -8.3886080};
  EXPECT_EQ(encode(m, kDefault, g), 0);
  EXPECT_EQ(g, f);
}

TEST(CodecSaturation, UnsignedFieldsSaturateAtZeroAndMax) {
  Frame f;
  ResultMessage r{-5.0, 1e9, -kInf, 0};
  EXPECT_EQ(encode(r, kDefault, f), kEncodeClamped);
  EXPECT_EQ(f.data[0], 0);
  EXPECT_EQ(f.data[1], 0);
  EXPECT_EQ(f.data[2], 0xFF);
  EXPECT_EQ(f.data[3], 0xFF);
  EXPECT_EQ(f.data[4], 0);
  EXPECT_EQ(f.data[5], 0);
  ResultMessage back;
  ASSERT_EQ(decode(f, kDefault, back), DecodeStatus::kOk);
  EXPECT_DOUBLE_EQ(back.deformation_um, 6553.5);

  IndicesMessage i{7000.0, -1.0, 1000.0, 0};
  EXPECT_EQ(encode(i, kDefault, f), kEncodeClamped);
  IndicesMessage ib;
  ASSERT_EQ(decode(f, kDefault, ib), DecodeStatus::kOk);
  EXPECT_DOUBLE_EQ(ib.normal_stiffness_n_per_mm, 6553.5);
  EXPECT_DOUBLE_EQ(ib.min_translational_stiffness_n_per_mm, 0.0);
  EXPECT_DOUBLE_EQ(ib.condition_number, 655.35);

  ProcessMessage p{1.0, 0};
  EXPECT_EQ(encode(p, kDefault, f), kEncodeClamped);
  ProcessMessage pb;
  ASSERT_EQ(decode(f, kDefault, pb), DecodeStatus::kOk);
  EXPECT_DOUBLE_EQ(pb.damping_ratio, 0.65535);
  p.damping_ratio = -0.1;
  EXPECT_EQ(encode(p, kDefault, f), kEncodeClamped);
  ASSERT_EQ(decode(f, kDefault, pb), DecodeStatus::kOk);
  EXPECT_DOUBLE_EQ(pb.damping_ratio, 0.0);
}

TEST(CodecSaturation, LoadSaturatesAtInt16BothEnds) {
  Frame f;
  LoadMessage l{{400.0, -400.0, 0.0}, 0};
  EXPECT_EQ(encode(l, kDefault, f), kEncodeClamped);
  LoadMessage back;
  ASSERT_EQ(decode(f, kDefault, back), DecodeStatus::kOk);
  EXPECT_DOUBLE_EQ(back.force_n[0], 327.67);
  EXPECT_DOUBLE_EQ(back.force_n[1], -327.68);
}

TEST(CodecSaturation, StatusComputeTimeAndEnumsSaturate) {
  Frame f;
  StatusMessage s;
  s.compute_time_ns = 10'000'000;  // 10 ms -> 65535 units
  EXPECT_EQ(encode(s, kDefault, f), kEncodeClamped);
  StatusMessage back;
  ASSERT_EQ(decode(f, kDefault, back), DecodeStatus::kOk);
  EXPECT_EQ(back.compute_time_ns, 655350u);
  s.compute_time_ns = 655359;  // truncates to 65535 units: within range, not clamped
  EXPECT_EQ(encode(s, kDefault, f), 0);
  s.compute_time_ns = 0;
  s.state = static_cast<State>(9);
  s.stability_class = static_cast<StabilityClass>(7);
  s.flags = 0xFF;
  EXPECT_EQ(encode(s, kDefault, f), kEncodeClamped);
  ASSERT_EQ(decode(f, kDefault, back), DecodeStatus::kOk);
  EXPECT_EQ(back.state, State::kFault);
  EXPECT_EQ(back.stability_class, StabilityClass::kHigh);
  EXPECT_EQ(back.flags, kStatusFlagMask);
}

TEST(CodecSaturation, AdviceSaturatesAtItsRangeNeverWraps) {
  Frame f;
  AdviceMessage a{400.0, 7000.0, 4000.0, 0};
  EXPECT_EQ(encode(a, kDefault, f), kEncodeClamped);
  AdviceMessage back;
  ASSERT_EQ(decode(f, kDefault, back), DecodeStatus::kOk);
  EXPECT_DOUBLE_EQ(back.rotation_deg, 180.0);  // not 400 - 360 = 40: saturated, not wrapped
  EXPECT_DOUBLE_EQ(back.objective_n_per_mm, 6553.5);
  EXPECT_DOUBLE_EQ(back.gain_n_per_mm, 3276.7);
  a = {-kInf, -1.0, -4000.0, 0};
  EXPECT_EQ(encode(a, kDefault, f), kEncodeClamped);
  ASSERT_EQ(decode(f, kDefault, back), DecodeStatus::kOk);
  EXPECT_DOUBLE_EQ(back.rotation_deg, -180.0);
  EXPECT_DOUBLE_EQ(back.objective_n_per_mm, 0.0);
  EXPECT_DOUBLE_EQ(back.gain_n_per_mm, -3276.8);
  // 180.004 deg rounds to the limit without being "clamped"; 180.005 is clamped.
  a = {180.004, 0.0, 0.0, 0};
  EXPECT_EQ(encode(a, kDefault, f), 0);
  a.rotation_deg = 180.005;
  EXPECT_EQ(encode(a, kDefault, f), kEncodeClamped);
}

TEST(CodecSaturation, AdviceNaNIsFlaggedSoTheSenderRefusesIt) {
  Frame f;
  for (int field = 0; field < 3; ++field) {
    AdviceMessage a{10.0, 1000.0, 5.0, 1};
    (field == 0 ? a.rotation_deg : field == 1 ? a.objective_n_per_mm : a.gain_n_per_mm) = kNaN;
    EXPECT_EQ(encode(a, kDefault, f) & kEncodeNotFinite, kEncodeNotFinite) << field;
  }
  EXPECT_EQ(encode(AdviceMessage{10.0, 1000.0, 5.0, 1}, kDefault, f), 0);
}

TEST(CodecSaturation, NaNEncodesAsZeroWithAFlag) {
  Frame f;
  ResultMessage r{kNaN, 10.0, kNaN, 0};
  EXPECT_EQ(encode(r, kDefault, f), kEncodeNotFinite);
  ResultMessage back;
  ASSERT_EQ(decode(f, kDefault, back), DecodeStatus::kOk);
  EXPECT_EQ(back.working_stiffness_n_per_mm, 0.0);
  EXPECT_DOUBLE_EQ(back.deformation_um, 10.0);
  EXPECT_EQ(back.stability, 0.0);
  JointsMessage j;
  j.q_rad = {kNaN, 1e3};
  EXPECT_EQ(encode(j, kDefault, f), kEncodeNotFinite | kEncodeClamped);
  EXPECT_EQ(f.data[0] | f.data[1] | f.data[2], 0);
}

// ---- malformed frames: every class, every message ----------------------------------------

struct AnyMessage {
  MessageKind kind;
  Frame frame;
};

std::vector<AnyMessage> one_of_each() {
  std::vector<AnyMessage> all;
  Frame f;
  for (int p = 0; p < 3; ++p) {
    JointsMessage j;
    j.pair = static_cast<JointPair>(p);
    j.q_rad = {0.5, -0.25};
    j.sequence = 17;
    (void)encode(j, kDefault, f);
    all.push_back({static_cast<MessageKind>(p), f});
  }
  (void)encode(LoadMessage{{1, 2, 3}, 17}, kDefault, f);
  all.push_back({MessageKind::kLoad, f});
  (void)encode(ProcessMessage{0.05, 17}, kDefault, f);
  all.push_back({MessageKind::kProcess, f});
  (void)encode(ResultMessage{1, 2, 0.5, 17}, kDefault, f);
  all.push_back({MessageKind::kResult, f});
  StatusMessage s;
  s.sequence = 17;
  (void)encode(s, kDefault, f);
  all.push_back({MessageKind::kStatus, f});
  (void)encode(IndicesMessage{1, 2, 3, 17}, kDefault, f);
  all.push_back({MessageKind::kIndices, f});
  (void)encode(AdviceMessage{-20, 1500, 12.5, 17}, kDefault, f);
  all.push_back({MessageKind::kAdvice, f});
  return all;
}

DecodeStatus decode_as(MessageKind kind, const Frame& f, const ProtocolConfig& c = kDefault) {
  switch (kind) {
    case MessageKind::kJoints12:
    case MessageKind::kJoints34:
    case MessageKind::kJoints56: {
      JointsMessage m;
      return decode(f, c, m);
    }
    case MessageKind::kLoad: {
      LoadMessage m;
      return decode(f, c, m);
    }
    case MessageKind::kProcess: {
      ProcessMessage m;
      return decode(f, c, m);
    }
    case MessageKind::kResult: {
      ResultMessage m;
      return decode(f, c, m);
    }
    case MessageKind::kStatus: {
      StatusMessage m;
      return decode(f, c, m);
    }
    case MessageKind::kIndices: {
      IndicesMessage m;
      return decode(f, c, m);
    }
    case MessageKind::kAdvice: {
      AdviceMessage m;
      return decode(f, c, m);
    }
    case MessageKind::kUnknown:
      break;
  }
  return DecodeStatus::kUnknownId;
}

TEST(CodecMalformed, GoodFramesDecodeAndOnlyAsThemselves) {
  for (const auto& a : one_of_each()) {
    EXPECT_EQ(decode_as(a.kind, a.frame), DecodeStatus::kOk) << to_string(a.kind);
    EXPECT_EQ(classify(a.frame.id, kDefault), a.kind);
    for (const auto& other : one_of_each()) {
      const bool both_joints = is_input(a.kind) && is_input(other.kind) &&
                               a.kind <= MessageKind::kJoints56 &&
                               other.kind <= MessageKind::kJoints56;
      if (other.kind == a.kind || both_joints) continue;
      EXPECT_EQ(decode_as(other.kind, a.frame), DecodeStatus::kUnknownId)
          << to_string(a.kind) << " as " << to_string(other.kind);
    }
  }
}

TEST(CodecMalformed, WrongDlcEveryLengthButEight) {
  for (const auto& a : one_of_each()) {
    for (std::uint8_t dlc = 0; dlc <= 8; ++dlc) {
      if (dlc == 8) continue;
      Frame f = a.frame;
      f.dlc = dlc;
      EXPECT_EQ(decode_as(a.kind, f), DecodeStatus::kWrongDlc) << to_string(a.kind) << " " << +dlc;
    }
  }
}

TEST(CodecMalformed, BadCrcAnySingleBitFlip) {
  for (const auto& a : one_of_each()) {
    for (std::size_t byte = 0; byte < 8; ++byte) {
      for (int bit = 0; bit < 8; ++bit) {
        Frame f = a.frame;
        f.data[byte] = static_cast<std::uint8_t>(f.data[byte] ^ (1u << bit));
        EXPECT_EQ(decode_as(a.kind, f), DecodeStatus::kBadCrc)
            << to_string(a.kind) << " byte " << byte << " bit " << bit;
      }
    }
  }
}

TEST(CodecMalformed, UnknownIds) {
  Frame f = one_of_each()[0].frame;
  for (unsigned id : {0x000u, 0x10Fu, 0x115u, 0x18Fu, 0x194u, 0x7FFu, 0x800u, 0xFFFFu}) {
    f.id = static_cast<std::uint16_t>(id & 0xFFFFu);
    seal(f, 1);
    EXPECT_EQ(classify(f.id, kDefault), MessageKind::kUnknown) << id;
    JointsMessage m;
    EXPECT_EQ(decode(f, kDefault, m), DecodeStatus::kUnknownId) << id;
  }
}

TEST(CodecMalformed, ReservedNonzero) {
  // PROCESS bytes 2..5 must be zero (CRC recomputed so only the reserved check can fail).
  for (std::size_t byte = 2; byte <= 5; ++byte) {
    Frame f = bytes(0x114, {0x10, 0x00, 0, 0, 0, 0}, 3);
    f.data[byte] = 0x01;
    seal(f, 3);
    EXPECT_EQ(decode_as(MessageKind::kProcess, f), DecodeStatus::kReservedNonzero) << byte;
  }
  // STATUS byte 3 (every bit of byte 2 is a flag: bit 6 since issue 15, bit 7 since issue 9).
  EXPECT_EQ(decode_as(MessageKind::kStatus, bytes(0x191, {0, 0, 0, 1, 0, 0}, 0)),
            DecodeStatus::kReservedNonzero);
  EXPECT_EQ(decode_as(MessageKind::kStatus, bytes(0x191, {0, 0, 0xFF, 0, 0, 0}, 0)),
            DecodeStatus::kOk);
}

TEST(CodecMalformed, OutOfRange) {
  // Joint limit: exactly the limit decodes, one urad more does not, on either field and sign.
  const std::int32_t lim = kDefaultMaxAbsJointUrad;
  auto joint_frame = [](std::int32_t a, std::int32_t b) {
    auto u = [](std::int32_t v) { return static_cast<std::uint32_t>(v); };
    return bytes(
        0x110,
        {static_cast<std::uint8_t>(u(a) & 0xFF), static_cast<std::uint8_t>(u(a) >> 8 & 0xFF),
         static_cast<std::uint8_t>(u(a) >> 16 & 0xFF), static_cast<std::uint8_t>(u(b) & 0xFF),
         static_cast<std::uint8_t>(u(b) >> 8 & 0xFF), static_cast<std::uint8_t>(u(b) >> 16 & 0xFF)},
        0);
  };
  JointsMessage m;
  EXPECT_EQ(decode(joint_frame(lim, -lim), kDefault, m), DecodeStatus::kOk);
  EXPECT_NEAR(m.q_rad[0], 6.283186, 1e-12);
  EXPECT_EQ(decode(joint_frame(lim + 1, 0), kDefault, m), DecodeStatus::kOutOfRange);
  EXPECT_EQ(decode(joint_frame(0, -lim - 1), kDefault, m), DecodeStatus::kOutOfRange);
  EXPECT_EQ(decode(joint_frame(kInt24Min, 0), kDefault, m), DecodeStatus::kOutOfRange);
  ProtocolConfig wide;
  wide.max_abs_joint_urad = kInt24Max;
  EXPECT_EQ(decode(joint_frame(kInt24Max, -kInt24Max), wide, m), DecodeStatus::kOk);
  EXPECT_NEAR(m.q_rad[1], -8.388607, 1e-12);
  // STATUS enums.
  EXPECT_EQ(decode_as(MessageKind::kStatus, bytes(0x191, {5, 0, 0, 0, 0, 0}, 0)),
            DecodeStatus::kOutOfRange);
  EXPECT_EQ(decode_as(MessageKind::kStatus, bytes(0x191, {4, 3, 0, 0, 0, 0}, 0)),
            DecodeStatus::kOutOfRange);
  EXPECT_EQ(decode_as(MessageKind::kStatus, bytes(0x191, {4, 2, 0, 0, 0, 0}, 0)),
            DecodeStatus::kOk);
  // ADVICE rotation: +-18000 (180.00 deg) decodes, one more on either side does not.
  const auto advice_with_rotation = [](std::int32_t raw) {
    const auto u = static_cast<std::uint32_t>(raw);
    return bytes(
        0x193,
        {static_cast<std::uint8_t>(u & 0xFF), static_cast<std::uint8_t>(u >> 8 & 0xFF), 0, 0, 0, 0},
        0);
  };
  for (const std::int32_t raw : {18000, -18000, 0}) {
    EXPECT_EQ(decode_as(MessageKind::kAdvice, advice_with_rotation(raw)), DecodeStatus::kOk) << raw;
  }
  for (const std::int32_t raw : {18001, -18001, 0x7FFF, -0x8000}) {
    EXPECT_EQ(decode_as(MessageKind::kAdvice, advice_with_rotation(raw)), DecodeStatus::kOutOfRange)
        << raw;
  }
}

TEST(CodecMalformed, ChecksComeInTheDocumentedOrder) {
  // A frame that is wrong in every way reports the first check: unknown id, then dlc, then crc.
  Frame f = bytes(0x114, {0, 0, 1, 1, 1, 1}, 0);  // PROCESS with reserved bytes set
  f.data[7] = static_cast<std::uint8_t>(f.data[7] ^ 0xFF);
  f.dlc = 7;
  EXPECT_EQ(decode_as(MessageKind::kProcess, f), DecodeStatus::kWrongDlc);
  f.dlc = 8;
  EXPECT_EQ(decode_as(MessageKind::kProcess, f), DecodeStatus::kBadCrc);
  seal(f, 0);
  EXPECT_EQ(decode_as(MessageKind::kProcess, f), DecodeStatus::kReservedNonzero);
  Frame s = bytes(0x191, {9, 9, 0, 1, 0, 0}, 0);  // reserved before out-of-range
  EXPECT_EQ(decode_as(MessageKind::kStatus, s), DecodeStatus::kReservedNonzero);
}

TEST(CodecMalformed, FailedDecodeLeavesOutputUntouched) {
  ResultMessage r{1, 2, 3, 4};
  Frame f = one_of_each()[5].frame;
  f.data[0] ^= 1;
  EXPECT_EQ(decode(f, kDefault, r), DecodeStatus::kBadCrc);
  EXPECT_EQ(r.working_stiffness_n_per_mm, 1.0);
  EXPECT_EQ(r.sequence, 4);
}

TEST(CodecNames, EveryEnumHasAName) {
  for (int k = 0; k <= static_cast<int>(MessageKind::kUnknown); ++k) {
    EXPECT_STRNE(to_string(static_cast<MessageKind>(k)), "");
  }
  for (int s = 0; s <= static_cast<int>(DecodeStatus::kOutOfRange); ++s) {
    EXPECT_STRNE(to_string(static_cast<DecodeStatus>(s)), "?");
  }
  EXPECT_STREQ(to_string(MessageKind::kJoints12), "JOINTS_12");
}

}  // namespace
}  // namespace stiffis::canproto
