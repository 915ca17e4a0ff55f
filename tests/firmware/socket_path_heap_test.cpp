// Zero heap over the firmware's real socket path, on a real CAN interface ($STIFFIS_CAN_IFACE;
// run through hostsim/vcan/vcan-sandbox): the firmware's own receive and supervision threads
// (loop/realtime_threads: poll, recvmmsg, ReceiveCycle, sendmmsg, CanSocket::service, the
// supervision tick and its STATUS socket), set up by the firmware's own set_up_threads(), while
// this test plays the robot on two more sockets of the same bus.
//
// Counted window (process-wide, every thread: test::process_allocations()): from the moment
// both real-time threads have handed over a statistics copy (so their prologue -- scheduling,
// the prefaulted stack, the first log line -- is behind them) to after both have been stopped
// and joined and the robot's socket drained. Inside it: all robot traffic below, the firmware's
// two threads throughout, and on the main thread a hot reload of DIFFERENT rules from text in
// memory (reload_rule_text: parse, bind, copy into the spare slot, engine preparation, publish)
// followed by the receive thread's adoption. Outside it: reading the config, robot and rule
// files, the model and the first rules, opening the sockets and the eventfd, creating the
// threads, and building the robot's script and the expected answers. Reading a rule FILE is
// also outside: on SIGHUP the firmware's main thread reads the file into a string
// (hostio::read_file allocates it) and then runs this same reload_rule_text() on it; the read
// is neither rule loading from a buffer nor the control cycle nor the CAN path.
//
// The traffic, twice (once per rule set): every decode failure on every input ID (wrong DLC 7
// and 0, bad CRC, PROCESS reserved bytes, JOINTS angles beyond the decode limit), every
// transport refusal (CAN FD frames, error frames of every class; RTR, extended and foreign-ID
// frames, which the kernel filter must keep away), every sequence fault (duplicates inside a
// sample and of the sample answered, late frames, incomplete samples, gaps, foreign counters),
// angles the kernel refuses (beyond the joint limits but within the decode limit), one silence
// that forces a resync, and plain samples in between. The firmware's per-cause counters must
// equal the injected counts, every answer must equal the one computed for its rule set, and the
// allocation count must be zero.
//
// Not timing-bound: the robot waits for the firmware's counters, never for a time. The only
// times in the test are lower bounds the test sleeps itself (a silence longer than the resync
// time, a pause longer than the sample span) and generous upper bounds set in its config (a
// sample span of 1 s, a resync after 5 s of silence) so that a starved guest cannot turn a
// back-to-back frame burst into a fault.
#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sched.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <random>
#include <span>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <stiffis/canproto/crc8.h>
#include <stiffis/canproto/messages.h>
#include <stiffis/canproto/protocol.h>
#include <stiffis/cycle/pipeline.h>
#include <stiffis/node/answer.h>
#include <stiffis/transport/can_socket.h>
#include "allocation_counter.h"
#include "loop/config.h"
#include "loop/realtime_threads.h"
#include "loop/rule_loader.h"
#include "loop/setup.h"

namespace stiffis::firmware {
namespace {

const std::string kSource = STIFFIS_SOURCE_DIR;
const std::string kShippedConfig = kSource + "/firmware/stiffis.conf";
const std::string kShippedRules = kSource + "/rules/ur5e_stability.fcl";

// A silence longer than this restarts sequence tracking (one resync). The firmware uses the
// assembler's 100 ms; the test waits for the firmware between phases, which in a starved guest
// can take longer than that, so it sets 5 s and makes its one deliberate silence 6 s.
constexpr std::int64_t kResyncAfterNs = 5'000'000'000;
constexpr std::int64_t kSilenceNs = 6'000'000'000;
// Sample span (config sample_span_us, its largest value): a sample's three frames go out in one
// sendmmsg, but a guest vCPU the host deschedules in between stretches their kernel timestamps
// apart (a 200 ms span lost one sample once, with the machine's load average at 10).
constexpr std::uint32_t kSampleSpanUs = 1'000'000;
// Longer than the span: the foreign frames' probe is closed by the next stream frame.
constexpr std::int64_t kProbeExpiryNs = 1'200'000'000;
// Upper bound on any wait for the firmware (a hung firmware fails instead of hanging ctest).
constexpr std::int64_t kWaitLimitNs = 30'000'000'000;

std::string iface() {
  const char* name = std::getenv("STIFFIS_CAN_IFACE");
  return name != nullptr && *name != '\0' ? name : "vcan0";
}

std::int64_t now_ns() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<std::int64_t>(t.tv_sec) * 1'000'000'000 + t.tv_nsec;
}

void sleep_ns(std::int64_t ns) {
  timespec t{static_cast<time_t>(ns / 1'000'000'000), static_cast<long>(ns % 1'000'000'000)};
  while (nanosleep(&t, &t) != 0 && errno == EINTR) {
  }
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// `text` with the line starting with `key =` replaced by `key = value`.
std::string with_key(const std::string& text, const std::string& key, const std::string& value) {
  const std::size_t at = text.find("\n" + key + " = ");
  EXPECT_NE(at, std::string::npos) << key;
  if (at == std::string::npos) return text;
  const std::size_t end = text.find('\n', at + 1);
  return text.substr(0, at + 1) + key + " = " + value + text.substr(end);
}

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos;
       at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

// A raw CAN socket for what CanSocket never sends: FD, remote, extended and error frames. It
// receives nothing (empty filter), so it never fills up.
class RawSender {
 public:
  RawSender() {
    fd_ = ::socket(PF_CAN, SOCK_RAW, CAN_RAW);
    EXPECT_GE(fd_, 0) << "socket(PF_CAN): " << std::strerror(errno);
    const int on = 1;
    EXPECT_EQ(::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FD_FRAMES, &on, sizeof on), 0);
    EXPECT_EQ(::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, nullptr, 0), 0);
    sockaddr_can addr{};
    addr.can_family = AF_CAN;
    addr.can_ifindex = static_cast<int>(if_nametoindex(iface().c_str()));
    EXPECT_EQ(::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0)
        << iface() << ": " << std::strerror(errno);
  }
  ~RawSender() { ::close(fd_); }
  RawSender(const RawSender&) = delete;
  RawSender& operator=(const RawSender&) = delete;
  bool send(const canfd_frame& frame, std::size_t bytes) {
    return ::write(fd_, &frame, bytes) == static_cast<ssize_t>(bytes);
  }

 private:
  int fd_ = -1;
};

using Posture = std::array<double, 6>;
using Answer = std::array<canproto::Frame, 2>;  // RESULT, INDICES

/// One thing the robot does, prepared before the counted window.
struct Step {
  enum class Op : std::uint8_t {
    kSend,    ///< frames[0..count) in one CanSocket::send_batch (one sendmmsg)
    kRaw,     ///< raw (raw_bytes) on the raw socket
    kPause,   ///< at least pause_ns, draining the answers meanwhile
    kReload,  ///< reload the second rule set from text, wait for its adoption
    kSync,    ///< wait until the firmware has taken every frame and sent every answer so far
  };
  Op op = Op::kSend;
  std::array<canproto::Frame, 4> frames{};
  std::size_t count = 0;
  canfd_frame raw{};
  std::size_t raw_bytes = 0;
  std::int64_t pause_ns = 0;
  std::uint32_t delivered = 0;  ///< kSync: frames the firmware's socket must have taken
  std::size_t answers = 0;      ///< kSync: answers it must have sent
};

/// Counters the firmware must end with: what the script injected, tallied as it is built.
struct Injected {
  node::AssemblerCounters assembler{};
  transport::TransportCounters socket{};
  std::uint32_t joints_rejected = 0;  ///< pipeline: angles the kernel refused
  std::uint32_t filtered = 0;         ///< frames the kernel filter must keep from the firmware
  std::vector<Answer> answers;        ///< every RESULT/INDICES, in order
  std::vector<Answer> other_answers;  ///< the same samples under the other rule set
  std::vector<bool> after_reload;     ///< answer i is due under the reloaded rules
};

/// Builds the robot's traffic and, alongside, the counters and answers it must cause, from the
/// sample assembler's documented rules (lib/node/include/stiffis/node/sample_assembler.h): R is the
/// newest sample answered, L the newest counter the stream started.
class Script {
 public:
  Script(const canproto::ProtocolConfig& protocol, const cycle::Model& model,
         std::vector<Posture> postures)
      : protocol_(protocol), model_(model), postures_(std::move(postures)) {}

  /// One pass of the whole fault catalogue answered by `rules` (`other`: the other rule set,
  /// for telling the two apart).
  void phase(const cycle::RuleSet& rules, const cycle::RuleSet& other, bool after_reload) {
    rules_ = &rules;
    other_ = &other;
    after_reload_ = after_reload;
    next_posture_ = 0;
    latch_load_and_process();
    for (int i = 0; i < 20; ++i) plain_sample();
    decode_failures();
    for (int i = 0; i < 3; ++i) plain_sample();
    transport_faults();
    for (int i = 0; i < 3; ++i) plain_sample();
    sequence_faults();
    kernel_refusals();
    for (int i = 0; i < 20; ++i) plain_sample();
    sync();
  }

  /// The reload and the silence after it (longer than the resync time: one resync).
  void reload() {
    Step step;
    step.op = Step::Op::kReload;
    steps_.push_back(step);
    pause(kSilenceNs);
    ++injected_.assembler.resyncs;  // counted at the next JOINTS frame
  }

  std::vector<Step>& steps() { return steps_; }
  Injected& injected() { return injected_; }

 private:
  canproto::Frame joints(const Posture& q, std::size_t pair, std::uint8_t sequence) const {
    canproto::JointsMessage m;
    m.pair = static_cast<canproto::JointPair>(pair);
    m.q_rad = {q[2 * pair], q[2 * pair + 1]};
    m.sequence = sequence;
    canproto::Frame f;
    EXPECT_EQ(canproto::encode(m, protocol_, f), 0);
    return f;
  }
  canproto::Frame input_frame(std::size_t offset) const {
    canproto::Frame f;
    if (offset < 3) return joints(postures_[0], offset, static_cast<std::uint8_t>(newest_ + 1));
    if (offset == 3) {
      canproto::LoadMessage load;
      load.force_n = {300.0, -300.0, 300.0};  // would change every answer if it were latched
      EXPECT_EQ(canproto::encode(load, protocol_, f), 0);
    } else {
      canproto::ProcessMessage process;
      process.damping_ratio = 0.6;  // likewise
      EXPECT_EQ(canproto::encode(process, protocol_, f), 0);
    }
    return f;
  }

  // Classic frames in one batch; `delivered`: they pass the firmware's receive filter.
  void send(std::initializer_list<canproto::Frame> frames, bool delivered = true) {
    Step step;
    step.op = Step::Op::kSend;
    EXPECT_LE(frames.size(), step.frames.size());
    for (const canproto::Frame& f : frames) {
      if (step.count < step.frames.size()) step.frames[step.count++] = f;
    }
    if (delivered) injected_.socket.rx_frames += static_cast<std::uint32_t>(step.count);
    steps_.push_back(step);
  }
  void send_raw(canid_t id, std::uint8_t len, const std::uint8_t* data, bool fd) {
    Step step;
    step.op = Step::Op::kRaw;
    step.raw.can_id = id;
    step.raw.len = len;
    if (data != nullptr) std::memcpy(step.raw.data, data, len);
    step.raw_bytes = fd ? CANFD_MTU : CAN_MTU;
    steps_.push_back(step);
  }
  void pause(std::int64_t ns) {
    Step step;
    step.op = Step::Op::kPause;
    step.pause_ns = ns;
    steps_.push_back(step);
  }
  void sync() {
    Step step;
    step.op = Step::Op::kSync;
    step.delivered = injected_.socket.rx_frames + injected_.socket.rx_error_frames +
                     injected_.socket.rx_rejected_fd;
    step.answers = injected_.answers.size();
    steps_.push_back(step);
  }

  const Posture& posture() { return postures_[next_posture_++ % postures_.size()]; }

  // RESULT and INDICES of `q` under `rules`, as the firmware must send them: the sample as the
  // firmware decodes it, the force and damping it has latched.
  Answer expected(const cycle::RuleSet& rules, const Posture& q, std::uint8_t sequence) {
    node::JointSample sample;
    for (std::size_t pair = 0; pair < 3; ++pair) {
      canproto::JointsMessage m;
      EXPECT_EQ(canproto::decode(joints(q, pair, sequence), protocol_, m),
                canproto::DecodeStatus::kOk);
      sample.q_rad[2 * pair] = m.q_rad[0];
      sample.q_rad[2 * pair + 1] = m.q_rad[1];
    }
    sample.sequence = sequence;
    auto ws = std::make_unique<cycle::Workspace>();
    cycle::Result result;
    node::ResultFrames frames;
    std::uint8_t encode_flags = 0;
    EXPECT_EQ(node::answer_sample(model_, rules, *ws, sample, force_n_, damping_ratio_, protocol_,
                                  result, frames, encode_flags),
              cycle::CycleStatus::kPublished);
    return {frames.result, frames.indices};
  }

  // The sample with counter `s` completed (its frames were stored).
  void completed(const Posture& q, std::uint8_t s) {
    ++injected_.assembler.samples_complete;
    reference_ = newest_ = s;
    injected_.answers.push_back(expected(*rules_, q, s));
    injected_.other_answers.push_back(expected(*other_, q, s));
    injected_.after_reload.push_back(after_reload_);
  }

  // The next sample of the stream, all three frames in one batch.
  void plain_sample() {
    const Posture& q = posture();
    const auto s = static_cast<std::uint8_t>(newest_ + 1);
    send({joints(q, 0, s), joints(q, 1, s), joints(q, 2, s)});
    if (!tracking_) {
      ++injected_.assembler.resyncs;  // the first JOINTS frame ever
      tracking_ = true;
    }
    injected_.assembler.frames_accepted += 3;
    completed(q, s);
  }

  // Valid LOAD and PROCESS with the config's defaults (0 -50 0 N, 0.05): latched, and the
  // answers use exactly the values decoded from them.
  void latch_load_and_process() {
    canproto::LoadMessage load;
    load.force_n = {0.0, -50.0, 0.0};
    canproto::ProcessMessage process;
    process.damping_ratio = 0.05;
    canproto::Frame load_frame;
    canproto::Frame process_frame;
    EXPECT_EQ(canproto::encode(load, protocol_, load_frame), 0);
    EXPECT_EQ(canproto::encode(process, protocol_, process_frame), 0);
    send({load_frame, process_frame});
    canproto::LoadMessage load_seen;
    canproto::ProcessMessage process_seen;
    EXPECT_EQ(canproto::decode(load_frame, protocol_, load_seen), canproto::DecodeStatus::kOk);
    EXPECT_EQ(canproto::decode(process_frame, protocol_, process_seen),
              canproto::DecodeStatus::kOk);
    force_n_ = load_seen.force_n;
    damping_ratio_ = process_seen.damping_ratio;
    injected_.assembler.frames_accepted += 2;
    ++injected_.assembler.load_latched;
    ++injected_.assembler.process_latched;
  }

  // Every DecodeStatus the codec has, on every input ID where it exists.
  void decode_failures() {
    for (std::size_t offset = 0; offset < canproto::kInputMessageCount; ++offset) {
      canproto::Frame short_frame = input_frame(offset);
      short_frame.dlc = 7;
      canproto::Frame empty = input_frame(offset);
      empty.dlc = 0;
      empty.data = {};
      canproto::Frame bad_crc = input_frame(offset);
      bad_crc.data[canproto::kCrcByte] ^= 0x5A;
      send({short_frame, empty, bad_crc});
      injected_.assembler.wrong_dlc += 2;
      ++injected_.assembler.bad_crc;
    }
    // PROCESS is the one message with reserved bytes (2..5); each one nonzero, CRC correct.
    for (std::size_t byte = 2; byte <= 5; ++byte) {
      canproto::Frame f = input_frame(4);
      f.data[byte] = 0x01;
      canproto::seal(f, f.data[canproto::kSequenceByte]);
      send({f});
      ++injected_.assembler.reserved_nonzero;
    }
    // An angle one urad beyond the decode limit, on each JOINTS ID (first or second field,
    // either sign), CRC correct, sent inside a sample that then completes without it.
    for (std::size_t pair = 0; pair < 3; ++pair) {
      const Posture& q = posture();
      const auto s = static_cast<std::uint8_t>(newest_ + 1);
      canproto::Frame bad = joints(q, pair, s);
      const std::int32_t raw =
          (pair == 1 ? -1 : 1) * (protocol_.max_abs_joint_urad + 1);  // int24 two's complement
      const auto bits = static_cast<std::uint32_t>(raw);
      const std::size_t at = pair == 2 ? 3 : 0;
      bad.data[at] = static_cast<std::uint8_t>(bits & 0xFF);
      bad.data[at + 1] = static_cast<std::uint8_t>((bits >> 8) & 0xFF);
      bad.data[at + 2] = static_cast<std::uint8_t>((bits >> 16) & 0xFF);
      canproto::seal(bad, s);
      send({bad, joints(q, 0, s), joints(q, 1, s), joints(q, 2, s)});
      ++injected_.assembler.out_of_range;
      injected_.assembler.frames_accepted += 3;
      completed(q, s);
    }
  }

  // What the socket refuses and counts (FD frames, error frames) and what the kernel filter
  // must keep away (remote and extended frames on our IDs, frames on IDs that are not inputs).
  void transport_faults() {
    for (std::size_t offset = 0; offset < canproto::kInputMessageCount; ++offset) {
      const canproto::Frame f = input_frame(offset);
      const canid_t id = f.id;
      send_raw(id, 8, f.data.data(), /*fd=*/true);  // FD format, same 8 bytes: still refused
      ++injected_.socket.rx_rejected_fd;
      send_raw(id | CAN_RTR_FLAG, 8, nullptr, false);
      send_raw(id | CAN_EFF_FLAG, 8, f.data.data(), false);
      injected_.filtered += 2;
    }
    const std::array<std::uint8_t, 64> long_payload{};
    send_raw(protocol_.input_base_id, 64, long_payload.data(), /*fd=*/true);
    ++injected_.socket.rx_rejected_fd;
    // Output IDs (another node answering) and an ID of no message, sent from the robot's own
    // socket, which does not hear itself (its filter passes the output IDs).
    for (const canproto::MessageKind kind :
         {canproto::MessageKind::kResult, canproto::MessageKind::kStatus,
          canproto::MessageKind::kIndices}) {
      canproto::Frame f = input_frame(0);
      f.id = canproto::id_of(kind, protocol_);
      canproto::seal(f, 0);
      send({f}, /*delivered=*/false);
      ++injected_.filtered;
    }
    canproto::Frame nobody = input_frame(0);
    nobody.id = canproto::kMaxStandardId;
    send({nobody}, /*delivered=*/false);
    ++injected_.filtered;
    // One error frame per class of linux/can/error.h.
    const std::array<canid_t, 9> classes = {
        CAN_ERR_TX_TIMEOUT, CAN_ERR_LOSTARB, CAN_ERR_CRTL,     CAN_ERR_PROT,     CAN_ERR_TRX,
        CAN_ERR_ACK,        CAN_ERR_BUSOFF,  CAN_ERR_BUSERROR, CAN_ERR_RESTARTED};
    for (const canid_t c : classes) send_raw(CAN_ERR_FLAG | c, CAN_ERR_DLC, nullptr, false);
    injected_.socket.rx_error_frames += 9;
    ++injected_.socket.err_tx_timeout;
    ++injected_.socket.err_lost_arbitration;
    ++injected_.socket.err_controller;
    ++injected_.socket.err_protocol;
    ++injected_.socket.err_transceiver;
    ++injected_.socket.err_no_ack;
    ++injected_.socket.err_bus_off;
    ++injected_.socket.err_bus_error;
    ++injected_.socket.err_restarted;
  }

  void sequence_faults() {
    // A part sent twice inside its sample, on each JOINTS ID: the first copy wins.
    for (std::size_t pair = 0; pair < 3; ++pair) {
      const Posture& q = posture();
      const auto s = static_cast<std::uint8_t>(newest_ + 1);
      const std::size_t a = (pair + 1) % 3;
      const std::size_t b = (pair + 2) % 3;
      send({joints(q, pair, s), joints(q, pair, s), joints(q, a, s), joints(q, b, s)});
      ++injected_.assembler.duplicates;
      injected_.assembler.frames_accepted += 3;
      completed(q, s);
    }
    // A part of the sample just answered (s == R), and one of the sample before it (R - 1:
    // late), on each JOINTS ID.
    for (std::size_t pair = 0; pair < 3; ++pair) {
      send({joints(postures_[0], pair, reference_),
            joints(postures_[0], pair, static_cast<std::uint8_t>(reference_ - 1))});
      ++injected_.assembler.duplicates;
      ++injected_.assembler.out_of_order;
    }
    // A sample missing each part in turn: dropped (incomplete) when the next one starts.
    for (std::size_t pair = 0; pair < 3; ++pair) {
      const Posture& q = posture();
      const auto s = static_cast<std::uint8_t>(newest_ + 1);
      send({joints(q, (pair + 1) % 3, s), joints(q, (pair + 2) % 3, s)});
      injected_.assembler.frames_accepted += 2;
      newest_ = s;  // L moves, R does not
      plain_sample();
      ++injected_.assembler.incomplete_samples;
    }
    // Gaps: one sample lost, then nine (both within the counter window of 16).
    for (const std::uint8_t missed : {std::uint8_t{1}, std::uint8_t{9}}) {
      newest_ = static_cast<std::uint8_t>(newest_ + missed);
      plain_sample();
      ++injected_.assembler.sequence_gaps;
      injected_.assembler.samples_missed += missed;
    }
    // Another sender's valid frames, counters far from the stream (more than 16 from R either
    // way), one per JOINTS ID, each with its own counter so no probe completes.
    for (std::size_t pair = 0; pair < 3; ++pair) {
      const auto far = static_cast<std::uint8_t>(reference_ + 100 + 10 * pair);
      send({joints(postures_[1], pair, far)});
      ++injected_.assembler.foreign_frames;
    }
    pause(kProbeExpiryNs);  // so the stream's counters never meet the last probe
  }

  // Complete samples the kernel refuses: one joint of each pair 1 urad beyond +-2 pi, which the
  // decoder still accepts (its limit is 6283186 urad, the joints' 6283185.3). No answer.
  void kernel_refusals() {
    for (std::size_t pair = 0; pair < 3; ++pair) {
      Posture q = postures_[2];
      q[2 * pair + (pair % 2)] = (pair == 0 ? -1.0 : 1.0) * protocol_.max_abs_joint_urad * 1e-6;
      const auto s = static_cast<std::uint8_t>(newest_ + 1);
      send({joints(q, 0, s), joints(q, 1, s), joints(q, 2, s)});
      injected_.assembler.frames_accepted += 3;
      ++injected_.assembler.samples_complete;
      ++injected_.joints_rejected;
      reference_ = newest_ = s;
    }
  }

  canproto::ProtocolConfig protocol_;
  const cycle::Model& model_;
  std::vector<Posture> postures_;
  std::size_t next_posture_ = 0;
  const cycle::RuleSet* rules_ = nullptr;
  const cycle::RuleSet* other_ = nullptr;
  bool after_reload_ = false;
  std::array<double, 3> force_n_{};
  double damping_ratio_ = 0.0;
  std::uint8_t reference_ = 0;  // R
  std::uint8_t newest_ = 0;     // L
  bool tracking_ = false;
  std::vector<Step> steps_;
  Injected injected_;
};

/// What the robot heard, in fixed storage (filled inside the counted window).
struct Heard {
  std::vector<canproto::Frame> results;
  std::vector<canproto::Frame> indices;
  std::size_t status_frames = 0;
  std::uint8_t status_flags = 0;  ///< OR of every STATUS's flags
  std::size_t overflow = 0;       ///< answers beyond the storage (a failure)
};

class SocketPath : public ::testing::Test {
 protected:
  FirmwareConfig config;
  CycleSetup setup;
  std::unique_ptr<cycle::Model> model = std::make_unique<cycle::Model>();
  std::unique_ptr<cycle::RuleSet> shipped = std::make_unique<cycle::RuleSet>();
  std::unique_ptr<cycle::RuleSet> swapped = std::make_unique<cycle::RuleSet>();
  std::unique_ptr<cycle::RuleSet> staging = std::make_unique<cycle::RuleSet>();
  std::string swapped_text;
  std::string swapped_path = kSource + "/rules/ur5e_stability_conclusions_swapped.fcl";
  RuleBindings bindings;
  std::unique_ptr<ThreadContext> ctx = std::make_unique<ThreadContext>();
  transport::CanSocket robot;
  Heard heard;
  bool timed_out = false;
  bool send_refused = false;
  bool reload_failed = false;

  // The firmware's start-up, as run_firmware does it, from the shipped config with the
  // sandbox's interface and the test's two timing bounds.
  void SetUp() override {
    std::string text = read_text(kShippedConfig);
    text = with_key(text, "can_interface", iface());
    text = with_key(text, "sample_span_us", std::to_string(kSampleSpanUs));
    const ConfigResult loaded = parse_config(text, kShippedConfig);
    ASSERT_TRUE(loaded.config.has_value()) << loaded.error;
    config = *loaded.config;
    std::string error;
    ASSERT_TRUE(build_cycle_setup(config, setup, error)) << error;
    setup.assembler.resync_after_ns = kResyncAfterNs;
    ASSERT_EQ(cycle::prepare(setup.settings, *model), cycle::SetupError::kNone);
    bindings = rule_bindings(config, setup);
    ASSERT_TRUE(load_rule_set(config.rule_file, bindings, *shipped, error)) << error;

    // The new rules: the shipped file with its conclusions swapped (high <-> less).
    const std::string shipped_text = read_text(kShippedRules);
    ASSERT_NE(shipped_text.find("THEN stability IS high"), std::string::npos);
    ASSERT_NE(shipped_text.find("THEN stability IS less"), std::string::npos);
    swapped_text = replace_all(
        replace_all(replace_all(shipped_text, "THEN stability IS high", "THEN stability IS @"),
                    "THEN stability IS less", "THEN stability IS high"),
        "THEN stability IS @", "THEN stability IS less");
    ASSERT_TRUE(load_rule_text(swapped_path, swapped_text, bindings, *swapped, error)) << error;

    ASSERT_TRUE(set_up_threads(config, setup, *model, *shipped, *ctx))
        << "cannot set up the firmware on '" << iface() << "' (see stderr)";

    transport::SocketOptions options;  // the robot hears RESULT, STATUS, INDICES
    for (const canproto::MessageKind kind :
         {canproto::MessageKind::kResult, canproto::MessageKind::kStatus,
          canproto::MessageKind::kIndices}) {
      options.filter_ids[static_cast<std::size_t>(options.filter_count++)] =
          canproto::id_of(kind, setup.assembler.protocol);
    }
    options.receive_errors = false;
    options.receive_buffer_bytes = 8 << 20;  // STATUS arrives every 2 ms
    ASSERT_EQ(robot.open(iface(), options), transport::OpenStatus::kOk) << iface();
  }

  // Everything pending on the robot's socket, into `heard` (no heap: fixed storage).
  void drain() {
    std::array<transport::RxFrame, transport::kMaxBatchFrames> batch;
    const canproto::ProtocolConfig& protocol = setup.assembler.protocol;
    for (;;) {
      const transport::ReceiveBatch got = robot.receive_batch(batch);
      for (std::size_t k = 0; k < got.frames; ++k) {
        const canproto::Frame& f = batch[k].frame;
        switch (canproto::classify(f.id, protocol)) {
          case canproto::MessageKind::kResult:
          case canproto::MessageKind::kIndices: {
            std::vector<canproto::Frame>& into =
                canproto::classify(f.id, protocol) == canproto::MessageKind::kResult
                    ? heard.results
                    : heard.indices;
            if (into.size() < into.capacity()) {
              into.push_back(f);
            } else {
              ++heard.overflow;
            }
            break;
          }
          case canproto::MessageKind::kStatus:
            ++heard.status_frames;
            heard.status_flags = static_cast<std::uint8_t>(heard.status_flags | f.data[2]);
            break;
          default:
            break;
        }
      }
      if (got.drained || got.status != transport::IoStatus::kOk) return;
    }
  }

  // Waits (draining) until `done(stats)` holds for a copy of the receive thread's statistics,
  // handed over by the firmware's own lock-free StatsHandoff. False after kWaitLimitNs.
  template <typename Done>
  bool wait_for(Done&& done) {
    const std::int64_t give_up_ns = now_ns() + kWaitLimitNs;
    while (now_ns() < give_up_ns) {
      (void)ctx->receive_stats.request();
      const ReceiveStats* stats = ctx->receive_stats.ready();
      if (stats != nullptr) {
        const bool ok = done(*stats);
        ctx->receive_stats.release();
        if (ok) return true;
      }
      drain();
      sleep_ns(1'000'000);
    }
    timed_out = true;
    return false;
  }

  void run(std::vector<Step>& steps, RawSender& raw) {
    std::string error;  // stays empty (no heap) unless the reload fails
    for (Step& step : steps) {
      switch (step.op) {
        case Step::Op::kSend: {
          const transport::BatchResult sent =
              robot.send_batch(std::span<const canproto::Frame>(step.frames.data(), step.count));
          if (sent.queued != step.count) send_refused = true;
          break;
        }
        case Step::Op::kRaw:
          if (!raw.send(step.raw, step.raw_bytes)) send_refused = true;
          break;
        case Step::Op::kPause: {
          const std::int64_t until_ns = now_ns() + step.pause_ns;
          while (now_ns() < until_ns) {
            drain();
            sleep_ns(1'000'000);
          }
          break;
        }
        case Step::Op::kReload:
          if (!reload_rule_text(swapped_path, swapped_text, bindings, *staging, *ctx->rules,
                                error)) {
            reload_failed = true;
            break;
          }
          (void)wait_for([](const ReceiveStats& s) { return s.cycle.rules_adopted == 1; });
          break;
        case Step::Op::kSync:
          (void)wait_for([&](const ReceiveStats& s) {
            return s.socket.rx_frames + s.socket.rx_error_frames + s.socket.rx_rejected_fd >=
                       step.delivered &&
                   s.cycle.results_sent >= step.answers;
          });
          // The answers are queued; let them reach the robot's socket.
          const std::int64_t give_up_ns = now_ns() + kWaitLimitNs;
          while (heard.indices.size() < step.answers && now_ns() < give_up_ns) {
            drain();
            sleep_ns(1'000'000);
          }
          if (heard.indices.size() < step.answers) timed_out = true;
          break;
      }
    }
  }
};

std::vector<Posture> random_postures(std::size_t count) {
  std::mt19937_64 random(29);
  std::uniform_real_distribution<double> angle(-3.0, 3.0);
  std::vector<Posture> postures(count);
  for (Posture& q : postures) {
    for (double& qi : q) qi = angle(random);
  }
  return postures;
}

void expect_assembler(const node::AssemblerCounters& got, const node::AssemblerCounters& want) {
#define STIFFIS_EXPECT_FIELD(field) EXPECT_EQ(got.field, want.field) << #field
  STIFFIS_EXPECT_FIELD(frames_accepted);
  STIFFIS_EXPECT_FIELD(unknown_id);
  STIFFIS_EXPECT_FIELD(wrong_dlc);
  STIFFIS_EXPECT_FIELD(bad_crc);
  STIFFIS_EXPECT_FIELD(reserved_nonzero);
  STIFFIS_EXPECT_FIELD(out_of_range);
  STIFFIS_EXPECT_FIELD(samples_complete);
  STIFFIS_EXPECT_FIELD(sequence_gaps);
  STIFFIS_EXPECT_FIELD(samples_missed);
  STIFFIS_EXPECT_FIELD(duplicates);
  STIFFIS_EXPECT_FIELD(out_of_order);
  STIFFIS_EXPECT_FIELD(foreign_frames);
  STIFFIS_EXPECT_FIELD(incomplete_samples);
  STIFFIS_EXPECT_FIELD(resyncs);
  STIFFIS_EXPECT_FIELD(load_latched);
  STIFFIS_EXPECT_FIELD(process_latched);
}

void expect_socket(const transport::TransportCounters& got,
                   const transport::TransportCounters& want) {
  STIFFIS_EXPECT_FIELD(rx_frames);
  STIFFIS_EXPECT_FIELD(rx_overflow_drops);
  STIFFIS_EXPECT_FIELD(rx_rejected_fd);
  STIFFIS_EXPECT_FIELD(rx_rejected_other);
  STIFFIS_EXPECT_FIELD(rx_error_frames);
  STIFFIS_EXPECT_FIELD(err_tx_timeout);
  STIFFIS_EXPECT_FIELD(err_lost_arbitration);
  STIFFIS_EXPECT_FIELD(err_controller);
  STIFFIS_EXPECT_FIELD(err_protocol);
  STIFFIS_EXPECT_FIELD(err_transceiver);
  STIFFIS_EXPECT_FIELD(err_no_ack);
  STIFFIS_EXPECT_FIELD(err_bus_off);
  STIFFIS_EXPECT_FIELD(err_bus_error);
  STIFFIS_EXPECT_FIELD(err_restarted);
  STIFFIS_EXPECT_FIELD(rx_errors);
  STIFFIS_EXPECT_FIELD(link_down_events);
#undef STIFFIS_EXPECT_FIELD
}

TEST_F(SocketPath, RealThreadsAllocateNothingThroughEveryFaultAndAReloadOfOtherRules) {
  Script script(setup.assembler.protocol, *model, random_postures(40));
  script.phase(*shipped, *swapped, /*after_reload=*/false);
  script.reload();
  script.phase(*swapped, *shipped, /*after_reload=*/true);
  Injected& want = script.injected();
  want.socket.tx_frames = static_cast<std::uint32_t>(2 * want.answers.size());
  heard.results.reserve(want.answers.size() + 64);
  heard.indices.reserve(want.answers.size() + 64);
  RawSender raw;

  std::thread receive([&] { receive_thread(*ctx); });
  std::thread supervision([&] { supervision_thread(*ctx); });
  // Every send from one CPU: one backlog queue in the kernel, so the bus order is the script's
  // (the firmware's threads were created first and keep their own affinity).
  cpu_set_t cpus;
  CPU_ZERO(&cpus);
  bool pinned = false;
  if (sched_getaffinity(0, sizeof cpus, &cpus) == 0) {
    for (std::size_t cpu = 0; cpu < CPU_SETSIZE && !pinned; ++cpu) {
      if (!CPU_ISSET(cpu, &cpus)) continue;
      cpu_set_t one;
      CPU_ZERO(&one);
      CPU_SET(cpu, &one);
      pinned = sched_setaffinity(0, sizeof one, &one) == 0;
    }
  }

  // Both threads past their prologue: each has served a statistics copy from its loop.
  const bool running = wait_for([](const ReceiveStats&) { return true; });
  const std::int64_t give_up_ns = now_ns() + kWaitLimitNs;
  (void)ctx->supervision_stats.request();
  while (ctx->supervision_stats.ready() == nullptr && now_ns() < give_up_ns) sleep_ns(1'000'000);
  const bool supervising = ctx->supervision_stats.ready() != nullptr;
  ctx->supervision_stats.release();

  const std::size_t before = test::process_allocations();
  run(script.steps(), raw);
  request_stop(*ctx);
  receive.join();
  supervision.join();
  sleep_ns(100'000'000);  // the last frames of the threads reach the robot's socket
  drain();
  const std::size_t allocations = test::process_allocations() - before;

  ctx->receive_log.drain(stderr);
  ctx->supervision_log.drain(stderr);
  ASSERT_TRUE(running && supervising) << "the firmware's threads never entered their loops";
  EXPECT_TRUE(pinned) << "the robot's sends could not be kept on one CPU";
  EXPECT_FALSE(timed_out) << "the firmware did not take every frame or send every answer";
  EXPECT_FALSE(send_refused) << "the robot could not send a frame";
  EXPECT_FALSE(reload_failed) << "the reload from text was refused";

  const node::ReceiveCycle& cycle = *ctx->receive;
  const node::ReceiveCounters& counters = cycle.counters();
  const std::size_t answers = want.answers.size();
  std::printf(
      "%zu allocations (malloc family %s) over %zu steps on %s: %llu frames to the "
      "firmware (%u filtered out by the kernel), %u error frames, %u FD frames, %zu answers, "
      "%zu STATUS, %u rule set(s) adopted\n",
      allocations, test::counts_malloc() ? "counted" : "not counted (sanitizer build)",
      script.steps().size(), iface().c_str(), static_cast<unsigned long long>(counters.frames),
      want.filtered, want.socket.rx_error_frames, want.socket.rx_rejected_fd, heard.results.size(),
      heard.status_frames, static_cast<unsigned>(counters.rules_adopted));
  EXPECT_EQ(allocations, 0u);  // readme-tests: zero-heap 0

  // Answers: the right number, sent and heard, each equal to its rule set's.
  EXPECT_GT(counters.results_sent, 0u);
  EXPECT_EQ(counters.results_sent, answers);
  EXPECT_EQ(counters.indices_sent, answers);
  EXPECT_EQ(counters.send_dropped, 0u);
  EXPECT_EQ(counters.not_published, want.joints_rejected);
  EXPECT_EQ(counters.samples, want.assembler.samples_complete);
  EXPECT_EQ(counters.rules_adopted, 1u);
  EXPECT_EQ(counters.frames, want.socket.rx_frames);
  EXPECT_EQ(heard.results.size(), answers);
  EXPECT_EQ(heard.indices.size(), answers);
  EXPECT_EQ(heard.overflow, 0u);
  std::size_t after_reload = 0;
  std::size_t differing = 0;
  const std::size_t comparable = std::min({answers, heard.results.size(), heard.indices.size()});
  for (std::size_t i = 0; i < comparable; ++i) {
    EXPECT_EQ(heard.results[i], want.answers[i][0]) << "RESULT " << i;
    EXPECT_EQ(heard.indices[i], want.answers[i][1]) << "INDICES " << i;
    if (!want.after_reload[i]) continue;
    ++after_reload;
    if (want.answers[i] != want.other_answers[i]) ++differing;
  }
  // The swapped conclusions must change most answers, or "follows the new rules" says little.
  std::printf("%zu of %zu answers after the reload differ from the shipped rules'\n", differing,
              after_reload);
  EXPECT_GE(differing * 2, after_reload);
  EXPECT_GT(after_reload, 0u);

  // Every fault counted by its own cause, exactly as injected.
  expect_assembler(cycle.assembler_counters(), want.assembler);
  expect_socket(ctx->rx_socket.counters(), want.socket);
  EXPECT_EQ(ctx->rx_socket.counters().tx_frames, want.socket.tx_frames);
  EXPECT_EQ(ctx->rx_socket.counters().tx_queue_full, 0u);
  const cycle::Counters& pipeline = cycle.pipeline_counters();
  EXPECT_EQ(pipeline.joints_rejected, want.joints_rejected);
  EXPECT_EQ(pipeline.published, answers);
  EXPECT_EQ(pipeline.load_rejected, 0u);
  EXPECT_EQ(pipeline.engine_faults, 0u);
  EXPECT_EQ(pipeline.load_changes, 0u) << "a corrupted LOAD frame was latched";

  // STATUS: every one the supervision thread sent was heard, and the events were reported.
  const node::SupervisorCounters& supervision_counters = ctx->supervisor->counters();
  EXPECT_GT(supervision_counters.status_sent, 0u);
  EXPECT_EQ(heard.status_frames, supervision_counters.status_sent);
  EXPECT_EQ(ctx->tx_socket.counters().tx_frames, supervision_counters.status_sent);
  for (const std::uint8_t flag :
       {std::uint8_t{canproto::kFlagRulesReloaded}, std::uint8_t{canproto::kFlagCrcError},
        std::uint8_t{canproto::kFlagSequenceGap}, std::uint8_t{canproto::kFlagForeignSender}}) {
    EXPECT_NE(heard.status_flags & flag, 0) << "STATUS flag " << int{flag};
  }
  EXPECT_EQ(robot.counters().rx_overflow_drops, 0u);
  EXPECT_EQ(robot.counters().tx_queue_full, 0u);
}

}  // namespace
}  // namespace stiffis::firmware
