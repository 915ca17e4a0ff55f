#pragma once
// The firmware's statistics as plain values, one part per thread that owns them, so that the
// main thread can format a copy while the threads keep running (StatsHandoff) and the summary at
// the end reads the same structure from the stopped threads.
//
// Memory: about 46 KiB for ReceiveStats (three latency histograms) and 16 KiB for
// SupervisionStats. Copying one is a plain memcpy-sized copy; no heap.

#include <stiffis/cycle/latency_histogram.h>
#include <stiffis/cycle/pipeline.h>
#include <stiffis/node/receive_cycle.h>
#include <stiffis/node/sample_assembler.h>
#include <stiffis/node/supervisor.h>
#include <stiffis/transport/can_socket.h>

namespace stiffis::firmware {

/// What the receive thread owns: the cycle's counters and histograms and its socket's counters.
struct ReceiveStats {
  node::ReceiveCounters cycle{};                ///< samples, answers, drops, reloads adopted
  node::AdviceCounters advice{};                ///< ADVICE searches and their outcomes
  node::AssemblerCounters assembler{};          ///< decode and assembly, per cause
  cycle::Counters pipeline{};                   ///< kernel and engine outcomes, per cause
  transport::TransportCounters socket{};        ///< RX (and RESULT/INDICES TX) socket
  cycle::LatencyHistogram compute_time_ns{};    ///< sample complete -> answer queued
  cycle::LatencyHistogram wake_latency_ns{};    ///< first frame's kernel time -> thread running
  cycle::LatencyHistogram answer_latency_ns{};  ///< completing frame's kernel time -> RESULT
};

/// What the supervision thread owns.
struct SupervisionStats {
  node::SupervisorCounters supervisor{};    ///< ticks, STATUS sent, missed periods, stale
  transport::TransportCounters socket{};    ///< STATUS socket
  cycle::LatencyHistogram wake_latency_ns;  ///< clock_nanosleep wake-up minus its deadline
};

/// Copy the receive thread's statistics (call from that thread, or after it stopped).
inline void capture(const node::ReceiveCycle& cycle, const transport::TransportCounters& socket,
                    ReceiveStats& out) {
  out.cycle = cycle.counters();
  out.advice = cycle.advice().counters;
  out.assembler = cycle.assembler_counters();
  out.pipeline = cycle.pipeline_counters();
  out.socket = socket;
  out.compute_time_ns = cycle.compute_time();
  out.wake_latency_ns = cycle.wake_latency();
  out.answer_latency_ns = cycle.answer_latency();
}

/// Copy the supervision thread's statistics (call from that thread, or after it stopped).
inline void capture(const node::Supervisor& supervisor, const transport::TransportCounters& socket,
                    SupervisionStats& out) {
  out.supervisor = supervisor.counters();
  out.socket = socket;
  out.wake_latency_ns = supervisor.wake_latency();
}

}  // namespace stiffis::firmware
