#pragma once
// The firmware's two real-time threads and what they share, apart from the process around them
// (firmware.cpp: config, signals, reload, summary), so that a test can run exactly these threads
// on a real CAN interface and count what they allocate.
//
//   ThreadContext ctx;                                      // start-up (may allocate)
//   if (!set_up_threads(config, setup, model, rules, ctx)) ...exit 1 (the error is on stderr)...
//   std::thread rx([&] { receive_thread(ctx); });
//   std::thread sup([&] { supervision_thread(ctx); });
//   ...main thread: ctx.rules for reloads, ctx.*_log to drain, ctx.*_stats for copies...
//   request_stop(ctx); rx.join(); sup.join();
//
// Threads:
//   stiffis-rx   SCHED_FIFO: poll(CAN socket, stop eventfd) -> per frame ReceiveCycle::on_frame;
//                answers (RESULT, INDICES) go out in the same wake-up on the same socket.
//   stiffis-sup  SCHED_FIFO: clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME) on the period grid
//                -> Supervisor::tick -> STATUS on its own send-only socket (CanSocket has one
//                owner thread; two sockets keep the threads independent).
// After their prologue (scheduling, prefaulted stack, one log line) neither thread allocates.

#include <cstdint>
#include <memory>

#include <stiffis/cycle/pipeline.h>
#include <stiffis/cycle/rule_set.h>
#include <stiffis/node/receive_cycle.h>
#include <stiffis/node/shared_state.h>
#include <stiffis/node/supervisor.h>
#include <stiffis/transport/can_socket.h>
#include "loop/config.h"
#include "loop/firmware_stats.h"
#include "loop/linux_clock.h"
#include "loop/log_ring.h"
#include "loop/rule_exchange.h"
#include "loop/setup.h"
#include "loop/stats_handoff.h"

namespace stiffis::firmware {

/// The program name that starts every line the firmware writes.
inline constexpr const char* kFirmwareProgram = "stiffis-firmware";

/// Everything the threads share; created at start-up, destroyed after they joined.
struct ThreadContext {
  ThreadContext() = default;
  ~ThreadContext();
  ThreadContext(const ThreadContext&) = delete;
  ThreadContext& operator=(const ThreadContext&) = delete;

  const FirmwareConfig* config = nullptr;
  node::SharedState shared;
  MonotonicClock clock;            // the node's clock
  transport::CanSocket rx_socket;  // owned by the receive thread once it runs
  transport::CanSocket tx_socket;  // owned by the supervision thread once it runs
  std::unique_ptr<RuleExchange> rules;
  std::unique_ptr<node::ReceiveCycle> receive;
  std::unique_ptr<node::Supervisor> supervisor;
  LogRing receive_log;
  LogRing supervision_log;
  RingLog supervision_node_log{supervision_log, kFirmwareProgram};  // the supervisor's lines
  StatsHandoff<ReceiveStats> receive_stats;          // copies for the main thread, on request
  StatsHandoff<SupervisionStats> supervision_stats;  // (SIGUSR1, stats_interval_s)
  int stop_fd = -1;
  std::int64_t period_ns = 0;
};

/// The start-up between loading the rules and starting the threads: both sockets on
/// `config.can_interface` (the receive one filtered to the input IDs, with error frames), the
/// stop eventfd, the rule exchange holding `initial_rules`, the receive cycle and the
/// supervisor. `config`, `setup` and `model` must outlive `ctx`. False, with the reason
/// written to stderr, when a socket or the eventfd cannot be opened.
[[nodiscard]] bool set_up_threads(const FirmwareConfig& config, const CycleSetup& setup,
                                  const cycle::Model& model, const cycle::RuleSet& initial_rules,
                                  ThreadContext& ctx);

/// Body of the receive thread; returns once request_stop() was called.
void receive_thread(ThreadContext& ctx);
/// Body of the supervision thread; returns once request_stop() was called.
void supervision_thread(ThreadContext& ctx);
/// Ask both threads to leave their loops (the receive thread's poll wakes on the eventfd; the
/// supervision thread leaves at its next period).
void request_stop(ThreadContext& ctx);

}  // namespace stiffis::firmware
