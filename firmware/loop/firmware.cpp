#include "loop/firmware.h"

#include <poll.h>
#include <sys/eventfd.h>
#include <time.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <span>
#include <string>
#include <thread>

#include "canproto/protocol.h"
#include "hostio/replace_file.h"
#include "loop/config.h"
#include "loop/firmware_stats.h"
#include "loop/log_ring.h"
#include "loop/realtime.h"
#include "loop/receive_cycle.h"
#include "loop/rule_exchange.h"
#include "loop/rule_loader.h"
#include "loop/setup.h"
#include "loop/shared_state.h"
#include "loop/signals.h"
#include "loop/stats_handoff.h"
#include "loop/summary.h"
#include "loop/supervisor.h"
#include "transport/can_socket.h"

namespace stiffis::firmware {
namespace {

constexpr const char* kProgram = "stiffis-firmware";
// Frames handled per wake-up before the thread looks at its stop flag again (keeps every pass
// of the loop bounded even under a flood).
constexpr int kMaxFramesPerWakeup = 64;
// Stack touched by each real-time thread before its loop (the cycle uses a few KiB).
constexpr std::size_t kPrefaultStackBytes = 256 * 1024;
// How often the main thread drains the threads' log rings when no signal arrives.
constexpr int kMainPollMs = 50;

/// Queues frames on a CanSocket; a refused frame is counted by the socket itself.
class SocketSink final : public FrameSink {
 public:
  explicit SocketSink(transport::CanSocket& socket) : socket_(socket) {}
  std::size_t send(std::span<const canproto::Frame> frames) override {
    return socket_.send_batch(frames).queued;
  }

 private:
  transport::CanSocket& socket_;
};

/// Everything the threads share; created at start-up, destroyed after they joined.
struct Context {
  const FirmwareConfig* config = nullptr;
  SharedState shared;
  transport::CanSocket rx_socket;  // owned by the receive thread once it runs
  transport::CanSocket tx_socket;  // owned by the supervision thread once it runs
  std::unique_ptr<RuleExchange> rules;
  std::unique_ptr<ReceiveCycle> receive;
  std::unique_ptr<Supervisor> supervisor;
  LogRing receive_log;
  LogRing supervision_log;
  StatsHandoff<ReceiveStats> receive_stats;          // copies for the main thread, on request
  StatsHandoff<SupervisionStats> supervision_stats;  // (SIGUSR1, stats_interval_s)
  int stop_fd = -1;
  std::int64_t period_ns = 0;
};

timespec to_timespec(std::int64_t ns) {
  timespec t{};
  t.tv_sec = static_cast<time_t>(ns / 1'000'000'000);
  t.tv_nsec = static_cast<long>(ns % 1'000'000'000);
  return t;
}

void report_realtime(const RealtimeReport& report, LogRing& log, const char* thread) {
  for (const std::string& warning : report.warnings) {
    log.push("%s: warning: %s", kProgram, warning.c_str());
  }
  log.push("%s: %s thread: %s%s", kProgram, thread,
           report.fifo ? "SCHED_FIFO" : "normal scheduling", report.pinned ? ", pinned" : "");
}

void receive_thread(Context& ctx) {
  RealtimeReport rt;
  configure_current_thread("stiffis-rx", ctx.config->priority, ctx.config->cpu, rt);
  prefault_stack(kPrefaultStackBytes);
  report_realtime(rt, ctx.receive_log, "receive");

  transport::CanSocket& socket = ctx.rx_socket;
  ReceiveCycle& cycle = *ctx.receive;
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

void supervision_thread(Context& ctx) {
  RealtimeReport rt;
  configure_current_thread("stiffis-sup", ctx.config->priority, ctx.config->cpu, rt);
  prefault_stack(kPrefaultStackBytes);
  report_realtime(rt, ctx.supervision_log, "supervision");

  Supervisor& supervisor = *ctx.supervisor;
  SocketSink sink(ctx.tx_socket);
  bool was_stale = true;
  bool seen_fresh = false;
  std::uint64_t missed_reported = 0;
  std::int64_t missed_logged_ns = 0;
  std::int64_t deadline_ns = monotonic_ns() + ctx.period_ns;
  while (!ctx.shared.stop.load(std::memory_order_relaxed)) {
    const timespec wake = to_timespec(deadline_ns);
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &wake, nullptr) == EINTR) {
    }
    if (ctx.shared.stop.load(std::memory_order_relaxed)) break;
    const std::int64_t now_ns = monotonic_ns();
    const canproto::StatusMessage status = supervisor.tick(deadline_ns, now_ns, sink);
    ctx.tx_socket.service(now_ns);
    ctx.supervision_stats.serve(
        [&](SupervisionStats& s) { capture(supervisor, ctx.tx_socket.counters(), s); });

    const bool stale = status.state == canproto::State::kStaleInput;
    if (stale != was_stale && (seen_fresh || !stale)) {
      ctx.supervision_log.push("%s: input %s", kProgram,
                               stale ? "stale: no complete joint sample within the timeout"
                                     : "fresh: joint samples arriving");
      seen_fresh = true;
    }
    was_stale = stale;
    deadline_ns = supervisor.next_deadline(deadline_ns, monotonic_ns());
    // At most one line per second: a board that cannot keep the period would flood the log.
    const std::uint64_t missed = supervisor.counters().missed_periods;
    if (missed != missed_reported && now_ns - missed_logged_ns >= 1'000'000'000) {
      missed_logged_ns = now_ns;
      ctx.supervision_log.push("%s: warning: supervision missed %llu period(s) (total %llu)",
                               kProgram, static_cast<unsigned long long>(missed - missed_reported),
                               static_cast<unsigned long long>(missed));
      missed_reported = missed;
    }
  }
}

void drain_logs(Context& ctx) {
  ctx.receive_log.drain(stderr);
  ctx.supervision_log.drain(stderr);
}

/// The main thread's counts that go into every report.
struct MainCounts {
  std::int64_t start_ns = 0;           ///< CLOCK_MONOTONIC at start
  std::uint64_t reloads_accepted = 0;  ///< SIGHUP reloads published
  std::uint64_t reloads_rejected = 0;  ///< SIGHUP reloads refused
};

SummaryInputs report_of(const Context& ctx, const MainCounts& main, std::string reason,
                        const ReceiveStats& receive, const SupervisionStats& supervision) {
  SummaryInputs in;
  in.reason = std::move(reason);
  in.run_seconds = static_cast<double>(monotonic_ns() - main.start_ns) * 1e-9;
  in.receive = &receive;
  in.supervision = &supervision;
  in.reloads_accepted = main.reloads_accepted;
  in.reloads_rejected = main.reloads_rejected;
  in.log_lines_dropped = ctx.receive_log.dropped() + ctx.supervision_log.dropped();
  return in;
}

/// Statistics while running: SIGUSR1 asks for the whole summary, stats_interval_s for a line.
/// Both real-time threads are asked for a copy of their statistics; each makes it at its next
/// wake-up (within 100 ms: the receive thread's poll timeout), and the main thread prints once
/// both copies are there, never waiting for them.
class LiveStats {
 public:
  LiveStats(Context& ctx, std::int64_t interval_ns, std::int64_t start_ns)
      : ctx_(ctx), interval_ns_(interval_ns), next_line_ns_(start_ns + interval_ns) {}

  void ask_summary() { summary_asked_ = true; }

  /// Once per pass of the main loop; prints what was asked for when the copies are ready.
  void poll(std::int64_t now_ns, const MainCounts& main) {
    if (interval_ns_ > 0 && now_ns >= next_line_ns_) {
      line_asked_ = true;
      while (next_line_ns_ <= now_ns) next_line_ns_ += interval_ns_;  // skip, never burst
    }
    if (!summary_asked_ && !line_asked_) return;
    if (!requested_) {
      // Both are idle here: a copy is always released in the same pass it is printed.
      ctx_.receive_stats.request();
      ctx_.supervision_stats.request();
      requested_ = true;
    }
    const ReceiveStats* receive = ctx_.receive_stats.ready();
    const SupervisionStats* supervision = ctx_.supervision_stats.ready();
    if (receive == nullptr || supervision == nullptr) return;
    const SummaryInputs in = report_of(ctx_, main, "running (SIGUSR1)", *receive, *supervision);
    if (summary_asked_) write_summary(in, stderr);
    if (line_asked_) write_stats_line(in, stderr);
    ctx_.receive_stats.release();
    ctx_.supervision_stats.release();
    requested_ = summary_asked_ = line_asked_ = false;
  }

 private:
  Context& ctx_;
  std::int64_t interval_ns_;
  std::int64_t next_line_ns_;
  bool requested_ = false;
  bool summary_asked_ = false;
  bool line_asked_ = false;
};

bool open_sockets(const FirmwareConfig& config, const canproto::ProtocolConfig& protocol,
                  Context& ctx) {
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

int run_firmware(const FirmwareOptions& options) {
  const ConfigResult loaded = load_config(options.config_path);
  if (!loaded.config) {
    std::fprintf(stderr, "%s\n", loaded.error.c_str());
    return 1;
  }
  const FirmwareConfig& config = *loaded.config;

  CycleSetup setup;
  std::string error;
  if (!build_cycle_setup(config, setup, error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  const auto model = std::make_unique<cycle::Model>();
  if (cycle::prepare(setup.settings, *model) != cycle::SetupError::kNone) {
    std::fprintf(stderr, "%s: error: the pipeline refused its settings\n",
                 config.source_file.c_str());
    return 1;
  }
  const RuleBindings bindings = rule_bindings(config, setup);
  auto initial_rules = std::make_unique<cycle::RuleSet>();
  if (!load_rule_set(config.rule_file, bindings, *initial_rules, error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  if (options.check_only) {
    const unsigned inputs = initial_rules->system.input_count;
    const unsigned rules = initial_rules->system.rule_count;
    std::fprintf(stdout, "%s: ok: %s, rules %s (%u input%s, %u rule%s), interface %s\n",
                 options.config_path.c_str(), setup.robot_description.c_str(),
                 config.rule_file.c_str(), inputs, inputs == 1 ? "" : "s", rules,
                 rules == 1 ? "" : "s", config.can_interface.c_str());
    return 0;  // main() checks that the line reached stdout
  }

  // Signals first: every thread created below inherits the blocked mask.
  ControlSignals signals;
  if (!signals.open()) {
    std::fprintf(stderr, "%s: error: cannot set up signal handling: %s\n", kProgram,
                 std::strerror(errno));
    return 1;
  }
  RealtimeReport memory;
  lock_process_memory(memory);
  for (const std::string& warning : memory.warnings) {
    std::fprintf(stderr, "%s: warning: %s\n", kProgram, warning.c_str());
  }

  const auto ctx = std::make_unique<Context>();
  ctx->config = &config;
  ctx->period_ns = static_cast<std::int64_t>(config.supervision_period_us) * 1000;
  if (!open_sockets(config, setup.assembler.protocol, *ctx)) return 1;
  ctx->stop_fd = eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
  if (ctx->stop_fd < 0) {
    std::fprintf(stderr, "%s: error: eventfd: %s\n", kProgram, std::strerror(errno));
    return 1;
  }
  ctx->rules = std::make_unique<RuleExchange>(*initial_rules);
  // Kept as the reloader's staging area: a SIGHUP loads here, never into the exchange.
  const std::unique_ptr<cycle::RuleSet> staging = std::move(initial_rules);

  ReceiveSetup receive_setup;
  receive_setup.model = model.get();
  receive_setup.assembler = setup.assembler;
  receive_setup.deadline_ns = static_cast<std::int64_t>(config.deadline_us) * 1000;
  ctx->receive = std::make_unique<ReceiveCycle>(receive_setup, *ctx->rules, ctx->shared);
  SupervisorSetup supervisor_setup;
  supervisor_setup.protocol = setup.assembler.protocol;
  supervisor_setup.period_ns = ctx->period_ns;
  supervisor_setup.stale_timeout_ns = static_cast<std::int64_t>(config.stale_timeout_us) * 1000;
  ctx->supervisor = std::make_unique<Supervisor>(supervisor_setup, ctx->shared);

  MainCounts counts;
  counts.start_ns = monotonic_ns();
  const std::int64_t start_ns = counts.start_ns;
  ctx->shared.last_sample_ns.store(start_ns);
  std::fprintf(stderr,
               "%s: running on %s (inputs 0x%03X.., outputs 0x%03X..), %s, rules %s, STATUS "
               "every %u us, stale after %u us\n",
               kProgram, config.can_interface.c_str(), unsigned{config.input_base_id},
               unsigned{config.output_base_id}, setup.robot_description.c_str(),
               config.rule_file.c_str(), config.supervision_period_us, config.stale_timeout_us);
  if (!ctx->rx_socket.has_kernel_timestamps()) {
    std::fprintf(stderr,
                 "%s: warning: no kernel receive timestamps; latencies are measured "
                 "from the thread's wake-up\n",
                 kProgram);
  }

  std::thread receive([&] { receive_thread(*ctx); });
  std::thread supervision([&] { supervision_thread(*ctx); });

  LiveStats live(*ctx, std::int64_t{config.stats_interval_s} * 1'000'000'000, start_ns);
  std::string reason = "stopped";
  for (;;) {
    const SignalEvent event = signals.wait(kMainPollMs);
    drain_logs(*ctx);
    if (event == SignalEvent::kReport) live.ask_summary();
    live.poll(monotonic_ns(), counts);
    if (event == SignalEvent::kStop) {
      reason.assign("stopped by ").append(signals.last_signal_name());
      break;
    }
    if (event == SignalEvent::kError) {
      reason.assign("stopped: signalfd failed: ").append(std::strerror(errno));
      break;
    }
    if (event == SignalEvent::kReload) {
      if (reload_rule_set(config.rule_file, bindings, *staging, *ctx->rules, error)) {
        ++counts.reloads_accepted;
        std::fprintf(stderr, "%s: SIGHUP: rules reloaded from %s (generation %u, %u rules)\n",
                     kProgram, config.rule_file.c_str(), ctx->rules->published_generation(),
                     unsigned{staging->system.rule_count});
      } else {
        ++counts.reloads_rejected;
        ctx->shared.raise(canproto::kFlagReloadRejected);
        std::fprintf(stderr,
                     "%s\n%s: SIGHUP: reload rejected; rules of generation %u keep "
                     "running\n",
                     error.c_str(), kProgram, ctx->rules->published_generation());
      }
    }
    if (options.run_for_ms > 0 && monotonic_ns() - start_ns >= options.run_for_ms * 1'000'000) {
      reason = "stopped after --run-for-ms";
      break;
    }
  }

  ctx->shared.stop.store(true);
  const std::uint64_t one = 1;
  if (write(ctx->stop_fd, &one, sizeof one) < 0) {
    std::fprintf(stderr, "%s: warning: eventfd write: %s\n", kProgram, std::strerror(errno));
  }
  receive.join();
  supervision.join();
  drain_logs(*ctx);
  close(ctx->stop_fd);

  // The threads have stopped: their statistics are read directly, as the copies would be.
  const auto receive_stats = std::make_unique<ReceiveStats>();
  const auto supervision_stats = std::make_unique<SupervisionStats>();
  capture(*ctx->receive, ctx->rx_socket.counters(), *receive_stats);
  capture(*ctx->supervisor, ctx->tx_socket.counters(), *supervision_stats);
  const SummaryInputs summary = report_of(*ctx, counts, reason, *receive_stats, *supervision_stats);
  write_summary(summary, stderr);
  if (!options.summary_path.empty()) {
    // Formatted in memory, then replaced atomically: a reader (a test, a monitoring script)
    // never sees half a summary, and a full disk is reported, not ignored.
    char* text = nullptr;
    std::size_t size = 0;
    std::FILE* formatted = open_memstream(&text, &size);
    std::string why = "cannot format: " + std::string(std::strerror(errno));
    bool written = false;
    if (formatted != nullptr) {
      write_summary(summary, formatted);
      written = std::fclose(formatted) == 0 &&
                hostio::replace_file(options.summary_path, std::string_view(text, size), why);
    }
    std::free(text);
    if (!written) {
      std::fprintf(stderr, "%s: error: cannot write summary to %s: %s\n", kProgram,
                   options.summary_path.c_str(), why.c_str());
      return 1;
    }
  }
  return 0;
}

}  // namespace stiffis::firmware
