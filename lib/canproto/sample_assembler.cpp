#include "canproto/sample_assembler.h"

namespace stiffis::canproto {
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
  pending_q_rad_ = {};
  force_n_ = config_.default_force_n;
  damping_ratio_ = config_.default_damping_ratio;
  pending_first_ns_ = 0;
  last_joint_frame_ns_ = 0;
  pending_sequence_ = 0;
  pending_parts_ = 0;
  tracking_ = false;
  pending_complete_ = false;
  pending_dropped_ = false;
  load_is_default_ = true;
  process_is_default_ = true;
}

PushResult SampleAssembler::push(const Frame& frame, std::int64_t rx_time_ns, JointSample& sample) {
  switch (classify(frame.id, config_.protocol)) {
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
    case MessageKind::kUnknown:
      break;
  }
  ++counters_.unknown_id;
  return rejected(DecodeStatus::kUnknownId);
}

PushResult SampleAssembler::push_joints(const JointsMessage& m, std::int64_t rx_time_ns,
                                        JointSample& sample) {
  PushResult r;
  r.decode = DecodeStatus::kOk;
  const bool in_progress = tracking_ && !pending_complete_ && !pending_dropped_;

  // Silence: the counter may have wrapped any number of times, so judge nothing.
  if (tracking_ && rx_time_ns - last_joint_frame_ns_ > config_.resync_after_ns) {
    if (in_progress) {
      ++counters_.incomplete_samples;
      r.events |= kEventIncomplete;
    }
    tracking_ = false;
  } else if (in_progress && rx_time_ns - pending_first_ns_ > config_.max_sample_span_ns) {
    // Too old to belong with this frame even if the counter matches (it may have wrapped).
    ++counters_.incomplete_samples;
    r.events |= kEventIncomplete;
    pending_parts_ = 0;
    pending_dropped_ = true;  // L stays the reference for the sequence rules
  }
  last_joint_frame_ns_ = rx_time_ns;

  const auto part_bit = static_cast<std::uint8_t>(1u << static_cast<unsigned>(m.pair));
  bool start_new = false;
  if (!tracking_) {
    ++counters_.resyncs;
    r.events |= kEventResync;
    tracking_ = true;
    start_new = true;
  } else {
    const auto d = static_cast<std::uint8_t>(m.sequence - pending_sequence_);
    if (d == 0) {
      if (pending_dropped_) {
        // Belongs to a sample already dropped for its span: late, never completes anything.
        ++counters_.out_of_order;
        r.status = AssembleStatus::kOutOfOrder;
        return r;
      }
      if (pending_complete_ || (pending_parts_ & part_bit) != 0) {
        ++counters_.duplicates;  // a copy of a frame already used: the first copy wins
        r.status = AssembleStatus::kDuplicate;
        return r;
      }
    } else if (d < 128) {
      if (!pending_complete_ && !pending_dropped_) {
        ++counters_.incomplete_samples;
        r.events |= kEventIncomplete;
      }
      if (d > 1) {
        ++counters_.sequence_gaps;
        counters_.samples_missed += static_cast<std::uint32_t>(d - 1u);
        r.events |= kEventGap;
      }
      start_new = true;
    } else {
      ++counters_.out_of_order;
      r.status = AssembleStatus::kOutOfOrder;
      return r;
    }
  }

  if (start_new) {
    pending_sequence_ = m.sequence;
    pending_parts_ = 0;
    pending_complete_ = false;
    pending_dropped_ = false;
    pending_first_ns_ = rx_time_ns;
  }
  const auto base = static_cast<std::size_t>(2u * static_cast<unsigned>(m.pair));
  pending_q_rad_[base] = m.q_rad[0];
  pending_q_rad_[base + 1] = m.q_rad[1];
  pending_parts_ = static_cast<std::uint8_t>(pending_parts_ | part_bit);
  ++counters_.frames_accepted;

  if (pending_parts_ != kAllParts) {
    r.status = AssembleStatus::kPartStored;
    return r;
  }
  pending_complete_ = true;
  ++counters_.samples_complete;
  sample.q_rad = pending_q_rad_;
  sample.sequence = pending_sequence_;
  sample.first_frame_ns = pending_first_ns_;
  sample.last_frame_ns = rx_time_ns;
  r.status = AssembleStatus::kSampleReady;
  return r;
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
  }
  return "?";
}

}  // namespace stiffis::canproto
