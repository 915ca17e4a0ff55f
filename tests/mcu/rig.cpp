#include "rig.h"

namespace stiffis::mcu_test {

std::size_t CycleSink::send(std::span<const canproto::Frame> frames) {
  std::size_t queued = 0;
  while (queued < frames.size() && count_ < kCapacity) frames_[count_++] = frames[queued++];
  return queued;
}

namespace {
node::ReceiveSetup receive_setup(const cycle::Model& model) {
  node::ReceiveSetup setup;
  setup.model = &model;
  return setup;
}
}  // namespace

NodeRig::NodeRig(const cycle::Model& model, cycle::PreparedRules& rules, node::Clock& board_clock)
    : clock(board_clock),
      source(rules),
      receive(receive_setup(model), source, shared, clock),
      supervisor(node::SupervisorSetup{}, shared, log) {
  shared.last_sample_ns.store(clock.now_ns());
}

void NodeRig::run_cycle(std::span<const canproto::Frame> frames) {
  sink.clear();
  receive.begin_wakeup();
  for (const canproto::Frame& frame : frames) receive.on_frame(frame, clock.now_ns(), sink);
  const std::int64_t now_ns = clock.now_ns();
  (void)supervisor.tick(now_ns, now_ns, sink);
}

std::array<canproto::Frame, 3> joints_frames(const std::array<double, 6>& q_rad,
                                             std::uint8_t sequence) {
  std::uint8_t encode_flags = 0;  // not judged here: the codec scenario observes the flags
  return node::fake::encode_joints(q_rad, sequence, canproto::ProtocolConfig{}, encode_flags);
}

}  // namespace stiffis::mcu_test
