#pragma once
// Real-time set-up of the process and its threads: locked memory, a prefaulted stack, SCHED_FIFO
// and CPU affinity. Each step is best effort: when the system refuses (no CAP_SYS_NICE, a
// RLIMIT_MEMLOCK too small, a CPU that is offline) the step reports a clear warning and the
// firmware runs on with normal scheduling. Called at start-up and at the top of each real-time
// thread, never inside the cycle.

#include <string>
#include <vector>

namespace stiffis::firmware {

/// What a set-up step achieved; `warnings` explain each step that was refused and why.
struct RealtimeReport {
  bool memory_locked = false;         ///< mlockall(MCL_CURRENT | MCL_FUTURE) succeeded
  bool fifo = false;                  ///< the thread runs SCHED_FIFO at the requested priority
  bool pinned = false;                ///< the thread is pinned to the requested CPU
  std::vector<std::string> warnings;  ///< one line per refused step, without "warning:" prefix
};

/// Lock all current and future pages (no page faults from swapping in the cycle).
void lock_process_memory(RealtimeReport& report);

/// Touch `bytes` of the calling thread's stack so that its pages are resident before the cycle.
void prefault_stack(std::size_t bytes);

/// Give the calling thread SCHED_FIFO `priority` (1..99; 0 leaves it SCHED_OTHER) and pin it to
/// `cpu` (-1 = leave affinity alone). `thread_name` is used in warnings and set as the thread's
/// name (visible in top/ps, at most 15 characters).
void configure_current_thread(const char* thread_name, int priority, int cpu,
                              RealtimeReport& report);

}  // namespace stiffis::firmware
