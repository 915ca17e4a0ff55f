#pragma once
// Fakes of the node's interfaces for tests: a clock the test steps, a frame sink that records
// (and can refuse) frames, a log that records lines, a fixed rule source. Their storage is
// fixed at construction, so a test can count heap allocations around them. They are the
// interfaces' contracts in the smallest form; the real drivers are firmware/'s.

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string_view>
#include <vector>

#include <stiffis/canproto/messages.h>
#include <stiffis/node/clock.h>
#include <stiffis/node/frame_sink.h>
#include <stiffis/node/log.h>
#include <stiffis/node/rule_source.h>

namespace stiffis::node::fake {

// Each read returns the current time, then advances it by `step_ns`: the cycle's two reads
// around a sample are `step_ns` apart.
class FakeClock final : public Clock {
 public:
  std::int64_t now_ns() override {
    const std::int64_t t = t_ns;
    t_ns += step_ns;
    ++reads;
    return t;
  }
  std::int64_t t_ns = 1'000'000'000;
  std::int64_t step_ns = 0;
  int reads = 0;
};

// Queues up to `capacity` frames (reserved up front, so sending allocates nothing); while
// refusing, queues none.
class RecordingSink final : public FrameSink {
 public:
  explicit RecordingSink(std::size_t capacity) { frames_.reserve(capacity); }
  std::size_t send(std::span<const canproto::Frame> frames) override {
    std::size_t queued = 0;
    for (const canproto::Frame& frame : frames) {
      if (refuse_ || frames_.size() == frames_.capacity()) break;
      frames_.push_back(frame);
      ++queued;
    }
    return queued;
  }
  std::vector<canproto::Frame>& frames() { return frames_; }
  void refuse(bool on) { refuse_ = on; }

 private:
  std::vector<canproto::Frame> frames_;
  bool refuse_ = false;
};

// Keeps the first kLines lines (cut at kLineLength - 1 characters) in fixed storage.
class RecordingLog final : public Log {
 public:
  static constexpr std::size_t kLines = 16;
  static constexpr std::size_t kLineLength = 128;
  void write(const char* text) override {
    if (count_ < kLines) {
      std::strncpy(lines_[count_].data(), text, kLineLength - 1);
      lines_[count_][kLineLength - 1] = '\0';
    }
    ++count_;
  }
  [[nodiscard]] std::size_t count() const { return count_; }
  [[nodiscard]] std::string_view line(std::size_t i) const { return lines_[i].data(); }

 private:
  std::array<std::array<char, kLineLength>, kLines> lines_{};
  std::size_t count_ = 0;
};

// The three JOINTS frames of posture `q` (rad) with counter `seq`; `encode_flags` gets the
// encoders' canproto::EncodeFlag bits ORed (0: every angle fit its field unchanged).
inline std::array<canproto::Frame, 3> encode_joints(const std::array<double, 6>& q,
                                                    std::uint8_t seq,
                                                    const canproto::ProtocolConfig& protocol,
                                                    std::uint8_t& encode_flags) {
  std::array<canproto::Frame, 3> frames{};
  encode_flags = 0;
  for (std::uint8_t pair = 0; pair < 3; ++pair) {
    canproto::JointsMessage m;
    m.pair = static_cast<canproto::JointPair>(pair);
    using Angle = decltype(m.q_rad)::value_type;  // the core's scalar: float or double
    m.q_rad = {static_cast<Angle>(q[2u * pair]), static_cast<Angle>(q[2u * pair + 1u])};
    m.sequence = seq;
    encode_flags |= canproto::encode(m, protocol, frames[pair]);
  }
  return frames;
}

// The same rules for every wake-up (a target without hot reload).
class FixedRules final : public RuleSource {
 public:
  explicit FixedRules(cycle::PreparedRules& rules) : rules_(rules) {}
  cycle::PreparedRules* adopt(bool& changed) override {
    changed = false;
    return &rules_;
  }

 private:
  cycle::PreparedRules& rules_;
};

}  // namespace stiffis::node::fake
