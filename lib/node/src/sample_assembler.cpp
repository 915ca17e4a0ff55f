#include <stiffis/node/sample_assembler.h>

namespace stiffis::node {

using canproto::decode;
using canproto::DecodeStatus;
using canproto::Frame;
using canproto::JointsMessage;
using canproto::LoadMessage;
using canproto::MessageKind;
using canproto::ProcessMessage;

namespace {

constexpr std::uint8_t kAllParts = 0x7;

void count_decode_failure(DecodeStatus status, AssemblerCounters& c) {
  switch (status) {
    case DecodeStatus::kOk:
      break;
    case DecodeStatus::kUnknownId:
      ++c.unknown_id;
      break;
    case DecodeStatus::kWrongDlc:
      ++c.wrong_dlc;
      break;
    case DecodeStatus::kBadCrc:
      ++c.bad_crc;
      break;
    case DecodeStatus::kReservedNonzero:
      ++c.reserved_nonzero;
      break;
    case DecodeStatus::kOutOfRange:
      ++c.out_of_range;
      break;
  }
}

PushResult rejected(DecodeStatus status) {
  PushResult r;
  r.status = AssembleStatus::kRejected;
  r.decode = status;
  return r;
}

}  // namespace

SampleAssembler::SampleAssembler() {
  configure(AssemblerConfig{});
}

void SampleAssembler::configure(const AssemblerConfig& config) {
  config_ = config;
  reset();
}

void SampleAssembler::reset() {
  open_ = {};
  probe_ = {};
  force_n_ = config_.default_force_n;
  damping_ratio_ = config_.default_damping_ratio;
  last_joint_frame_ns_ = 0;
  reference_ = 0;
  newest_started_ = 0;
  tracking_ = false;
  referenced_ = false;
  load_is_default_ = true;
  process_is_default_ = true;
}

PushResult SampleAssembler::push(const Frame& frame, std::int64_t rx_time_ns, JointSample& sample) {
  switch (canproto::classify(frame.id, config_.protocol)) {
    case MessageKind::kJoints12:
    case MessageKind::kJoints34:
    case MessageKind::kJoints56: {
      JointsMessage m;
      const DecodeStatus s = decode(frame, config_.protocol, m);
      if (s != DecodeStatus::kOk) {
        count_decode_failure(s, counters_);
        return rejected(s);
      }
      return push_joints(m, rx_time_ns, sample);
    }
    case MessageKind::kLoad: {
      LoadMessage m;
      const DecodeStatus s = decode(frame, config_.protocol, m);
      if (s != DecodeStatus::kOk) {
        count_decode_failure(s, counters_);
        return rejected(s);
      }
      force_n_ = m.force_n;
      load_is_default_ = false;
      ++counters_.frames_accepted;
      ++counters_.load_latched;
      PushResult r;
      r.status = AssembleStatus::kLoadLatched;
      return r;
    }
    case MessageKind::kProcess: {
      ProcessMessage m;
      const DecodeStatus s = decode(frame, config_.protocol, m);
      if (s != DecodeStatus::kOk) {
        count_decode_failure(s, counters_);
        return rejected(s);
      }
      damping_ratio_ = m.damping_ratio;
      process_is_default_ = false;
      ++counters_.frames_accepted;
      ++counters_.process_latched;
      PushResult r;
      r.status = AssembleStatus::kProcessLatched;
      return r;
    }
    case MessageKind::kResult:
    case MessageKind::kStatus:
    case MessageKind::kIndices:
    case MessageKind::kAdvice:
    case MessageKind::kUnknown:
      break;
  }
  ++counters_.unknown_id;
  return rejected(DecodeStatus::kUnknownId);
}

void SampleAssembler::drop_open(PushResult& r) {
  if (!open_.open) return;
  open_.open = false;
  ++counters_.incomplete_samples;
  r.events |= kEventIncomplete;
}

PushResult SampleAssembler::store(Slot& slot, const JointsMessage& m, std::int64_t rx_time_ns,
                                  JointSample& sample, PushResult r) {
  const auto base = static_cast<std::size_t>(2u * static_cast<unsigned>(m.pair));
  slot.q_rad[base] = m.q_rad[0];
  slot.q_rad[base + 1] = m.q_rad[1];
  slot.parts = static_cast<std::uint8_t>(slot.parts | (1u << static_cast<unsigned>(m.pair)));
  if (r.status == AssembleStatus::kForeign) return r;  // counted as foreign, not as accepted
  ++counters_.frames_accepted;
  if (slot.parts != kAllParts) {
    r.status = AssembleStatus::kPartStored;
    return r;
  }
  // A complete, consistent sample: the only evidence that moves the reference.
  if (&slot == &probe_) {
    drop_open(r);
    ++counters_.resyncs;
    r.events |= kEventResync;
  }
  slot.open = false;
  open_.open = false;
  reference_ = slot.sequence;
  newest_started_ = slot.sequence;
  referenced_ = true;
  ++counters_.samples_complete;
  sample.q_rad = slot.q_rad;
  sample.sequence = slot.sequence;
  sample.first_frame_ns = slot.first_ns;
  sample.last_frame_ns = rx_time_ns;
  r.status = AssembleStatus::kSampleReady;
  return r;
}

PushResult SampleAssembler::push_joints(const JointsMessage& m, std::int64_t rx_time_ns,
                                        JointSample& sample) {
  PushResult r;
  r.decode = DecodeStatus::kOk;
  const std::uint8_t s = m.sequence;

  if (tracking_ && rx_time_ns - last_joint_frame_ns_ > config_.resync_after_ns) {
    // Silence: the counter may have wrapped any number of times, so judge nothing.
    drop_open(r);
    probe_.open = false;
    tracking_ = false;
  } else {
    // Too old to belong with this frame even if the counter matches (it may have wrapped).
    if (open_.open && rx_time_ns - open_.first_ns > config_.max_sample_span_ns) drop_open(r);
    if (probe_.open && rx_time_ns - probe_.first_ns > config_.max_sample_span_ns) {
      probe_.open = false;
    }
  }
  last_joint_frame_ns_ = rx_time_ns;

  const auto open_slot = [&](Slot& slot) {
    slot = {};
    slot.open = true;
    slot.sequence = s;
    slot.first_ns = rx_time_ns;
  };
  const auto part_bit = static_cast<std::uint8_t>(1u << static_cast<unsigned>(m.pair));
  const auto duplicate = [&] {
    ++counters_.duplicates;  // a copy of a frame already used: the first copy wins
    r.status = AssembleStatus::kDuplicate;
    return r;
  };
  const auto late = [&] {
    ++counters_.out_of_order;
    r.status = AssembleStatus::kOutOfOrder;
    return r;
  };

  if (!tracking_) {
    ++counters_.resyncs;
    r.events |= kEventResync;
    tracking_ = true;
    referenced_ = false;
    newest_started_ = s;
    open_slot(open_);
    return store(open_, m, rx_time_ns, sample, r);
  }
  if (open_.open && s == open_.sequence) {
    if ((open_.parts & part_bit) != 0) return duplicate();
    return store(open_, m, rx_time_ns, sample, r);
  }
  if (probe_.open && s == probe_.sequence) {
    if ((probe_.parts & part_bit) != 0) return duplicate();
    return store(probe_, m, rx_time_ns, sample, r);
  }
  if (referenced_ && s == reference_) return duplicate();

  const std::uint8_t anchor = referenced_ ? reference_ : newest_started_;
  const auto ahead = static_cast<std::uint8_t>(s - anchor);
  const auto behind = static_cast<std::uint8_t>(anchor - s);
  const std::uint8_t window = config_.max_counter_delta;
  if (ahead <= window && (ahead > 0 || !referenced_)) {
    if (open_.open) {
      // An older frame never displaces a newer open sample; a newer one ends it (the stream
      // moved on, or a near foreign frame overlapped it: either way only P is lost).
      if (static_cast<std::uint8_t>(s - open_.sequence) >= 128) return late();
      drop_open(r);
    }
    const auto d = static_cast<std::uint8_t>(s - newest_started_);
    if (d > 0 && d < 128) {
      if (d > 1) {
        ++counters_.sequence_gaps;
        counters_.samples_missed += static_cast<std::uint32_t>(d - 1u);
        r.events |= kEventGap;
      }
      newest_started_ = s;
    }
    open_slot(open_);
    return store(open_, m, rx_time_ns, sample, r);
  }
  if (behind <= window) return late();

  // Far from the stream: another sender's frame until a complete sample proves otherwise.
  ++counters_.foreign_frames;
  r.status = AssembleStatus::kForeign;
  open_slot(probe_);
  return store(probe_, m, rx_time_ns, sample, r);
}

const char* to_string(AssembleStatus status) {
  switch (status) {
    case AssembleStatus::kSampleReady:
      return "sample ready";
    case AssembleStatus::kPartStored:
      return "part stored";
    case AssembleStatus::kLoadLatched:
      return "load latched";
    case AssembleStatus::kProcessLatched:
      return "process latched";
    case AssembleStatus::kDuplicate:
      return "duplicate";
    case AssembleStatus::kOutOfOrder:
      return "out of order";
    case AssembleStatus::kRejected:
      return "rejected";
    case AssembleStatus::kForeign:
      return "foreign";
  }
  return "?";
}

}  // namespace stiffis::node
