#include "loop/summary.h"

namespace stiffis::firmware {
namespace {

void line(std::FILE* out, const char* name, std::uint64_t value) {
  std::fprintf(out, "%-26s %llu\n", name, static_cast<unsigned long long>(value));
}

void distribution(std::FILE* out, const char* name, const cycle::LatencyHistogram& h) {
  std::fprintf(out, "%-26s p50 %llu p99 %llu max %llu count %llu\n", name,
               static_cast<unsigned long long>(h.percentile(0.5)),
               static_cast<unsigned long long>(h.percentile(0.99)),
               static_cast<unsigned long long>(h.max()),
               static_cast<unsigned long long>(h.count()));
}

}  // namespace

bool write_summary(const SummaryInputs& in, std::FILE* out) {
  std::fprintf(out, "# stiffis-firmware summary: %s after %.3f s\n", in.reason.c_str(),
               in.run_seconds);
  if (in.receive != nullptr) {
    const node::ReceiveCounters& r = in.receive->cycle;
    const node::AssemblerCounters& a = in.receive->assembler;
    const cycle::Counters& p = in.receive->pipeline;
    line(out, "cycles", r.samples);
    line(out, "results", r.results_sent);
    line(out, "indices", r.indices_sent);
    line(out, "not_published", r.not_published);
    line(out, "answer_send_dropped", r.send_dropped);
    line(out, "advice", r.advice_sent);
    line(out, "advice_send_dropped", r.advice_dropped);
    line(out, "advice_searches", in.receive->advice.searches);
    line(out, "advice_search_failed",
         in.receive->advice.search_failed + in.receive->advice.not_finite);
    line(out, "frames", r.frames);
    line(out, "frames_accepted", a.frames_accepted);
    line(out, "bad_crc", a.bad_crc);
    line(out, "wrong_dlc", a.wrong_dlc);
    line(out, "unknown_id", a.unknown_id);
    line(out, "reserved_nonzero", a.reserved_nonzero);
    line(out, "out_of_range", a.out_of_range);
    line(out, "sequence_gaps", a.sequence_gaps);
    line(out, "samples_missed", a.samples_missed);
    line(out, "duplicates", a.duplicates);
    line(out, "out_of_order", a.out_of_order);
    line(out, "foreign_frames", a.foreign_frames);
    line(out, "incomplete_samples", a.incomplete_samples);
    line(out, "resyncs", a.resyncs);
    line(out, "load_latched", a.load_latched);
    line(out, "process_latched", a.process_latched);
    line(out, "singular", p.singular);
    line(out, "no_rule_fired", p.no_rule_fired);
    line(out, "inputs_clamped", p.inputs_clamped);
    line(out, "joints_rejected", p.joints_rejected);
    line(out, "load_rejected", p.load_rejected);
    line(out, "engine_faults", p.engine_faults);
    line(out, "output_saturated", r.output_saturated);
    line(out, "deadline_overruns", r.deadline_overruns);
    line(out, "rules_reloaded", r.rules_adopted);
    line(out, "wakeups", r.wakeups);
  }
  line(out, "reloads_accepted", in.reloads_accepted);
  line(out, "reloads_rejected", in.reloads_rejected);
  if (in.supervision != nullptr) {
    const node::SupervisorCounters& s = in.supervision->supervisor;
    line(out, "status_frames", s.status_sent);
    line(out, "status_dropped", s.status_dropped);
    line(out, "missed_periods", s.missed_periods);
    line(out, "stale_events", s.stale_events);
    line(out, "stale_status_frames", s.stale_ticks);
  }
  if (in.receive != nullptr) {
    const transport::TransportCounters& t = in.receive->socket;
    line(out, "rx_frames", t.rx_frames);
    line(out, "rx_overflow_drops", t.rx_overflow_drops);
    line(out, "rx_rejected_fd", t.rx_rejected_fd);
    line(out, "rx_rejected_other", t.rx_rejected_other);
    line(out, "rx_error_frames", t.rx_error_frames);
    line(out, "err_bus_off", t.err_bus_off);
    line(out, "err_controller", t.err_controller);
    line(out, "err_protocol", t.err_protocol);
    line(out, "err_no_ack", t.err_no_ack);
    line(out, "rx_errors", t.rx_errors);
    line(out, "tx_frames", t.tx_frames);
    line(out, "tx_queue_full", t.tx_queue_full);
    line(out, "tx_while_down", t.tx_while_down);
    line(out, "tx_errors", t.tx_errors);
    line(out, "link_down_events", t.link_down_events);
    line(out, "reopens", t.reopens);
  }
  if (in.supervision != nullptr) {
    const transport::TransportCounters& t = in.supervision->socket;
    line(out, "status_tx_queue_full", t.tx_queue_full);
    line(out, "status_tx_while_down", t.tx_while_down);
    line(out, "status_tx_errors", t.tx_errors);
    line(out, "status_reopens", t.reopens);
  }
  line(out, "log_lines_dropped", in.log_lines_dropped);
  if (in.receive != nullptr) {
    distribution(out, "compute_time_ns", in.receive->compute_time_ns);
    distribution(out, "wake_latency_ns", in.receive->wake_latency_ns);
    distribution(out, "answer_latency_ns", in.receive->answer_latency_ns);
  }
  if (in.supervision != nullptr) {
    distribution(out, "supervision_latency_ns", in.supervision->wake_latency_ns);
  }
  return std::fflush(out) == 0 && std::ferror(out) == 0;
}

bool write_stats_line(const SummaryInputs& in, std::FILE* out) {
  std::fprintf(out, "stiffis-firmware: stats: up %.1f s", in.run_seconds);
  const auto item = [out](const char* name, std::uint64_t value) {
    std::fprintf(out, ", %s %llu", name, static_cast<unsigned long long>(value));
  };
  if (in.receive != nullptr) {
    const node::ReceiveCounters& r = in.receive->cycle;
    const node::AssemblerCounters& a = in.receive->assembler;
    item("cycles", r.samples);
    item("results", r.results_sent);
    item("not_published", r.not_published);
    item("answer_send_dropped", r.send_dropped);
    // Frames refused by the decoder, whatever the cause (the summary splits them).
    item("bad_frames",
         std::uint64_t{a.bad_crc} + a.wrong_dlc + a.reserved_nonzero + a.out_of_range);
    item("incomplete_samples", a.incomplete_samples);
    item("foreign_frames", a.foreign_frames);
    item("rx_overflow_drops", in.receive->socket.rx_overflow_drops);
    item("link_down_events", in.receive->socket.link_down_events);
    item("deadline_overruns", r.deadline_overruns);
    item("answer_latency_p99_ns", in.receive->answer_latency_ns.percentile(0.99));
    item("answer_latency_max_ns", in.receive->answer_latency_ns.max());
  }
  if (in.supervision != nullptr) {
    item("missed_periods", in.supervision->supervisor.missed_periods);
    item("stale_events", in.supervision->supervisor.stale_events);
  }
  item("reloads_accepted", in.reloads_accepted);
  item("reloads_rejected", in.reloads_rejected);
  std::fputc('\n', out);
  return std::fflush(out) == 0 && std::ferror(out) == 0;
}

}  // namespace stiffis::firmware
