#pragma once
// Everything the MCU scenarios work in: the pipeline model, the shipped rules prepared for the
// cycle (whose engine workspace the direct engine checks use too, before the node runs), a
// kernel workspace for the direct checks, an assembler, and the node
// (receive cycle + supervision) driven without an OS through small fakes. Large (several fuzzy
// workspaces): the image keeps one Rig in .bss, the host a static one.
//
// Memory: fixed size, no heap (the node is built in place, std::optional). Re-entrancy: one
// thread uses a Rig.

#include <array>
#include <cstddef>
#include <optional>
#include <span>

#include <stiffis/canproto/frame.h>
#include <stiffis/cycle/pipeline.h>
#include <stiffis/fuzzy/engine.h>
#include <stiffis/node/frame_sink.h>
#include <stiffis/node/log.h>
#include <stiffis/node/receive_cycle.h>
#include <stiffis/node/sample_assembler.h>
#include <stiffis/node/supervisor.h>
#include <stiffis/stiffness/kernel.h>
#include "../node/fakes.h"

namespace stiffis::mcu_test {

/// A sink with room for one cycle's frames (RESULT, INDICES, STATUS) and no heap.
class CycleSink final : public node::FrameSink {
 public:
  static constexpr std::size_t kCapacity = 3;  ///< frames one node cycle sends
  std::size_t send(std::span<const canproto::Frame> frames) override;
  /// Forget the frames of the previous cycle.
  void clear() { count_ = 0; }
  /// The frames queued since clear().
  [[nodiscard]] std::span<const canproto::Frame> frames() const { return {frames_.data(), count_}; }

 private:
  std::array<canproto::Frame, kCapacity> frames_{};
  std::size_t count_ = 0;
};

/// A log that keeps no text, only the number of lines (the supervision's are not checked).
class CountingLog final : public node::Log {
 public:
  void write(const char*) override { ++lines_; }
  [[nodiscard]] std::uint32_t lines() const { return lines_; }  ///< lines written

 private:
  std::uint32_t lines_ = 0;
};

/// The node as a board runs it: one receive cycle, one supervision, their shared state, the
/// fixed shipped rules, a log and the board's clock.
struct NodeRig {
  /// `model` and `rules` must outlive the rig; the first rule set is adopted here.
  NodeRig(const cycle::Model& model, cycle::PreparedRules& rules, node::Clock& clock);
  node::Clock& clock;             ///< the board's clock (the rig's times are on it)
  node::SharedState shared;       ///< receive cycle <-> supervision
  node::fake::FixedRules source;  ///< the shipped rules, no reload
  CountingLog log;                ///< the supervision's lines, counted
  node::ReceiveCycle receive;     ///< decode, assemble, kernel, engine, encode
  node::Supervisor supervisor;    ///< STATUS
  CycleSink sink;                 ///< what one cycle sent

  /// One whole cycle: `frames` (a sample's JOINTS frames) in, RESULT + INDICES + STATUS out
  /// into `sink` (cleared first).
  void run_cycle(std::span<const canproto::Frame> frames);
};

struct Rig {
  cycle::Model model;               ///< UR5e preset, default load and damping
  cycle::PreparedRules rules;       ///< the shipped FCL, bound as the firmware binds it
  stiffness::Workspace kernel;      ///< for the direct kernel checks
  stiffness::Output kernel_output;  ///< the last kernel output
  node::SampleAssembler assembler;  ///< for the assembler's sequences
  std::optional<NodeRig> node;      ///< built once the rules are loaded
};

/// The three JOINTS frames of `q_rad` with counter `sequence` (default protocol).
[[nodiscard]] std::array<canproto::Frame, 3> joints_frames(const std::array<double, 6>& q_rad,
                                                           std::uint8_t sequence);

}  // namespace stiffis::mcu_test
