#include "loop/firmware.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <thread>

#include <stiffis/canproto/protocol.h>
#include "hostio/replace_file.h"
#include "loop/config.h"
#include "loop/firmware_stats.h"
#include "loop/linux_clock.h"
#include "loop/realtime.h"
#include "loop/realtime_threads.h"
#include "loop/rule_loader.h"
#include "loop/setup.h"
#include "loop/signals.h"
#include "loop/summary.h"

namespace stiffis::firmware {
namespace {

constexpr const char* kProgram = kFirmwareProgram;
// How often the main thread drains the threads' log rings when no signal arrives.
constexpr int kMainPollMs = 50;

void drain_logs(ThreadContext& ctx) {
  ctx.receive_log.drain(stderr);
  ctx.supervision_log.drain(stderr);
}

/// The main thread's counts that go into every report.
struct MainCounts {
  std::int64_t start_ns = 0;           ///< CLOCK_MONOTONIC at start
  std::uint64_t reloads_accepted = 0;  ///< SIGHUP reloads published
  std::uint64_t reloads_rejected = 0;  ///< SIGHUP reloads refused
};

SummaryInputs report_of(const ThreadContext& ctx, const MainCounts& main, std::string reason,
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
  LiveStats(ThreadContext& ctx, std::int64_t interval_ns, std::int64_t start_ns)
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
  ThreadContext& ctx_;
  std::int64_t interval_ns_;
  std::int64_t next_line_ns_;
  bool requested_ = false;
  bool summary_asked_ = false;
  bool line_asked_ = false;
};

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
    std::fprintf(stdout, "%s: ok: %s, rules %s (%u input%s, %u rule%s), interface %s",
                 options.config_path.c_str(), setup.robot_description.c_str(),
                 config.rule_file.c_str(), inputs, inputs == 1 ? "" : "s", rules,
                 rules == 1 ? "" : "s", config.can_interface.c_str());
    if (config.advice.enabled) {
      std::fprintf(stdout, ", ADVICE every %u published sample%s (%u rotations over %g deg, %s)",
                   config.advice.every_n_cycles, config.advice.every_n_cycles == 1 ? "" : "s",
                   unsigned{config.advice.samples}, config.advice.range_deg,
                   std::string(cycle::quantity_name(config.advice.objective)).c_str());
    }
    std::fputc('\n', stdout);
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

  const auto ctx = std::make_unique<ThreadContext>();
  if (!set_up_threads(config, setup, *model, *initial_rules, *ctx)) return 1;
  // Kept as the reloader's staging area: a SIGHUP loads here, never into the exchange.
  const std::unique_ptr<cycle::RuleSet> staging = std::move(initial_rules);

  MainCounts counts;
  counts.start_ns = monotonic_ns();
  const std::int64_t start_ns = counts.start_ns;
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

  request_stop(*ctx);
  receive.join();
  supervision.join();
  drain_logs(*ctx);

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
