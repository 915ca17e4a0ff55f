// lib/canproto/stiffis.dbc against the codec: every message's ID and DLC, every signal's start
// bit, length, byte order, signedness, factor, offset, range and unit; and, for random values,
// the bits the DBC says decode to exactly what the codec's decoder returns. The signals of each
// message must tile the 64 bits without overlap, so a stray or missing signal fails too.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include <stiffis/canproto/crc8.h>
#include <stiffis/canproto/messages.h>
#include <stiffis/canproto/protocol.h>

namespace stiffis::canproto {
namespace {

struct DbcSignal {
  std::string name;
  int start = 0;
  int length = 0;
  bool little_endian = false;
  bool is_signed = false;
  double factor = 0;
  std::string factor_text;  // as written: some DBC readers refuse exponent notation
  double offset = 0;
  double min = 0;
  double max = 0;
  std::string unit;
};

struct DbcMessage {
  unsigned id = 0;
  std::string name;
  int dlc = 0;
  std::string sender;
  std::vector<DbcSignal> signals;
};

std::map<std::string, DbcMessage> load_dbc() {
  std::ifstream in(std::string(STIFFIS_SOURCE_DIR) + "/lib/canproto/stiffis.dbc");
  EXPECT_TRUE(in.good()) << "lib/canproto/stiffis.dbc missing";
  const std::regex bo(R"(^BO_ (\d+) (\w+): (\d+) (\w+)\s*$)");
  const std::regex sg(
      R"re(^ SG_ (\w+) : (\d+)\|(\d+)@([01])([+-]) \(([^,]+),([^)]+)\) \[([^|]+)\|([^\]]+)\] "([^"]*)" (\w+)\s*$)re");
  std::map<std::string, DbcMessage> messages;
  std::string line;
  DbcMessage* current = nullptr;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    std::smatch m;
    if (std::regex_match(line, m, bo)) {
      DbcMessage msg;
      msg.id = static_cast<unsigned>(std::stoul(m[1]));
      msg.name = m[2];
      msg.dlc = std::stoi(m[3]);
      msg.sender = m[4];
      current = &(messages[msg.name] = msg);
    } else if (line.rfind(" SG_ ", 0) == 0) {
      EXPECT_TRUE(std::regex_match(line, m, sg)) << "stiffis.dbc:" << line_number << ": " << line;
      EXPECT_NE(current, nullptr) << "stiffis.dbc:" << line_number << ": signal outside BO_";
      if (current == nullptr || m.empty()) continue;
      DbcSignal s;
      s.name = m[1];
      s.start = std::stoi(m[2]);
      s.length = std::stoi(m[3]);
      s.little_endian = m[4] == "1";
      s.is_signed = m[5] == "-";
      s.factor = std::stod(m[6]);
      s.factor_text = m[6];
      s.offset = std::stod(m[7]);
      s.min = std::stod(m[8]);
      s.max = std::stod(m[9]);
      s.unit = m[10];
      current->signals.push_back(s);
    } else if (line.empty()) {
      current = nullptr;
    }
  }
  return messages;
}

// Raw value of `s` in `f` as a DBC tool reads it (Intel byte order: bit n = byte n/8, bit n%8).
double dbc_physical(const DbcSignal& s, const Frame& f) {
  std::uint64_t raw = 0;
  for (int i = 0; i < s.length; ++i) {
    const int bit = s.start + i;
    const unsigned byte = f.data[static_cast<std::size_t>(bit / 8)];
    const unsigned value = (byte >> static_cast<unsigned>(bit % 8)) & 1u;
    raw |= static_cast<std::uint64_t>(value) << i;
  }
  auto as_number = static_cast<double>(raw);
  if (s.is_signed && (raw >> (s.length - 1)) != 0) {
    as_number -= std::ldexp(1.0, s.length);
  }
  return as_number * s.factor + s.offset;
}

// What the codec says each signal is: scale, unit, legal range and its decoded value.
struct Expectation {
  double factor;
  bool is_signed;
  int length;
  double min;
  double max;
  std::string unit;
};

using Values = std::map<std::string, double>;

const double kJointLimitRad = kDefaultMaxAbsJointUrad * kJointRadPerBit;

std::map<std::string, std::map<std::string, Expectation>> expectations() {
  const Expectation seq{1, false, 8, 0, 255, ""};
  const Expectation q{kJointRadPerBit, true, 24, -kJointLimitRad, kJointLimitRad, "rad"};
  const Expectation force{kForceNPerBit,         true, 16, -32768 * kForceNPerBit,
                          32767 * kForceNPerBit, "N"};
  const Expectation stiff{kStiffnessNPerMmPerBit,         false, 16, 0,
                          65535 * kStiffnessNPerMmPerBit, "N/mm"};
  const Expectation flag{1, false, 1, 0, 1, ""};
  std::map<std::string, std::map<std::string, Expectation>> e;
  e["JOINTS_12"] = {{"q1", q}, {"q2", q}};
  e["JOINTS_34"] = {{"q3", q}, {"q4", q}};
  e["JOINTS_56"] = {{"q5", q}, {"q6", q}};
  e["LOAD"] = {{"Fx", force}, {"Fy", force}, {"Fz", force}};
  e["PROCESS"] = {{"DampingRatio", {kDampingPerBit, false, 16, 0, 65535 * kDampingPerBit, ""}},
                  {"Reserved", {1, false, 32, 0, 0, ""}}};
  e["RESULT"] = {
      {"WorkingStiffness", stiff},
      {"Deformation", {kDeformationUmPerBit, false, 16, 0, 65535 * kDeformationUmPerBit, "um"}},
      {"Stability", {kStabilityPerBit, false, 16, 0, 65535 * kStabilityPerBit, ""}}};
  e["STATUS"] = {{"State", {1, false, 8, 0, 4, ""}},
                 {"StabilityClass", {1, false, 8, 0, 2, ""}},
                 {"FlagRulesReloaded", flag},
                 {"FlagReloadRejected", flag},
                 {"FlagDeadlineOverrun", flag},
                 {"FlagCrcError", flag},
                 {"FlagSequenceGap", flag},
                 {"FlagInputClamped", flag},
                 {"FlagForeignSender", flag},
                 {"FlagLinkWasDown", flag},
                 {"Reserved", {1, false, 8, 0, 0, ""}},
                 {"ComputeTime",
                  {static_cast<double>(kComputeTimeNsPerBit), false, 16, 0,
                   65535.0 * kComputeTimeNsPerBit, "ns"}}};
  e["INDICES"] = {
      {"NormalStiffness", stiff},
      {"MinTranslationalStiffness", stiff},
      {"ConditionNumber", {kConditionPerBit, false, 16, 0, 65535 * kConditionPerBit, ""}}};
  e["ADVICE"] = {
      {"Rotation",
       {kAdviceRotationDegPerBit, true, 16, -kAdviceMaxAbsRotationRaw * kAdviceRotationDegPerBit,
        kAdviceMaxAbsRotationRaw * kAdviceRotationDegPerBit, "deg"}},
      {"Objective", stiff},
      {"Gain",
       {kStiffnessNPerMmPerBit, true, 16, -32768 * kStiffnessNPerMmPerBit,
        32767 * kStiffnessNPerMmPerBit, "N/mm"}}};
  for (auto& [name, signals] : e) {
    signals["SequenceCounter"] = seq;
    signals["CRC"] = seq;
  }
  return e;
}

// Encode a random instance of `message` with the codec; return the frame and the codec-decoded
// value of every signal.
std::pair<Frame, Values> random_instance(const std::string& message, std::mt19937_64& rng) {
  auto uni = [&](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  const ProtocolConfig c;
  Frame f;
  Values v;
  const auto seq = static_cast<std::uint8_t>(rng());
  if (message.rfind("JOINTS_", 0) == 0) {
    JointsMessage m;
    m.pair = message == "JOINTS_12"   ? JointPair::k12
             : message == "JOINTS_34" ? JointPair::k34
                                      : JointPair::k56;
    m.q_rad = {uni(-kJointLimitRad, kJointLimitRad), uni(-kJointLimitRad, kJointLimitRad)};
    m.sequence = seq;
    (void)encode(m, c, f);
    JointsMessage d;
    EXPECT_EQ(decode(f, c, d), DecodeStatus::kOk);
    static const char* const kNames[6] = {"q1", "q2", "q3", "q4", "q5", "q6"};
    const auto first = static_cast<std::size_t>(2 * static_cast<int>(d.pair));
    v[kNames[first]] = d.q_rad[0];
    v[kNames[first + 1]] = d.q_rad[1];
  } else if (message == "LOAD") {
    LoadMessage m{{uni(-330, 330), uni(-330, 330), uni(-330, 330)}, seq};
    (void)encode(m, c, f);
    LoadMessage d;
    EXPECT_EQ(decode(f, c, d), DecodeStatus::kOk);
    v = {{"Fx", d.force_n[0]}, {"Fy", d.force_n[1]}, {"Fz", d.force_n[2]}};
  } else if (message == "PROCESS") {
    ProcessMessage m{uni(0, 0.7), seq};
    (void)encode(m, c, f);
    ProcessMessage d;
    EXPECT_EQ(decode(f, c, d), DecodeStatus::kOk);
    v = {{"DampingRatio", d.damping_ratio}, {"Reserved", 0}};
  } else if (message == "RESULT") {
    ResultMessage m{uni(0, 7000), uni(0, 7000), uni(0, 70), seq};
    (void)encode(m, c, f);
    ResultMessage d;
    EXPECT_EQ(decode(f, c, d), DecodeStatus::kOk);
    v = {{"WorkingStiffness", d.working_stiffness_n_per_mm},
         {"Deformation", d.deformation_um},
         {"Stability", d.stability}};
  } else if (message == "STATUS") {
    StatusMessage m;
    m.state = static_cast<State>(rng() % 5);
    m.stability_class = static_cast<StabilityClass>(rng() % 3);
    m.flags = static_cast<std::uint8_t>(rng() & kStatusFlagMask);
    m.compute_time_ns = static_cast<std::uint32_t>(rng() % 700'000);
    m.sequence = seq;
    (void)encode(m, c, f);
    StatusMessage d;
    EXPECT_EQ(decode(f, c, d), DecodeStatus::kOk);
    v = {{"State", static_cast<double>(d.state)},
         {"StabilityClass", static_cast<double>(d.stability_class)},
         {"FlagRulesReloaded", (d.flags & kFlagRulesReloaded) ? 1 : 0},
         {"FlagReloadRejected", (d.flags & kFlagReloadRejected) ? 1 : 0},
         {"FlagDeadlineOverrun", (d.flags & kFlagDeadlineOverrun) ? 1 : 0},
         {"FlagCrcError", (d.flags & kFlagCrcError) ? 1 : 0},
         {"FlagSequenceGap", (d.flags & kFlagSequenceGap) ? 1 : 0},
         {"FlagInputClamped", (d.flags & kFlagInputClamped) ? 1 : 0},
         {"FlagForeignSender", (d.flags & kFlagForeignSender) ? 1 : 0},
         {"FlagLinkWasDown", (d.flags & kFlagLinkWasDown) ? 1 : 0},
         {"Reserved", 0},
         {"ComputeTime", static_cast<double>(d.compute_time_ns)}};
  } else if (message == "INDICES") {
    IndicesMessage m{uni(0, 7000), uni(0, 7000), uni(0, 700), seq};
    (void)encode(m, c, f);
    IndicesMessage d;
    EXPECT_EQ(decode(f, c, d), DecodeStatus::kOk);
    v = {{"NormalStiffness", d.normal_stiffness_n_per_mm},
         {"MinTranslationalStiffness", d.min_translational_stiffness_n_per_mm},
         {"ConditionNumber", d.condition_number}};
  } else if (message == "ADVICE") {
    AdviceMessage m{uni(-181, 181), uni(0, 7000), uni(-3300, 3300), seq};
    (void)encode(m, c, f);
    AdviceMessage d;
    EXPECT_EQ(decode(f, c, d), DecodeStatus::kOk);
    v = {{"Rotation", d.rotation_deg},
         {"Objective", d.objective_n_per_mm},
         {"Gain", d.gain_n_per_mm}};
  } else {
    ADD_FAILURE() << "no codec for " << message;
  }
  v["SequenceCounter"] = f.data[kSequenceByte];
  v["CRC"] = f.data[kCrcByte];
  return {f, v};
}

TEST(Dbc, MessagesMatchTheCodec) {
  const auto dbc = load_dbc();
  const ProtocolConfig c;
  const std::map<std::string, MessageKind> kinds = {
      {"JOINTS_12", MessageKind::kJoints12}, {"JOINTS_34", MessageKind::kJoints34},
      {"JOINTS_56", MessageKind::kJoints56}, {"LOAD", MessageKind::kLoad},
      {"PROCESS", MessageKind::kProcess},    {"RESULT", MessageKind::kResult},
      {"STATUS", MessageKind::kStatus},      {"INDICES", MessageKind::kIndices},
      {"ADVICE", MessageKind::kAdvice}};
  ASSERT_EQ(dbc.size(), kinds.size());
  for (const auto& [name, kind] : kinds) {
    ASSERT_TRUE(dbc.count(name)) << name << " missing from the DBC";
    const DbcMessage& m = dbc.at(name);
    EXPECT_EQ(m.id, id_of(kind, c)) << name;
    EXPECT_STREQ(to_string(kind), name.c_str());
    EXPECT_EQ(m.dlc, kFrameDlc) << name;
    EXPECT_EQ(m.sender, is_input(kind) ? "Robot" : "Controller") << name;
  }
}

TEST(Dbc, SignalDefinitionsMatchTheCodecAndTileTheFrame) {
  const auto dbc = load_dbc();
  const auto expect = expectations();
  for (const auto& [name, m] : dbc) {
    ASSERT_TRUE(expect.count(name)) << name;
    const auto& want = expect.at(name);
    std::set<std::string> seen;
    std::uint64_t covered = 0;
    for (const DbcSignal& s : m.signals) {
      SCOPED_TRACE(name + "." + s.name);
      ASSERT_TRUE(want.count(s.name)) << "signal not in the codec";
      seen.insert(s.name);
      const Expectation& e = want.at(s.name);
      EXPECT_TRUE(s.little_endian);
      EXPECT_EQ(s.is_signed, e.is_signed);
      EXPECT_EQ(s.length, e.length);
      EXPECT_DOUBLE_EQ(s.factor, e.factor);
      EXPECT_TRUE(std::regex_match(s.factor_text, std::regex(R"([0-9]+(\.[0-9]+)?)")))
          << "write the factor as a plain decimal (1e-06 is refused by some DBC tools): "
          << s.factor_text;
      EXPECT_EQ(s.offset, 0.0);
      EXPECT_NEAR(s.min, e.min, 1e-9 * std::max(1.0, std::fabs(e.min)));
      EXPECT_NEAR(s.max, e.max, 1e-9 * std::max(1.0, std::fabs(e.max)));
      EXPECT_EQ(s.unit, e.unit);
      for (int b = s.start; b < s.start + s.length; ++b) {
        ASSERT_LT(b, 64);
        EXPECT_EQ((covered >> b) & 1u, 0u) << "bit " << b << " overlaps";
        covered |= std::uint64_t{1} << b;
      }
      if (s.name == "SequenceCounter") {
        EXPECT_EQ(s.start, kSequenceByte * 8);
      }
      if (s.name == "CRC") {
        EXPECT_EQ(s.start, kCrcByte * 8);
      }
    }
    EXPECT_EQ(covered, ~std::uint64_t{0}) << name << ": signals do not cover all 64 bits";
    EXPECT_EQ(seen.size(), want.size()) << name << ": codec signal missing from the DBC";
  }
}

TEST(Dbc, BitsDecodedAsTheDbcSaysEqualTheCodec) {
  const auto dbc = load_dbc();
  std::mt19937_64 rng(7);
  for (const auto& [name, m] : dbc) {
    for (int n = 0; n < 500; ++n) {
      const auto [frame, values] = random_instance(name, rng);
      for (const DbcSignal& s : m.signals) {
        ASSERT_TRUE(values.count(s.name)) << name << "." << s.name;
        const double expected = values.at(s.name);
        EXPECT_NEAR(dbc_physical(s, frame), expected, 1e-9 * std::max(1.0, std::fabs(expected)))
            << name << "." << s.name;
      }
    }
  }
}

TEST(Dbc, ExtremesDecodeAtTheDbcRange) {
  // Saturated encodes land on the DBC's min/max (sign and length matter here).
  const auto dbc = load_dbc();
  const ProtocolConfig c;
  Frame f;
  (void)encode(LoadMessage{{1e6, -1e6, 0}, 0}, c, f);
  const auto& load = dbc.at("LOAD").signals;
  EXPECT_DOUBLE_EQ(dbc_physical(load[0], f), load[0].max);
  EXPECT_DOUBLE_EQ(dbc_physical(load[1], f), load[1].min);
  (void)encode(ResultMessage{1e9, -1, 1e9, 0}, c, f);
  const auto& result = dbc.at("RESULT").signals;
  EXPECT_DOUBLE_EQ(dbc_physical(result[0], f), result[0].max);
  EXPECT_DOUBLE_EQ(dbc_physical(result[1], f), result[1].min);
  EXPECT_DOUBLE_EQ(dbc_physical(result[2], f), result[2].max);
  (void)encode(AdviceMessage{-1e3, 1e9, 1e9, 0}, c, f);
  const auto& advice = dbc.at("ADVICE").signals;
  EXPECT_DOUBLE_EQ(dbc_physical(advice[0], f), advice[0].min);
  EXPECT_DOUBLE_EQ(dbc_physical(advice[1], f), advice[1].max);
  EXPECT_DOUBLE_EQ(dbc_physical(advice[2], f), advice[2].max);
  (void)encode(AdviceMessage{1e3, -1, -1e9, 0}, c, f);
  EXPECT_DOUBLE_EQ(dbc_physical(advice[0], f), advice[0].max);
  EXPECT_DOUBLE_EQ(dbc_physical(advice[1], f), advice[1].min);
  EXPECT_DOUBLE_EQ(dbc_physical(advice[2], f), advice[2].min);
  JointsMessage j;
  j.q_rad = {kJointLimitRad, -kJointLimitRad};
  (void)encode(j, c, f);
  const auto& q = dbc.at("JOINTS_12").signals;
  EXPECT_NEAR(dbc_physical(q[0], f), q[0].max, 1e-12);
  EXPECT_NEAR(dbc_physical(q[1], f), q[1].min, 1e-12);
}

TEST(Dbc, StatusValueTablesNameEveryState) {
  std::ifstream in(std::string(STIFFIS_SOURCE_DIR) + "/lib/canproto/stiffis.dbc");
  std::stringstream all;
  all << in.rdbuf();
  const std::string text = all.str();
  const std::regex state(
      R"(VAL_ 401 State 0 "ok" 1 "stale input" 2 "singular posture" 3 "no rule fired" 4 "fault" ;)");
  const std::regex klass(R"(VAL_ 401 StabilityClass 0 "less" 1 "moderate" 2 "high" ;)");
  EXPECT_TRUE(std::regex_search(text, state));
  EXPECT_TRUE(std::regex_search(text, klass));
  EXPECT_EQ(static_cast<int>(State::kFault), 4);
  EXPECT_EQ(static_cast<int>(StabilityClass::kHigh), 2);
}

}  // namespace
}  // namespace stiffis::canproto
