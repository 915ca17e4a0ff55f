// libFuzzer target: arbitrary frames through the message decoders and the SampleAssembler.
//
// Input: a sequence of 13-byte records {control, id_lo, id_hi, dlc, data[8], time_step}.
// control bit 0: force the ID into the input range (base + data-independent 0..4) so the
// interesting paths are hit often; bit 1: seal the frame (valid CRC over its own bytes);
// bit 2: DLC 8. Times only move forward (time_step * 37 us), as with kernel timestamps.
//
// Invariants checked (abort on violation):
//  * every push's status is reflected by exactly one counter increment of the right kind;
//  * an answered (kSampleReady) sample always has three frames of one counter within the span:
//    for each JOINTS part, the last frame with the sample's counter that the assembler stored
//    (kPartStored, kSampleReady, or kForeign: the probe's first frame) carries its values, was
//    received no earlier than the sample's first frame, and first to last frame is at most
//    max_sample_span_ns; a sample of counter c is never answered twice in a row without a
//    sample of another counter or a resync between (a duplicate of the last answered sample
//    is not answered again);
//  * any frame a decoder accepts re-encodes to the identical frame (codec is a bijection on
//    valid frames), and decoded values lie within the representable/limited range.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <stiffis/canproto/crc8.h>
#include <stiffis/canproto/messages.h>
#include <stiffis/node/sample_assembler.h>

namespace cp = stiffis::canproto;
namespace node = stiffis::node;

namespace {

// Names the violated invariant by its line before aborting, so a crash report says which.
void check(bool ok, int line = __builtin_LINE()) {
  if (ok) return;
  std::fprintf(stderr, "fuzz_can_assembler: invariant at line %d violated\n", line);
  std::abort();
}

struct Accepted {
  bool valid = false;
  std::uint8_t sequence = 0;
  double q0 = 0.0;
  double q1 = 0.0;
  std::int64_t time_ns = 0;
};

template <typename Message>
void check_reencodes(const cp::Frame& f, const cp::ProtocolConfig& c) {
  Message m;
  if (cp::decode(f, c, m) != cp::DecodeStatus::kOk) return;
  cp::Frame again;
  check(cp::encode(m, c, again) == 0);
  check(again == f);
}

std::uint32_t total_decode_failures(const node::AssemblerCounters& c) {
  return c.unknown_id + c.wrong_dlc + c.bad_crc + c.reserved_nonzero + c.out_of_range;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  node::AssemblerConfig config;
  config.max_sample_span_ns = 1'000'000;
  config.resync_after_ns = 50'000'000;
  node::SampleAssembler assembler;
  assembler.configure(config);
  const cp::ProtocolConfig& pc = config.protocol;

  // Last stored frame per (counter, part): the probe and the open sample have two counters.
  static Accepted stored[256][3];
  for (auto& by_counter : stored)
    for (auto& a : by_counter) a = {};
  bool answered_any = false;
  std::uint8_t last_answered = 0;
  std::int64_t now_ns = 0;
  constexpr std::size_t kRecord = 13;
  for (std::size_t at = 0; at + kRecord <= size; at += kRecord) {
    const std::uint8_t* r = data + at;
    cp::Frame f;
    f.id = static_cast<std::uint16_t>(r[1] | (r[2] << 8));
    if ((r[0] & 1u) != 0) f.id = static_cast<std::uint16_t>(pc.input_base_id + r[1] % 5);
    f.dlc = (r[0] & 4u) != 0 ? 8 : r[3];
    std::memcpy(f.data.data(), r + 4, 8);
    if ((r[0] & 2u) != 0) cp::seal(f, f.data[6]);
    now_ns += static_cast<std::int64_t>(r[12]) * 37'000;

    check_reencodes<cp::JointsMessage>(f, pc);
    check_reencodes<cp::LoadMessage>(f, pc);
    check_reencodes<cp::ProcessMessage>(f, pc);
    check_reencodes<cp::ResultMessage>(f, pc);
    check_reencodes<cp::StatusMessage>(f, pc);
    check_reencodes<cp::IndicesMessage>(f, pc);

    const node::AssemblerCounters before = assembler.counters();
    node::JointSample sample;
    sample.sequence = 0xEE;
    const node::PushResult result = assembler.push(f, now_ns, sample);
    const node::AssemblerCounters& after = assembler.counters();

    check(total_decode_failures(after) - total_decode_failures(before) ==
          (result.status == node::AssembleStatus::kRejected ? 1u : 0u));
    check((result.status == node::AssembleStatus::kRejected) ==
          (result.decode != cp::DecodeStatus::kOk));
    check(after.samples_complete - before.samples_complete ==
          (result.status == node::AssembleStatus::kSampleReady ? 1u : 0u));
    check(after.duplicates - before.duplicates ==
          (result.status == node::AssembleStatus::kDuplicate ? 1u : 0u));
    check(after.out_of_order - before.out_of_order ==
          (result.status == node::AssembleStatus::kOutOfOrder ? 1u : 0u));
    check(after.foreign_frames - before.foreign_frames ==
          (result.status == node::AssembleStatus::kForeign ? 1u : 0u));
    const bool used = result.status == node::AssembleStatus::kSampleReady ||
                      result.status == node::AssembleStatus::kPartStored ||
                      result.status == node::AssembleStatus::kLoadLatched ||
                      result.status == node::AssembleStatus::kProcessLatched;
    check(after.frames_accepted - before.frames_accepted == (used ? 1u : 0u));
    check(((result.events & node::kEventGap) != 0) ==
          (after.sequence_gaps != before.sequence_gaps));
    check(((result.events & node::kEventIncomplete) != 0) ==
          (after.incomplete_samples != before.incomplete_samples));

    if ((result.events & node::kEventResync) != 0) answered_any = false;
    if (result.status == node::AssembleStatus::kPartStored ||
        result.status == node::AssembleStatus::kSampleReady ||
        result.status == node::AssembleStatus::kForeign) {
      cp::JointsMessage m;
      check(cp::decode(f, pc, m) == cp::DecodeStatus::kOk);
      Accepted& a = stored[m.sequence][static_cast<int>(m.pair)];
      a = {true, m.sequence, m.q_rad[0], m.q_rad[1], now_ns};
    }
    if (result.status == node::AssembleStatus::kSampleReady) {
      check(sample.last_frame_ns == now_ns);
      check(sample.last_frame_ns - sample.first_frame_ns <= config.max_sample_span_ns);
      check(!answered_any || sample.sequence != last_answered);
      answered_any = true;
      last_answered = sample.sequence;
      for (int p = 0; p < 3; ++p) {
        const Accepted& a = stored[sample.sequence][p];
        check(a.valid && a.sequence == sample.sequence);
        check(a.q0 == sample.q_rad[static_cast<std::size_t>(2 * p)]);
        check(a.q1 == sample.q_rad[static_cast<std::size_t>(2 * p + 1)]);
        check(a.time_ns >= sample.first_frame_ns && a.time_ns <= sample.last_frame_ns);
      }
      for (const double q : sample.q_rad) check(q <= 6.283186 + 1e-9 && q >= -6.283186 - 1e-9);
    } else {
      check(sample.sequence == 0xEE);  // untouched
    }
    check(assembler.damping_ratio() >= 0.0 && assembler.damping_ratio() <= 0.65535 + 1e-12);
    for (const double force : assembler.force_n())
      check(force >= -327.68 - 1e-9 && force <= 327.67 + 1e-9);
  }
  return 0;
}
