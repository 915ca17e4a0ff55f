#include "loop/realtime_threads.h"

#include <poll.h>
#include <sys/eventfd.h>
#include <time.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <span>
#include <string>

#include <stiffis/canproto/protocol.h>
#include "loop/kernel_time.h"
#include "loop/realtime.h"

namespace stiffis::firmware {
namespace {

constexpr const char* kProgram = kFirmwareProgram;
// Frames handled per wake-up before the thread looks at its stop flag again (keeps every pass
// of the loop bounded even under a flood).
constexpr int kMaxFramesPerWakeup = 64;
// Stack touched by each real-time thread before its loop (the cycle uses a few KiB).
constexpr std::size_t kPrefaultStackBytes = 256 * 1024;

/// Queues frames on a CanSocket; a refused frame is counted by the socket itself.
class SocketSink final : public node::FrameSink {
 public:
  explicit SocketSink(transport::CanSocket& socket) : socket_(socket) {}
  std::size_t send(std::span<const canproto::Frame> frames) override {
    return socket_.send_batch(frames).queued;
  }

 private:
  transport::CanSocket& socket_;
};

void report_realtime(const RealtimeReport& report, LogRing& log, const char* thread) {
  for (const std::string& warning : report.warnings) {
    log.push("%s: warning: %s", kProgram, warning.c_str());
  }
  log.push("%s: %s thread: %s%s", kProgram, thread,
           report.fifo ? "SCHED_FIFO" : "normal scheduling", report.pinned ? ", pinned" : "");
}

bool open_sockets(const FirmwareConfig& config, const canproto::ProtocolConfig& protocol,
                  ThreadContext& ctx) {
  transport::SocketOptions rx_options;
  for (std::uint16_t i = 0; i < canproto::kInputMessageCount; ++i) {
    rx_options.filter_ids[i] = static_cast<std::uint16_t>(protocol.input_base_id + i);
  }
  rx_options.filter_count = canproto::kInputMessageCount;
  rx_options.receive_errors = true;
  rx_options.receive_buffer_bytes = static_cast<int>(config.can_receive_buffer_bytes);
  transport::OpenStatus status = ctx.rx_socket.open(config.can_interface, rx_options);
  if (status == transport::OpenStatus::kOk) {
    transport::SocketOptions tx_options;  // send-only: no data frames, no error frames
    tx_options.filter_count = 0;
    tx_options.receive_errors = false;
    status = ctx.tx_socket.open(config.can_interface, tx_options);
  }
  if (status != transport::OpenStatus::kOk) {
    std::fprintf(stderr, "%s: error: cannot open CAN interface '%s' (%s): %s%s\n",
                 config.where("can_interface").c_str(), config.can_interface.c_str(),
                 transport::to_string(status),
                 std::strerror(ctx.rx_socket.last_errno() != 0 ? ctx.rx_socket.last_errno()
                                                               : ctx.tx_socket.last_errno()),
                 status == transport::OpenStatus::kNoCanSupport
                     ? " (this kernel has no SocketCAN; use hostsim/vcan-sandbox)"
                     : "");
    return false;
  }
  // Only under an emulator (qemu-user): a Linux kernel with CAN_RAW knows every option.
  const std::uint8_t missing = ctx.rx_socket.missing_options();
  if ((missing & transport::kMissingKernelFilter) != 0) {
    std::fprintf(stderr,
                 "%s: warning: CAN_RAW_FILTER not supported here (an emulator?): input frames "
                 "are filtered by ID in the firmware instead\n",
                 kProgram);
  }
  if ((missing & transport::kMissingErrorFrames) != 0) {
    std::fprintf(stderr,
                 "%s: warning: CAN_RAW_ERR_FILTER not supported here: no error frames, "
                 "err_* counters stay 0\n",
                 kProgram);
  }
  if ((missing & transport::kMissingOverflowCounts) != 0) {
    std::fprintf(stderr,
                 "%s: warning: SO_RXQ_OVFL not supported here: frames the kernel drops are "
                 "not counted (rx_overflow_drops stays 0)\n",
                 kProgram);
  }
  // The kernel reports twice the payload it grants (its bookkeeping share); without
  // CAP_NET_ADMIN the request is capped at net.core.rmem_max.
  const auto asked = static_cast<long long>(config.can_receive_buffer_bytes);
  if (asked > 0 && ctx.rx_socket.receive_buffer_bytes() < asked) {
    std::fprintf(stderr,
                 "%s: warning: CAN receive buffer is %d bytes, not the %lld asked (raise "
                 "net.core.rmem_max or grant CAP_NET_ADMIN)\n",
                 config.where("can_receive_buffer_bytes").c_str(),
                 ctx.rx_socket.receive_buffer_bytes(), asked);
  }
  return true;
}

}  // namespace

void receive_thread(ThreadContext& ctx) {
  RealtimeReport rt;
  configure_current_thread("stiffis-rx", ctx.config->priority, ctx.config->cpu, rt);
  prefault_stack(kPrefaultStackBytes);
  report_realtime(rt, ctx.receive_log, "receive");

  transport::CanSocket& socket = ctx.rx_socket;
  node::ReceiveCycle& cycle = *ctx.receive;
  SocketSink sink(socket);
  std::array<transport::RxFrame, transport::kMaxBatchFrames> batch;
  transport::LinkState last_state = socket.state();
  bool backlog = false;  // the previous pass stopped at kMaxFramesPerWakeup
  KernelTimeMapper kernel_time;
  kernel_time.calibrate();
  while (!ctx.shared.stop.load(std::memory_order_relaxed)) {
    const bool up = socket.state() == transport::LinkState::kUp;
    pollfd fds[2] = {{up ? socket.fd() : -1, POLLIN, 0}, {ctx.stop_fd, POLLIN, 0}};
    // Down: wake often enough for the reopen backoff; up: the timeout only bounds how late a
    // hot-reloaded rule set is adopted when no traffic arrives.
    const int timeout_ms = backlog ? 0 : (up ? 100 : 10);
    const int ready = poll(fds, 2, timeout_ms);
    const std::int64_t wake_ns = monotonic_ns();
    kernel_time.recheck(wake_ns);
    cycle.begin_wakeup();

    // One recvmmsg per kMaxBatchFrames frames: a backlog (a preempted thread, a burst) costs
    // fewer syscalls per frame the longer it is.
    bool first = !backlog;
    int handled = 0;
    bool drained = false;
    while (!drained && handled < kMaxFramesPerWakeup) {
      const transport::ReceiveBatch got = socket.receive_batch(batch);
      drained = got.drained || got.status != transport::IoStatus::kOk;
      handled += static_cast<int>(got.consumed);
      for (std::size_t k = 0; k < got.frames; ++k) {
        const transport::RxFrame& rx = batch[k];
        const std::int64_t rx_ns =
            rx.kernel_time_ns != 0 ? kernel_time.to_monotonic(rx.kernel_time_ns) : wake_ns;
        if (first) {
          cycle.record_wake_latency(wake_ns - rx_ns);
          first = false;
        }
        cycle.on_frame(rx.frame, rx_ns, sink);
      }
    }
    backlog = !drained;
    socket.service(wake_ns, ready >= 0 ? fds[0].revents : transport::kReventsUnknown);
    if (socket.state() != last_state) {
      // Back up after an outage: say so in STATUS (a fault of the link, not merely stale input).
      if (last_state == transport::LinkState::kDown) ctx.shared.raise(canproto::kFlagLinkWasDown);
      last_state = socket.state();
      ctx.receive_log.push("%s: %s: link %s", kProgram, socket.interface_name(),
                           transport::to_string(last_state));
    }
    ctx.receive_stats.serve([&](ReceiveStats& s) { capture(cycle, socket.counters(), s); });
  }
}

void supervision_thread(ThreadContext& ctx) {
  RealtimeReport rt;
  configure_current_thread("stiffis-sup", ctx.config->priority, ctx.config->cpu, rt);
  prefault_stack(kPrefaultStackBytes);
  report_realtime(rt, ctx.supervision_log, "supervision");

  node::Supervisor& supervisor = *ctx.supervisor;
  SocketSink sink(ctx.tx_socket);
  std::int64_t deadline_ns = monotonic_ns() + ctx.period_ns;
  while (!ctx.shared.stop.load(std::memory_order_relaxed)) {
    const timespec wake = to_timespec(deadline_ns);
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &wake, nullptr) == EINTR) {
    }
    if (ctx.shared.stop.load(std::memory_order_relaxed)) break;
    const std::int64_t now_ns = monotonic_ns();
    (void)supervisor.tick(deadline_ns, now_ns, sink);
    ctx.tx_socket.service(now_ns);
    ctx.supervision_stats.serve(
        [&](SupervisionStats& s) { capture(supervisor, ctx.tx_socket.counters(), s); });
    deadline_ns = supervisor.next_deadline(deadline_ns, monotonic_ns());
  }
}

bool set_up_threads(const FirmwareConfig& config, const CycleSetup& setup,
                    const cycle::Model& model, const cycle::RuleSet& initial_rules,
                    ThreadContext& ctx) {
  ctx.config = &config;
  ctx.period_ns = static_cast<std::int64_t>(config.supervision_period_us) * 1000;
  if (!open_sockets(config, setup.assembler.protocol, ctx)) return false;
  ctx.stop_fd = eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
  if (ctx.stop_fd < 0) {
    std::fprintf(stderr, "%s: error: eventfd: %s\n", kProgram, std::strerror(errno));
    return false;
  }
  ctx.rules = std::make_unique<RuleExchange>(initial_rules);

  node::ReceiveSetup receive_setup;
  receive_setup.model = &model;
  receive_setup.assembler = setup.assembler;
  receive_setup.deadline_ns = static_cast<std::int64_t>(config.deadline_us) * 1000;
  receive_setup.advice = setup.advice;
  ctx.receive =
      std::make_unique<node::ReceiveCycle>(receive_setup, *ctx.rules, ctx.shared, ctx.clock);
  node::SupervisorSetup supervisor_setup;
  supervisor_setup.protocol = setup.assembler.protocol;
  supervisor_setup.period_ns = ctx.period_ns;
  supervisor_setup.stale_timeout_ns = static_cast<std::int64_t>(config.stale_timeout_us) * 1000;
  ctx.supervisor =
      std::make_unique<node::Supervisor>(supervisor_setup, ctx.shared, ctx.supervision_node_log);
  // The stale timeout counts from start-up until the first sample.
  ctx.shared.last_sample_ns.store(monotonic_ns());
  return true;
}

void request_stop(ThreadContext& ctx) {
  ctx.shared.stop.store(true);
  const std::uint64_t one = 1;
  if (write(ctx.stop_fd, &one, sizeof one) < 0) {
    std::fprintf(stderr, "%s: warning: eventfd write: %s\n", kProgram, std::strerror(errno));
  }
}

ThreadContext::~ThreadContext() {
  if (stop_fd >= 0) close(stop_fd);
}

}  // namespace stiffis::firmware
