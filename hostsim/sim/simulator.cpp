#include "sim/simulator.h"

#include <linux/can.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/uio.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <deque>
#include <limits>
#include <memory>
#include <numbers>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include <stiffis/canproto/crc8.h>
#include <stiffis/canproto/messages.h>
#include <stiffis/cycle/pipeline.h>
#include <stiffis/kinematics/chain.h>
#include <stiffis/kinematics/forward_kinematics.h>
#include <stiffis/node/advice.h>
#include <stiffis/node/answer.h>
#include <stiffis/node/sample_assembler.h>
#include <stiffis/transport/can_socket.h>
#include "hostio/replace_file.h"
#include "loop/linux_clock.h"
#include "sim/bus_listener.h"
#include "sim/bus_log.h"
#include "sim/fault_plan.h"
#include "sim/latency_stats.h"
#include "sim/periodic_clock.h"
#include "sim/svg_plot.h"
#include "sim/trajectory.h"

namespace stiffis::hostsim {
namespace {

using canproto::Frame;
using canproto::MessageKind;

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

using firmware::realtime_ns;

// What the sender knows about one sample (written by the sending thread only).
struct SentSample {
  bool all_frames_sent = false;  // every frame the plan had for this sample left (kernel took it)
  bool breaks_sample = false;    // a fault that must keep it from completing (drop, crc, ...)
  std::uint8_t sequence = 0;     // its counter
  std::uint16_t segment = 0;
  double time_s = 0;  // since the first sample
};

// What came back for one sample (written by the receiving thread only).
struct ReceivedAnswer {
  // The bus mirror: our own frames as the kernel delivered them (same order and timestamps as
  // every other socket, the firmware's included) went through a SampleAssembler configured like
  // the firmware's. A sample it completed must be answered; one it did not must not be.
  bool complete = false;
  std::uint64_t completed_as = 0;  // its place among the samples the mirror completed (from 1)
  node::JointSample sample{};
  std::array<double, 3> force_n{};
  double damping_ratio = 0;
  std::uint8_t result_copies = 0;
  std::uint8_t indices_copies = 0;
  std::uint8_t advice_copies = 0;
  Frame result{};
  Frame indices{};
  Frame advice{};
  std::int64_t latency_ns = -1;
  bool have_status = false;
  bool status_inconsistent = false;  // two STATUS frames for this sample disagreed
  canproto::StatusMessage status{};
};

// One frame the sender handed to the kernel, in the order it did so (written before the
// syscall, so the receiver finds the entry of every echo it sees).
struct SentFrame {
  Frame frame{};
  std::int64_t record = -1;              // the sample it belongs to; -1: noise, a foreign node's
  std::atomic<bool> refused{false};      // the kernel did not take it: never on the bus
  std::atomic<std::int64_t> sent_ns{0};  // CLOCK_REALTIME after the syscall took it; 0 before
};

// State shared by the two threads.
struct Shared {
  std::vector<SentSample> sent;
  std::vector<ReceivedAnswer> received;
  std::atomic<bool> stop{false};
  std::atomic<bool> sending{false};  // between the first and the last sample
  std::atomic<std::uint64_t> results_seen{0};
  std::atomic<std::uint64_t> status_seen{0};
  std::atomic<std::uint64_t> complete_on_bus{0};  // samples the bus mirror completed
  std::atomic<std::uint64_t> frames_sent{0};      // input frames the kernel took from us
  std::atomic<std::uint64_t> frames_echoed{0};    // of those, seen back on the bus
  /// The frames on input IDs the sender gave the kernel, as a ring: which record a frame seen
  /// on the bus belongs to is looked up here, not guessed from its 8-bit counter (which wraps
  /// every 256 samples, and skips whole wraps when the link was down). 2^16 frames are tens of
  /// seconds of lag at 500 Hz; a receiver further behind voids the check (frame_log_overflow).
  static constexpr std::size_t kFrameLogSize = std::size_t{1} << 16;
  std::unique_ptr<SentFrame[]> frame_log = std::make_unique<SentFrame[]>(kFrameLogSize);
  std::atomic<std::size_t> frame_log_head{0};  // entries written (sender)
  std::atomic<std::size_t> frame_log_tail{0};  // entries resolved (receiver)
  std::atomic<bool> frame_log_overflow{false};
};

bool same_frame(const Frame& a, const Frame& b) {
  return a.id == b.id && a.dlc == b.dlc &&
         std::equal(a.data.begin(), a.data.begin() + std::min<std::size_t>(a.dlc, 8),
                    b.data.begin());
}

// Receiver-side statistics (owned by the receiver thread until it is joined).
struct ReceiverStats {
  LatencyStats latency;
  LatencyStats compute;                 // from STATUS bytes 4-5
  std::uint64_t stray_answers = 0;      // RESULT/INDICES whose sequence we never completed
  std::uint64_t bad_answer_frames = 0;  // output frames that failed to decode (CRC, DLC, ...)
  std::uint64_t status_frames = 0;
  std::uint64_t stale_status = 0;
  /// Each stale episode seen: (kernel time of its first stale STATUS, kernel time of the last
  /// sample completed on the bus before it; 0 = none yet). Classified after the run.
  std::vector<std::pair<std::int64_t, std::int64_t>> stale_starts;
  std::int64_t last_complete_ns = 0;          // kernel time of the last sample completed on the bus
  std::array<std::uint64_t, 8> flag_count{};  // STATUS byte 2 bits
  std::uint64_t fault_status = 0;
  std::uint32_t rx_overflow_drops = 0;  // frames our own socket lost: the mirror is void then
  std::uint64_t echoes_missing = 0;     // frames the kernel took from us that never came back
  std::uint64_t unattributed_completions = 0;  // samples completed by a frame not in our log
  std::uint32_t rx_errors = 0;
};

// What the firmware must answer for a sample the mirror completed: the pipeline's verdict and,
// when it publishes, the result and its frames (the receiver's disambiguation and the final
// check must agree on it).
cycle::CycleStatus expected_answer(const ExpectedPipeline& pipeline, cycle::Workspace& ws,
                                   const ReceivedAnswer& a, cycle::Result& result,
                                   node::ResultFrames& frames) {
  std::uint8_t encode_flags = 0;
  return node::answer_sample(pipeline.model, *pipeline.rules, ws, a.sample, a.force_n,
                             a.damping_ratio, pipeline.assembler.protocol, result, frames,
                             encode_flags);
}

std::uint8_t sequence_of(const Frame& f) {
  return f.data[canproto::kSequenceByte];
}

void receive_loop(BusListener& rx, const ExpectedPipeline& pipeline, Shared& shared,
                  ReceiverStats& stats, node::SampleAssembler& mirror, CandumpWriter* record,
                  const char* interface) {
  const canproto::ProtocolConfig& protocol = pipeline.assembler.protocol;
  std::array<std::int64_t, 256> joints_time_ns{};  // kernel time of our own last JOINTS frame
  bool in_stale = true;  // before the first sample the firmware reports stale input
  std::vector<BusFrame> batch(512);

  // Which record a frame on the bus is: its entry in the sender's log. Echoes come back in the
  // order the kernel took the frames, except that frames sent from different CPUs wait in
  // different CPUs' backlogs: on a starved guest, 30 frames were seen delivered behind 10 ms of
  // newer ones. So an echo is looked for among all unresolved entries, oldest first (frames
  // refused by the kernel resolve at once), and an entry is given up (its echo lost, as around
  // a link going down: counted) once an echo of ours stamped kGiveUp_ns after the syscall that
  // sent it has arrived. Not sooner, nor by position, or a late echo would find no entry; not
  // much later, or a frame identical to a lost one (same counter, a held posture) a counter
  // wrap later (256 ms at 1 kHz) would take its entry. -1: not a frame of ours.
  constexpr std::int64_t kGiveUp_ns = 100'000'000;
  std::vector<std::uint8_t> matched(Shared::kFrameLogSize, 0);
  std::size_t tail = 0;
  const auto resolved = [&](std::size_t i) {
    const std::size_t slot = i % Shared::kFrameLogSize;
    return matched[slot] != 0 || shared.frame_log[slot].refused.load(std::memory_order_acquire);
  };
  const auto frame_record = [&](const Frame& frame, std::int64_t echo_ns) -> std::int64_t {
    const std::size_t head = shared.frame_log_head.load(std::memory_order_acquire);
    std::size_t found = head;
    for (std::size_t i = tail; i < head; ++i) {
      if (resolved(i)) continue;
      if (same_frame(shared.frame_log[i % Shared::kFrameLogSize].frame, frame)) {
        found = i;
        matched[i % Shared::kFrameLogSize] = 1;
        break;
      }
    }
    for (; tail < head; ++tail) {
      const std::size_t slot = tail % Shared::kFrameLogSize;
      const std::int64_t sent_ns = shared.frame_log[slot].sent_ns.load(std::memory_order_acquire);
      if (resolved(tail)) {
        matched[slot] = 0;
      } else if (found != head && sent_ns != 0 && echo_ns - sent_ns > kGiveUp_ns) {
        ++stats.echoes_missing;
      } else {
        break;
      }
    }
    shared.frame_log_tail.store(tail, std::memory_order_release);
    return found == head ? -1 : shared.frame_log[found % Shared::kFrameLogSize].record;
  };
  // The record of the newest JOINTS frame of ours with each counter (for the sample the mirror
  // completes with it).
  std::array<std::int64_t, 256> record_of_sequence{};
  record_of_sequence.fill(-1);

  // Which record an answer means. The firmware answers samples in the order they completed, and
  // its answers reach the bus in that order but for the cross-CPU reordering above (answers of
  // up to kReorderWindow samples apart are taken in either order), so a RESULT belongs to the
  // oldest complete, unanswered sample with its counter; one kReorderWindow samples older than
  // an answered one was left unanswered (lost). Two such samples a counter wrap (256) apart are
  // told apart by the answer itself: the firmware lagging a wrap behind (under QEMU's TCG a
  // 0.3 s pause at 500 Hz was answered up to 535 ms late) answers the older, one that skipped a
  // wrap (link down, its sockets reopened after ours) the newer, and the content of its RESULT
  // is the expected RESULT of the one it answered. INDICES follow their RESULT. A STATUS names the
  // sample the firmware processed last, and is checked against it only when that is the sample
  // answered last: while the firmware catches up, the supervision thread reads a snapshot the
  // receive thread has just written and sends on its own socket, which a guest with two CPUs
  // may deliver before or after any of the RESULTs around it, so no other mapping is sure.
  constexpr std::size_t kReorderWindow = 192;       // < 256: no two counters alike within it
  std::deque<std::size_t> unanswered;               // complete records, in bus order
  std::array<std::int64_t, 256> answered_record{};  // the record the last RESULT with it meant
  answered_record.fill(-1);
  std::int64_t last_answered = -1;  // the record of the last RESULT
  auto ws = std::make_unique<cycle::Workspace>();
  const auto expected_result = [&](std::size_t k) {
    cycle::Result result{};
    node::ResultFrames frames{};
    (void)expected_answer(pipeline, *ws, shared.received[k], result, frames);
    return frames.result;
  };
  const auto answer_record = [&](const Frame& frame, MessageKind kind) -> std::int64_t {
    const std::uint8_t seq = sequence_of(frame);
    if (kind == MessageKind::kStatus) {
      const bool names_last = last_answered >= 0 &&
                              shared.sent[static_cast<std::size_t>(last_answered)].sequence == seq;
      return names_last ? last_answered : -1;
    }
    if (kind == MessageKind::kResult) {
      const auto with_seq = [&](std::size_t k) { return shared.sent[k].sequence == seq; };
      auto target = std::find_if(unanswered.begin(), unanswered.end(), with_seq);
      if (target != unanswered.end() &&
          std::find_if(std::next(target), unanswered.end(), with_seq) != unanswered.end()) {
        for (auto it = target; it != unanswered.end();
             it = std::find_if(std::next(it), unanswered.end(), with_seq)) {
          if (same_frame(expected_result(*it), frame)) {
            target = it;
            break;
          }
        }
      }
      if (target != unanswered.end()) {
        const std::size_t k = *target;
        unanswered.erase(target);
        while (!unanswered.empty() && unanswered.front() + kReorderWindow < k)
          unanswered.pop_front();
        answered_record[seq] = static_cast<std::int64_t>(k);
        last_answered = static_cast<std::int64_t>(k);
        return last_answered;
      }
    }
    // A second RESULT of an answered sample, its INDICES, or an answer to a sample the mirror
    // did not see complete: the record its counter last meant.
    return answered_record[seq] >= 0 ? answered_record[seq] : record_of_sequence[seq];
  };
  // Answers wait until the mirror has taken every input frame stamped before them: the kernel
  // hands a frame to the sockets listening one after the other, and a guest CPU descheduled by
  // its host between two of them lets the firmware read a sample, compute it and put its RESULT
  // on the bus before this socket has the sample's last frame. Under QEMU's TCG, without this,
  // a RESULT was now and then given to the sample 256 before its own (then counted lost).
  struct HeldAnswer {
    Frame frame;
    MessageKind kind;
    std::int64_t t_ns;
    std::int64_t last_complete_ns;  // the mirror's, when it arrived (for stale episodes)
  };
  std::deque<HeldAnswer> held;
  const auto handle_answer = [&](const HeldAnswer& h) {
    const std::uint8_t seq = sequence_of(h.frame);
    if (h.kind == MessageKind::kStatus) {
      canproto::StatusMessage m;
      if (canproto::decode(h.frame, protocol, m) != canproto::DecodeStatus::kOk) {
        ++stats.bad_answer_frames;
        return;
      }
      ++stats.status_frames;
      for (std::size_t bit = 0; bit < stats.flag_count.size(); ++bit)
        if ((static_cast<unsigned>(m.flags) >> bit) & 1u) ++stats.flag_count[bit];
      if (m.state == canproto::State::kStaleInput) {
        ++stats.stale_status;
        if (!in_stale) stats.stale_starts.emplace_back(h.t_ns, h.last_complete_ns);
        in_stale = true;
        return;
      }
      in_stale = false;
      if (m.state == canproto::State::kFault) ++stats.fault_status;
      if (m.compute_time_ns > 0) stats.compute.add(m.compute_time_ns);
      const std::int64_t index = answer_record(h.frame, h.kind);
      if (index < 0) return;
      ReceivedAnswer& answer = shared.received[static_cast<std::size_t>(index)];
      if (answer.have_status &&
          (answer.status.state != m.state || answer.status.stability_class != m.stability_class)) {
        answer.status_inconsistent = true;
      }
      if (!answer.have_status) answer.status = m;
      answer.have_status = true;
      return;
    }
    bool ok = false;
    if (h.kind == MessageKind::kResult) {
      canproto::ResultMessage m;
      ok = canproto::decode(h.frame, protocol, m) == canproto::DecodeStatus::kOk;
    } else if (h.kind == MessageKind::kAdvice) {
      canproto::AdviceMessage m;
      ok = canproto::decode(h.frame, protocol, m) == canproto::DecodeStatus::kOk;
    } else {
      canproto::IndicesMessage m;
      ok = canproto::decode(h.frame, protocol, m) == canproto::DecodeStatus::kOk;
    }
    if (!ok) {
      ++stats.bad_answer_frames;
      return;
    }
    const std::int64_t index = answer_record(h.frame, h.kind);
    if (index < 0) {
      ++stats.stray_answers;
      return;
    }
    ReceivedAnswer& answer = shared.received[static_cast<std::size_t>(index)];
    if (h.kind == MessageKind::kResult) {
      if (answer.result_copies == 0) {
        answer.result = h.frame;
        answer.latency_ns = h.t_ns - joints_time_ns[seq];
        stats.latency.add(answer.latency_ns);
        shared.results_seen.fetch_add(1, std::memory_order_release);
      }
      if (answer.result_copies < 255) ++answer.result_copies;
    } else if (h.kind == MessageKind::kAdvice) {
      if (answer.advice_copies == 0) answer.advice = h.frame;
      if (answer.advice_copies < 255) ++answer.advice_copies;
    } else {
      if (answer.indices_copies == 0) answer.indices = h.frame;
      if (answer.indices_copies < 255) ++answer.indices_copies;
    }
  };
  // release_answers(until_ns): hands on the held answers stamped before until_ns.
  const auto release_answers = [&](std::int64_t until_ns) {
    while (!held.empty() && held.front().t_ns < until_ns) {
      handle_answer(held.front());
      held.pop_front();
    }
  };
  while (!shared.stop.load(std::memory_order_relaxed)) {
    const std::size_t n = rx.read(batch, 10);
    if (n == 0) release_answers(INT64_MAX);  // 10 ms without a frame: nothing is on its way
    // Every time that matters comes from the kernel's timestamps, so reading late costs no
    // accuracy: pausing 1 ms after each batch keeps this thread from waking per frame (under
    // user-mode Linux a wake-up costs more than the frame's whole processing).
    if (n > 0) sleep_for_ns(1'000'000);
    for (std::size_t k = 0; k < n; ++k) {
      const BusFrame& in = batch[k];
      const std::int64_t t_ns = in.kernel_time_ns != 0 ? in.kernel_time_ns : realtime_ns();
      if (record != nullptr) record->write(t_ns / 1000, interface, in.frame);
      const MessageKind kind = canproto::classify(in.frame.id, protocol);
      const std::uint8_t seq = sequence_of(in.frame);
      // An input frame stamped after a held answer: the sample that answer is for has been
      // taken by the mirror (below, before the answer is released).
      const bool input = canproto::is_input(kind);
      switch (kind) {
        case MessageKind::kJoints12:
        case MessageKind::kJoints34:
        case MessageKind::kJoints56:
        case MessageKind::kLoad:
        case MessageKind::kProcess: {
          shared.frames_echoed.fetch_add(1, std::memory_order_release);
          const std::int64_t sent_record = frame_record(in.frame, t_ns);
          node::JointSample sample;
          const auto pushed = mirror.push(in.frame, t_ns, sample);
          if (kind == MessageKind::kLoad || kind == MessageKind::kProcess) break;
          if (sent_record >= 0) {  // noise and other nodes' frames name no record of ours
            joints_time_ns[seq] = t_ns;
            record_of_sequence[seq] = sent_record;
          }
          if (pushed.status != node::AssembleStatus::kSampleReady) break;
          // The frame that completed the sample is one of its own three.
          if (sent_record < 0) ++stats.unattributed_completions;
          const std::int64_t index =
              sent_record >= 0 ? sent_record : record_of_sequence[sample.sequence];
          if (index < 0 || static_cast<std::size_t>(index) >= shared.received.size()) break;
          ReceivedAnswer& answer = shared.received[static_cast<std::size_t>(index)];
          unanswered.push_back(static_cast<std::size_t>(index));
          answer.complete = true;
          answer.completed_as = shared.complete_on_bus.load(std::memory_order_relaxed) + 1;
          answer.sample = sample;
          answer.force_n = mirror.force_n();
          answer.damping_ratio = mirror.damping_ratio();
          stats.last_complete_ns = t_ns;
          shared.complete_on_bus.fetch_add(1, std::memory_order_release);
          break;
        }
        case MessageKind::kResult:
        case MessageKind::kIndices:
        case MessageKind::kAdvice:
          held.push_back({in.frame, kind, t_ns, stats.last_complete_ns});
          break;
        case MessageKind::kStatus:
          shared.status_seen.fetch_add(1, std::memory_order_release);  // the firmware is up
          held.push_back({in.frame, kind, t_ns, stats.last_complete_ns});
          break;
        default:
          break;
      }
      // Or stamped 20 ms after one: no guest was seen to hold a frame half delivered that long.
      release_answers(input ? t_ns : t_ns - 20'000'000);
    }
  }
  release_answers(INT64_MAX);
  stats.rx_overflow_drops = rx.overflow_drops();
  stats.rx_errors = rx.errors();
}

// --- building the trajectory ---------------------------------------------------------------

KinematicsFn make_kinematics(const cycle::Model& model) {
  return [chain = model.kernel.chain](const JointAngles& q) {
    kinematics::JointVector qv;
    for (Eigen::Index j = 0; j < 6; ++j) qv(j) = q[static_cast<std::size_t>(j)];
    kinematics::JointFrames frames;
    kinematics::Jacobian jac;
    kinematics::pose_and_jacobian(chain, qv, frames, jac);
    FlangeKinematics k;
    for (Eigen::Index a = 0; a < 3; ++a) {
      k.position_m[static_cast<std::size_t>(a)] = frames.end.translation_m(a);
      for (Eigen::Index b = 0; b < 3; ++b)
        k.rotation[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)] =
            frames.end.rotation(a, b);
    }
    for (Eigen::Index a = 0; a < 6; ++a)
      for (Eigen::Index b = 0; b < 6; ++b)
        k.jacobian[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)] = jac(a, b);
    return k;
  };
}

std::optional<Trajectory> build_trajectory(const Options& o, const ExpectedPipeline& pipeline,
                                           std::string& error) {
  Trajectory all;
  const auto segment_samples = static_cast<std::size_t>(std::llround(o.segment_s * o.rate_hz));
  // Polishing starts from posture 3, the study's least stretched posture (see PolishParams).
  const auto& posture3 = study_postures()[2];
  JointAngles start{};
  for (std::size_t j = 0; j < 6; ++j) start[j] = posture3.q_deg[j] / kRadToDeg;
  for (const auto& spec : o.trajectory) {
    switch (spec.kind) {
      case TrajectoryKind::kPostures:
        all.append(make_study_postures(std::max<std::size_t>(
            1, static_cast<std::size_t>(std::llround(o.hold_s * o.rate_hz)))));
        break;
      case TrajectoryKind::kPolish: {
        auto t = make_polish_sweep(start, segment_samples, o.rate_hz, PolishParams{},
                                   make_kinematics(pipeline.model), error);
        if (!t) return std::nullopt;
        all.append(*t);
        break;
      }
      case TrajectoryKind::kJointSweep:
        all.append(make_joint_sweep(start, segment_samples, o.rate_hz));
        break;
      case TrajectoryKind::kRandom:
        all.append(make_random(segment_samples, o.random_limit_deg / kRadToDeg, o.seed));
        break;
      case TrajectoryKind::kCsv: {
        auto t = read_csv_trajectory(spec.csv_path, error);
        if (!t) return std::nullopt;
        all.append(*t);
        break;
      }
    }
  }
  if (all.size() == 0) {
    error = "the trajectory is empty";
    return std::nullopt;
  }
  if (o.samples) {  // trim, or repeat from the start, to exactly --samples
    Trajectory exact;
    exact.segment_names = all.segment_names;
    for (std::uint64_t i = 0; i < *o.samples; ++i) {
      const std::size_t k = static_cast<std::size_t>(i % all.size());
      exact.q_rad.push_back(all.q_rad[k]);
      exact.segment.push_back(all.segment[k]);
      if (!all.process.empty()) exact.process.push_back(all.process[k]);
    }
    all = std::move(exact);
  }
  return all;
}

// --- sending ---------------------------------------------------------------------------------

struct SenderStats {
  std::uint64_t frames_sent = 0;
  std::uint64_t tx_failed = 0;  // queue full or interface down: frame not on the bus
  std::uint64_t samples_attempted = 0;
  std::int64_t elapsed_ns = 0;
  std::uint64_t pacing_overruns = 0;
  std::array<std::uint32_t, kFaultKindCount> injected{};
  std::uint32_t noise_wrong_dlc = 0;  // noise frames on JOINTS IDs with a DLC other than 8
  std::uint32_t noise_bad_crc = 0;    // noise frames on JOINTS IDs with DLC 8 (CRC always wrong)
  std::uint32_t noise_foreign_id = 0;
  transport::TransportCounters transport{};
  std::vector<std::pair<std::int64_t, std::int64_t>> stall_windows;  // CLOCK_REALTIME ns
};

// Sends frames in batches: the frames of one sample are queued and leave in ONE sendmmsg()
// call, so they reach the bus back to back however this process is scheduled. Which samples the
// firmware can complete is not decided here but by the bus mirror in the receiver, from what the
// kernel actually delivered.
class FrameSender {
 public:
  FrameSender(transport::CanSocket& tx, Shared& shared, SenderStats& stats)
      : tx_(tx), shared_(shared), stats_(stats) {}

  /// `record` for queue(): a new record whenever the JOINTS sequence changes (replay, where
  /// samples are found in a log, not planned).
  static constexpr std::size_t kBySequence = SIZE_MAX;
  /// Records assigned through kBySequence so far.
  [[nodiscard]] std::size_t records_used() const { return next_record_; }

  /// Queue `frame` as part of sample `record` (JOINTS frames publish the sequence -> record
  /// mapping before they are sent).
  void queue(const Frame& frame, std::size_t record, std::uint16_t segment, double time_s) {
    if (batch_.size() == kMaxBatch) flush();
    const auto kind = canproto::classify(frame.id, shared_protocol_);
    const bool joints = kind == MessageKind::kJoints12 || kind == MessageKind::kJoints34 ||
                        kind == MessageKind::kJoints56;
    const std::uint8_t seq = frame.data[canproto::kSequenceByte];
    const bool by_sequence = record == kBySequence;
    if (by_sequence) {
      if (!joints) {
        record = next_record_ == 0 ? 0 : next_record_ - 1;
      } else if (next_record_ == 0 || seq != last_sequence_) {
        record = next_record_++;
        last_sequence_ = seq;
      } else {
        record = next_record_ - 1;
      }
    }
    if (record >= shared_.sent.size()) return;
    if (joints && (record != last_record_ || !have_last_record_)) {
      SentSample& s = shared_.sent[record];
      s.segment = segment;
      s.time_s = time_s;
      s.all_frames_sent = true;
      if (by_sequence) s.sequence = seq;  // a new record found in the log
      last_record_ = record;
      have_last_record_ = true;
    }
    batch_.push_back({frame, record, joints, canproto::is_input(kind), true});
  }

  /// Queue a frame that belongs to no sample of ours (a foreign node's, noise).
  void queue_stray(const Frame& frame) {
    if (batch_.size() == kMaxBatch) flush();
    const auto kind = canproto::classify(frame.id, shared_protocol_);
    batch_.push_back({frame, 0, false, canproto::is_input(kind), false});
  }

  /// Send everything queued (one syscall when the kernel takes it all). CanSocket::send_batch
  /// counts every refused frame by cause and notices a link that went down (service() then
  /// reopens it).
  void flush() {
    if (batch_.empty()) return;
    std::array<Frame, kMaxBatch> frames{};
    for (std::size_t k = 0; k < batch_.size(); ++k) frames[k] = batch_[k].frame;
    // Logged before the syscall: the receiver may see an echo before send_batch() returns.
    std::array<SentFrame*, kMaxBatch> logged{};
    std::size_t head = shared_.frame_log_head.load(std::memory_order_relaxed);
    const std::size_t tail = shared_.frame_log_tail.load(std::memory_order_acquire);
    if (head - tail + batch_.size() > Shared::kFrameLogSize)
      shared_.frame_log_overflow.store(true, std::memory_order_relaxed);
    if (!shared_.frame_log_overflow.load(std::memory_order_relaxed)) {
      for (std::size_t k = 0; k < batch_.size(); ++k) {
        if (!batch_[k].echoed) continue;  // the receiver listens to input IDs only
        SentFrame& e = shared_.frame_log[head++ % Shared::kFrameLogSize];
        e.frame = batch_[k].frame;
        e.record = batch_[k].ours ? static_cast<std::int64_t>(batch_[k].record) : -1;
        e.refused.store(false, std::memory_order_relaxed);
        e.sent_ns.store(0, std::memory_order_relaxed);
        logged[k] = &e;
      }
      shared_.frame_log_head.store(head, std::memory_order_release);
    }
    const transport::BatchResult sent =
        tx_.send_batch(std::span<const Frame>(frames.data(), batch_.size()));
    const std::int64_t sent_ns = realtime_ns();
    for (std::size_t k = 0; k < batch_.size(); ++k) {
      if (logged[k] == nullptr) continue;
      if (k < sent.queued)
        logged[k]->sent_ns.store(sent_ns, std::memory_order_release);
      else
        logged[k]->refused.store(true, std::memory_order_release);
    }
    for (std::size_t k = 0; k < batch_.size(); ++k) {
      if (k < sent.queued) {
        ++stats_.frames_sent;
        // The drain waits for the echo of what the receiver listens to: input IDs only.
        if (batch_[k].echoed) shared_.frames_sent.fetch_add(1, std::memory_order_release);
      } else {
        ++stats_.tx_failed;
        if (batch_[k].joints) shared_.sent[batch_[k].record].all_frames_sent = false;
      }
    }
    batch_.clear();
  }

  /// The protocol (to classify frames).
  void set_protocol(const canproto::ProtocolConfig& protocol) { shared_protocol_ = protocol; }

 private:
  static constexpr std::size_t kMaxBatch = 16;
  struct Entry {
    Frame frame;
    std::size_t record;
    bool joints;
    bool echoed;
    bool ours;  // a frame of record `record` (else noise, a foreign node's)
  };

  transport::CanSocket& tx_;
  Shared& shared_;
  SenderStats& stats_;
  canproto::ProtocolConfig shared_protocol_{};
  std::vector<Entry> batch_;
  std::size_t next_record_ = 0;
  std::uint8_t last_sequence_ = 0;
  std::size_t last_record_ = 0;
  bool have_last_record_ = false;
};

Frame joints_frame(const JointAngles& q, std::size_t pair, std::uint8_t seq,
                   const canproto::ProtocolConfig& protocol) {
  canproto::JointsMessage m;
  m.pair = static_cast<canproto::JointPair>(pair);
  m.q_rad = {q[2 * pair], q[2 * pair + 1]};
  m.sequence = seq;
  Frame f;
  (void)canproto::encode(m, protocol, f);  // out-of-range angles saturate; the firmware sees that
  return f;
}

// The frame of a `foreign` fault after stream sample `seq` (fault_plan.h): a well-formed
// JOINTS frame of another node with a counter unrelated to the stream's, 64..191 ahead of it
// (so about half look "newer" and half "older" to a receiver that only compares counters).
Frame foreign_frame(std::uint8_t seq, const canproto::ProtocolConfig& protocol) {
  canproto::JointsMessage m;
  m.pair = static_cast<canproto::JointPair>(seq % 3);
  m.q_rad = {0.5 + 0.001 * seq, -0.25};
  m.sequence = static_cast<std::uint8_t>(seq + 64u + (seq * 73u) % 128u);
  Frame f;
  (void)canproto::encode(m, protocol, f);
  return f;
}

// Noise frame number `n` (fault_plan.h): deterministic (SplitMix64 of n), never decodable.
enum class NoiseCause : std::uint8_t { kWrongDlc, kBadCrc, kForeignId };
struct NoiseFrame {
  Frame frame;
  NoiseCause cause = NoiseCause::kForeignId;
};
NoiseFrame noise_frame(std::uint64_t n, const canproto::ProtocolConfig& protocol) {
  std::uint64_t z = (n + 1) * 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  NoiseFrame out;
  Frame& f = out.frame;
  for (std::size_t k = 0; k < 8; ++k) f.data[k] = static_cast<std::uint8_t>(z >> (8 * k));
  const std::uint64_t pick = (n * 0x2545F4914F6CDD1Dull) >> 40;
  // Half on the JOINTS IDs (the decoder's work), half on IDs that are no message of ours.
  if ((pick & 1u) == 0) {
    f.id = static_cast<std::uint16_t>(protocol.input_base_id + (pick >> 1) % 3);
    f.dlc = static_cast<std::uint8_t>((pick >> 8) % 9);
    if (f.dlc == canproto::kFrameDlc) {
      // A random 8-byte frame passes the CRC 1 time in 256: make sure this one does not.
      if (f.data[canproto::kCrcByte] == canproto::frame_crc(f)) f.data[canproto::kCrcByte] ^= 0xA5;
      out.cause = NoiseCause::kBadCrc;
    } else {
      for (std::size_t k = f.dlc; k < 8; ++k) f.data[k] = 0;
      out.cause = NoiseCause::kWrongDlc;
    }
  } else {
    f.id = static_cast<std::uint16_t>((pick >> 1) & 0x7FF);
    while (canproto::classify(f.id, protocol) != MessageKind::kUnknown)
      f.id = static_cast<std::uint16_t>((f.id + 0x40) & 0x7FF);
    f.dlc = static_cast<std::uint8_t>((pick >> 12) % 9);
    for (std::size_t k = f.dlc; k < 8; ++k) f.data[k] = 0;
    out.cause = NoiseCause::kForeignId;
  }
  return out;
}

class Progress {
 public:
  Progress(bool enabled, std::size_t total) : enabled_(enabled), total_(total) {}
  void update(std::size_t done, const Shared& shared, const SenderStats& s, bool force = false) {
    if (!enabled_) return;
    const std::int64_t now = monotonic_ns();
    if (!force && now - last_ns_ < 250'000'000) return;
    last_ns_ = now;
    std::fprintf(stderr,
                 "\rstiffis-hostsim: %zu/%zu samples sent, %" PRIu64 " complete, %" PRIu64
                 " answered, %" PRIu64 " STATUS, %" PRIu64 " tx failed   ",
                 done, total_, shared.complete_on_bus.load(), shared.results_seen.load(),
                 shared.status_seen.load(), s.tx_failed);
    std::fflush(stderr);
  }
  void finish() {
    if (enabled_) std::fputc('\n', stderr);
  }

 private:
  bool enabled_;
  std::size_t total_;
  std::int64_t last_ns_ = 0;
};

void send_trajectory(const Options& o, const Trajectory& trajectory, const FaultPlan& plan,
                     const canproto::ProtocolConfig& protocol, FrameSender& sender,
                     transport::CanSocket& tx, Shared& shared, SenderStats& stats) {
  const auto period_ns = static_cast<std::int64_t>(std::llround(1e9 / o.rate_hz));
  PeriodicClock clock(period_ns);
  Progress progress(o.progress, trajectory.size());
  std::optional<Frame> late_frame;  // reorder: JOINTS_56 of the previous sample
  std::uint32_t burst_left = 0;
  std::optional<std::array<double, 3>> last_force;
  std::optional<double> last_damping;
  std::uint64_t noise_sent = 0;
  const std::int64_t start_ns = monotonic_ns();
  shared.sending.store(true, std::memory_order_release);
  transport::LinkState link = tx.state();
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    if (i > 0 && burst_left == 0) clock.wait();
    if (burst_left > 0 && --burst_left == 0) clock.restart();
    const std::int64_t sample_ns = monotonic_ns();
    tx.service(sample_ns);
    if (tx.state() != link) {  // a down/up is rare and worth one line each way
      link = tx.state();
      std::fprintf(stderr, "stiffis-hostsim: send socket: link %s at sample %zu (%.3f s)\n",
                   transport::to_string(link), i,
                   static_cast<double>(monotonic_ns() - start_ns) * 1e-9);
    }
    ++stats.samples_attempted;
    const auto seq = static_cast<std::uint8_t>(i & 0xFF);
    const auto segment = trajectory.segment[i];
    const double time_s = static_cast<double>(i) / o.rate_hz;

    // Latched inputs: on change, and every --latched-every samples as a keep-alive.
    std::optional<std::array<double, 3>> force = o.load_n;
    std::optional<double> damping = o.damping;
    if (!trajectory.process.empty() && trajectory.process[i]) {
      force = trajectory.process[i]->force_n;
      damping = trajectory.process[i]->damping_ratio;
    }
    const bool refresh = i % o.latched_every == 0;
    if (force && (refresh || force != last_force)) {
      canproto::LoadMessage m{*force, seq};
      Frame f;
      (void)canproto::encode(m, protocol, f);
      sender.queue(f, i, segment, time_s);
      last_force = force;
    }
    if (damping && (refresh || damping != last_damping)) {
      canproto::ProcessMessage m{*damping, seq};
      Frame f;
      (void)canproto::encode(m, protocol, f);
      sender.queue(f, i, segment, time_s);
      last_damping = damping;
    }

    std::array<Frame, 3> frames{};
    for (std::size_t p = 0; p < 3; ++p)
      frames[p] = joints_frame(trajectory.q_rad[i], p, seq, protocol);
    const auto fault = plan.at(i);
    if (fault) ++stats.injected[static_cast<std::size_t>(*fault)];
    shared.sent[i].breaks_sample = fault && *fault != FaultKind::kDuplicate &&
                                   *fault != FaultKind::kBurst && *fault != FaultKind::kStall &&
                                   *fault != FaultKind::kForeign;
    const auto send = [&](const Frame& f) { sender.queue(f, i, segment, time_s); };
    const bool normal = !fault || *fault == FaultKind::kBurst || *fault == FaultKind::kStall ||
                        *fault == FaultKind::kForeign;
    if (normal) {
      if (fault == FaultKind::kBurst) burst_left = plan.counts().burst_length;
      send(frames[0]);
      if (late_frame) {  // the previous sample was "reorder": its JOINTS_56 goes out now
        sender.queue(*late_frame, i - 1, trajectory.segment[i - 1], time_s);
        late_frame.reset();
      }
      send(frames[1]);
      send(frames[2]);
    } else {
      switch (*fault) {
        case FaultKind::kDrop:
          send(frames[0]);
          send(frames[2]);
          break;
        case FaultKind::kCorruptCrc: {
          Frame bad = frames[1];
          bad.data[canproto::kCrcByte] ^= 0x5A;
          send(frames[0]);
          send(bad);
          send(frames[2]);
          break;
        }
        case FaultKind::kDuplicate:
          send(frames[0]);
          send(frames[1]);
          send(frames[1]);
          send(frames[2]);
          break;
        case FaultKind::kReorder:
          send(frames[0]);
          send(frames[1]);
          late_frame = frames[2];
          break;
        case FaultKind::kTruncateDlc: {
          Frame short_frame = frames[1];
          short_frame.dlc = 7;
          short_frame.data[7] = 0;
          send(frames[0]);
          send(short_frame);
          send(frames[2]);
          break;
        }
        case FaultKind::kGap:
        case FaultKind::kBurst:
        case FaultKind::kStall:
        case FaultKind::kForeign:
          break;
      }
    }
    sender.flush();
    // Foreign frame a quarter period and noise half a period after the sample, so that neither
    // overlaps a sample of ours (the assembler may drop the one a foreign frame overlaps).
    if (fault == FaultKind::kForeign) {
      sleep_for_ns(sample_ns + period_ns / 4 - monotonic_ns());
      sender.queue_stray(foreign_frame(seq, protocol));
      sender.flush();
    }
    if (plan.counts().noise_per_sample > 0 && burst_left == 0) {
      sleep_for_ns(sample_ns + period_ns / 2 - monotonic_ns());
      for (std::uint32_t k = 0; k < plan.counts().noise_per_sample; ++k) {
        const NoiseFrame noise = noise_frame(noise_sent++, protocol);
        sender.queue_stray(noise.frame);
        switch (noise.cause) {
          case NoiseCause::kWrongDlc:
            ++stats.noise_wrong_dlc;
            break;
          case NoiseCause::kBadCrc:
            ++stats.noise_bad_crc;
            break;
          case NoiseCause::kForeignId:
            ++stats.noise_foreign_id;
            break;
        }
      }
      sender.flush();
    }
    if (fault == FaultKind::kStall) {
      const std::int64_t begin = realtime_ns();
      sleep_for_ns(static_cast<std::int64_t>(plan.counts().stall_ms) * 1'000'000);
      stats.stall_windows.emplace_back(begin, realtime_ns());
      clock.restart();
    }
    progress.update(i + 1, shared, stats);
  }
  shared.sending.store(false, std::memory_order_release);
  stats.elapsed_ns = monotonic_ns() - start_ns;
  stats.pacing_overruns = clock.overruns();
  progress.update(trajectory.size(), shared, stats, true);
  progress.finish();
}

void send_replay(const Options& o, const std::vector<transport::CandumpRecord>& log,
                 const canproto::ProtocolConfig& protocol, FrameSender& sender,
                 transport::CanSocket& tx, Shared& shared, SenderStats& stats) {
  Progress progress(o.progress, log.size());
  const std::int64_t start_ns = monotonic_ns();
  const std::int64_t first_us = log.front().time_us;
  // Frames logged within this much of each other leave together (one sendmmsg), as the three
  // JOINTS frames of one sample must (the assembler's span limit is 1 ms).
  constexpr std::int64_t kGroupUs = 500;
  shared.sending.store(true, std::memory_order_release);
  // Silences longer than this in the log (a person typing cansend commands) are shortened.
  constexpr std::int64_t kMaxGapUs = 200'000;
  std::int64_t skipped_us = 0;
  for (std::size_t i = 0; i < log.size();) {
    const std::int64_t group_us = log[i].time_us;
    if (i > 0 && group_us - log[i - 1].time_us > kMaxGapUs)
      skipped_us += group_us - log[i - 1].time_us - kMaxGapUs;
    const std::int64_t wait_ns =
        start_ns + (group_us - first_us - skipped_us) * 1000 - monotonic_ns();
    if (wait_ns > 0) sleep_for_ns(wait_ns);
    tx.service(monotonic_ns());
    for (; i < log.size() && log[i].time_us - group_us <= kGroupUs; ++i) {
      // Only input frames are replayed: a recorded log also holds the firmware's answers.
      if (!canproto::is_input(canproto::classify(log[i].frame.id, protocol))) continue;
      ++stats.samples_attempted;
      sender.queue(log[i].frame, FrameSender::kBySequence, 0,
                   static_cast<double>(log[i].time_us - first_us) * 1e-6);
    }
    sender.flush();
    progress.update(i, shared, stats);
  }
  shared.sending.store(false, std::memory_order_release);
  stats.elapsed_ns = monotonic_ns() - start_ns;
  progress.update(log.size(), shared, stats, true);
  progress.finish();
}

// --- checking and reporting ---------------------------------------------------------------

const char* class_name(canproto::StabilityClass c) {
  switch (c) {
    case canproto::StabilityClass::kLess:
      return "less";
    case canproto::StabilityClass::kModerate:
      return "moderate";
    case canproto::StabilityClass::kHigh:
      return "high";
  }
  return "?";
}

const char* state_name(canproto::State s) {
  switch (s) {
    case canproto::State::kOk:
      return "ok";
    case canproto::State::kStaleInput:
      return "stale";
    case canproto::State::kSingular:
      return "singular";
    case canproto::State::kNoRuleFired:
      return "no-rule";
    case canproto::State::kFault:
      return "fault";
  }
  return "?";
}

// The outcome of one sample after the check.
struct Verdict {
  bool expected_answer = false;  // the pipeline publishes RESULT + INDICES for it
  bool answered = false;         // a RESULT came back
  bool result_ok = true, indices_ok = true, status_ok = true, extra_ok = true, advice_ok = true;
  cycle::Result expected{};
  node::ResultFrames expected_frames{};
  node::AdviceStatus expected_advice = node::AdviceStatus::kOff;  // kReady: ADVICE is due
  Frame expected_advice_frame{};
  [[nodiscard]] bool ok() const {
    return result_ok && indices_ok && status_ok && extra_ok && advice_ok;
  }
};

struct CheckTotals {
  std::uint64_t complete = 0, expected_answers = 0, answered = 0, lost = 0;
  std::uint64_t half_answered = 0;  // of the lost: a RESULT without its INDICES
  std::uint64_t result_mismatch = 0, indices_mismatch = 0, status_mismatch = 0;
  std::uint64_t unexpected = 0;  // answers to samples that must not be answered, or extra copies
  std::uint64_t bus_spread = 0;  // clean samples the bus mirror could not complete (timing)
  // ADVICE (only with advice.enabled in the config): frames due, received, wrong bytes, missing
  // from an answered sample, or sent for a sample not due (or not answerable).
  std::uint64_t advice_expected = 0, advice_received = 0, advice_mismatch = 0;
  std::uint64_t advice_missing = 0, advice_unexpected = 0;
  std::uint64_t mismatches = 0;  // samples with any of the above
  std::int64_t last_lost_record = -1;
  LatencyStats host_compute;
};

std::string describe_frame(const Frame& f) {
  char b[64];
  std::snprintf(b, sizeof b, "%03X#%02X%02X%02X%02X%02X%02X%02X%02X (dlc %u)", f.id, f.data[0],
                f.data[1], f.data[2], f.data[3], f.data[4], f.data[5], f.data[6], f.data[7], f.dlc);
  return b;
}

// The ADVICE each complete sample must carry: the node's advise_sample() after its
// answer_sample(), over the samples in the order the bus completed them (the firmware's order,
// which the schedule of every k-th published sample counts in).
void expect_advice(const ExpectedPipeline& pipeline, const Shared& shared, std::size_t records,
                   std::vector<Verdict>& verdicts) {
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < records; ++i)
    if (shared.received[i].complete) order.push_back(i);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return shared.received[a].completed_as < shared.received[b].completed_as;
  });
  auto ws = std::make_unique<cycle::Workspace>();
  node::AdviceWorkspace advice_ws;
  for (const std::size_t i : order) {
    const ReceivedAnswer& r = shared.received[i];
    cycle::Result result;
    node::ResultFrames frames;
    if (expected_answer(pipeline, *ws, r, result, frames) != cycle::CycleStatus::kPublished)
      continue;
    verdicts[i].expected_advice =
        node::advise_sample(pipeline.setup.advice, *ws, r.sample, pipeline.assembler.protocol,
                            advice_ws, verdicts[i].expected_advice_frame);
  }
}

// ADVICE against its expectation: byte for byte when due; a missing one counts only when the
// sample's RESULT and INDICES arrived (otherwise the answer is lost as a whole, and counted so).
template <typename Report>
void check_advice(std::size_t i, const ReceivedAnswer& r, Verdict& v, CheckTotals& totals,
                  const Report& report) {
  if (r.advice_copies > 0) ++totals.advice_received;
  if (v.expected_advice == node::AdviceStatus::kReady) {
    ++totals.advice_expected;
    if (r.advice_copies == 0) {
      if (r.result_copies > 0 && r.indices_copies > 0) {
        v.advice_ok = false;
        ++totals.advice_missing;
        report(i, "ADVICE", "expected " + describe_frame(v.expected_advice_frame) + ", got none");
      }
      return;
    }
    if (!(r.advice == v.expected_advice_frame) || r.advice_copies > 1) {
      v.advice_ok = false;
      ++totals.advice_mismatch;
      report(i, "ADVICE",
             "expected " + describe_frame(v.expected_advice_frame) + ", got " +
                 describe_frame(r.advice) + " (" + std::to_string(r.advice_copies) + " frames)");
    }
  } else if (r.advice_copies > 0) {
    v.advice_ok = false;
    ++totals.advice_unexpected;
    report(i, "ADVICE",
           std::string("sent although none is due (") + node::to_string(v.expected_advice) +
               "): " + describe_frame(r.advice));
  }
}

std::vector<Verdict> check_answers(const ExpectedPipeline& pipeline, const Shared& shared,
                                   std::size_t records, CheckTotals& totals) {
  std::vector<Verdict> verdicts(records);
  auto ws = std::make_unique<cycle::Workspace>();
  std::size_t reported = 0;
  const auto report = [&](std::size_t i, const char* what, const std::string& detail) {
    if (reported++ < 10) {
      std::fprintf(stderr, "stiffis-hostsim: MISMATCH sample %zu (seq %u): %s: %s\n", i,
                   shared.sent[i].sequence, what, detail.c_str());
    }
  };
  if (pipeline.setup.advice.enabled) expect_advice(pipeline, shared, records, verdicts);
  for (std::size_t i = 0; i < records; ++i) {
    const SentSample& s = shared.sent[i];
    const ReceivedAnswer& r = shared.received[i];
    Verdict& v = verdicts[i];
    v.answered = r.result_copies > 0;
    if (!r.complete && s.all_frames_sent && !s.breaks_sample) {
      // Sent whole and clean, yet not a sample on the bus: its frames were spread wider than
      // the assembler's span (a starved sender or kernel). Not the firmware's fault, but the
      // fault-count comparison is off by it: reported as bus_spread_samples.
      ++totals.bus_spread;
    }
    if (!r.complete) {
      if (r.result_copies > 0 || r.indices_copies > 0) {
        v.extra_ok = false;
        ++totals.unexpected;
        report(i, "answered although the sample was never complete on the bus",
               describe_frame(r.result));
      }
    } else {
      ++totals.complete;
      const std::int64_t t0 = monotonic_ns();
      const auto status = expected_answer(pipeline, *ws, r, v.expected, v.expected_frames);
      totals.host_compute.add(monotonic_ns() - t0);
      v.expected_answer = status == cycle::CycleStatus::kPublished;
      if (v.expected_answer) {
        ++totals.expected_answers;
        // A RESULT whose INDICES never came is an answer cut in half by the bus (the link went
        // down between the two frames of one send: the firmware counts the refused one), so it
        // is lost, not wrong; what did arrive must still be exact.
        const bool whole = v.answered && r.indices_copies > 0;
        if (!whole) {
          ++totals.lost;
          totals.last_lost_record = static_cast<std::int64_t>(i);
          if (v.answered) ++totals.half_answered;
        }
        if (v.answered) {
          if (whole) ++totals.answered;
          if (!(r.result == v.expected_frames.result)) {
            v.result_ok = false;
            ++totals.result_mismatch;
            report(i, "RESULT",
                   "expected " + describe_frame(v.expected_frames.result) + ", got " +
                       describe_frame(r.result));
          }
          if (r.indices_copies > 0 && !(r.indices == v.expected_frames.indices)) {
            v.indices_ok = false;
            ++totals.indices_mismatch;
            report(i, "INDICES",
                   "expected " + describe_frame(v.expected_frames.indices) + ", got " +
                       describe_frame(r.indices));
          }
          if (r.result_copies > 1 || r.indices_copies > 1) {
            v.extra_ok = false;
            ++totals.unexpected;
            report(i, "answered more than once",
                   std::to_string(r.result_copies) + " RESULT frames");
          }
        }
        if (r.have_status) {
          const canproto::StatusMessage want = node::status_for(v.expected, r.sample.sequence);
          if (r.status_inconsistent || r.status.state != want.state ||
              r.status.stability_class != want.stability_class) {
            v.status_ok = false;
            ++totals.status_mismatch;
            report(
                i, "STATUS",
                std::string("expected state ") + state_name(want.state) + " class " +
                    class_name(want.stability_class) + ", got state " + state_name(r.status.state) +
                    " class " + class_name(r.status.stability_class) +
                    (r.status_inconsistent ? " (and a different STATUS for the same sample)" : ""));
          }
        }
      } else if (r.result_copies > 0) {
        v.extra_ok = false;
        ++totals.unexpected;
        report(i, "answered although the pipeline publishes nothing for it",
               std::string(cycle::to_string(status)));
      }
    }
    check_advice(i, r, v, totals, report);
    if (!v.ok()) ++totals.mismatches;
  }
  if (reported > 10)
    std::fprintf(stderr, "stiffis-hostsim: ... %zu more mismatches\n", reported - 10);
  return verdicts;
}

double us(std::int64_t ns) {
  return static_cast<double>(ns) / 1000.0;
}

void print_table(const Trajectory& t, const Shared& shared, const std::vector<Verdict>& verdicts,
                 const ExpectedPipeline& pipeline) {
  const auto& protocol = pipeline.assembler.protocol;
  std::printf("\n%-12s %7s %15s %15s %10s %9s %10s %12s\n", "posture", "samples", "stiffness N/mm",
              "deformation mm", "stability", "class", "study k", "study dD mm");
  for (std::size_t seg = 0; seg < t.segment_names.size(); ++seg) {
    double k_sum = 0, d_sum = 0, s_sum = 0, k_min = 1e300, k_max = -1e300;
    std::size_t n = 0, samples = 0;
    std::array<std::size_t, 3> classes{};
    for (std::size_t i = 0; i < verdicts.size(); ++i) {
      if (t.segment[i] != seg) continue;
      ++samples;
      const ReceivedAnswer& r = shared.received[i];
      if (r.result_copies == 0) continue;
      canproto::ResultMessage m;
      if (canproto::decode(r.result, protocol, m) != canproto::DecodeStatus::kOk) continue;
      ++n;
      k_sum += m.working_stiffness_n_per_mm;
      d_sum += m.deformation_um / 1000.0;
      s_sum += m.stability;
      k_min = std::min(k_min, m.working_stiffness_n_per_mm);
      k_max = std::max(k_max, m.working_stiffness_n_per_mm);
      const auto c = r.have_status
                         ? r.status.stability_class
                         : node::to_wire(cycle::stability_class(*pipeline.rules, m.stability));
      ++classes[static_cast<std::size_t>(c)];
    }
    const std::string& name = t.segment_names[seg];
    if (n == 0) {
      std::printf("%-12s %7zu %15s %15s %10s %9s\n", name.c_str(), samples, "-", "-", "-", "-");
      continue;
    }
    const auto dominant = static_cast<canproto::StabilityClass>(
        std::max_element(classes.begin(), classes.end()) - classes.begin());
    char stiffness[40];
    if (k_max - k_min < 0.05) {
      std::snprintf(stiffness, sizeof stiffness, "%.1f", k_sum / static_cast<double>(n));
    } else {
      std::snprintf(stiffness, sizeof stiffness, "%.0f..%.0f", k_min, k_max);
    }
    std::string study_k = "", study_d = "";
    for (const auto& p : study_postures()) {
      if (name == p.name) {
        char b[32];
        std::snprintf(b, sizeof b, "%.0f", p.stiffness_n_per_mm);
        study_k = b;
        std::snprintf(b, sizeof b, "%.4f", p.deformation_mm);
        study_d = b;
      }
    }
    std::printf("%-12s %7zu %15s %15.4f %10.3f %9s %10s %12s\n", name.c_str(), samples, stiffness,
                d_sum / static_cast<double>(n), s_sum / static_cast<double>(n),
                class_name(dominant), study_k.c_str(), study_d.c_str());
  }
  std::printf(
      "(polish/sweep/random rows: stiffness min..max, deformation and stability means; "
      "class: most frequent)\n");
}

void write_csv(std::FILE* f, const Trajectory* t, const Shared& shared,
               const std::vector<Verdict>& verdicts, const canproto::ProtocolConfig& protocol) {
  std::fprintf(f,
               "index,time_s,segment,sequence,q1_deg,q2_deg,q3_deg,q4_deg,q5_deg,q6_deg,fx_n,fy_n,"
               "fz_n,damping,complete,expected_answer,answered,match,latency_us,state,class,"
               "expected_stiffness_n_per_mm,stiffness_n_per_mm,expected_deformation_um,"
               "deformation_um,expected_stability,stability,expected_normal_n_per_mm,"
               "normal_n_per_mm,expected_min_n_per_mm,min_n_per_mm,expected_condition,condition\n");
  for (std::size_t i = 0; i < verdicts.size(); ++i) {
    const SentSample& s = shared.sent[i];
    const ReceivedAnswer& r = shared.received[i];
    const Verdict& v = verdicts[i];
    canproto::ResultMessage got{};
    canproto::IndicesMessage got_indices{};
    canproto::ResultMessage want{};
    canproto::IndicesMessage want_indices{};
    const bool have = r.result_copies > 0 &&
                      canproto::decode(r.result, protocol, got) == canproto::DecodeStatus::kOk;
    const bool have_indices =
        r.indices_copies > 0 &&
        canproto::decode(r.indices, protocol, got_indices) == canproto::DecodeStatus::kOk;
    if (v.expected_answer) {
      (void)canproto::decode(v.expected_frames.result, protocol, want);
      (void)canproto::decode(v.expected_frames.indices, protocol, want_indices);
    }
    const std::string segment =
        t != nullptr ? t->segment_names[t->segment[i]] : std::string("replay");
    std::fprintf(f, "%zu,%.6f,%s,%u", i, s.time_s, segment.c_str(), s.sequence);
    for (const double q : r.sample.q_rad) std::fprintf(f, ",%.6f", q * kRadToDeg);
    std::fprintf(f, ",%.2f,%.2f,%.2f,%.5f,%d,%d,%d,%d,", r.force_n[0], r.force_n[1], r.force_n[2],
                 r.damping_ratio, r.complete, v.expected_answer, v.answered, v.ok());
    if (r.latency_ns >= 0) std::fprintf(f, "%.1f", us(r.latency_ns));
    std::fprintf(f, ",%s,%s", r.have_status ? state_name(r.status.state) : "",
                 r.have_status ? class_name(r.status.stability_class) : "");
    const auto pair = [&](bool a, double x, bool b, double y, const char* fmt) {
      std::fputc(',', f);
      if (a) std::fprintf(f, fmt, x);
      std::fputc(',', f);
      if (b) std::fprintf(f, fmt, y);
    };
    pair(v.expected_answer, want.working_stiffness_n_per_mm, have, got.working_stiffness_n_per_mm,
         "%.1f");
    pair(v.expected_answer, want.deformation_um, have, got.deformation_um, "%.1f");
    pair(v.expected_answer, want.stability, have, got.stability, "%.3f");
    pair(v.expected_answer, want_indices.normal_stiffness_n_per_mm, have_indices,
         got_indices.normal_stiffness_n_per_mm, "%.1f");
    pair(v.expected_answer, want_indices.min_translational_stiffness_n_per_mm, have_indices,
         got_indices.min_translational_stiffness_n_per_mm, "%.1f");
    pair(v.expected_answer, want_indices.condition_number, have_indices,
         got_indices.condition_number, "%.2f");
    std::fputc('\n', f);
  }
}

void write_plot(std::FILE* out, const Trajectory* t, const Shared& shared, std::size_t records,
                const canproto::ProtocolConfig& protocol) {
  std::vector<double> x;
  PlotSeries stability{"stability (RESULT)", "1", {}};
  PlotSeries stiffness{"working stiffness (RESULT)", "N/mm", {}};
  PlotSeries deformation{"deformation (RESULT)", "um", {}};
  std::vector<PlotMarker> markers;
  for (std::size_t i = 0; i < records; ++i) {
    x.push_back(shared.sent[i].time_s);
    canproto::ResultMessage m;
    const ReceivedAnswer& r = shared.received[i];
    if (r.result_copies > 0 &&
        canproto::decode(r.result, protocol, m) == canproto::DecodeStatus::kOk) {
      stability.y.push_back(m.stability);
      stiffness.y.push_back(m.working_stiffness_n_per_mm);
      deformation.y.push_back(m.deformation_um);
    } else {
      constexpr double kGap = std::numeric_limits<double>::quiet_NaN();  // the plot leaves a gap
      stability.y.push_back(kGap);
      stiffness.y.push_back(kGap);
      deformation.y.push_back(kGap);
    }
    if (t != nullptr && (i == 0 || t->segment[i] != t->segment[i - 1]))
      markers.push_back({shared.sent[i].time_s, t->segment_names[t->segment[i]]});
  }
  write_svg_plot(out, "stiffis-hostsim: firmware answers over time", x,
                 {stability, stiffness, deformation}, markers);
}

// What the firmware's counters must show after the faults injected (node::AssemblerCounters
// names), derived from the fault definitions alone (fault_plan.h), not from any assembler.
struct FaultExpectation {
  std::uint64_t incomplete_samples = 0, bad_crc = 0, wrong_dlc = 0, duplicates = 0,
                out_of_order = 0, foreign_frames = 0, sequence_gaps = 0, samples_missed = 0,
                stale_episodes = 0, unanswered = 0;
};

FaultExpectation expectation_of(const SenderStats& sent) {
  const auto c = [&](FaultKind k) {
    return static_cast<std::uint64_t>(sent.injected[static_cast<std::size_t>(k)]);
  };
  FaultExpectation e;
  e.incomplete_samples = c(FaultKind::kDrop) + c(FaultKind::kCorruptCrc) + c(FaultKind::kReorder) +
                         c(FaultKind::kTruncateDlc);
  e.bad_crc = c(FaultKind::kCorruptCrc) + sent.noise_bad_crc;
  e.wrong_dlc = c(FaultKind::kTruncateDlc) + sent.noise_wrong_dlc;
  e.duplicates = c(FaultKind::kDuplicate);
  e.out_of_order = c(FaultKind::kReorder);
  e.foreign_frames = c(FaultKind::kForeign);
  e.sequence_gaps = c(FaultKind::kGap);
  e.samples_missed = c(FaultKind::kGap);
  e.stale_episodes = c(FaultKind::kStall);
  e.unanswered = e.incomplete_samples + c(FaultKind::kGap);
  return e;
}

}  // namespace

int run_simulation(const Options& o, const ExpectedPipeline& pipeline) {
  const auto& protocol = pipeline.assembler.protocol;
  const std::string interface = o.interface.empty() ? pipeline.config.can_interface : o.interface;
  std::string error;

  // What to send.
  std::optional<Trajectory> trajectory;
  std::vector<transport::CandumpRecord> log;
  std::optional<FaultPlan> plan;
  std::size_t records = 0;
  if (!o.replay_path.empty()) {
    if (!read_candump_log(o.replay_path, log, error)) {
      std::fprintf(stderr, "stiffis-hostsim: %s\n", error.c_str());
      return kExitSetup;
    }
    records = log.size() / 3 + 1;
    plan = FaultPlan::make(FaultCounts{}, 0, error);
  } else {
    trajectory = build_trajectory(o, pipeline, error);
    if (!trajectory) {
      std::fprintf(stderr, "stiffis-hostsim: %s\n", error.c_str());
      return kExitSetup;
    }
    records = trajectory->size();
    plan = FaultPlan::make(o.faults, records, error);
    if (!plan) {
      std::fprintf(stderr, "stiffis-hostsim: %s\n", error.c_str());
      return kExitSetup;
    }
  }

  // Output files are checked and created (as hidden temporary files) before the bus is opened,
  // so a wrong path costs nothing; each is put in place whole at the end.
  CandumpWriter record;
  if (!o.record_path.empty() && !record.open(o.record_path, error)) {
    std::fprintf(stderr, "stiffis-hostsim: %s\n", error.c_str());
    return kExitSetup;
  }
  hostio::ReplacementFile csv_file;
  hostio::ReplacementFile plot_file;
  const std::array outputs{std::pair{&csv_file, &o.csv_out}, std::pair{&plot_file, &o.plot_out}};
  for (auto [file, path] : outputs) {
    if (!path->empty() && !file->open(*path, error)) {
      std::fprintf(stderr, "stiffis-hostsim: %s: cannot write: %s\n", path->c_str(), error.c_str());
      return kExitSetup;
    }
  }

  // Two sockets: one to send (receives nothing), one to listen (our own frames come back to it
  // through the kernel's loopback, with the same kernel clock as the answers).
  transport::SocketOptions tx_options;
  tx_options.receive_errors = false;
  tx_options.reopen_max_backoff_ns = 100'000'000;
  std::vector<std::uint16_t> rx_ids;
  if (o.record_path.empty()) {  // a record wants every frame on the bus
    for (std::uint16_t k = 0; k < canproto::kInputMessageCount; ++k)
      rx_ids.push_back(static_cast<std::uint16_t>(protocol.input_base_id + k));
    for (std::uint16_t k = 0; k < canproto::kOutputMessageCount; ++k)
      rx_ids.push_back(static_cast<std::uint16_t>(protocol.output_base_id + k));
  }
  BusListener rx;
  if (!rx.open(interface, rx_ids, error)) {
    std::fprintf(stderr, "stiffis-hostsim: %s\n", error.c_str());
    return kExitSetup;
  }
  transport::CanSocket tx;
  if (const auto status = tx.open(interface, tx_options); status != transport::OpenStatus::kOk) {
    std::fprintf(stderr, "stiffis-hostsim: cannot open CAN interface '%s': %s (%s)\n",
                 interface.c_str(), transport::to_string(status), std::strerror(tx.last_errno()));
    return kExitSetup;
  }
  Shared shared;
  shared.sent.resize(records);
  shared.received.resize(records);
  if (trajectory) {  // every record's counter is known before the start
    for (std::size_t i = 0; i < records; ++i)
      shared.sent[i].sequence = static_cast<std::uint8_t>(i & 0xFF);
  }
  ReceiverStats rx_stats;
  rx_stats.latency.reserve(records);
  rx_stats.compute.reserve(records * 2);
  node::SampleAssembler mirror;
  mirror.configure(pipeline.assembler);
  std::thread receiver(receive_loop, std::ref(rx), std::cref(pipeline), std::ref(shared),
                       std::ref(rx_stats), std::ref(mirror), record.is_open() ? &record : nullptr,
                       interface.c_str());

  // The firmware is alive when it publishes STATUS (every supervision period).
  const std::int64_t wait_until =
      monotonic_ns() + static_cast<std::int64_t>(o.start_wait_ms) * 1'000'000;
  while (shared.status_seen.load() == 0 && monotonic_ns() < wait_until) sleep_for_ns(1'000'000);
  if (shared.status_seen.load() == 0) {
    std::fprintf(stderr,
                 "stiffis-hostsim: warning: no STATUS from the firmware on %s within %u ms\n",
                 interface.c_str(), o.start_wait_ms);
  }

  SenderStats tx_stats;
  FrameSender sender(tx, shared, tx_stats);
  sender.set_protocol(protocol);
  if (trajectory) {
    send_trajectory(o, *trajectory, *plan, protocol, sender, tx, shared, tx_stats);
  } else {
    send_replay(o, log, protocol, sender, tx, shared, tx_stats);
    records = std::min<std::size_t>(records, sender.records_used());
  }
  tx_stats.transport = tx.counters();

  // Drain: until the receiver has seen all our frames back and every sample complete on the bus
  // has its RESULT, or --drain-ms is up (a slow host only makes this wait longer).
  const std::int64_t drain_until =
      monotonic_ns() + static_cast<std::int64_t>(o.drain_ms) * 1'000'000;
  while ((shared.frames_echoed.load() < shared.frames_sent.load() ||
          shared.results_seen.load() < shared.complete_on_bus.load()) &&
         monotonic_ns() < drain_until)
    sleep_for_ns(1'000'000);
  sleep_for_ns(static_cast<std::int64_t>(pipeline.config.supervision_period_us) * 2000);
  shared.stop.store(true);
  receiver.join();
  bool outputs_written = true;
  bool record_written = false;
  if (record.is_open()) {
    record_written = record.close(error);
    if (!record_written) std::fprintf(stderr, "stiffis-hostsim: %s\n", error.c_str());
    outputs_written = record_written;
  }

  CheckTotals totals;
  const auto verdicts = check_answers(pipeline, shared, records, totals);

  // The bus mirror saw exactly what the firmware saw: if the faults did not produce what their
  // definitions promise, the simulator (or the bus timing) is off and the comparison is void.
  const FaultExpectation expect = expectation_of(tx_stats);
  const auto& lc = mirror.counters();
  // 1: the mirror's counters are exactly what the faults imply; 2: not comparable (frames the
  // kernel refused, or clean samples spread beyond the assembler's span by scheduling); 0: the
  // fault injection itself is wrong.
  const bool mirror_matches =
      lc.incomplete_samples == expect.incomplete_samples && lc.bad_crc == expect.bad_crc &&
      lc.wrong_dlc == expect.wrong_dlc && lc.duplicates == expect.duplicates &&
      lc.out_of_order == expect.out_of_order && lc.foreign_frames == expect.foreign_frames &&
      lc.sequence_gaps == expect.sequence_gaps && lc.samples_missed == expect.samples_missed;
  // Input frames on the bus that we did not send: another node (cangen, a second robot) adds
  // frames of its own that the fault definitions know nothing about.
  const std::uint64_t echoed = shared.frames_echoed.load();
  const std::uint64_t ours = shared.frames_sent.load();
  const std::uint64_t other_senders_frames = echoed > ours ? echoed - ours : 0;
  const bool not_comparable =
      tx_stats.tx_failed > 0 || totals.bus_spread > 0 || other_senders_frames > 0;
  const int injection_consistent = !trajectory ? 2 : mirror_matches ? 1 : not_comparable ? 2 : 0;
  if (injection_consistent == 0) {
    std::fprintf(
        stderr,
        "stiffis-hostsim: error: fault injection inconsistent with its definition: the bus "
        "mirror counted incomplete=%u bad_crc=%u wrong_dlc=%u duplicates=%u "
        "out_of_order=%u foreign=%u gaps=%u\n",
        lc.incomplete_samples, lc.bad_crc, lc.wrong_dlc, lc.duplicates, lc.out_of_order,
        lc.foreign_frames, lc.sequence_gaps);
  }
  if (other_senders_frames > 0) {
    std::fprintf(stderr,
                 "stiffis-hostsim: note: %" PRIu64
                 " input frames on the bus came from other senders; the fault counts are "
                 "comparable with the bus mirror only, not with the fault definitions\n",
                 other_senders_frames);
  }
  if (totals.bus_spread > 0) {
    std::fprintf(stderr,
                 "stiffis-hostsim: warning: %" PRIu64
                 " clean samples did not arrive as samples "
                 "(frames spread wider than the assembler's span: a starved host); their frames "
                 "are counted as incomplete/out of order by both the firmware and the mirror\n",
                 totals.bus_spread);
  }

  if (o.table && trajectory) print_table(*trajectory, shared, verdicts, pipeline);
  const Trajectory* played = trajectory ? &*trajectory : nullptr;
  if (csv_file.stream() != nullptr)
    write_csv(csv_file.stream(), played, shared, verdicts, protocol);
  if (plot_file.stream() != nullptr)
    write_plot(plot_file.stream(), played, shared, records, protocol);
  for (auto [file, path] : outputs) {
    if (file->stream() != nullptr && !file->commit(error)) {
      std::fprintf(stderr, "stiffis-hostsim: %s: cannot write: %s\n", path->c_str(), error.c_str());
      outputs_written = false;
    }
  }

  // Stale episodes: one per injected stall (its last sample went out just before the stall),
  // spontaneous ones (the sender itself starved longer than the timeout), and the end of the
  // run (after the last sample completed), which is not counted here.
  struct StaleSummary {
    std::uint64_t in_stalls = 0, spontaneous = 0;
    std::int64_t detect_min_ns = 0, detect_max_ns = 0;
  } stale;
  // An injected stall owns the first episode whose last completed sample went out just before
  // the stall began (within 20 ms) and which started before the stall ended (+100 ms).
  std::vector<bool> owned(rx_stats.stale_starts.size(), false);
  for (const auto& [begin, end] : tx_stats.stall_windows) {
    for (std::size_t k = 0; k < rx_stats.stale_starts.size(); ++k) {
      const auto [start_ns, last_ns] = rx_stats.stale_starts[k];
      if (owned[k] || last_ns < begin - 20'000'000 || last_ns > begin + 1'000'000 ||
          start_ns < begin || start_ns > end + 100'000'000)
        continue;
      owned[k] = true;
      const std::int64_t delay = start_ns - last_ns;
      stale.detect_min_ns = stale.in_stalls == 0 ? delay : std::min(stale.detect_min_ns, delay);
      stale.detect_max_ns = stale.in_stalls == 0 ? delay : std::max(stale.detect_max_ns, delay);
      ++stale.in_stalls;
      break;
    }
  }
  for (std::size_t k = 0; k < rx_stats.stale_starts.size(); ++k) {
    const auto [start_ns, last_ns] = rx_stats.stale_starts[k];
    if (owned[k] || last_ns == 0 || last_ns >= rx_stats.last_complete_ns) continue;  // start/end
    ++stale.spontaneous;
  }

  const double seconds = static_cast<double>(tx_stats.elapsed_ns) * 1e-9;
  const auto& lat = rx_stats.latency;
  const auto& fw = rx_stats.compute;
  const auto& host = totals.host_compute;
  std::printf(
      "\nrun: %zu samples in %.2f s (%.0f Hz asked, %.0f Hz achieved) on %s; %" PRIu64
      " frames sent, %" PRIu64 " refused by the kernel\n",
      trajectory ? trajectory->size() : static_cast<std::size_t>(shared.complete_on_bus.load()),
      seconds, trajectory ? o.rate_hz : 0.0,
      seconds > 0 ? static_cast<double>(tx_stats.samples_attempted) / seconds : 0.0,
      interface.c_str(), tx_stats.frames_sent, tx_stats.tx_failed);
  std::printf("answers: %" PRIu64 " expected, %" PRIu64 " received, %" PRIu64
              " lost (%.3f %%), %" PRIu64 " mismatched (RESULT %" PRIu64 ", INDICES %" PRIu64
              ", STATUS %" PRIu64 ", unexpected %" PRIu64 ")\n",
              totals.expected_answers, totals.answered, totals.lost,
              totals.expected_answers ? 100.0 * static_cast<double>(totals.lost) /
                                            static_cast<double>(totals.expected_answers)
                                      : 0.0,
              totals.mismatches, totals.result_mismatch, totals.indices_mismatch,
              totals.status_mismatch, totals.unexpected);
  std::printf(
      "latency (last JOINTS frame on the bus -> RESULT on the bus): p50 %.1f us, p99 %.1f us, max "
      "%.1f us\n",
      us(lat.percentile_ns(50)), us(lat.percentile_ns(99)), us(lat.max_ns()));
  std::printf(
      "compute time (firmware, from STATUS): p50 %.2f us, p99 %.2f us, max %.2f us; "
      "host reference: p50 %.2f us, p99 %.2f us, max %.2f us\n",
      us(fw.percentile_ns(50)), us(fw.percentile_ns(99)), us(fw.max_ns()),
      us(host.percentile_ns(50)), us(host.percentile_ns(99)), us(host.max_ns()));
  std::printf(
      "STATUS: %" PRIu64 " frames, %" PRIu64
      " stale episodes while sending (stalls detected after %.1f..%.1f ms), "
      "flags: reloaded %" PRIu64 ", reload rejected %" PRIu64 ", overrun %" PRIu64 ", crc %" PRIu64
      ", gap %" PRIu64 ", clamped %" PRIu64 ", foreign %" PRIu64 ", link was down %" PRIu64 "\n",
      rx_stats.status_frames, stale.in_stalls + stale.spontaneous, us(stale.detect_min_ns) / 1000.0,
      us(stale.detect_max_ns) / 1000.0, rx_stats.flag_count[0], rx_stats.flag_count[1],
      rx_stats.flag_count[2], rx_stats.flag_count[3], rx_stats.flag_count[4],
      rx_stats.flag_count[5], rx_stats.flag_count[6], rx_stats.flag_count[7]);
  if (pipeline.setup.advice.enabled) {
    std::printf("advice: %" PRIu64 " expected, %" PRIu64 " received, %" PRIu64
                " mismatched, %" PRIu64 " missing, %" PRIu64 " unexpected\n",
                totals.advice_expected, totals.advice_received, totals.advice_mismatch,
                totals.advice_missing, totals.advice_unexpected);
  }
  if (record_written)
    std::printf("recorded %zu frames to %s\n", record.lines(), o.record_path.c_str());

  // The machine-readable line (tests parse it: key=value, space separated, one line).
  std::printf(
      "hostsim-summary samples=%zu complete=%" PRIu64 " expected_answers=%" PRIu64
      " answered=%" PRIu64 " lost=%" PRIu64 " half_answered=%" PRIu64 " last_lost_sample=%" PRId64
      " mismatches=%" PRIu64 " result_mismatch=%" PRIu64 " indices_mismatch=%" PRIu64
      " status_mismatch=%" PRIu64 " unexpected=%" PRIu64
      " rx_overflow_drops=%u echoes_missing=%" PRIu64 " unattributed_completions=%" PRIu64
      " stray_answers=%" PRIu64 " bad_answer_frames=%" PRIu64 " frames_sent=%" PRIu64
      " tx_failed=%" PRIu64
      " tx_queue_full=%u tx_while_down=%u tx_reopens=%u tx_link_down_events=%u"
      " tx_reopen_attempts=%u"
      " latency_p50_us=%.1f latency_p99_us=%.1f latency_max_us=%.1f fw_compute_p50_us=%.2f"
      " fw_compute_p99_us=%.2f fw_compute_max_us=%.2f status_frames=%" PRIu64
      " stale_episodes=%" PRIu64 " stale_in_stalls=%" PRIu64
      " stale_detect_min_us=%.0f stale_detect_max_us=%.0f flag_reloaded=%" PRIu64
      " flag_reload_rejected=%" PRIu64 " flag_crc=%" PRIu64 " flag_gap=%" PRIu64
      " flag_foreign=%" PRIu64 " flag_link_was_down=%" PRIu64
      " rate_hz=%.1f elapsed_s=%.3f"
      " advice_expected=%" PRIu64 " advice_received=%" PRIu64 " advice_mismatch=%" PRIu64
      " advice_missing=%" PRIu64 " advice_unexpected=%" PRIu64,
      trajectory ? trajectory->size() : static_cast<std::size_t>(shared.complete_on_bus.load()),
      totals.complete, totals.expected_answers, totals.answered, totals.lost, totals.half_answered,
      totals.last_lost_record, totals.mismatches, totals.result_mismatch, totals.indices_mismatch,
      totals.status_mismatch, totals.unexpected, rx_stats.rx_overflow_drops,
      rx_stats.echoes_missing, rx_stats.unattributed_completions, rx_stats.stray_answers,
      rx_stats.bad_answer_frames, tx_stats.frames_sent, tx_stats.tx_failed,
      tx_stats.transport.tx_queue_full, tx_stats.transport.tx_while_down,
      tx_stats.transport.reopens, tx_stats.transport.link_down_events,
      tx_stats.transport.reopen_attempts, us(lat.percentile_ns(50)), us(lat.percentile_ns(99)),
      us(lat.max_ns()), us(fw.percentile_ns(50)), us(fw.percentile_ns(99)), us(fw.max_ns()),
      rx_stats.status_frames, stale.spontaneous + stale.in_stalls, stale.in_stalls,
      us(stale.detect_min_ns), us(stale.detect_max_ns), rx_stats.flag_count[0],
      rx_stats.flag_count[1], rx_stats.flag_count[3], rx_stats.flag_count[4],
      rx_stats.flag_count[6], rx_stats.flag_count[7], trajectory ? o.rate_hz : 0.0, seconds,
      totals.advice_expected, totals.advice_received, totals.advice_mismatch, totals.advice_missing,
      totals.advice_unexpected);
  for (std::size_t k = 0; k < kFaultKindCount; ++k)
    std::printf(" injected_%s=%u", fault_name(static_cast<FaultKind>(k)), tx_stats.injected[k]);
  std::printf(" noise_wrong_dlc=%u noise_bad_crc=%u noise_foreign_id=%u", tx_stats.noise_wrong_dlc,
              tx_stats.noise_bad_crc, tx_stats.noise_foreign_id);
  std::printf(" expect_incomplete_samples=%" PRIu64 " expect_bad_crc=%" PRIu64
              " expect_wrong_dlc=%" PRIu64 " expect_duplicates=%" PRIu64
              " expect_out_of_order=%" PRIu64 " expect_foreign_frames=%" PRIu64
              " expect_sequence_gaps=%" PRIu64 " expect_samples_missed=%" PRIu64
              " expect_stale_episodes=%" PRIu64 " expect_unanswered=%" PRIu64
              " injection_consistent=%d bus_spread_samples=%" PRIu64
              " bus_incomplete_samples=%u bus_bad_crc=%u bus_wrong_dlc=%u bus_duplicates=%u"
              " bus_out_of_order=%u bus_foreign_frames=%u bus_sequence_gaps=%u"
              " bus_samples_missed=%u bus_resyncs=%u bus_reserved_nonzero=%u bus_out_of_range=%u"
              " bus_samples_complete=%u other_senders_frames=%" PRIu64 "\n",
              expect.incomplete_samples, expect.bad_crc, expect.wrong_dlc, expect.duplicates,
              expect.out_of_order, expect.foreign_frames, expect.sequence_gaps,
              expect.samples_missed, expect.stale_episodes, expect.unanswered, injection_consistent,
              totals.bus_spread, lc.incomplete_samples, lc.bad_crc, lc.wrong_dlc, lc.duplicates,
              lc.out_of_order, lc.foreign_frames, lc.sequence_gaps, lc.samples_missed, lc.resyncs,
              lc.reserved_nonzero, lc.out_of_range, lc.samples_complete, other_senders_frames);
  std::fflush(stdout);

  const bool mismatch = totals.mismatches > 0 || injection_consistent == 0;
  if (shared.frame_log_overflow.load()) {
    std::fprintf(stderr,
                 "stiffis-hostsim: FAILED: the receiver fell more than %zu frames behind the "
                 "sender: which sample a frame on the bus was is unknown, so the check is void\n",
                 Shared::kFrameLogSize);
    return kExitFailed;
  }
  if (rx_stats.rx_overflow_drops > 0) {
    std::fprintf(
        stderr,
        "stiffis-hostsim: FAILED: the simulator's own socket dropped %u frames: its mirror "
        "of the firmware's view is incomplete, so the check is void\n",
        rx_stats.rx_overflow_drops);
    return kExitFailed;
  }
  const bool loss = totals.lost > o.max_loss;
  if (mismatch)
    std::fprintf(stderr, "stiffis-hostsim: FAILED: %" PRIu64 " mismatched samples\n",
                 totals.mismatches);
  if (loss)
    std::fprintf(stderr,
                 "stiffis-hostsim: FAILED: %" PRIu64 " answers lost (allowed %" PRIu64 ")\n",
                 totals.lost, o.max_loss);
  if (totals.expected_answers == 0) {
    std::fprintf(stderr, "stiffis-hostsim: FAILED: no sample was answerable (nothing checked)\n");
    return kExitFailed;
  }
  if ((mismatch && !o.allow_mismatch) || loss) return kExitFailed;
  if (!outputs_written) {
    std::fprintf(stderr, "stiffis-hostsim: FAILED: an output file could not be written\n");
    return kExitFailed;
  }
  return kExitOk;
}

}  // namespace stiffis::hostsim
