#include "scenarios.h"

#include <array>
#include <cstdint>

#include <stiffis/canproto/messages.h>
#include <stiffis/cycle/rule_set.h>
#include <stiffis/kinematics/ur_presets.h>
#include <stiffis/ruleformat/fcl.h>
#include "cases.h"
#include "rule_text.h"

namespace stiffis::mcu_test {
namespace {

constexpr std::size_t kMeasuredPosture = 2;  // posture 3: regular, the node tests' posture
constexpr double kDampingRatio = 0.05;       // the assembler's default until a PROCESS frame

// The codec's physical fields follow the core's scalar (float or double); the scenarios'
// values are double constants and inputs, converted once here.
using WireValue = decltype(canproto::ResultMessage{}.stability);
constexpr WireValue wire(double value) {
  return static_cast<WireValue>(value);
}

// Passes any Scalar (float or double) on exactly; observe() takes double.
template <class T>
double as_double(T value) {
  return static_cast<double>(value);
}

kinematics::JointVector joint_vector(const std::array<double, 6>& q) {
  kinematics::JointVector v;
  for (std::size_t j = 0; j < 6; ++j)
    v[static_cast<Eigen::Index>(j)] = static_cast<kinematics::Scalar>(q[j]);
  return v;
}

void exact(Observer& o, const char* what, std::size_t index, std::uint32_t value) {
  o.observe(Kind::kExact, what, index, static_cast<double>(value));
}

template <class E>
void exact_enum(Observer& o, const char* what, std::size_t index, E value) {
  exact(o, what, index, static_cast<std::uint32_t>(value));
}

void frame_bytes(Observer& o, const char* what, std::size_t index, const canproto::Frame& f) {
  exact(o, what, index, f.id);
  exact(o, what, index, f.dlc);
  for (std::uint8_t byte : f.data) exact(o, what, index, byte);
}

// A little-endian uint16 field of a RESULT/INDICES payload: its raw, quantized value.
std::uint32_t raw_u16(const canproto::Frame& f, std::size_t first_byte) {
  return static_cast<std::uint32_t>(f.data[first_byte] | (f.data[first_byte + 1] << 8));
}

bool load_rules(Rig& rig, Observer& o) {
  fuzzy::Diagnostic error;
  const bool loaded = ruleformat::load_fcl(shipped_rule_text(), rig.rules.rules.system, error);
  exact(o, "load.ok", 0, loaded ? 1 : 0);
  if (!loaded) return false;
  const fuzzy::System& system = rig.rules.rules.system;
  exact(o, "load.inputs", 0, system.input_count);
  exact(o, "load.outputs", 0, system.output_count);
  exact(o, "load.rules", 0, system.rule_count);
  const cycle::Binding bindings[] = {{"stiffness", cycle::Quantity::kWorkingStiffness},
                                     {"deformation", cycle::Quantity::kDeformation},
                                     {"damping", cycle::Quantity::kDamping}};
  cycle::BindReport report;
  const bool bound = cycle::bind_rules(bindings, "stability", rig.rules.rules, report);
  exact(o, "load.bound", 0, bound ? 1 : 0);
  if (!bound) return false;
  rig.rules.rules.generation = 1;
  cycle::prepare_rules(rig.rules);
  return true;
}

bool prepare_model(Rig& rig, Observer& o) {
  cycle::Settings settings;
  // Built into settings, not taken from find_ur_preset's static table of all seven presets.
  if (!kinematics::make_ur_preset("ur5e", settings.robot)) return false;
  const cycle::SetupError error = cycle::prepare(settings, rig.model);
  exact_enum(o, "model.setup", 0, error);
  return error == cycle::SetupError::kNone;
}

void kernel_and_engine_on_postures(Rig& rig, Observer& o) {
  for (std::size_t p = 0; p < kPostureCount; ++p) {
    const kinematics::JointVector q_rad = joint_vector(posture_rad(p));
    const stiffness::Status status =
        stiffness::compute(rig.model.kernel, rig.kernel, q_rad, rig.kernel_output);
    const stiffness::Output& out = rig.kernel_output;
    exact_enum(o, "kernel.status", p, status);
    o.observe(Kind::kStiffness, "kernel.working_stiffness_n_per_mm", p,
              as_double(out.working_stiffness_n_per_mm));
    o.observe(Kind::kDeformation, "kernel.deflection_mm", p, as_double(out.deflection_mm));
    o.observe(Kind::kStiffness, "kernel.normal_stiffness_n_per_mm", p,
              as_double(out.normal_stiffness_n_per_mm));
    o.observe(Kind::kStiffness, "kernel.min_stiffness_n_per_mm", p,
              as_double(out.min_stiffness_n_per_mm));
    o.observe(Kind::kCondition, "kernel.condition_number", p, as_double(out.condition_number));

    const std::array<fuzzy::Scalar, 3> inputs = {
        static_cast<fuzzy::Scalar>(out.working_stiffness_n_per_mm),
        static_cast<fuzzy::Scalar>(out.deflection_mm), static_cast<fuzzy::Scalar>(kDampingRatio)};
    std::array<fuzzy::Scalar, fuzzy::kMaxOutputs> outputs{};
    exact_enum(o, "engine.posture_status", p,
               fuzzy::evaluate(rig.rules.rules.system, rig.rules.fuzzy, inputs, outputs));
    o.observe(Kind::kStability, "engine.posture_stability", p, as_double(outputs[0]));
  }
}

void engine_on_fixed_inputs(Rig& rig, Observer& o) {
  for (std::size_t i = 0; i < kEngineInputCount; ++i) {
    const std::array<double, 3> x = engine_input(i);
    const std::array<fuzzy::Scalar, 3> inputs = {static_cast<fuzzy::Scalar>(x[0]),
                                                 static_cast<fuzzy::Scalar>(x[1]),
                                                 static_cast<fuzzy::Scalar>(x[2])};
    std::array<fuzzy::Scalar, fuzzy::kMaxOutputs> outputs{};
    exact_enum(o, "engine.status", i,
               fuzzy::evaluate(rig.rules.rules.system, rig.rules.fuzzy, inputs, outputs));
    exact(o, "engine.output_flags", i, rig.rules.fuzzy.report().output_flags[0]);
    o.observe(Kind::kStability, "engine.stability", i, as_double(outputs[0]));
  }
}

// Encodes `m`, observes the encoder's flags and the frame byte for byte, decodes the frame back
// (observing the decoder's status) and returns what it decoded.
template <class Message>
Message round_trip(Observer& o, const char* what, std::size_t index, const Message& m) {
  const canproto::ProtocolConfig c;
  canproto::Frame f;
  exact(o, what, index, canproto::encode(m, c, f));
  frame_bytes(o, what, index, f);
  Message back;
  exact_enum(o, what, index, canproto::decode(f, c, back));
  return back;
}

template <class T>
void decoded(Observer& o, const char* what, std::size_t index, T value) {
  o.observe(Kind::kDecoded, what, index, as_double(value));
}

// Every message once, encoded and decoded back.
void codec_round_trips(Observer& o) {
  const std::array<double, 6> q = posture_rad(kMeasuredPosture);
  for (std::uint8_t pair = 0; pair < 3; ++pair) {
    const auto back =
        round_trip(o, "codec.joints", pair,
                   canproto::JointsMessage{.pair = static_cast<canproto::JointPair>(pair),
                                           .q_rad = {wire(q[2u * pair]), wire(q[2u * pair + 1u])},
                                           .sequence = static_cast<std::uint8_t>(40 + pair)});
    for (const auto q_rad : back.q_rad) decoded(o, "codec.joints", pair, q_rad);
  }
  const auto load = round_trip(o, "codec.load", 0,
                               canproto::LoadMessage{{wire(12.34), wire(-50.0), wire(7.89)}, 7});
  for (const auto force_n : load.force_n) decoded(o, "codec.load", 0, force_n);
  decoded(
      o, "codec.process", 0,
      round_trip(o, "codec.process", 0, canproto::ProcessMessage{wire(0.04321), 3}).damping_ratio);
  const auto result =
      round_trip(o, "codec.result", 0,
                 canproto::ResultMessage{wire(1326.54), wire(37.71), wire(15.8904), 200});
  for (const auto v : {result.working_stiffness_n_per_mm, result.deformation_um, result.stability})
    decoded(o, "codec.result", 0, v);
  const auto status = round_trip(
      o, "codec.status", 0,
      canproto::StatusMessage{canproto::State::kSingular, canproto::StabilityClass::kModerate,
                              canproto::kFlagCrcError | canproto::kFlagSequenceGap, 123'456, 9});
  exact_enum(o, "codec.status", 0, status.state);
  exact(o, "codec.status", 0, status.compute_time_ns);
  const auto indices =
      round_trip(o, "codec.indices", 0,
                 canproto::IndicesMessage{wire(2210.37), wire(498.12), wire(3.4567), 201});
  for (const auto v : {indices.normal_stiffness_n_per_mm, indices.condition_number})
    decoded(o, "codec.indices", 0, v);
  const auto advice = round_trip(
      o, "codec.advice", 0, canproto::AdviceMessage{wire(-37.25), wire(1402.26), wire(73.44), 202});
  for (const auto v : {advice.rotation_deg, advice.gain_n_per_mm}) decoded(o, "codec.advice", 0, v);
}

// One stream through every rule of the assembler that it counts (sample_assembler.h): in
// order, permuted, a duplicate, a lost sample (gap), a lost frame (incomplete), a foreign
// counter, a bad CRC, LOAD and PROCESS latched, a late frame, an unknown ID, a wrong DLC.
void assembler_sequences(Rig& rig, Observer& o) {
  node::SampleAssembler& a = rig.assembler;
  a.reset();
  a.reset_counters();
  const std::array<double, 6> q = posture_rad(kMeasuredPosture);
  const canproto::ProtocolConfig c;
  std::int64_t t_ns = 1'000'000'000;
  std::size_t step = 0;
  node::JointSample sample;
  auto push = [&](const canproto::Frame& f) {
    t_ns += 100'000;
    const node::PushResult r = a.push(f, t_ns, sample);
    exact_enum(o, "assembler.status", step, r.status);
    exact_enum(o, "assembler.decode", step, r.decode);
    exact(o, "assembler.events", step, r.events);
    ++step;
  };
  auto frames = [&](std::uint8_t sequence) { return joints_frames(q, sequence); };
  for (const auto& f : frames(10)) push(f);  // in order
  const auto s11 = frames(11);
  for (std::size_t k : {2u, 0u, 1u}) push(s11[k]);  // permuted
  const auto s12 = frames(12);
  for (std::size_t k : {0u, 0u, 1u, 2u}) push(s12[k]);  // a duplicate
  for (const auto& f : frames(14)) push(f);             // 13 lost: a gap
  push(frames(15)[0]);                                  // 15 loses two frames...
  for (const auto& f : frames(16)) push(f);             // ...and is dropped: incomplete
  push(frames(200)[0]);                                 // a foreign counter
  for (const auto& f : frames(17)) push(f);
  auto bad_crc = frames(18)[0];
  bad_crc.data[canproto::kCrcByte] ^= 0x01;
  push(bad_crc);
  for (const auto& f : frames(18)) push(f);
  canproto::Frame f;
  canproto::LoadMessage load;
  load.force_n = {wire(0.0), wire(-80.0), wire(5.0)};
  (void)canproto::encode(load, c, f);
  push(f);
  canproto::ProcessMessage process;
  process.damping_ratio = wire(0.035);
  (void)canproto::encode(process, c, f);
  push(f);
  push(frames(17)[1]);  // late: behind the reference
  canproto::Frame unknown = frames(19)[0];
  unknown.id = 0x7FF;
  push(unknown);
  canproto::Frame short_frame = frames(19)[0];
  short_frame.dlc = 7;
  push(short_frame);

  const node::AssemblerCounters& n = a.counters();
  const std::uint32_t counters[] = {
      n.frames_accepted,    n.unknown_id,   n.wrong_dlc,        n.bad_crc,
      n.reserved_nonzero,   n.out_of_range, n.samples_complete, n.sequence_gaps,
      n.samples_missed,     n.duplicates,   n.out_of_order,     n.foreign_frames,
      n.incomplete_samples, n.resyncs,      n.load_latched,     n.process_latched};
  for (std::size_t k = 0; k < sizeof(counters) / sizeof(counters[0]); ++k)
    exact(o, "assembler.counter", k, counters[k]);
  for (std::size_t k = 0; k < 3; ++k)
    o.observe(Kind::kDecoded, "assembler.force_n", k, as_double(a.force_n()[k]));
  o.observe(Kind::kDecoded, "assembler.damping_ratio", 0, as_double(a.damping_ratio()));
  exact(o, "assembler.last_sequence", 0, sample.sequence);
}

// The study's postures through the whole node: what goes on the wire for each.
void node_cycles(Rig& rig, Observer& o) {
  NodeRig& node = *rig.node;
  for (std::size_t p = 0; p < kPostureCount; ++p) {
    const auto in = joints_frames(posture_rad(p), static_cast<std::uint8_t>(p + 1));
    node.run_cycle(in);
    const std::span<const canproto::Frame> out = node.sink.frames();
    exact(o, "node.frames_out", p, static_cast<std::uint32_t>(out.size()));
    if (out.size() != 3) continue;
    const cycle::Result& r = node.receive.last_result();
    exact_enum(o, "node.state", p, r.state);
    o.observe(Kind::kStiffness, "node.working_stiffness_n_per_mm", p,
              as_double(r.working_stiffness_n_per_mm));
    o.observe(Kind::kDeformation, "node.deformation_um", p, as_double(r.deformation_um));
    o.observe(Kind::kStability, "node.stability", p, as_double(r.stability));
    // RESULT: stiffness, deformation, stability; INDICES: normal, min, condition number.
    for (std::size_t field = 0; field < 3; ++field) {
      o.observe(Kind::kWireLsb, "node.result_raw", p, raw_u16(out[0], 2 * field));
      o.observe(Kind::kWireLsb, "node.indices_raw", p, raw_u16(out[1], 2 * field));
    }
    exact(o, "node.result_sequence", p, out[0].data[canproto::kSequenceByte]);
    // STATUS: state, class, flags and sequence; bytes 4-5 are the compute time, the board's.
    for (std::size_t byte : {0u, 1u, 2u, 6u}) exact(o, "node.status_byte", p, out[2].data[byte]);
  }
  exact(o, "node.results_sent", 0,
        static_cast<std::uint32_t>(node.receive.counters().results_sent));
}

}  // namespace

bool run_scenarios(Rig& rig, node::Clock& clock, Observer& observer) {
  if (!load_rules(rig, observer) || !prepare_model(rig, observer)) return false;
  kernel_and_engine_on_postures(rig, observer);
  engine_on_fixed_inputs(rig, observer);
  codec_round_trips(observer);
  assembler_sequences(rig, observer);
  rig.node.emplace(rig.model, rig.rules, clock);
  node_cycles(rig, observer);
  return true;
}

kinematics::JointVector measured_posture() {
  return joint_vector(posture_rad(kMeasuredPosture));
}

std::array<canproto::Frame, 3> measured_cycle_frames(std::uint8_t sequence) {
  return joints_frames(posture_rad(kMeasuredPosture), sequence);
}

}  // namespace stiffis::mcu_test
